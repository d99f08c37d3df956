"""Model files against the Python API: the seed file and a file declaring every kind of item build exactly the model
the API builds by hand; unit strings convert to the SI values worked out by hand; overrides change what they name."""

from __future__ import annotations

import json
import math
import re
import time
import warnings
from pathlib import Path
from typing import Any

import flexmbd as fm
import pytest
from flexmbd.cli import app
from flexmbd.examples import seed_model
from flexmbd.io.model_file import ModelFileError, load_model_file
from flexmbd.units import (
    Angle,
    AngularVelocity,
    Frequency,
    NonNegativeInertia,
    PositiveLength,
    PositivePressure,
    Velocity,
)
from pydantic import TypeAdapter, ValidationError
from typer.testing import CliRunner

ROOT = Path(__file__).resolve().parents[1]
SEED_FILE = ROOT / "examples" / "seed" / "seed.toml"
FILES = Path(__file__).parent / "model_files"


def test_seed_file_is_the_papers_example():
    """The shipped file builds the same bodies, joints and mesh as ``seed_model`` (the API version), and its sensors
    sit at the middle of element 1 on the surfaces y = ±0.5 mm."""
    built = load_model_file(SEED_FILE).build().to_spec()
    reference = seed_model(8).to_spec()
    for key in ("gravity", "beams", "rigid_bodies", "joints"):
        assert built[key] == reference[key], key
    stress = {s["name"]: s["quantity"] for s in built["sensors"] if s["quantity"]["type"] == "stress"}
    assert set(stress) == {"sigma_e1_mid_top", "sigma_e1_mid_bottom"}
    assert stress["sigma_e1_mid_top"]["arc_length"] == pytest.approx(0.4 / 8 / 2, rel=1e-15)
    assert stress["sigma_e1_mid_top"]["fibre"] == pytest.approx(0.5e-3, rel=1e-15)
    assert stress["sigma_e1_mid_bottom"]["fibre"] == pytest.approx(-0.5e-3, rel=1e-15)


def _all_items_by_api() -> fm.Model:
    """tests/model_files/all_items.toml written with the Python API, values converted to SI by hand."""
    steel = fm.Material(youngs_modulus=210e9, density=7850.0, name="steel")
    m = fm.Model(gravity=(0.0, -9.81))
    m.add_beam(
        "arm",
        [(0, 0), (0.3, 0), (0.3, -0.2)],
        10,
        fm.hollow_circular_section(6e-3, 4e-3),
        steel,
        damping_beta=1e-4,
        axial_strain="green",
        curvature="geometric",
        axial_points=5,
        bending_points=4,
    )
    m.add_beam("spring_strip", [(0, 0.1), (0.2, 0.1)], 4, fm.rectangular_section(10e-3, 0.5e-3), steel)
    m.add_beam("rod", [(-0.3, 0), (-0.1, 0)], 3, fm.circular_section(4e-3), steel)
    m.add_rigid_body("hub", 0.5, 1e-3, (0, 0))
    m.add_rigid_body("slider", 0.1, 1e-5, (0.3, -0.2), angle=math.pi / 2, velocity=(0.1, 0, 1.0))
    m.add_rigid_body("carriage", 0.2, 2e-5, (-0.5, 0))
    m.add_rigid_body("bead", 0.01, 1e-7, (0.1, 0.1))
    m.add_pin_to_ground("hub_pin", fm.BodyPoint("hub"))
    m.add_weld("arm_root", fm.BeamPoint("arm", 0.0), fm.BodyPoint("hub"))
    m.add_revolute("arm_tip", fm.BeamPoint("arm", 0.5), fm.BodyPoint("slider"))
    m.add_clamp("strip_root", fm.BeamPoint("spring_strip", 0.0))
    m.add_prismatic("rail", fm.Ground((-0.5, 0)), fm.BodyPoint("carriage"), axis_angle=0.0)
    m.add_prescribed_motion(
        "drive", "carriage", x=fm.Harmonic(amplitude=0.01, frequency=2.0, phase=math.pi / 2, offset=-0.51)
    )
    m.add_prescribed_node("rod_end", "rod", 0, "y", fm.Tabulated([0, 0.5, 1.0], [0, 0.001, 0]))
    m.add_prescribed_node("rod_slope", "rod", 0, "slope_y", fm.Constant(0.0))
    m.add_prescribed_node("rod_x", "rod", 0, "x", fm.Constant(-0.3))
    m.add_sliding_joint("bead_slide", fm.BodyPoint("bead"), "spring_strip", friction=fm.Friction(0.2, 1e-3))
    m.add_moment("motor", fm.BodyPoint("hub"), 0.05, function=fm.Ramp(start_time=0.0, end_time=0.2))
    m.add_force("push", fm.BeamPoint("spring_strip", 0.2), (0, -0.5), follower=True)
    m.add_distributed_load("wind", "arm", (0.2, 0))
    tie_ends = (fm.BodyPoint("slider", (0.005, 0)), fm.Ground((0.305, -0.3)))
    m.add_spring("tie", *tie_ends, 200.0, damping=0.5, rest_length=0.09)
    m.add_torsion_spring("coil", fm.Ground((0, 0)), fm.BodyPoint("hub"), 0.2, damping=1e-3)
    stop = fm.Circle(fm.Ground((0.15, 0.09475)), 0.005)
    m.add_contact("strip_stop", "spring_strip", stop, stiffness=1e8, damping=10.0, friction=0.1)
    m.add_sensor("tip", "position", fm.BeamPoint("arm", 0.5))
    m.add_sensor("tip_speed", "velocity", fm.BeamPoint("arm", 0.5))
    m.add_sensor("slider_acc", "acceleration", fm.BodyPoint("slider", (0.005, 0)))
    m.add_strain_sensor("root_section", "arm", 0.5 * 0.5 / 10, method="curvature")
    m.add_stress_sensor("root_stress", "arm", 0.01, "bottom", method="curvature", curvature="small_strain")
    m.add_stress_sensor("strip_stress", "spring_strip", 0.2, 0.1e-3)
    m.add_reaction_sensor("pin", "hub_pin")
    m.add_sliding_sensor("bead_state", "bead_slide")
    m.add_contact_sensor("stop_state", "strip_stop", output_interval=2e-3)
    return m


def _close(a, b, path="model"):
    """Equal structure, numbers equal to 1e-14 relative (unit conversion may round in the last digit)."""
    if isinstance(a, dict):
        assert a.keys() == b.keys(), path
        for k in a:
            _close(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list | tuple):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            _close(x, y, f"{path}[{i}]")
    elif isinstance(a, float | int) and not isinstance(a, bool):
        assert a == pytest.approx(b, rel=1e-14, abs=1e-300), path
    else:
        assert a == b, path


def test_every_item_kind_builds_the_api_model():
    loaded = load_model_file(FILES / "all_items.toml")
    _close(loaded.build().to_spec(), _all_items_by_api().to_spec())
    options = loaded.tables.solver.options(record_state=False)
    assert (options.dt, options.rho_inf, options.output_interval, options.min_step) == (5e-4, 0.8, 5e-3, 1e-6)
    assert (options.newton.relative_tolerance, options.newton.max_iterations, options.newton.modified) == (
        1e-9,
        20,
        False,
    )
    assert loaded.tables.solver.t_end == pytest.approx(0.1)


def test_the_all_items_model_runs():
    """The file's model is consistent (joints coincide, drivers agree with the initial state) and integrates."""
    loaded = load_model_file(FILES / "all_items.toml")
    result = loaded.build().simulate(0.02, loaded.tables.solver.options(record_state=False))
    assert result.t[-1] == pytest.approx(0.02)
    assert max(abs(result.constraint_violation)) < 1e-9


@pytest.mark.parametrize(
    ("kind", "text", "si"),
    [
        (PositivePressure, "207 GPa", 207e9),
        (PositivePressure, "2.07e5 N/mm^2", 207e9),
        (PositiveLength, "1 mm", 1e-3),
        (PositiveLength, "0.5 in", 0.0127),
        (NonNegativeInertia, "1.58 g*cm^2", 1.58e-7),
        (Angle, "90 deg", math.pi / 2),
        (Velocity, "36 km/h", 10.0),
        (PositiveLength, 0.25, 0.25),
    ],
)
def test_units_convert_to_si(kind, text, si):
    assert TypeAdapter(kind).validate_python(text) == pytest.approx(si, rel=1e-14)


@pytest.mark.parametrize(
    ("kind", "text", "says"),
    [
        (PositivePressure, "207 kg", "not a unit of pressure"),
        (PositiveLength, "3", "has no unit"),
        (PositiveLength, "-1 mm", "greater than 0"),
        (PositiveLength, "one metre", "not a quantity"),
        (PositiveLength, True, "expected a number"),
    ],
)
def test_wrong_units_are_refused(kind, text, says):
    with pytest.raises(ValidationError, match=says):
        TypeAdapter(kind).validate_python(text)


def test_overrides_change_the_named_value():
    loaded = load_model_file(SEED_FILE, ["beam.elements=12", "material.steel.youngs_modulus=200 GPa"])
    model = loaded.build()
    assert model.beams["FB"].elements == 12
    assert model.beams["FB"].material.youngs_modulus == 200e9
    sensor = next(s for s in model.to_spec()["sensors"] if s["name"] == "sigma_e1_mid_top")
    assert sensor["quantity"]["arc_length"] == pytest.approx(0.4 / 12 / 2)  # the middle of the new first element
    assert loaded.overrides == ["beam.FB.elements=12", "material.steel.youngs_modulus=200 GPa"]
    assert "elements = 12" in _written(loaded)


def _written(loaded) -> str:
    import tomli_w

    return tomli_w.dumps(loaded.data)


def test_an_override_without_the_item_name_needs_a_single_item():
    with pytest.raises(ModelFileError, match="no joint named 'type'; defined: 'clamp', 'weld'"):
        load_model_file(SEED_FILE, ["joint.type=revolute"])


def test_a_bad_override_is_reported_as_the_override():
    with pytest.raises(ModelFileError, match=r"field 'solver.dt'.*set by --set solver.dt=-1") as e:
        load_model_file(SEED_FILE, ["solver.dt=-1"])
    assert e.value.line is None and e.value.field == "solver.dt"


# --- regressions: check accepted what run refused ------------------------------------------------------------------
SHORT_RUN = ["--set", "solver.t_end=0.002", "--set", "report.times=[0.001]", "--no-report"]


def _check_and_run(path: Path, tmp_path: Path, *sets: str) -> tuple[Any, Any]:
    """``flexmbd check`` and a short ``flexmbd run`` of ``path`` with the overrides ``sets``."""
    overrides = [a for s in sets for a in ("--set", s)]
    checked = CliRunner().invoke(app, ["check", str(path), *overrides, *SHORT_RUN[:-1]])
    ran = CliRunner().invoke(app, ["run", str(path), "--out", str(tmp_path / "out"), *overrides, *SHORT_RUN])
    return checked, ran


def test_dt_larger_than_t_end_is_refused_by_check(tmp_path: Path):
    """``check`` passed solver.dt > solver.t_end, which the run then refused as an unexpected solver option error."""
    checked, ran = _check_and_run(SEED_FILE, tmp_path, "solver.dt=0.01")
    for result in (checked, ran):
        assert result.exit_code == 2, (result.stderr, result.exception)
        assert "field 'solver.dt': dt = 0.01 s must not be larger than t_end = 0.002 s" in result.stderr
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(
    ("path", "override", "says"),
    [
        (SEED_FILE, "solver.newton.relative_tolerance=1", "field 'solver.newton.relative_tolerance'"),
        (SEED_FILE, "solver.newton.absolute_tolerance=inf", "field 'solver.newton.absolute_tolerance'"),
        (SEED_FILE, "solver.newton.max_iterations=99999999999999999999", "less than or equal to 1000"),
        (SEED_FILE, "solver.min_step=0.01", "min_step = 0.01 s must not be larger than dt = 0.0001 s"),
        (
            FILES / "all_items.toml",
            'report.mesh_study={beam = "arm", elements = [1], sensor = "tip_x"}',
            "the mesh study's run with 1 elements in beam 'arm' cannot be built: field 'beam.arm.elements'",
        ),
        (
            FILES / "all_items.toml",
            'report.mesh_study={beam = "spring_strip", elements = [2], sensor = "tip_x"}',
            "field 'sensor.strip_stress.at.element', line 189: element = 3 is not allowed",
        ),
        (
            SEED_FILE,
            'fatigue={beam = "FB", sn = "eurocode3:160e6", t_start = 0.001, t_end = 0.0005}',
            "field 'fatigue.t_end': 0.0005 s must be greater than t_start = 0.001 s",
        ),
    ],
    ids=[
        "relative_tolerance_1",
        "tolerance_inf",
        "huge_iterations",
        "min_step",
        "too_few_elements",
        "sensor_element",
        "fatigue_window_reversed",
    ],
)
def test_check_refuses_what_run_refused(tmp_path: Path, path: Path, override: str, says: str):
    """Solver options out of the solver's range and mesh-study runs that cannot be built passed ``check`` but made
    ``run`` fail with an internal error."""
    checked, ran = _check_and_run(path, tmp_path, override)
    for result in (checked, ran):
        assert result.exit_code == 2 and isinstance(result.exception, SystemExit), (result.stderr, result.exception)
        assert says in result.stderr and result.stderr.count("\n") == 1
    assert not (tmp_path / "out").exists()


def test_a_beam_name_with_a_dot_and_an_equals_sign_runs_its_mesh_study(tmp_path: Path):
    """A beam named "wire.v2=thin" broke the mesh study, whose runs are made with the override
    ``beam.<name>.elements=N``; such names now work in every override form."""
    path = FILES / "dotted_name.toml"
    result = CliRunner().invoke(app, ["run", str(path), "--out", str(tmp_path), "--no-report"])
    assert result.exit_code == 0, (result.stderr, result.exception)
    assert (tmp_path / "mesh_study" / "elements_1.h5").is_file() and (
        tmp_path / "mesh_study" / "elements_3.h5"
    ).is_file()
    for override in ("beam.wire.v2=thin.elements=4", 'beam."wire.v2=thin".elements=4', "beam.elements=4"):
        loaded = load_model_file(path, [override])
        assert loaded.tables.beam["wire.v2=thin"]["elements"] == 4
        assert loaded.overrides == ['beam."wire.v2=thin".elements=4']
    with pytest.raises(ModelFileError, match=r"field 'beam.wire.v2=thin.elements'.*set by --set beam.\"wire"):
        load_model_file(path, ["beam.wire.v2=thin.elements=0"]).build()


def test_duplicate_sensor_columns_are_refused(tmp_path: Path):
    """A stress sensor named "tip_x" next to the position sensor "tip" (column tip_x) passed ``check`` and failed
    the run writing the results file."""
    path = tmp_path / "twice.toml"
    path.write_text(SEED_FILE.read_text().replace("[sensor.sigma_e1_mid_top]", "[sensor.tip_x]"))
    checked, ran = _check_and_run(path, tmp_path)
    for result in (checked, ran):
        assert result.exit_code == 2, (result.stderr, result.exception)
        assert "field 'sensor.tip_x': its column 'tip_x' is also a column of sensor 'tip'" in result.stderr


# --- regressions: angles and cycles --------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("written", "hertz"),
    [("16 rad/s", 16 / (2 * math.pi)), ("16 Hz", 16.0), ("960 rpm", 16.0), (16, 16.0), ("0.5 kHz", 500.0)],
)
def test_an_angular_frequency_is_not_taken_as_hertz(written, hertz):
    """``frequency = "16 rad/s"`` in a harmonic function was taken as 16 Hz (pint reads the radian as 1)."""
    value = written if isinstance(written, int) else f'"{written}"'
    model = load_model_file(FILES / "all_items.toml", [f"joint.drive.x.frequency={value}"]).build()
    (drive,) = [j for j in model.items["joints"] if j["name"] == "drive.x"]
    assert drive["function"]["frequency"] == pytest.approx(hertz, rel=1e-14)


@pytest.mark.parametrize(
    ("written", "rad_per_s"),
    [("1 Hz", 2 * math.pi), ("60 rpm", 2 * math.pi), ("2 rad/s", 2.0), ("90 deg/s", math.pi / 2), ("2 1/s", 2.0)],
)
def test_a_hertz_as_angular_velocity_is_a_cycle_per_second(written, rad_per_s):
    """An angular velocity of "1 Hz" was taken as 1 rad/s; a hertz counts cycles, 2π rad, everywhere."""
    assert TypeAdapter(AngularVelocity).validate_python(written) == pytest.approx(rad_per_s, rel=1e-14)


def test_a_frequency_with_a_squared_angle_is_refused():
    """A frequency in rad²/s was taken as Hz, the angle ignored."""
    with pytest.raises(ValidationError, match="rad \\*\\* 2 / s, which is not a unit of frequency"):
        TypeAdapter(Frequency).validate_python("16 rad^2/s")


# --- regressions: values echoed in messages, input that hung or crashed --------------------------------------------
def test_a_huge_bad_value_is_echoed_cut_short():
    """A 1 MB bad value was echoed whole in the error message."""
    with pytest.raises(ModelFileError) as e:
        load_model_file(SEED_FILE, ["material.steel.youngs_modulus=" + "x" * 1_000_000]).prepare()
    assert len(str(e.value)) < 600 and "…" in str(e.value), str(e.value)[:1000]
    with pytest.warns(fm.SettingsWarning) as caught:  # times after the run are left out, and said so briefly
        load_model_file(SEED_FILE, [f"report.times=[{', '.join(['5'] * 200_000)}]"]).prepare()
    assert len(str(caught[0].message)) < 600 and "…" in str(caught[0].message)


def test_a_stress_fibre_outside_the_section_is_refused():
    """A stress fibre at y = 1.5 mm on a ±0.5 mm section was accepted and gave the stress of no material point."""
    model = seed_model(8)
    with pytest.raises(fm.ModelError, match=r"'outside'.*'quantity.fibre': 0.0015 m.*from -0.0005 m .*to 0.0005 m"):
        model.add_stress_sensor("outside", "FB", 0.1, 1.5e-3)
    model.add_stress_sensor("surface", "FB", 0.1, 0.5e-3)  # the outer fibre itself is allowed
    with pytest.raises(ModelFileError, match=r"field 'sensor.sigma_e1_mid_top.fibre': 0.0015 m lies outside") as e:
        load_model_file(SEED_FILE, ['sensor.sigma_e1_mid_top.fibre="1.5 mm"']).build()
    assert e.value.line is None  # the value came from the override, which the message names


@pytest.mark.parametrize(
    ("text", "says"),
    [
        ("9**9**9 m", "a power takes a number of at most three digits"),
        ("2**99999999 m", "a power takes a number of at most three digits"),
        ("x" * 10_000, "is too long for a quantity (10000 characters, at most 200)"),
        ("1,5 mm", "decimals take a point"),
        ("9" * 190 + "**2 m", "is too large"),
    ],
    ids=["power_tower", "huge_power", "long_text", "decimal_comma", "overflow"],
)
def test_a_quantity_string_that_hung_or_was_misread_is_refused(text, says):
    """pint evaluated "9**9**9" exactly and parsed long text for minutes (a hang), read "1,5 mm" as 15 mm, and a
    product beyond the float range raised OverflowError (an internal error)."""
    start = time.perf_counter()
    with pytest.raises(ValidationError, match=re.escape(says)):
        TypeAdapter(PositiveLength).validate_python(text)
    assert time.perf_counter() - start < 1.0


HUGE = "0x" + "f" * 5000  # an integer too long to print in decimal (Python converts at most 4300 digits)


@pytest.mark.parametrize(
    ("path", "override", "says"),
    [
        (SEED_FILE, f"beam.FB.elements={HUGE}", "'beam.FB.elements': the value is not allowed; it must be a whole"),
        (FILES / "all_items.toml", f"joint.rod_end.node={HUGE}", "'joint.rod_end.node': the value is not allowed"),
        (SEED_FILE, "beam.FB.points=[[-1e308, 0], [1e308, 0]]", "give a length beyond the floating-point range"),
        (SEED_FILE, "beam.FB.points=[[0, 0], [1e308, 0]]", "element count overflows the floating-point range"),
        (SEED_FILE, 'section.wire={shape = "circular", diameter = 1e300}', "the section is too large"),
        (SEED_FILE, "solver.dt=1e-300", "divides t_end = 3.0 s into 3e+300 steps; at most 1e+09 are allowed"),
        (SEED_FILE, "solver.output_interval=1e-300", "output_interval = 1e-300 s divides t_end"),
    ],
    ids=["elements", "node", "infinite_length", "length_times_elements", "section", "dt", "output_interval"],
)
def test_values_that_overflowed_or_hung_are_refused(path, override, says):
    """A step count beyond any run hung it; an element count, length or section beyond the float range raised
    OverflowError or ValueError from the model's arithmetic or from printing the value (an internal error)."""
    with pytest.raises(ModelFileError, match=re.escape(says)):
        load_model_file(path, [override]).prepare()


def test_an_integer_too_long_for_python_is_a_toml_error(tmp_path: Path):
    """A 5000-digit integer made the TOML reader raise a plain ValueError, reported as an internal error."""
    path = tmp_path / "long.toml"
    path.write_text(SEED_FILE.read_text().replace("elements = 8", "elements = " + "9" * 5000))
    with pytest.raises(ModelFileError, match=r"line 37: not valid TOML: a number has more than 4300 digits"):
        load_model_file(path)
    with pytest.raises(ModelFileError, match="Input should be a valid string; got <int too large to print>"):
        load_model_file(SEED_FILE, [f"title={HUGE}"])


def test_names_and_paths_are_shown_as_text_not_markup(tmp_path: Path):
    """``check`` printed names and the file's path as console markup: a file in a directory named "[" (its path
    holding "[/x]") crashed it with a MarkupError, and a beam named "[bold]" was shown without its name."""
    path = tmp_path / "[" / "x].toml"
    path.parent.mkdir()
    path.write_text((FILES / "dotted_name.toml").read_text().replace("wire.v2=thin", "[bold]"))
    result = CliRunner().invoke(app, ["check", str(path)])
    assert result.exit_code == 0, (result.stderr, result.exception)
    assert "[bold] (2 elements" in result.stdout and f"{path}:valid" in "".join(result.stdout.split())  # title wraps


@pytest.mark.parametrize("name", [".", "..", "a/b", "a,b", "a\nb"])
def test_names_that_break_the_outputs_are_refused(tmp_path: Path, name: str):
    """A sensor named "." passed ``check`` and failed the run writing the results file (its datasets are named
    after the sensor columns); "/" nests them, "," splits the CSV header and a newline splits the message."""
    path = tmp_path / "name.toml"
    path.write_text((FILES / "dotted_name.toml").read_text().replace("[sensor.tip]", f"[sensor.{json.dumps(name)}]"))
    with pytest.raises(ModelFileError, match=r"line 20, field .*a name is text without / , : or control characters"):
        load_model_file(path).build()


def test_a_line_break_in_a_value_or_key_stays_on_one_line(tmp_path: Path):
    """A value or an unknown key holding a line break was echoed as is, splitting the message into two paragraphs."""
    path = tmp_path / "break.toml"
    path.write_text(SEED_FILE.read_text().replace('mass = "20 g"', 'mass = "20 g"\n"a\\nb" = 1'))
    for where, overrides in ((path, []), (SEED_FILE, ['material.steel.youngs_modulus="a\\nb"'])):
        with pytest.raises(ModelFileError) as e:
            load_model_file(where, overrides).build()
        assert "\n" not in str(e.value) and "'a\\nb'" in str(e.value), str(e.value)


def test_a_short_trial_run_clips_the_settings_that_lie_beyond_it() -> None:
    """``--set solver.t_end=0.2`` was refused for the report's times and the fatigue window of the full run; they
    are now clipped to the run, with a ``SettingsWarning`` that says how."""
    with pytest.warns(fm.SettingsWarning) as caught:
        loaded = load_model_file(SEED_FILE, ["solver.t_end=0.25", "fatigue.t_start=1.5", "fatigue.t_end=3"])
    said = " ".join(str(w.message) for w in caught)
    assert "report.times [0.3, 0.4, 0.5, 0.6] s lie after solver.t_end = 0.25 s and are left out" in said
    assert "fatigue.t_start = 1.5 s is not before solver.t_end = 0.25 s; the whole run is assessed" in said
    assert loaded.tables.report.times == [0.1, 0.2] and loaded.tables.fatigue is not None
    assert (loaded.tables.fatigue.t_start, loaded.tables.fatigue.t_end) == (None, None)
    with pytest.warns(fm.SettingsWarning, match=r"fatigue.t_end = 3 s lies after solver.t_end = 0.25 s"):
        load_model_file(
            SEED_FILE, ["solver.t_end=0.25", "fatigue.t_start=0.1", "fatigue.t_end=3", "report.times=[0.1]"]
        )


def test_a_run_without_a_report_has_no_report_settings_to_clip(tmp_path: Path) -> None:
    """``--no-report`` still warned that the report's times lay after a shortened run."""
    from flexmbd.cli import app
    from typer.testing import CliRunner

    with warnings.catch_warnings():
        warnings.simplefilter("error", fm.SettingsWarning)
        load_model_file(SEED_FILE, ["solver.t_end=0.05", "report.enabled=false"])
        load_model_file(SEED_FILE, ["solver.t_end=0.05"], report=False)
    args = ["run", str(SEED_FILE), "--out", str(tmp_path), "--no-report", "--set", "solver.t_end=0.01"]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output
    assert "report.times" not in result.output
