"""Built-in example models.

``seed_model`` is the numerical example of Seo, Jung & Park (KSPE 2004, Table 1): a very flexible steel wire of
diameter 1 mm clamped at one end, with a rigid body welded to its free end, released straight and horizontal under
gravity, no damping. Assumptions where the paper is silent (each a parameter): length L = 0.4 m and E = 2.07e11 Pa
(so that ρ = 7957.7 kg/m³ gives the stated beam mass 0.0025 kg), the tip body's centre of mass at the beam tip.
"""

from __future__ import annotations

from flexmbd.model.markers import BeamPoint, BodyPoint
from flexmbd.model.model import Model
from flexmbd.model.sections import Material, Section

#: the title of the paper's example (examples/seed/seed.toml); a report of a run so titled refers its figures to the
#: paper's
SEED_TITLE = "Seo, Jung & Park (2004): flexible wire with a tip body under gravity"
SEED_AREA = 785.4e-9
SEED_SECOND_MOMENT = 4.909e-14


def seed_model(
    elements: int = 8,
    *,
    length: float = 0.4,
    youngs_modulus: float = 2.07e11,
    beam_mass: float = 0.0025,
    diameter: float = 1.0e-3,
    tip_mass: float = 0.02,
    tip_inertia: float = 1.58e-6,
    gravity: float = 9.81,
    axial_points: int = 3,
) -> Model:
    """The paper's cantilever with tip body. Sensors: ``tip`` (position of the beam's free end: columns tip_x,
    tip_y) and ``e1_mid`` (strain, curvature, axial force and moment at the middle of the first element).
    ``axial_points``: Gauss points of the axial term (5 reproduces Exudyn's ANCFCable2D rule)."""
    model = Model(gravity=(0.0, -gravity))
    section = Section(SEED_AREA, SEED_SECOND_MOMENT, diameter / 2.0, -diameter / 2.0)
    steel = Material(youngs_modulus=youngs_modulus, density=beam_mass / (SEED_AREA * length), name="steel")
    model.add_beam("FB", [(0.0, 0.0), (length, 0.0)], elements, section, steel, axial_points=axial_points)
    model.add_rigid_body("RB", mass=tip_mass, inertia=tip_inertia, position=(length, 0.0))
    model.add_clamp("clamp", BeamPoint("FB", 0.0))
    model.add_weld("weld", BeamPoint("FB", length), BodyPoint("RB"))
    model.add_sensor("tip", "position", BeamPoint("FB", length))
    model.add_strain_sensor("e1_mid", "FB", 0.5 * length / elements)
    return model
