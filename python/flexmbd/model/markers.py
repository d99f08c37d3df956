"""Markers: the points joints, loads and sensors attach to (coordinates in m, angles in rad)."""

from __future__ import annotations

from dataclasses import dataclass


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


Marker = Ground | BodyPoint | BeamPoint
