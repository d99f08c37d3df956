"""Strain and stress anywhere in a beam from a finished solution.

Sign convention: t = r′/|r′| is the unit tangent, the fibre coordinate y is measured along the left normal
n = e_z × t, κ > 0 when the centre line turns left; fibre stress σ = N/A − yM/I [Pa], relative to the reference
(stress-free) shape. A horizontal cantilever drooping under gravity has M < 0 and tension on its top, y = +c.
Fibres are given in m or as ``"top"`` / ``"bottom"``, the section's outer fibres.

``method="equilibrium"`` (the default) takes N and M from the balance of the forces on the element up to the
section, continuous across element boundaries (docs/stress.md); ``method="curvature"`` takes them from the
element's deformation, N = EAε and M = EIκ, so σ = E(ε − yκ) (paper Eq. 15–18). Strain ε and curvature κ are
always the element's: κ ``"geometric"`` is (r′ × r″)/|r′|³ (Eq. 16), ``"small_strain"`` ±|r″| (Eq. 17, small axial
strain only). The difference of the two methods is the mesh-error indicator (``stress_mesh_error``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Literal, NamedTuple, get_args

import numpy as np

from flexmbd import _core
from flexmbd.post import tables
from flexmbd.post.windows import output_window

if TYPE_CHECKING:
    import pandas as pd
    import xarray as xr

    from flexmbd.model.handles import Beam
    from flexmbd.model.model import Model

Fibre = float | Literal["top", "bottom"]
Curvature = Literal["geometric", "small_strain"]
#: Where the section forces N, M of a stress come from; the core's ``StressMethod``.
Method = Literal["equilibrium", "curvature"]
METHODS: tuple[Method, ...] = get_args(Method)
Motion = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]

OUTER_FIBRES: tuple[Fibre, ...] = ("top", "bottom")
BARLOW_POINTS = (0.5 - 0.5 / math.sqrt(3.0), 0.5 + 0.5 / math.sqrt(3.0))


class MaxStress(NamedTuple):
    """The largest stress of a run: σ [Pa] (signed), at ``time`` [s], in ``beam`` at ``element``, arc length s [m]
    and the outer fibre ``fibre`` ("top" or "bottom") at y = ``fibre_y`` [m]."""

    stress: float
    time: float
    beam: str
    element: int
    arc_length: float
    fibre: str
    fibre_y: float

    @property
    def abs_stress(self) -> float:
        """|σ| [Pa]."""
        return abs(self.stress)

    def to_dict(self) -> dict[str, Any]:
        """As plain data, with ``abs_stress``."""
        return {"abs_stress": self.abs_stress, **self._asdict()}


@dataclass(frozen=True)
class BeamPoints:
    """Points of one beam: global element number along the beam, local ξ ∈ [0, 1] and arc length s [m]."""

    element: np.ndarray
    xi: np.ndarray
    arc_length: np.ndarray


@dataclass(frozen=True)
class SectionTable:
    """Section quantities at ``points`` for each state (at times ``t`` [s]): ``strain`` ε, ``curvature`` κ [1/m],
    ``axial_force`` N [N], ``bending_moment`` M [N·m] as (n_states, n_points); ``stress`` and ``bending_stress``
    [Pa] as (n_states, n_points, n_fibres) for the fibres ``fibres`` [m]."""

    points: BeamPoints
    t: np.ndarray
    fibres: np.ndarray
    strain: np.ndarray
    curvature: np.ndarray
    axial_force: np.ndarray
    bending_moment: np.ndarray
    stress: np.ndarray
    bending_stress: np.ndarray

    def to_xarray(self) -> xr.Dataset:
        """The table as an xarray Dataset over (t, point, fibre), units in each variable's attrs (see
        ``flexmbd.post.tables.section_dataset``)."""
        return tables.section_dataset(self)

    def to_pandas(self) -> pd.DataFrame:
        """The table as a long DataFrame indexed by (t, point, fibre), its units in ``attrs["units"]``."""
        return tables.frame_of(self.to_xarray())


def fibre_position(beam: Beam, fibre: Fibre) -> float:
    """y [m] of a fibre given by value or as the section's ``"top"`` / ``"bottom"``."""
    if fibre == "top":
        return beam.section.fibre_top
    if fibre == "bottom":
        return beam.section.fibre_bottom
    return float(fibre)


def evaluate(
    system: _core.System,
    beam: str,
    points: BeamPoints,
    fibres: list[float],
    motion: Motion,
    *,
    method: Method = "equilibrium",
    curvature: Curvature = "geometric",
) -> SectionTable:
    """Section quantities and stresses of a beam at ``points`` for every state of ``motion`` (q, q̇, q̈ with shape
    (n_states, ndof), λ (n_states, ncon), t (n_states,)), in one call of the compiled system."""
    fibre_array = np.asarray(fibres, dtype=float)
    raw = system.section(beam, points.element, points.xi, fibre_array, motion, method, curvature)
    return SectionTable(points=points, t=np.array(motion[4]), fibres=fibre_array, **raw)


@dataclass(frozen=True)
class SectionForceTable:
    """Section forces from equilibrium at ``points`` for each state (at times ``t`` [s]), (n_states, n_points):
    ``axial_force`` N [N], ``shear_force`` Q [N] along the left normal, ``bending_moment`` M [N·m] about e_z
    (M = EIκ in the elastic range)."""

    points: BeamPoints
    t: np.ndarray
    axial_force: np.ndarray
    shear_force: np.ndarray
    bending_moment: np.ndarray

    def to_xarray(self) -> xr.Dataset:
        """The table as an xarray Dataset over (t, point), units in each variable's attrs."""
        return tables.section_force_dataset(self)

    def to_pandas(self) -> pd.DataFrame:
        """The table as a long DataFrame indexed by (t, point), its units in ``attrs["units"]``."""
        return tables.frame_of(self.to_xarray())


class StressAccess:
    """Stress post-processing of a solution; needs ``_model``, its compiled ``_system``, ``_motion()`` and
    ``_times()``."""

    _model: Model
    _system: _core.System

    def _times(self) -> np.ndarray:
        raise NotImplementedError

    def _fibres(self, beam: str, fibres: tuple[Fibre, ...]) -> list[float]:
        return [fibre_position(self._model.beams[beam], f) for f in fibres]

    def _motion(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(q, q̇, q̈, λ) of every state, one row each."""
        raise NotImplementedError

    def _states_and_times(self) -> Motion:
        q, v, a, lam = (np.ascontiguousarray(x, dtype=float) for x in self._motion())
        return q, v, a, lam, np.ascontiguousarray(self._times(), dtype=float)

    def section_forces(self, beam: str, arc_lengths: float | np.ndarray) -> SectionForceTable:
        """Section forces from equilibrium at arc lengths s [m] of a beam for every output: the axial force N [N],
        shear force Q [N] and bending moment M [N·m] that the part beyond the section exerts on the part before it,
        from the balance of the forces on the element up to the section (inertia, gravity, distributed loads and
        the nodal forces; docs/stress.md). Continuous across element boundaries where no joint or load acts."""
        s = np.atleast_1d(np.asarray(arc_lengths, dtype=float))
        points = BeamPoints(*self._system.locate(beam, s), s)
        motion = self._states_and_times()
        raw = self._system.section_forces(beam, points.element, points.xi, motion)
        return SectionForceTable(
            points, np.array(motion[4]), raw["axial_force"], raw["shear_force"], raw["bending_moment"]
        )

    def section(
        self,
        beam: str,
        arc_lengths: float | np.ndarray,
        fibres: tuple[Fibre, ...] = ("top", "bottom"),
        *,
        method: Method = "equilibrium",
        curvature: Curvature = "geometric",
    ) -> SectionTable:
        """Section quantities and fibre stresses at arc lengths s [m] of a beam for every output."""
        s = np.atleast_1d(np.asarray(arc_lengths, dtype=float))
        points = BeamPoints(*self._system.locate(beam, s), s)
        return self._evaluate(beam, points, fibres, method, curvature)

    def _evaluate(
        self, beam: str, points: BeamPoints, fibres: tuple[Fibre, ...], method: Method, curvature: Curvature
    ) -> SectionTable:
        fibre_y = self._fibres(beam, fibres)
        return evaluate(
            self._system, beam, points, fibre_y, self._states_and_times(), method=method, curvature=curvature
        )

    def section_at(
        self,
        beam: str,
        element: int,
        xi: float,
        fibres: tuple[Fibre, ...] = ("top", "bottom"),
        *,
        method: Method = "equilibrium",
        curvature: Curvature = "geometric",
    ) -> SectionTable:
        """Section quantities and fibre stresses at local coordinate ξ ∈ [0, 1] of element ``element`` (numbered
        from 0 along the whole beam) for every output."""
        e, x = np.array([element], dtype=np.int64), np.array([xi], dtype=float)
        points = BeamPoints(e, x, self._system.arc_lengths(beam, e, x))
        return self._evaluate(beam, points, fibres, method, curvature)

    def fibre_stress(
        self,
        beam: str,
        arc_length: float,
        fibre: Fibre = "top",
        *,
        method: Method = "equilibrium",
        curvature: Curvature = "geometric",
    ) -> np.ndarray:
        """Stress history σ(t) [Pa] at one point and fibre (paper Fig. 8)."""
        return self.section(beam, arc_length, (fibre,), method=method, curvature=curvature).stress[:, 0, 0]

    def stress_along(
        self,
        beam: str,
        points_per_element: int = 5,
        fibres: tuple[Fibre, ...] = ("top", "bottom"),
        *,
        method: Method = "equilibrium",
        curvature: Curvature = "geometric",
    ) -> SectionTable:
        """Everything along a beam, ``points_per_element`` points per element (element ends included, so nodes
        appear twice), at every output (paper Fig. 9, 10: index the time axis). Computed once per set of arguments
        (a solution does not change); its arrays are read-only."""
        key = (beam, points_per_element, tuple(fibres), method, curvature)
        tables: dict[tuple[object, ...], SectionTable] = self.__dict__.setdefault("_stress_tables", {})
        if key not in tables:
            points = BeamPoints(*self._system.grid(beam, points_per_element))
            table = self._evaluate(beam, points, fibres, method, curvature)
            for values in (*vars(table).values(), *vars(table.points).values()):
                if isinstance(values, np.ndarray):
                    values.flags.writeable = False
            tables[key] = table
        return tables[key]

    def stress_envelope(
        self,
        beam: str,
        points_per_element: int = 5,
        fibres: tuple[Fibre, ...] = ("top", "bottom"),
        *,
        method: Method = "equilibrium",
        curvature: Curvature = "geometric",
        t_start: float | None = None,
        t_end: float | None = None,
    ) -> tuple[BeamPoints, np.ndarray, np.ndarray]:
        """(points, max over time, min over time) of the fibre stress at every point, (n_points, n_fibres) [Pa],
        over the outputs from ``t_start`` to ``t_end`` [s] (default: every output; ``output_window``)."""
        table = self.stress_along(beam, points_per_element, fibres, method=method, curvature=curvature)
        stress = table.stress[output_window(self._times(), t_start, t_end)]
        return table.points, stress.max(axis=0), stress.min(axis=0)

    def barlow_stress(
        self,
        beam: str,
        fibres: tuple[Fibre, ...] = ("top", "bottom"),
        *,
        method: Method = "equilibrium",
        curvature: Curvature = "geometric",
    ) -> SectionTable:
        """Values at the Barlow points ξ = ½ ∓ 1/(2√3) of every element, where the curvature stress of an element
        is most accurate."""
        n = self._model.beams[beam].elements
        elements, xi = np.repeat(np.arange(n, dtype=np.int64), 2), np.tile(BARLOW_POINTS, n)
        points = BeamPoints(elements, xi, self._system.arc_lengths(beam, elements, xi))
        return self._evaluate(beam, points, fibres, method, curvature)

    def stress_jumps(
        self,
        beam: str,
        fibres: tuple[Fibre, ...] = ("top", "bottom"),
        *,
        method: Method = "equilibrium",
        curvature: Curvature = "geometric",
    ) -> tuple[np.ndarray, np.ndarray]:
        """(arc lengths of the interior nodes, jump σ(left element end) − σ(right element start) with shape
        (n_states, n_nodes, n_fibres)) [Pa]. The exact stress is continuous; the curvature stress jumps by about
        its mesh error, the stress from equilibrium only where a joint or load acts at the node."""
        table = self.stress_along(beam, 2, fibres, method=method, curvature=curvature)
        ends, starts = table.stress[:, 1:-1:2, :], table.stress[:, 2::2, :]
        return table.points.arc_length[2::2], ends - starts

    def stress_mesh_error(self, beam: str, points_per_element: int = 5) -> np.ndarray:
        """The mesh-error indicator of each element of a beam, (n_elements,) [Pa]: the largest difference between the
        stress from equilibrium and the curvature stress, over the element's ``points_per_element`` points, both
        outer fibres and every output. The two agree as the mesh converges (docs/stress.md)."""
        equilibrium = self.stress_along(beam, points_per_element, OUTER_FIBRES, method="equilibrium")
        curvature = self.stress_along(beam, points_per_element, OUTER_FIBRES, method="curvature")
        difference = np.abs(equilibrium.stress - curvature.stress).max(axis=(0, 2))
        per_element = np.zeros(self._model.beams[beam].elements)
        np.maximum.at(per_element, equilibrium.points.element, difference)
        return per_element

    def max_stress(self, points_per_element: int = 5, *, method: Method = "equilibrium") -> MaxStress | None:
        """The largest |σ| over all beams, outer fibres, points and outputs, with where and when it occurs (None for
        a model without beams)."""
        best: MaxStress | None = None
        times = self._times()
        for name in self._model.beams:
            table = self.stress_along(name, points_per_element, ("top", "bottom"), method=method)
            k = int(np.argmax(np.abs(table.stress)))
            it, ip, jf = np.unravel_index(k, table.stress.shape)
            value = float(table.stress[it, ip, jf])
            if best is None or abs(value) > best.abs_stress:
                best = MaxStress(
                    value,
                    float(times[it]),
                    name,
                    int(table.points.element[ip]),
                    float(table.points.arc_length[ip]),
                    ("top", "bottom")[jf],
                    float(table.fibres[jf]),
                )
        return best
