"""Where an error lies: the line of a field in the TOML text and the message of a pydantic error in the file's
terms."""

from __future__ import annotations

import re
import typing
from typing import TYPE_CHECKING, Annotated, Any

from pydantic import (
    BaseModel,
    ValidationError,
)

from flexmbd.errors import ModelFileError
from flexmbd.io.model_file.fields import TOML_STRING, overlap, override_field, split_key
from flexmbd.io.model_file.settings import ModelFile
from flexmbd.units import (
    clipped,
    shown,
)

if TYPE_CHECKING:
    from pydantic_core import ErrorDetails

# --- error locations ----------------------------------------------------------------------------------------------
_TAGS = ("type", "kind", "shape")


class SourceLines:
    """The line on which each dotted key of a TOML document is written (tables, keys, keys of inline tables)."""

    def __init__(self, text: str) -> None:
        self._at: dict[tuple[str, ...], int] = {}
        table: tuple[str, ...] = ()
        depth = 0  # brackets still open from a value spanning lines
        in_string = False  # inside a multi-line string
        for number, line in enumerate(text.splitlines(), 1):
            opens_or_closes = (line.count('"""') + line.count("'''")) % 2 == 1
            if in_string:
                in_string = not opens_or_closes
                continue
            in_string = opens_or_closes
            code = _without_comment(line)
            blanked = re.sub(TOML_STRING, '""', code)
            if depth:
                depth += blanked.count("[") + blanked.count("{") - blanked.count("]") - blanked.count("}")
                continue
            header = re.fullmatch(r"\[\[?(.+?)\]\]?", code)
            if header:
                table = split_key(header.group(1))
                for n in range(1, len(table) + 1):
                    self._at.setdefault(table[:n], number)
                continue
            key = re.match(r"([^=]+?)\s*=", code)
            if key:
                path = (*table, *split_key(key.group(1)))
                self._at.setdefault(path, number)
                for inner in re.finditer(r"[{,]\s*([A-Za-z0-9_\-]+)\s*=", code):
                    self._at.setdefault((*path, inner.group(1)), number)
                depth = blanked.count("[") + blanked.count("{") - blanked.count("]") - blanked.count("}")

    def find(self, field: tuple[str | int, ...]) -> int | None:
        """The line of ``field`` or of the nearest enclosing key that is written in the file."""
        keys = tuple(str(k) for k in field if not isinstance(k, int))
        for n in range(len(keys), 0, -1):
            if keys[:n] in self._at:
                return self._at[keys[:n]]
        return None


def _without_comment(line: str) -> str:
    """The line without its comment (a # outside strings), stripped."""
    for found in re.finditer(rf"{TOML_STRING}|#", line):
        if found.group() == "#":
            return line[: found.start()].strip()
    return line.strip()


def _unwrap(annotation: Any) -> Any:
    while True:
        if typing.get_origin(annotation) is Annotated:
            annotation = typing.get_args(annotation)[0]
            continue
        members = [a for a in typing.get_args(annotation) if a is not type(None)]
        if typing.get_origin(annotation) in (typing.Union, type(int | str)) and len(members) == 1:
            annotation = members[0]
            continue
        return annotation


def _tables(annotation: Any) -> dict[str, type[BaseModel]]:
    """The tables of a tagged union by their tag value ({} if ``annotation`` is not one)."""
    members = typing.get_args(_unwrap(annotation))
    tagged = {}
    for member in members:
        if isinstance(member, type) and issubclass(member, BaseModel):
            for tag in _TAGS:
                if tag in member.model_fields:
                    for value in typing.get_args(member.model_fields[tag].annotation):
                        tagged[value] = member
    return tagged


def _walk(loc: tuple[str | int, ...], root: type[BaseModel]) -> tuple[tuple[str | int, ...], Any]:
    """The document path of a pydantic error location (tags of unions removed) and the annotation found there."""
    annotation: Any = root
    shown: list[str | int] = []
    for key in loc:
        tagged = _tables(annotation)
        if isinstance(key, str) and key in tagged:
            annotation = tagged[key]
            continue
        annotation = _unwrap(annotation)
        origin = typing.get_origin(annotation)
        if isinstance(annotation, type) and issubclass(annotation, BaseModel):
            info = annotation.model_fields.get(str(key))
            annotation = info.annotation if info else None
        elif origin is dict:
            annotation = typing.get_args(annotation)[1]
        elif origin in (list, tuple):
            args = typing.get_args(annotation)
            annotation = args[key] if origin is tuple and isinstance(key, int) and key < len(args) else args[0]
        else:
            annotation = None
        shown.append(key)
    return tuple(shown), annotation


def _explain(error: ErrorDetails, root: type[BaseModel]) -> tuple[tuple[str | int, ...], str]:
    loc = tuple(error["loc"])
    if loc[-1:] == ("[key]",):  # the name of an item
        loc = loc[:-1]
    field, _ = _walk(loc, root)
    kind, value = error["type"], error.get("input")
    if kind == "missing":
        return field, f"the required field '{field[-1]}' is missing"
    if kind == "extra_forbidden":
        _, parent = _walk(loc[:-1], root)
        parent = _unwrap(parent)
        allowed = list(parent.model_fields) if isinstance(parent, type) and issubclass(parent, BaseModel) else []
        return field, f"unknown field {shown(field[-1])}; the fields allowed here are {', '.join(allowed)}"
    if kind in ("union_tag_not_found", "union_tag_invalid"):
        tag = error["ctx"]["discriminator"].strip("'")
        tags = ", ".join(f"'{t}'" for t in _tables(_walk(loc, root)[1]))
        if kind == "union_tag_not_found":
            return field, f"the table needs {tag} = one of {tags}"
        return (*field, tag), f"{tag} = {shown(error['ctx']['tag'])} is not allowed; use one of {tags}"
    message = error["msg"].removeprefix("Value error, ")
    if kind in ("model_type", "dict_type") and not isinstance(value, dict):
        message = "expected a table"
    got = shown(value) if not isinstance(value, dict) else "a table"
    return field, f"{message}; got {got}" if "got" not in message and kind != "value_error" else message


def validation_error(
    e: ValidationError, path: str, lines: SourceLines, applied: list[str], root: type[BaseModel] | None = None
) -> ModelFileError:
    """A ``ModelFileError`` for pydantic's errors on a document validated as ``root`` (default ``ModelFile``): the
    first error located in the file (or in the override that set it), the other fields named."""
    explained = [_explain(err, root or ModelFile) for err in e.errors()]
    field, message = explained[0]
    dotted = ".".join(map(str, field))
    others = sorted({".".join(map(str, f)) for f, _ in explained[1:]} - {dotted})
    if others:
        message += f". Further problems in: {', '.join(map(shown, others[:5]))}{' …' if len(others) > 5 else ''}"
    for override in applied:
        if overlap(dotted, override_field(override)):
            return ModelFileError(f"{message} (set by --set {clipped(override)})", path=path, field=dotted)
    return ModelFileError(message, path=path, line=lines.find(field), field=dotted)
