"""A pantograph's passage along a catenary (SI units: N, m, Pa, s): the contact force's EN 50318 statistics over
the line's evaluation section, the contact wire's uplift at the section's supports, and its fibre stress, rainflow
cycles and fatigue damage per passage at each dropper's clamp and steady arm there.

Everything is read from the sensors the pantograph and the catenary record at every output (``P.contact`` and
``P.head`` of pantograph P; ``L.support.K``, ``L.clamp_stress.S.J.top|bottom`` and ``L.steady_arm_stress.K.top|bottom``
of line L, over its ``evaluation_spans``), so a run needs no full state for it. The uplift is the rise above the
first output, the static equilibrium of a run started with ``start = "static"``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from flexmbd.errors import ModelError
from flexmbd.post.contact_force import ContactForceStatistics, filtered, statistics_of
from flexmbd.post.fatigue import MeanStress, Residue, SNCurve, count_cycles, miner_damage

if TYPE_CHECKING:
    from flexmbd.post.results import SimulationResult

FIBRES = ("top", "bottom")
RESIDUE: Residue = "repeat"
"""A passage's stress history starts and ends at the line's static stress: its residue is closed as a repeat."""


@dataclass(frozen=True)
class Clamp:
    """A point of the contact wire where a dropper's clamp or a steady arm holds it: ``name`` ("dropper 5.1",
    "steady arm 4"), the ``sensor`` prefix of its stress columns and its ``arc_length`` [m] along the wire."""

    name: str
    sensor: str
    arc_length: float


@dataclass(frozen=True)
class ClampFatigue:
    """Palmgren–Miner damage per passage at each clamp and outer fibre, (n_clamps, 2) for (top, bottom), with the
    S–N curve's ``description``; ``life`` is in passages, 1/D."""

    clamps: tuple[Clamp, ...]
    damage: np.ndarray
    cycles: np.ndarray
    description: str

    @property
    def life(self) -> np.ndarray:
        """Passages to failure at each clamp and fibre, 1/D (∞ where no damage)."""
        with np.errstate(divide="ignore"):
            return np.where(self.damage > 0, 1.0 / self.damage, np.inf)

    @property
    def worst(self) -> tuple[Clamp, str, float]:
        """(clamp, fibre, damage per passage) of the most damaged point."""
        i, f = np.unravel_index(int(np.argmax(self.damage)), self.damage.shape)
        return self.clamps[i], FIBRES[f], float(self.damage[i, f])


@dataclass(frozen=True)
class Passage:
    """Pantograph ``pantograph`` on line ``catenary`` at the outputs ``t`` [s]: the head's arc length ``position``
    [m] along the contact wire, the raw contact ``force`` [N] and the same ``filtered`` at 20 Hz, zero-phase; the
    ``statistics`` over the evaluation ``section`` (start, end arc length [m]; None while the head has not reached
    it); the head's rise ``head_rise`` [m]
    above its first height; the contact wire's ``uplift`` [m], (n_outputs, n_supports), at the section's
    supports (arc lengths ``supports`` [m]); the fibre ``stress`` [Pa], (n_outputs, n_clamps, 2) for (top,
    bottom), at the section's ``clamps``."""

    pantograph: str
    catenary: str
    section: tuple[float, float]
    t: np.ndarray
    position: np.ndarray
    force: np.ndarray
    filtered: np.ndarray
    statistics: ContactForceStatistics | None
    head_rise: np.ndarray
    supports: np.ndarray
    uplift: np.ndarray
    clamps: tuple[Clamp, ...]
    stress: np.ndarray

    @property
    def max_uplift(self) -> np.ndarray:
        """The largest uplift [m] at each support of the section."""
        return np.asarray(self.uplift.max(axis=0))

    @property
    def stress_range(self) -> np.ndarray:
        """max − min of the stress over the outputs [Pa] at each clamp and fibre, (n_clamps, 2)."""
        return np.asarray(self.stress.max(axis=0) - self.stress.min(axis=0))

    def fatigue(self, curve: SNCurve, mean_stress: MeanStress | None = None) -> ClampFatigue:
        """Damage per passage at every clamp and fibre: rainflow cycles of the stress history (its residue closed
        as a repeat: passages follow one another), Palmgren–Miner with ``curve`` (in stress range) and
        ``mean_stress`` (None: no correction)."""
        damage = np.zeros(self.stress.shape[1:])
        counts = np.zeros(self.stress.shape[1:])
        for i in range(self.stress.shape[1]):
            for f in range(len(FIBRES)):
                cycles = count_cycles(self.stress[:, i, f], residue=RESIDUE)
                damage[i, f] = miner_damage(cycles, curve, mean_stress).total
                counts[i, f] = float(cycles.count.sum())
        return ClampFatigue(self.clamps, damage, counts, curve.description)

    def to_dict(self) -> dict[str, Any]:
        """The key numbers as plain data: the statistics [N, %], the largest uplift at each support [m] and the
        stress range at each clamp [Pa]."""
        by_fibre = (dict(zip(FIBRES, map(float, r), strict=True)) for r in self.stress_range)
        return {
            "pantograph": self.pantograph,
            "catenary": self.catenary,
            "section": list(self.section),
            "statistics": None if self.statistics is None else vars(self.statistics),
            "max_uplift": dict(zip((f"{s:.3f}" for s in self.supports), map(float, self.max_uplift), strict=True)),
            "stress_range": dict(zip((c.name for c in self.clamps), by_fibre, strict=True)),
        }


def _column(result: SimulationResult, column: str, what: str) -> np.ndarray:
    if column not in result.sensors:
        raise ModelError(f"the results have no sensor column {column!r} ({what}); were they written by this model?")
    return np.asarray(result.sensors[column], dtype=float)


def pantographs(result: SimulationResult) -> list[str]:
    """The names of the model's pantographs that run on a catenary's contact wire: those with a passage."""
    wires = {f"{c['name']}.contact_wire" for c in result.catenaries} if result.model.items["pantographs"] else set()
    return [p["name"] for p in result.model.items["pantographs"] if p["wire"] in wires]


def passage(result: SimulationResult, pantograph: str | None = None) -> Passage:
    """The passage of ``pantograph`` (None: the model's only one) along the catenary whose contact wire it runs on,
    from a run's sensors; ``ModelError`` names what is missing."""
    declared = {p["name"]: p for p in result.model.items["pantographs"]}
    if pantograph is None:
        if len(declared) != 1:
            raise ModelError(f"name the pantograph: the model has {sorted(declared) or 'none'}")
        pantograph = next(iter(declared))
    if pantograph not in declared:
        raise ModelError(f"no pantograph named {pantograph!r}; pantographs are {sorted(declared)}")
    wire = declared[pantograph]["wire"]
    design = next((c for c in result.catenaries if f"{c['name']}.contact_wire" == wire), None)
    if design is None:
        lines = [f"{c['name']}.contact_wire" for c in result.catenaries]
        raise ModelError(f"pantograph {pantograph!r} runs on {wire!r}, not on a catenary's contact wire {lines}")
    t = np.asarray(result.t, dtype=float)
    force = _column(result, f"{pantograph}.contact_normal_force", "the contact force")
    position = _column(result, f"{pantograph}.contact_arc_length", "the contact point")
    section = (float(design["evaluation_section"][0]), float(design["evaluation_section"][1]))
    head = _column(result, f"{pantograph}.head_y", "the head's height")
    points = design["evaluation_supports"]
    heights = np.stack([_column(result, f"{p['sensor']}_y", "a support's height") for p in points], 1)
    clamps = tuple(Clamp(c["name"], c["sensor"], c["arc_length"]) for c in design["evaluation_clamps"])
    stress = np.stack(
        [np.stack([_column(result, f"{c.sensor}.{f}", "a clamp's stress") for f in FIBRES], -1) for c in clamps], 1
    )
    smooth = filtered(t, force)
    try:
        statistics: ContactForceStatistics | None = statistics_of(smooth, force, position, section)
    except ValueError:  # the head has not reached the section
        statistics = None
    return Passage(
        pantograph=pantograph,
        catenary=design["name"],
        section=section,
        t=t,
        position=position,
        force=force,
        filtered=smooth,
        statistics=statistics,
        head_rise=head - head[0],
        supports=np.array([p["arc_length"] for p in points]),
        uplift=heights - heights[0],
        clamps=clamps,
        stress=stress,
    )
