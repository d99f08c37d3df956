"""One model, checked once: the core's rules are the API's and the model file's (names, sensor columns, ranges,
sections and fibres), one word per thing, the published schema of the model description, and the exceptions and
import paths a Python user expects. Each test is named after the defect it keeps away."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import flexmbd as fm
import h5py
import numpy as np
import pytest
from flexmbd import _core
from flexmbd.examples import seed_model
from flexmbd.io.model_file import load_model_file
from flexmbd.io.model_file.schema import model_file_schema

ROOT = Path(__file__).resolve().parents[1]
SEED_FILE = ROOT / "examples" / "seed" / "seed.toml"
CONTACT_FILE = ROOT / "examples" / "contact" / "contact.toml"
SCHEMA_FILE = ROOT / "schema" / "model-description.schema.json"
STEEL = fm.Material(youngs_modulus=210e9, density=7850.0)
TEXT_TABLE = fm.Tabulated(["soon"], [1.0])  # type: ignore[list-item]


# --- the core's rules on every path ----------------------------------------------------------------------------
def test_a_sensor_column_made_twice_is_refused_instead_of_one_column_silently_lost(tmp_path: Path) -> None:
    """A position sensor ``tip`` (columns tip_x, tip_y; the seed model has it) and a stress sensor named ``tip_x``
    assembled; the result kept one of the two columns and ``results_file=`` raised h5py's bare ValueError."""
    model = seed_model(2)
    with pytest.raises(fm.ModelError) as refused:
        model.add_stress_sensor("tip_x", "FB", 0.1)
    assert (refused.value.item, refused.value.parameter) == ("tip_x", "name")
    assert "column 'tip_x' is also a column of sensor 'tip'" in str(refused.value)
    result = model.simulate(0.002, fm.SolverOptions(dt=1e-3), results_file=tmp_path / "run.h5")
    assert {"tip_x", "tip_y"} <= set(result.sensors)
    with h5py.File(tmp_path / "run.h5") as f:
        assert "tip_x" in f["sensors"]


@pytest.mark.parametrize("name", ["a/b", "a,b", "clamp:corner1", "new\nline", "", "."])
def test_the_api_refuses_the_names_the_model_file_refuses(name: str) -> None:
    """The file forbade '/', ',' and control characters in names, the API nothing; ':' (the core's ``beam:corner1``
    welds) was free in both."""
    with pytest.raises(fm.ModelError) as refused:
        seed_model(2).add_rigid_body(name, 1.0, 1e-3, (1.0, 1.0))
    assert refused.value.parameter == "name"


def test_one_axial_point_is_allowed_in_a_model_file_as_in_the_api() -> None:
    """The core and the API take 1 to 5 axial Gauss points, the model file took only 2 to 5."""
    built = load_model_file(SEED_FILE, ["beam.FB.axial_points=1"]).build()
    assert built.to_spec()["beams"][0]["integration"]["axial_points"] == 1
    seed_model(2, axial_points=1).assemble()


def test_a_core_error_about_a_contact_keeps_its_line_and_a_contact_override_takes_the_one_item_shortcut() -> None:
    """``contact`` was missing from the model file's collections: the core's error about a contact lost its line,
    and ``--set contact.stiffness=…`` wrote a key ``stiffness`` into the contact table."""
    with pytest.raises(fm.ModelFileError) as refused:
        load_model_file(CONTACT_FILE, ["contact.rim.stiffness=-1"]).build()
    assert refused.value.field.startswith("contact.rim") and "stiffness" in str(refused.value)
    lines = CONTACT_FILE.read_text().splitlines()
    assert refused.value.line is None or lines[refused.value.line - 1].startswith("[contact.rim]")
    one = ROOT / "tests" / "model_files" / "all_items.toml"
    built = load_model_file(one, ["contact.stiffness=2e8"]).build()
    assert [c["stiffness"] for c in built.to_spec()["contacts"]] == [2e8]


def test_the_fibre_rule_and_the_contact_surface_come_from_the_core() -> None:
    """ "top"/"bottom", the fibre-in-section check and the default contact offset were Python decisions the core
    could not see: the core now holds the section and decides them for the API and the file alike."""
    model = seed_model(2)
    model.add_stress_sensor("top", "FB", 0.1, "top")
    spec = model.to_spec()
    assert spec["sensors"][-1]["quantity"]["fibre"] == "top"
    assert spec["beams"][0]["section"]["fibre_top"] == pytest.approx(0.5e-3)
    with pytest.raises(fm.ModelError, match=r"'under'.*'quantity.fibre': 0.0006 m lies outside"):
        model.add_stress_sensor("under", "FB", 0.1, 0.6e-3)
    model.add_rigid_body("pin", 1.0, 1e-3, (0.2, -0.01))
    model.add_contact("touch", "FB", fm.Circle(fm.BodyPoint("pin"), 0.005), stiffness=1e6)
    assert "offset" not in spec or model.to_spec()["contacts"][0]["offset"] is None  # the core takes the surface


def test_a_refused_item_leaves_the_model_as_it_was() -> None:
    model = seed_model(2)
    before = json.dumps(model.to_spec(), sort_keys=True)
    with pytest.raises(fm.ModelError):
        model.add_force("push", fm.BeamPoint("FB", 9.0), (0.0, 1.0))
    assert json.dumps(model.to_spec(), sort_keys=True) == before
    model.add_force("push", fm.BeamPoint("FB", 0.4), (0.0, 1.0))  # the name is still free


# --- one word per thing ----------------------------------------------------------------------------------------
def test_a_weld_is_called_weld_in_the_model_description_and_the_notebook() -> None:
    """``add_weld`` was printed as "fixed" in the report and the notebook view."""
    model = seed_model(2)
    assert [j["type"] for j in model.to_spec()["joints"]] == ["clamp", "weld"]
    assert "1 clamp, 1 weld" in model._repr_html_()


def test_one_name_for_the_geometric_curvature_and_the_older_names_still_read() -> None:
    """``curvature`` took material/geometric for the beam and exact/small_strain for the stress, the same formula
    (r′ × r″)/|r′|³ under two names; descriptions written with the older words still read."""
    model = seed_model(2)
    model.add_stress_sensor("s", "FB", 0.1, method="curvature", curvature="geometric")
    old = model.to_spec()
    old["sensors"][-1]["quantity"]["curvature"] = "exact"
    old["sensors"][-1]["quantity"]["type"] = "beam_stress"
    old["joints"][-1]["type"] = "fixed"
    _core.System.check(old)
    assert _core.System(old).sensor_columns == model.assemble().sensor_columns


def test_dimensionless_columns_say_1_and_the_sliding_column_is_arc_length() -> None:
    model = seed_model(2)
    model.add_strain_sensor("e", "FB", 0.1)
    units = {column: unit for column, _, _, unit in model.assemble().sensor_columns}
    assert units["e_strain"] == "1" and units["e_curvature"] == "1/m"
    arm = fm.Model(gravity=(0.0, 0.0))
    arm.add_beam("rail", [(0.0, 0.0), (1.0, 0.0)], 2, fm.circular_section(0.01), STEEL)
    arm.add_clamp("fix", fm.BeamPoint("rail", 0.0))
    arm.add_rigid_body("cart", 1.0, 1e-3, (0.5, 0.0))
    arm.add_sliding_joint("slide", fm.BodyPoint("cart"), "rail")
    arm.add_sliding_sensor("cart", "slide")
    assert next(c for c, *_ in arm.assemble().sensor_columns) == "cart_arc_length"


# --- the published schema --------------------------------------------------------------------------------------
def test_the_published_schema_is_the_cores() -> None:
    """``schema/model-description.schema.json`` is what the core derives from its types; regenerate it with
    ``python -m flexmbd.model.schema`` after changing a field."""
    assert json.loads(SCHEMA_FILE.read_text()) == _core.model_schema()


def test_every_model_description_the_api_writes_is_valid_against_the_schema() -> None:
    jsonschema = pytest.importorskip("jsonschema")
    validator = jsonschema.Draft202012Validator(_core.model_schema())
    for path in sorted(p for p in (ROOT / "examples").glob("*/*.toml") if "[solver]" in p.read_text()):
        spec = load_model_file(path).build().to_spec()
        errors = [e.message for e in validator.iter_errors(spec)]
        assert not errors, (path.name, errors[:3])
    broken = seed_model(2).to_spec()
    broken["beams"][0]["section"]["area"] = "large"
    assert list(validator.iter_errors(broken))


# --- the exceptions and import paths a Python user expects ------------------------------------------------------
def test_every_exception_is_exported_from_the_package() -> None:
    """``FatigueInputError`` and ``ModelFileError`` were not."""
    for name in ("FatigueInputError", "ModelFileError", "ModelError", "OptionsError", "SolverError"):
        assert issubclass(getattr(fm, name), fm.FlexmbdError) and name in fm.__all__


def test_the_submodules_import_by_their_short_names() -> None:
    """``fm.fatigue.parse_sn_curve`` worked while ``from flexmbd.fatigue import parse_sn_curve`` failed."""
    from flexmbd.fatigue import parse_sn_curve
    from flexmbd.figures import step_history
    from flexmbd.stress import METHODS

    assert parse_sn_curve is fm.fatigue.parse_sn_curve and METHODS is fm.stress.METHODS
    assert step_history is fm.figures.step_history


def test_an_unknown_beam_or_body_is_a_model_error_on_every_path() -> None:
    """An unknown beam was a KeyError, a ModelError or a FatigueInputError depending on the call."""
    model = seed_model(2)
    result = model.simulate(0.002, fm.SolverOptions(dt=1e-3))
    curve = fm.fatigue.SNCurve.eurocode3(71e6)
    for call in (
        lambda: model.add_force("f", fm.BeamPoint("nope", 0.1), (0.0, 1.0)),
        lambda: result.stress_along("nope"),
        lambda: fm.fatigue.assess_beam(result, "nope", curve),
        lambda: result.body("nope"),
    ):
        with pytest.raises(fm.ModelError, match="nope"):
            call()


@pytest.mark.parametrize("t_end", [-1.0, 0.0, float("nan")])
def test_a_run_that_cannot_start_gives_one_exception_type_whatever_the_end_time(t_end: float) -> None:
    """t_end = −1 was a ModelError from the API, 0 an OptionsError from the core."""
    with pytest.raises(fm.OptionsError) as refused:
        seed_model(2).simulate(t_end)
    assert refused.value.option == "t_end"


def test_a_negative_mode_count_is_an_options_error_not_an_overflow() -> None:
    """``modal(-1)`` raised the binding's bare OverflowError."""
    with pytest.raises(fm.OptionsError, match=r"-1 requested") as refused:
        seed_model(2).modal(-1)
    assert refused.value.option == "n_modes"
    assert np.all(seed_model(2).modal(2).frequencies > 0)


def test_a_value_of_the_wrong_type_names_its_item_field_and_value() -> None:
    with pytest.raises(fm.ModelError) as refused:
        seed_model(2).add_rigid_body("box", "heavy", 1e-3, (0.0, 0.0))  # type: ignore[arg-type]
    assert (refused.value.item, refused.value.parameter) == ("box", "mass")
    assert re.search(r"'heavy' is not allowed; it must be a number", str(refused.value))


@pytest.mark.parametrize(
    ("add", "parameter"),
    [
        (lambda m: m.add_force("f", fm.BeamPoint("FB", 0.1), "abc"), "force"),
        (lambda m: m.add_force("f", fm.BeamPoint("FB", 0.1), (1.0, 2.0, 3.0)), "force"),
        (lambda m: m.add_force("f", fm.BeamPoint("FB", "mid"), (0.0, 1.0)), "at"),
        (lambda m: m.add_force("f", fm.BeamPoint("FB", 0.1), (0.0, 1.0), follower=2.5), "follower"),
        (lambda m: m.add_moment("f", fm.BeamPoint("FB", 0.1), 1.0, function=TEXT_TABLE), "function.times[0]"),
        (lambda m: m.add_stress_sensor("f", "FB", 0.1, "middle"), "quantity.fibre"),
        (lambda m: m.add_prismatic("f", fm.Ground(), fm.Ground(), axis_angle="a"), "axis_angle"),
    ],
)
def test_a_bad_value_inside_a_joint_load_or_sensor_names_its_field(add: object, parameter: str) -> None:
    """Joints, loads, sensors and markers are read by their type tag, which hides the path of their fields from the
    reader; the field is found by the value the reader quotes."""
    with pytest.raises(fm.ModelError) as refused:
        add(seed_model(2))  # type: ignore[operator]
    assert (refused.value.item, refused.value.parameter) == ("f", parameter), str(refused.value)


# --- one run path and one artefact ------------------------------------------------------------------------------
def test_the_report_of_a_run_is_drawn_from_its_result_in_memory(tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    """The report re-read ``results.h5`` and recompiled the model although the run's result was in memory."""
    from flexmbd.job import run_model_file
    from flexmbd.report import report

    main = tmp_path / "out" / "results.h5"
    read_back = report.read_results

    def refuse_the_main_file(path: Path):  # type: ignore[no-untyped-def]
        assert Path(path) != main, "the main results file was read back"
        return read_back(path)

    monkeypatch.setattr(report, "read_results", refuse_the_main_file)
    loaded = load_model_file(SEED_FILE, ["solver.t_end=0.01", "report.times=[0.005]", "report.mesh_study.elements=[2]"])
    outcome = run_model_file(loaded, tmp_path / "out")
    assert outcome.report is not None and not outcome.report_error, outcome.report_error
    assert json.loads((tmp_path / "out" / "summary.json").read_text())["max_stress"]


def test_the_damage_along_a_beam_is_each_histories_damage_in_one_call() -> None:
    """``assess_beam`` crossed into the core once per point and fibre; one call now counts and sums every history,
    each equal to the count and sum of that history alone, and a history that cannot be assessed is named."""
    result = seed_model(2).simulate(0.05, fm.SolverOptions(dt=1e-3))
    curve = fm.fatigue.SNCurve.basquin(900e6, -0.1)  # no cut-off: every cycle counts
    assessed = fm.fatigue.assess_beam(result, "FB", curve, points_per_element=3)
    table = result.stress_along("FB", 3, ("top", "bottom"), method="equilibrium")
    for p in range(table.stress.shape[1]):
        for f in range(2):
            cycles = fm.fatigue.count_cycles(table.stress[:, p, f], residue="repeat")
            assert assessed.damage[p, f] == fm.fatigue.miner_damage(cycles, curve).total
    assert assessed.damage.max() > 0
    too_weak = fm.fatigue.MeanStress("goodman", 1e3)  # an ultimate strength far below the mean stresses
    with pytest.raises(fm.FatigueInputError, match=r"^FB at s = [0-9.e-]+ m, (top|bottom) fibre: "):
        fm.fatigue.assess_beam(result, "FB", curve, mean_stress=too_weak)


# --- the model file's schema for TOML editors -------------------------------------------------------------------
MODEL_FILE_SCHEMA = ROOT / "schema" / "model-file.schema.json"
EXAMPLE_FILES = sorted(p for p in (ROOT / "examples").glob("*/*.toml") if "[solver]" in p.read_text())


def _taplo(path: Path) -> subprocess.CompletedProcess[str]:
    """``taplo lint`` of ``path`` with the schema its ``#:schema`` line names."""
    taplo = shutil.which("taplo", path=str(Path(sys.executable).parent)) or shutil.which("taplo")
    assert taplo, "taplo is a test dependency"
    return subprocess.run([taplo, "lint", str(path)], capture_output=True, text=True, check=False, timeout=60)


def test_the_published_model_file_schema_is_the_one_the_files_are_read_with() -> None:
    assert json.loads(MODEL_FILE_SCHEMA.read_text()) == model_file_schema()


@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=lambda p: p.name)
def test_every_example_file_names_the_schema_and_a_toml_validator_accepts_it(path: Path) -> None:
    assert path.read_text().startswith("#:schema ../../schema/model-file.schema.json\n")
    done = _taplo(path)
    assert done.returncode == 0, done.stderr[-2000:]


@pytest.mark.parametrize(
    ("change", "says"),
    [
        (("elements = 8", 'elements = "many"'), '"many" is not valid under any of the schemas'),
        (("elements = 8", "elemnts = 8"), "'elemnts' was unexpected"),
        (('type = "clamp"', 'type = "hinge"'), "is not valid under any of the schemas"),
        (('mass = "20 g"', "mass = true"), "is not valid under any of the schemas"),
    ],
    ids=["type", "unknown_field", "unknown_joint", "quantity"],
)
def test_a_toml_validator_with_the_schema_finds_what_the_loader_refuses(
    tmp_path: Path, change: tuple[str, str], says: str
) -> None:
    (tmp_path / "schema").mkdir()
    shutil.copy(MODEL_FILE_SCHEMA, tmp_path / "schema")
    (tmp_path / "examples" / "seed").mkdir(parents=True)
    text = SEED_FILE.read_text()
    assert change[0] in text
    bad = tmp_path / "examples" / "seed" / "seed.toml"
    bad.write_text(text.replace(change[0], change[1], 1))
    done = _taplo(bad)
    assert done.returncode != 0 and says in done.stderr, done.stderr[-2000:]
    with pytest.raises(fm.ModelFileError):
        load_model_file(bad).build()


def test_rejected_steps_means_one_thing_in_the_statistics_and_the_step_history() -> None:
    """``stats["rejected_steps"]`` counted Newton's rejections only, the step history's ``rejected_steps`` those and
    the error test's: both are now every rejected step, ``newton_rejections`` and ``error_rejections`` the parts."""
    result = seed_model(2).simulate(0.05, fm.SolverOptions(dt=5e-3, tolerance=1e-6))
    stats = result.stats
    assert stats["error_rejections"] > 0
    assert stats["rejected_steps"] == stats["newton_rejections"] + stats["error_rejections"]
    assert result.steps.rejected[-1] == stats["rejected_steps"]
