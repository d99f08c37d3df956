"""The report of a spatial model: ``flexmbd run`` on a model file of a wire swinging out of its plane with a bob
at its tip writes the page, its figures, summary.json with the keys of the same model in the plane, the fatigue
assessed round the section, the 3D viewer's data equal to the results to their rounding, and the ParaView series at
true z with the spatial fields, read back with meshio; ``write_report`` builds the same page from the directory."""

from __future__ import annotations

import json
import math
import re
from importlib.resources import files
from pathlib import Path

import flexmbd as fm
import meshio
import numpy as np
import pytest
from flexmbd.cli import app
from flexmbd.post.extremes import extreme_fibres
from flexmbd.post.stress import AROUND, largest_stress_angle
from flexmbd.report import figures
from flexmbd.report.report import write_report
from flexmbd.report.viewer import DIGITS
from flexmbd.report.viewer3d import ANGLE_DIGITS, BUNDLE
from typer.testing import CliRunner

FRAMES, POINTS_PER_ELEMENT = 12, 4


def wire_file(dimension: int) -> str:
    """A 0.5 m steel wire of 4 mm pinned at one end, a 50 g bob welded to the other, pushed out of the x–y plane by
    0.3 N along z (in the plane: along y), for 0.05 s with its fatigue assessed; the same file in both dimensions."""
    point = (lambda *c: list(c)) if dimension == 3 else (lambda *c: list(c[:2]))
    force = [0, 0, 0.3] if dimension == 3 else [0, 0.3]
    inertia = "[1e-6, 1e-6, 1e-6]" if dimension == 3 else "1e-6"
    return f"""
title = "wire and bob"
dimension = {dimension}
[material.steel]
youngs_modulus = "210 GPa"
density = 7850
[section.round]
shape = "circular"
diameter = "4 mm"
[beam.wire]
points = [{point(0, 0, 0)}, {point(0.5, 0, 0)}]
elements = 4
material = "steel"
section = "round"
[rigid_body.bob]
mass = "50 g"
inertia = {inertia}
position = {point(0.5, 0, 0)}
[joint.pivot]
type = "pin_to_ground"
at = {{ beam = "wire", arc_length = 0 }}
[joint.hook]
type = "weld"
a = {{ beam = "wire", arc_length = 0.5 }}
b = {{ body = "bob" }}
[load.push]
type = "force"
at = {{ body = "bob" }}
force = {force}
[sensor.tip]
type = "position"
at = {{ beam = "wire", arc_length = 0.5 }}
[sensor.root]
type = "stress"
at = {{ beam = "wire", arc_length = 0.05 }}
fibre = "largest"
[solver]
t_end = 0.05
dt = 1e-3
output_interval = 1e-3
[report]
frames = {FRAMES}
points_per_element = {POINTS_PER_ELEMENT}
modes = 1
[fatigue]
beam = "wire"
sn = "eurocode3:71e6"
"""


def run_file(directory: Path, dimension: int) -> Path:
    """``flexmbd run`` on the wire's model file; its run directory."""
    path = directory / f"wire{dimension}.toml"
    path.write_text(wire_file(dimension), encoding="utf-8")
    out = directory / f"out{dimension}"
    result = CliRunner().invoke(app, ["run", str(path), "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert f"report {out / 'report.html'}" in result.output
    return out


@pytest.fixture(scope="module")
def spatial(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, fm.SimulationResult]:
    """The spatial run's directory and its results read back."""
    out = run_file(tmp_path_factory.mktemp("spatial"), 3)
    return out, fm.read_results(out / "results.h5")[1]


def embedded(page: Path) -> dict:
    """The viewer's data in the page."""
    text = page.read_text(encoding="utf-8")
    found = re.search(r'<script type="application/json" id="viewer-data">(.*?)</script>', text)
    assert found
    return json.loads(found[1])


def step(extent: float, digits: int = DIGITS) -> float:
    """Half the rounding step of the viewer's data: ``digits`` significant digits of the extent."""
    return 0.5 * 10.0 ** (math.ceil(math.log10(extent)) - digits) * (1 + 1e-9)


def test_a_spatial_run_writes_the_figures_in_three_projections_and_the_3d_viewer(spatial) -> None:
    out, _ = spatial
    page = (out / "report.html").read_text(encoding="utf-8")
    for name in ("deformed_shapes", "stress_along", "stress_max_deformation", "stress_mesh_error", "fatigue_damage"):
        assert (out / "figures" / f"{name}.png").is_file(), name
    assert "projected on the x–y, x–z and z–y planes" in page
    assert "solid: largest, dashed: smallest around the section" in page
    assert '<canvas id="viewer3d"' in page and 'id="viewer-plot"' not in page  # the 3D viewer, not the SVG one
    bundle = files("flexmbd.report").joinpath("vendor", BUNDLE).read_text(encoding="utf-8")
    assert bundle in page  # three.js is in the page, nothing is loaded from elsewhere
    assert not re.search(r"<script[^>]+src=|<link[^>]+href=", page)


def test_a_spatial_summary_has_the_keys_of_the_planar_one(spatial, tmp_path) -> None:
    out, _ = spatial
    planar = json.loads((run_file(tmp_path, 2) / "summary.json").read_text())
    summary = json.loads((out / "summary.json").read_text())

    def keys(value: object, prefix: str = "") -> set[str]:
        if not isinstance(value, dict):
            return set()
        return {f"{prefix}{k}" for k in value} | {n for k, v in value.items() for n in keys(v, f"{prefix}{k}.")}

    assert keys(summary) == keys(planar) | {"max_tip_deflection.tip_z"}  # the tip's third coordinate
    assert summary["max_tip_deflection"]["columns"] == ["tip_x", "tip_y", "tip_z"]


def test_the_spatial_fatigue_and_largest_stress_are_sought_round_the_section(spatial) -> None:
    """The hot spot names its angle round the section, as ``assess_beam`` over ``AROUND`` finds it, and the
    largest |σ| is that of every fibre round the section."""
    out, result = spatial
    summary = json.loads((out / "summary.json").read_text())
    assessment = fm.fatigue.assess_beam(
        result, "wire", fm.fatigue.parse_sn_curve("eurocode3:71e6"), points_per_element=POINTS_PER_ELEMENT
    )
    assert summary["fatigue"]["fibre"] == assessment.worst.fibre and assessment.worst.fibre.startswith("φ = ")
    around = result.stress_along("wire", POINTS_PER_ELEMENT, AROUND).stress
    assert summary["max_stress"]["abs_stress"] == float(np.abs(around).max())


def test_the_extremes_round_the_section_bound_the_stress_at_every_angle(spatial) -> None:
    """The largest and smallest stress around the round section, N/A ± |M|r/I, against the stress at fibres every
    15°: none is beyond them, and the nearest of them is within 1 − cos 7.5° of the bending amplitude |M|r/I."""
    _, result = spatial
    extremes = extreme_fibres(result, "wire", POINTS_PER_ELEMENT).stress
    around = result.stress_along("wire", POINTS_PER_ELEMENT, AROUND).stress
    amplitude = (extremes[..., 0] - extremes[..., 1]) / 2
    gap = 1 - math.cos(math.radians(7.5))
    slack = 1e-12 * np.abs(extremes).max()
    assert np.all(around.max(axis=-1) <= extremes[..., 0] + slack)
    assert np.all(around.min(axis=-1) >= extremes[..., 1] - slack)
    assert np.all(extremes[..., 0] - around.max(axis=-1) <= gap * amplitude + slack)
    assert np.all(around.min(axis=-1) - extremes[..., 1] <= gap * amplitude + slack)


def test_the_3d_viewer_data_are_the_results_to_their_rounding(spatial) -> None:
    """Positions to ``DIGITS`` digits of the scene's size, σ_max to ``DIGITS`` digits of the scale, and the angle
    to ``ANGLE_DIGITS`` digits of π; the stress at the fibre of that angle is the largest (to what the rounding of
    the angle leaves: |M|r/I (1 − cos δ) ≤ |M|r/I δ for a step δ)."""
    out, result = spatial
    data = embedded(out / "report.html")
    outputs = figures.evenly_spaced_outputs(result, FRAMES)
    assert data["t"] == pytest.approx(result.state_t[outputs].tolist(), abs=1e-9)
    (beam,) = data["beams"]
    points, r = result.centre_line("wire", POINTS_PER_ELEMENT)
    assert np.max(np.abs(np.array(beam["s"]) - points.arc_length)) <= step(points.arc_length.max())
    assert np.max(np.abs(np.array(beam["r"]) - r[outputs].reshape(len(outputs), -1))) <= step(data["size"])
    table = result.stress_along("wire", POINTS_PER_ELEMENT, ("largest",))
    largest = table.stress[outputs, :, 0]
    assert np.max(np.abs(np.array(beam["sigma"]) - largest)) <= step(data["scale"])
    assert abs(data["scale"] - np.abs(largest).max()) <= step(data["scale"])
    phi = np.array(beam["phi"])
    k = len(outputs) - 1
    at = result.stress_along("wire", POINTS_PER_ELEMENT, tuple({"angle": float(a)} for a in phi[k])).stress
    bending = (largest[k] - extreme_fibres(result, "wire", POINTS_PER_ELEMENT).stress[outputs[k], :, 1]) / 2
    slack = 1e-12 * data["scale"]
    assert np.all(np.abs(np.diagonal(at[outputs[k]]) - largest[k]) <= bending * step(math.pi, ANGLE_DIGITS) + slack)
    (bob,) = data["bodies"]
    state = result.body("bob")[outputs]
    assert np.max(np.abs(np.array(bob["r"]) - state[:, :3])) <= step(data["size"])
    assert np.max(np.abs(np.array(bob["p"]) - state[:, 3:])) <= step(1.0)
    assert data["up"] == [0, 1, 0]  # against gravity, −y


def test_the_paraview_series_of_a_spatial_beam_has_true_z_and_its_fields(spatial) -> None:
    out, result = spatial
    i = len(result.state_t) - 1
    mesh = meshio.read(out / "paraview" / f"beams_{i:06d}.vtu")
    _, r = result.centre_line("wire", POINTS_PER_ELEMENT)
    np.testing.assert_allclose(mesh.points, r[i], rtol=0, atol=1e-15)
    assert np.abs(mesh.points[:, 2]).max() > 1e-3  # it left the x–y plane
    np.testing.assert_allclose(mesh.point_data["displacement"], r[i] - r[0], rtol=0, atol=1e-15)
    table = result.stress_along("wire", POINTS_PER_ELEMENT, ("largest",))
    forces = result.section_forces("wire", table.points.arc_length)
    expected = {
        "stress_largest": table.stress[i, :, 0],
        "stress_smallest": extreme_fibres(result, "wire", POINTS_PER_ELEMENT).stress[i, :, 1],
        "bending_moment_y": table.bending_moment_y[i],
        "bending_moment_z": table.bending_moment[i],
        "curvature_y": table.curvature_y[i],
        "curvature_z": table.curvature[i],
        "largest_stress_angle": largest_stress_angle(table)[i],
        "shear_force_z": forces.shear_force_z[i],
        "torque": forces.torque[i],
        "axial_force": table.axial_force[i],
    }
    for name, values in expected.items():
        np.testing.assert_array_equal(mesh.point_data[name], values, err_msg=name)
    assert "stress_top" not in mesh.point_data  # the planar fields are a planar beam's


def test_write_report_builds_the_same_page_from_the_run_directory(spatial, tmp_path) -> None:
    out, _ = spatial
    copy = tmp_path / "again"
    copy.mkdir()
    for name in ("results.h5", "run.json", "model.toml"):
        (copy / name).write_bytes((out / name).read_bytes())
    page = write_report(copy)
    assert embedded(page) == embedded(out / "report.html")
    assert json.loads((copy / "summary.json").read_text()) == json.loads((out / "summary.json").read_text())
