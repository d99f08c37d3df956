"""Fatigue damage and life from stress histories (stresses in Pa, time in s).

- ``count_cycles``: rainflow counting per ASTM E1049-85 (3-point method) with plateaus collapsed, an optional
  hysteresis gate and an explicit residue policy: ``"half_cycles"`` (default; ASTM), ``"repeat"`` (the history
  repeats: the residue is closed at its largest excursion, equal to count(y⧺y) − count(y)), ``"discard"`` or
  ``"return"`` (closed cycles only, the residue returned in ``Cycles.residue_values``). ``RainflowCounter`` counts
  chunk by chunk with exactly the one-shot result.
- ``SNCurve``: S–N curves in stress RANGE: ``SNCurve.piecewise``, ``basquin`` (σ_a = σ′_f (2N)^b, converted to
  ranges), ``haibach``, ``eurocode3`` (EN 1993-1-9), ``iiw_steel`` (IIW 2016), ``with_cutoff``,
  ``with_endurance_limit_at``.
- ``MeanStress``: Goodman, Gerber, Soderberg, Morrow, SWT, Walker, each mapping (range, mean) to the equivalent
  fully reversed range (no benefit from compressive means for Goodman/Gerber/Soderberg/Morrow; σ_max ≤ 0 does no
  damage for SWT/Walker).
- ``miner_damage``, ``damage_equivalent_range``, ``DutyCycle``; ``assess_beam`` for every point of a beam.
- ``parse_sn_curve`` / ``parse_mean_stress``: the short text forms of the CLI and model files; a stress is a plain
  number in Pa or a number with its unit ("900 MPa").

Every invalid input raises ``FatigueInputError`` (a ``FlexmbdError`` and a ``ValueError``) naming the value and what
is allowed. The numerics are in the Rust crate flexmbd-fatigue.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal, NamedTuple

import numpy as np

from flexmbd import _core
from flexmbd.errors import FatigueInputError
from flexmbd.post import tables, windows
from flexmbd.post.fatigue_inputs import _CORRECTIONS, _STRENGTHS, _vector
from flexmbd.post.fatigue_inputs import MeanStress as MeanStress  # the public names of this module
from flexmbd.post.fatigue_inputs import parse_mean_stress as parse_mean_stress
from flexmbd.post.fatigue_inputs import parse_sn_curve as parse_sn_curve
from flexmbd.post.stress import Fibre, fibre_name, surface_fibres
from flexmbd.units import shown

if TYPE_CHECKING:
    import pandas as pd
    import xarray as xr

    from flexmbd.post.results import SimulationResult
    from flexmbd.post.stress import Method

SNCurve = _core.SNCurve
RainflowCounterCore = _core.RainflowCounter
DutyCycle = _core.DutyCycle

Residue = Literal["half_cycles", "repeat", "discard", "return"]

#: Plausible stresses of a curve or a strength, as fractions of Young's modulus (see ``plausibility_warnings``).
PLAUSIBLE_FRACTION_OF_E = (1e-5, 2e-2)


def _hysteresis(value: Any) -> float:
    """The hysteresis gate [Pa] as a float, or ``FatigueInputError`` saying what is needed (its range is checked
    by the core)."""
    try:
        return float(value)
    except (TypeError, ValueError):
        raise FatigueInputError(f"hysteresis {shown(value)}: a stress range ≥ 0 [Pa] is needed") from None


@dataclass(frozen=True)
class Cycles:
    """Counted cycles: ``range`` and ``mean`` [Pa], ``count`` (1 or ½), ``start_index`` / ``end_index`` of the two
    turning points in the signal, and the residue's turning points (policy ``"return"`` only)."""

    range: np.ndarray
    mean: np.ndarray
    count: np.ndarray
    start_index: np.ndarray
    end_index: np.ndarray
    residue_values: np.ndarray = field(default_factory=lambda: np.zeros(0))
    residue_indices: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.uint64))

    @classmethod
    def _from_core(cls, raw: dict[str, Any]) -> Cycles:
        return cls(**raw)

    def __len__(self) -> int:
        return len(self.range)

    def histogram(self, bins: int | np.ndarray = 32) -> tuple[np.ndarray, np.ndarray]:
        """(counts, range bin edges [Pa]): cycle counts per range bin (half cycles count ½)."""
        counts, edges = np.histogram(self.range, bins=bins, weights=self.count)
        return counts, edges

    def matrix(
        self, range_bins: int | np.ndarray = 16, mean_bins: int | np.ndarray = 16
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(counts (n_range, n_mean), range edges, mean edges): the range–mean (rainflow) matrix."""
        return np.histogram2d(self.range, self.mean, bins=(range_bins, mean_bins), weights=self.count)


def count_cycles(signal: np.ndarray, *, hysteresis: float = 0.0, residue: Residue = "half_cycles") -> Cycles:
    """Rainflow cycles of a signal (Pa); a non-finite sample, or one beyond ±8.99e307 (where ranges overflow),
    raises ``FatigueInputError`` naming its index.

    Examples
    --------
    The four reversals of 0 → 100 → −50 → 80 → 0 MPa are four half cycles (ASTM E1049):

    >>> import numpy as np
    >>> cycles = count_cycles(np.array([0.0, 100e6, -50e6, 80e6, 0.0]))
    >>> (cycles.range / 1e6).tolist(), cycles.count.tolist()
    ([100.0, 150.0, 130.0, 80.0], [0.5, 0.5, 0.5, 0.5])
    """
    return Cycles._from_core(_core.rainflow(_vector(signal, "the signal"), _hysteresis(hysteresis), residue))


class RainflowCounter:
    """Streaming rainflow counter: ``push`` chunks, then ``finish``; gives exactly ``count_cycles`` of the whole."""

    def __init__(self, hysteresis: float = 0.0) -> None:
        self._inner = RainflowCounterCore(_hysteresis(hysteresis))

    def push(self, chunk: np.ndarray) -> None:
        """Appends the next samples [Pa]; a rejected chunk leaves the counter unchanged."""
        self._inner.push(_vector(chunk, "the chunk"))

    def finish(self, residue: Residue = "half_cycles") -> Cycles:
        return Cycles._from_core(self._inner.finish(residue))


@dataclass(frozen=True)
class Damage:
    """Palmgren–Miner damage of one history: ``total`` D and ``per_cycle`` contributions."""

    total: float
    per_cycle: np.ndarray

    @property
    def life_repeats(self) -> float:
        """Life in repeats of the history, 1/D (∞ for no damage)."""
        return _core.life_repeats(self.total)

    def life_hours(self, history_duration: float) -> float:
        """Life in hours for a history lasting ``history_duration`` [s] (finite, > 0)."""
        return _core.life_hours(self.total, float(history_duration))


def miner_damage(cycles: Cycles, curve: SNCurve, mean_stress: MeanStress | None = None) -> Damage:
    """D = Σ nᵢ / Nᵢ with Nᵢ from the curve at each cycle's (mean-corrected) range."""
    ms = mean_stress or MeanStress()
    r, m = _vector(cycles.range, "the cycle ranges"), _vector(cycles.mean, "the cycle means")
    n = _vector(cycles.count, "the cycle counts", "counts")
    total, per_cycle = _core.miner_damage(r, m, n, curve, ms.kind, ms.parameter)
    return Damage(total, per_cycle)


def damage_equivalent_range(cycles: Cycles, m: float, n_eq: float) -> float:
    """(Σ nᵢ Δσᵢᵐ / N_eq)^(1/m) [Pa]: the constant range that does the same damage in N_eq cycles for slope m."""
    r, n = _vector(cycles.range, "the cycle ranges"), _vector(cycles.count, "the cycle counts", "counts")
    return _core.damage_equivalent_range(r, n, float(m), float(n_eq))


class HotSpot(NamedTuple):
    """A point and fibre of a beam with its damage per repeat of the assessed history."""

    damage: float
    arc_length: float
    """Reference arc length s [m]."""
    element: int
    fibre: str
    """"top" or "bottom"; on a spatial beam its angle around the section, e.g. "φ = 45°" (``fibre_name``)."""

    @property
    def life_repeats(self) -> float:
        """Life in repeats of the history, 1/D (∞ for no damage)."""
        return _core.life_repeats(self.damage)


@dataclass(frozen=True)
class BeamFatigue:
    """Damage at every evaluation point and fibre of a beam: ``arc_length`` (n_points) [m], ``element``, ``fibres``
    (their y [m], (n_fibres,), on a spatial beam (y, z) [m], (n_fibres, 2)), ``damage`` (n_points, n_fibres) per
    repeat of the history, and ``hot_spots``: the points and fibres sorted by damage, worst first,
    as (damage, arc length, element, fibre) tuples; ``warnings`` about implausible curve or strength values;
    ``method``: the stress recovery used (``flexmbd.post.stress``); ``window``: the times [s] of the first and last
    output assessed, whose difference is ``history_duration`` [s], the duration of one repeat; ``sn_curve`` (its
    description), ``mean_stress`` and ``residue``: how the damage was counted."""

    beam: str
    arc_length: np.ndarray
    element: np.ndarray
    fibres: np.ndarray
    damage: np.ndarray
    history_duration: float
    window: tuple[float, float]
    hot_spots: list[HotSpot]
    warnings: tuple[str, ...] = ()
    method: str = "equilibrium"
    sn_curve: str = ""
    mean_stress: MeanStress = field(default_factory=MeanStress)
    residue: str = "repeat"
    cycle: float | None = None
    """The duration of one of the duty's own cycles [s] (a stroke, a revolution, a passage), if given."""

    @property
    def worst(self) -> HotSpot:
        """The most damaged point and fibre."""
        return self.hot_spots[0]

    @property
    def life_repeats(self) -> float:
        """Life in repeats of the history at the worst point, 1/D (∞ for no damage)."""
        return self.worst.life_repeats

    @property
    def life_hours(self) -> float:
        """Life in hours at the worst point, (1/D) T/3600 with T the history's duration [s] (∞ for no damage)."""
        return _core.life_hours(self.worst.damage, self.history_duration)

    @property
    def life_cycles(self) -> float | None:
        """Life in the duty's own cycles of ``cycle`` [s] at the worst point, (1/D) T/cycle (∞ for no damage; None
        without a cycle)."""
        return None if self.cycle is None else self.life_repeats * self.history_duration / self.cycle

    def to_pandas(self) -> pd.DataFrame:
        """The hot spots, worst first, as a DataFrame: damage per repeat, arc length [m], element, fibre, life in
        repeats and hours (``flexmbd.post.tables.hot_spot_frame``)."""
        return tables.hot_spot_frame(self)

    def to_xarray(self) -> xr.Dataset:
        """The damage per repeat at every point and fibre as an xarray Dataset (arc length [m] as a coordinate)."""
        return tables.fatigue_dataset(self)

    def to_dict(self) -> dict[str, Any]:
        """The worst point, the life in repeats and hours (None when unlimited), the history's duration [s], the
        hot spots as plain data (arc lengths in m, each with its life in repeats and hours, as the worst point's),
        the warnings and how the damage was counted: the one summary of a beam's fatigue, for the CLI, the report and
        the studies."""
        d, s, element, fibre = self.worst
        life = self.life_repeats

        def finite(value: float) -> float | None:
            return value if math.isfinite(value) else None

        def hours(spot: HotSpot) -> float | None:
            return _core.life_hours(spot.damage, self.history_duration) if math.isfinite(spot.life_repeats) else None

        return {
            "worst_damage_per_repeat": d,
            "arc_length": s,
            "element": element,
            "fibre": fibre,
            "life_repeats": finite(life),
            "life_hours": hours(self.worst),
            "cycle_s": self.cycle,
            "life_cycles": None if self.life_cycles is None else finite(self.life_cycles),
            "history_duration_s": self.history_duration,
            "window_s": list(self.window),
            "stress_method": self.method,
            "hot_spots": [
                spot._asdict()
                | {
                    "life_repeats": finite(spot.life_repeats),
                    "life_hours": hours(spot),
                }
                for spot in self.hot_spots
            ],
            "warnings": list(self.warnings),
            "sn_curve": self.sn_curve,
            "mean_stress": {"kind": self.mean_stress.kind, "parameter": self.mean_stress.parameter},
            "residue": self.residue,
        }


def assess_beam(
    result: SimulationResult,
    beam: str,
    curve: SNCurve,
    *,
    mean_stress: MeanStress | None = None,
    points_per_element: int = 5,
    residue: Residue = "repeat",
    hysteresis: float = 0.0,
    method: Method = "equilibrium",
    t_start: float | None = None,
    t_end: float | None = None,
    cycle: float | None = None,
    fibres: tuple[Fibre, ...] | None = None,
) -> BeamFatigue:
    """Damage per repeat of the simulated history at ``points_per_element`` points of every element and each of
    ``fibres`` (default: both outer fibres; on a spatial beam the fibres every 15° around its surface, ``AROUND``:
    the hot spot is sought over the length and the circumference), each fibre's stress history counted on its own
    (needs the full state), from the stress of ``method`` (``flexmbd.post.stress``: from equilibrium, or the
    curvature stress of paper Eq. 16–18). Only the outputs from ``t_start`` to ``t_end`` [s] count (default: the
    whole run; see ``output_window``): a start-up transient is left out by a ``t_start`` after it, and one repeat
    is then the window. ``residue="repeat"`` treats the window as one repeat of a duty cycle. A point that cannot
    be assessed (e.g. a mean stress above the ultimate strength) raises ``FatigueInputError`` naming it. With
    ``cycle`` [s], the duration of one of the duty's own cycles (a stroke, a revolution), the life is also given in
    those cycles (``life_cycles``)."""
    if cycle is not None and not (math.isfinite(cycle) and cycle > 0):
        raise FatigueInputError(f"cycle = {shown(cycle)} s is not allowed; it must be a duration > 0 s")
    if fibres is None:
        fibres = surface_fibres(result.model.dimension)
    names = [fibre_name(f) for f in fibres]
    window = output_window(result.state_t, t_start, t_end)
    table = result.stress_along(beam, points_per_element, fibres, method=method)
    stress = table.stress[window]  # (n_t, n_points, n_fibres)
    points = table.points
    histories = np.ascontiguousarray(stress.reshape(len(stress), -1))  # column n_f·p + f: point p, fibre f
    ms = mean_stress or MeanStress()
    try:
        damage = _core.history_damage(
            histories, curve, _hysteresis(hysteresis), residue, ms.kind, ms.parameter
        ).reshape(stress.shape[1:])
    except FatigueInputError as e:
        j, reason = str(e).removeprefix("history ").split(": ", 1)
        p, f = divmod(int(j), len(fibres))
        where = f"{beam} at s = {points.arc_length[p]:.6g} m, {names[f]} fibre"
        raise FatigueInputError(f"{where}: {reason}") from None
    order = np.argsort(damage, axis=None)[::-1]
    hot = []
    for k in order[:10]:
        p, f = divmod(int(k), len(fibres))
        hot.append(HotSpot(float(damage.flat[k]), float(points.arc_length[p]), int(points.element[p]), names[f]))
    first, last = float(result.state_t[window][0]), float(result.state_t[window][-1])
    modulus = result.model.beams[beam].material.youngs_modulus
    warnings = plausibility_warnings(curve, mean_stress or MeanStress(), modulus)
    return BeamFatigue(
        beam,
        points.arc_length,
        points.element,
        table.fibres,
        damage,
        last - first,
        (first, last),
        hot,
        tuple(warnings),
        method,
        curve.description,
        ms,
        residue,
        cycle,
    )


def output_window(t: np.ndarray, t_start: float | None = None, t_end: float | None = None) -> slice:
    """The outputs at times ``t`` [s] from t_start to t_end (``flexmbd.post.windows.output_window``);
    ``FatigueInputError`` when the window cannot be assessed."""
    return windows.output_window(t, t_start, t_end, FatigueInputError)


def plausibility_warnings(curve: SNCurve, mean_stress: MeanStress, youngs_modulus: float) -> list[str]:
    """Warnings (not errors) for stresses implausible for a material of Young's modulus E [Pa]: the curve's range
    at 2·10⁶ cycles and the strength of a Goodman, Gerber, Soderberg or Morrow correction should lie within
    [1e-5 E, 2e-2 E] (about 2 MPa … 4 GPa for steel); outside, a plain number was most likely meant in MPa."""
    low, high = (fraction * youngs_modulus for fraction in PLAUSIBLE_FRACTION_OF_E)
    checked = [("the S–N curve's stress range at 2e6 cycles", curve.range_at(2e6))]
    if mean_stress.kind in _STRENGTHS:
        spec, strength = _CORRECTIONS[mean_stress.kind], mean_stress.parameter
        assert spec is not None and strength is not None  # MeanStress refuses a strength correction without one
        name, _, _ = spec
        checked.append((f"the {mean_stress.kind} {name}", strength))
    return [
        f"{what} is {value:.4g} Pa, outside the plausible {low:.3g} … {high:.3g} Pa (1e-5 E … 2e-2 E for "
        f"E = {youngs_modulus:.4g} Pa); a plain number is in Pa, so a value meant in MPa needs its unit, e.g. "
        "'900 MPa'"
        for what, value in checked
        if not low <= value <= high
    ]
