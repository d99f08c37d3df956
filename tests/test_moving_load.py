"""A constant force crossing a simply supported beam at constant speed (Frýba, Vibration of Solids and Structures
under Moving Loads, ch. 1): the mid-span deflection history against the modal series of the Euler–Bernoulli beam,
for speed ratios c/c_cr = 0.1, 0.5 and 1 (c_cr = ω₁L/π, the speed at which the load crosses in half a period)."""

from __future__ import annotations

import math

import flexmbd as fm
import numpy as np
import pytest
from conftest import report

E, WIDTH, HEIGHT, RHO = 210e9, 0.1, 0.2, 7850.0
LENGTH, FORCE, ELEMENTS, MODES = 10.0, 1e3, 16, 40
AREA, SECOND_MOMENT = WIDTH * HEIGHT, WIDTH * HEIGHT**3 / 12
MASS = RHO * AREA  # kg/m
STEEL = fm.Material(youngs_modulus=E, density=RHO)
OMEGA_1 = (math.pi / LENGTH) ** 2 * math.sqrt(E * SECOND_MOMENT / MASS)
CRITICAL = OMEGA_1 * LENGTH / math.pi  # m/s


def modal_series(x: float, t: np.ndarray, c: float) -> np.ndarray:
    """Deflection w(x, t) [m] (along the force) while the force F is on the beam, 0 ≤ t ≤ L/c:
    (2F/(mL)) Σ_j sin(jπx/L)·(sin Ω_j t − (Ω_j/ω_j) sin ω_j t)/(ω_j² − Ω_j²), Ω_j = jπc/L, ω_j = j²ω₁; at
    Ω_j = ω_j the limit (sin ωt − ωt cos ωt)/(2ω²)."""
    w = np.zeros_like(t)
    for j in range(1, MODES + 1):
        big, small = j * math.pi * c / LENGTH, j * j * OMEGA_1
        if math.isclose(big, small, rel_tol=1e-9):
            term = (np.sin(small * t) - small * t * np.cos(small * t)) / (2 * small**2)
        else:
            term = (np.sin(big * t) - big / small * np.sin(small * t)) / (small**2 - big**2)
        w += math.sin(j * math.pi * x / LENGTH) * term
    return 2 * FORCE / (MASS * LENGTH) * w


@pytest.mark.parametrize("ratio", [0.1, 0.5, 1.0])
def test_a_force_crossing_a_simply_supported_beam_matches_the_modal_series(ratio: float) -> None:
    c = ratio * CRITICAL
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_beam("girder", [(0.0, 0.0), (LENGTH, 0.0)], ELEMENTS, fm.rectangular_section(WIDTH, HEIGHT), STEEL)
    model.add_pin_to_ground("left", fm.BeamPoint("girder", 0.0))
    model.add_pin_to_ground("right", fm.BeamPoint("girder", LENGTH))
    model.add_moving_force("axle", "girder", fm.Linear(c), (0.0, -FORCE))
    model.add_sensor("mid", "position", fm.BeamPoint("girder", LENGTH / 2))
    crossing = LENGTH / c
    options = fm.SolverOptions(dt=crossing / 2000, rho_inf=1.0, output_interval=crossing / 400, record_state=False)
    result = model.simulate(crossing, options)
    exact = modal_series(LENGTH / 2, result.t, c)
    deflection = -np.asarray(result.sensors["mid_y"])
    peak = np.abs(exact).max()
    error = np.abs(deflection - exact).max() / peak
    report(f"moving force c/c_cr = {ratio}", peak=peak, relative_error=error)
    # the series is exact for the continuum; 16 elements and 2000 steps per crossing are within 1e-3 of its peak
    assert error < 0.01


def test_a_moving_force_off_the_beam_does_nothing() -> None:
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_beam("girder", [(0.0, 0.0), (1.0, 0.0)], 4, fm.rectangular_section(0.02, 0.02), STEEL)
    model.add_clamp("root", fm.BeamPoint("girder", 0.0))
    model.add_moving_force("later", "girder", fm.Linear(1.0, offset=-1.0), (0.0, -1.0))  # reaches s = 0 at t = 1 s
    model.add_sensor("tip", "position", fm.BeamPoint("girder", 1.0))
    result = model.simulate(0.5, fm.SolverOptions(dt=1e-3, record_state=False))
    np.testing.assert_array_equal(result.sensors["tip_y"], 0.0)


def test_the_stress_sees_a_moving_force_inside_its_element() -> None:
    """Held at s = 0.3 L (inside an element) and solved statically, the moving force is the point force there:
    the same reactions, and from equilibrium the bending moment F·a·b/L under it and the shear jump F across it."""
    a = 0.3 * LENGTH
    section = fm.rectangular_section(WIDTH, HEIGHT)
    moments = []
    for moving in (True, False):
        model = fm.Model(gravity=(0.0, 0.0))
        model.add_beam("girder", [(0.0, 0.0), (LENGTH, 0.0)], 4, section, STEEL)
        model.add_pin_to_ground("left", fm.BeamPoint("girder", 0.0))
        model.add_pin_to_ground("right", fm.BeamPoint("girder", LENGTH))
        if moving:
            model.add_moving_force("axle", "girder", a, (0.0, -FORCE))
        else:
            model.add_force("axle", fm.BeamPoint("girder", a), (0.0, -FORCE))
        static = model.solve_static()
        forces = static.section_forces("girder", np.array([a, a - 0.01, a + 0.01]))
        moments.append((static.reactions["left"][1], forces.bending_moment[0, 0], forces.shear_force[0, 1:]))
    (r_moving, m_moving, q_moving), (r_point, m_point, _) = moments
    assert r_moving == pytest.approx(r_point, rel=1e-12) and r_moving == pytest.approx(FORCE * 0.7, rel=1e-6)
    # beam theory, to the membrane effect of the pinned ends (axial force × sag ≈ 2e-4 of the moment)
    assert abs(m_moving) == pytest.approx(FORCE * a * (LENGTH - a) / LENGTH, rel=1e-3)
    assert m_moving == pytest.approx(m_point, rel=1e-9)
    assert abs(q_moving[1] - q_moving[0]) == pytest.approx(FORCE, rel=1e-3)
