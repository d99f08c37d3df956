"""Prismatic joints, torsion springs and follower loads in a spatial model, against exact motions (a block sliding
down a turned guide, a rotor on a torsion spring, a body pushed by a force that turns with it) and an independent
integration of Euler's equations (a free body under a torque fixed in it), and lifted planar models against the
planar runs."""

from __future__ import annotations

import math

import flexmbd as fm
import numpy as np
import pytest
from conftest import TIGHT_NEWTON
from scipy.integrate import solve_ivp
from scipy.spatial.transform import Rotation

G = 9.81
OPTIONS = fm.SolverOptions(dt=1e-3, output_interval=0.05)


def turned(p: np.ndarray) -> Rotation:
    """The rotation of Euler parameters (p₀, p₁, p₂, p₃)."""
    return Rotation.from_quat([*p[1:], p[0]])


def test_a_block_slides_down_a_turned_prismatic_guide_as_gravity_along_it_says_and_loads_it_with_the_rest():
    # the guide's axis is a's x turned by axis_angle about a's z, a's frame turned generally; the block (1.5 kg)
    # hangs 0.1 m off the axis at a point of it away from its centre, so the joint takes a moment as well:
    # x(t) = x₀ + ½(g·u)t² u, the orientation held, the guide's load m g⊥ and its moment (x − r_a) × m g⊥
    frame = Rotation.from_rotvec([0.4, -0.7, 0.3])
    axis_angle = 0.6
    u = frame.apply([math.cos(axis_angle), math.sin(axis_angle), 0.0])
    gravity = np.array([0.0, -G, -2.0])
    start = np.array([0.2, 0.5, -0.1])
    local = np.array([0.05, 0.1, -0.02])
    body_turn = Rotation.from_rotvec([-0.2, 0.5, 0.9])
    guide = start + body_turn.apply(local)
    model = fm.Model(gravity=tuple(gravity), dimension=3)
    model.add_rigid_body("block", 1.5, (0.01, 0.02, 0.03), tuple(start), angle=tuple(body_turn.as_rotvec()))
    model.add_prismatic(
        "guide",
        fm.Ground(tuple(guide), angle=tuple(frame.as_rotvec())),
        fm.BodyPoint("block", tuple(local)),
        axis_angle=axis_angle,
    )
    result = model.simulate(0.5, OPTIONS)
    t, state = result.t, result.body("block")
    along = gravity @ u
    expected = start + np.outer(0.5 * along * t**2, u)
    assert np.max(np.abs(state[:, :3] - expected)) < 1e-9
    for k in range(len(t)):
        assert (turned(state[k, 3:]).inv() * body_turn).magnitude() < 1e-9
    across = 1.5 * (gravity - along * u)
    reaction = result.reactions["guide"]
    assert np.max(np.abs(reaction[:, :3] - across)) < 1e-8 * np.linalg.norm(across)
    moment = np.cross(state[:, :3] - guide, across)
    assert np.max(np.abs(reaction[:, 3:] - moment)) < 1e-8 * np.max(np.abs(moment))
    assert np.ptp(moment, axis=0).max() > 0.1 * np.abs(moment).max()  # it changes as the block slides


def slider_crank(dimension: int) -> fm.Model:
    """A crank (0.1 m) driven from rest at f = 20t² [rad], a rod of two beam elements and a 0.5 kg slider on a
    prismatic guide along x, under gravity −y."""
    model = fm.Model(dimension=dimension)
    zero = (0.0,) * dimension
    at = (lambda x, y: (x, y)) if dimension == 2 else (lambda x, y: (x, y, 0.0))
    crank_inertia = 2e-4 if dimension == 2 else (1e-4, 1e-4, 2e-4)
    slider_inertia = 1e-4 if dimension == 2 else (1e-4, 1e-4, 1e-4)
    model.add_rigid_body("crank", 0.2, crank_inertia, at(0.05, 0.0))
    model.add_rigid_body("slider", 0.5, slider_inertia, at(0.4, 0.0))
    drive = fm.Integral(fm.Linear(slope=40.0))
    model.add_revolute("motor", fm.Ground(zero), fm.BodyPoint("crank", at(-0.05, 0.0)), angle=drive)
    steel = fm.Material(youngs_modulus=2.1e11, density=7850.0)
    model.add_beam("rod", [at(0.1, 0.0), at(0.4, 0.0)], 2, fm.rectangular_section(0.01, 0.01), steel)
    model.add_revolute("big end", fm.BodyPoint("crank", at(0.05, 0.0)), fm.BeamPoint("rod", 0.0))
    model.add_revolute("small end", fm.BodyPoint("slider"), fm.BeamPoint("rod", 0.3))
    model.add_prismatic("guide", fm.Ground(at(0.4, 0.0)), fm.BodyPoint("slider"))
    return model


def test_a_planar_slider_crank_lifted_into_space_runs_as_the_planar_one():
    # the same mechanism: the slider's travel, the guide's reaction (its y and moment about z), the rod's nodes
    # Newton converged to round-off: the two runs solve the same equations, each iterating its own way
    options = fm.SolverOptions(dt=5e-4, output_interval=0.01, newton=TIGHT_NEWTON)
    runs = {d: slider_crank(d).simulate(0.3, options) for d in (2, 3)}
    planar, spatial = runs[2], runs[3]
    travel = spatial.body("slider")[:, 0]
    assert np.max(np.abs(travel - planar.body("slider")[:, 0])) < 1e-6 * np.ptp(travel)
    assert np.ptp(travel) > 0.1
    assert np.max(np.abs(spatial.body("slider")[:, 1:3])) < 1e-12
    guide_2d, guide_3d = planar.reactions["guide"], spatial.reactions["guide"]
    scale = np.abs(guide_2d).max()
    assert np.max(np.abs(guide_3d[:, [0, 1, 5]] - guide_2d)) < 1e-4 * scale
    assert np.max(np.abs(guide_3d[:, [2, 3, 4]])) < 1e-9 * scale


def rotor(dimension: int, rest_angle: float, damping: float = 0.0) -> fm.Model:
    """A disc (J = 0.02 kg·m² about its axis) on a revolute joint to the ground with a torsion spring (k = 8 N·m/rad)
    twisted from rest by −rest_angle, no gravity; in space the axis is turned generally."""
    model = fm.Model(gravity=(0.0,) * dimension, dimension=dimension)
    if dimension == 2:
        model.add_rigid_body("disc", 1.0, 0.02, (0.0, 0.0))
        ground = fm.Ground((0.0, 0.0))
    else:
        turn = tuple(Rotation.from_rotvec([0.3, -0.8, 0.4]).as_rotvec())
        model.add_rigid_body("disc", 1.0, (0.01, 0.01, 0.02), (0.0, 0.0, 0.0), angle=turn)
        ground = fm.Ground((0.0, 0.0, 0.0), angle=turn)
    model.add_revolute("axle", ground, fm.BodyPoint("disc"))
    model.add_torsion_spring("spring", ground, fm.BodyPoint("disc"), 8.0, damping=damping, rest_angle=rest_angle)
    return model


def test_a_rotor_on_a_torsion_spring_about_a_turned_axis_swings_at_its_frequency_as_the_planar_one():
    # twisted by −0.3 rad from its rest: θ(t) = 0.3(1 − cos ωt), ω = √(k/J) = 20 rad/s, in both dimensions
    options = fm.SolverOptions(dt=2.5e-4, output_interval=0.01)
    planar, spatial = (rotor(d, 0.3).simulate(0.5, options) for d in (2, 3))
    t = spatial.t
    exact = 0.3 * (1 - np.cos(20.0 * t))
    start = turned(spatial.body("disc")[0, 3:])
    angle = np.array([(start.inv() * turned(p)).as_rotvec() for p in spatial.body("disc")[:, 3:]])
    axis = start.apply([0.0, 0.0, 1.0])
    about = start.apply(angle) @ axis
    # generalized-α's phase error (ωh)²/12 over 1.6 periods: 3e-4 rad of 0.6
    assert np.max(np.abs(about - exact)) < 1e-3
    assert np.max(np.abs(angle[:, :2])) < 1e-9  # it turns about the axis only
    # the two discretizations of the rotation (θ, Euler parameters) differ at O(h²): 2.7e-7 rad
    assert np.max(np.abs(about - planar.body("disc")[:, 2])) < 1e-6
    # the spring holds the disc, not the axle: 1.5e-8 N·m (Newton's tolerance) against the spring's 2.4 N·m
    assert np.max(np.abs(spatial.reactions["axle"])) < 1e-7


def test_a_damped_torsion_spring_in_space_dissipates_the_energy_it_loses():
    result = rotor(3, 0.3, damping=0.05).simulate(0.5, fm.SolverOptions(dt=5e-4, output_interval=0.01))
    energies = result.energies
    assert energies.dissipated[-1] > 0.5 * 0.5 * 8.0 * 0.3**2
    drift = np.max(np.abs(energies.balance - energies.balance[0]))
    assert drift < 1e-4 * energies.dissipated[-1]


def test_a_force_that_turns_with_a_spinning_body_pushes_its_centre_round_a_circle():
    # a free body spinning at ω = 4 rad/s about its third principal axis, pushed at its centre by F̄ = 2 N along
    # its first axis: v(t) = (F/mω)(sin ωt, 1 − cos ωt) in the spin's plane, the spin unchanged
    frame = Rotation.from_rotvec([0.5, 0.2, -0.6])
    spin = 4.0
    w = frame.apply([0.0, 0.0, spin])
    model = fm.Model(gravity=(0.0, 0.0, 0.0), dimension=3)
    model.add_rigid_body(
        "puck", 0.5, (0.01, 0.02, 0.04), (0.0, 0.0, 0.0), angle=tuple(frame.as_rotvec()), velocity=(0, 0, 0, *w)
    )
    model.add_force("push", fm.BodyPoint("puck"), (2.0, 0.0, 0.0), follower=True)
    # Newton to round-off: at the default tolerance modified Newton's leftovers add up to 1e-6 rad over the 2000
    # steps, three times the step's own error below
    result = model.simulate(1.0, fm.SolverOptions(dt=5e-4, output_interval=0.05, newton=TIGHT_NEWTON))
    t = result.t
    x_axis, y_axis = frame.apply([1.0, 0.0, 0.0]), frame.apply([0.0, 1.0, 0.0])
    scale = 2.0 / (0.5 * spin)
    # the position is the velocity's integral: (F/mω)(1 − cos ωt)/ω along x, (t − sin ωt/ω) along y
    along_x, along_y = scale * (1 - np.cos(spin * t)) / spin, scale * (t - np.sin(spin * t) / spin)
    expected = np.outer(along_x, x_axis) + np.outer(along_y, y_axis)
    centre = result.body("puck")[:, :3]
    # generalized-α's O(h²) in the force's turn: measured below 1e-6 m of a 4 m travel
    assert np.max(np.abs(centre - expected)) < 1e-5 * np.max(np.abs(expected))
    for k, p in enumerate(result.body("puck")[:, 3:]):
        spun = Rotation.from_rotvec(w * t[k]) * frame
        assert (turned(p).inv() * spun).magnitude() < 1e-6  # O(h²): 3.4e-7 rad after 4 rad of spin


def euler_equations(inertia: np.ndarray, torque: np.ndarray, t_end: float, t: np.ndarray) -> np.ndarray:
    """The orientation of a free body under a torque fixed in its frame, by J ω̇ + ω × Jω = n̄ and ṗ = ½ p ⊗ (0, ω̄),
    from rest with p = (1, 0, 0, 0), integrated to 1e-12: p at the times t."""

    def rates(_: float, y: np.ndarray) -> np.ndarray:
        p, w = y[:4], y[4:]
        dw = (torque - np.cross(w, inertia * w)) / inertia
        p0, e = p[0], p[1:]
        dp = 0.5 * np.concatenate([[-e @ w], p0 * w + np.cross(e, w)])
        return np.concatenate([dp, dw])

    y0 = np.array([1.0, 0, 0, 0, 0, 0, 0])
    return solve_ivp(rates, (0.0, t_end), y0, t_eval=t, rtol=1e-12, atol=1e-14, method="DOP853").y[:4].T


@pytest.mark.parametrize("follower", [True, False])
def test_a_torque_fixed_in_a_free_body_turns_it_as_eulers_equations_do(follower: bool):
    # n̄ = (90, 30, 60) mN·m in the body's frame (J = 0.01, 0.02, 0.04 kg·m²), 0.6 s from rest: the body tumbles
    # through 1.6 rad (its ω turns in it); a torque fixed in space instead turns it otherwise
    inertia, torque = np.array([0.01, 0.02, 0.04]), np.array([9e-2, 3e-2, 6e-2])
    model = fm.Model(gravity=(0.0, 0.0, 0.0), dimension=3)
    model.add_rigid_body("box", 1.0, tuple(inertia), (0.0, 0.0, 0.0))
    model.add_moment("twist", fm.BodyPoint("box"), tuple(torque), follower=follower)
    result = model.simulate(0.6, fm.SolverOptions(dt=5e-4, output_interval=0.05))
    reference = euler_equations(inertia, torque, 0.6, result.t)
    pairs = zip(result.body("box")[:, 3:], reference, strict=True)
    error = max((turned(p).inv() * turned(r)).magnitude() for p, r in pairs)
    if follower:
        assert error < 1e-5  # generalized-α's O(h²): measured 9.9e-7 rad
    else:
        assert error > 0.05  # measured 0.083 rad


def test_a_spatial_bodys_height_is_prescribed_and_driven_and_a_planar_bodys_z_is_refused(tmp_path):
    # z(t) = 0.1 sin 3t prescribed, x driven at vx = 0.5 m/s (a model file's motor), y held: the centre follows
    # them exactly and the z driver carries m(z̈ − g_z)
    from flexmbd.io.model_file import load_model_file

    path = tmp_path / "lift.toml"
    path.write_text(
        """
dimension = 3
gravity = [0.0, 0.0, -9.81]

[rigid_body.box]
mass = 2.0
inertia = [0.01, 0.02, 0.03]
position = [0.0, 0.0, 0.0]
velocity = [0.5, 0.0, 0.3, 0.0, 0.0, 0.0]

[joint.lift]
type = "prescribed_motion"
body = "box"
y = 0.0
z = "0.1*sin(3*t)"

[joint.carry]
type = "motor"
body = "box"
vx = "0.5 m/s"

[solver]
t_end = 0.5
dt = 1e-3
output_interval = 0.05
""",
        encoding="utf-8",
    )
    result = load_model_file(path).build().simulate(0.5, fm.SolverOptions(dt=1e-3, output_interval=0.05))
    t, centre = result.t, result.body("box")[:, :3]
    expected = np.column_stack([0.5 * t, np.zeros_like(t), 0.1 * np.sin(3 * t)])
    assert np.max(np.abs(centre - expected)) < 1e-12
    force = result.reactions["lift.z"][:, 0]
    late = t > 0.1  # after the multipliers' start-up oscillation
    assert np.max(np.abs(force - 2.0 * (-0.9 * np.sin(3 * t) + 9.81))[late]) < 1e-6 * 2.0 * 9.81
    with pytest.raises(fm.ModelError, match="spatial body") as e:
        planar = fm.Model()
        planar.add_rigid_body("box", 1.0, 0.01, (0.0, 0.0))
        planar.add_prescribed_motion("lift", "box", z=fm.Linear(slope=1.0))
    assert (e.value.item, e.value.parameter) == ("lift.z", "coordinate.coordinate")
