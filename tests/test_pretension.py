"""Pre-tension: a wire pinned at both ends with an axial pre-strain carries the tension EAε_p, sags under its weight
as the tensioned beam of beam theory does, and vibrates at the tensioned beam's frequency; the natural-length form
gives the same wire."""

from __future__ import annotations

import math

import flexmbd as fm
import numpy as np
import pytest

STEEL = fm.Material(youngs_modulus=210e9, density=7850.0)
WIRE = fm.circular_section(0.001)
LENGTH, PRESTRAIN, G = 1.0, 1e-3, 9.81


def wire(**pretension: float) -> fm.Model:
    model = fm.Model(gravity=(0.0, -G))
    model.add_beam("wire", [(0.0, 0.0), (LENGTH, 0.0)], 16, WIRE, STEEL, **pretension)
    model.add_pin_to_ground("left", fm.BeamPoint("wire", 0.0))
    model.add_pin_to_ground("right", fm.BeamPoint("wire", LENGTH))
    return model


def test_a_pretensioned_wire_sags_and_rings_as_the_tensioned_beam() -> None:
    """T = EAε_p (the sag's own stretch adds 6e-6 of it); mid-span sag w = qL²/(8T) − (qEI/T²)(1 − sech(λ/2)),
    λ = L√(T/EI) (pinned tensioned beam under uniform load q); first frequency ω² = (π/L)²(T + EI(π/L)²)/(ρA)."""
    model = wire(prestrain=PRESTRAIN)
    static = model.solve_static()
    ea, ei, rho_a = STEEL.youngs_modulus * WIRE.area, STEEL.youngs_modulus * WIRE.second_moment, 7850.0 * WIRE.area
    tension = ea * PRESTRAIN
    fx, _, _ = static.reactions["left"]
    assert -fx == pytest.approx(tension, rel=2e-5)  # the wire pulls the left pin to the right
    q, lam = rho_a * G, LENGTH * math.sqrt(tension / ei)
    sag = q * LENGTH**2 / (8 * tension) - q * ei / tension**2 * (1 - 1 / math.cosh(lam / 2))
    _, xy = static.centre_line("wire", 2)
    assert -xy[0, 16, 1] == pytest.approx(sag, rel=1e-3)  # point 16: the first of element 8, s = L/2
    f1 = math.pi / LENGTH * math.sqrt((tension + ei * (math.pi / LENGTH) ** 2) / rho_a) / (2 * math.pi)
    assert model.modal(1, about=static).frequencies[0] == pytest.approx(f1, rel=1e-3)


def test_the_natural_length_is_the_same_pretension() -> None:
    natural = wire(natural_length=LENGTH / (1 + PRESTRAIN))
    natural.add_strain_sensor("mid", "wire", 0.5)
    at_start = natural.simulate(1e-3, fm.SolverOptions(dt=1e-4)).sensors["mid_strain"][0]
    assert at_start == pytest.approx(PRESTRAIN, rel=1e-9)  # the core's strain of the stretch L/L₀
    with pytest.raises(fm.ModelError, match="not both"):
        wire(prestrain=1e-3, natural_length=0.9).assemble()
    with pytest.raises(fm.ModelError, match="above −1"):
        wire(prestrain=-1.5).assemble()
    strain = wire(prestrain=PRESTRAIN)
    strain.add_strain_sensor("mid", "wire", 0.5)
    result = strain.simulate(1e-3, fm.SolverOptions(dt=1e-4))
    # the strain sensor reports the elastic strain, pre-strain included
    assert result.sensors["mid_strain"][0] == pytest.approx(PRESTRAIN, rel=1e-9)
    np.testing.assert_allclose(result.sensors["mid_axial_force"][0], 210e9 * WIRE.area * PRESTRAIN, rtol=1e-6)
