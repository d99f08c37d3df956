"""Contact between beams' surfaces through the API and the model file: a sled of strip pulled along a strip
beneath it, pressed by its own weight, slides with Coulomb friction μN (SI units)."""

from __future__ import annotations

from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.io.model_file import load_model_file

STEEL = fm.Material(youngs_modulus=2.1e11, density=7850.0)
STRIP = fm.rectangular_section(0.01, 0.001)
RAIL = fm.rectangular_section(0.02, 0.01)
MU, SPEED, BODY_MASS = 0.3, 0.1, 0.01
SLED_Y = 0.0055 - 1e-6  # sunk 1 µm into the rail: statics start with the sled's only support in contact


def sled() -> fm.Model:
    """A 0.2 m strip 10 × 1 mm lying on a 1 m rail 20 × 10 mm clamped at both ends (which sags 0.12 mm under
    its weight), the strip's left end welded to a body that is driven along x, free in y and θ, from rest to
    0.1 m/s within about 30 ms: x = 0.3 + v(t − τ(1 − e^(−t/τ))), τ = 10 ms."""
    m = fm.Model(gravity=(0.0, -9.81))
    m.add_beam("track", [(0.0, 0.0), (1.0, 0.0)], 10, RAIL, STEEL)
    m.add_clamp("left", fm.BeamPoint("track", 0.0))
    m.add_clamp("right", fm.BeamPoint("track", 1.0))
    m.add_beam("sled", [(0.3, SLED_Y), (0.5, SLED_Y)], 4, STRIP, STEEL)
    m.add_rigid_body("puller", BODY_MASS, 1e-7, (0.3, SLED_Y))
    m.add_weld("hitch", fm.BeamPoint("sled", 0.0), fm.BodyPoint("puller"))
    m.add_prescribed_motion("pull", "puller", x=fm.Expression(f"0.3 + {SPEED}*(t - 0.01*(1 - exp(-t/0.01)))"))
    surface = fm.BeamSurface("track")
    m.add_contact("rub", "sled", surface, stiffness=1e6, damping=500.0, friction=fm.Friction(MU, 1e-3))
    m.add_contact_sensor("rub", "rub")
    return m


def test_a_sled_of_strip_slides_on_a_strip_with_coulomb_friction() -> None:
    """Once settled the contact carries the sled's and the body's weight N = (ρAL + m)g (vertical equilibrium:
    the driver holds x only) and the friction μN·w/√(w² + v_ε²) against the slip w = 0.1 m/s (ρ(w) = 0.99995),
    both within 0.5 % averaged over the last half of the run, started from the static equilibrium (the rail
    released straight would ring at 53 Hz with ±0.12 mm, 1.3 g, and throw the sled off). The statics carry the
    weight (to Newton's tolerance), centred where the weights are: the strip's at its middle, the body's at s = 0."""
    strip_mass = 7850.0 * 0.01 * 0.001 * 0.2
    weight = (strip_mass + BODY_MASS) * 9.81
    model = sled()
    static = model.solve_static()
    gap, normal, friction, centre = static.contacts["rub"]
    assert normal == pytest.approx(weight, rel=1e-6) and friction == 0.0 and gap < 0.0
    assert centre == pytest.approx(strip_mass * 0.1 / (strip_mass + BODY_MASS), rel=1e-3)
    result = model.simulate(0.2, fm.SolverOptions(dt=2e-4), initial=static)
    t = result.t
    late = t > 0.1
    normal = result.sensors["rub_normal_force"][late]
    friction = result.sensors["rub_friction_force"][late]
    assert np.mean(normal) == pytest.approx(weight, rel=5e-3)
    assert np.mean(friction) / np.mean(normal) == pytest.approx(MU, rel=5e-3)  # along e_z × n: −x
    assert result.warnings == []


def test_a_beam_surface_in_a_model_file_is_the_apis(tmp_path: Path) -> None:
    """``obstacle = { shape = "beam", beam = … }`` reads as ``BeamSurface``; an unknown beam is named."""
    text = """
gravity = [0, 0]

[material.steel]
youngs_modulus = "210 GPa"
density = 7850

[section.strip]
shape = "rectangular"
width = "10 mm"
height = "1 mm"

[beam.upper]
points = [[0, "1 mm"], [1, "1 mm"]]
elements = 4
material = "steel"
section = "strip"

[beam.lower]
points = [[0, 0], [1, 0]]
elements = 4
material = "steel"
section = "strip"

[contact.touch]
beam = "upper"
obstacle = { shape = "beam", beam = "lower", offset = "0.5 mm" }
stiffness = "1e8 N/m^2"

[solver]
t_end = 0.01
dt = 1e-3
"""
    path = tmp_path / "strips.toml"
    path.write_text(text)
    m = fm.Model(gravity=(0.0, 0.0))
    steel = fm.Material(youngs_modulus=2.1e11, density=7850.0, name="steel")
    m.add_beam("upper", [(0.0, 0.001), (1.0, 0.001)], 4, STRIP, steel)
    m.add_beam("lower", [(0.0, 0.0), (1.0, 0.0)], 4, STRIP, steel)
    m.add_contact("touch", "upper", fm.BeamSurface("lower", offset=0.5e-3), stiffness=1e8)
    from_file = load_model_file(path).build().to_spec()
    assert from_file["contacts"] == m.to_spec()["contacts"]
    with pytest.raises(fm.ModelFileError, match=r"obstacle.beam.*'nowhere'"):
        load_model_file(path, ['contact.touch.obstacle={ shape = "beam", beam = "nowhere" }']).build()
    with pytest.raises(fm.ModelError, match="BeamSurface"):
        m.add_contact("bad", "upper", "lower", stiffness=1e8)  # type: ignore[arg-type]
