"""The pieces of a beam's path besides its points (SI units: m, rad): circular arcs and smooth curves.

A beam's ``points`` is a list of points ``(x, y)`` [m], arcs and smooth curves in order; consecutive items are joined
by straight lines (none where they meet). Where the tangent runs on (a line tangent to an arc) the beam is one smooth
beam there; where it turns, a corner kept by a rigid weld:

>>> import numpy as np
>>> import flexmbd as fm
>>> u_loop = [(-0.3, 0.0), fm.arc((0.0, 0.05), 0.05, -np.pi / 2, np.pi / 2), (-0.3, 0.1)]
>>> model = fm.Model()
>>> pet = fm.Material(youngs_modulus=4e9, density=1400)
>>> cable = model.add_beam("cable", u_loop, 40, fm.rectangular_section(0.02, 1e-4), pet, reference_shape="straight")
>>> round(cable.length, 6), len(cable.segments)
(0.75708, 3)
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from flexmbd.model.declarations import plain

#: An item of a beam's path: a point (x, y) [m], or what :func:`arc` and :func:`smooth` return.
PathItem = Sequence[float] | dict[str, Any]


def arc(centre: Sequence[float], radius: float, start_angle: float, end_angle: float) -> dict[str, Any]:
    """The circular arc of ``radius`` R [m] about ``centre`` c [m] from ``start_angle`` θ₀ to ``end_angle`` θ₁ [rad]
    (from the +x axis; counter-clockwise where θ₁ > θ₀, clockwise where θ₁ < θ₀, at most one full turn): the points
    c + R (cos θ, sin θ). A beam's nodes lie on it, their slopes along its tangent."""
    return {
        "centre": plain(centre),
        "radius": plain(radius),
        "start_angle": plain(start_angle),
        "end_angle": plain(end_angle),
    }


def smooth(points: Sequence[Sequence[float]]) -> dict[str, Any]:
    """The smooth (C², not-a-knot cubic spline) curve through ``points`` [m] (at least two) in order, x and y (and z
    in a spatial model) cubic in the chord length between them: a sagged wire or a cable's measured centre line. A
    spatial beam runs along one such curve or a straight line."""
    return {"smooth": plain(points)}
