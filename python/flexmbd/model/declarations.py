"""The state every part of ``Model`` shares: the declared items, their names, the record of the ``add_*`` calls
(for model files) and the markers in the core's terms."""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Any, TypeVar

from flexmbd import _core
from flexmbd.errors import ModelError
from flexmbd.model import checks
from flexmbd.model.handles import Beam
from flexmbd.model.markers import BeamPoint, BodyPoint, Ground, Marker

_Method = TypeVar("_Method", bound=Callable[..., Any])


def declared(method: _Method) -> _Method:
    """Records a successful ``add_*`` call, so the model can be written to a file and rebuilt exactly; a new item
    makes the compiled system out of date."""

    @functools.wraps(method)
    def record(self: Declarations, *args: Any, **kwargs: Any) -> Any:
        out = method(self, *args, **kwargs)
        # a beam handle is recorded by its name (its geometry is the core's); every other value as given
        plain = [a.name if isinstance(a, Beam) else a for a in args]
        named = {k: v.name if isinstance(v, Beam) else v for k, v in kwargs.items()}
        self._declarations.append((method.__name__, plain, named))
        self._system = None
        return out

    return record  # type: ignore[return-value]


class Declarations:
    """Declared items (SI units) and their names; gravity [m/s²]."""

    def __init__(self, gravity: tuple[float, float]) -> None:
        self.gravity = gravity
        self.beams: dict[str, Beam] = {}
        self._beam_options: dict[str, dict[str, Any]] = {}
        self.rigid_bodies: dict[str, dict[str, Any]] = {}
        self._joints: list[dict[str, Any]] = []
        self._loads: list[dict[str, Any]] = []
        self._springs: list[dict[str, Any]] = []
        self._contacts: list[dict[str, Any]] = []
        self._sensors: list[dict[str, Any]] = []
        self._names: set[str] = set()
        self._declarations: list[tuple[str, list[Any], dict[str, Any]]] = []
        self._system: _core.System | None = None

    def _claim(self, kind: str, name: str) -> str:
        checks.name(kind, name)
        if name in self._names:
            raise ModelError(f"{kind} '{name}': the name is already used in this model; names must be unique")
        self._names.add(name)
        return name

    def _beam(self, owner: str, beam: str | Beam) -> Beam:
        name = beam.name if isinstance(beam, Beam) else beam
        if name not in self.beams:
            raise ModelError(f"{owner}: no beam named {name!r}; known: {sorted(self.beams)}")
        return self.beams[name]

    def _marker(self, item: str, owner: str, marker: Marker) -> dict[str, Any]:
        """The core's description of a marker of item ``item`` (``owner`` says what it is, for messages), checked
        against the items declared so far."""
        if isinstance(marker, Ground):
            return {
                "on": "ground",
                "position": list(checks.vector(owner, "position", marker.position)),
                "angle": checks.number(owner, "angle", marker.angle),
            }
        if isinstance(marker, BodyPoint):
            if marker.body not in self.rigid_bodies:
                raise ModelError(f"{owner}: no rigid body named '{marker.body}'; known: {sorted(self.rigid_bodies)}")
            return {
                "on": "body",
                "body": str(marker.body),
                "local": list(checks.vector(owner, "local", marker.local)),
                "angle": checks.number(owner, "angle", marker.angle),
            }
        if isinstance(marker, BeamPoint):
            beam = self._beam(owner, marker.beam)
            s = checks.number(owner, "arc_length", marker.arc_length)
            beam.geometry.locate(item, "arc_length", s)
            return {"on": "beam", "beam": beam.name, "arc_length": s}
        raise ModelError(f"{owner}: {marker!r} is not a marker (Ground, BodyPoint or BeamPoint)")
