"""Runs that start from a static equilibrium (``simulate(initial=model.solve_static())``, ``[solver] start =
"static"``): a tensioned wire started at its sag stays there, where started straight it rings with the sag's
amplitude. The sag is checked against the taut string's wL²/(8T)."""

from __future__ import annotations

import json
from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.io.model_file import load_model_file

ROOT = Path(__file__).resolve().parents[1]
LENGTH, DIAMETER, TENSION, ELEMENTS = 6.0, 0.01, 20e3, 24
STEEL = fm.Material(youngs_modulus=210e9, density=7850.0, name="steel")


def wire() -> fm.Model:
    """A steel wire of 10 mm pinned at both ends under 20 kN (its mesh pre-strained by T/EA), sagging under its
    weight, with a position sensor at mid-span."""
    section = fm.circular_section(DIAMETER)
    model = fm.Model()
    prestrain = TENSION / (STEEL.youngs_modulus * section.area)
    model.add_beam("wire", [(0.0, 0.0), (LENGTH, 0.0)], ELEMENTS, section, STEEL, prestrain=prestrain)
    model.add_pin_to_ground("left", fm.BeamPoint("wire", 0.0))
    model.add_pin_to_ground("right", fm.BeamPoint("wire", LENGTH))
    model.add_sensor("mid", "position", fm.BeamPoint("wire", LENGTH / 2))
    return model


def test_a_wire_started_from_its_static_sag_stays_at_it_and_started_straight_rings() -> None:
    """``simulate`` could not start from ``solve_static``'s result: a user ramped the weight in by hand and the
    wire rang with 11 mm peak to peak under the pantograph. Started at its sag, the mid-span stays within 1e-6 of
    the sag over 1 s; started straight, it swings by about twice the sag."""
    model = wire()
    static = model.solve_static()
    weight = STEEL.density * fm.circular_section(DIAMETER).area * 9.81
    options = fm.SolverOptions(dt=1e-3, output_interval=1e-2)
    from_rest = model.simulate(1.0, options, initial=static)
    y0 = from_rest.sensors["mid_y"][0]
    assert -y0 == pytest.approx(weight * LENGTH**2 / (8 * TENSION), rel=2e-3)
    assert np.abs(from_rest.sensors["mid_y"] - y0).max() <= 1e-6 * abs(y0)
    straight = model.simulate(1.0, options)
    assert np.ptp(straight.sensors["mid_y"]) > 1.5 * abs(y0)


def test_a_run_starts_only_from_a_state_of_its_own_model_before_its_end() -> None:
    model, other = wire(), wire()
    with pytest.raises(fm.OptionsError, match="static equilibrium or an earlier run of the same model") as e:
        model.simulate(0.01, initial=other.solve_static())
    assert e.value.option == "initial"
    with pytest.raises(fm.OptionsError, match=r"the start is at t = 0\.5 s; a run from it needs t_end = 0\.01 s after"):
        model.simulate(0.01, initial=model.solve_static(fm.StaticOptions(time=0.5)))
    unkept = model.simulate(0.01, fm.SolverOptions(dt=1e-3, record_state=False))
    with pytest.raises(fm.OptionsError, match=r"did not keep its last state"):
        model.simulate(0.02, initial=unkept)


def test_a_run_continued_from_an_earlier_one_goes_on_as_the_run_in_one_go() -> None:
    """``simulate(initial=result)`` starts at the earlier run's last output with its positions and velocities and
    its time, so a drive goes on with its phase: a cantilever whose clamp is shaken at 20 Hz, run to 0.1 s and on to
    0.2 s, follows the run to 0.2 s in one go. The restart takes the accelerations consistent with the state (the
    one-go run carries generalized-α's algorithmic ones): the tip differs by 3.1e-7 of its swing at h = 2e-4 s and
    3.7e-7 at 1e-4 s (measured), the size of Newton's tolerance (1e-8 of the coordinates, 3e-9 m at the tip: the two
    runs take their first corrections from different matrices), where a lost phase would differ by the swing."""

    def shaken(dt: float) -> tuple[fm.Model, fm.SolverOptions]:
        model = fm.Model(gravity=(0.0, 0.0))
        section = fm.rectangular_section(0.02, 0.002)
        model.add_beam("strip", [(0.0, 0.0), (0.3, 0.0)], 8, section, STEEL)
        model.add_rigid_body("base", mass=1.0, inertia=1e-3, position=(0.0, 0.0))
        model.add_prescribed_motion(
            "shaker", "base", x=fm.Constant(0.0), y=fm.Expression("0.005*(1 - cos(40*pi*t))"), theta=fm.Constant(0.0)
        )
        model.add_weld("clamp", fm.BeamPoint("strip", 0.0), fm.BodyPoint("base"))
        model.add_sensor("tip", "position", fm.BeamPoint("strip", 0.3))
        return model, fm.SolverOptions(dt=dt, output_interval=1e-3)

    errors = []
    for dt in (2e-4, 1e-4):
        model, options = shaken(dt)
        whole = model.simulate(0.2, options)
        first = model.simulate(0.1, options)
        rest = model.simulate(0.2, options, initial=first)
        assert rest.initial is first and rest.t[0] == pytest.approx(0.1) and rest.t[-1] == pytest.approx(0.2)
        base = rest.sensors["tip_y"][0]
        assert base == pytest.approx(first.sensors["tip_y"][-1], abs=1e-12)
        on = whole.t >= 0.1 - 1e-12
        swing = np.ptp(whole.sensors["tip_y"])
        errors.append(np.abs(rest.sensors["tip_y"] - whole.sensors["tip_y"][on]).max() / swing)
    assert max(errors) < 1e-6


def test_a_model_file_starts_from_its_static_equilibrium_when_its_solver_says_so(tmp_path: Path) -> None:
    """``[solver] start = "static"``: the seed model's wire released from its static deflection under the tip
    mass stays there (no load changes after t = 0)."""
    seed = ROOT / "examples" / "seed" / "seed.toml"
    loaded = load_model_file(seed, ["solver.t_end=0.05", 'solver.start="static"', "solver.dt=1e-3"])
    result = loaded.simulate(record_state=False)
    tip = result.sensors["tip_y"]
    assert tip[0] < -0.01 and np.abs(tip - tip[0]).max() <= 1e-6 * abs(tip[0])
    with pytest.raises(fm.ModelFileError, match=r"solver\.start"):
        load_model_file(seed, ['solver.start="equilibrium"'])


def test_the_report_gives_the_modes_about_the_state_the_run_starts_from(tmp_path: Path) -> None:
    """The report's natural frequencies were those of the unloaded initial state even for a run that starts from
    its static equilibrium (a user's formed cable reported the straight cable's); they are now about the start,
    and the report says which state."""
    from flexmbd.cli import app
    from typer.testing import CliRunner

    seed = ROOT / "examples" / "seed" / "seed.toml"
    overrides = ["solver.t_end=0.02", "solver.dt=1e-3", 'solver.start="static"', "report.times=[0.01]"]
    args = [x for o in overrides for x in ("--set", o)]
    ran = CliRunner().invoke(app, ["run", str(seed), "--out", str(tmp_path), *args])
    assert ran.exit_code == 0, ran.output
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["modes_about"] == "the static equilibrium at t = 0"
    model = load_model_file(seed, overrides).build()
    expected = model.modal(3, about=model.solve_static()).frequencies
    unloaded = model.modal(3).frequencies
    np.testing.assert_allclose(summary["natural_frequencies"], expected, rtol=1e-12)
    assert np.abs(np.asarray(summary["natural_frequencies"]) - unloaded).max() > 1e-6 * unloaded[0]
