"""What a new user tried first, each as they tried it: numpy arrays as tabulated data, a float to an S–N curve, the
package's submodules as attributes, lives as fields, a slider without inertia."""

from __future__ import annotations

import json

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.examples import seed_model


def test_tabulated_takes_numpy_arrays_and_a_bad_one_is_named_briefly() -> None:
    """A measured force of 402 samples as numpy arrays drives the model; a table that is not numbers is refused in
    one short line, not with all its values."""
    times = np.linspace(0.0, 0.02, 402)
    model = seed_model(2)
    force = fm.Tabulated(times, 0.01 * np.sin(400 * times))
    model.add_force("shaker", fm.BeamPoint("FB", 0.2), (0.0, 1.0), function=force)
    result = model.simulate(0.02, fm.SolverOptions(dt=1e-3, record_state=False))
    assert result.t[-1] == pytest.approx(0.02)
    bad = fm.Tabulated(["soon"] * 402, list(range(402)))
    with pytest.raises(fm.ModelError) as err:
        seed_model(2).add_force("shaker", fm.BeamPoint("FB", 0.2), (0.0, 1.0), function=bad)
    assert "is not a time function with numeric parameters" in str(err.value) and len(str(err.value)) < 300


def test_an_sn_curve_takes_a_float() -> None:
    curve = fm.fatigue.SNCurve.eurocode3(71e6)
    n = curve.cycles_to_failure(341e6)
    assert isinstance(n, float) and n == pytest.approx(2e6 * (71 / 341) ** 3, rel=1e-12)


def test_submodules_are_attributes_of_the_package() -> None:
    assert fm.fatigue.count_cycles is not None and fm.figures.step_history is not None
    assert fm.stress.METHODS and fm.study is not None and fm.examples.seed_model is seed_model
    with pytest.raises(AttributeError, match="no attribute 'fatgue'"):
        fm.fatgue  # noqa: B018


def test_lives_are_fields_as_in_the_json_summary() -> None:
    result = seed_model(4).simulate(0.2, fm.SolverOptions(dt=1e-4, output_interval=1e-3))
    beam = fm.fatigue.assess_beam(result, "FB", fm.fatigue.SNCurve.eurocode3(71e6))
    summary = json.loads(json.dumps(beam.to_dict()))
    assert summary["life_repeats"] == beam.life_repeats and summary["life_hours"] == beam.life_hours


def test_a_slider_needs_no_inertia() -> None:
    """A body on a prismatic joint cannot turn, so J = 0 is enough: under a constant force it moves as F t²/(2m);
    a body with J = 0 that is free to turn is refused at the start with the reason."""
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_rigid_body("slider", 2.0, 0.0, (0.0, 0.0))
    model.add_prismatic("guide", fm.Ground((0.0, 0.0)), fm.BodyPoint("slider"))
    model.add_force("push", fm.BodyPoint("slider"), (3.0, 0.0))
    result = model.simulate(0.1, fm.SolverOptions(dt=1e-3))
    assert result.body("slider")[-1, 0] == pytest.approx(3.0 * 0.1**2 / (2 * 2.0), rel=1e-9)
    free = fm.Model()
    free.add_rigid_body("wheel", 1.0, 0.0, (0.0, 0.0))
    free.add_pin_to_ground("axle", fm.BodyPoint("wheel"))
    with pytest.raises(fm.SolverError, match="a body without inertia that is free to turn"):
        free.simulate(0.01, fm.SolverOptions(dt=1e-3))
