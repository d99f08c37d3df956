"""The ``flexmbd`` command: every malformed model file of the corpus ends with exit code 2 and a one-paragraph
message naming the field (never a traceback); a shortened seed run writes the files it promises, with sensor values
equal to the stresses recomputed from the stored state; a solver failure exits with 1 and keeps the partial results."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import pandas as pd
import pytest
from flexmbd.cli import app
from flexmbd.io.results_file import read_results
from typer.testing import CliRunner

ROOT = Path(__file__).resolve().parents[1]
SEED_FILE = ROOT / "examples" / "seed" / "seed.toml"
CORPUS = sorted((Path(__file__).parent / "model_files" / "invalid").glob("*.toml"))
# files that cannot carry an "# expect:" first line
EXPECTED_WITHOUT_HEADER = {
    "empty.toml": "the file is empty",
    "whitespace_only.toml": "the file is empty",
    "binary.toml": "not a text file",
}
SHORT = ["--set", "solver.t_end=0.3", "--set", "report.times=[0.1, 0.2]", "--set", "report.frames=10"]


def _expected(path: Path) -> str:
    first = path.read_bytes().split(b"\n", 1)[0].decode("utf-8", "replace")
    return first.removeprefix("# expect: ") if first.startswith("# expect: ") else EXPECTED_WITHOUT_HEADER[path.name]


def test_the_corpus_is_large_enough():
    assert len(CORPUS) >= 30


@pytest.mark.parametrize("path", CORPUS, ids=[p.stem for p in CORPUS])
def test_malformed_file_exits_2_naming_the_field(path: Path):
    result = CliRunner().invoke(app, ["check", str(path)])
    message = result.stderr
    assert result.exit_code == 2, (result.exit_code, message, result.exception)
    assert isinstance(result.exception, SystemExit)  # a clean exit, not an uncaught exception
    assert message.startswith(f"error: {path}"), message
    assert _expected(path) in message
    assert "Traceback" not in message and message.strip().count("\n") == 0  # one paragraph


def test_the_installed_command_prints_no_traceback():
    """Through a real process: ``python -m flexmbd`` is the console script."""
    bad = next(p for p in CORPUS if p.name == "modulus_in_kilograms.toml")
    command = [sys.executable, "-m", "flexmbd", "run", str(bad), "--out", "unused"]
    done = subprocess.run(command, capture_output=True, text=True, cwd=ROOT, check=False)
    assert done.returncode == 2
    assert "field 'material.steel.youngs_modulus'" in done.stderr and "Traceback" not in done.stderr
    assert not (ROOT / "unused").exists()  # nothing is written for a bad model


def test_check_summarises_a_valid_file():
    result = CliRunner().invoke(app, ["check", str(SEED_FILE), "--set", "beam.elements=12"])
    assert result.exit_code == 0, result.output
    assert "FB (12 elements, 0.4 m)" in result.stdout and "30000 steps" in result.stdout


@pytest.fixture(scope="module")
def seed_run_dir(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("seed_run")
    result = CliRunner().invoke(app, ["run", str(SEED_FILE), "--out", str(out), *SHORT])
    assert result.exit_code == 0, (result.output, result.exception)
    return out


def test_run_writes_the_promised_files(seed_run_dir: Path):
    out = seed_run_dir
    for name in ("model.toml", "results.h5", "sensors.csv", "run.json", "report.html", "summary.json"):
        assert (out / name).is_file(), name
    # the paper's example: its figures are referred to the paper's
    assert "Deformed shapes (paper Fig. 6)" in (out / "report.html").read_text(encoding="utf-8")
    for n in (2, 6, 8, 12):
        with h5py.File(out / "mesh_study" / f"elements_{n}.h5", "r") as f:
            assert f["status"][0] == b"completed" and f["t"][-1] == pytest.approx(0.3)
    info = json.loads((out / "run.json").read_text())
    assert info["status"] == "completed" and info["overrides"][0] == "solver.t_end=0.3"
    assert [r["elements"] for r in info["mesh_study"]["runs"]] == [2, 6, 8, 12]
    assert "t_end = 0.3" in (out / "model.toml").read_text()
    outputs = len(read_results(out / "results.h5")[1].t)  # 301; the seed file keeps every 10th for ParaView
    assert len(list((out / "paraview").glob("*.vtu"))) == (outputs + 9) // 10


def test_sensor_columns_hold_the_stress_recomputed_from_the_state(seed_run_dir: Path):
    """sensors.csv has t and the paper's four sensors; the stress columns equal σ = E(ε − yκ) evaluated afterwards
    from the stored state at the middle of element 1, y = ±0.5 mm."""
    with open(seed_run_dir / "sensors.csv") as f:
        rows = list(csv.reader(f))
    header, units, table = rows[0], rows[1], np.array(rows[2:], dtype=float)
    assert header[:5] == ["t", "tip_x", "tip_y", "sigma_e1_mid_top", "sigma_e1_mid_bottom"]
    assert units[:5] == ["s", "m", "m", "Pa", "Pa"]
    frame = pd.read_csv(seed_run_dir / "sensors.csv", header=[0, 1])
    np.testing.assert_array_equal(frame[("tip_y", "m")], table[:, 2])
    _, result = read_results(seed_run_dir / "results.h5")
    np.testing.assert_array_equal(table[:, 0], result.t)
    section = result.section_at("FB", 0, 0.5, fibres=(0.5e-3, -0.5e-3))
    np.testing.assert_allclose(table[:, 3], section.stress[:, 0, 0], rtol=1e-12, atol=1e-6)
    np.testing.assert_allclose(table[:, 4], section.stress[:, 0, 1], rtol=1e-12, atol=1e-6)
    assert table[-1, 2] < -0.05  # the tip has swung down


def test_a_solver_failure_exits_1_and_keeps_the_partial_results(tmp_path: Path):
    """One Newton iteration and no step reduction cannot follow the release: the run stops after the first steps."""
    failing = ["--set", "solver.newton.max_iterations=1", "--set", "solver.min_step=1e-4", "--set", "solver.dt=1e-3"]
    result = CliRunner().invoke(app, ["run", str(SEED_FILE), "--out", str(tmp_path), *failing, "--no-report"])
    assert result.exit_code == 1, (result.output, result.exception)
    assert "the simulation failed" in result.stderr and "t =" in result.stderr
    _, partial = read_results(tmp_path / "results.h5")
    assert partial.status == "failed"
    assert json.loads((tmp_path / "run.json").read_text())["status"] == "failed"
    rows = (tmp_path / "sensors.csv").read_text().splitlines()
    assert len(rows) - 2 == len(partial.t) >= 1  # the names and units rows, then one row per output


def test_report_needs_a_run_directory(tmp_path: Path):
    result = CliRunner().invoke(app, ["report", str(tmp_path)])
    assert result.exit_code == 2 and "not a run directory" in result.stderr


def test_a_model_without_beams_runs_and_reports(tmp_path: Path):
    """A rigid pendulum: no stress to show, one degree of freedom (the report lists one natural frequency)."""
    model = Path(__file__).parent / "model_files" / "pendulum.toml"
    result = CliRunner().invoke(app, ["run", str(model), "--out", str(tmp_path)])
    assert result.exit_code == 0, (result.output, result.exception)
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["max_stress"] is None and len(summary["natural_frequencies"]) == 1
    assert (tmp_path / "report.html").stat().st_size > 10_000


def test_an_internal_error_is_one_paragraph_with_exit_1(monkeypatch, capsys):
    """Not a user mistake, but still no traceback: the console script reports it in one line."""
    import flexmbd.cli as cli

    def broken(*_args, **_kwargs):
        raise RuntimeError("disk on fire")

    monkeypatch.setattr(cli, "app", broken)
    with pytest.raises(SystemExit) as stop:
        cli.entry()
    assert stop.value.code == 1
    assert capsys.readouterr().err == "error: internal error, please report it: RuntimeError: disk on fire\n"


@pytest.mark.parametrize(
    "title",
    [
        "two\nlines",
        "a title\n[solver]\nt_end = 1",
        "carriage\rreturn and\ttab",
        "control \x00\x07\x1b\x7f characters",
        "unicode line\u2028separator",
    ],
    ids=["newline", "injected table", "carriage return", "control characters", "line separator"],
)
def test_a_multiline_title_kept_model_toml_from_parsing(tmp_path: Path, title: str):
    """The title was pasted unescaped into model.toml's first comment: a line break ended the comment and the rest
    was read as TOML (a syntax error, or keys that were never run)."""
    import tomllib

    from flexmbd.io.model_file import load_model_file
    from flexmbd.job import recorded_model

    loaded = load_model_file(SEED_FILE, [f"title={json.dumps(title)}", f"description={json.dumps(title)}"])
    assert loaded.tables.title == title
    text = recorded_model(loaded)
    assert tomllib.loads(text) == loaded.data
    assert text.splitlines()[0].startswith("# ") and text.count("\n# --set ") == 2


def test_the_recorded_model_of_a_run_parses_back_to_the_data_run(tmp_path: Path):
    """Through a real run: model.toml in the run directory reads back as exactly the document that was run."""
    import tomllib

    from flexmbd.io.model_file import load_model_file

    overrides = ['title="first line\nsecond = 2"', "solver.t_end=0.12", "report.times=[0.1]"]
    args = [a for o in overrides for a in ("--set", o)] + ["--set", "report.mesh_study.elements=[2]"]
    result = CliRunner().invoke(app, ["run", str(SEED_FILE), "--out", str(tmp_path), "--no-report", *args])
    assert result.exit_code == 0, result.output
    loaded = load_model_file(SEED_FILE, [*overrides, "report.mesh_study.elements=[2]"])
    assert tomllib.loads((tmp_path / "model.toml").read_text()) == loaded.data
    assert "second" not in tomllib.loads((tmp_path / "model.toml").read_text())


def test_check_solves_the_static_start():
    """A file that starts from its static equilibrium is checked up to it: found (in how many increments), or exit
    code 1 with the solver's reason (the printer cable without its [static] max_iterations = 100)."""
    cable = ROOT / "examples" / "printer_cable" / "printer_cable.toml"
    result = CliRunner().invoke(app, ["check", str(cable)])
    assert result.exit_code == 0, result.output
    assert "static start" in result.stdout and "load increments" in result.stdout
    failed = CliRunner().invoke(app, ["check", str(cable), "--set", "static.max_iterations=25"])
    assert failed.exit_code == 1 and "the static start fails" in failed.stderr
