"""Declaring beams and rigid bodies (SI units: m, kg, kg·m², rad, s)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike

from flexmbd import _core
from flexmbd.errors import ModelError
from flexmbd.model import checks
from flexmbd.model.declarations import Declarations, declared
from flexmbd.model.handles import Beam, RigidBody
from flexmbd.model.sections import Material, Section


def _beam_velocity(
    owner: str,
    points: tuple[tuple[float, float], ...],
    velocity: Sequence[float],
    angular_velocity: float,
    about: Sequence[float] | None,
    node_velocities: ArrayLike | None,
) -> dict[str, Any] | None:
    """The core's description of a beam's initial velocity (None: at rest)."""
    v = checks.vector(owner, "velocity", velocity)
    w = checks.number(owner, "angular_velocity", angular_velocity)
    if node_velocities is not None:
        if v != (0.0, 0.0) or w != 0.0 or about is not None:
            raise ModelError(
                f"{owner}: give node_velocities or velocity/angular_velocity/about for the initial velocity, not both"
            )
        rows = np.asarray(node_velocities, dtype=float)
        if rows.ndim != 2 or rows.shape[1] != 4:
            raise ModelError(
                f"{owner}: parameter 'node_velocities' must have one row (ẋ, ẏ, ẋ′, ẏ′) per node, got an array "
                f"of shape {rows.shape}"
            )
        return {"kind": "nodes", "values": rows.tolist()}
    if v == (0.0, 0.0) and w == 0.0:
        return None
    centre = points[0] if about is None else checks.vector(owner, "about", about)
    return {"kind": "rigid_body", "translation": list(v), "angular": w, "about": list(centre)}


class Bodies(Declarations):
    """The ``add_beam`` and ``add_rigid_body`` declarations."""

    @declared
    def add_beam(
        self,
        name: str,
        points: Sequence[Sequence[float]],
        elements: int,
        section: Section,
        material: Material,
        *,
        damping_beta: float = 0.0,
        axial_strain: Literal["engineering", "green"] = "engineering",
        curvature: Literal["material", "geometric"] = "material",
        axial_points: int = 3,
        bending_points: int = 3,
        velocity: Sequence[float] = (0.0, 0.0),
        angular_velocity: float = 0.0,
        about: Sequence[float] | None = None,
        node_velocities: ArrayLike | None = None,
        prestrain: float = 0.0,
        natural_length: float | None = None,
    ) -> Beam:
        """Adds a beam along the polyline ``points`` [m] meshed into ``elements`` ANCF elements in all (distributed
        over the straight segments by length, at least one each; at a corner the segments are welded). Markers
        address its points by the reference arc length s [m] from the first point. ``damping_beta`` [s] is
        stiffness-proportional (Kelvin–Voigt) damping, σ_d = β E ε̇. ``axial_strain``: ε = |r′| − 1 or Green
        ½(r′·r′ − 1); ``curvature``: (r′ × r″)/|r′|² (material) or /|r′|³ (geometric); Gauss points for the axial
        and bending terms.

        Initial velocity (default: at rest): the rigid motion with ``velocity`` (vx, vy) [m/s] of the point
        ``about`` [m] (default: the first point) and ``angular_velocity`` ω [rad/s], ṙ = v + ω ẑ × (r − about); or
        ``node_velocities``, one row (ẋ, ẏ, ẋ′, ẏ′) [m/s, m/s, 1/s, 1/s] per node of the mesh (a corner's node
        once for each segment it ends or starts). The start-up projects the velocities onto the joints and drivers (and
        warns when it had to change them much): give the motion of the mechanism at t = 0.

        Pre-tension: ``prestrain`` ε_p [–] is the axial strain the mesh's shape already has (a tensioned wire or
        belt: N = EA ε_p before it moves), or give the ``natural_length`` L₀ [m] of the beam whose mesh is L long:
        ε_p = L/L₀ − 1 (``axial_strain="green"``: ½((L/L₀)² − 1)). A static solve then gives the sag."""
        self._claim("beam", name)
        owner = f"beam '{name}'"
        if not isinstance(section, Section):
            raise ModelError(f"{owner}: parameter 'section' must be a Section, got {section!r}")
        if not isinstance(material, Material):
            raise ModelError(f"{owner}: parameter 'material' must be a Material, got {material!r}")
        pts = tuple(checks.vector(owner, f"points[{i}]", p) for i, p in enumerate(points))
        if not isinstance(elements, int) or isinstance(elements, bool) or elements < 0:
            raise ModelError(
                f"{owner}: parameter 'elements' = {elements!r} must be an integer ≥ {max(1, len(pts) - 1)} "
                "(at least one element per segment)"
            )
        _core.check_elements(name, float(elements + sum(b.elements for b in self.beams.values())))
        checks.choice(owner, "axial_strain", axial_strain, ("engineering", "green"))
        checks.choice(owner, "curvature", curvature, ("material", "geometric"))
        beam = Beam(name, pts, section, material, _core.BeamGeometry(name, [list(p) for p in pts], elements))
        initial = _beam_velocity(owner, pts, velocity, angular_velocity, about, node_velocities)
        natural = None if natural_length is None else checks.number(owner, "natural_length", natural_length)
        self.beams[name] = beam
        self._beam_options[name] = {
            "velocity": initial,
            "prestrain": checks.number(owner, "prestrain", prestrain),
            "natural_length": natural,
            "damping_beta": checks.number(owner, "damping_beta", damping_beta, minimum=0.0),
            "axial_strain": axial_strain,
            "curvature": curvature,
            "integration": {"axial_points": axial_points, "bending_points": bending_points},
        }
        return beam

    @declared
    def add_rigid_body(
        self,
        name: str,
        mass: float,
        inertia: float,
        position: Sequence[float],
        *,
        angle: float = 0.0,
        velocity: Sequence[float] = (0.0, 0.0, 0.0),
    ) -> RigidBody:
        """Adds a rigid body of mass m [kg] and inertia J [kg·m²] about its centre of mass at ``position`` [m],
        orientation ``angle`` [rad], initial velocity (vx, vy, ω) [m/s, m/s, rad/s]. J may be 0 for a body that
        cannot turn (on a prismatic joint, or welded)."""
        self._claim("rigid body", name)
        owner = f"rigid body '{name}'"
        vel = [checks.number(owner, f"velocity[{i}]", v) for i, v in enumerate(velocity)]
        if len(vel) != 3:
            raise ModelError(f"{owner}: parameter 'velocity' must have three entries (vx, vy, ω)")
        self.rigid_bodies[name] = {
            "name": name,
            "mass": checks.number(owner, "mass", mass),
            "inertia": checks.number(owner, "inertia", inertia),
            "position": list(checks.vector(owner, "position", position)),
            "angle": checks.number(owner, "angle", angle),
            "velocity": vel,
        }
        return RigidBody(name)
