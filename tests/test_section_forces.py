"""Section forces from equilibrium (N, Q, M from the balance of the forces on the part of the beam up to the section)
on the seed model in motion: the moment at the clamp is the clamp's reaction, the values are continuous across
element boundaries, and 8 elements give the converged peak stress where the curvature stress is 5–11 % off."""

from __future__ import annotations

import flexmbd as fm
import numpy as np
import pytest
from conftest import report
from flexmbd.examples import seed_model

TOP, SECOND_MOMENT = 0.5e-3, 4.909e-14  # outer fibre y [m] and I [m⁴] of the seed wire
POINTS = np.array([0.0, 0.05, 0.1, 0.2])  # the clamp and three interior points [m]
FIRST_SWING = 0.6  # s


def _swing(elements: int) -> fm.SimulationResult:
    return seed_model(elements).simulate(FIRST_SWING, fm.SolverOptions(dt=1e-4, output_interval=1e-3))


@pytest.fixture(scope="module")
def converged() -> fm.SimulationResult:
    return _swing(64)


def test_the_moment_at_the_clamp_is_the_clamps_reaction_moment() -> None:
    """The part beyond the root section is the whole wire with its tip body, in motion; its balance is the clamp's
    reaction. They agree to the solver's tolerance on the multipliers (1e-6 of the largest; 7e-8 measured)."""
    result = _swing(8)
    moment = result.section_forces("FB", 0.0).bending_moment[:, 0]
    reaction = result.reactions["clamp"][:, 2]
    assert np.abs(moment + reaction).max() <= 1e-6 * np.abs(reaction).max()


def test_section_forces_are_continuous_across_element_boundaries() -> None:
    """Evaluated from the element before a node (ξ = 1) and from the one after it (ξ = 0), the section forces agree
    (no joint or load acts at the wire's interior nodes), up to the nodal force residual that the Newton tolerance
    leaves in a dynamic step (the inertia terms scale it by m/h²): the fibre stress N/A − yM/I jumps by less than
    1e-4 of its peak (measured 1.9e-5; the curvature stress jumps by up to 15 %), the shear force by less than 1e-4
    of its peak."""
    model = seed_model(8)
    result = model.simulate(0.2, fm.SolverOptions(dt=1e-4, output_interval=1e-3))
    system = model.assemble()
    ends = np.arange(7, dtype=np.int64)
    args = (result.q, result.v, result.a, result.lam, result.t)
    before = system.section_forces("FB", ends, np.ones(7), *args)
    after = system.section_forces("FB", ends + 1, np.zeros(7), *args)
    area = 785.4e-9

    def stress(forces: dict[str, np.ndarray]) -> np.ndarray:
        return forces["axial_force"] / area - TOP * forces["bending_moment"] / SECOND_MOMENT

    peak = np.abs(stress(before)).max()
    assert np.abs(stress(before) - stress(after)).max() <= 1e-4 * peak
    shear = np.abs(before["shear_force"]).max()
    assert np.abs(before["shear_force"] - after["shear_force"]).max() <= 1e-4 * shear


def test_eight_elements_give_the_converged_peak_stress(converged: fm.SimulationResult) -> None:
    """The largest top-fibre bending stress −c M/I over the first swing at the clamp and at s = 0.05, 0.1, 0.2 m
    with 8 elements is within 0.5 % of the 64-element value (measured: 0.07–0.22 %); the curvature stress of the
    same run is 5–11 % off."""
    coarse = _swing(8)

    def peaks(result: fm.SimulationResult) -> np.ndarray:
        moment = result.section_forces("FB", POINTS).bending_moment
        return np.abs(TOP * moment / SECOND_MOMENT).max(axis=0)

    reference, recovered = peaks(converged), peaks(coarse)
    curvature = np.array([np.abs(coarse.fibre_stress("FB", s, "top")).max() for s in POINTS])
    errors, curvature_errors = recovered / reference - 1, curvature / reference - 1
    for s, e, c in zip(POINTS, errors, curvature_errors, strict=True):
        report(
            f"section forces, 8 elements, first swing, s = {s} m", recovered_error=float(e), curvature_error=float(c)
        )
    assert np.all(np.abs(errors) <= 5e-3)
    assert np.all(np.abs(curvature_errors) > 10 * np.abs(errors))  # the comparison shows what equilibrium adds
