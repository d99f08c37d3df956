"""The worked examples, each checked against an independent estimate: the resonant cantilever's root stress and
fatigue life against the mode-1 estimate of Euler–Bernoulli theory, the flexible double pendulum's energy balance
and its stiff limit against the rigid double pendulum (scipy), the girder under a moving oscillator against the
coupled modal solution and the static stress, the strip drawn through a guide under a roller against beam theory
at rest and the friction of its contacts; the slider-crank is checked in test_start_up.py."""

from __future__ import annotations

import math
from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
from conftest import keep_for_gallery
from flexmbd.io.model_file import load_model_file
from scipy.integrate import solve_ivp

pytestmark = pytest.mark.slow  # processes, fuzz cases, studies or examples: the full tier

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
    result = loaded.simulate(model=model)
    keep_for_gallery(result, "resonant_cantilever")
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
    steel = fm.Material(youngs_modulus=210e9, density=7850.0, name="steel")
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
    result = loaded.simulate(model=model)
    keep_for_gallery(result, "double_pendulum")
    energies = result.energies
    exchanged = np.abs(energies.gravity - energies.gravity[0]).max()
    assert exchanged > 0.08  # J: the strips (39 g) fall by about their length
    assert np.abs(energies.balance - energies.balance[0]).max() < 1e-4 * exchanged
    assert np.abs(energies.strain).max() > 2e-3 * exchanged  # and they bend (0.5 % of it at the most)


def moving_oscillator(speed: float, t: np.ndarray, modes: int) -> tuple[np.ndarray, np.ndarray]:
    """Mid-span deflection of the girder and the body's drop from its initial level [m] (downward) while the axle of
    examples/moving_load crosses at ``speed``: the modal equations of the pinned Euler–Bernoulli girder (φ_j =
    sin(jπx/L), modal damping β ω_j² from the stiffness-proportional damping) loaded at x = ct by the wheel, whose
    deflection is z_w = w(ct, t) with z̈_w = w_tt + 2c w_xt + c² w_xx (as in test_moving_mass.py), and by the body on
    its suspension, m_b z̈_b = −S, S = k(z_b − z_w) + c_s(ż_b − ż_w): the girder takes W + S − m_w z̈_w at x = ct."""
    length, youngs, second_moment, line_mass, beta = 20.0, 210e9, 4e-3, 7850.0 * 0.03, 0.86e-3
    wheel, body, stiffness, damping, weight = 1000.0, 9000.0, 1421.2e3, 22.62e3, 98.1e3
    k = np.arange(1, modes + 1) * math.pi / length
    omega2 = (k * k * math.sqrt(youngs * second_moment / line_mass)) ** 2
    half = line_mass * length / 2

    def rhs(time: float, y: np.ndarray) -> np.ndarray:
        eta, rate, drop, sink = y[:modes], y[modes : 2 * modes], y[-2], y[-1]
        x = speed * time
        phi, slope = np.sin(k * x), k * np.cos(k * x)
        under, under_rate = phi @ eta, phi @ rate + speed * slope @ eta
        spring = stiffness * (drop - under) + damping * (sink - under_rate)
        convective = 2 * speed * slope @ rate - speed**2 * (k * k * phi) @ eta
        f = phi * (weight + spring - wheel * convective) - half * omega2 * (beta * rate + eta)
        acceleration = (f - wheel * phi * (phi @ f) / (half + wheel * phi @ phi)) / half  # Sherman–Morrison
        return np.concatenate([rate, acceleration, [sink, -spring / body]])

    sol = solve_ivp(rhs, (0.0, t[-1]), np.zeros(2 * modes + 2), method="LSODA", t_eval=t, rtol=1e-9, atol=1e-13)
    assert sol.success
    return np.sin(k * length / 2) @ sol.y[:modes], sol.y[-2]


def test_the_moving_oscillator_meets_its_modal_equations_and_the_static_estimate() -> None:
    """A 10 t axle (1 t wheel on a sliding joint at 20 m/s, 9 t body on a 2 Hz suspension) crossing a 20 m girder
    (7.42 Hz): (1) the mid-span deflection and the body's motion follow the modal equations of the girder with the
    oscillator coupled in (``moving_oscillator``), within 1 % of their peaks (measured: 1.0e-3, the membrane effect
    of the fixed pins, as a tenth of the weights gives 1e-4; 12 modes against 6 differ by 6e-4). (2) Crossing at
    2 m/s (c/c_cr = 0.007, quasi-static), the mid-span stress when the axle is at mid-span is the static one,
    σ = (WL/4 − N w₀)·z/I + N/A, where the two pins stretch the centre line by ε = (1/2L)∫w′² dx = 2.4 w₀²/L² of the
    point-load deflection w₀ = WL³/48EI (N = EAε adds 0.8 % to WL/4·z/I = 55.2 MPa); within 0.3 % (measured 3e-4).
    (3) The fatigue damage at the mid-span bottom fibre is that of the one cycle of the crossing's stress range
    there, 1/N(Δσ), within 1 % (measured 2e-6)."""
    path = EXAMPLES / "moving_load" / "moving_load.toml"
    loaded = load_model_file(path)
    model = loaded.build()
    length, youngs, area, second_moment, fibre, weight = 20.0, 210e9, 0.03, 4e-3, 0.45, 98.1e3
    frequencies = model.modal(2).frequencies  # the body on its suspension, then the girder's first mode
    assert frequencies[0] == pytest.approx(math.sqrt(1421.2e3 / 9000.0) / (2 * math.pi), rel=1e-4)
    girder = (math.pi / length) ** 2 * math.sqrt(youngs * second_moment / (7850.0 * area)) / (2 * math.pi)
    assert frequencies[1] == pytest.approx(girder, rel=1e-4)

    result = loaded.simulate(model=model)
    keep_for_gallery(result, "moving_load")
    assert result.t[-1] == pytest.approx(1.0) and result.sensors["axle_arc_length"][-1] == pytest.approx(length)
    deflection = -np.asarray(result.sensors["mid_deflection"])
    drop = 1.0 - result.body("body")[:, 1]
    exact, exact_drop = moving_oscillator(20.0, result.t, 12)
    fewer, _ = moving_oscillator(20.0, result.t, 6)
    peak, drop_peak = np.abs(exact).max(), np.abs(exact_drop).max()
    assert np.abs(fewer - exact).max() < 1e-3 * peak
    assert np.abs(deflection - exact).max() < 0.01 * peak
    assert np.abs(drop - exact_drop).max() < 0.01 * drop_peak

    static = weight * length / 4 * fibre / second_moment
    sag = weight * length**3 / (48 * youngs * second_moment)
    tension = youngs * area * 2.4 * sag**2 / length**2
    estimate = (weight * length / 4 - tension * sag) * fibre / second_moment + tension / area
    slow = load_model_file(
        path,
        [
            'joint.track.position="2*t"',
            "rigid_body.wheel.velocity=[2.0, 0.0, 0.0]",
            "rigid_body.body.velocity=[2.0, 0.0, 0.0]",
            "solver.t_end=5.0",  # the axle at mid-span
            "solver.dt=2e-3",
            "solver.output_interval=0.01",
            "report.times=[5.0]",
        ],
    )
    creep = slow.simulate(record_state=False)
    assert creep.sensors["axle_arc_length"][-1] == pytest.approx(length / 2)
    assert creep.sensors["mid_stress"][-1] == pytest.approx(estimate, rel=3e-3)
    assert estimate / static - 1 > 3e-3  # the membrane stress is larger than the tolerance

    settings = loaded.tables.fatigue
    assert settings is not None
    curve = fm.fatigue.parse_sn_curve(settings.sn)
    mean = fm.fatigue.parse_mean_stress(settings.mean_stress)
    beam = fm.fatigue.assess_beam(result, settings.beam, curve, mean_stress=mean)
    damage, s, _, where = beam.worst
    assert abs(s - length / 2) <= length / 16 and where == "bottom"  # within an element of mid-span
    mid = int(np.argmin(np.abs(beam.arc_length - length / 2)))
    stress = np.asarray(result.sensors["mid_stress"])
    assert beam.damage[mid, 1] == pytest.approx(1 / curve.cycles_to_failure(stress.max() - stress.min()), rel=0.01)
    assert beam.life_hours == pytest.approx(1.0 / damage / 3600.0)  # one crossing a second
    assert 1.0 < stress.max() / static < 1.2  # the dynamic increment at 20 m/s, measured 9 %


def test_the_strip_drawn_through_the_guide_meets_beam_theory_and_its_friction() -> None:
    """examples/contact: a 20 × 0.5 mm steel strip pressed by a braked roller (P = 2 N at x = 50 mm) between a feeder
    (x = 0) and a guide of two pins (under it at 100 mm, over it at 120 mm), then drawn at 0.2 m/s.

    (1) At rest (t = 0.15 s) the strip is an Euler–Bernoulli beam on three point supports under P, simply supported
    on the feeder and the upper pin with the lower pin's reaction from the deflection there; the pins' penalty
    penetration (1.3–1.9 µm) is their settlement (it moves the reactions by up to 7e-3). The roller's normal force
    is P within 2e-4 (it leans by the strip's slope, 3e-3 rad: 5e-6); the pins' and the feeder's forces are the
    reactions within 1e-3 (measured 1e-4; θ² ~ 3e-4). The bending moment at the roller and at the lower pin and
    1.5 mm either side is the beam's piecewise linear one within 1e-3 of its peak (measured 1.5e-4 either side,
    3.4e-4 at the contact points, where the parabolic pressure over the patch's half-width a = √(2(R + h/2)δ) ≈
    0.1 mm rounds the peak by 3Fa/16, 2e-3 of it, as the reference does there and for the stress sensor over the
    lower pin).

    (2) Drawn at constant speed (t ≥ 0.25 s): each friction force is μN (the regularization: 1.3e-5), and the
    feeder's pull is their sum within 2e-4 (power balance; the strip's damping as it flows through its curvature,
    βv∫Q²/EI ds = 1.5e-4 N, takes 1e-4). The roller's normal force leans with the strip by α, from the contact
    point's offset from under the roller's axis over R + h/2: N(cos α − μ sin α) = P within 3e-4 (measured 1.6e-4,
    the roller's residual bounce). The pull is estimated from the reactions at rest, μ_r P + μ_g (N_lower +
    N_upper): the tension the friction builds up (0.66 N between the pins and the roller, 1.46 N on to the feeder)
    straightens the deflected strip (T·w ≈ 2 % of M) and relieves the pins, so the pull is below the estimate, by
    less than 1 %: 3.7e-3 by a second-order small-deflection analysis (with the friction at the centre line), a
    little more here, where the friction acts at the surface with its couple μN·h/2, and the damping takes 1e-4.
    No step is rejected.

    (3) Fatigue: the worst section is one that went from the pin to the roller; its damage is that of one cycle of
    its stress range, 1/N(Δσ), within 1 %, and Δσ is the beam theory's (|M_pin| + M_roller)/W at rest within 1.5 %
    (measured −0.75 %: the tension relieves the roller's moment by 1 % while the strip is drawn, 0.7 % with the
    friction's couple; the patches round the peaks by 0.15 %)."""
    loaded = load_model_file(EXAMPLES / "contact" / "contact.toml")
    result = loaded.simulate()
    keep_for_gallery(result, "contact")
    t, s, stats = result.t, result.sensors, result.stats
    assert stats["rejected_steps"] == 0 and stats["newton_iterations"] < 3.5 * stats["steps"]
    press, mu_roller, mu_pin, roller_radius, pin_radius, height = 2.0, 0.4, 0.15, 0.01, 0.003, 0.5e-3
    ei, modulus = 210e9 * 0.02 * height**3 / 12, 0.02 * height**2 / 6
    contacts = ("roller_contact", "lower_guide", "upper_guide")
    normal = {c: s[f"{c}_normal_force"] for c in contacts}
    grid, centre_line = result.centre_line("strip", 9)

    def x_of(arc_length: np.ndarray, index: np.ndarray) -> np.ndarray:
        """x [m] of the sections at ``arc_length`` at the outputs ``index``."""
        rows = centre_line[index, :, 0]
        return np.array([np.interp(a, grid.arc_length, row) for a, row in zip(arc_length, rows, strict=True)])

    rest = int(np.argmin(np.abs(t - 0.15)))
    arc = {c: s[f"{c}_arc_length"][rest] for c in contacts}
    x_roller, x_lower, x_upper = x_of(np.array(list(arc.values())), np.full(3, rest))
    y_lower, y_upper = s["lower_guide_gap"][rest], -s["upper_guide_gap"][rest]  # the settlement of the supports
    span = x_upper

    def deflection(at: float, x: float) -> float:
        """Downward deflection [m] at x of the beam simply supported at 0 and x_upper, 1 N down at ``at``."""
        if x > at:
            at, x = span - at, span - x
        b = span - at
        return b * x * (span**2 - b**2 - x**2) / (6 * span * ei)

    chord = y_lower - y_upper * x_lower / x_upper
    lower = (chord + press * deflection(x_roller, x_lower)) / deflection(x_lower, x_lower)
    upper = (lower * x_lower - press * x_roller) / x_upper  # downward, from the moments about the feeder
    feeder = press - lower + upper
    assert upper == pytest.approx(1.5625, rel=0.01)  # 3PL²/(16(L + d)d), less 7e-3 for the settlement
    assert normal["roller_contact"][rest] == pytest.approx(press, rel=2e-4)
    assert normal["lower_guide"][rest] == pytest.approx(lower, rel=1e-3)
    assert normal["upper_guide"][rest] == pytest.approx(upper, rel=1e-3)
    assert -s["feeder_normal_force"][rest] == pytest.approx(feeder, rel=1e-3)  # on the feeder, along the left normal

    def moment(x: np.ndarray) -> np.ndarray:
        """The beam's bending moment [N·m], sagging positive, under point forces."""
        return feeder * x - press * np.maximum(x - x_roller, 0.0) + lower * np.maximum(x - x_lower, 0.0)

    around = np.array([-1.5e-3, 0.0, 1.5e-3])
    for c, x, up, radius in (
        ("roller_contact", x_roller, -press, roller_radius),
        ("lower_guide", x_lower, lower, pin_radius),
    ):
        patch = math.sqrt(2 * (radius + height / 2) * -s[f"{c}_gap"][rest])  # half-width of the contact patch
        expected = moment(x + around) + np.array([0.0, 3 * up * patch / 16, 0.0])
        bending = result.section_forces("strip", arc[c] + around).bending_moment[rest]
        assert np.abs(bending - expected).max() < 1e-3 * moment(x_roller)
        if c == "lower_guide":  # the top fibre, in tension over the pin
            assert s["flexed"][rest] == pytest.approx(-expected[1] / modulus, rel=1e-3)

    drawn = t >= 0.25
    friction = {c: s[f"{c}_friction_force"][drawn] for c in contacts}
    for c, mu, sign in zip(contacts, (mu_roller, mu_pin, mu_pin), (1, -1, 1), strict=True):
        np.testing.assert_allclose(sign * friction[c], mu * normal[c][drawn], rtol=1e-4)  # all +x on the strip
    pull = s["feeder_tangential_force"][drawn]
    assert np.abs(pull / sum(np.abs(f) for f in friction.values()) - 1).max() < 2e-4
    lean = np.arcsin(
        (x_of(s["roller_contact_arc_length"][drawn], np.flatnonzero(drawn)) - 0.05) / (roller_radius + height / 2)
    )
    balance = normal["roller_contact"][drawn] * (np.cos(lean) - mu_roller * np.sin(lean))
    assert np.abs(balance / press - 1).max() < 3e-4
    estimate = mu_roller * press + mu_pin * (lower + upper)
    assert np.all((pull < estimate) & (pull > 0.99 * estimate))

    settings = loaded.tables.fatigue
    assert settings is not None
    curve = fm.fatigue.parse_sn_curve(settings.sn)
    beam = fm.fatigue.assess_beam(result, settings.beam, curve, t_start=settings.t_start)
    _, worst, _, _ = beam.worst
    assert -1e-3 < worst - s["feeder_arc_length"][rest] - x_lower < 0.012  # drawn 62 mm: passed the roller
    stress = s["flexed"][t >= settings.t_start]
    at = int(np.argmin(np.abs(beam.arc_length - 0.1225)))  # the stress sensor's section
    assert beam.damage[at, 0] == pytest.approx(1 / curve.cycles_to_failure(np.ptp(stress)), rel=0.01)
    assert np.ptp(stress) == pytest.approx((moment(x_roller) - moment(x_lower)) / modulus, rel=0.015)


def test_the_printer_cable_loop_is_the_flattened_loop_elastica_through_its_strokes() -> None:
    """examples/printer_cable: a flat cable (E = 10 GPa, 20 × 0.2 mm) made straight, installed as a U between plates
    D = 20 mm apart, its runs clamped to the frame and to a carriage that strokes 0.2 m out and back at 2 Hz.

    Between the plates the loop is the elastica EI κ²/2 = F sin ψ: κ = I₁/D at the apex (I₁ = 2.39628), the outer
    fibre's stress E t I₁/(2D) = 119.81 MPa, the plates' push F = EI I₁²/(2D²) = 0.957 N at the lift-off points and
    nothing on the flat runs, which carry no moment, so the clamps carry nothing. (1) At rest, from the static
    solve, the peak stress is the elastica's within 0.5 % (measured +0.2 %: 22 elements over the loop; the core's
    U-loop test has +0.1 % at 48; the plates' penetration, 2 × 4 µm, is 4e-4 of D), each plate's push F within
    1 % (measured 1e-4) and the clamps' forces below 1e-3 F (measured 1.7e-4: the runs rest on the plates' penalty).
    (2) Through the strokes the loop keeps its shape: the largest stress anywhere at any output is the elastica's
    within 0.5 %, and the section 425 mm along the cable, which the loop rolls over in mid-stroke, reaches it on
    each of the four passes and is flat again at the stroke's ends. (3) Fatigue: each pass is one cycle of the
    section's stress range; the life in strokes is the curve's N(Δσ)/2 for the worst section within 1 %."""
    youngs, thickness, gap = 10e9, 0.2e-3, 0.02
    inertia = 0.02 * thickness**3 / 12
    i1 = math.sqrt(math.pi) * math.gamma(0.75) / math.gamma(1.25)
    elastica = youngs * thickness * i1 / (2 * gap)
    push = youngs * inertia * i1**2 / (2 * gap**2)
    assert elastica == pytest.approx(119.814e6, rel=1e-5) and push == pytest.approx(0.957, rel=1e-3)
    loaded = load_model_file(EXAMPLES / "printer_cable" / "printer_cable.toml")
    result = loaded.simulate()
    keep_for_gallery(result, "printer_cable")
    rest = result.initial
    assert rest is not None
    peak = rest.max_stress()
    assert peak is not None and abs(peak.stress) == pytest.approx(elastica, rel=5e-3)
    for plate in ("base", "guide"):
        assert result.sensors[f"{plate}_push_normal_force"][0] == pytest.approx(push, rel=0.01)
    assert all(np.abs(r[:2]).max() < 1e-3 * push for r in rest.reactions.values())
    largest = result.max_stress()
    assert largest is not None and abs(largest.stress) == pytest.approx(elastica, rel=5e-3)
    section = np.abs(result.sensors["loop_stress"])
    passes = [(0.0, 0.25), (0.25, 0.5), (0.5, 0.75), (0.75, 1.0)]
    for start, end in passes:
        window = (result.t >= start) & (result.t <= end)
        assert section[window].max() == pytest.approx(elastica, rel=5e-3)
    assert section[np.isclose(result.t % 0.25, 0.0, atol=1e-9)].max() < 1e-3 * elastica  # flat at the stroke's ends
    curve = fm.fatigue.parse_sn_curve("basquin:70 MPa@1e8,-0.1")
    beam = fm.fatigue.assess_beam(result, "cable", curve, cycle=0.5)
    amplitude = abs(largest.stress) / 2
    assert beam.life_cycles == pytest.approx(curve.cycles_to_failure(2 * amplitude) / 2, rel=0.01)
