"""What the ``add_*`` methods return: a handle that says what the item is and works wherever its name does."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from flexmbd import _core
from flexmbd.model.sections import Material, Section

Vector = tuple[float, ...]


class Handle(str):
    """The name of a declared item, typed by what the item is."""

    __slots__ = ()

    def __repr__(self) -> str:
        return f"{type(self).__name__}({str.__repr__(self)})"


class RigidBody(Handle):
    """A rigid body."""

    __slots__ = ()


class Joint(Handle):
    """A joint or a driver."""

    __slots__ = ()


class Load(Handle):
    """A force, moment or distributed load."""

    __slots__ = ()


class Spring(Handle):
    """A translational or torsion spring–damper."""

    __slots__ = ()


class Contact(Handle):
    """A beam–obstacle contact."""

    __slots__ = ()


class Sensor(Handle):
    """A sensor."""

    __slots__ = ()


@dataclass(frozen=True)
class Beam:
    """A declared beam: its path ``points`` (points [m], arcs, smooth curves in the core's terms), section,
    material and the core's meshing of it (segments, corners, arc length → element)."""

    name: str
    points: tuple[Any, ...]
    section: Section
    material: Material
    geometry: _core.BeamGeometry = field(repr=False, compare=False)

    def __str__(self) -> str:
        return self.name

    @property
    def length(self) -> float:
        """Length [m] along the path."""
        return self.geometry.length

    @property
    def elements(self) -> int:
        """Number of elements along the whole beam."""
        return self.geometry.elements

    @property
    def segments(self) -> list[tuple[float, float, int]]:
        """The segments (straight lines, arcs, smooth curves): (start arc length [m], length [m], elements)."""
        return self.geometry.segments

    def position(self, arc_length: float) -> Vector:
        """Start position [m] of the centre-line point at arc length s [m]: (x, y), in a spatial model (x, y, z)."""
        return tuple(self.geometry.position(float(arc_length)))


def name_of(item: str | Beam) -> str:
    """The name of an item given by its handle or its name."""
    return item.name if isinstance(item, Beam) else str(item)


def beam_handle(item: dict[str, Any], dimension: int = 2) -> Beam:
    """The handle of the beam the core's description ``item`` declares in a model of ``dimension`` (SI units)."""
    material = Material(
        youngs_modulus=item["youngs_modulus"], density=item["density"], name=item.get("material") or "material"
    )
    return Beam(
        item["name"], tuple(item["points"]), Section(**item["section"]), material, _core.BeamGeometry(item, dimension)
    )
