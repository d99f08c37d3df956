"""Masses lumped on a beam's centre line (``add_beam(point_masses=[(s, m), …])``) against closed-form mechanics:
the first bending frequency of a cantilever carrying a tip mass (the Euler–Bernoulli frequency equation), the
deflection of a simply supported beam under a mass at mid-span, and the jump of the shear force by the mass's
weight where it sits (section forces from equilibrium)."""

from __future__ import annotations

import math

import flexmbd as fm
import pytest
from scipy.optimize import brentq

STEEL = fm.Material(youngs_modulus=2.1e11, density=7850.0)
SECTION = fm.rectangular_section(0.02, 0.005)
LENGTH = 0.5  # m
EI = STEEL.youngs_modulus * SECTION.second_moment
RHO_A = STEEL.density * SECTION.area


def test_a_tip_mass_lowers_the_cantilevers_frequency_as_the_frequency_equation_says() -> None:
    """Cantilever with a tip mass m = 2ρAL: 1 + cos βL cosh βL + (m/ρAL) βL (cos βL sinh βL − sin βL cosh βL) = 0,
    ω = β² √(EI/ρA). 16 elements give the first root to 1e-6; the mass enters the mass matrix as m SᵀS."""
    ratio = 2.0
    m = fm.Model(gravity=(0.0, 0.0))
    m.add_beam("c", [(0, 0), (LENGTH, 0)], 16, SECTION, STEEL, point_masses=[(LENGTH, ratio * RHO_A * LENGTH)])
    m.add_clamp("root", fm.BeamPoint("c", 0.0))
    f1 = m.modal(1).frequencies[0]

    def equation(bl: float) -> float:
        c, ch, sn, sh = math.cos(bl), math.cosh(bl), math.sin(bl), math.sinh(bl)
        return 1 + c * ch + ratio * bl * (c * sh - sn * ch)

    bl = brentq(equation, 0.1, 1.875)
    exact = (bl / LENGTH) ** 2 * math.sqrt(EI / RHO_A) / (2 * math.pi)
    assert f1 == pytest.approx(exact, rel=1e-6)


def test_a_mass_at_mid_span_deflects_and_loads_the_beam_by_its_weight() -> None:
    """A pinned–pinned beam, its own weight taken out by superposition (the same beam without the mass), with a
    mass at a point inside an element (s = 0.32 L, ξ = 0.4 of the seventh of 20 elements): the deflection under it
    is the point load's P a² b²/(3EIL); the section force jumps by mg across it, the moment is continuous."""
    mass, a = 3.0, 0.32 * LENGTH
    g = 9.81

    def model(with_mass: bool) -> fm.Model:
        m = fm.Model()
        masses = [(a, mass)] if with_mass else []
        m.add_beam("b", [(0, 0), (LENGTH, 0)], 20, SECTION, STEEL, point_masses=masses)
        m.add_pin_to_ground("left", fm.BeamPoint("b", 0.0))
        m.add_prescribed_node("right", "b", 20, "y", fm.Constant(0.0))  # a roller
        m.add_sensor("under", "position", fm.BeamPoint("b", a))
        return m

    loaded, bare = model(True).solve_static(), model(False).solve_static()
    b = LENGTH - a
    by_mass = mass * g * a**2 * b**2 / (3 * EI * LENGTH)
    assert bare.sensors["under_y"] - loaded.sensors["under_y"] == pytest.approx(by_mass, rel=1e-4)
    before = loaded.section_forces("b", a - 1e-9)
    after = loaded.section_forces("b", a + 1e-9)
    jump = math.hypot(
        after.shear_force[0, 0] - before.shear_force[0, 0], after.axial_force[0, 0] - before.axial_force[0, 0]
    )
    assert jump == pytest.approx(mass * g, rel=1e-9)
    assert after.bending_moment[0, 0] == pytest.approx(before.bending_moment[0, 0], abs=1e-6)
    reaction = mass * g * b / LENGTH + RHO_A * g * LENGTH / 2
    assert loaded.section_forces("b", 1e-9).shear_force[0, 0] == pytest.approx(-reaction, rel=1e-4)


def test_a_model_file_lumps_masses_as_the_api_does(tmp_path) -> None:
    """``point_masses = [{ arc_length, mass }]`` in a ``[beam.NAME]`` table, with units, is the API's
    ``point_masses=[(s, m)]``; a mass ≤ 0 or a point off the beam is named by its field."""
    from flexmbd.io.model_file import ModelFileError, load_model_file

    text = """
[material.steel]
youngs_modulus = "210 GPa"
density = "7850 kg/m^3"
[section.s]
shape = "rectangular"
width = "20 mm"
height = "5 mm"
[beam.c]
points = [[0, 0], ["0.5 m", 0]]
elements = 4
section = "s"
material = "steel"
point_masses = [{ arc_length = "0.5 m", mass = "300 g" }]
[solver]
t_end = "0.01 s"
dt = "1 ms"
"""
    path = tmp_path / "m.toml"
    path.write_text(text)
    assert load_model_file(path).build().to_spec()["beams"][0]["point_masses"] == [{"arc_length": 0.5, "mass": 0.3}]
    wrongs = (('mass = "-1 g"', "point_masses.0.mass"), ('arc_length = "0.7 m"', "point_masses.0.arc_length"))
    for wrong, field in wrongs:
        key = wrong.split(" = ")[0]
        right = 'mass = "300 g"' if key == "mass" else 'arc_length = "0.5 m"'
        path.write_text(text.replace(right, wrong))
        with pytest.raises(ModelFileError, match=f"line 14, field 'beam.c.{field}'"):
            load_model_file(path).build()
