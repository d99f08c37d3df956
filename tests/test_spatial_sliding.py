"""The sliding joint on a spatial cable: a block on a stiff rail lifted into space slides as the planar one, and on a
rail turned in space under a turned gravity as rigid-body mechanics says, s = s₀ + ½(g·t − μ|g⊥|)t² with the
friction μ times the normal force; a bead on a rail driven along it; bad input."""

from __future__ import annotations

import math

import flexmbd as fm
import numpy as np
import pytest
from conftest import TIGHT_NEWTON
from scipy.spatial.transform import Rotation

ALPHA = math.radians(30.0)
G = 9.81


def inclined_rail(mu: float, dimension: int, turn: Rotation | None = None) -> fm.Model:
    """A 2 kg block on a stiff, light, damped 2 m rail clamped at both ends at 30° below the horizontal, from
    s = 0.1 m (as in tests/test_sliding_joint.py); in space the rail and gravity turned by ``turn``."""
    turn = turn or Rotation.identity()
    d = np.array([math.cos(ALPHA), -math.sin(ALPHA), 0.0])
    gravity = np.array([0.0, -G, 0.0])
    if dimension == 3:
        d, gravity = turn.apply(d), turn.apply(gravity)
    k = dimension
    m = fm.Model(gravity=tuple(gravity[:k]), dimension=dimension)
    light = fm.Material(youngs_modulus=2.1e11, density=100.0)
    ends = [tuple(np.zeros(k)), tuple(2 * d[:k])]
    m.add_beam("rail", ends, 6, fm.rectangular_section(0.05, 0.05), light, damping_beta=1e-4)
    m.add_clamp("top", fm.BeamPoint("rail", 0.0))
    m.add_clamp("bottom", fm.BeamPoint("rail", 2.0))
    inertia = 1e-3 if dimension == 2 else (1e-3, 1e-3, 1e-3)
    m.add_rigid_body("block", mass=2.0, inertia=inertia, position=tuple(0.1 * d[:k]))
    m.add_sliding_joint("slide", fm.BodyPoint("block"), "rail", friction=fm.Friction(mu, 1e-4))
    m.add_sliding_sensor("slider", "slide")
    return m


@pytest.mark.parametrize("mu", [0.0, 0.2])
def test_a_block_on_a_rail_lifted_into_space_slides_as_the_planar_one(mu: float) -> None:
    # Newton converged to round-off: the two runs solve the same equations, each iterating its own way
    options = fm.SolverOptions(dt=1e-3, output_interval=0.01, newton=TIGHT_NEWTON)
    planar, spatial = (inclined_rail(mu, d).simulate(0.4, options) for d in (2, 3))
    # the block does not turn: θ and the Euler parameters agree, so the runs agree to Newton's tolerance; the
    # planar normal force is signed (along the left normal), the spatial one its size
    weight = 2.0 * G
    for column in ("slider_arc_length", "slider_velocity", "slider_tangential_force", "slider_normal_force"):
        expected = planar.sensors[column]
        if column == "slider_normal_force":
            expected = np.abs(expected)
        scale = max(np.abs(expected).max(), 1e-3 * weight)
        assert np.abs(spatial.sensors[column] - expected).max() < 1e-6 * scale, column
    assert np.abs(spatial.body("block")[:, 2]).max() < 1e-12


@pytest.mark.parametrize("mu", [0.0, 0.2, 0.4])
def test_a_block_slides_down_a_rail_turned_in_space_with_coulomb_friction(mu: float) -> None:
    """The incline turned by a general rotation, gravity with it: s = s₀ + ½g(sin α − μ cos α)t² within 0.2 % of the
    distance slid (the rail's vibration modulates the normal force, as in the plane), the normal force's size
    mg cos α, and once sliding the friction μ times it, against the motion."""
    turn = Rotation.from_rotvec([0.5, -0.9, 0.4])
    result = inclined_rail(mu, 3, turn).simulate(0.5, fm.SolverOptions(dt=1e-3))
    t, s = result.t, result.sensors["slider_arc_length"]
    slid = 0.5 * G * (math.sin(ALPHA) - mu * math.cos(ALPHA)) * t**2
    assert np.abs(s - 0.1 - slid).max() < 2e-3 * slid[-1]
    normal, friction = result.sensors["slider_normal_force"], result.sensors["slider_tangential_force"]
    assert np.mean(normal[t > 0.1]) == pytest.approx(2.0 * G * math.cos(ALPHA), rel=0.02)
    sliding = result.sensors["slider_velocity"] > 0.1
    assert sliding[-1]
    assert np.abs(friction[sliding] + mu * normal[sliding]).max() < 1e-5 * normal.max() + 1e-9
    # the block stays on the rail's line: its centre at r(s), the reaction the force on it
    d = turn.apply([math.cos(ALPHA), -math.sin(ALPHA), 0.0])
    centre = result.body("block")[:, :3]
    assert np.abs(centre - np.outer(s, d)).max() < 1e-5  # the rail's sag under the block: µm


def test_a_point_driven_along_a_spatial_cable_follows_it_and_the_drive_takes_the_force_along_it() -> None:
    # a 1 kg cart driven at s(t) = 0.1 + 0.5t² along a stiff rail turned in space, no gravity: the force along the
    # rail is m s̈ = 1 N, and the cart is at r(s)
    turn = Rotation.from_rotvec([0.2, 0.7, -0.3])
    d = turn.apply([1.0, 0.0, 0.0])
    m = fm.Model(gravity=(0.0, 0.0, 0.0), dimension=3)
    m.add_beam("rail", [(0.0, 0.0, 0.0), tuple(2 * d)], 4, fm.circular_section(0.05), 2.1e11)
    m.add_clamp("start", fm.BeamPoint("rail", 0.0))
    m.add_clamp("end", fm.BeamPoint("rail", 2.0))
    m.add_rigid_body("cart", 1.0, (1e-3, 1e-3, 1e-3), tuple(0.1 * d))
    m.add_sliding_joint("drive", fm.BodyPoint("cart"), "rail", position=fm.Expression("0.1 + 0.5*t^2"))
    m.add_sliding_sensor("slider", "drive")
    result = m.simulate(0.5, fm.SolverOptions(dt=1e-3, output_interval=0.05))
    t = result.t
    assert np.abs(result.sensors["slider_arc_length"] - (0.1 + 0.5 * t**2)).max() < 1e-12
    assert np.abs(result.body("cart")[:, :3] - np.outer(0.1 + 0.5 * t**2, d)).max() < 1e-6
    late = t > 0.1
    assert np.abs(result.sensors["slider_tangential_force"][late] - 1.0).max() < 1e-3


def test_bad_spatial_sliding_joints_get_clear_errors() -> None:
    m = fm.Model(dimension=3)
    m.add_beam("rail", [(0.0, 0.0, 0.0), (1.0, 0.0, 0.5)], 4, fm.circular_section(0.01), 2.1e11)
    m.add_rigid_body("off", 1.0, (1e-3, 1e-3, 1e-3), (0.5, 0.2, 0.0))
    with pytest.raises(fm.ModelError, match="must start on the beam") as e:
        m.add_sliding_joint("lifted", fm.BodyPoint("off"), "rail")
    assert (e.value.item, e.value.parameter) == ("lifted", "at")
    with pytest.raises(fm.ModelError, match="not a beam point") as e:
        m.add_sliding_joint("on_itself", fm.BeamPoint("rail", 0.5), "rail")
    assert (e.value.item, e.value.parameter) == ("on_itself", "at")
