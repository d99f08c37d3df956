"""Running a study's cases in parallel with Dask: a local cluster of processes by default, or an existing cluster
given by its scheduler address. SI units throughout.

The output directory receives:

- ``cases/<case>/results.h5``: each case's results file (full state), and ``cases/<case>/row.json``: its row of the
  table, written when the case has ended (completed, failed or invalid);
- ``results.parquet`` and ``results.csv``: one row per case: ``case``, ``status``, ``error``, the parameters (SI),
  ``wall_time`` [s] and the collected quantities (stress in Pa, lengths in m, times in s);
- ``figures/``: each response against each parameter, and the sensitivity ranking (``sensitivity.csv`` too).

Running the same study into the same directory again skips every case that has ended with the same overrides
(failed ones too, unless ``retry_failed``), also after the sweep was killed: a case has ended when its row file
exists, and the table is rebuilt from the row files. A case whose worker process dies (killed, out of memory) is
run once more on another worker, then recorded as failed ("worker died"). A case runs under a lock on its directory,
so a second run of it (a sweep started again while the tasks of a killed one still run on an external cluster)
waits for the first and takes its row.

Nothing read back executes code: row files are JSON, and a damaged one (not JSON, not a row of this case) makes
the case run again.
"""

from __future__ import annotations

import fcntl
import itertools
import json
import logging
import os
import time
import warnings
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from flexmbd.io.results_format import written_whole
from flexmbd.job import output_directory
from flexmbd.post.results import COMPLETED
from flexmbd.study.study import STATISTICS, Case, CollectTable, Study

ROW_FILE, LOCK_FILE = "row.json", ".lock"
ALLOWED_FAILURES = 1  # a local cluster runs a case whose worker died once more, then records it as failed


def collect(result: Any, spec: CollectTable) -> dict[str, Any]:
    """The quantities ``spec`` asks for from one simulation result."""
    row: dict[str, Any] = {}
    if spec.max_stress:
        peak = result.max_stress()
        if peak is not None:
            row.update(
                max_stress=peak.abs_stress,
                max_stress_signed=peak.stress,
                max_stress_time=peak.time,
                max_stress_beam=peak.beam,
                max_stress_arc_length=peak.arc_length,
                max_stress_fibre=peak.fibre,
            )
    for sensor in spec.deflection:
        x, y = result.sensors[f"{sensor}_x"], result.sensors[f"{sensor}_y"]
        distance = np.hypot(x - x[0], y - y[0])
        k = int(np.argmax(distance))
        row[f"{sensor}_max_deflection"] = float(distance[k])
        row[f"{sensor}_max_deflection_time"] = float(result.sensor_times[f"{sensor}_x"][k])
    for stats in spec.sensors:
        values = result.sensors[stats.column]
        for name in stats.statistics:
            row[f"{stats.column}_{name}"] = float(STATISTICS[name](values))
    if spec.fatigue is not None:
        from flexmbd.post.fatigue import assess_beam, parse_mean_stress, parse_sn_curve

        f = spec.fatigue
        beam = assess_beam(
            result,
            f.beam,
            parse_sn_curve(f.sn),
            mean_stress=parse_mean_stress(f.mean_stress),
            t_start=f.t_start,
            t_end=f.t_end,
            cycle=f.cycle,
        )
        summary = beam.to_dict()
        row.update(
            damage_per_repeat=summary["worst_damage_per_repeat"],
            life_repeats=summary["life_repeats"],
            life_hours=summary["life_hours"],
            life_cycles=summary["life_cycles"],
        )
        for k, spot in enumerate(summary["hot_spots"][: spec.hot_spots], 1):
            row[f"hot_spot_{k}_damage"] = spot["damage"]
            row[f"hot_spot_{k}_life_repeats"] = spot["life_repeats"]
            row[f"hot_spot_{k}_life_hours"] = spot["life_hours"]
            row[f"hot_spot_{k}_arc_length"] = spot["arc_length"]
            row[f"hot_spot_{k}_fibre"] = spot["fibre"]
    if spec.passages:
        from flexmbd.post.passage import pantographs, passage

        for pantograph in pantographs(result):
            p = passage(result, pantograph)
            statistics = {} if p.statistics is None else vars(p.statistics)
            row.update({f"{pantograph}_{key}": float(value) for key, value in statistics.items()})
            row[f"{pantograph}_max_uplift"] = float(p.max_uplift.max())
    return row


@contextmanager
def _case_lock(directory: Path) -> Iterator[None]:
    """Held while the case in ``directory`` runs (released by the system when the process dies)."""
    with open(directory / LOCK_FILE, "w") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        yield


def _write_row(directory: Path, row: dict[str, Any]) -> None:
    with written_whole(directory / ROW_FILE) as partial:
        partial.write_text(json.dumps(row))


def run_case(
    model_path: str, case: Case, case_dir: str, spec: CollectTable, retry_failed: bool = False
) -> dict[str, Any]:
    """Runs one case (in a Dask worker) into ``case_dir`` and returns its row; never raises: a model or solver
    error becomes ``status`` "invalid" or "failed" with the message in ``error``. The row is also written to
    ``case_dir/row.json``, last, so that a row file means the case has ended. If another run of the case holds
    its directory, this one waits and returns that run's row."""
    directory = Path(case_dir)
    directory.mkdir(parents=True, exist_ok=True)
    with _case_lock(directory):
        ended = _finished_row(case, directory, retry_failed)
        return ended if ended is not None else _run_case(model_path, case, directory, spec)


def _run_case(model_path: str, case: Case, directory: Path, spec: CollectTable) -> dict[str, Any]:
    from flexmbd.errors import ModelError, QualityWarning, SolverError
    from flexmbd.io.model_file import load_model_file

    start = time.perf_counter()
    row: dict[str, Any] = {"case": case.name, "key": case.key, "status": "completed", "error": "", **case.values}
    try:
        loaded = load_model_file(model_path, case.overrides)
        with warnings.catch_warnings():  # the findings go into the row
            warnings.simplefilter("ignore", QualityWarning)
            result = loaded.simulate(results_file=directory / "results.h5")
        row.update(status=result.status, error="; ".join(result.warnings))
        row.update(collect(result, spec))
    except ModelError as e:
        row.update(status="invalid", error=str(e))
    except SolverError as e:
        row.update(status="failed", error=str(e))
    except Exception as e:  # a case must never take the study down; the message says what went wrong
        row.update(status="failed", error=f"{type(e).__name__}: {e}")
    row["wall_time"] = time.perf_counter() - start
    _write_row(directory, row)
    return row


@dataclass
class SweepOutcome:
    """The table (a pandas DataFrame, one row per case), how many cases ran now and how many were reused."""

    table: Any
    ran: int
    reused: int
    directory: Path

    @property
    def failed(self) -> list[str]:
        return [str(c) for c in self.table.loc[~self.table["status"].isin(COMPLETED), "case"]]

    @property
    def warned(self) -> list[str]:
        """The cases that completed but whose own quality checks found problems (in their ``error``)."""
        return [str(c) for c in self.table.loc[self.table["status"] == "completed_with_warnings", "case"]]


def _plain(value: Any) -> bool:
    """A value a row holds: a number, text, null, or a list of them (a parameter such as report.times)."""
    if isinstance(value, list):
        return all(_plain(v) for v in value)
    return isinstance(value, str | int | float | bool | None)


def _finished_row(case: Case, directory: Path, retry_failed: bool) -> dict[str, Any] | None:
    """The row of an ended case, or None if the case must run: no row file, a damaged one, or one written for
    other overrides (or for a failed case, with ``retry_failed``)."""
    try:
        row = json.loads((directory / ROW_FILE).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, ValueError, RecursionError):  # missing, or not JSON: the case runs again
        return None
    if not (isinstance(row, dict) and all(_plain(v) for v in row.values())):
        return None
    if row.get("case") != case.name or row.get("key") != case.key or not isinstance(row.get("status"), str):
        return None
    if retry_failed and row["status"] not in COMPLETED:
        return None
    return row


def _worker_died(case: Case, cases_dir: Path, error: Exception) -> dict[str, Any]:
    """The row of a case whose worker died on every try (or that the cluster lost), kept like a failed case."""
    from dask.distributed import KilledWorker

    if isinstance(error, KilledWorker):
        tries = error.allowed_failures + 1
        reason = f"worker died: the process running the case ended (killed, out of memory or crashed), {tries} times"
    else:
        reason = f"the cluster lost the case: {type(error).__name__}: {' '.join(str(error).splitlines())}"
    row = {"case": case.name, "key": case.key, "status": "failed", "error": reason, **case.values}
    _write_row(cases_dir / case.name, row)
    return row


def _write_table(table: Any, out: Path) -> None:
    """results.parquet and results.csv, each always whole."""
    for name, write in (("results.parquet", table.to_parquet), ("results.csv", table.to_csv)):
        with written_whole(out / name) as partial:
            write(partial, index=False)


@contextmanager
def dask_client(scheduler: str | None, workers: int | None) -> Iterator[Any]:
    """A client of the cluster at ``scheduler``, or of a local cluster of ``workers`` processes (one thread each;
    default: one per core) that lives as long as the context. The local scheduler runs a case whose worker died
    ``ALLOWED_FAILURES`` more times, and logs nothing below CRITICAL: the table and the command report the cases."""
    from dask.distributed import Client, LocalCluster

    if scheduler:
        with Client(scheduler) as client:
            yield client
        return
    with (
        LocalCluster(
            n_workers=_local_workers(workers),
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            silence_logs=logging.CRITICAL,
            scheduler_kwargs={"allowed_failures": ALLOWED_FAILURES},
        ) as cluster,
        Client(cluster) as client,
    ):
        yield client


def _local_workers(workers: int | None) -> int:
    return workers or os.cpu_count() or 1


def run_study(
    study: Study,
    out: str | Path,
    *,
    scheduler: str | None = None,
    workers: int | None = None,
    retry_failed: bool = False,
    figures: bool = True,
    progress: Callable[[int, int, dict[str, Any] | None], None] | None = None,
) -> SweepOutcome:
    """Runs every case of ``study`` not already ended in ``out`` on Dask, then writes the table and (with
    ``figures``) the figures. ``progress(ended, total, row)`` is called once the reused cases are known (row None)
    and as each case ends. A local cluster is handed one case per worker at a time: when a worker dies, Dask counts
    a failure against every case the worker holds, so it then holds only the one it runs."""
    import pandas as pd
    from dask.distributed import as_completed

    out = output_directory(out)
    cases_dir = out / "cases"
    cases_dir.mkdir(exist_ok=True)
    rows: dict[str, dict[str, Any]] = {}
    todo = []
    for case in study.cases:
        row = _finished_row(case, cases_dir / case.name, retry_failed)
        if row is None:
            todo.append(case)
        else:
            rows[case.name] = row
    if progress:
        progress(len(rows), len(study.cases), None)
    try:
        if todo:
            with dask_client(scheduler, workers) as client:
                model, collected = str(study.model_path), study.tables.collect
                futures: dict[Any, Case] = {}

                def submit(case: Case) -> Any:
                    future = client.submit(
                        run_case, model, case, str(cases_dir / case.name), collected, retry_failed, pure=False
                    )
                    futures[future] = case
                    return future

                waiting = iter(todo)
                slots = len(todo) if scheduler else _local_workers(workers)
                running = as_completed([submit(case) for case in itertools.islice(waiting, slots)])
                for future in running:
                    case = futures.pop(future)
                    try:
                        row = future.result()
                    except Exception as e:  # run_case never raises: the worker died, or the cluster lost the task
                        row = _worker_died(case, cases_dir, e)
                    rows[case.name] = row
                    following = next(waiting, None)
                    if following is not None:
                        running.add(submit(following))
                    if progress:
                        progress(len(rows), len(study.cases), row)
    finally:  # also when interrupted: the table holds every case that has ended, also those not yet reported
        for case in study.cases:
            ended = rows.get(case.name) or _finished_row(case, cases_dir / case.name, retry_failed)
            if ended is not None:
                rows[case.name] = ended
        table = pd.DataFrame([rows[c.name] for c in study.cases if c.name in rows])
        table = table.drop(columns="key", errors="ignore")
        _write_table(table, out)
    if figures:
        from flexmbd.study.figures import write_study_figures

        write_study_figures(table, list(study.tables.parameters), out / "figures")
    return SweepOutcome(table, len(todo), len(study.cases) - len(todo), out)
