"""The core's model description and its schema (``flexmbd._core.model_schema``), and values read along it: the
fields an item leaves out take the schema's defaults, so that every item the model holds is complete; for model
files, where the schema gives a number a unit, a string is a quantity with its unit ("1 mm", "207 GPa") and becomes
the SI value (in this one place), and the file's short forms (of markers, time functions, friction) are expanded
where the schema expects those. Everything else is passed on as written, for the core to check."""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Any

from flexmbd import _core
from flexmbd.units import BY_UNIT, to_si

FieldPath = tuple[str | int, ...]
FIELD_UNITS = tuple(_core.FIELD_UNIT_TYPES)
"""The core's types whose numbers have the unit of the field that holds them (a point, a force, an angle, an
inertia, an angular velocity)."""
ShortForm = Callable[[Any, FieldPath], Any]
"""Expands the file's short form of a value (at ``path`` in the item) into the core's form."""


class FileValueError(ValueError):
    """A value a model file cannot give the core: ``path`` within the item and what is wrong."""

    def __init__(self, path: FieldPath, message: str) -> None:
        super().__init__(message)
        self.path = path


@functools.cache
def core_schema() -> dict[str, Any]:
    """The JSON Schema of the core's model description."""
    return dict(_core.model_schema())


def definition(name: str) -> dict[str, Any]:
    """The schema of the core's type ``name`` (``BeamSpec``, ``MarkerSpec``, …)."""
    return dict(core_schema()["$defs"][name])


def in_core_terms(
    value: Any, schema: dict[str, Any], short_forms: dict[str, ShortForm] | None = None, path: FieldPath = ()
) -> Any:
    """``value`` with the defaults of the fields it leaves out and, given ``short_forms`` (by the name of the core's
    type they stand for; a model file's), its quantity strings in SI and its short forms expanded, walking
    ``schema``; ``FileValueError`` for a quantity that cannot be read."""
    ref = schema.get("$ref")
    if ref is not None:
        name = ref.rsplit("/", 1)[-1]
        if short_forms is not None and name in short_forms:
            value = short_forms[name](value, path)
        target = _with_unit(definition(name), schema.get("unit")) if name in FIELD_UNITS else definition(name)
        return in_core_terms(value, target, short_forms, path)
    if value is None:
        return None
    for key in ("anyOf", "oneOf"):
        if key in schema:
            try:
                return in_core_terms(
                    value, _with_unit(_variant(value, schema[key]), schema.get("unit")), short_forms, path
                )
            except FileValueError as e:
                words = [w for v in schema[key] for w in _words(v)]
                raise FileValueError(
                    e.path, f"{e}, or one of {', '.join(map(repr, words))}" if words else str(e)
                ) from None
    unit = schema.get("unit")
    if isinstance(value, dict) and "properties" in schema:
        properties = schema["properties"]
        defaults = {k: p["default"] for k, p in properties.items() if "default" in p and k not in value}
        return defaults | {
            k: in_core_terms(v, properties[k], short_forms, (*path, k)) if k in properties else v
            for k, v in value.items()
        }
    if isinstance(value, list) and "items" in schema:
        items = schema["items"]
        units = unit if isinstance(unit, list) and "items" not in items else None  # one for each entry of a row
        return [
            in_core_terms(v, _with_unit(items, units[i] if units and i < len(units) else unit), short_forms, (*path, i))
            for i, v in enumerate(value)
        ]
    if isinstance(value, bool) and (_is_number(schema) or schema.get("type") == "integer"):
        raise FileValueError(path, f"{value!r} is not allowed; it must be a number")
    if isinstance(value, str) and isinstance(unit, str) and _is_number(schema) and short_forms is not None:
        dimension = BY_UNIT.get(unit)
        if dimension is None:  # a unit the quantity takes from where it is used (a time function's value)
            return value
        try:
            return to_si(value, dimension)
        except ValueError as e:
            raise FileValueError(path, str(e)) from None
    return value


def _words(schema: dict[str, Any]) -> list[str]:
    """The strings a schema names (its ``const`` values)."""
    schema = definition(schema["$ref"].rsplit("/", 1)[-1]) if "$ref" in schema else schema
    if isinstance(schema.get("const"), str):
        return [schema["const"]]
    return [w for v in schema.get("oneOf", []) for w in _words(v)]


def _is_number(schema: dict[str, Any]) -> bool:
    kind = schema.get("type")
    return kind == "number" or (isinstance(kind, list) and "number" in kind)


def _with_unit(schema: dict[str, Any], unit: str | list[str] | None) -> dict[str, Any]:
    """``schema`` with the unit of the array that holds it (an array of numbers says its unit once)."""
    return schema if unit is None or "unit" in schema else {**schema, "unit": unit}


def _variant(value: Any, variants: list[dict[str, Any]]) -> dict[str, Any]:
    """The variant of a union that ``value`` is written as: for a table, the one whose tags (properties with a
    ``const``) it has or, untagged, whose required fields it has; for a string, the one naming it; else the one
    that takes a number (a quantity string is a number), or a list of as many entries as the value has."""
    candidates = [v for v in variants if v.get("type") != "null"]
    if len(candidates) == 1:
        return candidates[0]
    resolved = [definition(v["$ref"].rsplit("/", 1)[-1]) if "$ref" in v else v for v in candidates]
    pairs = list(zip(candidates, resolved, strict=True))
    if isinstance(value, dict):
        for v, r in pairs:
            properties = r.get("properties", {})
            tags = {k: p["const"] for k, p in properties.items() if "const" in p}
            told = all(value.get(k) == c for k, c in tags.items()) if tags else set(r.get("required", ())) <= set(value)
            if properties and told:
                return v
        return {}
    if isinstance(value, str):
        for v, r in pairs:
            if r.get("const") == value or any(o.get("const") == value for o in r.get("oneOf", ())):
                return v
    if isinstance(value, list):
        sized = [
            v for v, r in pairs if _is_array(r) and r.get("minItems", 0) <= len(value) <= r.get("maxItems", len(value))
        ]
        if sized and len(sized) < len(pairs):
            return sized[0]
    return next((v for v, r in pairs if _is_number(r) or _is_array(r)), {})


def _is_array(schema: dict[str, Any]) -> bool:
    """Whether the schema is an array's, or a union of arrays' (a vector)."""
    return "items" in schema or any("items" in v for v in schema.get("anyOf", ()))
