"""Strain and stress anywhere in a beam from a finished solution (paper Eq. 15–18).

Sign convention: t = r′/|r′| is the unit tangent, the fibre coordinate y is measured along the left normal
n = e_z × t, κ > 0 when the centre line turns left; fibre stress σ = E(ε − yκ) [Pa], both relative to the reference
(stress-free) shape. A horizontal cantilever drooping under gravity has κ < 0 and tension on its top, y = +c.
Fibres are given in m or as ``"top"`` / ``"bottom"``, the section's outer fibres. Curvature ``"exact"`` is
κ = (r′ × r″)/|r′|³ (Eq. 16); ``"small_strain"`` is ±|r″| (Eq. 17, small axial strain only).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

import numpy as np

from flexmbd import _core

if TYPE_CHECKING:
    from flexmbd.model.model import Beam, Model

Fibre = float | Literal["top", "bottom"]
Curvature = Literal["exact", "small_strain"]

BARLOW_POINTS = (0.5 - 0.5 / math.sqrt(3.0), 0.5 + 0.5 / math.sqrt(3.0))


@dataclass(frozen=True)
class BeamPoints:
    """Points of one beam: global element number along the beam, local ξ ∈ [0, 1] and arc length s [m]."""

    element: np.ndarray
    xi: np.ndarray
    arc_length: np.ndarray


@dataclass(frozen=True)
class SectionTable:
    """Section quantities at ``points`` for each state: ``strain`` ε, ``curvature`` κ [1/m], ``axial_force`` N [N],
    ``bending_moment`` M [N·m] as (n_states, n_points); ``stress`` and ``bending_stress`` [Pa] as
    (n_states, n_points, n_fibres) for the fibres ``fibres`` [m]."""

    points: BeamPoints
    fibres: np.ndarray
    strain: np.ndarray
    curvature: np.ndarray
    axial_force: np.ndarray
    bending_moment: np.ndarray
    stress: np.ndarray
    bending_stress: np.ndarray


def fibre_position(beam: Beam, fibre: Fibre) -> float:
    """y [m] of a fibre given by value or as the section's ``"top"`` / ``"bottom"``."""
    if fibre == "top":
        return beam.section.fibre_top
    if fibre == "bottom":
        return beam.section.fibre_bottom
    return float(fibre)


def grid(beam: Beam, points_per_element: int) -> BeamPoints:
    """``points_per_element`` equally spaced points per element, both ends included (element ends appear twice,
    once for each element, so stress jumps show)."""
    if points_per_element < 2:
        raise ValueError("points_per_element must be at least 2 (both element ends)")
    xi = np.linspace(0.0, 1.0, points_per_element)
    elements, xis, arcs = [], [], []
    first = 0
    for seg in beam.segments:
        le = seg.length / seg.elements
        for k in range(seg.elements):
            elements += [first + k] * len(xi)
            xis += list(xi)
            arcs += list(seg.start_arc_length + (k + xi) * le)
        first += seg.elements
    return BeamPoints(np.array(elements), np.array(xis), np.array(arcs))


def at_arc_lengths(beam: Beam, arc_lengths: np.ndarray) -> BeamPoints:
    """The points at reference arc lengths s [m] (an element boundary belongs to the element before it)."""
    elements, xis = [], []
    for s in np.atleast_1d(arc_lengths):
        seg, local = beam.locate(float(s))
        first = sum(g.elements for g in beam.segments[: beam.segments.index(seg)])
        le = seg.length / seg.elements
        k = min(int(local / le), seg.elements - 1)
        elements.append(first + k)
        xis.append(min(max(local / le - k, 0.0), 1.0))
    return BeamPoints(np.array(elements), np.array(xis), np.atleast_1d(np.asarray(arc_lengths, dtype=float)))


def evaluate(
    model: Model,
    beam_name: str,
    points: BeamPoints,
    fibres: list[float],
    states: np.ndarray,
    curvature: Curvature = "exact",
) -> SectionTable:
    """Section quantities and stresses of a beam at ``points`` for every row of ``states`` (n_states, ndof)."""
    beam = model.beams[beam_name]
    spec = model.to_json()
    states = np.atleast_2d(states)
    n_states = states.shape[0]
    flat = [float(v) for v in states.ravel()]
    n_points, n_fibres = len(points.element), len(fibres)
    out = {k: np.empty((n_states, n_points)) for k in ("strain", "curvature", "axial_force", "bending_moment")}
    out |= {k: np.empty((n_states, n_points, n_fibres)) for k in ("stress", "bending_stress")}
    first = 0
    for seg in beam.segments:
        mask = (points.element >= first) & (points.element < first + seg.elements)
        if mask.any():
            raw = _core.beam_stress(
                spec,
                seg.name,
                [int(e - first) for e in points.element[mask]],
                [float(x) for x in points.xi[mask]],
                fibres,
                flat,
                curvature,
            )
            n = int(mask.sum())
            for key, values in out.items():
                values[:, mask] = raw[key].reshape(n_states, n, *values.shape[2:])
        first += seg.elements
    return SectionTable(points, np.array(fibres), **out)


class StressAccess:
    """Stress post-processing of a solution; needs ``_model`` and ``_states()`` (n_states, ndof) and ``times``."""

    _model: Model

    def _states(self) -> np.ndarray:
        raise NotImplementedError

    def _times(self) -> np.ndarray:
        raise NotImplementedError

    def _fibres(self, beam: str, fibres: tuple[Fibre, ...]) -> list[float]:
        return [fibre_position(self._model.beams[beam], f) for f in fibres]

    def section(
        self,
        beam: str,
        arc_lengths: float | np.ndarray,
        fibres: tuple[Fibre, ...] = ("top", "bottom"),
        curvature: Curvature = "exact",
    ) -> SectionTable:
        """Section quantities and fibre stresses at arc lengths s [m] of a beam for every output."""
        points = at_arc_lengths(self._model.beams[beam], np.atleast_1d(arc_lengths))
        return evaluate(self._model, beam, points, self._fibres(beam, fibres), self._states(), curvature)

    def section_at(
        self,
        beam: str,
        element: int,
        xi: float,
        fibres: tuple[Fibre, ...] = ("top", "bottom"),
        curvature: Curvature = "exact",
    ) -> SectionTable:
        """Section quantities and fibre stresses at local coordinate ξ ∈ [0, 1] of element ``element`` (numbered
        from 0 along the whole beam) for every output."""
        b = self._model.beams[beam]
        if not (0 <= element < b.elements and 0.0 <= xi <= 1.0):
            raise ValueError(f"element {element} must be in 0 … {b.elements - 1} and ξ = {xi} in [0, 1]")
        ends = grid(b, 2).arc_length
        start, length = float(ends[2 * element]), float(ends[2 * element + 1] - ends[2 * element])
        points = BeamPoints(np.array([element]), np.array([xi]), np.array([start + xi * length]))
        return evaluate(self._model, beam, points, self._fibres(beam, fibres), self._states(), curvature)

    def fibre_stress(
        self, beam: str, arc_length: float, fibre: Fibre = "top", curvature: Curvature = "exact"
    ) -> np.ndarray:
        """Stress history σ(t) [Pa] at one point and fibre (paper Fig. 8)."""
        return self.section(beam, arc_length, (fibre,), curvature).stress[:, 0, 0]

    def stress_along(
        self,
        beam: str,
        points_per_element: int = 5,
        fibres: tuple[Fibre, ...] = ("top", "bottom"),
        curvature: Curvature = "exact",
    ) -> SectionTable:
        """Everything along a beam, ``points_per_element`` points per element, at every output (paper Fig. 9, 10:
        index the time axis)."""
        points = grid(self._model.beams[beam], points_per_element)
        return evaluate(self._model, beam, points, self._fibres(beam, fibres), self._states(), curvature)

    def stress_envelope(
        self,
        beam: str,
        points_per_element: int = 5,
        fibres: tuple[Fibre, ...] = ("top", "bottom"),
        curvature: Curvature = "exact",
    ) -> tuple[BeamPoints, np.ndarray, np.ndarray]:
        """(points, max over time, min over time) of the fibre stress at every point, (n_points, n_fibres) [Pa]."""
        table = self.stress_along(beam, points_per_element, fibres, curvature)
        return table.points, table.stress.max(axis=0), table.stress.min(axis=0)

    def barlow_stress(
        self, beam: str, fibres: tuple[Fibre, ...] = ("top", "bottom"), curvature: Curvature = "exact"
    ) -> SectionTable:
        """Values at the Barlow points ξ = ½ ∓ 1/(2√3) of every element, the most accurate stresses of the
        element."""
        b = self._model.beams[beam]
        everything = grid(b, 2)
        elements = np.repeat(np.arange(b.elements), 2)
        xi = np.tile(BARLOW_POINTS, b.elements)
        le = np.repeat([seg.length / seg.elements for seg in b.segments for _ in range(seg.elements)], 2)
        arcs = everything.arc_length + (xi - everything.xi) * le
        return evaluate(
            self._model, beam, BeamPoints(elements, xi, arcs), self._fibres(beam, fibres), self._states(), curvature
        )

    def stress_jumps(
        self, beam: str, fibres: tuple[Fibre, ...] = ("top", "bottom"), curvature: Curvature = "exact"
    ) -> tuple[np.ndarray, np.ndarray]:
        """(arc lengths of the interior nodes, jump σ(left element end) − σ(right element start) with shape
        (n_states, n_nodes, n_fibres)) [Pa]: the exact solution is continuous, so the jump indicates the mesh
        error."""
        table = self.stress_along(beam, 2, fibres, curvature)
        ends, starts = table.stress[:, 1:-1:2, :], table.stress[:, 2::2, :]
        return table.points.arc_length[2::2], ends - starts

    def max_stress(self, points_per_element: int = 5, curvature: Curvature = "exact") -> dict[str, object]:
        """The largest |σ| over all beams, outer fibres, points and outputs, with where and when it occurs."""
        best: dict[str, object] = {"abs_stress": -1.0}
        times = self._times()
        for name in self._model.beams:
            table = self.stress_along(name, points_per_element, ("top", "bottom"), curvature)
            k = int(np.argmax(np.abs(table.stress)))
            it, ip, jf = np.unravel_index(k, table.stress.shape)
            value = float(table.stress[it, ip, jf])
            if abs(value) > best["abs_stress"]:  # type: ignore[operator]
                best = {
                    "abs_stress": abs(value),
                    "stress": value,
                    "time": float(times[it]),
                    "beam": name,
                    "element": int(table.points.element[ip]),
                    "arc_length": float(table.points.arc_length[ip]),
                    "fibre": ("top", "bottom")[jf],
                    "fibre_y": float(table.fibres[jf]),
                }
        return best
