"""Newton's method in time integration (docs/engine.md, *Newton*): on the seed model with 5 axial Gauss points, the
rules that keep, replace and form the iteration matrix and the first-correction test take at most 2.2 residuals per
step at dt = 1e-4 s and 3.0 at dt = 1e-3 s, and end where full Newton ends, to a small share of the step's own error
(2.3e-5 and 2.2e-3 of the tip's range at these steps, docs/validation.md)."""

from __future__ import annotations

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.examples import seed_model


def _run(dt: float, modified: bool) -> fm.SimulationResult:
    options = fm.SolverOptions(
        dt=dt, output_interval=1e-3, record_state=False, newton=fm.NewtonSettings(modified=modified)
    )
    return seed_model(8, axial_points=5).simulate(0.6, options)


@pytest.mark.parametrize(("dt", "residuals_per_step"), [(1e-4, 2.2), (1e-3, 3.0)])
def test_seed_model_steps_take_few_residuals_and_end_as_full_newton(dt: float, residuals_per_step: float) -> None:
    """0.6 s of the whip (the tip falls 0.3 m and swings back), modified Newton against full Newton: the residuals per
    step stay under the bound, and the tip's path differs by less than 1e-7 m (3e-7 of its range: the tolerance's
    1e-8 relative to the coordinates, accumulated over the steps)."""
    fast, full = _run(dt, modified=True), _run(dt, modified=False)
    stats = fast.stats
    assert stats["newton_rejections"] == 0
    assert stats["newton_iterations"] <= residuals_per_step * stats["steps"]
    for sensor in ("tip_x", "tip_y"):
        assert np.abs(fast.sensors[sensor] - full.sensors[sensor]).max() < 1e-7


@pytest.mark.parametrize("modified", [True, False])
def test_a_tolerance_at_the_round_off_floor_halves_no_step(modified: bool) -> None:
    """64 elements, 0.2 s, with a Newton tolerance of 1e-13 relative (1e-15 m absolute): there the corrections stop
    contracting at about a tenth of the tolerance (the round-off of the Newton system, as at the default 1e-8 on
    16384 elements), and iterating on failed steps and halved them: with modified Newton 32 of the 2000 steps, with
    full Newton, which measured no contraction between its matrices, 317 (the tip moved 2e-9 m). Accepted at the
    floor, no step is halved, and the tip ends where the run at 1e-12 ends, to 1e-12 m."""

    def tip(relative_tolerance: float) -> tuple[fm.SimulationResult, float]:
        newton = fm.NewtonSettings(
            relative_tolerance=relative_tolerance,
            absolute_tolerance=relative_tolerance * 1e-2,
            constraint_tolerance=1e-12,
            modified=modified,
        )
        options = fm.SolverOptions(dt=1e-4, output_interval=1e-3, record_state=False, newton=newton)
        result = seed_model(64).simulate(0.2, options)
        return result, float(result.sensors["tip_y"][-1])

    tight, tight_tip = tip(1e-13)
    _, loose_tip = tip(1e-12)
    assert tight.stats["rejected_steps"] == 0
    assert abs(tight_tip - loose_tip) < 1e-12
