"""Stress from equilibrium (N, Q, M from the balance of the forces on the part of the beam up to the section) on the
seed model in motion, against a fine mesh computed here: the moment at the clamp is the clamp's reaction, the
values are continuous across element boundaries, the peaks over 3 s and the histories of the first swing of coarse
meshes are close to the converged ones, and both methods converge at the orders stated in docs/stress.md."""

from __future__ import annotations

import flexmbd as fm
import numpy as np
import pytest
from conftest import TIGHT_NEWTON, report
from flexmbd.examples import seed_model
from flexmbd.post.fatigue import assess_beam, count_cycles, miner_damage, parse_sn_curve

POINTS = np.array([0.0, 0.05, 0.1, 0.2])  # the clamp and three interior points [m]
FIRST_SWING, RUN = 0.6, 3.0  # s
FINE = 64  # elements of the reference: its peaks are within 0.04 % of 128 elements' (docs/stress.md)


def _run(elements: int, t_end: float) -> fm.SimulationResult:
    return seed_model(elements).simulate(t_end, fm.SolverOptions(dt=1e-4, output_interval=1e-3))


def _top(result: fm.SimulationResult, method: str = "equilibrium") -> np.ndarray:
    """Top-fibre stress histories at POINTS, (n_out, 4) [Pa]."""
    return result.section("FB", POINTS, ("top",), method=method).stress[:, :, 0]  # type: ignore[arg-type]


def _peaks(result: fm.SimulationResult, method: str = "equilibrium") -> np.ndarray:
    return np.abs(_top(result, method)).max(axis=0)


@pytest.fixture(scope="module")
def full_runs() -> dict[int, fm.SimulationResult]:
    return {n: _run(n, RUN) for n in (8, 16, FINE)}


@pytest.fixture(scope="module")
def swings() -> dict[int, fm.SimulationResult]:
    return {n: _run(n, FIRST_SWING) for n in (4, 8, 16, 32, 128)}


def test_the_moment_at_the_clamp_is_the_clamps_reaction_moment() -> None:
    """The part beyond the root section is the whole wire with its tip body, in motion; its balance is the clamp's
    reaction. They differ by the nodal force residual the Newton iteration leaves: 1e-6 of the largest moment with
    the default tolerance (measured 1.6e-7), 1e-10 when Newton iterates to its round-off floor (measured 3.4e-11)."""
    for newton, bound in ((fm.NewtonSettings(), 1e-6), (TIGHT_NEWTON, 1e-10)):
        result = seed_model(8).simulate(0.2, fm.SolverOptions(dt=1e-4, output_interval=1e-3, newton=newton))
        moment = result.section_forces("FB", 0.0).bending_moment[:, 0]
        reaction = result.reactions["clamp"][:, 2]
        difference = np.abs(moment + reaction).max() / np.abs(reaction).max()
        report(f"clamp moment vs reaction, {newton}", relative_difference=float(difference))
        assert difference <= bound


def test_the_stress_is_continuous_across_element_boundaries(swings: dict[int, fm.SimulationResult]) -> None:
    """Evaluated from the element before a node (ξ = 1) and from the one after it (ξ = 0), the stress from
    equilibrium agrees (no joint or load acts at the wire's interior nodes) up to the nodal force residual of the
    Newton tolerance: less than 1e-4 of the peak (measured 1e-5), where the curvature stress jumps by up to 20 %.
    The shear force is continuous too."""
    result = swings[8]
    peak = np.abs(result.stress_along("FB").stress).max()
    _, jumps = result.stress_jumps("FB")
    _, curvature_jumps = result.stress_jumps("FB", method="curvature")
    report(
        "stress jumps at nodes, 8 elements, first swing",
        equilibrium=float(np.abs(jumps).max() / peak),
        curvature=float(np.abs(curvature_jumps).max() / peak),
    )
    assert np.abs(jumps).max() <= 1e-4 * peak
    assert np.abs(curvature_jumps).max() >= 0.05 * peak  # the comparison has teeth
    nodes = np.arange(1, 8) * 0.05
    before = result.section_forces("FB", nodes - 1e-12).shear_force
    after = result.section_forces("FB", nodes + 1e-12).shear_force
    assert np.abs(before - after).max() <= 1e-4 * np.abs(before).max()


def test_peaks_over_three_seconds(full_runs: dict[int, fm.SimulationResult]) -> None:
    """The largest top-fibre stress over 3 s against the fine mesh: at the clamp within 0.5 % with 8 elements
    (measured +0.14 %; the curvature stress +4.7 %); at s = 0.05, 0.1, 0.2 m within 0.5 % with 16 elements
    (−0.20, +0.02, +0.37 %) and with 8 elements at most half the curvature stress's error of the same run (−2.3,
    +1.4, +3.0 % against −7.5, −3.3, −7.6 %). The 8-element errors inside the wire are those of its dynamics, not
    of its stress: their first swing is within 0.25 % (test below); later peaks drift with the mesh's own phase."""
    reference = _peaks(full_runs[FINE])
    errors = {n: _peaks(full_runs[n]) / reference - 1 for n in (8, 16)}
    curvature = {n: _peaks(full_runs[n], "curvature") / reference - 1 for n in (8, 16)}
    for n in (8, 16):
        report(f"peaks over 3 s, {n} elements, s = {POINTS} m", equilibrium=errors[n], curvature=curvature[n])
    assert abs(errors[8][0]) <= 5e-3
    assert np.all(np.abs(errors[16][1:]) <= 5e-3)
    assert np.all(np.abs(errors[8][1:]) <= 0.5 * np.abs(curvature[8][1:]))


def test_first_swing_histories_with_eight_elements(swings: dict[int, fm.SimulationResult]) -> None:
    """Over the first swing the top-fibre stress histories at the four points with 8 elements are within 1 % of
    the converged history's peak in the max norm (measured 0.60, 0.36, 0.42, 0.61 %; the curvature stress 5.5 to
    13 %), and their peaks within 0.25 %."""
    reference, coarse = _top(swings[128]), _top(swings[8])
    peak = np.abs(reference).max(axis=0)
    history = np.abs(coarse - reference).max(axis=0) / peak
    curvature = np.abs(_top(swings[8], "curvature") - reference).max(axis=0) / peak
    peaks = np.abs(coarse).max(axis=0) / peak - 1
    report("first swing, 8 elements, max-norm error / peak", equilibrium=history, curvature=curvature, peaks=peaks)
    assert np.all(history <= 1e-2)
    assert np.all(np.abs(peaks) <= 2.5e-3)
    assert np.all(curvature >= 3 * history)


def test_convergence_orders_of_both_methods(swings: dict[int, fm.SimulationResult]) -> None:
    """Max-norm error of the first-swing histories at the four points against 128 elements, for 4 … 32 elements:
    the stress from equilibrium converges as h² (the order of the motion itself; measured 1.87–2.07 from 8 to 32
    elements) and is below the curvature stress for every mesh; the curvature stress converges as h^1.5 at the
    clamp, a node (measured 1.52), and about as h³ inside the wire (2.8–3.3), from errors 10 to 30 times larger on
    coarse meshes."""
    reference = _top(swings[128])
    peak = np.abs(reference).max(axis=0)
    meshes = (4, 8, 16, 32)
    errors = {
        m: np.array([np.abs(_top(swings[n], m) - reference).max(axis=0) / peak for n in meshes])
        for m in ("equilibrium", "curvature")
    }
    h = np.log(np.array(meshes, dtype=float))
    orders = {m: -np.polyfit(h[1:], np.log(e[1:]), 1)[0] for m, e in errors.items()}  # slope over 8 … 32
    report("convergence order over 8 … 32 elements (per point)", **orders)
    assert np.all(errors["equilibrium"] < errors["curvature"])
    assert np.all(orders["equilibrium"] >= 1.8)
    assert np.all(orders["curvature"] >= 1.3)


def test_fatigue_damage_follows(full_runs: dict[int, fm.SimulationResult]) -> None:
    """The seed example's Eurocode 3 detail (category 160 MPa): the damage along the wire from equilibrium has no
    jump at the nodes (at most 1e-3 of the largest, measured 1.4e-7; the curvature stress's jumps by 24 % with 8
    elements); the hot-spot damage per repeat of the 3 s history with 16 elements is within 3 % of the fine mesh's
    (measured −0.5 %; the curvature stress +4.3 %), and with 8 elements over the history up to the wire's whip at
    1.64 s (−0.6 %; curvature +14 %). Over the whole 3 s, 8 elements miss that whip's 780 MPa excursion, since the
    coarse mesh's own motion differs after it, and their damage is 10 % low (docs/fatigue.md)."""
    curve = parse_sn_curve("eurocode3:160e6")
    eight = assess_beam(full_runs[8], "FB", curve)
    node = np.flatnonzero(np.isclose(eight.arc_length[1:], eight.arc_length[:-1]))
    jump = np.abs(eight.damage[node] - eight.damage[node + 1]).max() / eight.damage.max()
    curvature = assess_beam(full_runs[8], "FB", curve, method="curvature")
    curvature_jump = np.abs(curvature.damage[node] - curvature.damage[node + 1]).max() / curvature.damage.max()
    assert jump <= 1e-3 and curvature_jump >= 0.1
    converged = assess_beam(full_runs[FINE], "FB", curve).worst.damage
    sixteen = assess_beam(full_runs[16], "FB", curve).worst.damage / converged - 1

    def damage_until(result: fm.SimulationResult, t_end: float) -> float:
        history = _top(result)[result.t <= t_end, 0]
        return miner_damage(count_cycles(history, residue="repeat"), curve).total

    before_whip = damage_until(full_runs[8], 1.6) / damage_until(full_runs[FINE], 1.6) - 1
    report("hot-spot damage", sixteen_elements=sixteen, eight_elements_to_1_6_s=before_whip, node_jump=jump)
    assert abs(sixteen) <= 0.03 and abs(before_whip) <= 0.03
