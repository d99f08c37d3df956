"""Stress and fatigue of spatial beams: a cantilever bent in a turned plane has the planar stresses turned round its
section, its section forces are the statics of the part beyond, a fibre is given by its point or its angle, the
hot spot is sought round the circumference, and a model file gives the same fibres."""

from __future__ import annotations

import math

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.io.model_file import load_model_file

STEEL = fm.Material(youngs_modulus=2.1e11, density=7850.0, name="steel")
RADIUS = 0.001
FORCE = 2.0


def cantilever(dimension: int, angle: float = 0.0) -> fm.Model:
    """1 m of 2 mm steel wire along x clamped at x = 0, bent by a tip force of 2 N in the plane turned by ``angle``
    about x from the x–y plane (downwards at 0); no gravity."""
    model = fm.Model(dimension=dimension, gravity=(0.0,) * dimension)
    end = (1.0, 0.0, 0.0)[:dimension]
    model.add_beam("wire", [(0.0,) * dimension, end], 16, fm.circular_section(0.002), STEEL)
    model.add_clamp("root", fm.BeamPoint("wire", 0.0))
    force = (0.0, -FORCE * math.cos(angle), -FORCE * math.sin(angle))[:dimension]
    model.add_force("P", fm.BeamPoint("wire", 1.0), force)
    return model


def test_a_cantilever_bent_in_a_turned_plane_has_the_planar_stress_turned_round_its_section():
    planar = cantilever(2).solve_static()
    points = np.array([0.0, 0.25, 0.5, 0.8])
    flat = planar.section("wire", points, ("top",))
    n, m = flat.axial_force[0], flat.bending_moment[0]
    area, inertia = math.pi * RADIUS**2, math.pi * RADIUS**4 / 4
    assert np.all(m < -0.04) and m[0] > -0.5 * FORCE  # a large deflection: the tip comes 0.6 m nearer the root
    around = tuple({"angle": phi} for phi in np.linspace(0.0, 2.0 * math.pi, 13))
    for angle in (0.0, 0.9, math.pi / 2, 2.5):
        turned = cantilever(3, angle).solve_static()
        table = turned.section("wire", points, (*around, "largest", (0.0006, -0.0003)))
        # the bend's plane at the angle from the section's y axis (e_y at the start): the planar top fibre there
        phi = np.array([f["angle"] for f in around])
        expected = n[:, None] / area - (m[:, None] * RADIUS / inertia) * np.cos(phi[None, :] - angle)
        scale = np.max(np.abs(expected))
        assert np.max(np.abs(table.stress[0, :, :13] - expected)) < 1e-9 * scale, angle
        assert np.max(np.abs(table.stress[0, :, 13] - flat.stress[0, :, 0])) < 1e-9 * scale  # the largest: top
        # a fibre (y, z) by σ = N/A − M_z y/I + M_y z/I, M = (M_y, M_z) the planar M turned into the plane
        my, mz = -m * math.sin(angle), m * math.cos(angle)
        point = n / area - mz * 0.0006 / inertia + my * -0.0003 / inertia
        assert np.max(np.abs(table.stress[0, :, 14] - point)) < 1e-9 * scale
        assert np.allclose(table.bending_moment_y[0], my, rtol=0, atol=1e-9 * abs(m).max())
        assert table.fibres.shape == (15, 2) and np.isnan(table.fibres[13]).all()


def test_the_section_forces_of_a_spatial_cantilever_are_the_statics_of_its_free_part():
    angle = 0.9
    result = cantilever(3, angle).solve_static()
    points, positions = result.centre_line("wire", 5)
    table = result.section_forces("wire", points.arc_length)
    tip = positions[0, -1]
    force = np.array([0.0, -FORCE * math.cos(angle), -FORCE * math.sin(angle)])
    # at each section the tip force, and its moment about the section's point, in the section's frame
    moment = np.cross(tip - positions[0], force)
    assert np.allclose(np.hypot(table.bending_moment_y[0], table.bending_moment[0]), np.linalg.norm(moment, axis=1))
    total = np.sqrt(table.axial_force[0] ** 2 + table.shear_force[0] ** 2 + table.shear_force_z[0] ** 2)
    assert np.allclose(total, FORCE, rtol=1e-9)
    assert np.max(np.abs(table.torque[0])) < 1e-9 * np.max(np.abs(moment))
    assert set(table.to_xarray().data_vars) >= {"shear_force_z", "bending_moment_y", "torque"}


def test_a_planar_beams_fibre_off_its_axis_is_refused_with_its_index():
    result = cantilever(2).solve_static()
    with pytest.raises(fm.ModelError, match="planar") as e:
        result.section("wire", 0.5, ("top", {"angle": 1.0}))
    assert e.value.parameter == "fibres[1]"
    with pytest.raises(fm.ModelError, match="outside the section") as e:
        cantilever(3).solve_static().section("wire", 0.5, ((0.0, 0.0011),))
    assert e.value.parameter == "fibres[0]"


def swinging_arm(angle: float) -> fm.Model:
    """0.4 m of the wire clamped at x = 0 and bent to and fro at 2 Hz by a tip force of ±0.5 N in the plane turned
    by ``angle`` about x from the x–y plane; no gravity."""
    model = fm.Model(dimension=3, gravity=(0.0, 0.0, 0.0))
    model.add_beam("wire", [(0.0, 0.0, 0.0), (0.4, 0.0, 0.0)], 8, fm.circular_section(0.002), STEEL)
    model.add_clamp("root", fm.BeamPoint("wire", 0.0))
    force = (0.0, -math.cos(angle), -math.sin(angle))
    model.add_force("shake", fm.BeamPoint("wire", 0.4), force, function=fm.Expression("0.5*sin(2*pi*2*t)"))
    return model


def test_the_hot_spot_of_a_wire_bent_to_and_fro_in_a_turned_plane_is_on_that_plane_at_the_clamp():
    angle = 1.2
    result = swinging_arm(angle).simulate(1.0, fm.SolverOptions(dt=2e-3))
    curve = fm.fatigue.SNCurve.basquin(900e6, -0.09)
    fatigue = fm.fatigue.assess_beam(result, "wire", curve, t_start=0.5)
    worst = fatigue.worst
    assert worst.arc_length == 0.0
    # in the bend's plane (on either side of the section: the bend goes both ways), to the fibres' 15° spacing
    phi = math.radians(float(worst.fibre.removeprefix("φ = ").removesuffix("°")))
    assert abs(math.remainder(phi - angle, math.pi)) <= math.radians(7.5)
    assert fatigue.damage.shape == (len(fatigue.arc_length), 24) and fatigue.fibres.shape == (24, 2)
    # one fibre's damage is its own stress history's, counted as for a planar beam
    history = result.fibre_stress("wire", 0.0, {"angle": phi})
    window = result.state_t >= 0.5
    cycles = fm.fatigue.count_cycles(history[window], residue="repeat")
    assert fm.fatigue.miner_damage(cycles, curve).total == pytest.approx(worst.damage, rel=1e-12)
    assert set(fatigue.to_xarray().coords) >= {"fibre_y", "fibre_z"}
    # the run's largest stress is on the bend's plane too, at its fibre's point (y, z) of the surface
    peak = result.max_stress()
    assert peak.arc_length == 0.0
    at = math.atan2(peak.fibre_z, peak.fibre_y)
    assert abs(math.remainder(at - angle, math.pi)) <= math.radians(7.5)
    assert math.hypot(peak.fibre_y, peak.fibre_z) == pytest.approx(0.001, rel=1e-12)


WIRE = """
dimension = 3
gravity = [0.0, 0.0, 0.0]

[material.steel]
youngs_modulus = "210 GPa"
density = 7850.0

[section.wire]
shape = "circular"
diameter = "2 mm"

[beam.wire]
points = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]
elements = 16
section = "wire"
material = "steel"

[joint.root]
type = "clamp"
at = { beam = "wire", arc_length = 0.0 }

[load.P]
type = "force"
at = { beam = "wire", arc_length = 1.0 }
force = [0.0, -1.2, -1.6]

[sensor.at_angle]
type = "stress"
at = { beam = "wire", arc_length = 0.2 }
fibre = { angle = "53.13010235 deg" }

[sensor.point]
type = "stress"
at = { beam = "wire", arc_length = 0.2 }
fibre = ["0.6 mm", "0.8 mm"]

[sensor.largest]
type = "stress"
at = { beam = "wire", arc_length = 0.2 }
fibre = "largest"

[solver]
t_end = 0.1
dt = 1e-3
"""


def test_a_model_file_gives_fibres_by_angle_point_and_the_largest(tmp_path):
    path = tmp_path / "wire.toml"
    path.write_text(WIRE, encoding="utf-8")
    model = load_model_file(path).build()
    sensors = model.solve_static().sensors
    # the load (0, −1.2, −1.6) N bends the wire away from the fibre at atan2(1.6, 1.2) = 53.13° from y (and the
    # point (0.6, 0.8) mm on it): the fibre in tension, where the stress around the section is largest
    assert sensors["point"] == pytest.approx(sensors["at_angle"], rel=1e-9)
    assert sensors["largest"] == pytest.approx(sensors["at_angle"], rel=1e-9)
    assert sensors["largest"] > 1e7
