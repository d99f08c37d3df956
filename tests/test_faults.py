"""Faults from outside, through real processes: ``flexmbd run`` killed with SIGKILL at random moments, stopped with
SIGTERM and Ctrl-C, pointed at an output directory it cannot use, or running out of disk; ``flexmbd sweep`` losing a
worker process or killed outright. Every outcome is a readable results file, a clean exit code and a one-paragraph
message; each case tried is counted in the reliability ledger."""

from __future__ import annotations

import json
import os
import random
import resource
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import flexmbd as fm
import h5py
import numpy as np
import pandas as pd
import psutil
import pytest
from conftest import report
from flexmbd.io.model_file import load_model_file
from reliability import tally

pytestmark = pytest.mark.slow  # processes, fuzz cases, studies or examples: the full tier

ROOT = Path(__file__).resolve().parents[1]
SEED_FILE = ROOT / "examples" / "seed" / "seed.toml"
# 2.5 to 5 s of simulation on one core, then the mesh study; a short report if one is built
LONG = ["--set", "solver.t_end=24", "--set", "report.frames=2", "--set", "report.paraview_stride=1000"]
TIMEOUT = 120.0  # s; a hang fails the test instead of blocking the suite


def _command(*args: str) -> list[str]:
    return [sys.executable, "-m", "flexmbd", *args]


def _start(*args: str, **kwargs) -> subprocess.Popen:
    return subprocess.Popen(_command(*args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kwargs)


def _wait_for(condition, what: str) -> None:
    deadline = time.monotonic() + TIMEOUT
    while not condition():
        assert time.monotonic() < deadline, f"timed out waiting for {what}"
        time.sleep(0.02)


def _one_paragraph_error(stderr: str) -> str:
    """The command's error line; no traceback, no internal error, nothing after it."""
    assert "Traceback" not in stderr and "internal error" not in stderr, stderr
    errors = [line for line in stderr.splitlines() if line.startswith("error: ")]
    assert len(errors) == 1, stderr
    return errors[0]


def _check_consistent(model: fm.Model, result: fm.SimulationResult) -> None:
    """Every dataset has the same rows: the tip sensor equals the beam's end node in the stored state, and t is the
    output grid of 1 ms."""
    end = model.assemble().node_dofs("FB")[-1]
    np.testing.assert_allclose(result.sensors["tip_x"], result.q[:, end], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(result.sensors["tip_y"], result.q[:, end + 1], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(result.t, 1e-3 * np.arange(len(result.t)), atol=1e-9)
    for values in (*result.reactions.values(), result.energies.kinetic, result.constraint_violation, result.lam):
        assert len(values) == len(result.t) and np.isfinite(values).all()


def test_sigkill_during_a_run_leaves_a_readable_results_file(tmp_path: Path):
    """Nine runs killed at seeded random moments, from start-up to the mesh study: each results file opens with
    read_results and with h5py (SWMR), says the run did not finish, and holds a prefix of the uninterrupted run's
    outputs bit for bit, consistent across datasets; fatigue and report on a killed run say it did not finish."""
    rng = random.Random(20240)
    moments = sorted(rng.uniform(0.3, 3.5) for _ in range(9))
    killed: list[tuple[Path, float]] = []  # directory, wall time from the last write to the kill [s]
    for k, moment in enumerate(moments):
        out = tmp_path / f"kill_{k}"
        process = _start("run", str(SEED_FILE), "--out", str(out), "--no-report", *LONG)
        time.sleep(moment)
        killed_at = time.time()
        process.kill()
        process.communicate(timeout=TIMEOUT)
        assert process.returncode == -signal.SIGKILL
        results = out / "results.h5"
        if not results.exists():
            tally("kills: SIGKILL during flexmbd run", "before the simulation started: no results file")
            continue
        with h5py.File(results, "r", swmr=True) as f:
            in_mesh_study = f["status"][0] == b"completed"
        if in_mesh_study:  # the main run had ended: the file being written was the newest of the mesh study
            studied = list((out / "mesh_study").glob("*.h5"))
            if not studied:
                tally("kills: SIGKILL during flexmbd run", "after the main run, before the mesh study's first file")
                continue
            results = max(studied, key=lambda path: path.stat().st_mtime_ns)
        with pytest.warns(fm.UnfinishedRunWarning, match=r"did not finish \(killed or still running\)"):
            model, result = fm.read_results(results)
        assert result.status == "running"
        if in_mesh_study:
            np.testing.assert_allclose(result.t, 1e-3 * np.arange(len(result.t)), atol=1e-9)
            assert all(len(v) == len(result.t) for v in result.sensors.values())
            tally("kills: SIGKILL during flexmbd run", "in the mesh study: main results complete, study file readable")
            continue
        with h5py.File(results, "r", swmr=True) as f:
            assert f["status"][0] == b"running" and f.attrs["format"] == "flexmbd-results"
            assert all(f[name].shape[0] >= len(result.t) for name in ("t", "state/q", "sensors/tip_y"))
        if len(result.t):
            _check_consistent(model, result)
            killed.append((out, killed_at - results.stat().st_mtime))
        tally(
            "kills: SIGKILL during flexmbd run",
            "results file readable, did not finish" if len(result.t) else "results file readable, no outputs yet",
            "flexmbd run of the seed example (24 s simulated) killed with SIGKILL at seeded random moments",
        )
    assert len(killed) >= 5, "most kills should land during the main run"
    # the outputs of every killed run are those of the uninterrupted run, bit for bit
    partials = {}
    for directory, _ in killed:
        with pytest.warns(fm.UnfinishedRunWarning):
            partials[directory] = fm.read_results(directory / "results.h5")[1]
    loaded = load_model_file(SEED_FILE, ["solver.t_end=24"])
    longest = max(p.t[-1] for p in partials.values())
    start = time.perf_counter()
    reference = loaded.build().simulate(longest + 0.01, loaded.tables.solver.options(True))
    rate = reference.t[-1] / (time.perf_counter() - start)
    for partial in partials.values():
        n = len(partial.t)
        np.testing.assert_array_equal(partial.t, reference.t[:n])
        np.testing.assert_array_equal(partial.q, reference.q[:n])
        np.testing.assert_array_equal(partial.sensors["sigma_e1_mid_top"], reference.sensors["sigma_e1_mid_top"][:n])
    lost = max(since for _, since in killed)
    report("SIGKILL", kills=len(moments), wall_s_since_last_write=lost, rate=rate, simulated_s_lost=lost * rate)
    # the commands reading a killed run say so, in one paragraph, and still work
    directory = killed[-1][0]
    done = subprocess.run(
        _command("fatigue", str(directory / "results.h5"), "--sn", "eurocode3:160e6"),
        capture_output=True,
        text=True,
        timeout=TIMEOUT,
    )
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stderr
    assert "warning: " in done.stderr and "did not finish (killed or still running)" in done.stderr
    done = subprocess.run(_command("report", str(directory)), capture_output=True, text=True, timeout=TIMEOUT)
    assert done.returncode == 0 and "did not finish (killed or still running)" in done.stderr, done.stderr
    assert "Run did not finish (killed or still running)" in (directory / "report.html").read_text()


def _signal_during_run(out: Path, signum: int, delay: float) -> tuple[subprocess.Popen, str]:
    """A long `flexmbd run` of the seed example into ``out`` sent ``signum`` ``delay`` s after its results file
    appeared; the ended process and its stderr."""
    process = _start("run", str(SEED_FILE), "--out", str(out), "--no-report", *LONG)
    _wait_for(lambda: (out / "results.h5").exists(), "the results file")
    time.sleep(delay)
    process.send_signal(signum)
    _, stderr = process.communicate(timeout=TIMEOUT)
    return process, stderr


def test_sigterm_saves_everything_like_ctrl_c_with_exit_143(tmp_path: Path):
    """SIGTERM (timeout, batch schedulers, docker stop) used to leave status "running" and no sensors.csv or
    run.json."""
    process, stderr = _signal_during_run(tmp_path, signal.SIGTERM, 0.8)
    assert process.returncode == 143, stderr
    assert "terminated by SIGTERM" in _one_paragraph_error(stderr)
    _, result = fm.read_results(tmp_path / "results.h5")
    with h5py.File(tmp_path / "results.h5") as f:  # closed properly: a plain open works
        assert (f["status"][0], f["message"][:].tobytes()) == (b"interrupted", b"terminated by SIGTERM")
    run = json.loads((tmp_path / "run.json").read_text())
    assert (run["status"], run["message"]) == ("interrupted", "terminated by SIGTERM")
    table = np.loadtxt(tmp_path / "sensors.csv", delimiter=",", skiprows=2)
    np.testing.assert_array_equal(table[:, 0], result.t)
    assert 0 < result.t[-1] < 24
    tally("kills: SIGTERM during flexmbd run", "exit 143, everything saved", "SIGTERM 0.8 s into the simulation")


def test_ctrl_c_leaves_the_reason_in_the_results_file(tmp_path: Path):
    """The results file of a run interrupted with Ctrl-C had an empty message."""
    process, stderr = _signal_during_run(tmp_path, signal.SIGINT, 0.5)
    assert process.returncode == 130, stderr
    assert "interrupted by the user (Ctrl-C)" in _one_paragraph_error(stderr)
    with h5py.File(tmp_path / "results.h5") as f:
        assert (f["status"][0], f["message"][:].tobytes()) == (b"interrupted", b"interrupted by the user (Ctrl-C)")
    tally("kills: SIGINT (Ctrl-C) during flexmbd run", "exit 130, reason recorded", "SIGINT 0.5 s into the run")


@pytest.mark.parametrize(
    ("target", "expected"),
    [
        ("a_file", "exists and is not a directory"),
        ("/dev/null", "exists and is not a directory"),
        ("a_file/run", "Not a directory"),
        ("/sys/flexmbd_out", "cannot be used as the output directory"),  # a read-only file system, even for root
        ("/sys", "cannot be used as the output directory"),  # an existing directory nothing can be written in
    ],
)
def test_an_unusable_output_directory_exits_2_before_the_run(tmp_path: Path, target: str, expected: str):
    """An --out that cannot be written used to end in "internal error, please report it" with exit 1."""
    (tmp_path / "a_file").write_text("not a directory")
    out = target if target.startswith("/") else str(tmp_path / target)
    for command in ("run", "sweep"):
        source = str(SEED_FILE) if command == "run" else str(ROOT / "examples" / "seed" / "tip_mass_study.toml")
        done = subprocess.run(
            _command(command, source, "--out", out), capture_output=True, text=True, timeout=TIMEOUT, cwd=tmp_path
        )
        assert done.returncode == 2, done.stderr
        message = _one_paragraph_error(done.stderr)
        assert message.startswith(f"error: {out}: ") and expected in message, message
        tally("faults: unusable output directory", "exit 2 before the run", "a file, /dev/null, read-only paths")
    assert (tmp_path / "a_file").read_text() == "not a directory"


def _disk_limit(size: int):
    def limit() -> None:  # in the child: files cannot grow past `size` bytes, as on a full disk
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (size, size))

    return limit


@pytest.mark.parametrize("limit", [3_000, 40_000, 6_000_000, 12_000_000])
def test_a_full_disk_exits_1_naming_what_was_kept(tmp_path: Path, limit: int):
    """A disk filling during the run (a file-size limit in the child process) used to end in an internal error
    and a results file that HDF5 could not close; now exit 1 with what was kept, and the results written stay
    readable."""
    args = ("run", str(SEED_FILE), "--out", str(tmp_path), "--no-report", "--set", "solver.t_end=16")
    done = subprocess.run(
        _command(*args), capture_output=True, text=True, timeout=TIMEOUT, preexec_fn=_disk_limit(limit)
    )
    assert done.returncode == 1, done.stderr
    message = _one_paragraph_error(done.stderr)
    # the system's reason as HDF5 passes it on: "File too large", at some writes "file too large"
    assert "results.h5" in message and "file too large" in message.lower() and "Kept in" in message, message
    assert "model.toml" in message and "run.json" in message  # written before the disk filled
    results = tmp_path / "results.h5"
    if results.exists():
        with pytest.warns(fm.UnfinishedRunWarning):
            model, result = fm.read_results(results)
        assert len(result.t) or limit < 10_000_000  # a few MB hold the first chunks (about 1.2 kB an output)
        if len(result.t):
            _check_consistent(model, result)
            assert f"t = {result.t[-1]:.6g} s" in message
        outcome = "exit 1, results kept and readable" if len(result.t) else "exit 1, results file readable, no outputs"
    else:
        assert "cannot create the results file" in message
        outcome = "exit 1, results file could not be created"
    if (tmp_path / "sensors.csv").exists():
        assert "sensors.csv" in message.split("Kept in")[1]
    tally("faults: disk full during flexmbd run", outcome, "RLIMIT_FSIZE of 3 kB, 40 kB, 6 MB and 12 MB on the process")


def _study(tmp_path: Path, masses: list[str], t_end: float) -> Path:
    path = tmp_path / "study.toml"
    values = ", ".join(f'"{m}"' for m in masses)
    path.write_text(
        f'[study]\nmodel = "{SEED_FILE}"\n\n[parameters]\n"rigid_body.RB.mass" = [{values}]\n'
        f'"solver.t_end" = [{t_end}]\n"report.mesh_study.elements" = [[8]]\n\n'
        '[collect]\nmax_stress = false\ndeflection = ["tip"]\n'
    )
    return path


def _case_worker(sweep: subprocess.Popen, case: str) -> psutil.Process | None:
    """The worker process that has the case's results file open."""
    for child in psutil.Process(sweep.pid).children(recursive=True):
        try:
            if any(f.path.endswith(f"/cases/{case}/results.h5") for f in child.open_files()):
                return child
        except psutil.Error:
            continue
    return None


def test_a_killed_worker_runs_its_case_again_then_records_it_as_failed(tmp_path: Path):
    """A case whose worker dies once is run again and completes; one whose worker dies on both tries is recorded as
    failed ("worker died"); the table has every case (Dask no longer retries a killed worker's case without end)."""
    out = tmp_path / "out"
    sweep = _start("sweep", str(_study(tmp_path, ["10 g", "20 g"], 6.0)), "--out", str(out), "--workers", "1")
    kills = {"case_0": 1, "case_1": 2}
    victims: set[int] = set()
    while sweep.poll() is None:
        for case, count in kills.items():
            worker = _case_worker(sweep, case)
            if worker is not None and count and worker.pid not in victims:
                time.sleep(0.2)  # inside the simulation
                worker.kill()
                victims.add(worker.pid)
                kills[case] -= 1
                tally("kills: SIGKILL of a sweep worker", "case re-run or recorded as failed", "2 cases, 1 worker")
        time.sleep(0.02)
    _, stderr = sweep.communicate(timeout=TIMEOUT)
    assert kills == {"case_0": 0, "case_1": 0}
    assert sweep.returncode == 1 and "case_1" in _one_paragraph_error(stderr)
    table = json.loads((out / "cases" / "case_1" / "row.json").read_text())
    assert table["status"] == "failed" and table["error"].startswith("worker died") and "2 times" in table["error"]
    rows = pd.read_parquet(out / "results.parquet")
    assert list(rows["case"]) == ["case_0", "case_1"] and list(rows["status"]) == ["completed", "failed"]
    assert rows["tip_max_deflection"].iloc[0] > 0.1


def test_a_sweep_killed_outright_resumes_with_only_the_unfinished_cases(tmp_path: Path):
    """SIGKILL of the flexmbd sweep process: its workers end with it, and the same command then runs only the
    cases without a row, reusing the ended one untouched."""
    out = tmp_path / "out"
    args = ("sweep", str(_study(tmp_path, ["10 g", "20 g", "30 g"], 2.5)), "--out", str(out), "--workers", "1")
    sweep = _start(*args)
    _wait_for(lambda: (out / "cases" / "case_0" / "row.json").exists(), "the first case to end")
    _wait_for(lambda: _case_worker(sweep, "case_1") is not None, "the second case to start")
    workers = psutil.Process(sweep.pid).children(recursive=True)
    sweep.kill()
    sweep.communicate(timeout=TIMEOUT)
    _, alive = psutil.wait_procs(workers, timeout=30)
    assert not alive, "the workers outlived the killed sweep"
    stamp = (out / "cases" / "case_0" / "row.json").stat().st_mtime_ns
    done = subprocess.run(_command(*args), capture_output=True, text=True, timeout=TIMEOUT)
    assert done.returncode == 0, done.stderr
    assert "3 cases (2 run now, 1 reused)" in done.stdout
    assert (out / "cases" / "case_0" / "row.json").stat().st_mtime_ns == stamp
    rows = [json.loads((out / "cases" / f"case_{k}" / "row.json").read_text()) for k in range(3)]
    assert [row["status"] for row in rows] == ["completed"] * 3
    tally("kills: SIGKILL of flexmbd sweep", "resumed, only unfinished cases run", "3 cases, killed in the second")


def test_sigterm_stops_a_sweep_with_exit_143_and_the_table_of_ended_cases(tmp_path: Path):
    """SIGTERM of flexmbd sweep is an interruption like Ctrl-C, with its own exit code."""
    out = tmp_path / "out"
    sweep = _start("sweep", str(_study(tmp_path, ["10 g", "20 g"], 2.5)), "--out", str(out), "--workers", "1")
    _wait_for(lambda: (out / "cases" / "case_0" / "row.json").exists(), "the first case to end")
    sweep.send_signal(signal.SIGTERM)
    _, stderr = sweep.communicate(timeout=TIMEOUT)
    assert sweep.returncode == 143, stderr
    message = _one_paragraph_error(stderr)
    assert "terminated by SIGTERM" in message and "run the same command to resume" in message
    assert "case_0" in (out / "results.csv").read_text()
    tally("kills: SIGTERM of flexmbd sweep", "exit 143, table of ended cases", "2 cases, SIGTERM after the first")


def test_no_stale_file_of_an_earlier_run_passes_for_a_killed_one(tmp_path: Path):
    """A run killed in a directory of an earlier, completed run left that run's results.h5 and sensors.csv beside
    its own run.json; they are removed before the new run starts."""
    short = ("run", str(SEED_FILE), "--out", str(tmp_path), "--no-report", "--set", "solver.t_end=0.7")
    subprocess.run(_command(*short), capture_output=True, timeout=TIMEOUT, check=True)
    shutil.copy(tmp_path / "run.json", tmp_path / "summary.json")  # stands for a report of the earlier run
    results = tmp_path / "results.h5"
    earlier = results.stat().st_mtime_ns
    process = _start("run", str(SEED_FILE), "--out", str(tmp_path), "--no-report", *LONG)
    _wait_for(lambda: json.loads((tmp_path / "run.json").read_text())["status"] == "running", "the new run.json")
    assert not results.exists() or results.stat().st_mtime_ns != earlier  # gone before the new run.json
    _wait_for(lambda: results.exists() and results.stat().st_size > 100_000, "the new results")
    process.kill()
    process.communicate(timeout=TIMEOUT)
    assert not (tmp_path / "sensors.csv").exists() and not (tmp_path / "summary.json").exists()
    with pytest.warns(fm.UnfinishedRunWarning):
        _, result = fm.read_results(tmp_path / "results.h5")
    assert result.status == "running" and os.path.getsize(tmp_path / "model.toml") > 0
    tally("kills: SIGKILL during flexmbd run", "results file readable, did not finish", "")


def test_the_sigterm_handler_raises_once_and_is_restored():
    """Inside ``sigterm_interrupts`` SIGTERM raises ``Terminated`` (a KeyboardInterrupt, so a run stops as for
    Ctrl-C) once, later ones are ignored while the results are saved, and the previous handler is back afterwards."""
    from flexmbd.job import Terminated, sigterm_interrupts

    before = signal.getsignal(signal.SIGTERM)
    with sigterm_interrupts() as seen:
        with pytest.raises(KeyboardInterrupt, match="terminated by SIGTERM") as info:
            signal.raise_signal(signal.SIGTERM)
        signal.raise_signal(signal.SIGTERM)  # ignored
    assert seen.received and isinstance(info.value, Terminated)
    assert signal.getsignal(signal.SIGTERM) is before


def test_a_sigterm_swallowed_where_it_landed_still_stops_the_run(tmp_path: Path):
    """The SIGTERM handler's exception landed in a weakref callback, where Python ignores exceptions, and the run
    went on to its end with exit 0."""
    from flexmbd.job import SignalSeen, run_model_file

    loaded = load_model_file(SEED_FILE, ["solver.t_end=24"])
    seen = SignalSeen(received=True)  # the handler ran, its exception was swallowed
    outcome = run_model_file(loaded, tmp_path, report=False, progress=seen.checked(lambda label, t_end: print))
    assert (outcome.status, outcome.message) == ("interrupted", "terminated by SIGTERM")
    _, result = fm.read_results(tmp_path / "results.h5")
    assert 0 < result.t[-1] < 24
