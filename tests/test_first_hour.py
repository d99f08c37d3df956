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
    assert err.value.item == "shaker" and 'invalid type: string "soon"' in str(err.value) and len(str(err.value)) < 300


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


def test_a_position_relative_to_a_turning_body_is_its_body_coordinate() -> None:
    """A point of a spinning, translating body, seen from the body's centre: its body coordinates, at every output;
    and seen from a ground marker turned by 90°: the rotated difference."""
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_rigid_body("disc", 1.0, 0.01, (0.2, 0.1), velocity=(0.3, -0.1, 7.0))
    model.add_sensor("rim", "position", fm.BodyPoint("disc", (0.1, 0.05)), relative_to=fm.BodyPoint("disc"))
    model.add_sensor("seen", "position", fm.BodyPoint("disc"), relative_to=fm.Ground((0.0, 0.0), np.pi / 2))
    result = model.simulate(0.5, fm.SolverOptions(dt=1e-3, record_state=False))
    np.testing.assert_allclose(result.sensors["rim_x"], 0.1, atol=1e-12)
    np.testing.assert_allclose(result.sensors["rim_y"], 0.05, atol=1e-12)
    x, y = 0.2 + 0.3 * result.t, 0.1 - 0.1 * result.t  # free flight of the centre
    np.testing.assert_allclose(result.sensors["seen_x"], y, atol=1e-10)
    np.testing.assert_allclose(result.sensors["seen_y"], -x, atol=1e-10)
    with pytest.raises(fm.ModelError, match=r"'v', parameter 'quantity': unknown field `relative_to`"):
        model.add_sensor("v", "velocity", fm.BodyPoint("disc"), relative_to=fm.BodyPoint("disc"))


def test_chord_deflection_is_the_distance_from_the_line_through_the_ends() -> None:
    """The seed wire's mid-span deflection from its chord, against the same distance computed here from the stored
    centre line; zero for a beam in rigid motion."""
    model = seed_model(4)
    model.add_chord_deflection_sensor("sag", "FB", 0.2)
    result = model.simulate(0.3, fm.SolverOptions(dt=1e-4, output_interval=1e-2))
    _, xy = result.centre_line("FB", 2)  # 4 elements, 2 points each: rows 0 (s = 0), 3 (s = 0.2), 7 (s = L)
    a, p, b = xy[:, 0], xy[:, 3], xy[:, -1]
    chord = (b - a) / np.linalg.norm(b - a, axis=1)[:, None]
    expected = chord[:, 0] * (p - a)[:, 1] - chord[:, 1] * (p - a)[:, 0]
    np.testing.assert_allclose(result.sensors["sag"], expected, rtol=1e-10, atol=1e-15)
    assert result.sensors["sag"].max() > 0.05  # the swinging wire bows to its chord's left, 5 cm by t = 0.3 s
    free = fm.Model(gravity=(0.0, 0.0))
    free.add_beam(
        "b",
        [(0, 0), (0.4, 0)],
        4,
        fm.circular_section(0.002),
        fm.Material(youngs_modulus=2.1e11, density=7850),
        angular_velocity=2.0,
    )
    free.add_chord_deflection_sensor("sag", "b", 0.2)
    rigid = free.simulate(0.2, fm.SolverOptions(dt=1e-3, record_state=False))
    np.testing.assert_allclose(rigid.sensors["sag"], 0.0, atol=1e-9)


def test_each_sensor_has_its_own_output_interval(tmp_path) -> None:
    """A fine stress history for fatigue next to a coarse position: the position every 5 ms of a run output every
    1 ms holds exactly the every-output sensor's values at t = 0, 5, 10 … ms; the results file, the CSV and pandas
    keep it; with error-controlled steps it is recorded at the first output at or after each multiple of 5 ms."""
    model = seed_model(4)
    model.add_sensor("tip_slow", "position", fm.BeamPoint("FB", 0.4), output_interval=5e-3)
    options = fm.SolverOptions(dt=1e-4, output_interval=1e-3)
    result = model.simulate(0.05, options, results_file=tmp_path / "run.h5")
    times = result.sensor_times["tip_slow_y"]
    assert np.allclose(times, np.arange(11) * 5e-3, rtol=0, atol=1e-12)
    assert np.array_equal(result.sensors["tip_slow_y"], result.sensors["tip_y"][::5])
    assert result.sensor_times["tip_y"] is result.t and len(result.sensors["tip_y"]) == 51
    _, read = fm.read_results(tmp_path / "run.h5")
    assert np.array_equal(read.sensors["tip_slow_y"], result.sensors["tip_slow_y"])
    assert np.array_equal(read.sensor_times["tip_slow_y"], times)
    frame = result.to_pandas()
    assert frame["tip_slow_y"].notna().sum() == 11 and frame["tip_slow_y"].iloc[5] == result.sensors["tip_slow_y"][1]
    result.to_csv(tmp_path / "sensors.csv")
    assert "nan" in (tmp_path / "sensors.csv").read_text().splitlines()[3]

    stepped = seed_model(4)
    stepped.add_stress_sensor("root", "FB", 0.0, output_interval=2e-3)
    run = stepped.simulate(0.02, fm.SolverOptions(dt=1e-4, tolerance=1e-4))
    due = np.arange(11) * 2e-3
    expected = run.t[np.searchsorted(run.t, due - 1e-9 * 2e-3)]
    assert np.array_equal(run.sensor_times["root"], expected)

    with pytest.raises(fm.ModelError, match="'output_interval': -1 is not allowed"):
        model.add_sensor("bad", "position", fm.BeamPoint("FB", 0.4), output_interval=-1)
        model.assemble()


def test_a_long_run_keeps_its_states_within_the_budget_and_says_so(tmp_path) -> None:
    """12000 outputs of a 256-element beam's state (24.7 kB each) would take 296 MB: the run keeps a state about
    every 1.1 ms instead (within 256 MiB), every sensor still at every output, and its stresses are those of the
    full run at the kept times; a state_interval given is kept to."""
    model = fm.Model(gravity=(0.0, -9.81))
    steel = fm.Material(youngs_modulus=2.1e11, density=7850.0)
    model.add_beam("wire", [(0.0, 0.0), (1.0, 0.0)], 256, fm.rectangular_section(0.01, 0.002), steel, damping_beta=1e-4)
    model.add_clamp("root", fm.BeamPoint("wire", 0.0))
    model.add_stress_sensor("root_stress", "wire", 0.0)
    system = model.assemble()
    state_bytes = 8 * (3 * system.ndof + system.ncon)
    result = model.simulate(12.0, fm.SolverOptions(dt=1e-3))
    assert len(result.t) == 12001 and len(result.sensors["root_stress"]) == 12001
    budget = fm._core.STATE_BUDGET
    assert budget == 2**28  # 256 MiB, as the docs say
    assert result.state_interval == pytest.approx(12.0 * state_bytes / (budget - state_bytes), rel=1e-12)
    assert len(result.state_t) * state_bytes <= budget < len(result.t) * state_bytes
    assert result.q is not None and len(result.q) == len(result.state_t)
    kept = np.searchsorted(result.t, result.state_t)
    assert np.array_equal(result.fibre_stress("wire", 0.0), result.sensors["root_stress"][kept])
    given = model.simulate(0.1, fm.SolverOptions(dt=1e-3, state_interval=0.01))
    assert given.state_interval == 0.01 and np.allclose(given.state_t, np.arange(11) * 0.01, rtol=0, atol=1e-12)


def test_a_run_shows_its_progress_bar() -> None:
    """``simulate(progress=True)`` runs with a bar (shown once a run takes a second), the same bar as the
    command's: the simulated time of t_end and the rate (the run calls back every 0.2 s of wall time, so it lasts
    longer than that)."""
    import io

    from flexmbd.progress import ProgressBars
    from rich.console import Console

    console = Console(file=io.StringIO(), force_terminal=True, width=120, record=True)
    bars = ProgressBars(console, after=0.0)
    with bars.shown():
        seed_model(8).simulate(6.0, fm.SolverOptions(dt=1e-4, output_interval=0.01), progress=bars("seed", 6.0))
    shown = console.export_text()
    assert "seed" in shown and " / 6.000 s" in shown and "s/s" in shown
    result = seed_model(4).simulate(0.01, fm.SolverOptions(dt=1e-3), progress=True)
    assert result.t[-1] == pytest.approx(0.01)
