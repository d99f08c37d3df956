"""The sliding joint against rigid-body mechanics: a bead on a beam spun at constant ω slides out as r₀ cosh ωt
with the Coriolis force 2mωṙ on it; a block on a stiff inclined rail slides with g(sin α − μ cos α) and its
friction force is μ times its normal force, or sticks when μ > tan α; the model file and bad input."""

from __future__ import annotations

import math
from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.io.model_file import load_model_file

STEEL = fm.Material(youngs_modulus=2.1e11, density=7850.0)


def spinning_arm(omega: float, r0: float, elements: int = 8) -> fm.Model:
    """A 1 m steel arm welded to a hub driven at ω, with a 0.5 kg bead at r₀ moving with it, no gravity."""
    m = fm.Model(gravity=(0.0, 0.0))
    m.add_rigid_body("hub", mass=1.0, inertia=0.1, position=(0.0, 0.0), velocity=(0.0, 0.0, omega))
    m.add_beam(
        "arm", [(0.0, 0.0), (1.0, 0.0)], elements, fm.rectangular_section(0.02, 0.02), STEEL, angular_velocity=omega
    )
    m.add_pin_to_ground("pivot", fm.BodyPoint("hub"))
    m.add_weld("root", fm.BodyPoint("hub"), fm.BeamPoint("arm", 0.0))
    m.add_motor("drive", "hub", omega=omega)
    m.add_rigid_body("bead", mass=0.5, inertia=1e-4, position=(r0, 0.0), velocity=(0.0, omega * r0, 0.0))
    m.add_sliding_joint("slide", fm.BodyPoint("bead"), "arm")
    m.add_sliding_sensor("slider", "slide")
    return m


def test_a_bead_on_a_spinning_arm_slides_out_as_cosh_and_feels_the_coriolis_force() -> None:
    """Frictionless bead, arm at constant ω: r̈ = ω²r, so r = r₀ cosh ωt, and the force normal to the arm is
    2mωṙ = 2mω²r₀ sinh ωt. The steel arm bends ~20 µm under that force, which lags the bead by 2.6e-5 of r (an
    arm 100 times stiffer: 2.2e-6; halving the step changes it by 6 %), hence the tolerance 5e-5. The bead crosses
    five of the eight elements."""
    omega, r0 = 2.0, 0.2
    result = spinning_arm(omega, r0).simulate(0.8, fm.SolverOptions(dt=1e-3))
    t, s = result.t, result.sensors["slider_arc_length"]
    exact = r0 * np.cosh(omega * t)
    assert exact[-1] > 0.5
    assert np.abs(s - exact).max() < 5e-5 * exact[-1]
    speed = r0 * omega * np.sinh(omega * t)
    assert np.abs(result.sensors["slider_velocity"] - speed).max() < 2e-4 * speed[-1]
    coriolis = 2 * 0.5 * omega**2 * r0 * np.sinh(omega * t)
    late = t > 0.4
    assert np.abs(result.sensors["slider_normal_force"] - coriolis)[late].max() < 0.01 * coriolis[-1]
    assert np.abs(result.sensors["slider_tangential_force"]).max() < 1e-5 * coriolis[-1]  # the Newton tolerance
    assert result.stats["rejected_steps"] == 0


def inclined_rail(mu: float, *, alpha: float = math.radians(30.0)) -> fm.Model:
    """A 2 kg block on a stiff, light, damped 2 m rail clamped at both ends at α below the horizontal, from
    s = 0.1 m."""
    m = fm.Model()
    d = (math.cos(alpha), -math.sin(alpha))
    light = fm.Material(youngs_modulus=2.1e11, density=100.0)
    m.add_beam(
        "rail", [(0.0, 0.0), (2 * d[0], 2 * d[1])], 6, fm.rectangular_section(0.05, 0.05), light, damping_beta=1e-4
    )
    m.add_clamp("top", fm.BeamPoint("rail", 0.0))
    m.add_clamp("bottom", fm.BeamPoint("rail", 2.0))
    m.add_rigid_body("block", mass=2.0, inertia=1e-3, position=(0.1 * d[0], 0.1 * d[1]))
    m.add_sliding_joint("slide", fm.BodyPoint("block"), "rail", friction=fm.Friction(mu, 1e-4))
    m.add_sliding_sensor("slider", "slide")
    return m


@pytest.mark.parametrize("mu", [0.0, 0.2, 0.4])
def test_a_block_slides_down_an_incline_with_coulomb_friction(mu: float) -> None:
    """s = s₀ + ½ g(sin α − μ cos α) t² within 0.2 % of the distance slid (the rail's vibration under the block
    modulates the normal force by a few per cent around mg cos α; the friction follows it), and once it slides
    (ṡ ≫ v_ε) the friction force is μ times the normal force, against the motion, at every output."""
    alpha = math.radians(30.0)
    result = inclined_rail(mu).simulate(0.5, fm.SolverOptions(dt=1e-3))
    t, s = result.t, result.sensors["slider_arc_length"]
    slid = 0.5 * 9.81 * (math.sin(alpha) - mu * math.cos(alpha)) * t**2
    assert np.abs(s - 0.1 - slid).max() < 2e-3 * slid[-1]
    normal, friction = result.sensors["slider_normal_force"], result.sensors["slider_tangential_force"]
    assert np.mean(normal[t > 0.1]) == pytest.approx(2.0 * 9.81 * math.cos(alpha), rel=0.02)
    sliding = result.sensors["slider_velocity"] > 0.1
    assert sliding[-1]
    assert np.abs(friction[sliding] + mu * np.abs(normal[sliding])).max() < 1e-5 * normal.max() + 1e-9


def test_a_block_sticks_when_friction_exceeds_the_slope() -> None:
    """μ = 0.7 > tan 30°: the block holds (friction = mg sin α); regularized, it creeps at the speed w where
    w/√(w² + v_ε²) = tan α/μ = 0.825, w = 1.46 v_ε, so it moves 1.46 v_ε·t = 73 µm in 0.5 s."""
    result = inclined_rail(0.7).simulate(0.5, fm.SolverOptions(dt=1e-3))
    ratio = math.tan(math.radians(30.0)) / 0.7
    creep = 1e-4 * ratio / math.sqrt(1 - ratio**2)
    assert result.sensors["slider_arc_length"][-1] - 0.1 == pytest.approx(creep * 0.5, rel=0.05)
    late = result.t > 0.2
    hold = -2.0 * 9.81 * math.sin(math.radians(30.0))
    assert np.mean(result.sensors["slider_tangential_force"][late]) == pytest.approx(hold, rel=0.02)


def test_a_prescribed_arc_length_moves_the_point_and_reports_the_driving_force() -> None:
    """A block driven along a horizontal, frictionless rail at s(t) = 0.1 + 0.5t²: the force along the rail is
    m s̈ = 1 N for 1 kg, the normal force its weight."""
    m = fm.Model()
    m.add_beam("rail", [(0.0, 0.0), (2.0, 0.0)], 4, fm.rectangular_section(0.05, 0.05), STEEL, damping_beta=1e-4)
    m.add_clamp("left", fm.BeamPoint("rail", 0.0))
    m.add_clamp("right", fm.BeamPoint("rail", 2.0))
    m.add_rigid_body("cart", mass=1.0, inertia=1e-3, position=(0.1, 0.0))
    m.add_sliding_joint("drive", fm.BodyPoint("cart"), "rail", position=fm.Expression("0.1 + 0.5*t^2"))
    m.add_sliding_sensor("slider", "drive")
    result = m.simulate(1.0, fm.SolverOptions(dt=1e-3))
    assert np.abs(result.sensors["slider_arc_length"] - (0.1 + 0.5 * result.t**2)).max() < 1e-12
    late = result.t > 0.2
    assert np.mean(result.sensors["slider_tangential_force"][late]) == pytest.approx(1.0, rel=0.01)
    assert np.mean(result.sensors["slider_normal_force"][late]) == pytest.approx(9.81, rel=0.01)


def test_the_sliding_joint_from_a_model_file(tmp_path: Path) -> None:
    """The same bead as a model file gives the same motion."""
    text = """
title = "bead"
gravity = [0, 0]

[material.steel]
youngs_modulus = 2.1e11
density = 7850

[section.bar]
shape = "rectangular"
width = 0.02
height = 0.02

[beam.arm]
points = [[0, 0], [1, 0]]
elements = 8
material = "steel"
section = "bar"
angular_velocity = 2.0

[rigid_body.hub]
mass = 1.0
inertia = 0.1
position = [0, 0]
velocity = [0, 0, 2.0]

[rigid_body.bead]
mass = 0.5
inertia = 1e-4
position = [0.2, 0]
velocity = [0, 0.4, 0]

[joint.pivot]
type = "pin_to_ground"
at = { body = "hub" }

[joint.root]
type = "weld"
a = { body = "hub" }
b = { beam = "arm", arc_length = 0 }

[joint.drive]
type = "motor"
body = "hub"
omega = 2.0

[joint.slide]
type = "sliding"
at = { body = "bead" }
beam = "arm"
friction = { coefficient = 0.0 }

[sensor.slider]
type = "sliding"
joint = "slide"

[solver]
t_end = 0.4
dt = 1e-3
"""
    path = tmp_path / "bead.toml"
    path.write_text(text)
    loaded = load_model_file(path)
    result = loaded.simulate(record_state=False)
    api = spinning_arm(2.0, 0.2).simulate(0.4, fm.SolverOptions(dt=1e-3))
    assert np.abs(result.sensors["slider_arc_length"] - api.sensors["slider_arc_length"]).max() < 1e-9


def test_bad_sliding_joints_get_clear_errors() -> None:
    m = spinning_arm(2.0, 0.2)
    m.add_rigid_body("off", mass=1.0, inertia=1e-3, position=(0.5, 0.1))
    with pytest.raises(fm.ModelError, match=r"lifted.*1\.000e-1 m from beam 'arm'.*must start on the beam"):
        m.add_sliding_joint("lifted", fm.BodyPoint("off"), "arm")
    with pytest.raises(fm.ModelError, match="ground or of a rigid body on a beam, not a beam point"):
        m.add_sliding_joint("beam_point", fm.BeamPoint("arm", 0.5), "arm")
    with pytest.raises(fm.ModelError, match=r"'bad', parameter 'friction.coefficient': -0\.1 is not allowed"):
        m.add_sliding_joint("bad", fm.BodyPoint("bead"), "arm", friction=-0.1)
    with pytest.raises(fm.ModelError, match="no sliding joint named 'pivot'"):
        m.add_sliding_sensor("wrong", "pivot")


def test_a_sliding_joint_without_numerical_damping_is_warned_about() -> None:
    """At ρ∞ = 1 a sliding joint's forces grow from round-off as its point crosses elements (a 785 kg cart driven
    across a 16-element girder fails as unstable at every step size); the run says so from the start."""
    with pytest.warns(fm.QualityWarning, match=r"rho_inf = 1 leaves sliding joint 'slide' almost without"):
        spinning_arm(2.0, 0.2).simulate(0.01, fm.SolverOptions(dt=1e-3, rho_inf=1.0))


def test_a_point_driven_across_a_corner_of_a_polyline_rail() -> None:
    """A 1 kg cart driven at 0.5 m/s along a clamped rail with a 10° corner at s = 1 m: on either side it presses
    with its weight's normal part, mg and then mg cos 10°, and past the corner the drive holds mg sin 10° along the
    rail; the point stays on the centre line through the corner (where its velocity turns by 10°, an impulse). That
    impulse is a plastic impact of the cart on the rail: the energy balance falls by at most ½m(v sin 10°)², the
    kinetic energy of the cart's velocity across the new segment (all of it on a rigid rail, less where the rail's
    own mass takes part: 0.69 of it here). It was reported as a growth while the rail's damping was counted by the
    trapezoidal rule on its power. The rail rings, and the cart's normal force with it: a spike warning."""
    alpha = math.radians(10.0)
    m = fm.Model()
    points = [(0.0, 0.0), (1.0, 0.0), (1.0 + math.cos(alpha), math.sin(alpha))]
    m.add_beam("rail", points, 8, fm.rectangular_section(0.05, 0.05), STEEL, damping_beta=1e-4)
    m.add_clamp("start", fm.BeamPoint("rail", 0.0))
    m.add_clamp("end", fm.BeamPoint("rail", 2.0))
    m.add_rigid_body("cart", mass=1.0, inertia=1e-3, position=(0.5, 0.0), velocity=(0.5, 0.0, 0.0))
    m.add_sliding_joint("drive", fm.BodyPoint("cart"), "rail", position=fm.Linear(0.5, offset=0.5))
    m.add_sliding_sensor("slider", "drive")
    with pytest.warns(fm.QualityWarning, match="normal force spikes") as caught:  # the corner's impulse rings the rail
        result = m.simulate(2.0, fm.SolverOptions(dt=1e-3))
    assert len(caught) == 1
    e = result.energies
    balance = e.kinetic + e.strain + e.gravity + e.spring - e.external_work + e.dissipated
    lost = balance[0] - balance[-1]
    assert 0.5 < lost / (0.5 * 1.0 * (0.5 * math.sin(alpha)) ** 2) < 1.0
    t, normal = result.t, result.sensors["slider_normal_force"]
    before, after = (t > 0.2) & (t < 0.9), t > 1.2
    assert np.mean(normal[before]) == pytest.approx(9.81, rel=1e-3)
    assert np.mean(normal[after]) == pytest.approx(9.81 * math.cos(alpha), rel=2e-3)
    assert np.mean(result.sensors["slider_tangential_force"][after]) == pytest.approx(9.81 * math.sin(alpha), rel=5e-3)
    assert result.stats["largest_constraint_violation"] < 1e-10
