"""Strain and stress recovery (paper Eq. 15–18) against closed-form mechanics, and sensors against the stored state."""

from __future__ import annotations

import math

import flexmbd as fm
import numpy as np
import pytest
from conftest import G, cantilever, report, steel
from flexmbd.examples import seed_model

LENGTH, DIAMETER, E = 0.4, 1e-3, 2.07e11


def test_tip_moment_surface_stress_is_e_c_over_r() -> None:
    """Pure tip moment M: arc of radius R = EI/M, surface stress ∓E c/R (compression on the inside, the top for
    M > 0), bending moment M everywhere."""
    section = fm.circular_section(DIAMETER)
    model = cantilever(LENGTH, 8, section, steel(youngs_modulus=E))
    moment = 0.5 * math.pi * E * section.second_moment / LENGTH  # bends the beam into a quarter circle
    model.add_moment("M", fm.BeamPoint("beam", LENGTH), moment)
    result = model.solve_static(fm.StaticOptions(load_steps=2))
    radius = E * section.second_moment / moment
    expected = E * section.fibre_top / radius
    barlow = result.barlow_stress("beam")
    err_top = float(np.max(np.abs(barlow.stress[0, :, 0] / -expected - 1.0)))
    err_bottom = float(np.max(np.abs(barlow.stress[0, :, 1] / expected - 1.0)))
    err_moment = float(np.max(np.abs(barlow.bending_moment[0] / moment - 1.0)))
    report("tip moment stress", rel_err_top=err_top, rel_err_bottom=err_bottom, rel_err_moment=err_moment)
    # 8 elements on a quarter circle (l/R = 0.2): the cubic interpolant's curvature error is O((l/R)²)·const and
    # smallest at the Barlow points (measured 5e-4); the target is 1e-3
    assert max(err_top, err_bottom, err_moment) <= 1e-3


def test_tip_load_root_moment_is_load_times_deformed_lever_arm() -> None:
    """PL²/EI = 3: the clamp's reaction moment equals P·x_tip of the computed shape, and the recovered root
    curvature matches the elastica's κ(0) = P x_tip/EI with x_tip = L (1 − 0.2544201846) (Bisshopp & Drucker).

    Stress recovery near the clamp is sensitive to the mild membrane locking of the fully integrated axial term at
    L/d = 400: with 16 elements the root moment is 1.0 % low with 5 axial Gauss points, 0.44 % with 3 (the
    default) and 0.02 % with 2 (measured). The 0.5 % target is asserted with 3 points; 5 points are held to 1.5 %."""
    section = fm.circular_section(DIAMETER)
    load = 3.0 * E * section.second_moment / LENGTH**2
    elastica = load * LENGTH * (1.0 - 0.2544201846)
    for axial_points, tolerance in ((3, 5e-3), (5, 1.5e-2)):
        model = fm.Model(gravity=(0.0, 0.0))
        model.add_beam(
            "beam", [(0.0, 0.0), (LENGTH, 0.0)], 16, section, steel(youngs_modulus=E), axial_points=axial_points
        )
        model.add_clamp("clamp", fm.BeamPoint("beam", 0.0))
        model.add_force("P", fm.BeamPoint("beam", LENGTH), (0.0, -load))
        result = model.solve_static(fm.StaticOptions(load_steps=4))
        x_tip = float(result.beam_nodes("beam")[-1, 0])
        reaction = float(result.reactions["clamp"][2])
        # the beam turns right under the downward load: κ < 0, M = EIκ < 0 at the root
        root = -float(result.section("beam", 0.0).bending_moment[0, 0])
        report(
            f"tip-load root moment, {axial_points} axial points",
            reaction_over_p_xtip=reaction / (load * x_tip),
            root_over_elastica=root / elastica,
        )
        assert reaction == pytest.approx(load * x_tip, rel=1e-9)  # equilibrium of the computed shape
        assert root == pytest.approx(elastica, rel=tolerance)


def test_bar_in_pure_tension_has_stress_f_over_a() -> None:
    """An axial tip force F: N = F and σ = F/A on every fibre (no bending)."""
    section = fm.circular_section(DIAMETER)
    model = cantilever(LENGTH, 4, section, steel(youngs_modulus=E))
    force = 50.0
    model.add_force("F", fm.BeamPoint("beam", LENGTH), (force, 0.0))
    result = model.solve_static()
    table = result.stress_along("beam", 3)
    # ε = |r′| − 1 is exactly F/(EA) for this load; only round-off (ε_mach · E) remains
    np.testing.assert_allclose(table.stress[0], force / section.area, rtol=1e-9)
    np.testing.assert_allclose(table.axial_force[0], force, rtol=1e-9)


def test_exact_and_small_strain_curvature_agree_for_tiny_stretch() -> None:
    """Eq. 16 κ = (r′ × r″)/|r′|³ and Eq. 17 κ ≈ |r″| agree when the axial strain is tiny (a pure tip moment
    leaves ε ≈ 0): for a uniformly stretched arc Eq. 17 is (1 + ε)² times Eq. 16."""
    section = fm.circular_section(DIAMETER)
    model = cantilever(LENGTH, 16, section, steel(youngs_modulus=E))
    model.add_moment("M", fm.BeamPoint("beam", LENGTH), 0.25 * math.pi * E * section.second_moment / LENGTH)
    result = model.solve_static(fm.StaticOptions(load_steps=2))
    exact = result.barlow_stress("beam", curvature="geometric")
    small = result.barlow_stress("beam", curvature="small_strain")
    eps = exact.strain[0]
    report("curvature Eq16 vs Eq17, pure moment", max_strain=float(np.max(np.abs(eps))))
    assert np.max(np.abs(eps)) < 1e-6
    np.testing.assert_allclose(small.curvature[0], exact.curvature[0], rtol=1e-5)


def test_stretched_arc_curvature_ratio() -> None:
    """A prescribed state, an arc of radius R stretched uniformly by λ = 1.01: r(s) = R(sin(λs/R), 1 − cos(λs/R)),
    so r′ = λt and r″ = (λ²/R) n. Eq. 16 gives the true curvature 1/R, Eq. 17 gives λ²/R: they differ by the
    predicted factor (1 + ε)², ε = λ − 1, and the recovered axial strain is ε."""
    section = fm.circular_section(DIAMETER)
    n, radius, stretch = 16, 0.3, 1.01
    model = cantilever(LENGTH, n, section, steel(youngs_modulus=E))
    system = model.assemble()
    first = system.node_dofs("beam")[0]
    q = np.array(system.q0)
    for i, s_ref in enumerate(np.linspace(0.0, LENGTH, n + 1)):
        phi = stretch * s_ref / radius
        q[first + 4 * i : first + 4 * i + 4] = [
            radius * math.sin(phi),
            radius * (1 - math.cos(phi)),
            stretch * math.cos(phi),
            stretch * math.sin(phi),
        ]
    state = fm.StaticResult(
        model,
        system,
        {
            "coordinates": q,
            "multipliers": np.zeros(system.ncon),
            "reactions": np.zeros((1, 3)),
            "load_increments": 0,
            "newton_iterations": 0,
            "contacts": np.zeros((0, 4)),
            "sensors": np.zeros(0),
            "warnings": [],
        },
    )
    exact = state.barlow_stress("beam", curvature="geometric")
    small = state.barlow_stress("beam", curvature="small_strain")
    ratio = small.curvature[0] / exact.curvature[0]
    report(
        "stretched arc",
        kappa_r_minus_1=float(np.max(np.abs(exact.curvature[0] * radius - 1))),
        ratio_minus_predicted=float(np.max(np.abs(ratio - stretch**2))),
    )
    # cubic Hermite interpolation of the arc: element angle λl/R = 0.084 rad, curvature and stretch errors at the
    # Barlow points O((λl/R)²)/… ≈ 1e-4 or below
    np.testing.assert_allclose(exact.strain[0], stretch - 1.0, rtol=1e-3)
    np.testing.assert_allclose(exact.curvature[0], 1.0 / radius, rtol=1e-3)
    np.testing.assert_allclose(ratio, stretch**2, rtol=1e-4)


def test_drooping_cantilever_is_in_tension_on_top() -> None:
    section = fm.circular_section(DIAMETER)
    model = cantilever(LENGTH, 8, section, steel(youngs_modulus=E), gravity=(0.0, -G))
    result = model.solve_static()
    root = result.section("beam", 0.0)
    assert root.curvature[0, 0] < 0.0
    assert root.stress[0, 0, 0] > 0.0 > root.stress[0, 0, 1]


@pytest.mark.parametrize("method", ["equilibrium", "curvature"])
def test_seed_sensors_equal_stresses_recomputed_from_the_state(method: str) -> None:
    """The stress and strain sensors recorded during the run equal the values evaluated afterwards from the stored
    state (q, q̇, q̈, λ), by either method; the two methods give different stresses on this coarse mesh."""
    model = seed_model(8)
    s_mid = 0.5 * LENGTH / 8
    model.add_stress_sensor("sigma_e1_mid_top", "FB", s_mid, "top", method=method)
    model.add_stress_sensor("sigma_e1_mid_bottom", "FB", s_mid, "bottom", method=method)
    model.add_strain_sensor("section", "FB", s_mid, method=method)
    result = model.simulate(0.2, fm.SolverOptions(dt=1e-4, output_interval=1e-3))
    recomputed = result.section("FB", s_mid, method=method)
    np.testing.assert_array_equal(result.section_at("FB", 0, 0.5, method=method).stress, recomputed.stress)
    np.testing.assert_array_equal(result.sensors["sigma_e1_mid_top"], recomputed.stress[:, 0, 0])
    np.testing.assert_array_equal(result.sensors["sigma_e1_mid_bottom"], recomputed.stress[:, 0, 1])
    for column in ("strain", "curvature", "axial_force", "bending_moment"):
        np.testing.assert_array_equal(result.sensors[f"section_{column}"], getattr(recomputed, column)[:, 0])
    assert np.max(np.abs(result.sensors["sigma_e1_mid_top"])) > 1e7  # the wire is really bent
    other = result.section("FB", s_mid, method="curvature" if method == "equilibrium" else "equilibrium")
    assert np.abs(other.stress - recomputed.stress).max() > 1e-3 * np.abs(recomputed.stress).max()
    np.testing.assert_array_equal(other.curvature, recomputed.curvature)  # κ is the element's either way
    peak = result.max_stress(method=method)
    assert peak is not None and peak.beam == "FB" and peak.abs_stress >= np.max(np.abs(recomputed.stress))


def test_the_stress_along_a_beam_is_computed_once_per_solution(monkeypatch) -> None:
    """A report asks for the stress along each beam about seven times (maximum, figures, envelope, fatigue,
    ParaView); the solution computes it once per set of arguments and hands out read-only arrays."""
    import flexmbd.post.stress as stress

    calls = []
    evaluate = stress.evaluate
    monkeypatch.setattr(stress, "evaluate", lambda *args, **kwargs: calls.append(args[1]) or evaluate(*args, **kwargs))
    result = seed_model(4).simulate(0.01, fm.SolverOptions(dt=1e-3))
    first = result.stress_along("FB")
    peak = result.max_stress()
    assert result.stress_along("FB") is first and peak is not None and peak.beam == "FB"
    result.stress_envelope("FB")
    assert calls == ["FB"]
    with pytest.raises(ValueError, match="read-only"):
        first.stress[0, 0, 0] = 0.0
    result.stress_along("FB", 3)
    assert calls == ["FB", "FB"]


def test_the_stress_envelope_is_taken_over_a_time_window() -> None:
    """Envelopes were over the whole run only; a start-up transient could not be left out of them."""
    result = seed_model(4).simulate(0.2, fm.SolverOptions(dt=1e-3))
    _, high, low = result.stress_envelope("FB", t_start=0.1, t_end=0.2)
    table = result.stress_along("FB")
    later = result.t >= 0.1 - 1e-9
    np.testing.assert_array_equal(high, table.stress[later].max(axis=0))
    np.testing.assert_array_equal(low, table.stress[later].min(axis=0))
    _, whole, _ = result.stress_envelope("FB")
    assert (whole >= high).all() and (whole > high).any()
    with pytest.raises(ValueError, match="must be less than"):
        result.stress_envelope("FB", t_start=0.2, t_end=0.1)
