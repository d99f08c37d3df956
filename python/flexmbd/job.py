"""A run of a model file into an output directory (what ``flexmbd run`` does). SI units throughout.

The directory receives (layout in ``docs/report.md``):

- ``model.toml``: the model file as run, overrides applied;
- ``run.json``: how the run went and what the report needs, written first with status "running" and again when the
  run has ended;
- ``results.h5``: the main simulation with the full state (``flexmbd.io.results_file``), written while it runs;
- ``sensors.csv``: ``t`` [s] and one column per sensor column, a names row and a units row;
- ``mesh_study/elements_N.h5``: the mesh study's runs (sensors only), if the file defines one;
- ``report.html`` with ``figures/``, ``paraview/`` and ``summary.json``, unless the report is switched off.

A failed or interrupted simulation (Ctrl-C, or SIGTERM inside ``sigterm_interrupts``) leaves every output up to the
last converged step in these files. Whenever the process stops, even killed, each file is complete as far as it
goes: ``results.h5`` is crash-consistent, the others are written under a temporary name and renamed.
"""

from __future__ import annotations

import json
import signal
import sys
import tempfile
import time
import unicodedata
import warnings
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import tomli_w

from flexmbd.errors import OutputError, QualityWarning, ResultsWriteError, SolverError
from flexmbd.io.model_file import LoadedModel
from flexmbd.io.results_format import INTERRUPTED, written_whole
from flexmbd.io.run_record import RUN_FORMAT, RUN_VERSION
from flexmbd.io.sensors_csv import write_sensors_csv
from flexmbd.model.model import Model
from flexmbd.post.results import COMPLETED, SimulationResult

# progress(label, t_end) → a callback called with the simulated time t [s]
ProgressFactory = Callable[[str, float], Callable[[float], None]]

TERMINATED = "terminated by SIGTERM"
# files of an earlier run into the same directory, which must not pass for this run's
STALE = ("results.h5", "sensors.csv", "summary.json", "report.html")


class Terminated(KeyboardInterrupt):
    """SIGTERM (sent by timeout, batch schedulers, docker stop) as an interrupt: a run stops and saves what it
    computed as for Ctrl-C."""


@dataclass
class SignalSeen:
    """Whether SIGTERM arrived while ``sigterm_interrupts`` was active."""

    received: bool = False

    def checked(self, progress: ProgressFactory) -> ProgressFactory:
        """``progress`` whose callbacks raise ``Terminated`` once SIGTERM has arrived. The handler raises where the
        signal lands, but there Python may swallow it (in a weakref callback or a finalizer); a progress callback,
        called by the core about every 0.2 s, is a place where it always stops the run."""

        def factory(label: str, t_end: float) -> Callable[[float], None]:
            update = progress(label, t_end)

            def checked_update(t: float) -> None:
                if self.received:
                    raise Terminated(TERMINATED)
                update(t)

            return checked_update

        return factory


@contextmanager
def sigterm_interrupts() -> Iterator[SignalSeen]:
    """While active, SIGTERM raises ``Terminated`` (the core runs Python's signal handlers about every 0.2 s, so a
    simulation stops as for Ctrl-C); further SIGTERMs are ignored while what was computed is saved. The previous
    handler is restored on exit. Main thread only (a rule of Python's signal handlers). Where Python swallows the
    exception (a weakref callback, a finalizer) it is not printed: the next progress call stops the run instead."""
    seen = SignalSeen()
    unraisable = sys.unraisablehook

    def quiet(report: Any) -> None:
        if not isinstance(report.exc_value, Terminated):
            unraisable(report)

    def handler(_signum: int, _frame: Any) -> None:
        seen.received = True
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        raise Terminated(TERMINATED)

    previous = signal.signal(signal.SIGTERM, handler)
    sys.unraisablehook = quiet
    try:
        yield seen
    finally:
        signal.signal(signal.SIGTERM, previous)
        sys.unraisablehook = unraisable


def output_directory(out: str | Path) -> Path:
    """``out``, created if needed and checked by creating a file in it; ``OutputError`` saying why it cannot be
    used (it is a file or a device, it cannot be created, or nothing can be written in it)."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise OutputError(f"{out}: exists and is not a directory; the output needs a directory (created if needed)")
    try:
        out.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=out):
            pass
    except OSError as e:
        raise OutputError(f"{out}: cannot be used as the output directory: {e.strerror or e}") from None
    return out


def _write(path: Path, text: str) -> None:
    with written_whole(path) as partial:
        partial.write_text(text, encoding="utf-8")


def _comment(text: str) -> str:
    """``text`` as one TOML comment line: a line break would end the comment (and let the rest be read as keys), and
    control characters are not allowed in comments."""
    return "# " + "".join(" " if unicodedata.category(c) == "Cc" and c != "\t" else c for c in text) + "\n"


def recorded_model(loaded: LoadedModel) -> str:
    """The text of ``model.toml``: comments saying what was run, then the document as run, which parses back to
    exactly ``loaded.data``."""
    header = _comment(f"{loaded.tables.title or 'flexmbd model'}: {loaded.path} as run")
    return header + "".join(_comment(f"--set {o}") for o in loaded.overrides) + tomli_w.dumps(loaded.data)


@dataclass
class RunOutcome:
    """How a run ended: ``status`` of the main simulation (completed, failed, interrupted), its ``message``, the
    mesh-study runs that failed (``failed_variants``: label → message), the files that could not be written
    (``write_errors``: file → what happened and what it keeps), the files complete as they are (``saved``), and the
    report or why it was not built."""

    directory: Path
    status: str
    message: str = ""
    failed_variants: dict[str, str] = field(default_factory=dict)
    write_errors: dict[str, str] = field(default_factory=dict)
    saved: list[str] = field(default_factory=list)
    report: Path | None = None
    report_error: str = ""

    @property
    def ok(self) -> bool:
        return self.status == "completed" and not (self.failed_variants or self.write_errors or self.report_error)

    @property
    def warned(self) -> bool:
        """The run completed, but its own quality checks found problems (in ``message``)."""
        return self.status == "completed_with_warnings"


@dataclass
class _Simulation:
    result: SimulationResult | None  # None when nothing was computed
    status: str
    message: str
    write_error: str = ""


def _simulate(
    loaded: LoadedModel, model: Model, path: Path, record_state: bool, progress: Callable[[float], None] | None
) -> _Simulation:
    """Runs ``model`` (built from ``loaded``) into the results file ``path``."""
    try:
        with warnings.catch_warnings():  # the findings are in the status and the message
            warnings.simplefilter("ignore", QualityWarning)
            result = loaded.simulate(record_state, model=model, progress=progress, results_file=path)
    except SolverError as e:
        return _Simulation(e.results, "failed", str(e))  # type: ignore[attr-defined]
    except ResultsWriteError as e:
        return _Simulation(getattr(e, "results", None), "failed", str(e), str(e))
    except KeyboardInterrupt as e:  # Ctrl-C, or SIGTERM as Terminated
        return _Simulation(getattr(e, "results", None), "interrupted", str(e) or INTERRUPTED)
    if progress:
        progress(loaded.tables.solver.t_end)
    return _Simulation(result, result.status, "; ".join(result.warnings))


def _run_info(
    loaded: LoadedModel, status: str, message: str, wall_time: float | None, runs: list[dict[str, Any]]
) -> dict[str, Any]:
    tables = loaded.tables
    study, fatigue = tables.report.mesh_study, tables.fatigue
    return {
        "format": RUN_FORMAT,
        "version": RUN_VERSION,
        "units": "SI",
        "model_file": loaded.path,
        "title": tables.title,
        "description": tables.description,
        "assumptions": list(tables.assumptions),
        "overrides": list(loaded.overrides),
        "status": status,
        "message": message,
        "wall_time": wall_time,
        "t_end": tables.solver.t_end,
        "start": tables.solver.start,
        "static": tables.static.model_dump() if tables.solver.start == "static" else None,
        "output_interval": tables.solver.output_interval,
        "state_interval": tables.solver.state_interval,
        "report": tables.report.model_dump(exclude={"mesh_study", "enabled"}),
        "mesh_study": None if study is None else {"beam": study.beam, "sensor": study.sensor, "runs": runs},
        "fatigue": None if fatigue is None else fatigue.model_dump(),
    }


def _reason(error: OSError) -> str:
    return error.strerror or str(error)


def _mesh_study(
    loaded: LoadedModel, out: Path, progress: ProgressFactory | None, outcome: RunOutcome
) -> list[dict[str, Any]]:
    """Runs the mesh study into ``out/mesh_study``, recording failures in ``outcome``; the runs for run.json."""
    study, t_end = loaded.tables.report.mesh_study, loaded.tables.solver.t_end
    assert study is not None
    try:
        (out / "mesh_study").mkdir(exist_ok=True)
    except OSError as e:
        outcome.write_errors["mesh_study"] = f"cannot create {out / 'mesh_study'}: {_reason(e)}"
        return []
    runs: list[dict[str, Any]] = []
    for n in study.elements:
        variant = loaded.mesh_variant(n)
        name = f"mesh_study/elements_{n}.h5"
        bar = progress and progress(f"{Path(loaded.path).stem} {study.beam} × {n}", t_end)
        run = _simulate(variant, variant.build(), out / name, False, bar)
        runs.append({"elements": n, "results": name, "status": run.status, "message": run.message})
        if run.status not in COMPLETED:
            outcome.failed_variants[f"{study.beam} with {n} elements"] = run.message
        if run.write_error:
            outcome.write_errors[name] = run.write_error
        if run.status == "interrupted":
            outcome.status, outcome.message = run.status, run.message
        if run.write_error or run.status == "interrupted":
            break
    return runs


def run_model_file(
    loaded: LoadedModel, out: str | Path, *, report: bool = True, progress: ProgressFactory | None = None
) -> RunOutcome:
    """Simulates ``loaded`` into the directory ``out`` (created if needed), runs its mesh study and writes the
    report. Model errors raise ``ModelFileError`` and an unusable directory ``OutputError``, both before anything
    is computed; solver failures, Ctrl-C and files that cannot be written (a full disk) do not raise: they are in
    the outcome, with everything computed and written so far kept."""
    tables = loaded.tables
    model = loaded.build()  # every model error surfaces before the directory is touched
    out = output_directory(out)
    start = time.perf_counter()
    try:
        for name in STALE:
            (out / name).unlink(missing_ok=True)
        _write(out / "model.toml", recorded_model(loaded))
        _write(out / "run.json", json.dumps(_run_info(loaded, "running", "", None, [])))
    except OSError as e:
        raise OutputError(f"{out}: cannot write the run's files there: {_reason(e)}") from None

    label = Path(loaded.path).stem
    bar = progress and progress(label, tables.solver.t_end)
    main = _simulate(loaded, model, out / "results.h5", True, bar)
    outcome = RunOutcome(out, main.status, main.message)
    if main.write_error:
        outcome.write_errors["results.h5"] = main.write_error
    if main.result is not None:
        try:
            write_sensors_csv(main.result, out / "sensors.csv")
        except OSError as e:
            outcome.write_errors["sensors.csv"] = f"cannot write {out / 'sensors.csv'}: {_reason(e)}"

    study = tables.report.mesh_study is not None and main.status in COMPLETED and not outcome.write_errors
    runs = _mesh_study(loaded, out, progress, outcome) if study else []

    info = _run_info(loaded, main.status, main.message, time.perf_counter() - start, runs)
    try:
        _write(out / "run.json", json.dumps(info, indent=2))
    except OSError as e:
        outcome.write_errors["run.json"] = f"cannot write {out / 'run.json'}: {_reason(e)} (it says status running)"
    outcome.saved = [
        f"{name} (partly)" if name in outcome.write_errors else name
        for name in ("model.toml", "run.json", "results.h5", "sensors.csv")
        if (out / name).is_file()
    ]
    if report and tables.report.enabled and outcome.status != "interrupted" and not outcome.write_errors:
        from flexmbd.report.report import write_report

        try:
            outcome.report = write_report(out, main.result if main.status in COMPLETED else None)
        except Exception as e:  # the results are saved; a report that cannot be drawn must not hide them
            outcome.report_error = f"{type(e).__name__}: {e}"
    return outcome
