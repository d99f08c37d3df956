"""Files read back are untrusted input: a results file that is truncated, empty, random bytes, a valid HDF5 file of
another program, or ours with a damaged record or a missing dataset raises ``ResultsFileError`` (a ``FlexmbdError``
and a ``ValueError``) naming the file and the fault, and ``flexmbd fatigue`` and ``flexmbd report`` exit with 2 and
that message; a damaged run.json or study row is refused or run again; nothing read executes code."""

from __future__ import annotations

import json
import pickle
import re
import shutil
import tempfile
import time
import warnings
from collections.abc import Callable
from pathlib import Path

import flexmbd as fm
import h5py
import numpy as np
import pytest
from conftest import run_killed
from flexmbd.cli import app
from flexmbd.study.study import load_study
from flexmbd.study.sweep import run_study
from reliability import tally
from typer.testing import CliRunner

ROOT = Path(__file__).resolve().parents[1]
SEED_FILE = ROOT / "examples" / "seed" / "seed.toml"
MARKER = Path(tempfile.gettempdir()) / "flexmbd-payload-ran"  # created only if a payload from a file ran


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    """A short run directory of the seed example (full state), without report."""
    out = tmp_path_factory.mktemp("run")
    short = ["--set", "solver.t_end=0.12", "--set", "report.times=[0.1]", "--set", "report.mesh_study.elements=[2]"]
    result = CliRunner().invoke(app, ["run", str(SEED_FILE), "--out", str(out), "--no-report", *short])
    assert result.exit_code == 0, result.output
    return out


@pytest.fixture(scope="module")
def killed_file(tmp_path_factory) -> Path:
    """A results file whose writer was killed (SIGKILL from the progress callback, after outputs were written):
    HDF5 marks it as still open for writing."""
    path = tmp_path_factory.mktemp("killed") / "results.h5"
    script = (
        "import os, signal, flexmbd as fm\n"
        "from flexmbd.examples import seed_model\n"
        "calls = []\n"
        "def progress(t):\n"
        "    calls.append(t)\n"
        "    if len(calls) == 3:\n"
        "        os.kill(os.getpid(), signal.SIGKILL)\n"
        "seed_model(8).simulate(50.0, fm.SolverOptions(output_interval=1e-3), progress=progress,\n"
        f"    results_file={str(path)!r})\n"
    )
    run_killed(script)
    return path


class _Payload:
    """Unpickling this would create MARKER: proof that a reader ran code from the file."""

    def __reduce__(self):
        return (Path.touch, (MARKER,))


def _attr(name: str, value) -> Callable[[Path], None]:
    def damage(path: Path) -> None:
        with h5py.File(path, "r+") as f:
            group, _, key = name.rpartition("/")
            (f[group] if group else f).attrs[key] = value

    return damage


def _delete(name: str) -> Callable[[Path], None]:
    def damage(path: Path) -> None:
        with h5py.File(path, "r+") as f:
            del f[name]

    return damage


def _replace(name: str, value) -> Callable[[Path], None]:
    def damage(path: Path) -> None:
        with h5py.File(path, "r+") as f:
            del f[name]
            f[name] = value

    return damage


def _cut(fraction: float) -> Callable[[Path], None]:
    def damage(path: Path) -> None:
        data = path.read_bytes()
        path.write_bytes(data[: int(len(data) * fraction)])

    return damage


def _foreign(path: Path) -> None:
    path.unlink()
    with h5py.File(path, "w") as f:
        f["data"] = np.arange(10.0)
        f.attrs["format"] = "someone-else"


def _model(declarations) -> str:
    return json.dumps({"format": "flexmbd-model", "version": 1, "gravity": [0, -9.81], "declarations": declarations})


# damage → a fragment of the expected message
DAMAGES: dict[str, tuple[Callable[[Path], None], str]] = {
    "zero bytes": (lambda p: p.write_bytes(b""), "the file is empty"),
    "random bytes": (lambda p: p.write_bytes(np.random.default_rng(1).bytes(4096)), "not an HDF5 file"),
    "text": (lambda p: p.write_text("t,tip_y\n0,0\n"), "not an HDF5 file"),
    "cut at 1 %": (_cut(0.01), "truncated"),
    "cut at 50 %": (_cut(0.5), "truncated"),
    "cut at 99 %": (_cut(0.99), "truncated"),
    "foreign HDF5": (_foreign, "not a flexmbd results file"),
    "newer version": (_attr("version", 99), "format version 99"),
    "no status": (_delete("status"), "the status (dataset status, one byte string) is missing"),
    "status a number": (_replace("status", np.array([1.0])), "the status (dataset status"),
    "model record not JSON": (_attr("model/json", "{not json"), "the model record (model/json) is not valid JSON"),
    "model record a list": (_attr("model/json", "[1, 2]"), "does not describe a valid model"),
    "model record without its description": (
        _attr("model/json", json.dumps({"format": "flexmbd-model", "version": 2, "gravity": [0, 0]})),
        "no 'description'",
    ),
    "model record, unknown declaration": (_attr("model/json", _model([["__init__", [], {}]])), "unknown declaration"),
    "model record, method not a declaration": (_attr("model/json", _model([["simulate", [1.0], {}]])), "unknown"),
    "model record, unknown value type": (
        _attr("model/json", _model([["add_rigid_body", ["b", 1, 1, {"type": "os.system", "cmd": "x"}], {}]])),
        "unknown value type",
    ),
    "model record, wrong arguments": (_attr("model/json", _model([["add_rigid_body", [], {"x": 1}]])), "valid model"),
    "model record, invalid model": (
        _attr("model/json", _model([["add_rigid_body", ["b", -1, 1, [0, 0]], {}]])),
        "mass",
    ),
    "model record, pickled": (_attr("model/json", np.void(pickle.dumps(_Payload()))), "model record"),
    "stats not JSON": (_replace("solver/stats_json", np.frombuffer(b"{", np.uint8)), "solver statistics"),
    "stats a list": (_replace("solver/stats_json", np.frombuffer(b"[]", np.uint8)), "not a JSON object"),
    "stats missing": (_delete("solver/stats_json"), "solver statistics (dataset solver/stats_json, bytes)"),
    "no t": (_delete("t"), "dataset t is missing"),
    "no sensor": (_delete("sensors/tip_y"), "dataset sensors/tip_y is missing"),
    "no reaction": (_delete("reactions/clamp"), "dataset reactions/clamp is missing"),
    "no energy": (_delete("energies/kinetic"), "dataset energies/kinetic is missing"),
    "no constraint violation": (_delete("constraint_violation"), "dataset constraint_violation is missing"),
    "no velocities": (_delete("state/v"), "dataset state/v is missing"),
    "state of the wrong width": (_replace("state/q", np.zeros((3, 5))), "dataset state/q has shape (3, 5)"),
    "sensor as text": (_replace("sensors/tip_x", np.array([b"a", b"b"])), "dataset sensors/tip_x has shape"),
}


def _delete_attr(path: Path, name: str) -> None:
    with h5py.File(path, "r+") as f:
        del f.attrs[name]


def test_a_truncated_file_of_a_killed_run_is_refused_or_read_up_to_its_damage_within_seconds(
    killed_file: Path, tmp_path: Path
):
    """Reading a damaged file left open for writing (SWMR mode) used to retry each metadata read for about 40
    minutes; it now ends within seconds, with ResultsFileError or with the outputs before the damage."""
    with pytest.warns(fm.UnfinishedRunWarning):
        _, intact = fm.read_results(killed_file)
    assert len(intact.t) > 0
    data = killed_file.read_bytes()
    for fraction in (0.05, 0.3, 0.7, 0.95):
        cut = tmp_path / f"cut_{fraction}.h5"
        cut.write_bytes(data[: int(len(data) * fraction)])
        start = time.monotonic()
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", fm.UnfinishedRunWarning)
                _, result = fm.read_results(cut)
        except fm.ResultsFileError as e:
            assert "damaged or truncated" in str(e) or "is missing" in str(e), e
            outcome = "ResultsFileError"
        else:
            np.testing.assert_array_equal(result.t, intact.t[: len(result.t)])
            outcome = "read up to the damaged time"
        assert time.monotonic() - start < 15
        tally("untrusted: killed run's file cut short", outcome, "cut at 5, 30, 70, 95 %")


@pytest.mark.parametrize("damage", DAMAGES, ids=list(DAMAGES))
def test_a_damaged_results_file_gives_a_clear_error_and_exit_2(run_dir: Path, tmp_path: Path, damage: str):
    """A missing dataset or a damaged model record used to be a KeyError ("internal error", exit 1); damaged,
    foreign and truncated files now all raise ResultsFileError and exit with 2 from fatigue and report."""
    directory = tmp_path / "run"
    shutil.copytree(run_dir, directory)
    path = directory / "results.h5"
    make, expected = DAMAGES[damage]
    make(path)
    with pytest.raises(fm.ResultsFileError) as info:
        fm.read_results(path)
    assert isinstance(info.value, fm.FlexmbdError) and isinstance(info.value, ValueError)
    message = str(info.value)
    assert message.startswith(f"{path}: ") and expected in message, message
    assert "\n" not in message
    runner = CliRunner()
    for command in (["fatigue", str(path), "--sn", "eurocode3:160e6"], ["report", str(directory)]):
        result = runner.invoke(app, command)
        assert result.exit_code == 2, (command, result.output, result.exception)
        assert isinstance(result.exception, SystemExit) and "internal error" not in result.stderr
        assert expected in " ".join(result.stderr.replace("│", " ").split()), result.stderr
    assert not MARKER.exists()
    tally("untrusted: damaged results file", "ResultsFileError, exit 2", f"{len(DAMAGES)} kinds of damage")


@pytest.mark.parametrize(
    ("content", "expected"),
    [
        ("{", "not valid JSON"),
        ("[1, 2]", "not a flexmbd-run version 1 file"),
        ('{"format": "flexmbd-run", "version": 1, "report": {"frames": "many"}}', "report.frames"),
        ('{"format": "flexmbd-run", "version": 1, "overrides": [1]}', "overrides must be a list of text"),
        ('{"format": "flexmbd-run", "version": 1, "title": {"a": 1}}', "title"),
        ('{"format": "flexmbd-run", "version": 1, "fatigue": {"beam": "FB", "sn": "x"}}', "fatigue.sn"),
        ('{"format": "flexmbd-run", "version": 1, "mesh_study": {"beam": "FB"}}', "mesh_study"),
        (
            '{"format": "flexmbd-run", "version": 1, "mesh_study": {"beam": "FB", "sensor": "tip_y", "runs": '
            '[{"elements": 2, "results": "../../etc/passwd", "status": "completed", "message": ""}]}}',
            "not a run written by flexmbd run",
        ),
    ],
)
def test_a_damaged_run_json_exits_2_naming_the_field(run_dir: Path, tmp_path: Path, content: str, expected: str):
    """A run.json of the wrong shape used to end in an AttributeError or TypeError ("internal error", exit 1)."""
    directory = tmp_path / "run"
    shutil.copytree(run_dir, directory)
    (directory / "run.json").write_text(content)
    result = CliRunner().invoke(app, ["report", str(directory)])
    assert result.exit_code == 2, (result.output, result.exception)
    assert expected in result.stderr and "internal error" not in result.stderr, result.stderr
    assert result.stderr.strip().count("\n") == 0
    tally("untrusted: damaged run.json", "exit 2 naming the field", "8 kinds of damage")


def test_a_damaged_row_file_runs_its_case_again(tmp_path: Path):
    """A row file that is not JSON, or JSON of another shape, used to stop the sweep with a traceback; the case now
    runs again, as if it had not ended."""
    study_file = tmp_path / "study.toml"
    study_file.write_text(
        f'[study]\nmodel = "{SEED_FILE}"\n[parameters]\n"rigid_body.RB.mass" = ["10 g", "20 g", "30 g"]\n'
        '"solver.t_end" = [0.05]\n"report.times" = [[0.01]]\n"report.mesh_study.elements" = [[2]]\n'
        '[collect]\nmax_stress = false\ndeflection = ["tip"]\n'
    )
    study = load_study(study_file)
    out = tmp_path / "out"
    for case, content in zip(study.cases, ["{not json", "[1, 2, 3]", json.dumps({"case": {"nested": 1}})], strict=True):
        (out / "cases" / case.name).mkdir(parents=True)
        (out / "cases" / case.name / "row.json").write_text(content)
    outcome = run_study(study, out, workers=1, figures=False)
    assert (outcome.ran, outcome.reused) == (3, 0)
    assert list(outcome.table["status"]) == ["completed"] * 3
    for _ in study.cases:
        tally("untrusted: damaged sweep row file", "case run again", "not JSON, a list, a row of another shape")


def test_no_reader_unpickles_or_evaluates(tmp_path: Path):
    """What flexmbd reads back (results files, run.json, model.toml, study rows) goes through JSON, TOML and HDF5
    numbers only: no module loads pickles or evaluates text (the study tables results.parquet/.csv are written,
    never read)."""
    sources = sorted((ROOT / "python" / "flexmbd").rglob("*.py"))
    assert len(sources) > 10
    forbidden = re.compile(r"\bpickle\b|\beval\(|\bexec\(|allow_pickle|read_pickle|np\.load\(|read_parquet|read_csv")
    for source in sources:
        assert not forbidden.search(source.read_text()), source.name
