"""A mass crossing a simply supported beam at constant speed: the mid-span deflection history of flexmbd's rigid
body on a sliding joint with prescribed s(t) = c·t against the modal equations of the Euler–Bernoulli beam with the
moving mass's inertia coupled in (Frýba, Vibration of Solids and Structures under Moving Loads, 3rd ed. 1999, ch. 6
"A moving mass"; Ouyang, "Moving-load dynamic problems: A tutorial (with a brief overview)", Mech. Syst. Signal
Process. 25 (2011) 2039–2060, § 3).

The beam (ρA, EI, length L, pinned at both ends, no gravity) carries a body of mass m pushed down by a constant force
F; the body follows the beam's centre line at x = ct, so its deflection (downward) is z(t) = w(ct, t) and

    z̈ = w_tt + 2c w_xt + c² w_xx     at x = ct        (the convective terms of the moving point).

With w(x, t) = Σ_j φ_j(x) η_j(t), φ_j = sin(jπx/L), ω_j = (jπ/L)²√(EI/ρA), the beam sees the point force
F − m z̈ at x = ct, and Galerkin's method gives, while the mass is on the beam (0 ≤ t ≤ L/c),

    M(t) η̈ + C(t) η̇ + K(t) η = F(t),
    M_jk = δ_jk ρAL/2 + m φ_j φ_k,   C_jk = 2mc φ_j φ_k′,   K_jk = δ_jk (ρAL/2) ω_j² + mc² φ_j φ_k″,   F_j = F φ_j,

with every φ evaluated at x = ct, integrated by scipy's DOP853 at rtol 1e-10 (M⁻¹ by Sherman–Morrison: M is
diagonal plus rank one). With m = 0 it is the moving force of tests/test_moving_load.py, whose closed-form series
checks the integration.
"""

from __future__ import annotations

import math
import warnings

import flexmbd as fm
import numpy as np
import pytest
from conftest import report
from scipy.integrate import solve_ivp

E, WIDTH, HEIGHT, RHO = 210e9, 0.1, 0.2, 7850.0
LENGTH, ELEMENTS = 10.0, 16
AREA, SECOND_MOMENT = WIDTH * HEIGHT, WIDTH * HEIGHT**3 / 12
LINE_MASS = RHO * AREA  # kg/m
BEAM_MASS = LINE_MASS * LENGTH  # 1570 kg
STEEL = fm.Material(youngs_modulus=E, density=RHO)
OMEGA_1 = (math.pi / LENGTH) ** 2 * math.sqrt(E * SECOND_MOMENT / LINE_MASS)  # 29.5 rad/s
CRITICAL = OMEGA_1 * LENGTH / math.pi  # 93.8 m/s
# A constant force, not the body's weight: 1 kN keeps the deflection near 2 mm (L/5000), where the membrane effect of
# the two fixed pins (the axial force of the stretched centre line, ∝ F²) stays near 1e-3 of the bending response.
FORCE = 1e3  # N
MASS = 0.5 * BEAM_MASS  # 785 kg: half the beam's mass, whose inertia changes the response by 40–70 % of its peak
MODES, FEWER_MODES = 24, 12
TOLERANCE = 0.01  # of the peak deflection: the project's target for this truth test


def modal_mid_span(c: float, mass: float, t: np.ndarray, modes: int = MODES) -> np.ndarray:
    """Mid-span deflection w(L/2, t) [m] (downward) of the modal equations above while the mass is on the beam."""
    k = np.arange(1, modes + 1) * math.pi / LENGTH
    stiffness = (k * k * math.sqrt(E * SECOND_MOMENT / LINE_MASS)) ** 2  # ω_j²
    half = BEAM_MASS / 2

    def rhs(time: float, y: np.ndarray) -> np.ndarray:
        eta, rate = y[:modes], y[modes:]
        x = c * time
        phi, slope = np.sin(k * x), k * np.cos(k * x)
        convective = 2 * c * slope @ rate - c * c * (k * k * phi) @ eta  # 2c w_xt + c² w_xx under the mass
        f = FORCE * phi - half * stiffness * eta - mass * convective * phi
        acceleration = (f - mass * phi * (phi @ f) / (half + mass * phi @ phi)) / half  # (half·I + m φφᵀ)⁻¹ f
        return np.concatenate([rate, acceleration])

    sol = solve_ivp(rhs, (0.0, t[-1]), np.zeros(2 * modes), method="DOP853", t_eval=t, rtol=1e-10, atol=1e-14)
    assert sol.success
    return np.sin(k * LENGTH / 2) @ sol.y[:modes]


def moving_force_series(c: float, t: np.ndarray, modes: int = MODES) -> np.ndarray:
    """Frýba's closed form for the force alone (m = 0), w(L/2, t) = (2F/(ρAL)) Σ_j sin(jπ/2)·(sin Ω_j t −
    (Ω_j/ω_j) sin ω_j t)/(ω_j² − Ω_j²), Ω_j = jπc/L (no speed here is critical for any mode)."""
    w = np.zeros_like(t)
    for j in range(1, modes + 1):
        big, small = j * math.pi * c / LENGTH, j * j * OMEGA_1
        w += math.sin(j * math.pi / 2) * (np.sin(big * t) - big / small * np.sin(small * t)) / (small**2 - big**2)
    return 2 * FORCE / BEAM_MASS * w


def crossing(c: float) -> fm.SimulationResult:
    """flexmbd: the body starts on the left support at the speed c of its drive, s(t) = c·t, until s = L."""
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_beam("girder", [(0.0, 0.0), (LENGTH, 0.0)], ELEMENTS, fm.rectangular_section(WIDTH, HEIGHT), STEEL)
    model.add_pin_to_ground("left", fm.BeamPoint("girder", 0.0))
    model.add_pin_to_ground("right", fm.BeamPoint("girder", LENGTH))
    # free to turn on the joint, and no moment turns it (the joint and the force act at its centre of mass)
    model.add_rigid_body("cart", mass=MASS, inertia=1e-3, position=(0.0, 0.0), velocity=(c, 0.0, 0.0))
    model.add_sliding_joint("track", fm.BodyPoint("cart", (0.0, 0.0)), "girder", position=fm.Linear(c))
    model.add_force("load", fm.BodyPoint("cart", (0.0, 0.0)), (0.0, -FORCE))
    model.add_sliding_sensor("wheel", "track")
    model.add_sensor("mid", "position", fm.BeamPoint("girder", LENGTH / 2))
    duration = LENGTH / c
    # ρ∞ = 0.9: with ρ∞ = 1 (no numerical damping) the sliding joint's forces grow exponentially from round-off
    # once its point moves along the beam, for any step size, and the run fails
    options = fm.SolverOptions(dt=duration / 2000, rho_inf=0.9, output_interval=duration / 400, record_state=False)
    with warnings.catch_warnings():
        warnings.simplefilter("error", fm.QualityWarning)
        return model.simulate(duration, options)


def test_the_modal_reference_without_the_mass_is_frybas_moving_force_series() -> None:
    c = 0.5 * CRITICAL
    t = np.linspace(0.0, LENGTH / c, 201)
    series = moving_force_series(c, t)
    error = np.abs(modal_mid_span(c, 0.0, t) - series).max() / np.abs(series).max()
    report("modal reference, m = 0", relative_error=error)
    assert error < 1e-6


@pytest.mark.parametrize("ratio", [0.25, 0.5])
def test_a_mass_crossing_a_simply_supported_beam_matches_the_coupled_modal_equations(ratio: float) -> None:
    """At c/c_cr = 0.25 and 0.5 with m = ρAL/2. Measured: within 7e-4 and 1.1e-3 of the peak, mostly the membrane
    effect of the fixed pins (a tenth of the force gives 1e-4); 32 elements or twice the steps change it by < 1e-4."""
    c = ratio * CRITICAL
    result = crossing(c)
    t = np.asarray(result.t)
    np.testing.assert_allclose(result.sensors["wheel_arc_length"], c * t, rtol=0, atol=1e-9 * LENGTH)
    np.testing.assert_allclose(result.sensors["wheel_velocity"], c, rtol=1e-9)
    exact = modal_mid_span(c, MASS, t)
    peak = np.abs(exact).max()
    truncation = np.abs(modal_mid_span(c, MASS, t, FEWER_MODES) - exact).max() / peak
    assert truncation < 1e-3  # measured 2e-4: the series has converged far below the tolerance
    deflection = -np.asarray(result.sensors["mid_y"])
    error = np.abs(deflection - exact).max() / peak
    # the mass matters: the moving force alone is off by far more than the tolerance, so this test can fail
    inertia = np.abs(moving_force_series(c, t) - exact).max() / peak
    report(f"moving mass c/c_cr = {ratio}", peak=peak, relative_error=error, truncation=truncation, inertia=inertia)
    assert inertia > 10 * TOLERANCE
    assert error < TOLERANCE
