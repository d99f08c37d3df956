"""Beam–obstacle contact against mechanics worked out independently of flexmbd: the capstan (a cable slipping over
a fixed pulley, T₂/T₁ = e^{μθ}), a free bar bouncing off a rigid wall (flat-on: the mass on the penalty spring,
elastic and damped, in closed form; end-on: the rod's wave solution by characteristics), and a roller pressed onto
a simply supported strip and driven across its elements (the point-load deflection, a smooth normal force).

The contact law (``Model.add_contact``): where the beam's surface penetrates the obstacle by δ, the line load
p = max(0, kδ + cδ̇) [N/m] presses along the normal, with regularized Coulomb friction μ p w/√(w² + v_ε²) against
the slip speed w."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
from conftest import report
from flexmbd.io.model_file import load_model_file

STEEL = fm.Material(youngs_modulus=2.1e11, density=7850.0)


def smooth_step(duration: float) -> fm.Expression:
    """0 → 1 over ``duration`` [s] as ½(1 − cos πt/duration), then 1: a load ramped in without a jerk."""
    return fm.Expression(f"if(t < {duration}, 0.5 - 0.5*cos(pi*t/{duration}), 1)")


# --- capstan ------------------------------------------------------------------------------------------------------
CABLE_D = 0.002  # m
#: a 2 mm steel strand: the metallic area of the full circle, the bending stiffness of its wires, 1 % of the solid
#: rod's (each wire bends about its own axis), so that EI/(R²T₁) = 1.65e-3
CABLE = fm.Section(math.pi * CABLE_D**2 / 4, 0.01 * math.pi * CABLE_D**4 / 64, CABLE_D / 2, -CABLE_D / 2)
PULLEY_R = 0.1  # m
SIDES = 24  # straight sides of the pre-curved polygon around the pulley
LEG, LEG_ELEMENTS = 0.2, 16  # m, elements of each straight leg
T1 = 100.0  # N
PULL_SPEED = 0.05  # m/s, 50 v_ε
HOLD, START = 0.1, 0.02  # s: the pulled end is held while T₁ ramps in (0.05 s), then starts smoothly


def cable_over_pulley(mu: float) -> tuple[fm.Model, float]:
    """A cable over the top of a fixed pulley (centre at the origin) with two vertical legs 0.2 m long, no gravity.
    The wrapped half is the polygon of 24 sides tangent at their mid-points to the circle of radius R + d/2 on which
    the cable's centre line lies (stress-free, each side one element; the legs are tangent at (∓(R + d/2), 0)).
    The left end carries T₁ downward, ramped in over 0.05 s; the right end is held until 0.1 s, then pulled down at
    0.05 m/s (reached smoothly by 0.12 s) by drivers 'pull.x', 'pull.y'. Returns the model and the cable's length."""
    rho = PULLEY_R + CABLE_D / 2
    alpha = math.pi / SIDES
    corner = rho / math.cos(alpha / 2)
    points = [(-rho, -LEG)]
    points += [
        (corner * math.cos(math.pi - (j + 0.5) * alpha), corner * math.sin(math.pi - (j + 0.5) * alpha))
        for j in range(SIDES)
    ]
    points.append((rho, -LEG))
    elements = 2 * LEG_ELEMENTS + SIDES - 1
    length = sum(math.dist(a, b) for a, b in itertools.pairwise(points))
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_beam("cable", points, elements, CABLE, STEEL, damping_beta=1e-4)
    friction = None if mu == 0.0 else fm.Friction(mu, regularization_velocity=1e-3)
    pulley = fm.Circle(fm.Ground((0.0, 0.0)), PULLEY_R)
    model.add_contact("wrap", "cable", pulley, stiffness=1e8, friction=friction)
    model.add_contact_sensor("pulley", "wrap")
    model.add_force("t1", fm.BeamPoint("cable", 0.0), (0.0, -T1), function=smooth_step(0.05))
    y0, a = points[-1][1], PULL_SPEED / START
    pulled = f"if(t < {HOLD}, 0, if(t < {HOLD + START}, 0.5*{a}*(t - {HOLD})^2, {PULL_SPEED}*(t - {HOLD + START / 2})))"
    model.add_prescribed_node("pull.x", "cable", elements, "x", fm.Constant(points[-1][0]))
    model.add_prescribed_node("pull.y", "cable", elements, "y", fm.Expression(f"{y0} - ({pulled})"))
    model.add_strain_sensor("leg2", "cable", length - LEG / 2)
    return model, length


@pytest.mark.parametrize("mu", [0.0, 0.2, 0.3])
def test_a_cable_slipping_over_a_pulley_obeys_the_capstan_equation(mu: float) -> None:
    """Truth: a cable slipping over a fixed pulley through θ = π, its tension T at its centre line (radius R + h) and
    the friction at its surface on the pulley (radius R): the moments about the pulley's centre give
    (R + h) dT = μ R T dθ, so T₂ = T₁ e^{μθR/(R+h)} on the pulled side (e^{μθ} for a thin rope, h → 0: here h/R =
    1/100 lowers the ratio by μπ/101, 0.9 % at μ = 0.3); the pulley's normal force is ∫p ds = ∫T dθ =
    T₁(T₂/T₁ − 1)/μ' with μ' = μR/(R + h) (πT₁ without friction), its friction ∫μp ds on the beam T₂ − T₁ scaled to
    the centre line, (T₂ − T₁)(R + h)/R.

    Tolerance 1 % on T₂/T₁ at every output of the steady slip (0.13 s ≤ t ≤ 0.3 s, while 1 to 9.5 mm slide, most
    of a side's length: the error varies by 1e-3 as the corners pass), on ∫p ds and on the friction. What separates
    the model from the ideal cable, each well below it: the cable's bending (EI/(R²T₁) = 1.65e-3; the frictionless
    T₂ exceeds T₁ by 1.1e-3 — the straight material bent onto the pulley, the curved material straightened into
    the leg; the solid 2 mm rod, 100 times stiffer, gives 1.3 %), the polygon of 24 sides (at worst, contact at the
    sides' mid-points only, each corner's ratio is (1 + μ tan(α/2))/(1 − μ tan(α/2)), 1.5e-3 above e^{μα} over the
    half turn), the regularization (slip at 50 v_ε: 2e-4 of μ), the cable's inertia (ρAv² = 6e-5 N) and its
    Kelvin–Voigt damping (βv dT/ds ~ 1e-5 T)."""
    model, _ = cable_over_pulley(mu)
    options = fm.SolverOptions(dt=2e-4, rho_inf=0.5, output_interval=2e-3, record_state=False)
    result = model.simulate(0.3, options)
    steady = result.t >= 0.13 - 1e-9
    t2 = -result.reactions["pull.y"][steady, 0]  # the driver's generalized force on the y coordinate
    surface = PULLEY_R / (PULLEY_R + CABLE_D / 2)  # friction at radius R, tension at R + h
    exact = math.exp(mu * surface * math.pi)
    ratio_error = np.abs(t2 / T1 / exact - 1)
    normal = result.sensors["pulley_normal_force"][steady]
    friction = result.sensors["pulley_friction_force"][steady]
    ideal_normal = T1 * (exact - 1) / (mu * surface) if mu > 0 else math.pi * T1
    stats = result.stats
    report(
        f"capstan mu = {mu}",
        ratio=float(np.mean(t2) / T1),
        exact=exact,
        ratio_error=float(ratio_error.max()),
        normal_error=float(np.abs(normal / ideal_normal - 1).max()),
        newton_per_step=stats["newton_iterations"] / stats["steps"],
        wall=stats["wall_time"],
    )
    assert ratio_error.max() < 0.01
    # the leg's axial force (from equilibrium, mid-leg) is the same T₂
    assert np.abs(result.sensors["leg2_axial_force"][steady] - t2).max() < 1e-3 * t2.max()
    assert np.abs(normal / ideal_normal - 1).max() < 0.01
    if mu > 0:
        # friction on the beam along e_z × n: counter-clockwise, against the clockwise slip
        assert np.abs(friction * surface / (t2 - T1) - 1).max() < 0.01
    else:
        np.testing.assert_array_equal(friction, 0.0)
    assert stats["rejected_steps"] == 0 and stats["newton_iterations"] < 4 * stats["steps"]


# --- bounce -------------------------------------------------------------------------------------------------------
BAR_LENGTH, BAR_B, BAR_H = 1.0, 0.02, 0.01  # m; h = 0.01 m in the plane, the surface 5 mm from the centre line
BAR = fm.rectangular_section(BAR_B, BAR_H)
RHO_A = 7850.0 * BAR_B * BAR_H  # kg/m
BAR_MASS = RHO_A * BAR_LENGTH
V0 = 1.0  # m/s
WALL = fm.Line(fm.Ground((0.0, 0.0)))  # y = 0, the solid below: the beam is kept above


def bar_falling_flat(stiffness: float, damping: float = 0.0, *, gap: float = 1e-3) -> fm.Model:
    """A free straight bar (10 elements), parallel to the wall at ``gap`` above it, moving down at v₀; no gravity."""
    model = fm.Model(gravity=(0.0, 0.0))
    y = BAR_H / 2 + gap
    model.add_beam("bar", [(0.0, y), (BAR_LENGTH, y)], 10, BAR, STEEL, velocity=(0.0, -V0))
    model.add_contact("wall", "bar", WALL, stiffness=stiffness, damping=damping)
    model.add_contact_sensor("touch", "wall")
    model.add_sensor("mid", "velocity", fm.BeamPoint("bar", BAR_LENGTH / 2))
    return model


def zero_crossings(t: np.ndarray, gap: np.ndarray) -> tuple[float, float]:
    """The times the gap turns negative and positive again, interpolated linearly between outputs."""
    inside = np.flatnonzero(gap < 0.0)
    i, j = inside[0], inside[-1]
    on = t[i - 1] + (t[i] - t[i - 1]) * gap[i - 1] / (gap[i - 1] - gap[i])
    off = t[j] + (t[j + 1] - t[j]) * gap[j] / (gap[j] - gap[j + 1])
    return float(on), float(off)


def test_a_bar_falling_flat_bounces_on_the_penalty_spring_without_vibrating() -> None:
    """Truth: flat on the wall, the whole bar penetrates uniformly, so p = kδ is uniform and the free bar translates
    rigidly (the strain energy stays 0): the mass ρAL on the spring kL, ω = √(k/ρA). The contact lasts π/ω from
    gap/v₀, the penetration peaks at v₀/ω, the force at ρAL·v₀ω, and the bar leaves at v₀ with the gap opening
    again at v₀ and the normal force exactly 0. Tolerance: with ρ∞ = 1 the integrator conserves the energy of the
    linear spring; its error comes from the two steps that straddle the kink of max(0, kδ), each mis-weighting a
    part of the spring energy gathered within one step, ½kL(v₀h)² = (ωh)²·½mv₀²: bound (ωh)² = 1e-3 for both at
    h = T_c/100 (measured 2.2e-4, and at most a quarter of (ωh)² for h from T_c/25 to T_c/400); the rebound speed
    inherits half of it; the contact time 1e-3 of π/ω (measured 8e-5; the
    trapezoidal rule's period error is (ωh)²/12), the peaks 1e-3 (sampling a half sine every h: (ωh)²/8; measured
    1.7e-4)."""
    k = 1e7  # N/m²: T_c = 1.24 ms, peak penetration 0.4 mm
    omega = math.sqrt(k / RHO_A)
    contact_time = math.pi / omega
    h = contact_time / 100
    result = bar_falling_flat(k).simulate(3e-3, fm.SolverOptions(dt=h, rho_inf=1.0))
    t, s, e = result.t, result.sensors, result.energies
    e0 = e.kinetic[0]
    on, off = zero_crossings(t, s["touch_gap"])
    drift = np.abs(e.balance - e.balance[0]).max() / e0
    rebound = s["mid_vy"][-1]
    report(
        "flat bounce",
        contact_time_error=(off - on) / contact_time - 1,
        penetration_error=-s["touch_gap"].min() * omega / V0 - 1,
        force_error=s["touch_normal_force"].max() / (BAR_MASS * V0 * omega) - 1,
        energy_drift=drift,
        rebound=rebound / V0,
        newton_per_step=result.stats["newton_iterations"] / result.stats["steps"],
    )
    # free flight until gap/v₀ (the interpolation's line bends by the contact within the onset step: 5e-5 h)
    assert on == pytest.approx(1e-3, abs=1e-3 * h)
    assert off - on == pytest.approx(contact_time, rel=1e-3)
    assert -s["touch_gap"].min() == pytest.approx(V0 / omega, rel=1e-3)
    assert s["touch_normal_force"].max() == pytest.approx(BAR_MASS * V0 * omega, rel=1e-3)
    assert e.strain.max() < 1e-12 * e0  # no vibration at all
    assert drift < (omega * h) ** 2
    assert rebound == pytest.approx(V0, rel=0.5 * (omega * h) ** 2)
    after = t > off
    np.testing.assert_array_equal(s["touch_normal_force"][after], 0.0)
    assert (s["touch_gap"][after] > 0).all() and (np.diff(s["touch_gap"][after]) > 0).all()
    assert result.stats["rejected_steps"] == 0


def rod_on_wall(stiffness: float, *, h: float = 2e-8) -> tuple[float, float, float]:
    """Reference for a uniform elastic rod (E, ρ, A, L) hitting the wall end-on at v₀, with the contact force
    F(d) = ½kd² of a triangular penalty profile at its end (the centre line within the offset of the wall over the
    length d the end went beyond it): d'Alembert's solution by characteristics. With x along the rod from the
    struck end, N the axial force and v the velocity along x, J = N + Zv (Z = A√(Eρ)) travels towards the struck
    end and N − Zv away from it. The arriving J_in is what left the struck end 2L/c earlier, N − Zv = −J_in − 2F,
    with its sign changed by the free end (N = 0 there); before that J_in = −Zv₀ (the rod at rest in itself, moving
    at v₀). At the struck end N = −F, so its speed into the wall is ḋ = −v = −(J_in + F)/Z: an ODE with a delay,
    integrated by Heun's method with a step h that divides 2L/c. Returns the rebound speed of the centre of mass
    (impulse/m − v₀), the contact duration [s] and the peak force [N]."""
    e, rho, area = STEEL.youngs_modulus, STEEL.density, BAR_B * BAR_H
    z, c = area * math.sqrt(e * rho), math.sqrt(e / rho)
    delay = 2 * BAR_LENGTH / c
    n = round(delay / h)
    h = delay / n

    def force(d: float) -> float:
        return 0.5 * stiffness * d * d if d > 0 else 0.0

    outgoing: list[float] = []
    d, impulse, peak, i = 0.0, 0.0, 0.0, 0
    while True:
        j0 = -z * V0 if i < n else -outgoing[i - n]
        j1 = -z * V0 if i + 1 < n else -outgoing[i + 1 - n]
        f0 = force(d)
        slope = -(j0 + f0) / z
        d_next = d + 0.5 * h * (slope - (j1 + force(d + h * slope)) / z)
        outgoing.append(-j0 - 2 * f0)
        impulse += 0.5 * h * (f0 + force(d_next))
        peak = max(peak, f0)
        i += 1
        if d_next <= 0.0:
            return impulse / (RHO_A * BAR_LENGTH) - V0, (i - 1 + d / (d - d_next)) * h, peak
        d = d_next


def centre_of_mass(result: fm.SimulationResult, beam: str) -> np.ndarray:
    """The centre of mass (n_states, 2) of a uniform beam of equal elements, by Simpson's rule on each element
    (exact for the cubic centre line)."""
    points, xy = result.centre_line(beam, 3)
    assert set(np.round(points.xi, 12)) == {0.0, 0.5, 1.0}
    weights = np.where(np.isclose(points.xi, 0.5), 4.0, 1.0)
    return np.einsum("p,tpk->tk", weights / weights.sum(), xy)


def test_a_rod_hitting_a_wall_end_on_rebounds_as_the_wave_solution() -> None:
    """Truth: a free rod striking the wall end-on bounces off as d'Alembert's solution with the contact force at its
    end (``rod_on_wall``, computed here): for k = 1e12 N/m² the contact lasts 0.632 ms (1.6 times the wave's round
    trip 2L/c), the force peaks at 8052 N (Zv₀ = 8120 N would be the rigid wall's) and the rod keeps 1.478 % of the
    energy as vibration: its centre of mass leaves at v₀√(1 − 0.01478) = 0.99258 v₀. The energy split measured after
    the separation — ½m v_cm² from the centre of mass's motion, the rest kinetic and strain energy of the vibration
    (about half each) — and the total energy conserved through the impact. Tolerances: the vibration energy 1 % of
    itself (measured 1.5e-3: the step's h² error is 4e-4 at h = 1 µs, the reference takes the load at the end's
    point rather than over the last d = 0.13 mm); the rebound speed 1e-4 (measured 1.1e-5); the duration and the
    peak 2e-3 (outputs every 1 µs = 1.6e-3 of the duration); the energy (πh/T_c)² = 2.5e-5 (as for the flat bounce:
    the steps at the kinks; measured 7e-6). The rod separates for good: the gap stays positive, the force 0."""
    k, h = 1e12, 1e-6
    rebound, duration, peak = rod_on_wall(k)
    model = fm.Model(gravity=(0.0, 0.0))
    gap = 0.5e-3
    bottom = BAR_H / 2 + gap
    model.add_beam("rod", [(0.0, bottom), (0.0, bottom + BAR_LENGTH)], 20, BAR, STEEL, velocity=(0.0, -V0))
    model.add_contact("wall", "rod", WALL, stiffness=k)
    model.add_contact_sensor("touch", "wall")
    result = model.simulate(2.0e-3, fm.SolverOptions(dt=h, rho_inf=1.0))
    t, s, e = result.t, result.sensors, result.energies
    e0 = e.kinetic[0]
    force = s["touch_normal_force"]
    touching = np.flatnonzero(force > 0)
    after = t > t[touching[-1]]
    com = centre_of_mass(result, "rod")
    v_com = np.diff(com[after, 1]) / np.diff(t[after])
    vibration = (e.kinetic + e.strain)[after] - 0.5 * BAR_MASS * v_com.mean() ** 2
    drift = np.abs(e.balance - e.balance[0]).max() / e0
    report(
        "end-on bounce",
        rebound=v_com.mean() / V0,
        reference=rebound / V0,
        vibration=vibration.mean() / e0,
        reference_vibration=1 - (rebound / V0) ** 2,
        strain_share=e.strain[after].mean() / vibration.mean(),
        duration=(t[touching[-1]] - t[touching[0]] + h) / duration,
        peak=force.max() / peak,
        energy_drift=drift,
    )
    assert np.ptp(v_com) < 1e-9 * V0  # free flight: the centre of mass moves uniformly
    assert v_com.mean() == pytest.approx(rebound, rel=1e-4)
    assert vibration.mean() / e0 == pytest.approx(1 - (rebound / V0) ** 2, rel=0.01)
    assert t[touching[-1]] - t[touching[0]] + h == pytest.approx(duration, rel=2e-3)
    assert force.max() == pytest.approx(peak, rel=2e-3)
    assert drift < (math.pi * h / duration) ** 2
    np.testing.assert_array_equal(force[after], 0.0)
    assert (s["touch_gap"][after] > 0).all()
    assert result.stats["rejected_steps"] == 0


def test_contact_damping_takes_the_energy_of_the_damped_spring_and_lets_go() -> None:
    """Truth: flat-on with damping c = 2ζ√(kρA), ζ = 0.2, the penetration follows the damped oscillator
    δ = (v₀/ω_d) e^{−ζωt} sin ω_d t until the load kδ + cδ̇ reaches 0 at ω_d t_s = π − atan2(2ζ√(1−ζ²), 1 − 2ζ²),
    while the bar is still inside (δ > 0); from then on the load is 0 — no pull, no sticking — and the bar leaves
    at |δ̇(t_s)| = e·v₀ (e = 0.5717 here). The dissipated energy is ½m(v₀² − e²v₀²) (the spring energy ½kδ² left at
    t_s included, released as the bar leaves), and the energy balance holds. Tolerances: the rebound speed ζωh·v₀
    (the damper's load jumps to cv₀ at the touch; the integrator's trapezoidal average misses at most half its
    first step's impulse, ½cv₀h = ζωh·mv₀ = 1.6e-3 mv₀, depending on where in the step the bar touches; measured
    3.0e-4), the balance (ωh)² = 6e-5 as for the elastic bounce, at h = T_c/400 (measured 1.6e-5). The bar touches
    inside a step (at 321.3 h), not at a step's end: see the next test."""
    k, zeta = 1e7, 0.2
    omega = math.sqrt(k / RHO_A)
    damped = omega * math.sqrt(1 - zeta**2)
    t_s = (math.pi - math.atan2(2 * zeta * math.sqrt(1 - zeta**2), 1 - 2 * zeta**2)) / damped
    restitution = math.exp(-zeta * omega * t_s) * (
        zeta * omega / damped * math.sin(damped * t_s) - math.cos(damped * t_s)
    )
    h = math.pi / omega / 400
    model = bar_falling_flat(k, 2 * zeta * math.sqrt(k * RHO_A))
    result = model.simulate(3e-3, fm.SolverOptions(dt=h, rho_inf=1.0))
    t, s, e = result.t, result.sensors, result.energies
    e0 = e.kinetic[0]
    rebound = s["mid_vy"][-1]
    drift = np.abs(e.balance - e.balance[0]).max() / e0
    report(
        "damped flat bounce",
        restitution=rebound / V0,
        exact=restitution,
        dissipated=e.dissipated[-1] / e0,
        exact_dissipated=1 - restitution**2,
        energy_drift=drift,
        bound=zeta * omega * h,
    )
    assert abs(rebound - restitution * V0) < zeta * omega * h * V0
    assert e.dissipated[-1] / e0 == pytest.approx(1 - (rebound / V0) ** 2, abs=(omega * h) ** 2)
    assert drift < (omega * h) ** 2
    force, gap = s["touch_normal_force"], s["touch_gap"]
    released = t > 1e-3 + t_s + h
    assert (gap[released & (t < 1e-3 + t_s + 0.05e-3)] < 0).all()  # still inside, but the wall lets go
    np.testing.assert_array_equal(force[released], 0.0)
    assert gap[-1] > 0 and e.spring[-1] == 0.0
    assert result.stats["rejected_steps"] == 0


def test_a_damped_contact_that_closes_exactly_at_a_step_end() -> None:
    """With damping, p = max(0, kδ + cδ̇) jumps from 0 to cδ̇ > 0 as δ crosses 0. When a step ends with the surface
    within βh²·cv₀/(ρA) (2e-8 m here) inside the wall, the step's equations have no solution (with the damper's load
    the bar ends outside, without it inside): Newton's iterates flip between touching and not, a hair apart, and the
    step is accepted once the correction is negligible (after a few halvings of the step). Here the touch is exactly
    at t = 80h; the bar still rebounds with the damped oscillator's restitution, within ζωh as above."""
    k, zeta = 1e7, 0.1
    model = bar_falling_flat(k, 2 * zeta * math.sqrt(k * RHO_A), gap=1e-3)
    result = model.simulate(4e-3, fm.SolverOptions(dt=1.25e-5, rho_inf=1.0))  # a few halved steps at the touch
    omega = math.sqrt(k / RHO_A)
    damped = omega * math.sqrt(1 - zeta**2)
    t_s = (math.pi - math.atan2(2 * zeta * math.sqrt(1 - zeta**2), 1 - 2 * zeta**2)) / damped
    restitution = math.exp(-zeta * omega * t_s) * (
        zeta * omega / damped * math.sin(damped * t_s) - math.cos(damped * t_s)
    )
    rebound = result.sensors["mid_vy"][-1]
    assert rebound == pytest.approx(restitution * V0, abs=zeta * omega * 1.25e-5 * V0)


# --- roller crossing elements -------------------------------------------------------------------------------------
STRIP_LENGTH, STRIP_ELEMENTS = 1.0, 10
STRIP = fm.rectangular_section(0.05, 0.01)
STRIP_EI = STEEL.youngs_modulus * STRIP.second_moment
ROLLER_R, PRESS = 0.05, 100.0  # m, N
X_START, X_END, ROLL_SPEED = 0.1, 0.9, 0.5  # m, m, m/s
ROLL_FROM = 0.5  # s: the press ramps in over 0.4 s, the roller starts at 0.5 s and reaches its speed at 0.6 s


def roller_on_strip(mu: float) -> tuple[fm.Model, float]:
    """A 1 m steel strip 50 × 10 mm (10 elements), pinned at its left end and held in y at its right, lightly damped
    (β = 2e-4 s); a 0.2 kg roller of radius 50 mm pressed on it by 100 N (ramped in), its x driven from 0.1 m to
    0.9 m at 0.5 m/s (θ held), y free; contact stiffness 1e9 N/m². Returns the model and the end time."""
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_beam("strip", [(0.0, 0.0), (STRIP_LENGTH, 0.0)], STRIP_ELEMENTS, STRIP, STEEL, damping_beta=2e-4)
    model.add_pin_to_ground("left", fm.BeamPoint("strip", 0.0))
    model.add_prescribed_node("right", "strip", STRIP_ELEMENTS, "y", fm.Constant(0.0))
    model.add_rigid_body("roller", mass=0.2, inertia=0.5 * 0.2 * ROLLER_R**2, position=(X_START, 0.005 + ROLLER_R))
    a, ramp = ROLL_SPEED / 0.1, ROLL_FROM + 0.1
    rolled = f"if(t < {ramp}, 0.5*{a}*(t - {ROLL_FROM})^2, {ROLL_SPEED}*(t - {ramp - 0.05}))"
    x = f"{X_START} + if(t < {ROLL_FROM}, 0, {rolled})"
    model.add_prescribed_motion("drive", "roller", x=fm.Expression(x), theta=fm.Constant(0.0))
    model.add_force("press", fm.BodyPoint("roller"), (0.0, -PRESS), function=smooth_step(0.4))
    rim = fm.Circle(fm.BodyPoint("roller"), ROLLER_R)
    model.add_contact("rim", "strip", rim, stiffness=1e9, friction=None if mu == 0.0 else mu)
    model.add_contact_sensor("contact", "rim")
    model.add_sensor("hub", "position", fm.BodyPoint("roller"))
    return model, ROLL_FROM + 0.05 + (X_END - X_START) / ROLL_SPEED


def point_load_deflection(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Simply supported beam, point load P at a: the deflection under the load Pa²b²/(3EIL) and the slope there
    Pb(L² − b² − 3a²)/(6LEI), b = L − a (Euler–Bernoulli)."""
    b = STRIP_LENGTH - a
    deflection = PRESS * a**2 * b**2 / (3 * STRIP_EI * STRIP_LENGTH)
    slope = PRESS * b * (STRIP_LENGTH**2 - b**2 - 3 * a**2) / (6 * STRIP_LENGTH * STRIP_EI)
    return deflection, slope


@pytest.mark.parametrize("mu", [0.0, 0.3])
def test_a_roller_driven_across_the_elements_presses_smoothly(mu: float) -> None:
    """Truth: driven slowly (0.5 m/s, 1 % of the critical speed ω₁L/π), the roller rides on the static deflection
    of the point load under it, Pa²b²/(3EIL) (up to 2.4 mm), plus the penetration −gap; the normal force is the
    press P; the contact point's arc length is the roller's x less (R + h/2)·slope (the normal through the centre
    leans with the strip) — while the contact crosses seven element boundaries.

    Tolerances: the height 2e-3 of the largest deflection for the strip's residual vibration (its first mode,
    23 Hz, rung by the press's ramp, ζ₁ = 1.5e-2) and the quasi-static lag (measured 1.2e-3); 5e-3 with friction,
    whose moment μP·h/2 about the centre line and tension μP in the strip's left part the reference leaves out
    (each ~2e-3; measured 2.4e-3). The normal force 2e-3 of P: ∫p ds exceeds the vertical P by ⟨1 − cos φ⟩ ≈
    a²/(10R²) = 1.2e-4 over the contact's half-width a = 2 mm, the roller's mass follows the deflection curve
    (m v² w″ ≈ 2e-3 N), and the friction μP leans with the strip's slope (μP·w′ up to 1e-3 P); measured 1.9e-4,
    1.2e-3 with friction. The arc length 2e-5 m: the strip's axial shortening ∫½w′² ≤ 1.5e-5 m (measured 7e-6).
    No chatter: the normal force changes by less than 1e-4 P from one step to the next (measured 8e-6), no step
    is rejected, about two Newton iterations a step; the friction is μN (sliding at 500 v_ε)."""
    model, t_end = roller_on_strip(mu)
    result = model.simulate(t_end, fm.SolverOptions(dt=1e-3, rho_inf=0.8, record_state=False))
    t, s = result.t, result.sensors
    rolling = t > ROLL_FROM + 0.15
    x, normal = s["hub_x"], s["contact_normal_force"]
    deflection, slope = point_load_deflection(x)
    height = s["hub_y"] - (0.005 + ROLLER_R - deflection + s["contact_gap"])
    arc = s["contact_arc_length"] - (x - (0.005 + ROLLER_R) * slope)
    step_change = np.abs(np.diff(normal))[rolling[1:]]
    stats = result.stats
    w_max = float(point_load_deflection(np.array(STRIP_LENGTH / 2))[0])
    report(
        f"roller mu = {mu}",
        height_error=np.abs(height[rolling]).max() / w_max,
        normal_error=np.abs(normal[rolling] / PRESS - 1).max(),
        step_change=step_change.max() / PRESS,
        arc_error=np.abs(arc[rolling]).max(),
        newton_per_step=stats["newton_iterations"] / stats["steps"],
        wall=stats["wall_time"],
    )
    assert x[rolling].min() < 0.2 and x[rolling].max() > 0.8  # seven element boundaries crossed
    assert np.abs(height[rolling]).max() < (2e-3 if mu == 0.0 else 5e-3) * w_max
    assert np.abs(normal[rolling] / PRESS - 1).max() < 2e-3
    assert step_change.max() < 1e-4 * PRESS
    assert np.abs(arc[rolling]).max() < 2e-5
    friction = s["contact_friction_force"][rolling]
    # the roller slides forward (+x): the friction on the strip drags it along, +x = e_z × n for n pointing down
    np.testing.assert_allclose(friction, mu * normal[rolling], rtol=1e-5, atol=0.0)
    assert stats["rejected_steps"] == 0 and stats["newton_iterations"] < 2.2 * stats["steps"]


# --- under-resolved impacts ---------------------------------------------------------------------------------------
def test_under_resolved_impacts_end_alike_with_every_linear_solver() -> None:
    """The all-items model at dt = 5e-4 s, where its strip's impacts on the stop (k = 1e8 N/m²) are under-resolved
    and a fifth of the steps are halved: Newton iterates that grow with a matrix formed at the previous iterate are
    rejected at once, before they reach a NaN residual (which a band LU's round-off once led to). Every linear
    solver ends the run, and the arm's tip ends at the same place to 1e-9 m."""
    model = load_model_file(Path(__file__).parent / "model_files" / "all_items.toml").build()
    ends = []
    for solver in ("auto", "sparse", "banded", "dense"):
        with pytest.warns(fm.QualityWarning, match="rejected steps"):
            run = model.simulate(0.1, fm.SolverOptions(dt=5e-4, output_interval=5e-3, linear_solver=solver))
        assert run.t[-1] == pytest.approx(0.1)
        ends.append((run.sensors["tip_x"][-1], run.sensors["tip_y"][-1]))
    assert np.ptp(np.array(ends), axis=0).max() < 1e-9
