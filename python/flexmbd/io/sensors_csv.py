"""The sensors of a run as CSV: a ``t`` column [s] and one column per sensor column (SI units)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from flexmbd.io.results_format import written_whole

if TYPE_CHECKING:
    from flexmbd.post.results import SimulationResult


def write_sensors_csv(result: SimulationResult, path: str | Path) -> None:
    """Sensors as CSV: a ``t`` column [s] and one column per sensor column, 17 significant digits (exact); always
    whole (``written_whole``)."""
    names = list(result.sensors)
    table = np.column_stack([result.t, *(result.sensors[c] for c in names)])
    with written_whole(Path(path)) as partial:
        np.savetxt(partial, table, delimiter=",", header=",".join(["t", *names]), comments="", fmt="%.17g")
