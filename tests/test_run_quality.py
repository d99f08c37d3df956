"""A run watches its own quality — the energy balance, the step size, the constraints — and says so: a failure with
the reason, or a completed run whose status and warnings carry the finding. Never a plain success."""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import flexmbd as fm
import pytest
from conftest import energy_drift


def _free_beam_with_body_and_spun_beam(moment: float) -> fm.Model:
    """An undamped free flexible beam carrying a rigid body under gravity, beside a free beam driven by a moment."""
    model = fm.Model(gravity=(0.0, -9.81))
    section, steel = fm.circular_section(2e-3), fm.Material(youngs_modulus=1e9, density=7800.0)
    model.add_beam("free", [(0.0, 0.0), (0.5, 0.0)], 2, section, steel)
    model.add_rigid_body("body", 0.1, 1e-4, (0.5, 0.0))
    model.add_weld("weld", fm.BeamPoint("free", 0.5), fm.BodyPoint("body"))
    model.add_beam("other", [(2.0, 0.0), (2.5, 0.0)], 2, section, steel)
    model.add_moment("spin", fm.BeamPoint("other", 0.5), moment)
    return model


def test_an_unresolved_free_beam_run_is_not_a_plain_success() -> None:
    """A random undamped model (a free flexible beam carrying a rigid body, gravity, a moment on another beam)
    returned as a success while its energy went astray and its step collapsed after thousands of rejected steps."""
    model = _free_beam_with_body_and_spun_beam(0.05)
    options = fm.SolverOptions(dt=1e-3, rho_inf=0.9, output_interval=1e-2, min_step=1e-13, record_state=False)
    with pytest.warns(fm.QualityWarning) as caught:
        result = model.simulate(1.0, options)
    drift = abs(energy_drift(result))
    print(f"\n[unresolved run] drift {drift:.3f}, {result.stats['rejected_steps']} rejected, {result.warnings}")
    assert drift > 0.01  # the recorded energies themselves show the run is not trustworthy
    assert result.status == "completed_with_warnings"
    assert any("energy balance" in w for w in result.warnings)
    assert f"{100 * drift:.2f} %" in " ".join(result.warnings)  # the figure the test recomputes
    assert len(caught) == len(result.warnings)


def test_a_collapsed_step_is_reported() -> None:
    """The step control cut the step to below a millionth of dt and the run still reported a plain success."""
    model = _free_beam_with_body_and_spun_beam(0.05)
    model = fm.Model.from_dict(model.to_dict())
    options = fm.SolverOptions(dt=5e-3, rho_inf=0.9, output_interval=1e-2, min_step=1e-13, record_state=False)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", fm.QualityWarning)
        result = model.simulate(0.5, options)
    assert result.stats["smallest_step"] < 1e-3 * options.dt
    assert any(w.startswith("step size") and "rejected steps" in w for w in result.warnings), result.warnings


def test_a_resolved_run_passes_its_own_checks(seed_run: tuple[fm.Model, fm.SimulationResult]) -> None:
    """The seed example conserves energy (no damping, ρ∞ = 0.9 at dt = 1e-4) to far below the 1 % warning level."""
    _, result = seed_run
    assert result.status == "completed" and result.warnings == []
    assert abs(result.stats["energy_error"]) < 1e-5
    assert energy_drift(result) == pytest.approx(result.stats["energy_error"], rel=1e-6, abs=1e-12)
    assert result.stats["largest_constraint_violation"] == pytest.approx(result.constraint_violation.max())


def test_a_results_file_carries_the_warnings(tmp_path) -> None:
    """The results file of a run with quality warnings says so in its status and message."""
    model = _free_beam_with_body_and_spun_beam(0.05)
    options = fm.SolverOptions(dt=1e-3, rho_inf=0.9, output_interval=1e-2, min_step=1e-13, record_state=False)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", fm.QualityWarning)
        result = model.simulate(0.3, options, results_file=tmp_path / "run.h5")
    _, stored = fm.read_results(tmp_path / "run.h5")
    assert result.warnings and stored.status == "completed_with_warnings"
    assert stored.warnings == result.warnings


def _wire_from(x0: float) -> fm.Model:
    """A free steel wire of 0.4 m from (x0, 0) along +x, without gravity."""
    model = fm.Model(gravity=(0.0, 0.0))
    steel = fm.Material(youngs_modulus=2.07e11, density=7850.0)
    model.add_beam("wire", [(x0, 0.0), (x0 + 0.4, 0.0)], 4, fm.circular_section(1e-3), steel)
    return model


def test_a_driver_that_does_not_start_at_the_initial_configuration_is_refused() -> None:
    """A beam node prescribed at x = 0.5 m that starts at −0.3 m was accepted and the beam silently stretched
    76-fold at t = 0."""
    model = _wire_from(-0.3)
    with pytest.raises(fm.ModelError, match=r"pull.*starts at -0\.300000, 8\.000e-1 m away"):
        model.add_prescribed_node("pull", "wire", 0, "x", fm.Constant(0.5))
    # the same driver shifted to start where the node is, and a body driver that starts on its body, are accepted
    model = _wire_from(-0.3)
    model.add_prescribed_node("pull", "wire", 0, "x", fm.Ramp(start_time=0.0, end_time=1.0, start_value=-0.3))
    model.add_rigid_body("slider", 1.0, 0.01, (0.0, 1.0), angle=0.2)
    model.add_prescribed_motion(
        "drive", "slider", y=fm.Constant(1.0), theta=fm.Harmonic(amplitude=0.1, frequency=1.0, offset=0.2)
    )
    assert model.assemble().ncon == 3
    with pytest.raises(fm.ModelError, match=r"drive\.theta.*starts at 0\.200000"):
        bad = fm.Model(gravity=(0.0, 0.0))
        bad.add_rigid_body("slider", 1.0, 0.01, (0.0, 1.0), angle=0.2)
        bad.add_prescribed_motion("drive", "slider", theta=fm.Harmonic(amplitude=0.1, frequency=1.0))


def test_flexmbd_run_of_an_unresolved_model_is_not_a_plain_success(tmp_path: Path) -> None:
    """`flexmbd run` exits 1 for a run whose quality checks failed, and its files and report say why."""
    from flexmbd.cli import app
    from typer.testing import CliRunner

    out = tmp_path / "run"
    model_file = Path(__file__).parent / "model_files" / "unresolved_free_beam.toml"
    outcome = CliRunner().invoke(app, ["run", str(model_file), "--out", str(out)])
    assert outcome.exit_code == 1, outcome.output
    assert "quality checks failed: energy balance" in outcome.output
    assert json.loads((out / "run.json").read_text())["status"] == "completed_with_warnings"
    _, stored = fm.read_results(out / "results.h5")
    assert stored.status == "completed_with_warnings" and stored.warnings
    page = (out / "report.html").read_text()
    assert "Run completed with warnings" in page and "energy balance" in page


@pytest.mark.parametrize("rho_inf", [1.0, 0.9])
def test_a_damped_axial_run_after_a_sudden_load_is_not_flagged_as_gaining_energy(rho_inf: float) -> None:
    """A damped bar pulled by a 0.1 ms step of force: the solution does not change when dt is quartered, yet its
    balance "grew 5.5 %": the trapezoidal rule on the damping's power counted h/4 ΔvᵀCΔv per step too much in the
    axial modes that die within a step. Counted as the work of the damping force along the step, the dissipation is
    the trapezoidal rule's own energy identity: with ρ∞ = 1 the balance closes to round-off, with ρ∞ = 0.9 to 4e-4
    of the energy exchanged (generalized-α's own departure from it)."""
    model = fm.Model(gravity=(0.0, 0.0))
    steel = fm.Material(youngs_modulus=2.1e11, density=7850.0)
    model.add_beam("bar", [(0.0, 0.0), (1.0, 0.0)], 8, fm.rectangular_section(0.01, 0.01), steel, damping_beta=1e-4)
    model.add_clamp("root", fm.BeamPoint("bar", 0.0))
    model.add_force("pull", fm.BeamPoint("bar", 1.0), (1e4, 0.0), function=fm.Expression("if(t < 1e-4, 1, 0)"))
    with warnings.catch_warnings():
        warnings.simplefilter("error", fm.QualityWarning)
        result = model.simulate(0.01, fm.SolverOptions(dt=1e-5, rho_inf=rho_inf, record_state=False))
    drift = energy_drift(result)
    assert result.energies.dissipated[-1] > 0.5 * max(result.energies.external_work)
    assert abs(drift) < (1e-9 if rho_inf == 1.0 else 1e-3)
