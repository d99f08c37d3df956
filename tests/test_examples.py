"""The worked examples, each checked against an independent estimate: the resonant cantilever's root stress and
fatigue life against the mode-1 estimate of Euler–Bernoulli theory, the flexible double pendulum's energy balance
and its stiff limit against the rigid double pendulum (scipy); the slider-crank is checked in test_start_up.py."""

from __future__ import annotations

import math
from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.io.model_file import load_model_file
from scipy.integrate import solve_ivp

EXAMPLES = Path(__file__).parents[1] / "examples"
BETA_L = 1.8751040687  # first root of cos βL cosh βL = −1


def test_the_resonant_cantilever_meets_the_mode_1_estimate() -> None:
    """Forced at its first natural frequency with 1 % damping, the strip's steady root stress amplitude is the
    mode-1 resonance σ = E(h/2)·2β²·η, η = F₀φ(L)/(2ζω²·ρAL) with the clamped–free mode normalized to ∫φ² = L
    (φ(L) = 2, φ″(0) = 2β²); the higher modes add their static share, about ζ·(ω₁/ω₂)² ≈ 3e-4 of it. The life
    over the steady state is N(2σ)/f."""
    loaded = load_model_file(EXAMPLES / "resonant_cantilever" / "resonant_cantilever.toml")
    model = loaded.build()
    modal = model.modal(1)
    f1, zeta = float(modal.frequencies[0]), float(modal.damping_ratios[0])
    assert f1 == pytest.approx(18.56707, rel=1e-6) and zeta == pytest.approx(0.01, rel=1e-5)
    youngs, rho, b, h, length, force = 210e9, 7850.0, 0.02, 0.002, 0.3, 0.05
    w1 = 2 * math.pi * f1
    eta = force * 2.0 / (2 * zeta * w1**2 * rho * b * h * length)
    sigma = youngs * h / 2 * 2 * (BETA_L / length) ** 2 * eta
    result = model.simulate(loaded.spec.solver.t_end, loaded.spec.solver.options(record_state=True))
    steady = result.t >= 6.0
    amplitude = np.abs(result.sensors["root_stress"][steady]).max()
    assert amplitude == pytest.approx(sigma, rel=0.01)
    assert 6e7 < amplitude < 7e7
    beam = fm.fatigue.assess_beam(result, "strip", fm.fatigue.SNCurve.eurocode3(71e6), t_start=6.0)
    assert beam.worst[1] == 0.0  # at the root
    life = fm.fatigue.SNCurve.eurocode3(71e6).cycles_to_failure(2 * sigma) / f1 / 3600
    assert beam.life_hours == pytest.approx(life, rel=0.04)  # 1 % in stress is 3 % in life (m = 3), ½ % the window


def double_pendulum(height: float, **options: float) -> fm.Model:
    """Two steel strips of 0.25 m (20 mm wide, ``height`` thick), pinned to the ground and to each other, released
    horizontal under gravity."""
    steel = fm.Material(youngs_modulus=210e9, density=7850.0)
    section = fm.rectangular_section(0.02, height)
    m = fm.Model()
    m.add_beam("upper", [(0.0, 0.0), (0.25, 0.0)], 6, section, steel, **options)
    m.add_beam("lower", [(0.25, 0.0), (0.5, 0.0)], 6, section, steel, **options)
    m.add_pin_to_ground("pivot", fm.BeamPoint("upper", 0.0))
    m.add_revolute("elbow", fm.BeamPoint("upper", 0.25), fm.BeamPoint("lower", 0.0))
    m.add_sensor("knee", "position", fm.BeamPoint("upper", 0.25))
    m.add_sensor("tip", "position", fm.BeamPoint("lower", 0.25))
    return m


def rigid_double_pendulum(t: np.ndarray, length: float = 0.25, g: float = 9.81) -> np.ndarray:
    """Tip (x, y) [m] of two uniform rigid bars (mass m, length l, I = ml²/12 each), pinned, released horizontal:
    Lagrange's equations in the absolute angles θ₁, θ₂ from the x axis, integrated by scipy."""
    bar = length

    def rhs(_: float, s: np.ndarray) -> np.ndarray:
        a, b, wa, wb = s
        c = math.cos(a - b)
        # mass matrix (per unit bar mass) and the rest, T = ½(4/3 l² ωa² + 1/3 l² ωb² + l² c ωa ωb)
        mass = np.array([[4 / 3 * bar**2, 0.5 * bar**2 * c], [0.5 * bar**2 * c, 1 / 3 * bar**2]])
        sn = math.sin(a - b)
        force = np.array(
            [
                -0.5 * bar**2 * sn * wb**2 - 1.5 * g * bar * math.cos(a),
                0.5 * bar**2 * sn * wa**2 - 0.5 * g * bar * math.cos(b),
            ]
        )
        acc = np.linalg.solve(mass, force)
        return np.array([wa, wb, acc[0], acc[1]])

    sol = solve_ivp(rhs, (t[0], t[-1]), [0.0, 0.0, 0.0, 0.0], t_eval=t, rtol=1e-11, atol=1e-12)
    a, b = sol.y[0], sol.y[1]
    return bar * np.column_stack([np.cos(a) + np.cos(b), np.sin(a) + np.sin(b)])


def test_a_stiff_double_pendulum_is_the_rigid_one() -> None:
    """With bars 10 mm thick (static sag 4e-6 of their length) the tip follows the rigid double pendulum over its
    first swing."""
    result = double_pendulum(0.01).simulate(0.4, fm.SolverOptions(dt=2e-4, output_interval=1e-2, record_state=False))
    rigid = rigid_double_pendulum(result.t)
    tip = np.column_stack([result.sensors["tip_x"], result.sensors["tip_y"]])
    assert np.abs(tip - rigid).max() < 1e-3 * 0.5


def test_the_flexible_double_pendulum_keeps_its_energy() -> None:
    """The example: 0.5 mm strips (static sag 3 % of their length) whip as they swing; without damping and with
    ρ∞ = 1 the energy balance T + U + V_g stays within 1e-4 of the energy exchanged (measured: 4e-6)."""
    loaded = load_model_file(EXAMPLES / "double_pendulum" / "double_pendulum.toml")
    model = loaded.build()
    assert model.to_spec() == double_pendulum(0.0005).to_spec()
    result = model.simulate(loaded.spec.solver.t_end, loaded.spec.solver.options(record_state=True))
    energies = result.energies
    exchanged = np.abs(energies.gravity - energies.gravity[0]).max()
    assert exchanged > 0.08  # J: the strips (39 g) fall by about their length
    assert np.abs(energies.balance - energies.balance[0]).max() < 1e-4 * exchanged
    assert np.abs(energies.strain).max() > 2e-3 * exchanged  # and they bend (0.5 % of it at the most)
