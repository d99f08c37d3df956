"""Initial motion and drives: beams given the velocity field of a rigid motion, motors that prescribe a speed with the
angle following, linear functions that never stop, and the start-up warning. The truth test: a flexible slider-crank
driven at 150 rad/s from t = 0, started with the velocities of that motion, reaches the same steady-state stress as
one spun up smoothly."""

from __future__ import annotations

import math
from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.cli import app
from flexmbd.io.model_file import load_model_file
from typer.testing import CliRunner

STEEL = fm.Material(youngs_modulus=2.1e11, density=7850.0, name="steel")
CRANK = 0.05  # m, crank radius
ROD = 0.3  # m, connecting-rod length
OMEGA = 150.0  # rad/s
#: stiffness-proportional damping of the rod [s]: ζ ≈ 5 % in its first bending mode (about 52 Hz), so a start-up
#: transient decays by e⁻¹⁰ within 0.6 s
DAMPING = 3e-4
STEADY_FROM = 0.7  # s, the last revolution before T_END is the steady state
T_END = 0.7 + 2 * math.pi / OMEGA


def slider_crank(omega: fm.Ramp | float, *, consistent: bool) -> fm.Model:
    """Crank (rigid, pivot at the origin) → flexible rod (20 × 2 mm steel strip, 6 elements) → slider on the x axis;
    the motor drives the crank at ``omega`` [rad/s]. With ``consistent``, every part starts with the velocity of
    the mechanism at θ = 0: the crank pin moves at (0, ωr), so the rod turns about the slider's pin at −ωr/L."""
    w0 = OMEGA if consistent else 0.0
    m = fm.Model(gravity=(0.0, 0.0))
    m.add_rigid_body("crank", 0.2, 1e-4, (0.0, 0.0), velocity=(0.0, 0.0, w0))
    m.add_rigid_body("slider", 0.05, 1e-5, (CRANK + ROD, 0.0))
    m.add_beam(
        "rod",
        [(CRANK, 0.0), (CRANK + ROD, 0.0)],
        6,
        fm.rectangular_section(0.02, 0.002),
        STEEL,
        damping_beta=DAMPING,
        angular_velocity=-w0 * CRANK / ROD,
        about=(CRANK + ROD, 0.0),
    )
    m.add_pin_to_ground("pivot", fm.BodyPoint("crank"))
    m.add_revolute("crank_pin", fm.BodyPoint("crank", (CRANK, 0.0)), fm.BeamPoint("rod", 0.0))
    m.add_revolute("wrist_pin", fm.BeamPoint("rod", ROD), fm.BodyPoint("slider"))
    m.add_prismatic("guide", fm.Ground((0.0, 0.0)), fm.BodyPoint("slider"))
    m.add_motor("motor", "crank", omega=omega)
    m.add_stress_sensor("sigma_mid", "rod", ROD / 2, "top")
    m.add_chord_deflection_sensor("rod_sag", "rod", ROD / 2)
    m.add_sensor("rod_end", "position", fm.BeamPoint("rod", ROD), relative_to=fm.BeamPoint("rod", 0.0))
    m.add_sensor("pin", "position", fm.BodyPoint("crank", (CRANK, 0.0)))
    return m


def crank_angle(result: fm.SimulationResult) -> np.ndarray:
    """θ [rad] from the crank pin's position, continued through ±π."""
    return np.unwrap(np.arctan2(result.sensors["pin_y"], result.sensors["pin_x"]))


def run(model: fm.Model) -> fm.SimulationResult:
    return model.simulate(T_END, fm.SolverOptions(dt=1e-4, output_interval=2e-4, record_state=False))


def steady_peak(result: fm.SimulationResult) -> float:
    """Largest |σ| [Pa] at mid-span over the last revolution."""
    sigma = np.asarray(result.sensors["sigma_mid"])
    return float(np.abs(sigma[result.t >= STEADY_FROM - 1e-12]).max())


def test_a_consistent_start_at_full_speed_reaches_the_smooth_start_s_steady_stress() -> None:
    spin_up = fm.Ramp(start_time=0.0, end_time=0.2, start_value=0.0, end_value=OMEGA)
    smooth = run(slider_crank(spin_up, consistent=False))
    full = run(slider_crank(OMEGA, consistent=True))
    assert smooth.stats["warnings"] == [] and full.stats["warnings"] == []
    # the motor's angle follows its speed: θ = ωt, and for the ramp ∫ω = ω(t − 0.1) after 0.2 s
    np.testing.assert_allclose(crank_angle(full), OMEGA * full.t, rtol=0, atol=1e-8)
    late = smooth.t >= 0.2
    np.testing.assert_allclose(crank_angle(smooth)[late], OMEGA * (smooth.t[late] - 0.1), atol=1e-8)
    peak_smooth, peak_full = steady_peak(smooth), steady_peak(full)
    # inertia bending of the rod: about ρA ω² r L² / (9√3) / (I/c) = 0.3 GPa
    assert 1e8 < peak_smooth < 1e9
    assert peak_full == pytest.approx(peak_smooth, rel=0.02)
    # started consistently, the stress never goes far beyond the steady state; started from rest it doubles
    assert np.abs(full.sensors["sigma_mid"]).max() < 1.05 * peak_smooth
    rest = run(slider_crank(OMEGA, consistent=False))
    assert np.abs(rest.sensors["sigma_mid"]).max() > 1.5 * peak_smooth


def test_a_start_at_full_speed_from_rest_is_warned_about() -> None:
    """The crank driven at 150 rad/s with every part at rest: the start-up gives the rod an impulse, and says so."""
    model = slider_crank(OMEGA, consistent=False)
    result = model.simulate(0.01, fm.SolverOptions(dt=1e-4, record_state=False))
    (warning,) = [w for w in result.stats["warnings"] if w.startswith("start-up")]
    # the largest correction: the rod's slope rate at the crank pin, ωr/L·… from rest to 969 1/s
    assert "add_beam(velocity=" in warning and "beam 'rod', node 0, y′ by 9.69" in warning


def test_a_rigid_velocity_field_has_the_rigid_kinetic_energy() -> None:
    """A free straight beam turning at ω about its first point while that point moves at v: T = ½m|v|² + m v·(ω ẑ ×
    L/2 e_x) + ½(mL²/3)ω², exact for the cubic ANCF interpolation (it holds linear fields)."""
    length, omega, v = 0.4, 3.0, (0.5, -0.2)
    section = fm.circular_section(0.002)
    m = fm.Model(gravity=(0.0, 0.0))
    m.add_beam("b", [(0.1, 0.2), (0.1 + length, 0.2)], 5, section, STEEL, velocity=v, angular_velocity=omega)
    result = m.simulate(1e-4, fm.SolverOptions(dt=1e-4))
    mass = STEEL.density * section.area * length
    expected = 0.5 * mass * (v[0] ** 2 + v[1] ** 2) + mass * v[1] * omega * length / 2
    expected += 0.5 * mass * length**2 / 3 * omega**2
    assert result.energies.kinetic[0] == pytest.approx(expected, rel=1e-12)


def test_node_velocities_are_taken_as_given() -> None:
    section = fm.circular_section(0.002)
    m = fm.Model(gravity=(0.0, 0.0))
    rows = np.array([[0.0, 1.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]])
    m.add_beam("b", [(0.0, 0.0), (0.4, 0.0)], 2, section, STEEL, node_velocities=rows)
    result = m.simulate(1e-4, fm.SolverOptions(dt=1e-4))
    mass = STEEL.density * section.area * 0.4
    assert result.energies.kinetic[0] == pytest.approx(0.5 * mass, rel=1e-12)
    with pytest.raises(fm.ModelError, match="the mesh has 3 nodes"):
        bad = fm.Model()
        bad.add_beam("b", [(0.0, 0.0), (0.4, 0.0)], 2, section, STEEL, node_velocities=rows[:2])
        bad.assemble()
    with pytest.raises(fm.ModelError, match="not both"):
        fm.Model().add_beam("b", [(0, 0), (1, 0)], 2, section, STEEL, node_velocities=rows, angular_velocity=1.0)


def test_a_linear_function_never_stops() -> None:
    """θ = ωt as ``Linear`` keeps the wheel turning at 150 rad/s for the whole second (a ``Ramp`` would hold its end
    value after its end time, as documented)."""
    m = fm.Model(gravity=(0.0, 0.0))
    m.add_rigid_body("wheel", 1.0, 1e-3, (0.0, 0.0), velocity=(0.0, 0.0, OMEGA))
    m.add_pin_to_ground("axle", fm.BodyPoint("wheel"))
    m.add_prescribed_motion("drive", "wheel", theta=fm.Linear(OMEGA))
    m.add_sensor("rim", "velocity", fm.BodyPoint("wheel", (0.1, 0.0)))
    result = m.simulate(1.0, fm.SolverOptions(dt=1e-3, record_state=False))
    speed = np.hypot(result.sensors["rim_vx"], result.sensors["rim_vy"])
    np.testing.assert_allclose(speed, 0.1 * OMEGA, rtol=1e-9)
    assert result.stats["warnings"] == []


def test_a_motor_refuses_what_is_not_a_speed() -> None:
    m = fm.Model()
    m.add_rigid_body("wheel", 1.0, 1e-3, (0.0, 0.0))
    with pytest.raises(fm.ModelError, match="give at least one of omega, vx, vy"):
        m.add_motor("motor", "wheel")
    with pytest.raises(fm.ModelError, match="must be a speed whose integral is exact"):
        m.add_motor("motor", "wheel", omega=fm.Integral(1.0))
    with pytest.raises(fm.ModelError, match="no rigid body named 'drum'"):
        m.add_motor("motor", "drum", omega=1.0)


EXAMPLE = Path(__file__).parents[1] / "examples" / "slider_crank" / "slider_crank.toml"


def test_the_example_file_is_the_tested_model() -> None:
    """examples/slider_crank builds exactly the consistently started model of the test above, and checks."""
    assert load_model_file(EXAMPLE).build().to_spec() == slider_crank(OMEGA, consistent=True).to_spec()
    checked = CliRunner().invoke(app, ["check", str(EXAMPLE)])
    assert checked.exit_code == 0, checked.output


def test_model_files_take_linear_and_integral_functions_and_node_velocities(tmp_path: Path) -> None:
    text = EXAMPLE.read_text()
    text = text.replace(
        'angular_velocity = "-25 rad/s"   # −ωr/L: the rod turns about the slider\'s pin\nabout = ["0.35 m", 0.0]',
        "node_velocities = [" + ", ".join(f"[0.0, {7.5 * (1 - k / 6):g}, 0.0, -25.0]" for k in range(7)) + "]",
    )
    text = text.replace(
        'type = "motor"\nbody = "crank"\nomega = "150 rad/s"',
        'type = "prescribed_motion"\nbody = "crank"\n'
        'theta = { kind = "integral", rate = { kind = "linear", slope = 0.0, offset = 150.0 } }',
    )
    path = tmp_path / "variant.toml"
    path.write_text(text)
    model = load_model_file(path).build()
    spec = model.to_spec()
    assert spec["beams"][0]["velocity"]["kind"] == "nodes"
    (motor,) = [j for j in spec["joints"] if j["type"] == "prescribed"]
    rate = {"kind": "linear", "slope": 0.0, "offset": 150.0}
    assert motor["function"] == {"kind": "integral", "rate": rate, "initial": 0.0}
    result = model.simulate(2e-3, fm.SolverOptions(dt=1e-4, record_state=False))
    assert not [w for w in result.stats["warnings"] if w.startswith("start-up")]
