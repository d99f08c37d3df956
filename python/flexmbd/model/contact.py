"""Friction laws and obstacles as plain data, for sliding joints and contacts (SI units: m, rad, m/s)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from flexmbd.model.handles import Beam
from flexmbd.model.markers import Marker


@dataclass(frozen=True)
class Friction:
    """Coulomb friction μ, regularized below the sliding speed v_ε [m/s]: the friction force is
    μ|N|·w/√(w² + v_ε²) against the sliding speed w, fully developed once |w| ≫ v_ε and viscous below it (so a
    "stuck" contact creeps at a speed of about v_ε·F_t/(μ|N|)). The default v_ε = 1 mm/s suits belts, cables and
    strips; choose it well below the sliding speeds that matter."""

    coefficient: float
    regularization_velocity: float | None = None  # None: the core's default, 1 mm/s

    def to_spec(self) -> dict[str, Any]:
        """The core's description."""
        spec = {"coefficient": self.coefficient}
        return (
            spec
            if self.regularization_velocity is None
            else spec | {"regularization_velocity": self.regularization_velocity}
        )


def friction_spec(friction: Friction | float | None) -> Any:
    """The core's description of ``friction``: None (frictionless), a coefficient μ, or a :class:`Friction`."""
    return (
        friction.to_spec()
        if isinstance(friction, Friction)
        else None
        if friction is None
        else {"coefficient": friction}
    )


@dataclass(frozen=True)
class Circle:
    """A rigid circle of radius [m] about the point of ``at`` (on the ground or a rigid body): a roller, a pulley,
    a pin; radius 0 is a point. In a spatial model the solid cylinder of that section about the marker's z axis (a
    guide, a drum, a bar), ``length`` [m] long centred on the marker's point (None: unbounded)."""

    at: Marker
    radius: float
    length: float | None = None


@dataclass(frozen=True)
class Line:
    """A rigid straight line through the point of ``at`` (on the ground or a rigid body) at ``angle`` [rad] from
    the marker's direction: a flat, a stop, a wall. The solid lies on the line's right; the beam is kept on its
    left. In a spatial model the plane through that line and the marker's z axis (a floor, a wall)."""

    at: Marker
    angle: float = 0.0


@dataclass(frozen=True)
class BeamSurface:
    """The surface of a beam, ``offset`` [m] from its centre line (None: its section's outer fibre): another beam,
    or the contact's own (self-contact: a cable's upper run on its lower run, a strip folded onto itself). Each
    point of the contact's beam presses on the nearest point of this surface, which takes the opposite force
    there; the beam's ends are rounded. In self-contact each point meets the part of the beam that begins
    π(h + h_o)/2 beyond it (the arc of a fold whose runs just touch), so each pair of touching points counts once."""

    beam: str | Beam
    offset: float | None = None


Obstacle = Circle | Line | BeamSurface
