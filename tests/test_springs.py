"""A one-way (tension-only) spring, as a dropper or a cable: a mass hanging on it, released slack, against the
piecewise exact motion of free fall and harmonic oscillation."""

from __future__ import annotations

import math
import warnings

import flexmbd as fm
import numpy as np
import pytest

MASS, STIFFNESS, REST, DROP, G = 1.0, 1000.0, 1.0, 0.05, 9.81  # kg, N/m, m, m, m/s²


def test_a_mass_on_a_tension_only_spring_falls_freely_while_it_is_slack_and_bounces() -> None:
    """The mass starts at rest DROP = 5 cm above the point where the spring (k = 1e3 N/m, L₀ = 1 m) becomes taut.
    It falls freely to it (v₀ = √(2g·DROP)), swings on the spring about −mg/k with amplitude A = √((mg/k)² + (v₀/ω)²)
    down to −mg/k − A = 42.6 mm below it, and is thrown back up as the spring goes slack again: period
    2√(2·DROP/g) + (2π − 2 arccos((mg/k)/A))/ω = 0.3205 s, back to its start (no energy lost). Lowest point within
    1e-6 m (5e-8 measured), the period within 2e-4 s (7e-5: the step, 1e-4 s, meets the engagement at its own
    times), each apex within 1e-6 m of the start (1.2e-7), and while slack the mass's acceleration is −g: the spring
    never pushes."""
    model = fm.Model(gravity=(0.0, -G))
    model.add_rigid_body("mass", mass=MASS, inertia=1e-3, position=(0.0, -REST + DROP))
    model.add_spring(
        "dropper", fm.Ground((0.0, 0.0)), fm.BodyPoint("mass"), STIFFNESS, rest_length=REST, tension_only=True
    )
    model.add_sensor("y", "position", fm.BodyPoint("mass"))
    model.add_sensor("a", "acceleration", fm.BodyPoint("mass"))
    with warnings.catch_warnings():
        warnings.simplefilter("error", fm.QualityWarning)
        result = model.simulate(1.0, fm.SolverOptions(dt=1e-4, rho_inf=1.0, output_interval=1e-4))
    omega = math.sqrt(STIFFNESS / MASS)
    v0, sag = math.sqrt(2 * G * DROP), MASS * G / STIFFNESS
    amplitude = math.hypot(sag, v0 / omega)
    period = 2 * math.sqrt(2 * DROP / G) + (2 * math.pi - 2 * math.acos(sag / amplitude)) / omega
    t, y = result.t, result.sensors["y_y"] + REST
    assert np.min(y) == pytest.approx(-sag - amplitude, abs=1e-6)
    tops = [k for k in range(1, len(t) - 1) if y[k] >= y[k - 1] and y[k] > y[k + 1]]
    assert len(tops) == 3 and np.diff(t[tops]) == pytest.approx(period, abs=2e-4)
    assert y[tops] == pytest.approx(DROP, abs=1e-6)
    slack = y > 1e-4
    assert np.all(np.abs(result.sensors["a_ay"][slack] + G) < 1e-6)
