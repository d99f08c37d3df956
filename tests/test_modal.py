"""Linear natural frequencies of the seed cantilever (SPEC §6) against the Euler–Bernoulli characteristic equation."""

from __future__ import annotations

import flexmbd as fm
import numpy as np
import pytest
from conftest import (
    SEED_BEAM_MASS,
    SEED_E,
    SEED_LENGTH,
    SEED_SECOND_MOMENT,
    SEED_TIP_INERTIA,
    SEED_TIP_MASS,
    clamped_free_frequencies,
    report,
    seed_like,
)
from flexmbd.examples import seed_model

CASES = {
    # published references (SPEC §6), Hz
    "no tip body": ((4.45957, 27.94762, 78.25415), 0.0, 0.0),
    "with tip body": ((0.765092, 18.39417, 50.33162), SEED_TIP_MASS, SEED_TIP_INERTIA),
}


@pytest.mark.parametrize("case", list(CASES))
def test_references_solve_the_characteristic_equation(case: str) -> None:
    """The quoted reference frequencies are roots of the clamped–free characteristic equation with tip mass and tip
    rotary inertia (checked independently here so that the modal test below rests on a verified truth)."""
    reference, tip_mass, tip_inertia = CASES[case]
    exact = clamped_free_frequencies(
        3,
        length=SEED_LENGTH,
        bending_stiffness=SEED_E * SEED_SECOND_MOMENT,
        mass_per_length=SEED_BEAM_MASS / SEED_LENGTH,
        tip_mass=tip_mass,
        tip_inertia=tip_inertia,
    )
    # the references are printed to 6–7 significant digits: rounding ≤ 5e-6/4.45957 ≈ 1.2e-6 relative
    np.testing.assert_allclose(exact, reference, rtol=2e-6)


@pytest.mark.parametrize("case", list(CASES))
def test_seed_natural_frequencies(case: str) -> None:
    """First three frequencies of the seed beam, 16 elements, linearised about the unloaded straight state."""
    reference, tip_mass, _ = CASES[case]
    model = seed_model(16) if tip_mass else seed_like(16, tip_body=False)
    modal = model.modal(3)
    errors = (np.asarray(modal.frequencies) - reference) / reference
    report(
        f"modal {case}",
        **{f"f{i + 1}": f for i, f in enumerate(modal.frequencies)},
        **{f"rel_err{i + 1}": e for i, e in enumerate(errors)},
    )
    # Tolerance 0.1 %: with consistent mass the cubic Hermite element overestimates ω² by about (k l)⁴/720, i.e. the
    # frequency by (k l)⁴/1440, with k l = β_i/16. The third mode (β₃ ≈ 7.85 without, ≈ 6.3 with the tip body) gives
    # (0.49)⁴/1440 ≈ 4e-5, 25 times inside 1e-3; mass, stiffness or boundary-condition mistakes shift by percent.
    assert modal.frequencies.shape == (3,)
    assert np.all(np.abs(errors) <= 1e-3)


def test_hand_built_seed_matches_the_example() -> None:
    """The hand-built seed beam used above (and in the reaction tests) is the example's beam, body and joints."""
    example, built = seed_model(16).to_spec(), seed_like(16).to_spec()
    for key in ("gravity", "beams", "rigid_bodies", "joints"):
        assert built[key] == example[key], key


def test_damping_ratios_of_beam_damping_and_of_a_damper() -> None:
    """Kelvin–Voigt damping β of every beam is proportional to the stiffness about the unloaded state, C = βK, so
    each mode has ζ = βω/2 exactly (to the eigen-solution's round-off, 1.3e-9 of the lowest mode's ζ, whose
    eigenvalue is 1e-7 of the largest); a mass on a spring–damper has ζ = c/(2√(km))."""
    beta = 2e-4
    modal = seed_like(16, tip_body=False, damping_beta=beta).modal(3)
    np.testing.assert_allclose(modal.damping_ratios, beta * modal.angular_frequencies / 2, rtol=1e-8)
    mass, k, c = 2.0, 800.0, 4.0
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_rigid_body("mass", mass, 0.0, (0.1, 0.0))
    model.add_prismatic("guide", fm.Ground((0.0, 0.0)), fm.BodyPoint("mass"))
    model.add_spring("spring", fm.Ground((0.0, 0.0)), fm.BodyPoint("mass"), k, damping=c)
    (zeta,) = model.modal(1).damping_ratios
    assert zeta == pytest.approx(c / (2 * np.sqrt(k * mass)), rel=1e-9)
