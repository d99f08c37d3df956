"""Error-controlled steps: the achieved global error follows the tolerance over three decades on three models (the
seed model, a flexible pendulum and a large-amplitude rigid pendulum), every output time is met, and the step
history is in the results."""

from __future__ import annotations

import functools
import itertools
import math
from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
from conftest import TIGHT_NEWTON, G, report, rigid_pendulum, steel
from flexmbd.examples import seed_model
from flexmbd.post.results import StepHistory

TOLERANCES = (1e-3, 1e-4, 1e-5, 1e-6)


def flexible_pendulum() -> fm.Model:
    """A 1 m steel wire (d = 1 mm, 8 elements) pinned at one end, released horizontal under gravity."""
    model = fm.Model(gravity=(0.0, -G))
    model.add_beam("wire", [(0.0, 0.0), (1.0, 0.0)], 8, fm.circular_section(1e-3), steel())
    model.add_pin_to_ground("pin", fm.BeamPoint("wire", 0.0))
    model.add_sensor("tip", "position", fm.BeamPoint("wire", 1.0))
    return model


def swinging_bob() -> fm.Model:
    """The rigid pendulum released at 2 rad, with the bob's position recorded."""
    model = rigid_pendulum(2.0)
    model.add_sensor("bob_position", "position", fm.BodyPoint("bob"))
    return model


# model, recorded column, end time [s], output interval [s]
CASES = {
    "seed": (functools.partial(seed_model, 4, axial_points=5), "tip_y", 0.5, 1e-3),
    "flexible pendulum": (flexible_pendulum, "tip_y", 1.0, 1e-3),
    "rigid pendulum": (swinging_bob, "bob_position_x", 1.0, 0.05),
}


@functools.cache
def _history(case: str, tolerance: float | None) -> tuple[np.ndarray, np.ndarray, dict]:
    build, column, t_end, interval = CASES[case]
    options = fm.SolverOptions(
        dt=2e-6 if tolerance is None else 1e-4,
        tolerance=tolerance,
        output_interval=interval,
        record_state=False,
        newton=TIGHT_NEWTON,
    )
    result = build().simulate(t_end, options)
    return result.t, result.sensors[column], {"stats": result.stats, "steps": result.steps}


@pytest.mark.parametrize("case", list(CASES))
def test_the_global_error_follows_the_tolerance(case: str) -> None:
    """Error = max |y − y_ref| over the outputs / max |y_ref|, against fixed steps of 2e-6 s (whose own error is
    (2e-6/h)² of that of the controlled steps h ≥ 1e-6 s: below 4 % of it)."""
    t_ref, y_ref, _ = _history(case, None)
    peak = float(np.max(np.abs(y_ref)))
    errors, steps = [], []
    for tolerance in TOLERANCES:
        t, y, info = _history(case, tolerance)
        np.testing.assert_array_equal(t, t_ref)  # every output time met exactly
        errors.append(float(np.max(np.abs(y - y_ref))) / peak)
        steps.append(info["stats"]["steps"])
    slope = math.log10(errors[0] / errors[-1]) / math.log10(TOLERANCES[0] / TOLERANCES[-1])
    report(f"step control {case}", tolerance=np.array(TOLERANCES), error=np.array(errors), steps=np.array(steps))
    report(f"step control {case}", slope=slope)
    # trustworthy: the error stays near or below the tolerance (measured: 2e-3…4e-3 tol for the seed, 0.02…0.14 tol
    # for the flexible pendulum, 3.7…4.3 tol for the rigid one, whose truncation errors add up over the swing with
    # one sign; the error per unit step is an estimate); and it follows it: it falls at every tenfold tighter
    # tolerance, by 10^0.6 … 10^1.2 on average over the three decades (1 for an error proportional to the tolerance)
    assert all(e <= 5.0 * tol for e, tol in zip(errors, TOLERANCES, strict=True))
    assert all(a > b for a, b in itertools.pairwise(errors))
    assert 0.6 <= slope <= 1.2


def test_the_step_history_is_in_the_results() -> None:
    """The step sizes and the counts of accepted and rejected steps at each output, and the list of rejections."""
    _, _, info = _history("seed", 1e-4)
    stats, history = info["stats"], info["steps"]
    assert history.accepted[-1] == stats["steps"]
    assert history.rejected[-1] == stats["rejected_steps"] == stats["error_rejections"] + stats["newton_rejections"]
    assert np.all(np.diff(history.accepted) >= 1)
    assert stats["smallest_step"] <= np.min(history.step_size[1:]) <= np.max(history.step_size) <= stats["largest_step"]
    assert stats["largest_step"] > 1e-4 > stats["smallest_step"]  # it grew and shrank from the first step
    listed = stats["rejections"]
    assert len(listed) == min(1000, history.rejected[-1])
    assert all(cause in ("error", "newton") and h > 0 and 0 <= t < 0.5 for t, h, cause in listed)


def test_a_tolerance_out_of_range_is_refused() -> None:
    for bad in (0.0, 1.0, -1e-3, float("nan")):
        with pytest.raises(fm.OptionsError, match="tolerance"):
            fm.SolverOptions(tolerance=bad)


def test_the_report_draws_the_step_history(tmp_path: Path) -> None:
    """The step-history figure of a controlled run with rejections, and of a results file without the history."""
    from flexmbd.report import figures

    result = seed_model(4).simulate(0.1, fm.SolverOptions(dt=1e-4, tolerance=1e-4, output_interval=1e-3))
    assert result.stats["error_rejections"] > 0
    path = figures.step_history(result, tmp_path / "steps.png")
    assert path.stat().st_size > 10_000
    nan = np.full_like(result.t, np.nan)
    result.steps = StepHistory(nan, nan, nan)
    result.stats.pop("rejections")
    assert figures.step_history(result, tmp_path / "none.png").stat().st_size > 5_000
