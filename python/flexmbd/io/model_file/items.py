"""A model file's items in the core's terms. Each ``[KIND.NAME]`` table is the core's item of that kind, named by
its key (schema/model-description.schema.json; docs/model_files.md), with the file's short forms:

- a quantity may be a string with its unit ("1 mm"), wherever the core's schema gives the number a unit;
- a beam marker may give ``arc_length = "start"`` or ``"end"``, or ``element`` and ``xi`` ∈ [0, 1];
- a time function may be a string (an expression in t) or a number (a constant); friction a number (μ);
- a catenary's wires, like a beam, name their ``section`` and ``material`` tables;
- a beam names its ``section`` and ``material`` tables, and takes ``axial_points``, ``bending_points``,
  ``velocity = [vx, vy]``, ``angular_velocity``, ``about`` or ``node_velocities`` as ``add_beam`` does;
- a sensor's fields are those of the quantity it records, a beam point's sensor takes ``at = {beam, arc_length}``;
- the joint types ``prescribed_node``, ``prescribed_motion`` and ``motor`` are the API's ``add_prescribed_node``,
  ``add_prescribed_motion`` and ``add_motor``.

Everything else is the core's: its names, defaults, ranges and checks, and its errors, located here at the file's
field (``FileValueError``)."""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from typing import Any

from flexmbd.errors import ModelError
from flexmbd.model.bodies import beam_velocity
from flexmbd.model.connections import MOTOR_RATES
from flexmbd.model.description import FieldPath, FileValueError, ShortForm, definition, in_core_terms
from flexmbd.model.model import Model
from flexmbd.model.sections import Material, Section
from flexmbd.units import BY_UNIT, shown, to_si

ITEMS = {
    "catenary": ("catenaries", "CatenarySpec"),
    "pantograph": ("pantographs", "PantographSpec"),
    "beam": ("beams", "BeamSpec"),
    "rigid_body": ("rigid_bodies", "RigidBodySpec"),
    "joint": ("joints", "JointSpec"),
    "load": ("loads", "LoadSpec"),
    "spring": ("springs", "SpringSpec"),
    "contact": ("contacts", "ContactSpec"),
    "point_contact": ("point_contacts", "PointContactSpec"),
    "sensor": ("sensors", "SensorSpec"),
}
"""Each kind of table: the core's collection and item type, in the order the core builds them."""

BEAM_POINT_SENSORS = tuple(
    q["properties"]["type"]["const"]
    for q in definition("SensorQuantity")["oneOf"]
    if {"beam", "arc_length"} <= set(q["properties"])
)
"""The core's sensors at a beam point (``beam``, ``arc_length``), which a file's table gives as ``at``."""
BEAM_FORMS = {"axial_points": ("integration", "axial_points"), "bending_points": ("integration", "bending_points")}
BEAM_VELOCITY = {
    "velocity": "translation",
    "angular_velocity": "angular",
    "about": "about",
    "node_velocities": "values",
}
COMPOSITIONS = ("prescribed_motion", "motor", "prescribed_node")
"""The joint types of the API's that declare one or more of the core's drivers."""


class Moves:
    """Where the fields of a core item come from in its table: core path prefixes moved from file paths."""

    def __init__(self, moves: Mapping[FieldPath, FieldPath] | None = None) -> None:
        self.moves = {("name",): (), **(moves or {})}  # the name is the table's key

    def file_path(self, core_path: FieldPath) -> FieldPath:
        """The table's field that the core's field ``core_path`` was written as."""
        for n in range(len(core_path), 0, -1):
            if core_path[:n] in self.moves:
                return (*self.moves[core_path[:n]], *core_path[n:])
        return core_path


def declare(
    model: Model,
    kind: str,
    name: str,
    table: dict[str, Any],
    sections: Mapping[str, Section],
    materials: Mapping[str, Material],
) -> None:
    """Adds the table ``[kind.name]`` to ``model``; ``FileValueError`` at the table's field at fault."""
    forms = short_forms(model)
    if kind == "joint" and table.get("type") in ("prescribed_motion", "motor"):
        _composition(model, name, table, forms)
        return
    collection, item_type = ITEMS[kind]
    item, moves = _core_item(kind, name, table, sections, materials, forms["MarkerSpec"])
    try:
        model.add_described(collection, in_core_terms(item, {"$ref": f"#/$defs/{item_type}"}, forms))
    except FileValueError as e:
        raise FileValueError(moves.file_path(e.path), str(e)) from None
    except ModelError as e:
        raise FileValueError(moves.file_path(_path(e.parameter)), e.reason or str(e)) from None


def short_forms(model: Model) -> dict[str, ShortForm]:
    """The file's short forms, by the core type they stand for."""
    return {"MarkerSpec": lambda v, p: _marker(model, v, p), "TimeFunction": _time_function, "Friction": _friction}


def _core_item(
    kind: str,
    name: str,
    table: dict[str, Any],
    sections: Mapping[str, Section],
    materials: Mapping[str, Material],
    marker: ShortForm,
) -> tuple[dict[str, Any], Moves]:
    if kind == "beam":
        return _beam(name, table, sections, materials)
    if kind == "catenary":
        return _catenary(name, table, sections, materials)
    if kind == "sensor":
        return _sensor(name, table, marker)
    if kind == "joint" and table.get("type") == "prescribed_node":
        coordinate: dict[str, Any] = {"of": "beam_node"}
        coordinate |= {k: table[k] for k in ("beam", "node", "coordinate") if k in table}
        rest = {k: v for k, v in table.items() if k not in ("type", "beam", "node", "coordinate")}
        moves: dict[FieldPath, FieldPath] = {("coordinate",): ()}
        moves |= {("coordinate", k): (k,) for k in ("beam", "node", "coordinate")}
        return {"type": "prescribed", "name": name, "coordinate": coordinate, **rest}, Moves(moves)
    return {"name": name, **table}, Moves()


def _beam(
    name: str, table: dict[str, Any], sections: Mapping[str, Section], materials: Mapping[str, Material]
) -> tuple[dict[str, Any], Moves]:
    item: dict[str, Any] = {"name": name}
    moves: dict[FieldPath, FieldPath] = {}
    velocity: dict[str, Any] = {}
    for key, value in table.items():
        if key == "section" and isinstance(value, str):
            item["section"] = _named(sections, "section", value).to_spec()
        elif key == "material" and isinstance(value, str):
            material = _named(materials, "material", value)
            item |= {"material": value, "youngs_modulus": material.youngs_modulus, "density": material.density}
            moves |= {("youngs_modulus",): ("material",), ("density",): ("material",)}
        elif key in BEAM_FORMS:
            item.setdefault("integration", {})[BEAM_FORMS[key][1]] = value
            moves[BEAM_FORMS[key]] = (key,)
        elif key in BEAM_VELOCITY and not (key == "velocity" and isinstance(value, dict)):
            velocity[key] = value
            moves[("velocity", BEAM_VELOCITY[key])] = (key,)
        else:
            item[key] = value
    if velocity:
        try:
            item["velocity"] = beam_velocity(
                velocity.get("velocity", (0.0, 0.0)),
                velocity.get("angular_velocity", 0.0),
                velocity.get("about"),
                velocity.get("node_velocities"),
            )
        except ValueError as e:
            raise FileValueError((next(iter(velocity)),), str(e)) from None
    return item, Moves(moves)


def _catenary(
    name: str, table: dict[str, Any], sections: Mapping[str, Section], materials: Mapping[str, Material]
) -> tuple[dict[str, Any], Moves]:
    """A catenary's table: each wire may name its ``section`` and ``material`` tables."""
    item: dict[str, Any] = {"name": name, **table}
    moves: dict[FieldPath, FieldPath] = {}
    for wire in ("contact_wire", "messenger"):
        given = table.get(wire)
        if not isinstance(given, dict):
            continue
        spec = dict(given)
        if isinstance(spec.get("section"), str):
            try:
                spec["section"] = _named(sections, "section", spec["section"]).to_spec()
            except FileValueError as e:
                raise FileValueError((wire, *e.path), str(e)) from None
        if isinstance(spec.get("material"), str):
            try:
                material = _named(materials, "material", spec.pop("material"))
            except FileValueError as e:
                raise FileValueError((wire, *e.path), str(e)) from None
            spec |= {"youngs_modulus": material.youngs_modulus, "density": material.density}
            moves |= {(wire, "youngs_modulus"): (wire, "material"), (wire, "density"): (wire, "material")}
        item[wire] = spec
    return item, Moves(moves)


def _named(tables: Mapping[str, Any], kind: str, name: str) -> Any:
    if name not in tables:
        defined = ", ".join(map(shown, sorted(tables))) or "none"
        raise FileValueError((kind,), f"no {kind} named {shown(name)}; defined: {defined} (add a [{kind}.NAME] table)")
    return tables[name]


def _sensor(name: str, table: dict[str, Any], marker: ShortForm) -> tuple[dict[str, Any], Moves]:
    quantity = {k: v for k, v in table.items() if k != "output_interval"}
    moves: dict[FieldPath, FieldPath] = {("quantity",): ()}
    if quantity.get("type") in BEAM_POINT_SENSORS and "at" in quantity:
        at = marker(quantity.pop("at"), ("at",))
        if not isinstance(at, dict) or "beam" not in at:
            raise FileValueError(
                ("at",), f"a {quantity['type']} sensor is at a beam point: at = {{ beam = NAME, arc_length = s }}"
            )
        quantity |= {k: v for k, v in at.items()}
        moves |= {("quantity", k): ("at", k) for k in at} | {("quantity", "arc_length"): ("at",)}
    item = {"name": name, "quantity": quantity}
    if "output_interval" in table:
        item["output_interval"] = table["output_interval"]
    return item, Moves(moves)


def _composition(model: Model, name: str, table: dict[str, Any], forms: dict[str, ShortForm]) -> None:
    """A ``prescribed_motion`` or ``motor`` table, declared through the API (one driver per coordinate)."""
    motor = table["type"] == "motor"
    functions = tuple(MOTOR_RATES) if motor else ("x", "y", "z", "theta")
    unknown = sorted(set(table) - {"type", "body", *functions})
    if unknown:
        allowed = ", ".join(("type", "body", *functions))
        raise FileValueError((unknown[0],), f"unknown field {shown(unknown[0])}; the fields allowed here are {allowed}")
    given: dict[str, Any] = {}
    for key in functions:
        value = table.get(key)
        if motor and isinstance(value, str):
            try:
                value = to_si(value, BY_UNIT[MOTOR_RATES[key][1]])
            except ValueError as e:
                raise FileValueError((key,), str(e)) from None
        given[key] = (
            in_core_terms(value, {"$ref": "#/$defs/TimeFunction"}, forms, (key,))
            if isinstance(value, dict | str)
            else value
        )
    add: Callable[..., Any] = model.add_motor if motor else model.add_prescribed_motion
    try:
        add(name, table.get("body"), **given)
    except ModelError as e:
        driven = str(e.item or "").removeprefix(f"{name}.")
        field = next((k for k in functions if (MOTOR_RATES[k][0] if motor else k) == driven), None)
        path = _path(e.parameter)
        at = (field, *path[1:]) if field and path[:1] == ("function",) else path
        raise FileValueError(at, e.reason or str(e)) from None


def _marker(model: Model, value: Any, path: FieldPath) -> Any:
    """A beam marker's ``s`` (the arc length's short name), ``"start"``/``"end"`` or ``element``/``xi``, as its
    ``arc_length``."""
    if not isinstance(value, dict) or "beam" not in value:
        return value
    value = dict(value)
    if "s" in value and "arc_length" not in value:
        value["arc_length"] = value.pop("s")
    beam = model.beams.get(value["beam"]) if isinstance(value["beam"], str) else None
    if beam is None:
        if "element" in value or value.get("arc_length") in ("start", "end"):
            defined = ", ".join(map(shown, sorted(model.beams))) or "none"
            raise FileValueError((*path, "beam"), f"no beam named {shown(value['beam'])}; defined: {defined}")
        return value  # the core names the beam it does not know
    if "element" in value or "xi" in value:
        if "arc_length" in value:
            raise FileValueError(path, "a beam marker takes arc_length or element and xi, not both")
        element, xi = value.pop("element", None), value.pop("xi", None)
        if not isinstance(element, int) or isinstance(element, bool) or not 0 <= element < beam.elements:
            raise FileValueError(
                (*path, "element"),
                f"element = {shown(element)} is not allowed; beam {shown(beam.name)} has elements 0 … "
                f"{beam.elements - 1}",
            )
        if not isinstance(xi, int | float) or isinstance(xi, bool) or not 0.0 <= xi <= 1.0:
            raise FileValueError((*path, "xi"), f"xi = {shown(xi)} is not allowed; it must be a number from 0 to 1")
        value["arc_length"] = beam.geometry.arc_length(element, float(xi))
    if value.get("arc_length") in ("start", "end"):
        value["arc_length"] = 0.0 if value["arc_length"] == "start" else beam.length
    return value


def _time_function(value: Any, path: FieldPath) -> Any:
    """A string is an expression in t, a number a constant."""
    if isinstance(value, str):
        return {"kind": "expression", "text": value}
    if isinstance(value, int | float) and not isinstance(value, bool):
        return {"kind": "constant", "value": value}
    return value


def _friction(value: Any, path: FieldPath) -> Any:
    """A number is the coefficient μ."""
    if isinstance(value, int | float) and not isinstance(value, bool):
        return {"coefficient": value}
    return value


def _path(parameter: str | None) -> FieldPath:
    """The path of a core error's ``parameter`` (``quantity.fibre``, ``points[2]``)."""
    parts: list[str | int] = []
    for key, index in re.findall(r"([^.\[\]]+)|\[(\d+)\]", parameter or ""):
        parts.append(int(index) if index else key)
    return tuple(parts)
