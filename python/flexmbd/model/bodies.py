"""Declaring beams and rigid bodies (SI units: m, kg, kg·m², rad, s)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike

from flexmbd.errors import ModelError
from flexmbd.model.declarations import Declarations, plain
from flexmbd.model.handles import Beam, RigidBody
from flexmbd.model.paths import PathItem
from flexmbd.model.sections import Material, Section


def beam_velocity(
    velocity: Sequence[float],
    angular_velocity: float | Sequence[float],
    about: Sequence[float] | None,
    node_velocities: ArrayLike | None,
) -> dict[str, Any] | None:
    """The core's description of a beam's initial velocity (None: at rest): the rigid motion with ``velocity`` [m/s]
    of the point ``about`` [m] (default: the beam's first point) and ``angular_velocity`` [rad/s], or
    ``node_velocities``; ``ValueError`` when both are given."""
    at_rest = not np.any(velocity) and not np.any(angular_velocity)
    if node_velocities is not None:
        if not at_rest or about is not None:
            raise ValueError(
                "give node_velocities or velocity/angular_velocity/about for the initial velocity, not both"
            )
        return {"kind": "nodes", "values": plain(np.asarray(node_velocities))}
    if about is None and at_rest:
        return None
    return {
        "kind": "rigid_body",
        "translation": plain(velocity),
        "angular": plain(angular_velocity),
        "about": plain(about),
    }


class Bodies(Declarations):
    """The ``add_beam`` and ``add_rigid_body`` declarations."""

    def add_beam(
        self,
        name: str,
        points: Sequence[PathItem],
        elements: int | Sequence[int],
        section: Section,
        material: Material,
        *,
        damping_beta: float = 0.0,
        axial_strain: Literal["engineering", "green"] = "engineering",
        curvature: Literal["material", "geometric"] = "material",
        axial_points: int = 3,
        bending_points: int = 3,
        velocity: Sequence[float] = (0.0, 0.0),
        angular_velocity: float | Sequence[float] = 0.0,
        about: Sequence[float] | None = None,
        node_velocities: ArrayLike | None = None,
        prestrain: float = 0.0,
        natural_length: float | None = None,
        reference_shape: Literal["start", "straight"] | Sequence[PathItem] = "start",
        point_masses: Sequence[tuple[float, float]] = (),
        node_coordinates: ArrayLike | None = None,
    ) -> Beam:
        """Adds a beam along the path ``points`` — points (x, y) [m], :func:`~flexmbd.arc` and :func:`~flexmbd.smooth`
        curves, joined by straight lines — meshed into ``elements`` ANCF elements in all (distributed over the
        segments, the straight lines, arcs and curves, by length, at least one each; collinear lines are one
        segment), or into one count per segment (``elements=[12, 4]``: a graded mesh, collinear lines kept apart),
        with the nodes on the path and their slopes along its tangent. Where the path runs on smoothly the beam
        does; at a corner the segments are welded. Markers address its points by the arc length s [m] from the
        first point.

        ``reference_shape`` is the stress-free shape: ``"start"`` (as drawn), ``"straight"`` (the path's arc length
        laid straight: a straight strip or cable installed bent; the path may have no corner) or another path of the
        same length (a pre-formed part installed in another shape). A start shape that differs from it carries the
        strain and stress it implies from the first output on; ``Model.solve_static`` or ``initial=`` of
        ``Model.simulate`` let it settle first. ``damping_beta`` [s] is
        stiffness-proportional (Kelvin–Voigt) damping, σ_d = β E ε̇. ``axial_strain``: ε = |r′| − 1 or Green
        ½(r′·r′ − 1); ``curvature``: (r′ × r″)/|r′|² (material) or /|r′|³ (geometric); Gauss points for the axial
        and bending terms.

        Initial velocity (default: at rest): the rigid motion with ``velocity`` (vx, vy) [m/s] of the point
        ``about`` [m] (default: the beam's first point) and ``angular_velocity`` ω [rad/s],
        ṙ = v + ω ẑ × (r − about) (in a spatial model v = (vx, vy, vz) and ω about z or (ωx, ωy, ωz):
        ṙ = v + ω × (r − about)); or ``node_velocities`` (planar), one row (ẋ, ẏ, ẋ′, ẏ′) [m/s, m/s, 1/s, 1/s] per
        node of the mesh (a corner's node once for each segment it ends or starts). The start-up projects the
        velocities onto the joints and drivers (and warns when it had to change them much): give the motion of the
        mechanism at t = 0.

        Pre-tension: ``prestrain`` ε_p [–] is the axial strain the mesh's shape already has (a tensioned wire or
        belt: N = EA ε_p before it moves), or give the ``natural_length`` L₀ [m] of the beam whose mesh is L long:
        ε_p = L/L₀ − 1 (``axial_strain="green"``: ½((L/L₀)² − 1)). A static solve then gives the sag.

        ``point_masses``: (s, m) pairs, a mass m [kg] lumped at arc length s [m] (a clamp, a fitting, a dropper's
        end): it moves with the centre line, has its weight, and the section forces jump by m(g − r̈) there.

        ``node_coordinates``: one row (x, y, ∂x/∂s, ∂y/∂s) [m, m, –, –] per node of the mesh, the coordinates the beam
        starts at (default: the path's nodes), e.g. an equilibrium found before; the path still gives the stress-free
        shape and the arc lengths."""
        try:
            initial = beam_velocity(velocity, angular_velocity, about, node_velocities)
        except ValueError as e:
            raise ModelError(f"beam '{name}': {e}", item=name, parameter="node_velocities") from None
        self._add(
            "beams",
            {
                "name": name,
                "points": plain(points),
                "elements": plain(elements),
                "material": getattr(material, "name", None),
                "youngs_modulus": plain(getattr(material, "youngs_modulus", material)),
                "density": plain(getattr(material, "density", material)),
                "section": plain(section.to_spec() if isinstance(section, Section) else section),
                "damping_beta": plain(damping_beta),
                "axial_strain": axial_strain,
                "curvature": curvature,
                "integration": {"axial_points": plain(axial_points), "bending_points": plain(bending_points)},
                "velocity": initial,
                "prestrain": plain(prestrain),
                "natural_length": plain(natural_length),
                "reference_shape": plain(reference_shape),
                "point_masses": [{"arc_length": plain(s), "mass": plain(m)} for s, m in point_masses],
                "node_coordinates": None if node_coordinates is None else plain(np.asarray(node_coordinates)),
            },
        )
        return self.beams[name]

    def add_rigid_body(
        self,
        name: str,
        mass: float,
        inertia: float | Sequence[float],
        position: Sequence[float],
        *,
        angle: float | Sequence[float] = 0.0,
        velocity: Sequence[float] = (0.0, 0.0, 0.0),
    ) -> RigidBody:
        """Adds a rigid body of mass m [kg] with its centre of mass at ``position`` [m], its inertia about the centre
        of mass in the body frame [kg·m²], the body frame turned by ``angle`` [rad] and the initial velocity of its
        centre of mass and its angular velocity.

        In a planar model: ``inertia`` is J about z, ``angle`` θ, ``velocity`` (vx, vy, ω) [m/s, m/s, rad/s]. J may be
        0 for a body that cannot turn (on a prismatic joint, or welded).

        In a spatial model: ``position`` (x, y, z); ``inertia`` the principal moments (Jxx, Jyy, Jzz) or the tensor's
        entries (Jxx, Jyy, Jzz, Jxy, Jyz, Jzx) with J_xy = −∫xy dm, positive definite; ``angle`` a rotation vector
        (φx, φy, φz), a turn by |φ| about φ/|φ| (a number θ is a turn about z); ``velocity``
        (vx, vy, vz, ωx, ωy, ωz) [m/s, rad/s], ω in the global frame ((vx, vy, ω) is the planar motion). The
        orientation is held by Euler parameters, which have no singular orientation."""
        self._add(
            "rigid_bodies",
            {
                "name": name,
                "mass": plain(mass),
                "inertia": plain(inertia),
                "position": plain(position),
                "angle": plain(angle),
                "velocity": plain(velocity),
            },
        )
        return RigidBody(name)
