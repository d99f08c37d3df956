"""The state every part of ``Model`` shares: the declared items in the core's terms (its model description) and the
encoding of the API's values into the core's.

The core checks every item as it is added (names, numbers, ranges, references, the geometry); the API only
encodes, so an item is checked once, by the rules that also check model files."""

from __future__ import annotations

import functools
from typing import Any

import numpy as np

from flexmbd import _core
from flexmbd.errors import ModelError
from flexmbd.model.description import FileValueError, core_schema, in_core_terms
from flexmbd.model.handles import Beam, beam_handle
from flexmbd.model.markers import BeamPoint, BodyPoint, Ground, Marker
from flexmbd.model.time_functions import Constant, TimeFunction, UserFunction, _TimeFunction

COLLECTIONS = (
    "catenaries",
    "pantographs",
    "beams",
    "rigid_bodies",
    "joints",
    "loads",
    "springs",
    "contacts",
    "point_contacts",
    "sensors",
)
"""The collections of the core's model description, in the order the core builds them."""


def plain(value: Any) -> Any:
    """``value`` as the plain data the core reads: arrays and tuples become lists, numpy scalars Python numbers."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, list | tuple):
        return [plain(v) for v in value]
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    return value


def marker(m: Marker | Any) -> Any:
    """The core's description of a marker (anything else is passed on for the core to refuse)."""
    if isinstance(m, Ground):
        return {"ground": plain(m.position), "angle": plain(m.angle)}
    if isinstance(m, BodyPoint):
        return {"body": str(m.body), "local": plain(m.local), "angle": plain(m.angle)}
    if isinstance(m, BeamPoint):
        return {"beam": m.beam, "arc_length": plain(m.arc_length)}
    return plain(m)


def function(f: TimeFunction | UserFunction | float | None) -> Any:
    """The core's description of a time function; None is f(t) = 1 and a number a constant."""
    if f is None:
        f = Constant(1.0)
    elif isinstance(f, int | float) and not isinstance(f, bool):
        f = Constant(float(f))
    if isinstance(f, _TimeFunction):
        return plain(f.to_spec())
    if callable(f):
        return {"kind": "callable", "function": f}  # numbered when the model is checked or assembled
    return plain(f)


def numbered(value: Any, callables: list[Any]) -> Any:
    """``value`` (a model description) with each Python callable time function ``{"kind": "callable", "function": f}``
    replaced by ``{"kind": "callable", "index": i}``, f appended to ``callables`` as number i."""
    if isinstance(value, dict):
        if value.get("kind") == "callable" and "function" in value:
            callables.append(value["function"])
            return {"kind": "callable", "index": len(callables) - 1}
        return {k: numbered(v, callables) for k, v in value.items()}
    if isinstance(value, list):
        return [numbered(v, callables) for v in value]
    return value


@functools.cache
def default_gravity() -> tuple[float, float]:
    """The core's default gravity [m/s²], from its model description's schema."""
    x, y = core_schema()["properties"]["gravity"]["default"]
    return (float(x), float(y))


class Declarations:
    """Declared items (SI units) as the core's model description of ``dimension`` 2 (planar) or 3 (spatial); gravity
    [m/s²] (None: the core's default)."""

    def __init__(self, gravity: Any = None, dimension: int = 2) -> None:
        self.dimension = dimension
        self.gravity = plain(default_gravity() if gravity is None else gravity)
        self.items: dict[str, list[dict[str, Any]]] = {c: [] for c in COLLECTIONS}
        self.beams: dict[str, Beam] = {}
        self._system: _core.System | None = None
        self._check(self.to_spec())

    @property
    def rigid_bodies(self) -> dict[str, dict[str, Any]]:
        """The rigid bodies by name, as the core reads them (SI units)."""
        return {b["name"]: b for b in self.items["rigid_bodies"]}

    def to_spec(self) -> dict[str, Any]:
        """The model as plain data: the core's model description (SI units)."""
        dimension = {} if self.dimension == 2 else {"dimension": self.dimension}
        return {**dimension, "gravity": self.gravity, **self.items}

    def _check(self, spec: dict[str, Any]) -> None:
        """Has the core check ``spec``; raises ``ModelError`` naming the item and its field."""
        callables: list[Any] = []
        _core.System.check(numbered(spec, callables), callables)

    def _add(self, collection: str, item: dict[str, Any]) -> dict[str, Any]:
        """Adds ``item`` to ``collection`` once the core has checked the model with it (the compiled system is then
        out of date)."""
        try:
            item = dict(in_core_terms(item, core_schema()["properties"][collection]["items"]))
        except FileValueError as e:
            where = ".".join(map(str, e.path))
            name = item.get("name") if isinstance(item, dict) else None
            raise ModelError(
                f"model item {name!r}, parameter {where!r}: {e}", item=name, parameter=where, reason=str(e)
            ) from None
        spec = self.to_spec()
        spec[collection] = [*spec[collection], item]
        self._check(spec)
        self.items[collection].append(item)
        self._system = None
        if collection == "beams":
            self.beams[item["name"]] = beam_handle(item, self.dimension)
        if collection == "catenaries":
            for beam in _core.expand_catenary(item)["beams"]:
                self.beams[beam["name"]] = beam_handle(beam)
        return item

    def add_described(self, collection: str, item: dict[str, Any]) -> None:
        """Adds an item given in the core's terms, its model description (SI units; the schema:
        ``flexmbd._core.model_schema()``), to ``collection`` ("beams", "joints", …); ``ModelError`` naming the item
        and its field if the core refuses it. Model files and ``Model.from_dict`` declare their items so."""
        if collection not in self.items:
            raise ModelError(f"no collection {collection!r} in a model; the collections are {', '.join(COLLECTIONS)}")
        self._add(collection, plain(item))
