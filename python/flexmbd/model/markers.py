"""Markers: the points joints, loads and sensors attach to (coordinates in m, angles in rad)."""

from __future__ import annotations

from dataclasses import dataclass

from flexmbd.model.handles import Beam, name_of


@dataclass(frozen=True)
class Ground:
    """A fixed point of the ground; ``angle`` is its reference direction."""

    position: tuple[float, float] = (0.0, 0.0)
    angle: float = 0.0


@dataclass(frozen=True)
class BodyPoint:
    """A point of a rigid body in body coordinates (origin at the centre of mass); ``angle`` is the marker's
    direction relative to the body."""

    body: str
    local: tuple[float, float] = (0.0, 0.0)
    angle: float = 0.0


@dataclass(frozen=True)
class BeamPoint:
    """The centre-line point of a beam at reference arc length s [m] from its start; its direction is the tangent."""

    beam: str
    arc_length: float

    def __init__(self, beam: str | Beam, arc_length: float) -> None:
        object.__setattr__(self, "beam", name_of(beam))
        object.__setattr__(self, "arc_length", arc_length)


Marker = Ground | BodyPoint | BeamPoint
