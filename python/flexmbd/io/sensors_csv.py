"""The sensors of a run as CSV: a ``t`` column [s] and one column per sensor column (SI units), under two header
rows: the column names, then their units (pandas: ``header=[0, 1]``, or ``skiprows=[1]`` for the names alone); one
row per output of the run, ``nan`` where a sensor with an ``output_interval`` of its own was not recorded."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from flexmbd.io.results_format import written_whole

if TYPE_CHECKING:
    from flexmbd.post.results import SimulationResult


def write_sensors_csv(result: SimulationResult, path: str | Path) -> None:
    """Sensors as CSV: the names row (``t`` and every sensor column), the units row (``s`` and each column's SI
    unit, "–" for a strain), then one row per output, 17 significant digits (exact); always whole
    (``written_whole``)."""
    units = result.sensor_units
    names = list(result.sensors)
    table = np.column_stack([result.t, *(result.sensor_on_outputs(c) for c in names)])
    header = ",".join(["t", *names]) + "\n" + ",".join(["s", *(units[c] for c in names)])
    with written_whole(Path(path)) as partial:
        np.savetxt(partial, table, delimiter=",", header=header, comments="", fmt="%.17g", encoding="utf-8")
