"""Markers: the points joints, loads and sensors attach to (coordinates in m, angles in rad). A marker's frame is the
ground's or its body's turned by ``angle``: θ about z, or in a spatial model a rotation vector (φx, φy, φz), a turn
by |φ| about φ/|φ|; a spatial revolute joint turns about its first marker's z axis."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from flexmbd.model.handles import Beam, name_of


@dataclass(frozen=True)
class Ground:
    """A fixed point of the ground, (x, y) or (x, y, z) [m]; ``angle`` turns its frame [rad]."""

    position: Sequence[float] = (0.0, 0.0)
    angle: float | Sequence[float] = 0.0


@dataclass(frozen=True)
class BodyPoint:
    """A point of a rigid body in body coordinates [m] (origin at the centre of mass), (x, y) or (x, y, z); ``angle``
    turns the marker's frame from the body's [rad]."""

    body: str
    local: Sequence[float] = (0.0, 0.0)
    angle: float | Sequence[float] = 0.0


@dataclass(frozen=True)
class BeamPoint:
    """The centre-line point of a beam at reference arc length s [m] from its start; its direction is the tangent."""

    beam: str
    arc_length: float

    def __init__(self, beam: str | Beam, arc_length: float) -> None:
        object.__setattr__(self, "beam", name_of(beam))
        object.__setattr__(self, "arc_length", arc_length)


Marker = Ground | BodyPoint | BeamPoint
