"""The extreme-fibre stresses the report draws of a beam: at the outer fibres of a planar section, top and bottom;
around a spatial beam's round section the largest, N/A + |M|r/I, and the smallest, N/A − |M|r/I (twice the stress
N/A at the section's centre less the largest), which are exact, where the planar report has top and bottom.
Stresses in Pa."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from flexmbd.post.stress import OUTER_FIBRES, BeamPoints, Fibre

if TYPE_CHECKING:
    from flexmbd.post.results import SimulationResult
    from flexmbd.post.stress import Method

#: around a spatial beam's section: its largest stress, and the stress at its centre, N/A
AROUND_EXTREMES: tuple[Fibre, ...] = ("largest", (0.0, 0.0))
#: per dimension: the names of the two extremes, where they are, and the first (the one motion is coloured by) in
#: words with its symbol
NAMES = {2: ("top", "bottom"), 3: ("largest", "smallest")}
WHERE = {2: "fibre", 3: "around the section"}
LABEL = {2: "top-fibre stress σ_top", 3: "largest stress around the section σ_max"}


@dataclass(frozen=True)
class ExtremeFibres:
    """A beam's extreme-fibre stresses ``stress`` (n_states, n_points, 2) [Pa] at ``points``: top and bottom in a
    plane, largest and smallest around a spatial section (``NAMES``)."""

    points: BeamPoints
    stress: np.ndarray


def extreme_fibres(
    result: SimulationResult, beam: str, points_per_element: int, method: Method = "equilibrium"
) -> ExtremeFibres:
    """The extreme-fibre stresses of a beam at every state, ``points_per_element`` points per element, by
    ``method`` (from the cached table of ``result.stress_along``)."""
    if result.model.dimension == 2:
        table = result.stress_along(beam, points_per_element, OUTER_FIBRES, method=method)
        return ExtremeFibres(table.points, table.stress)
    table = result.stress_along(beam, points_per_element, AROUND_EXTREMES, method=method)
    largest, centre = table.stress[..., 0], table.stress[..., 1]
    return ExtremeFibres(table.points, np.stack([largest, 2.0 * centre - largest], axis=-1))
