"""Friction laws and obstacles as plain data, for sliding joints and contacts (SI units: m, rad, m/s)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from flexmbd.errors import ModelError
from flexmbd.model.markers import Marker


@dataclass(frozen=True)
class Friction:
    """Coulomb friction μ, regularized below the sliding speed v_ε [m/s]: the friction force is
    μ|N|·w/√(w² + v_ε²) against the sliding speed w, fully developed once |w| ≫ v_ε and viscous below it (so a
    "stuck" contact creeps at a speed of about v_ε·F_t/(μ|N|)). The default v_ε = 1 mm/s suits belts, cables and
    strips; choose it well below the sliding speeds that matter."""

    coefficient: float
    regularization_velocity: float | None = None  # None: the core's default, 1 mm/s

    def to_spec(self, owner: str) -> dict[str, float]:
        """The core's description, checked."""
        mu, v = self.coefficient, self.regularization_velocity
        if not (isinstance(mu, int | float) and math.isfinite(mu) and mu >= 0):
            raise ModelError(f"{owner}: friction coefficient = {mu!r} must be a finite number ≥ 0")
        spec = {"coefficient": float(mu)}
        if v is not None:
            if not (isinstance(v, int | float) and math.isfinite(v) and v > 0):
                raise ModelError(f"{owner}: friction regularization_velocity = {v!r} must be a positive speed [m/s]")
            spec["regularization_velocity"] = float(v)
        return spec


def friction_spec(owner: str, friction: Friction | float | None) -> dict[str, Any] | None:
    """The core's description of ``friction``: None (frictionless), a coefficient μ, or a :class:`Friction`."""
    if friction is None:
        return None
    if isinstance(friction, int | float) and not isinstance(friction, bool):
        friction = Friction(float(friction))
    if not isinstance(friction, Friction):
        raise ModelError(f"{owner}: friction = {friction!r} must be None, a coefficient μ or a Friction(μ, v_ε)")
    return friction.to_spec(owner)


@dataclass(frozen=True)
class Circle:
    """A rigid circle of radius [m] about the point of ``marker`` (on the ground or a rigid body): a roller, a pulley,
    a pin; radius 0 is a point."""

    marker: Marker
    radius: float


@dataclass(frozen=True)
class Line:
    """A rigid straight line through the point of ``marker`` (on the ground or a rigid body) at ``angle`` [rad] from
    the marker's direction: a flat, a stop, a wall. The solid lies on the line's right; the beam is kept on its
    left."""

    marker: Marker
    angle: float = 0.0


Obstacle = Circle | Line
