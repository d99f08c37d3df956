"""Spatial models (``Model(dimension=3)``, model files with ``dimension = 3``): a swinging wire against Exudyn's
spatial ANCF cable with the same mesh, Gauss rule, ρ∞ and step; a planar model lifted into space; and the errors
that name what a spatial model cannot hold."""

from __future__ import annotations

import math

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.cli import app
from flexmbd.io.model_file import load_model_file
from typer.testing import CliRunner

# the tip of the wire of benches/exudyn_spatial_pendulum.py at t = 0.1 … 0.5 s (Exudyn 1.13.6, ObjectANCFCable),
# printed by that script
EXUDYN_TIP = [
    (0.1, [0.997501230622582, -0.06596276517891266, 0.015599734124222258]),
    (0.2, [0.957336005794461, -0.2842337129696311, 0.05036889191063127]),
    (0.3, [0.7887215367897722, -0.6064801771250365, 0.10048374457709766]),
    (0.4, [0.42161468635761734, -0.893704449714775, 0.1526155399119163]),
    (0.5, [-0.10756067402811609, -0.980198042435717, 0.16604785948085285]),
]


def swinging_wire(dimension: int = 3, tip_force: tuple[float, ...] = (0.0, 0.0, 0.02)) -> fm.Model:
    """The wire of ``benches/exudyn_spatial_pendulum.py``: 1 m of 2 mm steel, 8 elements, pinned at x = 0, released
    under gravity with a constant force at its tip."""
    model = fm.Model(dimension=dimension)
    steel = fm.Material(youngs_modulus=2.1e11, density=7850.0, name="steel")
    end = (1.0, 0.0, 0.0)[:dimension]
    model.add_beam("wire", [(0.0,) * dimension, end], 8, fm.circular_section(0.002), steel, axial_points=5)
    model.add_pin_to_ground("pivot", fm.BeamPoint("wire", 0.0))
    model.add_force("push", fm.BeamPoint("wire", 1.0), tip_force)
    model.add_sensor("tip", "position", fm.BeamPoint("wire", 1.0))
    return model


def run(model: fm.Model, t_end: float) -> fm.SimulationResult:
    newton = fm.NewtonSettings(modified=False, relative_tolerance=1e-10, absolute_tolerance=1e-12)
    return model.simulate(t_end, fm.SolverOptions(dt=1e-3, output_interval=0.1, newton=newton))


def test_a_wire_swinging_in_space_moves_as_exudyns_ancf_cable():
    result = run(swinging_wire(), 0.5)
    tip = np.column_stack([result.sensors[f"tip_{c}"] for c in "xyz"])
    times = [t for t, _ in EXUDYN_TIP]
    rows = [int(np.argmin(abs(result.t - t))) for t in times]
    assert np.allclose(result.t[rows], times)
    expected = np.array([p for _, p in EXUDYN_TIP])
    # the same equations and scheme, the motion's size 1 m: what is left is Newton's tolerance and round-off
    assert np.max(np.abs(tip[rows] - expected)) < 1e-6
    assert expected[-1, 2] > 0.15  # it left its plane


def test_a_planar_model_in_space_gives_the_planar_results():
    planar = run(swinging_wire(2, (0.0, -0.02)), 0.2)
    spatial = run(swinging_wire(3, (0.0, -0.02, 0.0)), 0.2)
    for c in "xy":
        assert np.max(np.abs(spatial.sensors[f"tip_{c}"] - planar.sensors[f"tip_{c}"])) < 1e-12
    assert np.all(spatial.sensors["tip_z"] == 0.0)
    # the pin's reaction: the planar (Fx, Fy) are the spatial (Fx, Fy), with Fz = 0 and no moment
    p, s = planar.reactions["pivot"], spatial.reactions["pivot"]
    assert p.shape[1] == 3 and s.shape[1] == 6
    assert np.max(np.abs(s[:, :2] - p[:, :2])) < 1e-9 * np.max(np.abs(p))
    assert np.all(s[:, 2:] == 0.0)
    assert [c for c in spatial.to_pandas().columns if c.startswith("reaction_pivot")] == [
        f"reaction_pivot_{c}" for c in ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
    ]


WIRE_FILE = """
dimension = 3
[material.steel]
youngs_modulus = "210 GPa"
density = 7850
[section.round]
shape = "circular"
diameter = "2 mm"
[beam.wire]
points = [[0, 0, 0], ["1000 mm", 0, 0]]
elements = 8
material = "steel"
section = "round"
integration = { axial_points = 5 }
[joint.pivot]
type = "pin_to_ground"
at = { beam = "wire", arc_length = 0 }
[load.push]
type = "force"
at = { beam = "wire", arc_length = 1 }
force = [0, 0, "20 mN"]
[sensor.tip]
type = "position"
at = { beam = "wire", arc_length = 1 }
[solver]
t_end = 0.2
dt = 1e-3
output_interval = 0.1
"""


def test_a_spatial_model_file_runs_as_the_api_model(tmp_path):
    path = tmp_path / "wire.toml"
    path.write_text(WIRE_FILE, encoding="utf-8")
    try:
        loaded = load_model_file(path)
    except fm.ModelFileError as e:
        pytest.fail(str(e))
    from_file = loaded.build().simulate(0.2, fm.SolverOptions(dt=1e-3, output_interval=0.1))
    from_api = swinging_wire().simulate(0.2, fm.SolverOptions(dt=1e-3, output_interval=0.1))
    for c in "xyz":
        assert np.array_equal(from_file.sensors[f"tip_{c}"], from_api.sensors[f"tip_{c}"])


def test_a_point_with_three_components_in_a_planar_model_names_its_field():
    with pytest.raises(fm.ModelError) as e:
        fm.Model().add_beam("wire", [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0)], 4, fm.circular_section(0.001), 2e11)
    assert (e.value.item, e.value.parameter) == ("wire", "points[0]")
    assert "dimension = 2" in str(e.value)


@pytest.mark.parametrize("dimension", [1, 4])
def test_a_dimension_other_than_2_or_3_is_refused(dimension):
    with pytest.raises(fm.ModelError, match="dimension"):
        fm.Model(dimension=dimension)


def test_an_item_a_spatial_model_cannot_hold_is_refused_by_name():
    model = swinging_wire()
    model.add_rigid_body("box", 1.0, (1e-3, 1e-3, 1e-3), (1.0, 0.0, 0.0))
    with pytest.raises(fm.ModelError, match="spatial model") as e:
        model.add_moving_force("axle", "wire", fm.Linear(slope=1.0), (0.0, -1.0))
    assert (e.value.item, e.value.parameter) == ("axle", "type")
    with pytest.raises(fm.ModelError, match="spatial model") as e:
        model.add_chord_deflection_sensor("sag", "wire", 0.5)
    assert (e.value.item, e.value.parameter) == ("sag", "quantity")


def test_a_spatial_beam_runs_straight_through_its_points():
    model = fm.Model(dimension=3)
    with pytest.raises(fm.ModelError, match="straight") as e:
        model.add_beam("bent", [(0, 0, 0), (1, 0, 0), (1, 1, 0)], 4, fm.circular_section(0.001), 2e11)
    assert (e.value.item, e.value.parameter) == ("bent", "points[1]")
    assert math.isclose(
        model.add_beam("ok", [(0, 0, 0), (0.5, 0.5, 0.5), (1, 1, 1)], 4, fm.circular_section(0.001), 2e11).length,
        math.sqrt(3),
    )


def test_flexmbd_run_on_a_spatial_model_saves_its_results_and_its_report(tmp_path):
    path = tmp_path / "wire.toml"
    path.write_text(WIRE_FILE, encoding="utf-8")
    result = CliRunner().invoke(app, ["run", str(path), "--out", str(tmp_path / "out")])
    assert result.exit_code == 0, result.output
    assert f"report {tmp_path / 'out' / 'report.html'}" in result.output
    model, run = fm.read_results(tmp_path / "out" / "results.h5")
    assert model.dimension == 3
    assert run.reactions["pivot"].shape == (3, 6)
    assert run.sensors["tip_z"][-1] > 0.05


def test_a_wire_swinging_in_a_plane_has_the_planar_fibre_stresses():
    runs = {}
    for dimension, force in ((2, (0.0, -0.02)), (3, (0.0, -0.02, 0.0))):
        model = swinging_wire(dimension, force)
        for method in ("equilibrium", "curvature"):
            for fibre in ("top", "bottom", "largest"):
                model.add_stress_sensor(f"{fibre}_{method}", "wire", 0.25, fibre, method=method)
        model.add_strain_sensor("mid", "wire", 0.25, method="curvature")
        runs[dimension] = run(model, 0.2)
    planar, spatial = runs[2].sensors, runs[3].sensors
    # the section frame of a beam in the x–y plane is the planar one: y along e_z × t
    for method in ("equilibrium", "curvature"):
        top, bottom = planar[f"top_{method}"], planar[f"bottom_{method}"]
        size = np.max(np.abs(top))
        assert size > 1e5
        assert np.array_equal(planar[f"largest_{method}"], np.maximum(top, bottom))
        for fibre in ("top", "bottom", "largest"):
            column = f"{fibre}_{method}"
            assert np.max(np.abs(spatial[column] - planar[column])) < 1e-9 * size, column
    # the strain, |r′| − 1 of O(1e-7), to the round-off of |r′| (1e-16), and N = EA ε with it
    ea = 2.1e11 * math.pi * 1e-6
    for column, scale in (("mid_strain", 1.0), ("mid_axial_force", ea)):
        assert np.max(np.abs(spatial[column] - planar[column])) <= 1e-14 * scale
    for column in ("mid_curvature", "mid_bending_moment"):  # their size: the cable's bend has no sign
        assert np.max(np.abs(spatial[column] - np.abs(planar[column]))) <= 1e-9 * np.max(np.abs(planar[column]))


def test_a_straight_cable_installed_along_a_helix_and_clamped_at_one_end_springs_back_straight():
    model = fm.Model(dimension=3, gravity=(0.0, 0.0, 0.0))
    steel = fm.Material(youngs_modulus=2.1e11, density=7850.0, name="steel")
    helix = [(0.05 * math.cos(a), 0.05 * math.sin(a), 0.02 * a) for a in np.linspace(0.0, math.pi, 33)]
    beam = model.add_beam("coil", [fm.smooth(helix)], 16, fm.circular_section(0.002), steel, reference_shape="straight")
    assert np.allclose(beam.position(0.0), helix[0]) and np.allclose(beam.position(beam.length), helix[-1])
    model.add_clamp("root", fm.BeamPoint("coil", 0.0))
    model.add_sensor("tip", "position", fm.BeamPoint("coil", beam.length))
    model.add_strain_sensor("mid", "coil", beam.length / 2, method="curvature")
    start = model.simulate(1e-7, fm.SolverOptions(dt=1e-7)).sensors
    # the helix's r/(r² + c²), as 16 cubic elements interpolate it (0.3 %: (κh)² = 0.04 at a node)
    assert start["mid_curvature"][0] == pytest.approx(0.05 / (0.05**2 + 0.02**2), rel=1e-2)
    # the statics form it from the helix back to its stress-free shape: straight along the clamp's tangent
    equilibrium = model.solve_static().sensors
    tangent = model.assemble().q0[3:6]  # the first node's slope: the curve's unit tangent
    expected = np.array(helix[0]) + beam.length * tangent
    tip = np.array([equilibrium[f"tip_{c}"] for c in "xyz"])
    assert np.linalg.norm(tip - expected) < 1e-6 * beam.length
    assert abs(equilibrium["mid_curvature"]) < 1e-6 * start["mid_curvature"][0]


def test_a_wire_spinning_in_a_turned_plane_moves_as_the_planar_wire_turned():
    # pinned at its first point, no gravity, started as a rigid spin: the centrifugal stretch and the bending waves
    # of the start-up are the planar ones, turned
    turn = np.array([[0.36, 0.48, -0.8], [-0.8, 0.6, 0.0], [0.48, 0.64, 0.6]])  # a rotation (orthonormal, det 1)
    steel = fm.Material(youngs_modulus=2.1e11, density=7850.0, name="steel")
    tips = {}
    for dimension, place, spin in ((2, lambda p: p[:2], 3.0), (3, lambda p: turn @ p, turn @ [0.0, 0.0, 3.0])):
        model = fm.Model(dimension=dimension, gravity=(0.0,) * dimension)
        ends = [place(np.array(p)) for p in ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0))]
        model.add_beam("wire", ends, 8, fm.circular_section(0.002), steel, angular_velocity=spin)
        model.add_pin_to_ground("pivot", fm.BeamPoint("wire", 0.0))
        model.add_sensor("tip", "position", fm.BeamPoint("wire", 1.0))
        result = run(model, 0.5)
        tips[dimension] = np.column_stack([result.sensors[f"tip_{c}"] for c in "xyz"[:dimension]])
    planar = np.column_stack([tips[2], np.zeros(len(tips[2]))])
    assert np.max(np.abs(planar[-1, :2] - (math.cos(1.5), math.sin(1.5)))) < 2e-3  # it turned ωt = 1.5 rad
    assert np.max(np.abs(tips[3] - planar @ turn.T)) < 1e-8


def test_a_spatial_beams_nodes_are_its_positions_and_slopes_in_space():
    # at the start the straight wire along x; at the end the last node is the tip the sensor sees, its slope a unit
    # tangent (the wire barely stretches)
    result = run(swinging_wire(), 0.2)
    nodes = result.beam_nodes("wire")
    assert nodes.shape == (len(result.state_t), 9, 6)
    straight = np.column_stack([np.linspace(0.0, 1.0, 9), np.zeros((9, 2)), np.ones(9), np.zeros((9, 2))])
    assert np.max(np.abs(nodes[0] - straight)) < 1e-15
    assert result.state_t[-1] == result.t[-1]
    assert np.array_equal(nodes[-1, -1, :3], [result.sensors[f"tip_{c}"][-1] for c in "xyz"])
    assert abs(np.linalg.norm(nodes[-1, -1, 3:]) - 1.0) < 1e-4
