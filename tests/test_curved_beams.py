"""Curved beams and stress-free shapes through the API and model files: arcs and smooth curves in a beam's path,
``reference_shape``, the ``[static]`` table of a run from equilibrium. Their numerics are the core's and are tested
there (``system::tests::curved_beams``, ``geometry::tests``); here, that the API and files reach them and report
their mistakes. Each test is named after what it keeps."""

from __future__ import annotations

import math
from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.io.model_file import load_model_file

FLAT = fm.rectangular_section(0.01, 1e-3)
STEEL = fm.Material(youngs_modulus=210e9, density=7850.0)
U_LOOP = [(-0.3, 0.0), fm.arc((0.0, 0.05), 0.05, -math.pi / 2, math.pi / 2), (-0.3, 0.1)]

U_FILE = """
gravity = [0.0, 0.0]
[material.steel]
youngs_modulus = "210 GPa"
density = "7850 kg/m^3"
[section.flat]
shape = "rectangular"
width = "10 mm"
height = "1 mm"
[beam.cable]
points = [
    ["-300 mm", 0.0],
    {{ centre = [0.0, "50 mm"], radius = "{radius}", start_angle = "-90 deg", end_angle = "90 deg" }},
    ["-300 mm", "100 mm"],
]
elements = 40
section = "flat"
material = "steel"
reference_shape = "straight"
[joint.lower]
type = "clamp"
at = {{ beam = "cable", arc_length = 0.0 }}
[joint.upper]
type = "clamp"
at = {{ beam = "cable", arc_length = "{length} m" }}
{static}
[solver]
t_end = "1 ms"
dt = "0.5 ms"
start = "static"
"""


def u_file(tmp_path: Path, radius: str = "50 mm", static: str = "") -> Path:
    path = tmp_path / "u.toml"
    path.write_text(U_FILE.format(radius=radius, length=0.6 + 0.05 * math.pi, static=static))
    return path


def test_a_line_tangent_to_an_arc_makes_one_smooth_beam_without_corner_welds() -> None:
    """A curved beam was a polyline whose corners were welds: three rows and a node of their own at each."""
    model = fm.Model(gravity=(0.0, 0.0))
    cable = model.add_beam("cable", U_LOOP, 40, FLAT, STEEL)
    assert cable.length == pytest.approx(0.6 + 0.05 * math.pi, rel=1e-15)
    assert [n for _, _, n in cable.segments] == [16, 8, 16]
    assert model.assemble().ncon == 0 and model.assemble().ndof == 4 * 41
    assert cable.position(0.3 + 0.025 * math.pi) == pytest.approx((0.05, 0.05), abs=1e-9)


def test_a_file_writes_the_apis_arc_in_its_own_units(tmp_path: Path) -> None:
    loaded = load_model_file(u_file(tmp_path))
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_beam("cable", U_LOOP, 40, FLAT, STEEL, reference_shape="straight")
    beam = loaded.build().to_dict()["description"]["beams"][0]
    arc = beam["points"][1]
    assert arc["centre"] == pytest.approx([0.0, 0.05]) and arc["radius"] == pytest.approx(0.05)
    assert (arc["start_angle"], arc["end_angle"]) == pytest.approx((-math.pi / 2, math.pi / 2))
    assert beam["reference_shape"] == "straight"
    assert {k: v for k, v in beam.items() if k not in ("points", "material")} == {
        k: v for k, v in model.to_dict()["description"]["beams"][0].items() if k not in ("points", "material")
    }


def test_a_bad_arc_in_a_file_is_located_at_its_field(tmp_path: Path) -> None:
    with pytest.raises(fm.ModelFileError, match=r"field 'beam\.cable\.points\.1\.radius': -0\.05 m is not allowed"):
        load_model_file(u_file(tmp_path, radius="-50 mm")).build()


def test_a_straight_reference_shape_with_a_corner_is_refused_naming_the_corner() -> None:
    model = fm.Model()
    with pytest.raises(fm.ModelError, match=r"reference_shape.*turns by 90\.0000° at s = 1 m"):
        model.add_beam("L", [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)], 4, FLAT, STEEL, reference_shape="straight")


def test_a_straight_strip_closed_into_a_circle_has_m_ei_over_r_through_the_api() -> None:
    radius = 0.2
    model = fm.Model(gravity=(0.0, 0.0))
    strip = model.add_beam(
        "strip",
        [fm.arc((0.0, radius), radius, -math.pi / 2, 1.5 * math.pi)],
        32,
        FLAT,
        STEEL,
        reference_shape="straight",
    )
    model.add_clamp("start", fm.BeamPoint("strip", 0.0))
    model.add_clamp("end", fm.BeamPoint("strip", strip.length))
    rest = model.solve_static()
    arc_lengths = np.linspace(0.0, strip.length, 97)
    moment = rest.section_forces("strip", arc_lengths).bending_moment
    assert np.abs(moment / (STEEL.youngs_modulus * FLAT.second_moment / radius) - 1).max() < 1e-3


def test_the_static_table_sets_the_static_solve_of_a_run_from_equilibrium(tmp_path: Path) -> None:
    """A file's static solve took the default options, which a cable pressed onto its guides needs more than."""
    result = load_model_file(u_file(tmp_path)).simulate()
    assert result.initial is not None and result.initial.load_increments >= 1
    with pytest.raises(fm.SolverError, match="within 1 iterations"):
        load_model_file(u_file(tmp_path, static="[static]\nmax_iterations = 1\nmin_load_increment = 0.5")).simulate()


def test_a_file_grades_a_mesh_with_one_count_per_segment(tmp_path: Path) -> None:
    text = u_file(tmp_path).read_text().replace("elements = 40", "elements = [10, 20, 10]")
    graded = tmp_path / "graded.toml"
    graded.write_text(text)
    cable = load_model_file(graded).build().beams["cable"]
    assert [n for _, _, n in cable.segments] == [10, 20, 10] and cable.elements == 40
    with pytest.raises(fm.ModelFileError, match=r"field 'beam\.cable\.elements': 2 counts given; the path has 3"):
        load_model_file(graded, ["beam.cable.elements=[10, 20]"]).build()
