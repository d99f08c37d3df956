"""Time integration: pendulum period, energy conservation, constraint satisfaction and convergence order."""

from __future__ import annotations

import functools
import math

import flexmbd as fm
import numpy as np
import pytest
from conftest import (
    PENDULUM_ARM,
    PENDULUM_MASS,
    PENDULUM_PIVOT_INERTIA,
    TIGHT_FULL_NEWTON,
    TIGHT_NEWTON,
    G,
    report,
    rigid_pendulum,
    steel,
)
from scipy.special import ellipk


def zero_crossings(t: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Times where w changes sign (t = 0 excluded), linearly interpolated between the two outputs around it."""
    k = np.nonzero(np.sign(w[1:-1]) != np.sign(w[2:]))[0] + 1
    return t[k] - w[k] * (t[k + 1] - t[k]) / (w[k + 1] - w[k])


def test_large_amplitude_rigid_pendulum_period() -> None:
    """Released at rest at θ0 = 2 rad: T = 4 √(I_O/(m g a)) K(k), k = sin(θ0/2) (scipy's ellipk takes m = k²)."""
    theta0 = 2.0
    period = (
        4.0
        * math.sqrt(PENDULUM_PIVOT_INERTIA / (PENDULUM_MASS * G * PENDULUM_ARM))
        * ellipk(math.sin(theta0 / 2.0) ** 2)
    )
    dt = 1e-3
    result = rigid_pendulum(theta0).simulate(1.05 * period, fm.SolverOptions(dt=dt, rho_inf=1.0))
    omega = result.v[:, 2]
    turning = zero_crossings(result.t, omega)
    assert len(turning) == 2, "expected the turning points at T/2 and T"
    full = (turning[1] - period) / period
    half = (2.0 * (turning[1] - turning[0]) - period) / period
    amplitude = float(np.min(result.body("bob")[:, 2]))
    report(
        "rigid pendulum period",
        T_exact=period,
        T_measured=turning[1],
        rel_err=full,
        rel_err_second_half=half,
        opposite_amplitude=amplitude,
    )
    # Tolerance 1e-4. The ρ∞ = 1 method (trapezoidal-like) lengthens the period by about (ω h)²/12; the fastest
    # rate here is ω_max = √(2 m g a (1 − cos θ0)/I_O) ≈ 7.1 rad/s, so (7.1e-3)²/12 ≈ 4e-6. Linear interpolation of ω at
    # a turning point is exact to O(h³) because θ''' = 0 there.
    assert abs(full) <= 1e-4
    assert abs(half) <= 1e-4
    # the swing reaches −θ0 (energy conserved) to the same relative order
    assert abs(amplitude + theta0) <= 1e-4 * theta0


def test_flexible_pendulum_conserves_energy() -> None:
    """A 1 m steel wire (d = 1 mm, 8 elements) pinned at one end, released horizontal under gravity, ρ∞ = 1."""
    length, diameter = 1.0, 1e-3
    section = fm.circular_section(diameter)
    material = steel()
    model = fm.Model(gravity=(0.0, -G))
    model.add_beam("wire", [(0.0, 0.0), (length, 0.0)], 8, section, material)
    model.add_pin_to_ground("pin", fm.BeamPoint("wire", 0.0))
    model.add_strain_sensor("mid", "wire", 0.5 * length)
    result = model.simulate(1.0, fm.SolverOptions(dt=1e-3, rho_inf=1.0))
    balance = result.energies.balance
    # Scale: the potential energy the wire gives up falling from horizontal to vertical, m g L/2 — the energy that
    # is exchanged between potential, kinetic and strain energy during the swing (max kinetic energy is nearly the
    # same, but it is itself a computed quantity).
    scale = material.density * section.area * length * G * length / 2.0
    drift = float(np.max(np.abs(balance - balance[0]))) / scale
    curvature = float(np.max(np.abs(result.sensors["mid_curvature"])))
    report(
        "flexible pendulum",
        energy_drift=drift,
        max_kinetic_over_scale=float(result.energies.kinetic.max() / scale),
        max_strain_over_scale=float(result.energies.strain.max() / scale),
        max_mid_curvature=curvature,
    )
    # The swing happens (kinetic energy reaches about m g L/2) and the wire bends visibly (κ L > 0.1: a sag of a few
    # cm) so that strain energy takes part in the exchange.
    assert result.energies.kinetic.max() >= 0.9 * scale
    assert curvature * length > 0.1
    # Tolerance 1e-4: with ρ∞ = 1 the energy error is O((ω h)²) and bounded; the swing (ω ≈ √(3g/2L) ≈ 4 rad/s) and
    # the first bending mode of the pinned wire (≈ 3 Hz, ω h ≈ 0.02) give (ω h)² ≲ 4e-4 times a small constant.
    assert drift <= 1e-4


def test_seed_constraints_hold_at_every_step(seed_run: tuple[fm.Model, fm.SimulationResult]) -> None:
    """Clamp and weld of the seed model are satisfied to 1e-10 at every step (output every step, 0.3 s)."""
    _, result = seed_run
    dt = fm.SolverOptions().dt
    assert len(result.t) == round(0.3 / dt) + 1
    np.testing.assert_allclose(np.diff(result.t), dt, rtol=1e-6)
    nodes = result.beam_nodes("FB")
    body = result.body("RB")
    # residuals computed here from the coordinates: clamp (root at the origin, slope along x) and weld (tip at the
    # body's centre of mass, tip slope along the body's x axis)
    clamp_position = np.hypot(nodes[:, 0, 0], nodes[:, 0, 1])
    clamp_slope = np.abs(nodes[:, 0, 3])
    weld_position = np.hypot(nodes[:, -1, 0] - body[:, 0], nodes[:, -1, 1] - body[:, 1])
    weld_slope = np.abs(nodes[:, -1, 2] * np.sin(body[:, 2]) - nodes[:, -1, 3] * np.cos(body[:, 2]))
    worst = max(clamp_position.max(), clamp_slope.max(), weld_position.max(), weld_slope.max())
    report(
        "seed constraints",
        max_reported=float(result.constraint_violation.max()),
        max_recomputed=float(worst),
        tip_drop=float(-nodes[:, -1, 1].min()),
    )
    # The motion is large (the tip falls by decimetres) while Newton is asked for |Φ| ≤ 1e-11 (default
    # constraint_tolerance); 1e-10 leaves a factor 10 for the output's own round-off.
    assert -nodes[:, -1, 1].min() > 0.05
    assert np.all(result.constraint_violation <= 1e-10)
    assert worst <= 1e-10


@functools.cache
def _pendulum_end_state(dt: float, rho_inf: float, modified: bool) -> tuple[np.ndarray, int]:
    """q(1 s) of the θ0 = 2 rad pendulum and the number of rejected steps."""
    newton = TIGHT_NEWTON if modified else TIGHT_FULL_NEWTON
    options = fm.SolverOptions(dt=dt, rho_inf=rho_inf, newton=newton, output_interval=1.0)
    result = rigid_pendulum(2.0).simulate(1.0, options)
    assert result.t[-1] == pytest.approx(1.0, abs=1e-12)
    return result.q[-1], result.stats["rejected_steps"]


@pytest.mark.parametrize("modified", [True, False], ids=["modified-newton", "full-newton"])
@pytest.mark.parametrize("rho_inf", [1.0, 0.8])
def test_second_order_convergence_in_time(rho_inf: float, modified: bool) -> None:
    """Error of q(1 s) of the large-amplitude pendulum against a dt = 1e-4 reference, for h = 5 ms and 2.5 ms, with the
    tight Newton tolerances (relative 1e-12, absolute 1e-14, constraints 1e-13) and either Newton variant."""
    reference, rejected_ref = _pendulum_end_state(1e-4, rho_inf, False)
    assert rejected_ref == 0
    h = 5e-3
    q1, rejected1 = _pendulum_end_state(h, rho_inf, modified)
    q2, rejected2 = _pendulum_end_state(h / 2, rho_inf, modified)
    e1 = float(np.max(np.abs(q1 - reference)))
    e2 = float(np.max(np.abs(q2 - reference)))
    order = math.log2(e1 / e2)
    report(
        f"time convergence rho={rho_inf} modified={modified}",
        err_h=e1,
        err_h2=e2,
        order=order,
        rejected_h=rejected1,
        rejected_h2=rejected2,
    )
    # The reference (full Newton, fixed steps) has (1e-4/2.5e-3)² = 1/625 of the error e2, which moves the observed
    # order by < 0.01. A Newton tolerance of 1e-12 must leave errors orders of magnitude below e2 (about
    # (ω_max h)²/12 · θ0 ≈ 1e-5 rad at h = 2.5 ms), whichever Newton variant is used. The observed order must be
    # 2 ± 0.2 (h = 5 ms is in the asymptotic range: ω_max h ≈ 0.035).
    assert abs(order - 2.0) <= 0.2


def test_dense_and_sparse_factorizations_give_the_same_motion() -> None:
    """The seed model (4 elements, 0.05 s) with full Newton on either LU: the same steps, tip within round-off."""
    from flexmbd.examples import seed_model

    model = seed_model(4)
    runs = {
        solver: model.simulate(
            0.05, fm.SolverOptions(dt=1e-4, linear_solver=solver, newton=fm.NewtonSettings(modified=False))
        )
        for solver in ("dense", "sparse")
    }
    dense, sparse = runs["dense"], runs["sparse"]
    assert dense.stats["steps"] == sparse.stats["steps"]
    np.testing.assert_allclose(dense.sensors["tip_y"], sparse.sensors["tip_y"], rtol=0, atol=1e-12)
