"""The documentation gallery's figures of a model-file example's run (PNG, SI units, stresses in MPa): its deformed
shapes (``NAME.png``) and, if it has stress sensors, their histories (``NAME_stress.png``); for a model with
pantographs instead the first pantograph's contact force and uplift against its position (``NAME.png``,
``NAME_uplift.png``), a 600 m line's shapes being a flat line."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from flexmbd.post.passage import pantographs, passage
from flexmbd.report import figures
from flexmbd.report import passage as passage_figures

if TYPE_CHECKING:
    from flexmbd.post.results import SimulationResult


def example_figures(result: SimulationResult, directory: Path, name: str) -> list[Path]:
    """The gallery's figures of the example ``name``'s run ``result``, written into ``directory``."""
    running = pantographs(result)
    if running:
        p = passage(result, running[0])
        return [
            passage_figures.contact_force(p, directory / f"{name}.png"),
            passage_figures.uplift(p, directory / f"{name}_uplift.png"),
        ]
    drawn = [figures.deformed_shapes(result, directory / f"{name}.png")]
    if figures.stress_sensor_columns(result.model):
        drawn.append(figures.stress_sensor_history(result, directory / f"{name}_stress.png"))
    return drawn
