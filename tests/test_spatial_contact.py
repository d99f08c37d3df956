"""Contact of spatial cables with cylinders and planes on the ground and on bodies: a planar contact lifted into space
gives the planar run, a cable dragged over a floor in a turned direction slides against Coulomb friction, a rope
pulled round a turned drum, or held on a drum a motor turns, takes the capstan's tension ratio e^{μθ}, and the errors
of what a spatial contact cannot hold."""

from __future__ import annotations

import math

import flexmbd as fm
import numpy as np
import pytest
from conftest import TIGHT_NEWTON
from scipy.spatial.transform import Rotation

STEEL = fm.Material(youngs_modulus=2.1e11, density=7850.0, name="steel")
SECTION = fm.circular_section(0.002)
RADIUS = 0.001


def falling_wire(dimension: int) -> fm.Model:
    """1 m of 2 mm steel wire pinned at x = 0, falling under gravity onto a drum (R = 5 cm) 2 mm below it at
    x = 0.5 m, on which it comes to rest swinging: in a spatial model the unbounded cylinder about z."""
    model = fm.Model(dimension=dimension)
    model.add_beam("wire", [(0.0,) * dimension, (1.0,) + (0.0,) * (dimension - 1)], 8, SECTION, STEEL)
    model.add_pin_to_ground("pivot", fm.BeamPoint("wire", 0.0))
    drum = fm.Circle(fm.Ground((0.5, -0.053, 0.0)[:dimension]), 0.05)
    model.add_contact("drum", "wire", drum, stiffness=2e5, damping=5.0)
    model.add_contact_sensor("on_drum", "drum")
    model.add_sensor("tip", "position", fm.BeamPoint("wire", 1.0))
    return model


def test_a_planar_contact_in_space_is_the_planar_contact():
    # Newton converged to round-off: the two runs solve the same equations, each iterating its own way
    options = fm.SolverOptions(dt=1e-3, output_interval=0.01, newton=TIGHT_NEWTON)
    planar = falling_wire(2).simulate(0.4, options)
    spatial = falling_wire(3).simulate(0.4, options)
    force = planar.sensors["on_drum_normal_force"]
    assert force.max() > 0.05  # the wire struck the drum and rests on it
    # frictionless, the planar normal force acts at the centre line too: the same equations
    for column in ("tip_x", "tip_y", "on_drum_normal_force", "on_drum_gap", "on_drum_arc_length"):
        scale = max(np.max(np.abs(planar.sensors[column])), 1e-3)
        assert np.max(np.abs(spatial.sensors[column] - planar.sensors[column])) < 1e-8 * scale, column
    assert np.max(np.abs(spatial.sensors["tip_z"])) == 0.0


def dragged_cable(angle: float, mu: float, pull: float) -> fm.Model:
    """0.5 m of the wire lying on a floor (the plane y = 0, normal +y), along the direction at ``angle`` from x
    towards −z, pulled at its front end along it by ``pull`` [N], with friction μ."""
    model = fm.Model(dimension=3)
    direction = np.array([math.cos(angle), 0.0, -math.sin(angle)])
    start = (0.0, RADIUS, 0.0)
    end = tuple(np.array(start) + 0.5 * direction)
    model.add_beam("cable", [start, end], 10, SECTION, STEEL)
    floor = fm.Line(fm.Ground((0.0, 0.0, 0.0)))
    model.add_contact("floor", "cable", floor, stiffness=1e6, damping=20.0, friction=mu)
    model.add_contact_sensor("on_floor", "floor")
    model.add_force("pull", fm.BeamPoint("cable", 0.5), tuple(pull * direction))
    model.add_sensor("front", "position", fm.BeamPoint("cable", 0.5))
    return model


def test_a_cable_dragged_over_a_floor_in_a_turned_direction_slides_against_coulomb_friction():
    angle, mu = 0.7, 0.3
    mass = 7850.0 * math.pi * RADIUS**2 * 0.5
    weight = mass * 9.81
    pull = 2.0 * mu * weight
    result = dragged_cable(angle, mu, pull).simulate(0.5, fm.SolverOptions(dt=1e-3, output_interval=0.05))
    s = result.sensors
    settled = result.t >= 0.2  # after its first bounces on the penalty
    # it lies on the floor: the floor carries its weight, the friction is μ times it
    assert np.allclose(s["on_floor_normal_force"][settled], weight, rtol=2e-3)
    assert np.allclose(s["on_floor_friction_force"][settled], mu * weight, rtol=2e-3)
    # it slides along the pull, out of the x–y plane, at a = F/m − μg from rest
    travelled = np.column_stack([s[f"front_{c}"] for c in "xyz"]) - [s["front_x"][0], s["front_y"][0], s["front_z"][0]]
    direction = np.array([math.cos(angle), 0.0, -math.sin(angle)])
    along = travelled @ direction
    a = pull / mass - mu * 9.81
    assert np.allclose(along[-1], 0.5 * a * result.t[-1] ** 2, rtol=5e-3)
    assert np.max(np.linalg.norm(travelled - np.outer(along, direction), axis=1)) < 1e-3 * along[-1]


def wrapped_rope(turn: Rotation) -> tuple[fm.Model, list[tuple[float, float, float]], np.ndarray]:
    """A rope (E = 10 GPa, 2 mm, bending stiffness a hundredth of a round section's: EI/(TR²) = 2e-4) wrapped half
    round a drum (R = 0.1 m) whose axis is turned in space by ``turn``, with straight tails of 0.2 m, held back by
    50 N at its start: the model, the rope's points and the direction of its tails."""
    radius, h, tail = DRUM, 0.001, 0.2
    rho = radius + h
    half = np.linspace(-math.pi / 2, math.pi / 2, 25)[1:-1]
    plane = [(-tail + tail * k / 4, -rho) for k in range(5)]
    plane += [(rho * math.cos(a), rho * math.sin(a)) for a in half] + [(-tail * k / 4, rho) for k in range(5)]
    points = [tuple(turn.apply([u, v, 0.0])) for u, v in plane]
    model = fm.Model(dimension=3, gravity=(0.0, 0.0, 0.0))
    rope = fm.Material(youngs_modulus=1e10, density=1000.0, name="rope")
    section = fm.Section(math.pi * h**2, math.pi * h**4 / 400, h, -h)
    model.add_beam("rope", [fm.smooth(points)], 48, section, rope, reference_shape="straight")
    back = turn.apply([-1.0, 0.0, 0.0])
    ramp = fm.Ramp(start_time=0.0, end_time=0.03, start_value=0.0, end_value=1.0)
    model.add_force("held", fm.BeamPoint("rope", 0.0), tuple(HELD * back), function=ramp)
    return model, points, back


DRUM, HELD, MU = 0.1, 50.0, 0.2
# the start, while the held end's pull builds up against the rope sticking to the drum, halves a tenth of its steps
# (the friction's stiff regularized stick, whose turn with the normal the matrix leaves out)
STICKING = "rejected steps"


def capstan_tensions(result: fm.SimulationResult, length: float) -> np.ndarray:
    """The rope's axial force near both ends [N] once it slides, from equilibrium."""
    sliding = result.t >= 0.1
    return result.section_forces("rope", np.array([0.05, length - 0.05])).axial_force[sliding]


def test_a_rope_pulled_round_a_turned_drum_takes_the_capstan_ratio_of_its_tensions():
    # held back by 50 N at one end and pulled round at 5 cm/s by the other
    turn = Rotation.from_rotvec([0.4, -0.9, 0.3])
    model, points, back = wrapped_rope(turn)
    drum = fm.Circle(fm.Ground(turn.apply([0.0, 0.0, 0.0]), angle=tuple(turn.as_rotvec())), DRUM)
    model.add_contact("drum", "rope", drum, stiffness=1e7, damping=100.0, friction=MU)
    model.add_contact_sensor("on_drum", "drum")
    for k, c in enumerate("xyz"):
        pulled = f"{points[-1][k]} + {back[k]}*0.05*max(t - 0.05, 0)"
        model.add_prescribed_node(f"pull_{c}", "rope", 48, c, fm.Expression(pulled))
    with pytest.warns(fm.QualityWarning, match=STICKING):
        result = model.simulate(0.22, fm.SolverOptions(dt=2e-4, output_interval=0.01, rho_inf=0.8))
    tension = capstan_tensions(result, model.beams["rope"].length)
    ratio = math.exp(MU * math.pi)  # Euler–Eytelwein
    assert np.allclose(tension[:, 0], HELD, rtol=1e-3)
    assert np.allclose(tension[:, 1] / tension[:, 0], ratio, rtol=5e-3)
    # the drum takes ∫T dθ = T₁(e^{μπ} − 1)/μ
    load = result.sensors["on_drum_normal_force"][result.t >= 0.1]
    assert np.allclose(load, HELD * (ratio - 1.0) / MU, rtol=5e-3)


def test_a_drum_turned_by_a_motor_under_a_held_rope_drags_it_to_the_capstan_ratio():
    # the same rope pinned at its far end, the drum a body on a driven revolute joint turning at 0.5 rad/s after
    # 0.05 s: its surface slides under the rope towards the held end, the pinned side slackens to e^{−μπ} of it, and
    # the motor's torque is the friction's moment (T₁ − T₂)(R + h)
    turn = Rotation.from_rotvec([-0.7, 0.2, 0.5])
    model, _, _ = wrapped_rope(turn)
    centre = tuple(turn.apply([0.0, 0.0, 0.0]))
    model.add_rigid_body("drum", 0.5, (1e-3, 1e-3, 2e-3), centre, angle=tuple(turn.as_rotvec()))
    frame = fm.Ground(centre, angle=tuple(turn.as_rotvec()))
    spin = "-0.5*(max(t - 0.05, 0) - 0.01*(1 - exp(-max(t - 0.05, 0)/0.01)))"  # b turns from a: the drum by −f
    model.add_revolute("motor", fm.BodyPoint("drum"), frame, angle=fm.Expression(spin))
    model.add_pin_to_ground("end", fm.BeamPoint("rope", model.beams["rope"].length))
    model.add_contact("drum", "rope", fm.Circle(fm.BodyPoint("drum"), DRUM), stiffness=1e7, damping=100.0, friction=MU)
    with pytest.warns(fm.QualityWarning, match=STICKING):
        result = model.simulate(0.22, fm.SolverOptions(dt=2e-4, output_interval=0.01, rho_inf=0.8))
    tension = capstan_tensions(result, model.beams["rope"].length)
    assert np.allclose(tension[:, 0], HELD, rtol=1e-3)
    assert np.allclose(tension[:, 1] / tension[:, 0], math.exp(-MU * math.pi), rtol=5e-3)
    axis = turn.apply([0.0, 0.0, 1.0])
    torque = result.reactions["motor"][result.t >= 0.1, 3:] @ axis
    assert np.allclose(torque, (tension[:, 0] - tension[:, 1]) * (DRUM + 0.001), rtol=5e-3)


def test_a_spatial_contact_refuses_a_beam_surface_and_a_planar_circle_a_length():
    model = fm.Model(dimension=3)
    model.add_beam("cable", [(0, 0, 0), (1, 0, 0)], 4, SECTION, STEEL)
    with pytest.raises(fm.ModelError, match="spatial model") as e:
        model.add_contact("fold", "cable", fm.BeamSurface("cable"), stiffness=1e5)
    assert (e.value.item, e.value.parameter) == ("fold", "obstacle.shape")
    planar = fm.Model()
    planar.add_beam("cable", [(0, 0), (1, 0)], 4, SECTION, STEEL)
    with pytest.raises(fm.ModelError, match="length") as e:
        planar.add_contact("drum", "cable", fm.Circle(fm.Ground((0.5, -0.1)), 0.02, length=0.1), stiffness=1e5)
    assert e.value.parameter == "obstacle.length"


def test_a_static_solve_of_a_spatial_model_with_a_contact_returns_its_resultants():
    # 0.5 m of the wire pinned at both ends just inside a floor (its surface 1 µm below it), under its weight: the
    # floor's force and the pins' balance the weight
    model = fm.Model(dimension=3)
    model.add_beam("wire", [(0.0, RADIUS - 1e-6, 0.0), (0.5, RADIUS - 1e-6, 0.0)], 10, SECTION, STEEL)
    model.add_contact("floor", "wire", fm.Line(fm.Ground((0.0, 0.0, 0.0))), stiffness=1e6)
    model.add_pin_to_ground("back", fm.BeamPoint("wire", 0.0))
    model.add_pin_to_ground("front", fm.BeamPoint("wire", 0.5))
    rest = model.solve_static()
    weight = 7850.0 * math.pi * RADIUS**2 * 0.5 * 9.81
    assert rest.contacts["floor"].shape == (4,)
    pins = rest.reactions["back"][1] + rest.reactions["front"][1]
    assert rest.contacts["floor"][1] + pins == pytest.approx(weight, rel=1e-6)
