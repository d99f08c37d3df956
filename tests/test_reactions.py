"""Joint reactions: value and sign convention (force and moment of the joint on its FIRST marker's body, moment about
that marker's point, counter-clockwise positive)."""

from __future__ import annotations

import math

import flexmbd as fm
import numpy as np
import pytest
from conftest import (
    PENDULUM_ARM,
    PENDULUM_MASS,
    PENDULUM_PIVOT_INERTIA,
    SEED_BEAM_MASS,
    SEED_LENGTH,
    SEED_TIP_INERTIA,
    SEED_TIP_MASS,
    TIGHT_FULL_NEWTON,
    G,
    cantilever,
    element_blocks,
    hermite_integrals,
    pendulum_reaction,
    report,
    rigid_pendulum,
    seed_like,
    steel,
)
from flexmbd.examples import seed_model


def test_hanging_pendulum_reaction_is_the_weight() -> None:
    """A bob hanging at rest straight below its pivot stays there; the pivot holds it up with (0, m g) — and with the
    markers swapped the joint's first marker is the ground, which receives the opposite force."""
    result = rigid_pendulum(0.0).simulate(0.05, fm.SolverOptions(dt=1e-3))
    weight = PENDULUM_MASS * G
    reaction = result.reactions["pin"]
    deviation = float(np.max(np.abs(reaction - [0.0, weight, 0.0])))
    report("hanging pendulum", fy_t0=float(reaction[0, 1]), max_abs_error=deviation)
    # equilibrium: the only error is round-off in λ (≈ 1e-15 relative)
    np.testing.assert_allclose(reaction, np.tile([0.0, weight, 0.0], (len(result.t), 1)), rtol=0, atol=1e-9 * weight)

    swapped = fm.Model(gravity=(0.0, -G))
    swapped.add_rigid_body("bob", PENDULUM_MASS, 0.05, (0.0, -PENDULUM_ARM))
    swapped.add_revolute("pin", fm.Ground((0.0, 0.0)), fm.BodyPoint("bob", (0.0, PENDULUM_ARM)))
    opposite = swapped.simulate(0.01, fm.SolverOptions(dt=1e-3)).reactions["pin"]
    np.testing.assert_allclose(opposite[:, :2], np.tile([0.0, -weight], (len(opposite), 1)), rtol=0, atol=1e-9 * weight)


@pytest.mark.parametrize("newton", ["default", "full"])
@pytest.mark.parametrize("dt", [1e-3, 2.5e-4])
def test_swinging_pendulum_reaction(dt: float, newton: str) -> None:
    """Large swing (θ0 = 2 rad) with the default ρ∞ = 0.9: the pivot force on the bob is m (a_c − g), with a_c from
    the exact ω²(θ) (energy) and α(θ) (equation of motion), evaluated at the computed angle. Modified Newton runs at
    a relative tolerance of 1e-10: a correction δq within the tolerance moves the velocities by γ/(βh)·δq, so at the
    default 1e-8 the centripetal force carries Newton's error, 2.8e-3 N (4e-5 of the peak) at h = 0.25 ms, above the
    method's own 3.6e-5 N; full Newton converges far below its tolerance."""
    theta0 = 2.0
    settings = fm.NewtonSettings(relative_tolerance=1e-10) if newton == "default" else fm.NewtonSettings(modified=False)
    result = rigid_pendulum(theta0).simulate(2.0, fm.SolverOptions(dt=dt, newton=settings))
    exact = pendulum_reaction(result.body("bob")[:, 2], theta0)
    error = float(np.max(np.abs(result.reactions["pin"][:, :2] - exact)))
    peak = float(np.max(np.hypot(*exact.T)))
    # Second-order method: relative error ≈ C (ω_max h)² with ω_max = √(2 m g a (1 − cos θ0)/I_O) ≈ 7.1 rad/s and C of
    # order one; allow C = 10 on the peak force (≈ 70 N): 0.035 N at h = 1 ms, 2.2e-3 N at h = 0.25 ms. The pivot
    # moment of a revolute joint is zero.
    omega_max = math.sqrt(2 * PENDULUM_MASS * G * PENDULUM_ARM * (1 - math.cos(theta0)) / PENDULUM_PIVOT_INERTIA)
    tolerance = 10.0 * (omega_max * dt) ** 2 * peak
    report(
        f"swinging pendulum reaction dt={dt:g} newton={newton}",
        max_error=error,
        tolerance=tolerance,
        peak=peak,
        rejected_steps=result.stats["rejected_steps"],
    )
    assert error <= tolerance
    assert np.all(result.reactions["pin"][:, 2] == 0.0)


def _momentum_balance(model: fm.Model, result: fm.SimulationResult) -> tuple[np.ndarray, np.ndarray]:
    """Clamp reaction (F, M about the origin) required by Newton–Euler for the whole seed system (beam + tip body):
    F = dP/dt − Σ m g, M = dH_O/dt − Σ r × m g, with dP/dt = ∫ρA r̈ ds + m a_c, dH_O/dt = ∫ρA r × r̈ ds + m r_c × a_c
    + J θ̈ (the velocity terms of dH/dt vanish). Internal elastic and weld forces cancel."""
    system = model.assemble()
    first, n_el = system.node_dofs("FB")[0], model.beams["FB"].elements
    body = system.rigid_bodies["RB"]
    rho_a = SEED_BEAM_MASS / SEED_LENGTH
    s1, s2 = hermite_integrals(SEED_LENGTH / n_el)
    q = element_blocks(result.q[:, first : first + 4 * (n_el + 1)].reshape(-1, n_el + 1, 4))
    a = element_blocks(result.a[:, first : first + 4 * (n_el + 1)].reshape(-1, n_el + 1, 4))
    dp = rho_a * np.einsum("i,teik->tk", s1, a)
    dh = rho_a * (
        np.einsum("ij,tei,tej->t", s2, q[..., 0], a[..., 1]) - np.einsum("ij,tei,tej->t", s2, q[..., 1], a[..., 0])
    )
    x_moment = rho_a * np.einsum("i,tei->t", s1, q[..., 0])  # ∫ρA x ds
    qb, ab = result.q[:, body : body + 3], result.a[:, body : body + 3]
    dp += SEED_TIP_MASS * ab[:, :2]
    dh += SEED_TIP_MASS * (qb[:, 0] * ab[:, 1] - qb[:, 1] * ab[:, 0]) + SEED_TIP_INERTIA * ab[:, 2]
    x_moment += SEED_TIP_MASS * qb[:, 0]
    force = dp + np.array([0.0, (SEED_BEAM_MASS + SEED_TIP_MASS) * G])
    moment = dh + G * x_moment
    return force, moment


def test_seed_clamp_reaction_obeys_newton_euler() -> None:
    """Seed model released straight: at t = 0 and during the first 50 ms, the clamp reaction on the beam equals what
    the whole system's momentum balance requires. (At t = 0 the system is NOT in equilibrium — it starts to fall — so
    the reaction is not the weight (0, (m_b + m_t) g); see the static test below for that.)"""
    model = seed_model(8)
    result = model.simulate(0.05, fm.SolverOptions(dt=1e-3, newton=TIGHT_FULL_NEWTON))
    force, moment = _momentum_balance(model, result)
    reaction = result.reactions["clamp"]
    weight = (SEED_BEAM_MASS + SEED_TIP_MASS) * G
    ef = float(np.max(np.abs(reaction[:, :2] - force)))
    em = float(np.max(np.abs(reaction[:, 2] - moment)))
    report(
        "seed Newton-Euler",
        reaction_t0=float(reaction[0, 1]),
        moment_t0=float(reaction[0, 2]),
        weight=weight,
        force_error=ef,
        moment_error=em,
    )
    # The discrete equations of motion hold to the Newton tolerance (1e-12 relative, full Newton) and the elastic
    # forces of the element are invariant under rigid motion, so the balance is exact up to round-off: 1e-9 of the
    # weight and of the weight's moment arm L.
    assert ef <= 1e-9 * weight
    assert em <= 1e-9 * weight * SEED_LENGTH
    # the reaction moment is not trivially zero: it is of the size of the balance it is checked against
    assert np.max(np.abs(reaction[:, 2])) > 1e-4 * weight * SEED_LENGTH

    # The weld's first marker is the beam tip, which is also the tip body's centre of mass. The body receives the
    # opposite of the weld's reaction on the beam, so that reaction is −(m_t a_c − m_t g) and, about the tip point,
    # −J θ̈ (the tip body's Newton–Euler equations).
    first = model.assemble().rigid_bodies["RB"]
    body_acc = result.a[:, first : first + 3]
    weld = result.reactions["weld"]
    expected = np.column_stack(
        [
            -SEED_TIP_MASS * body_acc[:, 0],
            -SEED_TIP_MASS * (body_acc[:, 1] + G),
            -SEED_TIP_INERTIA * body_acc[:, 2],
        ]
    )
    ew = np.max(np.abs(weld - expected), axis=0)
    report(
        "seed weld Newton-Euler",
        force_error=float(max(ew[:2])),
        moment_error=float(ew[2]),
        max_weld_moment=float(np.max(np.abs(weld[:, 2]))),
    )
    assert max(ew[:2]) <= 1e-9 * weight
    assert ew[2] <= 1e-9 * weight * SEED_LENGTH


def _settle(model: fm.Model, t_end: float, dt: float) -> fm.SimulationResult:
    result = model.simulate(t_end, fm.SolverOptions(dt=dt, rho_inf=0.5))
    assert np.max(np.abs(result.v[-1])) < 1e-8, "the damped run must have come to rest"
    return result


def test_seed_clamp_reaction_at_static_equilibrium() -> None:
    """At rest under gravity the clamp carries the whole weight, (0, (m_b + m_t) g), and the moment of the weights
    about the clamp in the deformed shape, g (∫ρA x ds + m_t x_t). The seed model comes to rest with stiffness-
    proportional damping; masses are divided by 1e4 and gravity multiplied by 1e4 (same weights, so the same statics)
    so that it settles within 0.2 s."""
    scale = 1e4
    model = seed_like(8, mass_scale=scale, damping_beta=4e-3, gravity=G * scale)
    result = _settle(model, 0.2, 5e-4)
    reaction = result.reactions["clamp"][-1]
    nodes = result.beam_nodes("FB")[-1]
    s1, _ = hermite_integrals(SEED_LENGTH / 8)
    beam_x = sum(float(s1 @ block[:, 0]) for block in element_blocks(nodes))  # ∫ x ds, exact for the cubic
    x_tip = float(result.body("RB")[-1, 0])
    weight = (SEED_BEAM_MASS + SEED_TIP_MASS) * G
    moment = G * (SEED_BEAM_MASS / SEED_LENGTH * beam_x + SEED_TIP_MASS * x_tip)
    undeformed = G * (SEED_BEAM_MASS * SEED_LENGTH / 2 + SEED_TIP_MASS * SEED_LENGTH)
    report(
        "seed static clamp reaction",
        fx=float(reaction[0]),
        fy=float(reaction[1]),
        weight=weight,
        mz=float(reaction[2]),
        moment_deformed=moment,
        moment_undeformed_shape=undeformed,
    )
    # Settled to |v| < 1e-8 m/s: inertia forces are negligible; equilibrium then holds to the Newton tolerance, so
    # 1e-7 relative is ample.
    assert abs(reaction[0]) <= 1e-7 * weight
    assert reaction[1] == pytest.approx(weight, rel=1e-7)
    assert reaction[2] == pytest.approx(moment, rel=1e-7)
    # and the damped run found the same equilibrium as the static solver (Newton tolerance 1e-8 relative)
    static = seed_model(8).solve_static(fm.StaticOptions(load_steps=4))
    np.testing.assert_allclose(result.body("RB")[-1], static.body("RB"), rtol=0, atol=1e-6)


def test_tip_load_clamp_reaction() -> None:
    """Cantilever under a tip load P = 3 EI/L² in −y: at equilibrium the clamp pushes the beam up with (0, P) and
    holds it with the moment P·x_tip counter-clockwise, where x_tip/L = 1 − 0.2544201846 for the elastica (SPEC §6).
    The reactions come from the static solution."""
    length, diameter, e = 0.4, 1e-3, 2.07e11
    section = fm.circular_section(diameter)
    load = 3.0 * e * section.second_moment / length**2
    model = cantilever(length, 16, section, steel(youngs_modulus=e))
    model.add_force("P", fm.BeamPoint("beam", length), (0.0, -load))
    result = model.solve_static(fm.StaticOptions(load_steps=4))
    reaction = result.reactions["clamp"]
    x_tip_elastica = length * (1.0 - 0.2544201846)
    x_tip = float(result.beam_nodes("beam")[-1, 0])
    report(
        "tip-load clamp reaction",
        fy_over_P=float(reaction[1] / load),
        mz_over_P_xtip_elastica=float(reaction[2] / (load * x_tip_elastica)),
        mz_over_P_xtip_computed=float(reaction[2] / (load * x_tip)),
    )
    assert abs(reaction[0]) <= 1e-7 * load
    assert reaction[1] == pytest.approx(load, rel=1e-7)
    # equilibrium of the computed shape (exact up to the Newton tolerance)
    assert reaction[2] == pytest.approx(load * x_tip, rel=1e-7)
    # against the elastica: the statics tests hold the 16-element shortening u/L to 1e-3 of the elastica, i.e.
    # x_tip to 1e-3 L = 1.34e-3 of x_tip = 0.746 L; the same bound applies to the root moment P·x_tip
    assert reaction[2] == pytest.approx(load * x_tip_elastica, rel=1.35e-3)
