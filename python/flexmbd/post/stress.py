"""Strain and stress anywhere in a beam from a finished solution.

Sign convention: t = r′/|r′| is the unit tangent and a fibre is the point (y, z) of the section's frame (t, y, z):
in a plane y runs along the left normal e_z × t and z = e_z, κ > 0 when the centre line turns left; on a spatial
beam (y, z) is the frame the section had at the start (y along e_z × t₀) turned with its tangent by the smallest
rotation (docs/stress.md). Fibre stress σ = N/A − M_z y/I + M_y z/I [Pa] (in a plane σ = N/A − yM/I), relative to
the reference (stress-free) shape. A horizontal cantilever drooping under gravity has M < 0 and tension on its
top, y = +c. A fibre is y [m], ``"top"`` / ``"bottom"`` (the section's outer fibres on its y axis), ``"largest"``
(wherever the stress on the section's surface is largest: the larger of top and bottom, around a spatial beam's
round section N/A + |M|c/I), or on a spatial beam (y, z) [m] or ``{"angle": φ}``, the surface point at φ [rad]
from the y axis towards z.

``method="equilibrium"`` (the default) takes N and M from the balance of the forces on the element up to the
section, continuous across element boundaries (docs/stress.md); ``method="curvature"`` takes them from the
element's deformation, N = EAε and M = EIκ, so σ = E(ε − yκ) (paper Eq. 15–18). Strain ε and curvature κ are
always the element's: κ ``"geometric"`` is (r′ × r″)/|r′|³ (Eq. 16), ``"small_strain"`` ±|r″| (Eq. 17, small axial
strain only). The difference of the two methods is the mesh-error indicator (``stress_mesh_error``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Literal, NamedTuple, get_args

import numpy as np

from flexmbd import _core
from flexmbd.post import tables
from flexmbd.post.windows import output_window

if TYPE_CHECKING:
    import pandas as pd
    import xarray as xr

    from flexmbd.model.model import Model

Fibre = float | Literal["top", "bottom", "largest"] | tuple[float, float] | Mapping[str, float]
Curvature = Literal["geometric", "small_strain"]
#: Where the section forces N, M of a stress come from; the core's ``StressMethod``.
Method = Literal["equilibrium", "curvature"]
METHODS: tuple[Method, ...] = get_args(Method)
Motion = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]

OUTER_FIBRES: tuple[Fibre, ...] = ("top", "bottom")
#: Fibres every 15° around a spatial beam's round surface, where its fatigue and largest |σ| are sought: the
#: stress around it is a sinusoid in the angle, so the worst fibre is missed by at most 7.5°, its amplitude by at
#: most 1 − cos 7.5° = 0.86 %.
AROUND: tuple[Fibre, ...] = tuple({"angle": 2.0 * math.pi * k / 24} for k in range(24))


def surface_fibres(dimension: int) -> tuple[Fibre, ...]:
    """The fibres where a beam's largest |σ| and its fatigue are sought: the outer fibres of a planar section,
    ``AROUND`` a spatial beam's round one."""
    return AROUND if dimension == 3 else OUTER_FIBRES


BARLOW_POINTS = (0.5 - 0.5 / math.sqrt(3.0), 0.5 + 0.5 / math.sqrt(3.0))


class MaxStress(NamedTuple):
    """The largest stress of a run: σ [Pa] (signed), at ``time`` [s], in ``beam`` at ``element``, arc length s [m]
    and the fibre ``fibre`` (``fibre_name``: "top" or "bottom", on a spatial beam its angle) at y = ``fibre_y`` and
    z = ``fibre_z`` [m] of the section (z = 0 on a planar beam)."""

    stress: float
    time: float
    beam: str
    element: int
    arc_length: float
    fibre: str
    fibre_y: float
    fibre_z: float = 0.0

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
    """Section quantities at ``points`` for each state (at times ``t`` [s]): ``strain`` ε, ``curvature`` κ_z [1/m],
    ``axial_force`` N [N], ``bending_moment`` M_z [N·m] as (n_states, n_points) (in a plane κ and M); ``stress`` and
    ``bending_stress`` [Pa] as (n_states, n_points, n_fibres) for the fibres ``fibres``: y [m] (n_fibres,), on a
    spatial beam (y, z) [m] (n_fibres, 2), NaN for ``"largest"``; a spatial beam's ``curvature_y`` κ_y [1/m] and
    ``bending_moment_y`` M_y [N·m] (None for a planar one)."""

    points: BeamPoints
    t: np.ndarray
    fibres: np.ndarray
    strain: np.ndarray
    curvature: np.ndarray
    axial_force: np.ndarray
    bending_moment: np.ndarray
    stress: np.ndarray
    bending_stress: np.ndarray
    curvature_y: np.ndarray | None = None
    bending_moment_y: np.ndarray | None = None

    def to_xarray(self) -> xr.Dataset:
        """The table as an xarray Dataset over (t, point, fibre), units in each variable's attrs (see
        ``flexmbd.post.tables.section_dataset``)."""
        return tables.section_dataset(self)

    def to_pandas(self) -> pd.DataFrame:
        """The table as a long DataFrame indexed by (t, point, fibre), its units in ``attrs["units"]``."""
        return tables.frame_of(self.to_xarray())


def fibre_name(fibre: Fibre) -> str:
    """A fibre as it is named in tables and reports: ``"top"``, ``"bottom"``, ``"largest"``, ``"y = 0.002 m"``,
    ``"(y, z) = (0.001, 0.002) m"`` or ``"φ = 45°"``."""
    if isinstance(fibre, str):
        return fibre
    if isinstance(fibre, Mapping):
        return f"φ = {math.degrees(float(fibre['angle'])):.6g}°"
    if isinstance(fibre, tuple | list):
        return f"(y, z) = ({float(fibre[0]):.6g}, {float(fibre[1]):.6g}) m"
    return f"y = {float(fibre):.6g} m"


def largest_stress_angle(table: SectionTable) -> np.ndarray:
    """The angle φ [rad] from the section's y axis towards z of the largest stress around a spatial beam's round
    section, (n_states, n_points): σ(φ) = N/A + (r/I)(M_y sin φ − M_z cos φ) is largest at φ = atan2(M_y, −M_z)."""
    if table.bending_moment_y is None:
        raise ValueError("a planar beam's stress has no angle around the section: its fibres are y [m]")
    return np.asarray(np.arctan2(table.bending_moment_y, -table.bending_moment))


def evaluate(
    system: _core.System,
    beam: str,
    points: BeamPoints,
    fibres: tuple[Fibre, ...],
    motion: Motion,
    *,
    method: Method = "equilibrium",
    curvature: Curvature = "geometric",
) -> SectionTable:
    """Section quantities and stresses of a beam at ``points`` for every state of ``motion`` (q, q̇, q̈ with shape
    (n_states, ndof), λ (n_states, ncon), t (n_states,)), in one call of the compiled system; the core checks
    each fibre against the beam's section."""
    raw = system.section(beam, points.element, points.xi, list(fibres), motion, method, curvature)
    return SectionTable(points=points, t=np.array(motion[4]), **raw)


@dataclass(frozen=True)
class SectionForceTable:
    """Section forces from equilibrium at ``points`` for each state (at times ``t`` [s]), (n_states, n_points), in
    the section's frame (t, y, z): ``axial_force`` N [N], ``shear_force`` Q_y [N] (in a plane along the left
    normal), ``bending_moment`` M_z [N·m] (in a plane about e_z; M = EIκ in the elastic range), and of a spatial beam
    ``shear_force_z`` Q_z [N], ``bending_moment_y`` M_y [N·m] and ``torque`` M_t [N·m] (a cable carries none: it is
    the balance's discretization error), None for a planar one."""

    points: BeamPoints
    t: np.ndarray
    axial_force: np.ndarray
    shear_force: np.ndarray
    bending_moment: np.ndarray
    shear_force_z: np.ndarray | None = None
    bending_moment_y: np.ndarray | None = None
    torque: np.ndarray | None = None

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
        the nodal forces; docs/stress.md). Continuous across element boundaries where no joint or load acts. On a
        spatial beam in the section's frame, with Q_z, M_y and the torque (``SectionForceTable``)."""
        s = np.atleast_1d(np.asarray(arc_lengths, dtype=float))
        points = BeamPoints(*self._system.locate(beam, s), s)
        motion = self._states_and_times()
        raw = self._system.section_forces(beam, points.element, points.xi, motion)
        return SectionForceTable(points, np.array(motion[4]), **raw)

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
        return evaluate(
            self._system, beam, points, fibres, self._states_and_times(), method=method, curvature=curvature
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
        key = (beam, points_per_element, tuple(map(fibre_name, fibres)), method, curvature)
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
        outer fibres (around a spatial beam's section, ``AROUND``) and every output. The two agree as the mesh
        converges (docs/stress.md)."""
        fibres = surface_fibres(self._system.dimension)
        equilibrium = self.stress_along(beam, points_per_element, fibres, method="equilibrium")
        curvature = self.stress_along(beam, points_per_element, fibres, method="curvature")
        difference = np.abs(equilibrium.stress - curvature.stress).max(axis=(0, 2))
        per_element = np.zeros(self._model.beams[beam].elements)
        np.maximum.at(per_element, equilibrium.points.element, difference)
        return per_element

    def max_stress(self, points_per_element: int = 5, *, method: Method = "equilibrium") -> MaxStress | None:
        """The largest |σ| over all beams, points, outputs and the outer fibres (on a spatial beam the fibres every
        15° around its surface, ``AROUND``), with where and when it occurs (None for a model without beams)."""
        best: MaxStress | None = None
        times = self._times()
        fibres = surface_fibres(self._system.dimension)
        for name in self._model.beams:
            table = self.stress_along(name, points_per_element, fibres, method=method)
            k = int(np.argmax(np.abs(table.stress)))
            it, ip, jf = np.unravel_index(k, table.stress.shape)
            value = float(table.stress[it, ip, jf])
            if best is None or abs(value) > best.abs_stress:
                y, z = np.append(table.fibres.reshape(len(fibres), -1)[jf], 0.0)[:2]  # z = 0 in a plane
                best = MaxStress(
                    value,
                    float(times[it]),
                    name,
                    int(table.points.element[ip]),
                    float(table.points.arc_length[ip]),
                    fibre_name(fibres[jf]),
                    float(y),
                    float(z),
                )
        return best
