"""The ``flexmbd`` command: ``run``, ``check``, ``report``, ``fatigue``. SI units throughout.

Exit codes: 0 success; 2 bad input (a one-paragraph message naming the file, line and field, or an output directory
that cannot be used); 1 solver failure or a file that could not be written, e.g. on a full disk (partial results
saved, the message says where it stopped and what was kept); 130 interrupted with Ctrl-C and 143 terminated by
SIGTERM (partial results saved).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, cast

import typer
from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn
from rich.table import Table

from flexmbd.progress import ProgressBars

if TYPE_CHECKING:
    from flexmbd.io.model_file import LoadedModel
    from flexmbd.model.model import Model
    from flexmbd.post.fatigue import MeanStress, Residue, SNCurve

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    help="Planar and spatial flexible multibody dynamics with ANCF beams.",
)
EXIT_SOLVER, EXIT_INPUT, EXIT_INTERRUPTED, EXIT_TERMINATED = 1, 2, 130, 143
Overrides = Annotated[
    list[str] | None,
    typer.Option("--set", help="override a value of the model file, e.g. --set beam.elements=12 (repeatable)"),
]


def _fail(message: str, code: int = EXIT_INPUT) -> typer.Exit:
    """The message on stderr in one paragraph (line breaks from a file or a library's error become spaces)."""
    typer.echo(f"error: {' '.join(message.splitlines())}", err=True)
    return typer.Exit(code)


def _interrupt_code(sigterm_received: bool) -> int:
    return EXIT_TERMINATED if sigterm_received else EXIT_INTERRUPTED


def _warning(
    message: Warning | str, category: type[Warning], filename: str, lineno: int, file: object = None, line: object = ""
) -> None:
    """Warnings (a run that did not finish, a quality finding) in one paragraph, without the source line."""
    typer.echo(f"warning: {' '.join(str(message).splitlines())}", err=True)


def _load(model_file: Path, overrides: list[str] | None, report: bool = True) -> tuple[LoadedModel, Model]:
    """The validated model file and its model, checked as far as a run goes before it simulates (the same for
    ``run`` and ``check``), or exit code 2 with the reason."""
    from flexmbd.io.model_file import ModelFileError, load_model_file

    try:
        loaded = load_model_file(model_file, overrides or (), report=report)
        model = loaded.prepare()
    except ModelFileError as e:
        raise _fail(str(e)) from None
    return loaded, model


def entry() -> None:
    """The console script: the app, with an unexpected failure reported in one paragraph (exit code 1) instead of a
    traceback; user mistakes exit with 2 and their own message before this."""
    import warnings

    warnings.showwarning = _warning
    try:
        app(prog_name="flexmbd")
    except Exception as e:
        typer.echo(f"error: internal error, please report it: {type(e).__name__}: {e}", err=True)
        raise SystemExit(EXIT_SOLVER) from None


@app.callback()
def main() -> None:
    """flexmbd: motion, dynamic stress and fatigue from one simulation (SI units)."""


@app.command()
def run(
    model_file: Annotated[Path, typer.Argument(help="the model file (TOML)")],
    out: Annotated[Path, typer.Option("--out", help="output directory (created if needed)")],
    overrides: Overrides = None,
    report: Annotated[bool, typer.Option(help="write report.html, figures and ParaView files")] = True,
) -> None:
    """Simulates a model file into DIR: results.h5 (full state), sensors.csv, the mesh study, run.json and the
    report (report.html with figures, ParaView files, summary.json)."""
    from flexmbd.errors import OutputError
    from flexmbd.io.results_format import INTERRUPTED
    from flexmbd.job import run_model_file, sigterm_interrupts

    loaded, _ = _load(model_file, overrides, report)
    console = Console(stderr=True)
    bars = ProgressBars(console)
    try:
        with sigterm_interrupts() as sigterm, bars.shown():
            outcome = run_model_file(loaded, out, report=report, progress=sigterm.checked(bars))
    except OutputError as e:
        raise _fail(str(e)) from None
    except KeyboardInterrupt as e:  # outside a simulation: while its files or the report were written
        message = f"{e or INTERRUPTED} while the files were written; those written by then are kept in {out}/"
        raise _fail(message, _interrupt_code(sigterm.received)) from None
    where = f"results in {out}/" + (f", report {outcome.report}" if outcome.report else "")
    interrupted = _interrupt_code(sigterm.received)
    if outcome.write_errors:
        kept = ", ".join(outcome.saved) or "nothing"
        code = interrupted if outcome.status == "interrupted" else EXIT_SOLVER
        raise _fail(f"{'; '.join(outcome.write_errors.values())}. Kept in {out}/: {kept}", code)
    if outcome.status == "interrupted":
        raise _fail(f"{outcome.message}; everything computed so far is saved: {where}", interrupted)
    if outcome.status == "failed":
        raise _fail(f"the simulation failed: {outcome.message}. Outputs up to then are saved: {where}", EXIT_SOLVER)
    if outcome.failed_variants:
        failed = "; ".join(f"{k}: {v}" for k, v in outcome.failed_variants.items())
        raise _fail(f"mesh-study runs failed ({failed}). The main run completed: {where}", EXIT_SOLVER)
    if outcome.report_error:
        raise _fail(
            f"the report could not be built ({outcome.report_error}); the results are saved in {out}/", EXIT_SOLVER
        )
    if outcome.warned:
        raise _fail(
            f"the simulation completed, but its own quality checks failed: {outcome.message}. Treat the results "
            f"with care: {where}",
            EXIT_SOLVER,
        )
    typer.echo(f"completed: {where}")


@app.command()
def check(
    model_file: Annotated[Path, typer.Argument(help="the model file (TOML)")],
    overrides: Overrides = None,
) -> None:
    """Validates a model file (exit code 2 with the reason when it is invalid) and summarises the model; with
    ``[solver] start = "static"`` it solves the static start too (exit code 1 with the reason if that fails)."""
    from rich.text import Text

    from flexmbd.errors import SolverError

    loaded, model = _load(model_file, overrides)
    system = model.assemble()
    solver = loaded.tables.solver
    rows = []
    if solver.start == "static":
        try:
            rest = model.solve_static(loaded.tables.static.options())
        except SolverError as e:
            raise _fail(f"{model_file}: the static start fails: {e}", EXIT_SOLVER) from None
        found = f"found in {rest.load_increments} load increments, {rest.newton_iterations} Newton iterations"
        rows.append(("static start", "; ".join([found, *rest.warnings])))
    table = Table(title=Text(f"{model_file}: valid"), show_header=False)
    for key, value in (
        ("beams", ", ".join(f"{b.name} ({b.elements} elements, {b.length:g} m)" for b in model.beams.values())),
        ("rigid bodies", ", ".join(model.rigid_bodies) or "none"),
        ("joints", ", ".join(loaded.tables.joint) or "none"),
        ("coordinates / constraints", f"{system.ndof} / {system.ncon}"),
        ("sensor columns", ", ".join(column for column, *_ in system.sensor_columns) or "none"),
        ("simulation", f"{solver.t_end:g} s in steps of {solver.dt:g} s ({solver.t_end / solver.dt:.0f} steps)"),
        *rows,
    ):
        table.add_row(key, Text(value))  # names are text, not markup
    Console().print(table)


@app.command()
def sweep(
    study_file: Annotated[Path, typer.Argument(help="the study file (TOML)")],
    out: Annotated[Path, typer.Option("--out", help="output directory (created if needed; reused to resume)")],
    scheduler: Annotated[
        str | None, typer.Option(help="address of an existing Dask scheduler, e.g. tcp://10.0.0.5:8786")
    ] = None,
    workers: Annotated[int | None, typer.Option(min=1, help="local cluster: worker processes (default: cores)")] = None,
    retry_failed: Annotated[bool, typer.Option(help="run failed cases again instead of keeping their error")] = False,
) -> None:
    """Runs a parameter study on Dask: every case's results file, results.parquet/.csv (one row per case) and the
    study figures. Re-running into the same DIR skips the cases that have ended."""
    from flexmbd.errors import OutputError
    from flexmbd.io.model_file import ModelFileError
    from flexmbd.job import sigterm_interrupts
    from flexmbd.study.study import load_study
    from flexmbd.study.sweep import run_study

    try:
        study = load_study(study_file)
    except ModelFileError as e:
        raise _fail(str(e)) from None
    console = Console(stderr=True)
    progress = Progress(
        TextColumn("cases"),
        BarColumn(),
        TextColumn("{task.completed}/{task.total}"),
        TimeRemainingColumn(),
        TextColumn("{task.fields[last]}"),
        console=console,
    )
    try:
        with sigterm_interrupts() as sigterm, progress:
            task = progress.add_task("cases", total=len(study.cases), last="")

            def advance(ended: int, total: int, row: dict[str, object] | None) -> None:
                last = f"{row['case']}: {row['status']}" if row else f"{ended} reused"
                progress.update(task, completed=ended, last=last)

            outcome = run_study(
                study, out, scheduler=scheduler, workers=workers, retry_failed=retry_failed, progress=advance
            )
    except OutputError as e:
        raise _fail(str(e)) from None
    except KeyboardInterrupt as e:
        raise _fail(
            f"{e or 'interrupted'}; the cases that ended are in {out}/results.csv; run the same command to resume",
            _interrupt_code(sigterm.received),
        ) from None
    summary = f"{len(study.cases)} cases ({outcome.ran} run now, {outcome.reused} reused); table {out}/results.csv"
    if outcome.failed:
        raise _fail(
            f"{len(outcome.failed)} case(s) did not complete: {', '.join(outcome.failed)}. {summary}", EXIT_SOLVER
        )
    if outcome.warned:
        raise _fail(
            f"{len(outcome.warned)} case(s) completed but failed their own quality checks (see their 'error' "
            f"column): {', '.join(outcome.warned)}. {summary}",
            EXIT_SOLVER,
        )
    typer.echo(f"completed: {summary}")


@app.command("report")
def report_command(run_dir: Annotated[Path, typer.Argument(help="a directory written by flexmbd run")]) -> None:
    """(Re)builds DIR/report.html, its figures, ParaView files and summary.json from a run directory."""
    from flexmbd.report.report import write_report

    if not (run_dir / "run.json").is_file() or not (run_dir / "results.h5").is_file():
        raise _fail(f"{run_dir}: not a run directory (it needs run.json and results.h5 written by 'flexmbd run')")
    try:
        path = write_report(run_dir)
    except (OSError, ValueError, KeyError) as e:  # a damaged or foreign run directory
        raise _fail(f"{run_dir}: cannot build the report: {e}") from None
    typer.echo(f"report: {path}")


def parse_sn_curve(text: str) -> SNCurve:
    """``--sn`` as an S–N curve (see ``flexmbd.post.fatigue.parse_sn_curve``); exit code 2 with the reason."""
    from flexmbd.post.fatigue import parse_sn_curve as parse
    from flexmbd.units import shown

    try:
        return parse(text)
    except ValueError as e:
        raise typer.BadParameter(f"--sn {shown(text)}: {e}") from None


def parse_mean_stress(text: str) -> MeanStress:
    """``--mean-stress`` as a correction (``flexmbd.post.fatigue.parse_mean_stress``); exit code 2 with the reason."""
    from flexmbd.post.fatigue import parse_mean_stress as parse
    from flexmbd.units import shown

    try:
        return parse(text)
    except ValueError as e:
        raise typer.BadParameter(f"--mean-stress {shown(text)}: {e}") from None


@app.command()
def fatigue(
    results: Annotated[Path, typer.Argument(help="a results file (.h5) written with the full state")],
    sn: Annotated[str, typer.Option("--sn", help="S–N curve, e.g. 'eurocode3:71 MPa' or 'basquin:900 MPa,-0.09'")],
    mean_stress: Annotated[str, typer.Option("--mean-stress", help="e.g. 'goodman:1200 MPa' (numbers: Pa)")] = "none",
    points_per_element: Annotated[int, typer.Option(min=2, help="evaluation points per element")] = 5,
    residue: Annotated[str, typer.Option(help="half_cycles, repeat, discard")] = "repeat",
    stress_method: Annotated[
        str, typer.Option("--stress-method", help="equilibrium (section forces) or curvature (paper Eq. 16–18)")
    ] = "equilibrium",
    t_start: Annotated[
        float | None, typer.Option("--from", help="first time [s] assessed, e.g. after the start-up (default: 0)")
    ] = None,
    t_end: Annotated[float | None, typer.Option("--to", help="last time [s] assessed (default: the run's end)")] = None,
    cycle: Annotated[
        float | None, typer.Option("--cycle", help="one of the duty's own cycles [s] (a stroke): life in them too")
    ] = None,
    json_out: Annotated[Path | None, typer.Option("--json", help="write the summary as JSON")] = None,
) -> None:
    """Damage at every point of every beam, both outer fibres; ranked hot spots and life (per repeat of the
    assessed window, by default the whole run, and in hours of this duty). Stresses implausible for a beam's
    material are warned about on stderr and in the JSON summary."""
    from flexmbd.errors import FatigueInputError
    from flexmbd.io.results_file import read_results
    from flexmbd.post.fatigue import assess_beam

    curve = parse_sn_curve(sn)
    correction = parse_mean_stress(mean_stress)
    if residue not in ("half_cycles", "repeat", "discard"):
        raise typer.BadParameter(f"--residue {residue!r}: use half_cycles, repeat or discard")
    policy = cast("Residue", residue)  # one of the policies offered, checked just above
    from flexmbd.post.stress import METHODS

    if stress_method not in METHODS:
        raise typer.BadParameter(f"--stress-method {stress_method!r}: use equilibrium or curvature")
    method = stress_method
    try:
        model, result = read_results(results)
    except (OSError, ValueError) as e:
        message = str(e) if str(results) in str(e) else f"{results}: {e}"  # the file named once
        raise typer.BadParameter(message, param_hint="RESULTS") from None
    if result.q is None:
        raise typer.BadParameter(
            f"{results}: the run kept no full state (record_state=False); stresses cannot be evaluated",
            param_hint="RESULTS",
        )
    summary: dict[str, Any] = {
        "results": str(results),
        "units": "SI (stress Pa, time s)",
        "sn_curve": curve.description,
        "mean_stress": {"kind": correction.kind, "parameter": correction.parameter},
        "points_per_element": points_per_element,
        "residue": residue,
        "stress_method": stress_method,
        "beams": {},
    }
    table = Table(title=f"fatigue of {results}")
    columns = ["beam", "worst damage / repeat", "at s [m]", "element", "fibre", "life [repeats]", "life [h]"]
    for col in columns + ([f"life [cycles of {cycle:g} s]"] if cycle is not None else []):
        table.add_column(col)
    for name in model.beams:
        try:
            beam = assess_beam(
                result,
                name,
                curve,
                mean_stress=correction,
                points_per_element=points_per_element,
                residue=policy,
                method=method,
                t_start=t_start,
                t_end=t_end,
                cycle=cycle,
            )
        except FatigueInputError as e:
            raise _fail(f"fatigue of {results}: {e}") from None
        for warning in beam.warnings:
            typer.echo(f"warning: beam {name}: {warning}", err=True)
        d, s, element, fibre = beam.worst
        table.title = f"fatigue of {results}, outputs from t = {beam.window[0]:g} s to {beam.window[1]:g} s"
        summary["beams"][name] = beam.to_dict()
        lives = [f"{beam.life_repeats:.3e}", f"{beam.life_hours:.3e}"]
        lives += [] if beam.life_cycles is None else [f"{beam.life_cycles:.3e}"]
        table.add_row(name, f"{d:.3e}", f"{s:.4f}", str(element), fibre, *lives)
    Console().print(table)
    if json_out:
        json_out.write_text(json.dumps(summary, indent=2))
