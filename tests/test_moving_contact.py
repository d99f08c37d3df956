"""A pantograph-like head running at half the wave speed along a tensioned wire, against the moving-mass solution of
the string (the wire's bending is small here: √(EI/T) = 8 cm).

A mass m pushed down by F at a point moving at speed v < c = √(T/ρA) along an infinite string at rest: ahead of
it the string carries w = f(x − ct), behind it w = g(x + ct), and both equal the mass's height y(t) at x = vt, so
the slopes are w_x = −ẏ/(c − v) ahead and ẏ/(c + v) behind. A moving point force P on the string, with w continuous
there ([w_t] = −v[w_x]), balances P = −T(1 − v²/c²)[w_x] (the string's momentum flux through the moving point takes
the share v²/c²), so the string holds the mass with −(2T/c) ẏ whatever v is, and

    m ÿ = −F − (2T/c) ẏ:   y = −(F/β)(t − (m/β)(1 − e^(−βt/m))),  N = F(1 − e^(−βt/m)),  β = 2T/c,

while the wedge grows with the slopes F/(2T(1 − v/c)) ahead and F/(2T(1 + v/c)) behind (F/T and F/3T at v = c/2),
until a wave comes back from an end. The head is carried by a contact: a circle on the body pressing the wire's
upper surface, its force spread over the contact length; a bilateral sliding joint instead makes the body follow
the curvature the cubic elements change at each node, and its force spikes (see flexmbd.solver's spike watch).
"""

from __future__ import annotations

import math
import warnings

import flexmbd as fm
import numpy as np
import pytest
from conftest import report

TENSION, LINE_MASS, E, DIAMETER = 2e4, 1.08, 1.2e11, 0.0124  # a 120 mm² copper contact wire at 20 kN
SECTION = fm.circular_section(DIAMETER)
WAVE_SPEED = math.sqrt(TENSION / LINE_MASS)  # 136 m/s
SPEED = 0.5 * WAVE_SPEED
LENGTH, START = 30.0, 7.5  # m: a wave is back at the head at L/c = 0.22 s, the front ahead at the far end at 0.165 s
MASS, FORCE, RADIUS = 10.0, 120.0, 0.05
BETA = 2 * TENSION / WAVE_SPEED
T_END = 0.15


def run(elements: int, shoe: bool = True, sensors: bool = False) -> tuple[fm.SimulationResult, float]:
    """The head from x = 7.5 m at v = c/2 under F, on a contact (``shoe``) or a sliding joint; with ``sensors`` the
    wire's stress under the head (top and bottom fibres), 8 m behind it and where the head ends; (result, lift)."""
    m = fm.Model(gravity=(0.0, 0.0))
    copper = fm.Material(youngs_modulus=E, density=LINE_MASS / SECTION.area)
    m.add_beam("wire", [(0.0, 0.0), (LENGTH, 0.0)], elements, SECTION, copper, prestrain=TENSION / (E * SECTION.area))
    m.add_pin_to_ground("left", fm.BeamPoint("wire", 0.0))
    m.add_pin_to_ground("right", fm.BeamPoint("wire", LENGTH))
    lift = RADIUS + DIAMETER / 2 if shoe else 0.0
    m.add_rigid_body("head", mass=MASS, inertia=1e-3, position=(START, lift), velocity=(SPEED, 0.0, 0.0))
    if shoe:
        m.add_prescribed_motion("run", "head", x=fm.Linear(SPEED, offset=START), theta=fm.Constant(0.0))
        m.add_contact("shoe", "wire", fm.Circle(fm.BodyPoint("head"), RADIUS), stiffness=9e6)
        m.add_contact_sensor("touch", "shoe")
    else:
        m.add_sliding_joint("run", fm.BodyPoint("head"), "wire", position=fm.Linear(SPEED, offset=START))
        m.add_sliding_sensor("touch", "run")
    m.add_force("push", fm.BodyPoint("head"), (0.0, -FORCE))
    m.add_sensor("head", "position", fm.BodyPoint("head"))
    if sensors:
        for fibre in ("top", "bottom"):
            m.add_stress_sensor(f"under_{fibre}", "wire", 0.0, fibre, follows="shoe" if shoe else "run")
        m.add_stress_sensor("behind", "wire", -8.0, "top", follows="shoe" if shoe else "run")
        m.add_stress_sensor("end", "wire", START + SPEED * T_END, "top")
    options = fm.SolverOptions(dt=(LENGTH / elements) / SPEED / 10, output_interval=1e-3, state_interval=T_END)
    return m.simulate(T_END, options), lift


def test_a_head_at_half_the_wave_speed_follows_the_moving_mass_solution_of_the_string() -> None:
    """The head's fall within 1.5 % of its largest (0.77 % measured: the wedge stretches the wire, T grows by 1.3 %,
    β ∝ √T), its normal force within 1.5 % of F(1 − e^(−βt/m)) on average once the contact has settled (t > 0.06 s,
    measured 0.6 %), and the wedge's slopes at 0.5–2 m ahead and behind within 3 % of F/T and F/3T (1.6 %, the same
    stretch). The force's ripple as the contact crosses elements falls with the mesh: 5.0 %, 1.4 % and 0.47 % of F
    at 0.4, 0.2 and 0.1 m elements (order 1.7); no spikes."""
    ripples = []
    for elements in (75, 150, 300):
        with warnings.catch_warnings():
            warnings.simplefilter("error", fm.QualityWarning)
            result, lift = run(elements)
        t = result.t
        fall = result.sensors["head_y"] - lift
        exact = -(FORCE / BETA) * (t - (MASS / BETA) * (1 - np.exp(-BETA * t / MASS)))
        assert np.max(np.abs(fall - exact)) < 0.015 * np.max(np.abs(exact))
        settled = t > 0.06
        deviation = (result.sensors["touch_normal_force"] - FORCE * (1 - np.exp(-BETA * t / MASS)))[settled] / FORCE
        assert abs(np.mean(deviation)) < 0.015
        ripples.append(float(np.max(np.abs(deviation - np.mean(deviation)))))
        _, positions = result.centre_line("wire", 5)
        line, head = positions[-1], START + SPEED * result.state_t[-1]

        def slope(a: float, b: float, line: np.ndarray = line) -> float:
            return float((np.interp(b, line[:, 0], line[:, 1]) - np.interp(a, line[:, 0], line[:, 1])) / (b - a))

        ahead, behind = slope(head + 0.5, head + 2.0), slope(head - 2.0, head - 0.5)
        assert ahead == pytest.approx(FORCE / TENSION, rel=0.03)
        assert -behind == pytest.approx(FORCE / (3 * TENSION), rel=0.03)
    report("head at c/2 on a string", ripple_of_F=ripples)
    assert ripples[1] < 0.5 * ripples[0] and ripples[2] < 0.5 * ripples[1] and ripples[2] < 0.01


def test_a_head_on_a_sliding_joint_at_speed_is_warned_about() -> None:
    """The same head on a bilateral sliding joint: its normal force swung by ±8e6 N about 120 N with a quarter of the
    steps rejected, and the run said nothing about its force. Now the spike watch names the joint and the remedy."""
    with pytest.warns(fm.QualityWarning) as caught:
        run(75, shoe=False)
    spikes = [str(w.message) for w in caught if "normal force spikes" in str(w.message)]
    assert len(spikes) == 1 and "sliding joint 'run'" in spikes[0] and "add_contact" in spikes[0]


def test_a_stress_sensor_follows_the_head() -> None:
    """A stress sensor that follows the contact reads the section under the head at every output. Its bending moment
    M = (σ_bottom − σ_top) I/D is that of the wire as a beam under the moving frame's effective tension
    T(1 − v²/c²): a point load N gives M = N ℓ/2, ℓ = √(EI/(T(1 − v²/c²))) = 9.6 cm, and the contact's parabolic
    pressure over its patch a = 2√(2(R + h)δ) ≈ 2 cm takes the mean of (Nℓ/2) e^(−|x|/ℓ) over it (0.96): within 1 %
    (0.04 % measured). At the last output it reads what a fixed sensor where
    the head then is reads; 8 m behind the head it is off the beam (NaN) until the head has run 0.5 m."""
    result, _ = run(300, sensors=True)
    t, sensors = result.t, result.sensors
    settled = t > 0.06
    moment = (sensors["under_bottom"] - sensors["under_top"])[settled] * SECTION.second_moment / DIAMETER
    ell = math.sqrt(E * SECTION.second_moment / (TENSION * (1 - (SPEED / WAVE_SPEED) ** 2)))
    patch = 2 * np.sqrt(2 * (RADIUS + DIAMETER / 2) * -sensors["touch_gap"][settled])
    x = np.linspace(-0.5, 0.5, 2001)[None, :] * patch[:, None]
    pressure = 1 - (2 * x / patch[:, None]) ** 2
    spread = np.trapezoid(pressure * np.exp(-np.abs(x) / ell), x, axis=1) / np.trapezoid(pressure, x, axis=1)
    expected = sensors["touch_normal_force"][settled] * ell / 2 * spread
    assert np.mean(moment / expected) == pytest.approx(1.0, abs=0.01)
    assert np.std(moment / expected) < 0.01
    assert sensors["under_top"][-1] == pytest.approx(sensors["end"][-1], rel=1e-4)
    behind = sensors["behind"]
    assert np.all(np.isnan(behind[SPEED * t < 0.5 - 1e-9])) and np.all(np.isfinite(behind[SPEED * t > 0.5 + 1e-3]))
    report("stress under the head", moment_over_expected=float(np.mean(moment / expected)))


def test_a_stress_sensor_follows_only_a_point_of_its_beam() -> None:
    """Following a name that is not a contact or sliding joint of the beam is refused, naming those it has."""
    m = fm.Model()
    m.add_beam("wire", [(0.0, 0.0), (1.0, 0.0)], 4, SECTION, fm.Material(youngs_modulus=E, density=8900.0))
    m.add_clamp("root", fm.BeamPoint("wire", 0.0))
    m.add_contact("pin", "wire", fm.Circle(fm.Ground((0.5, -0.1)), 0.05), stiffness=1e6)
    with pytest.raises(fm.ModelError) as e:
        m.add_stress_sensor("moving", "wire", 0.0, follows="root")
    assert e.value.parameter == "quantity.follows" and "'root'" in str(e.value) and '["pin"]' in str(e.value)
