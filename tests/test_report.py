"""Figures, animation, ParaView series and the HTML report, on a short run of the seed model written to a run
directory as the job runner lays it out (docs/report.md), with a mesh study, fatigue settings and a failed run.

References: the centre line against the exact circle of a beam under a tip moment and against the reference
polyline; key numbers recomputed here from the stored state and sensors; natural frequencies against the
Euler–Bernoulli characteristic equation; the report rendered in headless Chromium."""

from __future__ import annotations

import json
import math
import shutil
import warnings
import xml.etree.ElementTree as ET
from pathlib import Path

import flexmbd as fm
import meshio
import numpy as np
import pytest
from conftest import (
    SEED_BEAM_MASS,
    SEED_E,
    SEED_LENGTH,
    SEED_TIP_INERTIA,
    SEED_TIP_MASS,
    cantilever,
    clamped_free_frequencies,
    seed_section,
    steel,
)
from flexmbd.examples import SEED_SECOND_MOMENT, seed_model
from flexmbd.io.model_file import load_model_file
from flexmbd.io.paraview import write_vtk_series
from flexmbd.report import figures, summary
from flexmbd.report.report import write_report
from PIL import Image

EXAMPLES = Path(__file__).parent.parent / "examples"

OPTIONS = fm.SolverOptions(dt=1e-3, rho_inf=0.9, output_interval=5e-3, record_state=True)
T_END = 0.5  # s
FATIGUE_FROM = 0.1  # s: the fatigue window starts here
ELEMENTS = 4
POINTS_PER_ELEMENT = 5
FRAMES = 40
MODES = 3
SIMULATION_FIGURES = 9  # Fig. 5, 6, 8, 9, 10, mesh-error indicator, energy balance, constraint drift, steps
FATIGUE_FIGURES = 3  # damage along the beam, rainflow histogram, range–mean matrix


def seed_with_stress_sensors(elements: int) -> fm.Model:
    """The seed model with the stress sensors of the paper's Fig. 8 (middle of the first element, y = ±0.5 mm)."""
    model = seed_model(elements)
    middle = 0.5 * SEED_LENGTH / elements
    model.add_stress_sensor("sigma_e1_mid_top", "FB", middle, "top")
    model.add_stress_sensor("sigma_e1_mid_bottom", "FB", middle, "bottom")
    return model


def run_json(status: str = "completed", message: str = "", **extra: object) -> dict:
    """run.json as the job runner writes it (format flexmbd-run version 1)."""
    return {
        "format": "flexmbd-run",
        "version": 1,
        "model_file": "examples/seed/seed.toml",
        "title": "Seed wire <0.5 s> & tip body",
        "description": "The paper's example, shortened for the test.",
        "assumptions": ["L = 0.4 m", "E = 207 GPa"],
        "overrides": [f"beam.elements={ELEMENTS}"],
        "status": status,
        "message": message,
        "wall_time": 1.5,
        "t_end": T_END,
        "report": {
            "times": [0.1, 0.2, 0.3],
            "points_per_element": POINTS_PER_ELEMENT,
            "frames": FRAMES,
            "modes": MODES,
        },
        "mesh_study": None,
        "fatigue": None,
        **extra,
    }


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A completed run with a mesh study of 2 and 4 elements and a fatigue assessment, report written."""
    d = tmp_path_factory.mktemp("run")
    (d / "mesh_study").mkdir()
    result = seed_with_stress_sensors(ELEMENTS).simulate(T_END, OPTIONS, results_file=d / "results.h5")
    result.to_csv(d / "sensors.csv")
    (d / "model.toml").write_text('title = "seed"\n')
    runs = []
    for n in (2, ELEMENTS):
        name = f"mesh_study/elements_{n}.h5"
        seed_with_stress_sensors(n).simulate(T_END, OPTIONS, results_file=d / name)
        runs.append({"elements": n, "results": name, "status": "completed", "message": ""})
    study = {"beam": "FB", "sensor": "tip_y", "runs": runs}
    fatigue = {"beam": "FB", "sn": "eurocode3:71e6", "mean_stress": None, "t_start": FATIGUE_FROM, "t_end": None}
    (d / "run.json").write_text(json.dumps(run_json(mesh_study=study, fatigue=fatigue)))
    write_report(d)
    return d


@pytest.fixture(scope="module")
def failed_run_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A run that fails at t = 0.2 s (a 10 kN kick at the tip, no step reduction allowed), report written."""
    d = tmp_path_factory.mktemp("failed")
    model = seed_with_stress_sensors(ELEMENTS)
    model.add_force(
        "kick", fm.BeamPoint("FB", SEED_LENGTH), (0.0, 1e4), function=fm.Tabulated([0, 0.2, 0.201], [0, 0, 1])
    )
    options = fm.SolverOptions(dt=1e-3, rho_inf=0.9, output_interval=5e-3, record_state=True, min_step=1e-3)
    with pytest.raises(fm.SolverError) as failure:
        model.simulate(T_END, options, results_file=d / "results.h5")
    (d / "run.json").write_text(json.dumps(run_json("failed", str(failure.value))))
    write_report(d)
    return d


@pytest.fixture(scope="module")
def stored(run_dir: Path) -> tuple[fm.Model, fm.SimulationResult]:
    return fm.read_results(run_dir / "results.h5")


# --- centre line ------------------------------------------------------------------------------------------------
def test_centre_line_of_a_beam_under_a_tip_moment_is_the_exact_circle() -> None:
    """M = EI·π/(2L) bends the beam into a quarter circle of radius R = 2L/π about (0, R). The cubic shape between
    the nodes must lie on it far closer than the chords between nodes, which miss it by R(1 − cos(π/32)) = 4.8e-3 R
    at mid-element."""
    length, n = SEED_LENGTH, 8
    model = cantilever(length, n, seed_section(), steel(youngs_modulus=SEED_E))
    bending_stiffness = SEED_E * SEED_SECOND_MOMENT
    model.add_moment("moment", fm.BeamPoint("beam", length), bending_stiffness * math.pi / (2 * length))
    static = model.solve_static(fm.StaticOptions(load_steps=4))
    points, xy = static.centre_line("beam", 9)
    radius = 2 * length / math.pi
    error = np.abs(np.hypot(xy[0, :, 0], xy[0, :, 1] - radius) - radius) / radius
    assert error.max() < 5e-5
    assert len(points.element) == 9 * n and xy.shape == (1, 9 * n, 2)


def test_centre_line_of_a_polyline_beam_at_rest_is_the_polyline() -> None:
    """An L-shaped beam (two segments joined at a corner) at rest: the centre line is its reference polyline."""
    model = fm.Model(gravity=(0.0, 0.0))
    beam = model.add_beam("L", [(0.0, 0.0), (0.3, 0.0), (0.3, 0.2)], 5, seed_section(), steel())
    model.add_clamp("clamp", fm.BeamPoint("L", 0.0))
    points, xy = model.solve_static().centre_line("L", 4)
    expected = np.array([beam.position(s) for s in points.arc_length])
    # points at the corner belong to the segment before it in beam.position; both sides are at the corner
    np.testing.assert_allclose(xy[0], expected, atol=1e-12)


# --- figures ------------------------------------------------------------------------------------------------------
def test_every_figure_is_a_png_of_sensible_size(run_dir: Path) -> None:
    pngs = sorted((run_dir / "figures").glob("*.png"))
    assert len(pngs) == SIMULATION_FIGURES + FATIGUE_FIGURES
    for path in pngs:
        with Image.open(path) as image:
            image.verify()
        with Image.open(path) as image:
            assert image.format == "PNG"
            assert image.width >= 500 and image.height >= 400, path.name


def test_animation_has_one_frame_per_chosen_output(run_dir: Path, stored: tuple) -> None:
    _, result = stored
    with Image.open(run_dir / "figures" / "motion.gif") as gif:
        assert gif.format == "GIF"
        assert gif.n_frames == min(FRAMES, len(result.t)) > 1


def test_maximum_deformation_is_the_largest_node_displacement(stored: tuple) -> None:
    _, result = stored
    nodes = result.beam_nodes("FB")[..., :2]
    largest = np.linalg.norm(nodes - nodes[0], axis=-1).max(axis=1)
    np.testing.assert_array_equal(figures.largest_node_displacement(result), largest)
    assert figures.max_deformation_index(result) == int(np.argmax(largest))


def test_stress_sensor_figure_needs_stress_sensors(tmp_path: Path) -> None:
    result = seed_model(2).simulate(0.01, OPTIONS)
    with pytest.raises(ValueError, match="no stress sensors"):
        figures.stress_sensor_history(result, tmp_path / "x.png")


# --- ParaView -----------------------------------------------------------------------------------------------------
def test_vtk_series_reads_back_with_the_stresses_and_times(run_dir: Path, stored: tuple) -> None:
    _, result = stored
    pvd = run_dir / "paraview" / "beams.pvd"
    datasets = ET.parse(pvd).getroot().find("Collection").findall("DataSet")
    assert [float(d.get("timestep")) for d in datasets] == list(result.t)
    table = result.stress_along("FB", POINTS_PER_ELEMENT, ("top", "bottom"))
    nodes = result.beam_nodes("FB")
    start = meshio.read(pvd.parent / datasets[0].get("file")).points
    for i in (0, len(result.t) // 2, len(result.t) - 1):
        mesh = meshio.read(pvd.parent / datasets[i].get("file"))
        data = mesh.point_data
        np.testing.assert_array_equal(data["stress_top"], table.stress[i, :, 0])
        np.testing.assert_array_equal(data["stress_bottom"], table.stress[i, :, 1])
        np.testing.assert_array_equal(data["axial_strain"], table.strain[i])
        np.testing.assert_array_equal(data["curvature"], table.curvature[i])
        np.testing.assert_array_equal(data["axial_force"], table.axial_force[i])
        np.testing.assert_array_equal(data["bending_moment"], table.bending_moment[i])
        # element ends are the nodes; the displacement is measured from the first output
        ends = mesh.points[::POINTS_PER_ELEMENT, :2]
        np.testing.assert_allclose(ends, nodes[i, :-1, :2], atol=1e-15)
        np.testing.assert_allclose(mesh.points[-1, :2], nodes[i, -1, :2], atol=1e-15)
        np.testing.assert_allclose(data["displacement"], mesh.points - start, atol=1e-15)
        assert mesh.cells_dict["line"].shape == (ELEMENTS * (POINTS_PER_ELEMENT - 1), 2)


def test_vtk_series_with_a_stride_lists_every_stride_th_output(stored: tuple, tmp_path: Path) -> None:
    _, result = stored
    pvd = write_vtk_series(result, tmp_path, points_per_element=3, stride=7)
    datasets = ET.parse(pvd).getroot().find("Collection").findall("DataSet")
    assert [float(d.get("timestep")) for d in datasets] == list(result.t[::7])
    assert all((tmp_path / d.get("file")).exists() for d in datasets)
    assert len(list(tmp_path.glob("*.vtu"))) == len(datasets)
    # each file holds its own output's values (only the written outputs are evaluated)
    table = result.stress_along("FB", 3, ("top", "bottom"))
    for k in (1, len(datasets) - 1):
        data = meshio.read(tmp_path / datasets[k].get("file")).point_data
        np.testing.assert_array_equal(data["stress_top"], table.stress[7 * k, :, 0])
        np.testing.assert_array_equal(data["axial_force"], table.axial_force[7 * k])


# --- summary.json -------------------------------------------------------------------------------------------------
def test_summary_numbers_equal_values_recomputed_from_the_results(run_dir: Path, stored: tuple) -> None:
    _, result = stored
    summary = json.loads((run_dir / "summary.json").read_text())
    assert summary["status"] == "completed" and summary["outputs"] == len(result.t)
    assert (summary["ndof"], summary["ncon"]) == (4 * (ELEMENTS + 1) + 3, 6)  # ANCF nodes + body; clamp + weld

    table = result.stress_along("FB", POINTS_PER_ELEMENT, ("top", "bottom"))
    stress = table.stress
    it, ip, jf = np.unravel_index(np.argmax(np.abs(stress)), stress.shape)
    assert summary["max_stress"]["abs_stress"] == np.abs(stress).max()
    assert summary["max_stress"]["time"] == result.t[it]
    assert summary["max_stress"]["arc_length"] == table.points.arc_length[ip]
    assert summary["max_stress"]["fibre"] == ("top", "bottom")[jf]

    tip_y = np.loadtxt(run_dir / "sensors.csv", delimiter=",", skiprows=2)[:, 1 + list(result.sensors).index("tip_y")]
    k = np.argmax(np.abs(tip_y - tip_y[0]))
    assert summary["max_tip_deflection"]["change"] == abs(tip_y[k] - tip_y[0])
    assert summary["max_tip_deflection"]["time"] == result.t[k]

    exact = clamped_free_frequencies(
        MODES,
        length=SEED_LENGTH,
        bending_stiffness=SEED_E * SEED_SECOND_MOMENT,
        mass_per_length=SEED_BEAM_MASS / SEED_LENGTH,
        tip_mass=SEED_TIP_MASS,
        tip_inertia=SEED_TIP_INERTIA,
    )
    np.testing.assert_allclose(summary["natural_frequencies"], exact, rtol=3e-3)

    assert [r["elements"] for r in summary["mesh_study"]] == [2, ELEMENTS]
    assert summary["mesh_study"][1]["change"] == summary["max_tip_deflection"]["change"]
    fatigue = summary["fatigue"]
    assert fatigue["worst_damage_per_repeat"] > 0
    assert fatigue["life_repeats"] == pytest.approx(1.0 / fatigue["worst_damage_per_repeat"])
    # the start-up is left out: one repeat is the window from FATIGUE_FROM to the end, and the report says so
    assert fatigue["window_s"] == pytest.approx([FATIGUE_FROM, T_END])
    assert fatigue["life_hours"] == pytest.approx(fatigue["life_repeats"] * (T_END - FATIGUE_FROM) / 3600.0)
    assert f"from t = {FATIGUE_FROM:g} s to {T_END:g} s" in (run_dir / "report.html").read_text()


def test_failed_run_reports_its_status_and_partial_results(failed_run_dir: Path) -> None:
    summary = json.loads((failed_run_dir / "summary.json").read_text())
    assert summary["status"] == "failed" and "Newton" in summary["message"]
    assert summary["t_last"] == pytest.approx(0.2)
    assert summary["mesh_study"] is None and summary["fatigue"] is None
    html = (failed_run_dir / "report.html").read_text()
    assert "Run failed" in html and "partial results" in html and "Mesh study" not in html


def test_run_that_failed_at_its_first_step_is_reported_from_its_initial_state(tmp_path: Path) -> None:
    """One output only (t = 0), no report settings in run.json: every figure is still drawn, without warnings."""
    model = seed_with_stress_sensors(ELEMENTS)
    model.add_force("push", fm.BeamPoint("FB", SEED_LENGTH), (0.0, 1e5))
    with pytest.raises(fm.SolverError) as failure:
        model.simulate(T_END, fm.SolverOptions(dt=1e-3, min_step=1e-3), results_file=tmp_path / "results.h5")
    fatigue = {"beam": "FB", "sn": "eurocode3:71e6", "mean_stress": "none"}
    (tmp_path / "run.json").write_text(json.dumps(run_json("failed", str(failure.value), report=None, fatigue=fatigue)))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        html = write_report(tmp_path).read_text()
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["outputs"] == 1 and summary["t_last"] == 0.0
    assert summary["max_deformation"]["node_displacement"] == 0.0
    assert html.count("<img ") == SIMULATION_FIGURES + FATIGUE_FIGURES


def test_report_of_a_model_with_every_kind_of_item(tmp_path: Path) -> None:
    """The model file that uses every item (three beams, one with a corner, bodies, all joints, loads, springs,
    sensors): every joint, load and spring is listed, and the ParaView points are every beam's evaluation points."""
    model = load_model_file(Path(__file__).parent / "model_files" / "all_items.toml").build()
    # dt = 2.5e-4 s resolves the strip's impacts on its stop (k = 1e8 N/m²); at 5e-4 s the run warns that they
    # are under-resolved, rejects a fifth of its steps there, and whether the halvings get through depends on
    # round-off
    result = model.simulate(
        0.05, fm.SolverOptions(dt=2.5e-4, output_interval=5e-3), results_file=tmp_path / "results.h5"
    )
    (tmp_path / "run.json").write_text(json.dumps(run_json()))
    html = write_report(tmp_path).read_text()
    spec = model.to_spec()
    for item in (*spec["joints"], *spec["loads"], *spec["springs"], *spec["contacts"], *spec["sensors"]):
        assert f"<td>{item['name']}</td>" in html
    assert html.count("<img ") == SIMULATION_FIGURES + 1  # and the contact forces
    mesh = meshio.read(tmp_path / "paraview" / f"beams_{len(result.t) - 1:06d}.vtu")
    assert len(mesh.points) == POINTS_PER_ELEMENT * sum(b.elements for b in model.beams.values())


# --- the page in a browser ----------------------------------------------------------------------------------------
def open_in_chromium(page: Path) -> dict:
    """Loads the page in headless Chromium and returns what JavaScript sees of it."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    for program in ("/usr/bin/chromium", "/usr/bin/chromedriver"):
        if shutil.which(program) is None:
            pytest.fail(
                f"{program} is missing: install the Debian packages chromium and chromium-driver (.ci/run does)"
            )
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1200,900"):
        options.add_argument(argument)
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    try:
        driver.get(page.resolve().as_uri())
        return driver.execute_script(
            """
            const images = Array.from(document.images);
            return {
                title: document.title,
                headline: document.getElementById('headline').textContent,
                images: images.length,
                loaded: images.filter(i => i.complete && i.naturalWidth > 0).length,
                embedded: images.filter(i => i.src.startsWith('data:image/')).length,
                external: document.querySelectorAll('script[src], link, iframe, object, embed').length,
                status: document.getElementById('status').textContent,
            };
            """
        )
    finally:
        driver.quit()


@pytest.mark.parametrize(
    ("which", "expected_images", "status"),
    [
        ("run_dir", SIMULATION_FIGURES + FATIGUE_FIGURES, "Run completed"),
        ("failed_run_dir", SIMULATION_FIGURES, "Run failed"),
    ],
)
def test_report_renders_in_headless_chromium_with_every_image_loaded(
    which: str, expected_images: int, status: str, request: pytest.FixtureRequest
) -> None:
    page = request.getfixturevalue(which) / "report.html"
    seen = open_in_chromium(page)
    title = run_json()["title"]
    assert seen["title"] == title and seen["headline"] == title
    assert seen["images"] == expected_images
    assert seen["loaded"] == expected_images
    assert seen["embedded"] == expected_images
    assert seen["external"] == 0
    assert seen["status"].startswith(status)


def test_captions_name_the_model_and_not_the_paper(run_dir: Path) -> None:
    """A user's model is not the paper's example: its captions name it; only the paper's example (its title,
    ``SEED_TITLE``) refers to the paper's figures (tests/test_cli.py)."""
    page = (run_dir / "report.html").read_text(encoding="utf-8")
    assert "paper Fig." not in page
    assert "Deformed shapes of Seed wire &lt;0.5 s&gt; &amp; tip body" in page


def test_a_long_run_s_paraview_series_stays_small_and_the_report_says_so(tmp_path: Path) -> None:
    """Without paraview_stride the series holds at most PARAVIEW_FILES outputs: 501 outputs give one in 3 (167
    files); the report and summary.json say which, and that it was chosen for size."""
    seed_model(2).simulate(0.5, fm.SolverOptions(dt=1e-3), results_file=tmp_path / "results.h5")
    report = {"times": None, "points_per_element": 3, "frames": 2, "modes": 0, "stress_method": "equilibrium"}
    (tmp_path / "run.json").write_text(json.dumps(run_json(report=report)))
    write_report(tmp_path)
    assert json.loads((tmp_path / "summary.json").read_text())["paraview"] == {
        "stride": 3,
        "files": 167,
        "chosen": False,
    }
    assert len(list((tmp_path / "paraview").glob("*.vtu"))) == 167
    page = (tmp_path / "report.html").read_text(encoding="utf-8")
    assert "ParaView series: one output in 3, 167 files" in page
    assert "<td>501, at every step (the default, which keeps every peak of the stress history" in page
    assert "<td>full states kept</td><td>501, at every output</td>" in page


def test_a_small_deflection_is_drawn_stretched_and_a_large_one_to_scale(tmp_path: Path) -> None:
    """A 0.5 m cantilever deflecting by 20 mm is not drawn to scale (equal axes would show a flat line); the seed
    wire's swing is."""
    flat = np.column_stack([np.linspace(0.0, 0.5, 20), np.linspace(0.0, -0.02, 20) ** 2 / 0.02])
    assert not figures.drawn_to_scale(flat)
    result = seed_model(2).simulate(0.3, fm.SolverOptions(dt=1e-3))
    _, xy = result.centre_line("FB", 4)
    assert figures.drawn_to_scale(xy.reshape(-1, 2))
    assert figures.deformed_shapes(result, tmp_path / "shapes.png").stat().st_size > 10_000


def test_the_damage_figure_shows_the_decades_that_matter(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The damage axis ran down to 1e-50 (the least damaged point), squeezing the hot spots into its top; it now
    spans six decades below the largest damage."""
    import dataclasses

    import matplotlib.axes

    result = seed_model(4).simulate(0.05, fm.SolverOptions(dt=1e-3))
    assessed = fm.fatigue.assess_beam(result, "FB", fm.fatigue.SNCurve.eurocode3(71e6))
    points = len(assessed.arc_length)  # damage from 1e-50 at the free end to 1e-3 at the clamp
    assessed = dataclasses.replace(assessed, damage=np.repeat(np.geomspace(1e-3, 1e-50, points)[:, None], 2, axis=1))
    limits: list[tuple[float, float]] = []
    set_ylim = matplotlib.axes.Axes.set_ylim
    monkeypatch.setattr(matplotlib.axes.Axes, "set_ylim", lambda ax, *a, **k: limits.append(a) or set_ylim(ax, *a, **k))
    figures.fatigue_damage_along(assessed, tmp_path / "damage.png")
    assert (1e-3 * 1e-6, 1e-3 * 2.0) in limits


def test_the_mesh_error_indicator_comes_with_its_advice() -> None:
    """The report gave the mesh-error indicator (8.8 %) without saying what to do; it now names the elements above
    5 % of the beam's largest stress to refine, or says that the mesh resolves the stress."""
    from flexmbd.report.html import _refine
    from flexmbd.report.summary import mesh_error

    assert _refine([0, 1, 2, 5]) == "refine elements 0–2, 5 (above 5 % of max |σ|), e.g. twice as many elements there"
    assert _refine([]) == "every element below 5 % of max |σ|: the mesh resolves the stress"
    coarse = mesh_error(seed_model(2).simulate(0.2, fm.SolverOptions(dt=1e-3)), 5)["FB"]
    fine = mesh_error(seed_model(16).simulate(0.2, fm.SolverOptions(dt=1e-3)), 5)["FB"]
    assert coarse["relative"] > 0.05 and coarse["refine"] and coarse["element"] in coarse["refine"]
    assert fine["relative"] < coarse["relative"]


def test_the_tip_deflection_says_what_it_is_measured_from() -> None:
    """A user's "maximum tip deflection 0.70 m" was the prescribed carriage travel: a position sensor on a driven
    part measures the drive's motion too. The key number now says so, and takes a sensor relative to a base first."""
    from flexmbd.report.summary import deflection_basis, deflection_columns

    model = fm.Model(gravity=(0.0, 0.0))
    steel = fm.Material(youngs_modulus=2.1e11, density=7850.0)
    model.add_beam("arm", [(0.0, 0.0), (0.3, 0.0)], 4, fm.rectangular_section(0.02, 0.002), steel)
    model.add_rigid_body("carriage", mass=1.0, inertia=1e-3, position=(0.0, 0.0))
    model.add_prescribed_motion("stroke", "carriage", x=fm.Expression("0.1*t"), y=fm.Constant(0.0))
    model.add_weld("grip", fm.BeamPoint("arm", 0.0), fm.BodyPoint("carriage"))
    model.add_sensor("tip", "position", fm.BeamPoint("arm", 0.3))
    columns = deflection_columns(model, {})
    assert columns == ["tip_x", "tip_y"]
    assert deflection_basis(model, columns).startswith("absolute: with the prescribed motion of stroke.x, stroke.y")
    model.add_sensor("tip_on_carriage", "position", fm.BeamPoint("arm", 0.3), relative_to=fm.BodyPoint("carriage"))
    columns = deflection_columns(model, {})
    assert columns == ["tip_on_carriage_x", "tip_on_carriage_y"]
    assert deflection_basis(model, columns) == "relative to carriage at local (0, 0) m"


def test_a_run_read_back_solves_its_static_start_as_its_static_table_says(tmp_path: Path) -> None:
    """The report's modes of a run started from its static equilibrium are about that equilibrium; for a run read
    back from its directory it is solved again, and it was solved with the default options, which the printer
    cable's pressed loop does not meet (its contacts close one after another: [static] max_iterations = 100). The
    run record now keeps the [static] table and the report solves it as the file did."""
    loaded = load_model_file(EXAMPLES / "printer_cable" / "printer_cable.toml")
    model = loaded.build()
    with pytest.raises(fm.SolverError):
        model.solve_static()
    record = {"start": "static", "static": loaded.tables.static.model_dump()}
    assert record["static"]["max_iterations"] == 100
    static = summary._static(None, model, record)
    assert static is not None and static.newton_iterations > 25
    with pytest.raises(ValueError, match="static"):
        summary._check_run({**record, "static": {"max_iterations": 0}})
