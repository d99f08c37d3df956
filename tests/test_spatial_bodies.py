"""Rigid bodies in spatial models: a heavy symmetric top declared in a model file (quantities with units, the
six-component velocity) and through the API moves as the analytic steady precession, and what a body may not be is
refused at its field."""

from __future__ import annotations

import math

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.io.model_file import load_model_file

# the top: inertia (A, A, C) about its fixed point, its centre of mass L up its axis, tilted THETA, spin W3 along
# its axis; steady precession at Ω with mgL = Ω(C·W3 − AΩ cos θ) (Goldstein §5.7)
A, C, MASS, L, THETA, W3, G = 2.5e-3, 4e-3, 0.5, 0.05, 0.6, 80.0, 9.81
AC, CW = A * math.cos(THETA), C * W3
OMEGA = (CW - math.sqrt(CW * CW - 4 * AC * MASS * G * L)) / (2 * AC)
AXIS = np.array([0.0, -math.sin(THETA), math.cos(THETA)])
SPIN = np.array([0.0, 0.0, OMEGA]) + AXIS * (W3 - OMEGA * math.cos(THETA))
CENTRE_VELOCITY = np.cross(SPIN, AXIS * L)
TRANSVERSE = A - MASS * L * L


def analytic_centre(t: np.ndarray) -> np.ndarray:
    """The centre of mass of the precessing top at the times t (n, 3) [m]."""
    c, s = np.cos(OMEGA * t), np.sin(OMEGA * t)
    return L * np.column_stack([-s * AXIS[1], c * AXIS[1], np.full_like(t, AXIS[2])])


TOP_FILE = f"""
dimension = 3
gravity = [0, 0, "-9.81 m/s²"]
[rigid_body.top]
mass = "500 g"
inertia = [{TRANSVERSE}, {TRANSVERSE}, "4e-3 kg·m²"]
position = [0, "{AXIS[1] * L * 1000} mm", "{AXIS[2] * L * 1000} mm"]
angle = ["{THETA} rad", 0, 0]
velocity = [{CENTRE_VELOCITY[0]}, {CENTRE_VELOCITY[1]}, {CENTRE_VELOCITY[2]}, "{SPIN[0]} rad/s", {SPIN[1]}, {SPIN[2]}]
[joint.tip]
type = "pin_to_ground"
at = {{ body = "top", local = [0, 0, "-50 mm"] }}
[sensor.centre]
type = "position"
at = {{ body = "top" }}
[sensor.tip]
type = "reaction"
joint = "tip"
[solver]
t_end = 0.2
"""


def top_by_api() -> fm.Model:
    model = fm.Model(gravity=(0.0, 0.0, -G), dimension=3)
    model.add_rigid_body(
        "top",
        MASS,
        (TRANSVERSE, TRANSVERSE, C),
        tuple(AXIS * L),
        angle=(THETA, 0.0, 0.0),
        velocity=(*CENTRE_VELOCITY, *SPIN),
    )
    model.add_pin_to_ground("tip", fm.BodyPoint("top", (0.0, 0.0, -L)))
    model.add_sensor("centre", "position", fm.BodyPoint("top"))
    model.add_reaction_sensor("tip", "tip")
    return model


def test_a_heavy_top_from_a_model_file_precesses_as_the_analytic_top(tmp_path):
    path = tmp_path / "top.toml"
    path.write_text(TOP_FILE, encoding="utf-8")
    options = fm.SolverOptions(dt=2.5e-4, output_interval=0.01)
    from_file = load_model_file(path).build().simulate(0.2, options)
    by_api = top_by_api().simulate(0.2, options)
    centre = np.column_stack([from_file.sensors[f"centre_{c}"] for c in "xyz"])
    # one model in two spellings: the same run
    assert np.array_equal(centre, np.column_stack([by_api.sensors[f"centre_{c}"] for c in "xyz"]))
    # the step's error (second order, 1e-7 m at this step) of a precession that moved the centre 4.3 mm
    assert np.max(np.abs(centre - analytic_centre(from_file.t))) < 3e-7
    # the pin carries the weight and turns the centre of mass round its circle: F = m(a − g), a = −Ω²r⊥, once the
    # multipliers' start-up oscillation of index-3 generalized-α (6.5e-3 N at 0.01 s, gone by 0.03 s) has passed;
    # then the step's error, 1.5e-5 N (2e-4 N at four times the step: second order)
    later = from_file.t >= 0.05
    force = np.column_stack([from_file.sensors[f"tip_f{c}"] for c in "xyz"])[later]
    expected = MASS * np.column_stack([-(OMEGA**2) * centre[later, :2], np.full(later.sum(), G)])
    assert np.max(np.abs(force - expected)) < 1e-5 * MASS * G
    assert from_file.body("top").shape == (len(from_file.t), 7)


def test_a_planar_model_refuses_the_spatial_forms_of_a_body():
    model = fm.Model()
    cases = [
        (dict(inertia=(1.0, 1.0, 1.0)), "inertia", "J about z"),
        (dict(angle=(0.0, 0.0, 1.0)), "angle", "rotation vector"),
        (dict(velocity=(0.0,) * 6), "velocity", "[vx, vy, ω]"),
        (dict(position=(0.0, 0.0, 0.0)), "position", "three components"),
    ]
    for i, (given, parameter, words) in enumerate(cases):
        args = dict(inertia=0.01, position=(0.0, 0.0)) | given
        with pytest.raises(fm.ModelError, match=words) as e:
            model.add_rigid_body(f"b{i}", 1.0, **args)
        assert (e.value.item, e.value.parameter) == (f"b{i}", parameter)


def test_a_spatial_body_needs_an_inertia_about_every_axis():
    model = fm.Model(dimension=3)
    with pytest.raises(fm.ModelError, match="one number is J about z") as e:
        model.add_rigid_body("disc", 1.0, 0.01, (0.0, 0.0, 0.0))
    assert (e.value.item, e.value.parameter) == ("disc", "inertia")
    with pytest.raises(fm.ModelError, match="positive definite") as e:
        model.add_rigid_body("disc", 1.0, (1e-3, 1e-3, 0.0), (0.0, 0.0, 0.0))
    assert e.value.parameter == "inertia"
    with pytest.raises(fm.ModelError, match="vx, vy, vz") as e:
        model.add_rigid_body("disc", 1.0, (1e-3, 1e-3, 1e-3), (0.0, 0.0, 0.0), velocity=(0.0,) * 5)
    assert e.value.parameter == "velocity"


def test_what_needs_a_frame_at_a_spatial_beam_point_is_refused_there():
    # two beam points welded, a follower force or a moment on a beam point, a prismatic joint or a torsion
    # spring at one: the cable's point has no frame (and holds no torque)
    model = fm.Model(dimension=3)
    wire = fm.circular_section(0.001)
    model.add_beam("a", [(0, 0, 0), (1, 0, 0)], 2, wire, 2e11)
    model.add_beam("b", [(1, 0, 0), (2, 0, 0)], 2, wire, 2e11)
    with pytest.raises(fm.ModelError, match="no frame") as e:
        model.add_weld("join", fm.BeamPoint("a", 1.0), fm.BeamPoint("b", 0.0))
    assert e.value.item == "join"
    model.add_rigid_body("box", 1.0, (1e-3, 1e-3, 1e-3), (3.0, 0.0, 0.0))
    with pytest.raises(fm.ModelError, match="follower force on a beam point") as e:
        model.add_force("push", fm.BeamPoint("a", 0.5), (0.0, 0.0, 1.0), follower=True)
    assert (e.value.item, e.value.parameter) == ("push", "follower")
    with pytest.raises(fm.ModelError, match="not beam points") as e:
        model.add_prismatic("rail", fm.BodyPoint("box"), fm.BeamPoint("b", 1.0))
    assert (e.value.item, e.value.parameter) == ("rail", "b")
    with pytest.raises(fm.ModelError, match="has none") as e:
        model.add_torsion_spring("coil", fm.BeamPoint("a", 0.0), fm.BodyPoint("box"), 1.0)
    assert (e.value.item, e.value.parameter) == ("coil", "a")
    with pytest.raises(fm.ModelError, match="moment on a beam point") as e:
        model.add_moment("twist", fm.BeamPoint("a", 0.5), (0.0, 0.0, 1.0))
    assert (e.value.item, e.value.parameter) == ("twist", "at")


def motor_arm(dimension: int) -> fm.Model:
    """An arm (1 kg, 0.5 m to its centre, J = 0.02 kg·m² about it) on a motor at the origin turning it about z at
    θ(t) = 4t + 1.5t² from the horizontal, under gravity −y, started at the drive's speed."""
    model = fm.Model(dimension=dimension)
    drive = fm.Integral(fm.Linear(slope=3.0, offset=4.0))
    if dimension == 3:
        model.add_rigid_body("arm", 1.0, (0.01, 0.01, 0.02), (0.5, 0.0, 0.0), velocity=(0.0, 2.0, 0.0, 0.0, 0.0, 4.0))
    else:
        model.add_rigid_body("arm", 1.0, 0.02, (0.5, 0.0), velocity=(0.0, 2.0, 4.0))
    model.add_revolute("motor", fm.Ground((0.0,) * dimension), fm.BodyPoint("arm", (-0.5, 0.0)), angle=drive)
    return model


def test_a_motor_turns_an_arm_against_gravity_with_the_torque_of_its_motion():
    runs = {d: motor_arm(d).simulate(0.5, fm.SolverOptions(dt=1e-3, output_interval=0.05)) for d in (2, 3)}
    planar, spatial = runs[2], runs[3]
    t = planar.t
    theta = 4 * t + 1.5 * t**2
    # the arm's centre follows the drive's angle
    centre = spatial.body("arm")[:, :3]
    expected = 0.5 * np.column_stack([np.cos(theta), np.sin(theta), np.zeros_like(t)])
    assert np.max(np.abs(centre - expected)) < 1e-9
    # the torque on the arm is J_O α + m g l cos θ (J_O = 0.02 + 1·0.5² about the pivot); the ground takes its
    # opposite, M_z of the reaction, after the multipliers' start-up oscillation; the planar and the spatial
    # motor agree to generalized-α's O(h²) difference of θ and the Euler parameters
    torque = 0.27 * 3.0 + 9.81 * 0.5 * np.cos(theta)
    later = t >= 0.1
    for moment in (planar.reactions["motor"][:, 2], spatial.reactions["motor"][:, 5]):
        assert np.max(np.abs(moment[later] + torque[later])) < 1e-4 * 9.81 * 0.5
    # the drive's work enters the energy balance: it stays within 4e-6 of the 5.3 J the motor put in
    for run in (planar, spatial):
        drift = np.max(np.abs(run.energies.balance - run.energies.balance[0]))
        assert drift < 1e-5 * run.energies.external_work[-1]
    assert np.max(np.abs(spatial.reactions["motor"][:, [3, 4]])) < 1e-9


def test_a_free_body_pushed_along_an_arm_and_turned_by_a_torque_moves_and_turns_as_newton_and_euler_say():
    # a body (2 kg, principal moments 0.01, 0.02, 0.04 kg·m²) turned in space, no gravity: a force of 3 N along its
    # third axis at a point 0.1 m out on that axis (no moment about the centre while it turns about that axis) and a
    # torque of 0.05 N·m about it: x = ½(F/m)t² along the force, a turn of ½(n/J₃)t² about the third axis
    from scipy.spatial.transform import Rotation

    turn = Rotation.from_rotvec([0.3, -0.5, 0.9])
    axes = turn.as_matrix()
    model = fm.Model(dimension=3, gravity=(0.0, 0.0, 0.0))
    model.add_rigid_body("box", 2.0, (0.01, 0.02, 0.04), (0.1, 0.2, 0.3), angle=tuple(turn.as_rotvec()))
    model.add_force("push", fm.BodyPoint("box", (0.0, 0.0, 0.1)), tuple(3.0 * axes[:, 2]))
    model.add_moment("twist", fm.BodyPoint("box"), tuple(0.05 * axes[:, 2]))
    result = model.simulate(0.5, fm.SolverOptions(dt=1e-3, output_interval=0.05))
    state = result.body("box")
    t = result.t
    expected = np.array([0.1, 0.2, 0.3]) + np.outer(0.5 * 1.5 * t**2, axes[:, 2])
    assert np.max(np.abs(state[:, :3] - expected)) < 1e-9
    p = state[:, 3:]
    angle = 0.5 * (0.05 / 0.04) * t**2
    for k in range(len(t)):
        found = Rotation.from_quat([*p[k, 1:], p[k, 0]])
        wanted = Rotation.from_rotvec(axes[:, 2] * angle[k]) * turn
        assert (found.inv() * wanted).magnitude() < 1e-8, t[k]  # measured 1.1e-9: Newton's tolerance
    assert angle[-1] > 0.15


def test_a_body_on_a_spring_in_a_turned_direction_bobs_at_its_frequency_about_its_sag():
    # 1 kg on a spring (k = 400 N/m, 0.5 m long at rest) hung from the ground along d = (1, 1, 1)/√3 downwards,
    # gravity along −d, released from the spring's rest length: the sag mg/k and ω = √(k/m) = 20 rad/s
    d = np.ones(3) / math.sqrt(3.0)
    model = fm.Model(dimension=3, gravity=tuple(-9.81 * d))
    model.add_rigid_body("bob", 1.0, (1e-3, 2e-3, 3e-3), tuple(-0.5 * d))
    model.add_spring("hang", fm.Ground((0.0, 0.0, 0.0)), fm.BodyPoint("bob"), 400.0)
    result = model.simulate(0.5, fm.SolverOptions(dt=1e-4, output_interval=0.01, rho_inf=1.0))
    x = result.body("bob")[:, :3]
    sag = 9.81 / 400.0
    along = -(x @ d) - 0.5
    assert np.max(np.abs(along - sag * (1.0 - np.cos(20.0 * result.t)))) < 1e-4 * sag
    assert np.max(np.abs(x - np.outer(x @ d, d))) < 1e-12  # it stays on the line


BOB_FILE = """
dimension = 3
gravity = [0, "-9.81 m/s²", 0]
[material.steel]
youngs_modulus = "210 GPa"
density = 7850
[section.round]
shape = "circular"
diameter = "2 mm"
[rigid_body.bob]
mass = "1 kg"
inertia = [1e-3, 2e-3, 3e-3]
position = [0, "-500 mm", 0]
[beam.wire]
points = [[0, "-500 mm", 0], ["300 mm", "-500 mm", 0]]
elements = 4
material = "steel"
section = "round"
[spring.hang]
type = "translational"
a = { ground = [0, 0, 0] }
b = { body = "bob" }
stiffness = "400 N/m"
[joint.weld]
type = "weld"
a = { beam = "wire", arc_length = 0 }
b = { body = "bob" }
[load.twist]
type = "moment"
at = { body = "bob" }
moment = [0, "20 mN·m", 0]
[load.push]
type = "force"
at = { body = "bob", local = ["10 mm", 0, 0] }
force = [0, 0, "0.1 N"]
[contact.floor]
beam = "wire"
stiffness = "1 MN/m²"
[contact.floor.obstacle]
shape = "circle"
at = { body = "bob", local = ["250 mm", "-30 mm", 0] }
radius = "25 mm"
length = "40 mm"
[sensor.bob]
type = "position"
at = { body = "bob" }
[solver]
t_end = 0.2
dt = 1e-3
"""


def test_a_spatial_model_file_with_a_spring_a_body_wrench_and_a_drum_on_the_body_runs_as_the_api_model(tmp_path):
    path = tmp_path / "bob.toml"
    path.write_text(BOB_FILE, encoding="utf-8")
    from_file = load_model_file(path).build().simulate(0.2, fm.SolverOptions(dt=1e-3))
    model = fm.Model(dimension=3, gravity=(0.0, -9.81, 0.0))
    steel = fm.Material(youngs_modulus=2.1e11, density=7850.0, name="steel")
    model.add_rigid_body("bob", 1.0, (1e-3, 2e-3, 3e-3), (0.0, -0.5, 0.0))
    model.add_beam("wire", [(0.0, -0.5, 0.0), (0.3, -0.5, 0.0)], 4, fm.circular_section(0.002), steel)
    model.add_spring("hang", fm.Ground((0.0, 0.0, 0.0)), fm.BodyPoint("bob"), 400.0)
    model.add_weld("weld", fm.BeamPoint("wire", 0.0), fm.BodyPoint("bob"))
    model.add_moment("twist", fm.BodyPoint("bob"), (0.0, 0.02, 0.0))
    model.add_force("push", fm.BodyPoint("bob", (0.01, 0.0, 0.0)), (0.0, 0.0, 0.1))
    drum = fm.Circle(fm.BodyPoint("bob", (0.25, -0.03, 0.0)), 0.025, length=0.04)
    model.add_contact("floor", "wire", drum, stiffness=1e6)
    model.add_sensor("bob", "position", fm.BodyPoint("bob"))
    from_api = model.simulate(0.2, fm.SolverOptions(dt=1e-3))
    for c in "xyz":
        assert np.array_equal(from_file.sensors[f"bob_{c}"], from_api.sensors[f"bob_{c}"])
    assert from_api.sensors["bob_z"][-1] > 1e-3  # the push and the twist moved it out of its plane
