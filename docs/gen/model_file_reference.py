"""Generates reference/model-file.md, the reference of every model-file table, at build time from the schema that
reads the files (the pydantic tables of ``flexmbd.io.model_file``, from ``ModelFile`` down): each table's
docstring, and each field with its type (SI unit, allowed range), its default and its description."""

import inspect
import re
import types
import typing

import annotated_types as at
import mkdocs_gen_files
import pydantic
from flexmbd.io import model_file
from flexmbd.units import Dimension

Model = type[pydantic.BaseModel]
BOUNDS = {at.Gt: ">", at.Ge: "≥", at.Lt: "<", at.Le: "≤"}
used: dict[Model, list[str]] = {}  # every table that is a field's value: the fields
keys: dict[Model, str] = {}  # the field that tells a table of a union from the others


def anchor(table: type) -> str:
    return table.__name__.lower()


def title(table: type) -> str:
    """The name of a table in words: "Mesh study" for ``MeshStudyTable``."""
    return re.sub(r"(?<!^)(?=[A-Z])", " ", table.__name__.removesuffix("Table")).capitalize()


def value(v: object) -> str:
    """A value as TOML writes it."""
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, str):
        return f'"{v}"'
    if isinstance(v, list | tuple):
        return "[" + ", ".join(map(value, v)) + "]"
    return str(v)


def unwrap(tp: object, metadata: list[object]) -> object:
    """The type inside ``Annotated``, its metadata (and that of a ``Field`` in it) appended to ``metadata``."""
    while typing.get_origin(tp) is typing.Annotated:
        tp, *more = typing.get_args(tp)
        metadata += more + [m for f in more if isinstance(f, pydantic.fields.FieldInfo) for m in f.metadata]
    return tp


def tag(table: Model) -> str:
    """The values of the field that tells ``table`` from the others of its union: "clamp" (or "")."""
    key = keys.get(table)
    return " or ".join(map(value, typing.get_args(table.model_fields[key].annotation))) if key else ""


def variants(tp: object, metadata: list[object]) -> list[object]:
    """The types of a union (noting the field that tells its tables apart), or the one type."""
    key = next((m.discriminator for m in metadata if getattr(m, "discriminator", None)), None)
    found = list(typing.get_args(tp)) if typing.get_origin(tp) in (typing.Union, types.UnionType) else [tp]
    keys.update(dict.fromkeys(found, key) if isinstance(key, str) else {})
    return found


def describe(tp: object, metadata: list[object], where: str) -> str:
    """The type of the field ``where`` in words: quantity and SI unit, allowed values, range, tables linked."""
    metadata = list(metadata)
    tp = unwrap(tp, metadata)
    origin, args = typing.get_origin(tp), typing.get_args(tp)
    text, extra = "", []
    for m in metadata:
        func = getattr(m, "func", None)
        dimension = getattr(func, "keywords", {}).get("dimension")
        words = inspect.getclosurevars(func).nonlocals.get("words") if inspect.isfunction(func) else None
        if isinstance(dimension, Dimension):
            text = "number" if dimension.si_unit == "dimensionless" else f"{dimension.name} [{dimension.si_unit}]"
        elif words:  # a length or a word
            text = "length [m] or " + " or ".join(map(value, words))
        elif type(m) in BOUNDS:
            extra.append(f"{BOUNDS[type(m)]} {getattr(m, type(m).__name__.lower())}")
        elif isinstance(m, at.MinLen):
            extra.append(f"at least {m.min_length} entries" if m.min_length > 1 else "not empty")
    if text:
        pass
    elif origin in (typing.Union, types.UnionType):
        arms = [a for a in variants(tp, metadata) if a is not type(None)]
        text = " or ".join(describe(a, [], where) for a in arms)
        key = keys.get(arms[0]) if isinstance(arms[0], type) else None
        text = f"table by `{key}`: " + text.replace(" or ", ", ") if key else text
    elif origin is typing.Literal:
        text = " or ".join(map(value, args))
    elif origin is list:
        text = f"list of {describe(args[0], [], where)}"
    elif origin is tuple:
        text = "[" + ", ".join(describe(a, [], where) for a in args) + "]"
    elif origin is dict:
        text = f"tables by name, see [`[{where}.NAME]`](#{where.replace('_', '-')})"
    elif isinstance(tp, type) and issubclass(tp, pydantic.BaseModel):
        used.setdefault(tp, []).append(where)
        text = f"[{tag(tp).replace(chr(34), '') or title(tp).lower()}](#{anchor(tp)})"
    else:
        text = {int: "integer", float: "number", str: "text", bool: "true or false"}[tp]  # type: ignore[index]
    return text + (f", {', '.join(extra)}" if extra else "")


def table(heading: str, tp: Model, path: str, level: int = 3, note: str = "", ident: str = "") -> list[str]:
    """The heading (with the id ``ident``, by default the table's), docstring, ``note`` and fields of a table at
    ``path`` (dotted, "" for the top level)."""
    doc = inspect.cleandoc(tp.__dict__.get("__doc__") or "")
    rows = ["| field | type | default | description |", "|---|---|---|---|"]
    for name, field in tp.model_fields.items():
        default = None if field.is_required() else field.get_default(call_default_factory=True)
        shown = "its defaults" if isinstance(default, pydantic.BaseModel) else f"`{value(default)}`"
        shown = "required" if field.is_required() else "not set" if default is None else shown
        kind = describe(field.annotation, field.metadata, f"{path}.{name}".strip(".")).replace("|", "&#124;")
        rows.append(f"| `{name}` | {kind} | {shown} | {field.description or ''} |")
    key = f" `{keys[tp]} = {tag(tp)}`" if tp in keys else ""
    return [f"{'#' * level} {heading}{key} {{#{ident or anchor(tp)}}}", "", doc, "", note, "", *rows, ""]


def page() -> list[str]:
    """The page; the inline tables are those met so far, each with the fields met so far that hold it."""
    top = model_file.ModelFile
    lines = ["# Model-file reference", "", inspect.cleandoc(model_file.__doc__ or ""), ""]
    lines += ["Generated from the schema that reads model files; every unit below is SI.", ""]
    lines += table("Top level", top, "", level=2)
    for name, field in top.model_fields.items():
        tp = unwrap(field.annotation, [])
        if typing.get_origin(tp) is dict:
            metadata: list[object] = []
            found = variants(unwrap(typing.get_args(tp)[1], metadata), metadata)
            heading, ident = f"`[{name}.NAME]`", name.replace("_", "-")
            if len(found) == 1:
                lines += table(heading, found[0], f"{name}.NAME", level=2, ident=ident)  # type: ignore[arg-type]
            else:
                lines += [f"## {heading} {{#{ident}}}", ""]
                lines += [line for v in found for line in table(heading, v, f"{name}.NAME")]  # type: ignore[arg-type]
        elif isinstance(tp := variants(tp, [])[0], type) and issubclass(tp, pydantic.BaseModel):  # or optional
            lines += table(f"`[{name}]`", tp, name, level=2)
    lines += ["## Inline tables", "", "Tables that are the value of a field, written inline or as a sub-table.", ""]
    documented = "\n".join(lines)
    for tp, fields in list(used.items()):
        if f"{{#{anchor(tp)}}}" not in documented:
            note = "Used in " + ", ".join(f"`{f}`" for f in dict.fromkeys(fields)) + "."
            lines += table(title(tp), tp, fields[0], note=note)
    return lines


page()  # meets every inline table and every field that holds one
with mkdocs_gen_files.open("reference/model-file.md", "w") as out:
    out.write("\n".join(page()))
