"""``key=value`` overrides of a model file's values (``--set beam.FB.elements=12``)."""

from __future__ import annotations

import json
import re
import tomllib
from typing import Any

from flexmbd.errors import ModelFileError
from flexmbd.io.model_file.fields import COLLECTIONS, TOML_STRING, listed, split_key
from flexmbd.units import (
    shown,
)


def _override_parts(data: dict[str, Any], override: str) -> tuple[list[str], str] | None:
    """The key of ``key=value`` as its parts, and the value text (None without '='). An item name is matched
    against the names in ``data`` first, so that a name with '.' or '=' needs no quotes (``beam.a.b.elements=4``
    sets the elements of beam 'a.b'); a key part may also be quoted as in TOML (``beam."a.b".elements=4``)."""
    kind, dot, rest = override.partition(".")
    items = data.get(kind.strip()) if dot and kind.strip() in COLLECTIONS else None
    for name in sorted(items, key=len, reverse=True) if isinstance(items, dict) else ():
        for written in (name, json.dumps(name, ensure_ascii=False), f"'{name}'"):
            if rest.startswith(f"{written}."):
                key, eq, text = rest[len(written) + 1 :].partition("=")
                if eq:
                    return [kind.strip(), name, *split_key(key)], text
    found = re.fullmatch(rf"((?:{TOML_STRING}|[^=\"'])*)=(.*)", override, re.DOTALL)
    return (list(split_key(found.group(1))), found.group(2)) if found else None


def _written_key(part: str) -> str:
    """A key part as written in an override: quoted if it holds '.', '=' or quotes."""
    return json.dumps(part, ensure_ascii=False) if re.search(r"[.=\"']", part) else part


def apply_override(data: dict[str, Any], override: str, path: str = "") -> str:
    """Sets ``key=value`` in the document ``data`` in place; returns it with the item name filled in (and quoted
    if it holds '.' or '=')."""
    split = _override_parts(data, override)
    if split is None or not all(split[0]):
        raise ModelFileError(
            f"--set {shown(override)} is not of the form key=value (e.g. beam.FB.elements=12)", path=path
        )
    parts, text = split
    override = shown(override)
    try:
        value = tomllib.loads(f"v = {text}")["v"]
    except ValueError:  # not TOML (or a number TOML cannot hold): the text itself
        value = text.strip()
    node: Any = data
    full: list[str] = []
    for i, part in enumerate(parts):
        if i == 1 and full[0] in COLLECTIONS and isinstance(node, dict) and part not in node:
            # the item name left out: there must be exactly one item of this kind
            if len(node) != 1:
                raise ModelFileError(
                    f"--set {override}: no {full[0]} named {shown(part)}; defined: {listed(node)}", path=path
                )
            only = next(iter(node))
            node = node[only]
            full.append(only)
        full.append(part)
        if i == len(parts) - 1:
            if not isinstance(node, dict):
                raise ModelFileError(f"--set {override}: {shown('.'.join(full[:-1]))} is not a table", path=path)
            node[part] = value
        else:
            node = node.setdefault(part, {}) if isinstance(node, dict) else None
            if not isinstance(node, dict):
                raise ModelFileError(f"--set {override}: {shown('.'.join(full))} is not a table", path=path)
    return f"{'.'.join(map(_written_key, full))}={text}"
