"""The JSON Schema of model files, for TOML editors (Taplo, Even Better TOML) to complete and check a file as it is
typed, and for the generated model-file reference: every table and field with its doc, default and range, each
quantity a number (SI) or a string with its unit, the SI unit under ``"unit"``. The item tables are the core's items
(``flexmbd._core.model_schema``) in the file's short forms (``items``), the run's settings the tables of
``settings``. ``schema/model-file.schema.json`` in the repository is this schema, written by
``python -m flexmbd.io.model_file.schema schema/model-file.schema.json``. A model file points to it with a first
line ``#:schema <path or URL of model-file.schema.json>``."""

from __future__ import annotations

import copy
import functools
import inspect
import json
import sys
from pathlib import Path
from typing import Any

from flexmbd.io.model_file.items import BEAM_FORMS, BEAM_POINT_SENSORS, BEAM_VELOCITY, ITEMS
from flexmbd.io.model_file.settings import ModelFile
from flexmbd.model.connections import MOTOR_RATES
from flexmbd.model.description import FIELD_UNITS, core_schema
from flexmbd.model.model import Model
from flexmbd.units import BY_UNIT

Schema = dict[str, Any]


def model_file_schema() -> Schema:
    """The schema as a dict."""
    return copy.deepcopy(_schema())


def table_fields(kind: str, tag: Any) -> list[str]:
    """The fields of a ``[kind.NAME]`` table of type ``tag`` (of the first, for an unknown type)."""
    table = _schema()["properties"][kind]["additionalProperties"]
    variants = table.get("oneOf", [table])
    told = [v for v in variants if v["properties"].get("type", {}).get("const") == tag]
    return list((told or variants)[0]["properties"])


def table_types(kind: str) -> list[str]:
    """The types a ``[kind.NAME]`` table may have (its ``type`` values; none for one-type tables)."""
    table = _schema()["properties"][kind]["additionalProperties"]
    return [v["properties"]["type"]["const"] for v in table.get("oneOf", []) if "type" in v["properties"]]


@functools.cache
def _schema() -> Schema:
    schema = ModelFile.model_json_schema(mode="validation")
    core = core_schema()["$defs"]
    defs = {name: _file_form(copy.deepcopy(d)) for name, d in core.items()}
    defs["MarkerSpec"] = _marker(defs["MarkerSpec"])
    defs["TimeFunction"] = {
        "description": core["TimeFunction"]["description"],
        "anyOf": [
            {"oneOf": [v for v in defs["TimeFunction"]["oneOf"] if v["properties"]["kind"]["const"] != "callable"]},
            {"type": "string", "description": "an expression in t [s], e.g. '0.5*sin(2*pi*t)'"},
            {"type": "number", "description": "a constant"},
        ],
    }
    defs["Friction"] = {"anyOf": [defs["Friction"], {"type": "number", "minimum": 0, "description": "μ"}]}
    defs["WireSpec"] = _wire(defs["WireSpec"])
    tables = {
        "catenary": _unnamed(defs["CatenarySpec"]),
        "pantograph": _unnamed(defs["PantographSpec"]),
        "beam": _beam(defs),
        "rigid_body": _unnamed(defs["RigidBodySpec"]),
        "joint": {"oneOf": [*map(_unnamed, defs["JointSpec"]["oneOf"]), *_compositions(defs)]},
        "load": {"oneOf": [_unnamed(v) for v in defs["LoadSpec"]["oneOf"]]},
        "spring": {"oneOf": [_unnamed(v) for v in defs["SpringSpec"]["oneOf"]]},
        "contact": _unnamed(defs["ContactSpec"]),
        "point_contact": _unnamed(defs["PointContactSpec"]),
        "sensor": {"oneOf": _sensors(defs)},
    }
    for kind, (collection, item_type) in ITEMS.items():
        field = schema["properties"][kind]
        field["additionalProperties"] = {"description": core[item_type]["description"], **tables[kind]}
        field["description"] = core_schema()["properties"][collection]["description"] + " Tables by name."
    schema["$defs"] = {**schema.get("$defs", {}), **defs}
    return {"$schema": "http://json-schema.org/draft-07/schema#", "title": "flexmbd model file", **schema}


def _file_form(node: Any) -> Any:
    """A core schema with each number that has a unit also taking a string with its unit."""
    if isinstance(node, list):
        return [_file_form(n) for n in node]
    if not isinstance(node, dict):
        return node
    unit = node.get("unit")
    if isinstance(unit, str) and "anyOf" in node:  # an optional vector: its unit is the field's
        node = {**node, "anyOf": [{**v, "unit": unit} if _holds_unit(v) else v for v in node["anyOf"]]}
    if _holds_unit(node) and isinstance(unit, str):  # a vector takes its field's unit
        forms = core_schema()["$defs"][node["$ref"].rsplit("/", 1)[-1]]["anyOf"]
        node = {**{k: v for k, v in node.items() if k != "$ref"}, "anyOf": [{**v, "unit": unit} for v in forms]}
    node = {k: _file_form(v) for k, v in node.items()}
    kind = node.get("type")
    if (
        isinstance(unit, str)
        and unit in BY_UNIT
        and (kind == "number" or (isinstance(kind, list) and "number" in kind))
    ):
        text = {"type": "string", "description": f"a number with its unit, e.g. {BY_UNIT[unit].example!r}"}
        value = {k: v for k, v in node.items() if k not in ("description", "default", "unit")}
        shared = {k: node[k] for k in ("description", "default", "unit") if k in node}
        return {"anyOf": [value, text], **shared}
    if isinstance(node.get("items"), dict) and isinstance(unit, str):
        node["items"] = _file_form({**node["items"], "unit": unit})
    elif isinstance(node.get("items"), dict) and isinstance(unit, list):  # a unit per entry of each row
        row = node["items"]
        node["items"] = (
            _file_form({**row, "unit": unit}) if "items" in row else [_file_form({**row, "unit": u}) for u in unit]
        )
    return node


def _holds_unit(node: Any) -> bool:
    """Whether ``node`` refers to a type whose numbers take the unit of its field (``FIELD_UNITS``)."""
    return isinstance(node, dict) and str(node.get("$ref", "")).rsplit("/", 1)[-1] in FIELD_UNITS


def _unnamed(table: Schema) -> Schema:
    """An item's table without its name (the table's key in the file)."""
    properties = {k: v for k, v in table.get("properties", {}).items() if k != "name"}
    return {**table, "properties": properties, "required": [r for r in table.get("required", []) if r != "name"]}


def _marker(marker: Schema) -> Schema:
    """The core's markers, a beam's also at ``"start"``/``"end"`` or at an element's local coordinate."""
    variants = copy.deepcopy(marker["anyOf"])
    for v in variants:
        if "arc_length" in v["properties"]:
            v["properties"]["arc_length"]["anyOf"].append({"enum": ["start", "end"]})
            beam = v
    at_element = {
        **beam,
        "description": "The centre-line point at the local coordinate xi ∈ [0, 1] of element `element` (from 0).",
        "properties": {
            "beam": beam["properties"]["beam"],
            "element": {"type": "integer", "minimum": 0, "description": "Element number along the beam, from 0."},
            "xi": {"type": "number", "minimum": 0, "maximum": 1, "description": "Local coordinate in the element."},
        },
        "required": ["beam", "element", "xi"],
    }
    return {**marker, "anyOf": [*variants, at_element]}


def _beam(defs: dict[str, Schema]) -> Schema:
    beam = _unnamed(defs["BeamSpec"])
    core_fields = ("material", "youngs_modulus", "density", "section", "integration", "velocity")
    properties = {k: v for k, v in beam["properties"].items() if k not in core_fields}
    properties["section"] = {"type": "string", "description": "Name of a [section.NAME] table."}
    properties["material"] = {"type": "string", "description": "Name of a [material.NAME] table."}
    for key, (_, field) in BEAM_FORMS.items():
        properties[key] = defs["BeamIntegration"]["properties"][field]
    rigid, nodes = defs["BeamVelocity"]["oneOf"]
    for key, field in BEAM_VELOCITY.items():
        properties[key] = (nodes if field == "values" else rigid)["properties"][field]
    required = ["points", "elements", "section", "material"]
    return {**beam, "properties": properties, "required": required}


def _wire(wire: Schema) -> Schema:
    """A catenary's wire, naming its ``section`` and ``material`` tables or giving their numbers."""
    properties = dict(wire["properties"])
    properties["section"] = {
        "anyOf": [properties["section"], {"type": "string", "description": "Name of a [section.NAME] table."}]
    }
    properties["material"] = {"type": "string", "description": "Name of a [material.NAME] table (E and ρ)."}
    required = [r for r in wire.get("required", []) if r not in ("youngs_modulus", "density")]
    return {**wire, "properties": properties, "required": required}


def _sensors(defs: dict[str, Schema]) -> list[Schema]:
    """Each sensor quantity's fields with the sensor's ``output_interval``; a beam point as ``at``."""
    interval = defs["SensorSpec"]["properties"]["output_interval"]
    tables = []
    for quantity in defs["SensorQuantity"]["oneOf"]:
        properties = {**quantity["properties"], "output_interval": interval}
        required = list(quantity.get("required", []))
        if quantity["properties"]["type"].get("const") in BEAM_POINT_SENSORS:
            properties = {"at": {"$ref": "#/$defs/MarkerSpec", "description": "The beam point."}} | {
                k: v for k, v in properties.items() if k not in ("beam", "arc_length")
            }
            required = ["at", *(r for r in required if r not in ("beam", "arc_length"))]
        tables.append({**quantity, "properties": properties, "required": required})
    return tables


def _compositions(defs: dict[str, Schema]) -> list[Schema]:
    """The joint tables of the API's ``add_prescribed_motion``, ``add_motor`` and ``add_prescribed_node``."""
    function = {"$ref": "#/$defs/TimeFunction"}
    body = {"type": "string", "description": "Name of the rigid body."}

    def table(kind: str, method: str, properties: Schema, required: list[str]) -> Schema:
        doc = inspect.cleandoc(getattr(Model, method).__doc__ or "").split("\n\n")[0]
        return {
            "type": "object",
            "additionalProperties": False,
            "description": " ".join(doc.split()),
            "properties": {"type": {"const": kind, "type": "string"}, **properties},
            "required": ["type", *required],
        }

    rates = {
        key: {
            "anyOf": [_file_form({"type": "number", "unit": unit}), function],
            "unit": unit,
            "description": f"The rate of {coordinate} [{unit}]: a number or a time function.",
        }
        for key, (coordinate, unit) in MOTOR_RATES.items()
    }
    node = next(v for v in defs["CoordinateSpec"]["oneOf"] if v["properties"]["of"]["const"] == "beam_node")
    node_fields = {k: v for k, v in node["properties"].items() if k != "of"}
    return [
        table(
            "prescribed_motion",
            "add_prescribed_motion",
            {"body": body, "x": function, "y": function, "z": function, "theta": function},
            ["body"],
        ),
        table("motor", "add_motor", {"body": body, **rates}, ["body"]),
        table(
            "prescribed_node", "add_prescribed_node", {**node_fields, "function": function}, [*node_fields, "function"]
        ),
    ]


def write(path: Path) -> None:
    """Writes the schema to ``path`` as indented JSON."""
    path.write_text(json.dumps(model_file_schema(), indent=2, ensure_ascii=False) + "\n", encoding="utf-8")


if __name__ == "__main__":
    write(Path(sys.argv[1]))
