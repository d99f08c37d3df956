"""The report of a run: one self-contained HTML file, ``run_dir/report.html`` (images embedded as base64 data URIs,
inline CSS, nothing loaded from elsewhere), built from a run directory written by the job runner
(``flexmbd.job``), with the figures as files, the ParaView series and the key numbers as ``summary.json``.

Reads (the contract with the job runner, docs/report.md): ``results.h5`` (the main run with the full state),
``run.json`` (format ``flexmbd-run`` version 1: title, description, assumptions, overrides, status, message,
wall time [s], t_end [s], report settings, mesh study, fatigue settings), ``model.toml``. Writes
``figures/*.png``, ``figures/motion.gif``, ``paraview/beams.pvd`` with its ``.vtu`` files, ``summary.json`` and
``report.html``. Values are SI (m, s, N, Pa, J, Hz); stresses are also given in MPa.

A run directory is input like any file: ``run.json`` is checked against the tables of the model file before it is
used (a damaged one raises ``ValueError`` naming the field), and nothing read executes code.
"""

from __future__ import annotations

import base64
import json
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from html import escape
from pathlib import Path
from typing import Any

import numpy as np

from flexmbd.io.model_file import FatigueTable, ReportTable
from flexmbd.io.paraview import write_vtk_series
from flexmbd.io.results_file import read_results
from flexmbd.io.results_format import UNFINISHED
from flexmbd.io.run_record import RUN_FORMAT, RUN_VERSION
from flexmbd.model.model import Model
from flexmbd.post.fatigue import assess_beam, count_cycles, parse_mean_stress, parse_sn_curve
from flexmbd.post.results import SimulationResult
from flexmbd.report import figures

SUMMARY_FORMAT, SUMMARY_VERSION = "flexmbd-report-summary", 1
REPORT_DEFAULTS = {"times": None, "points_per_element": 5, "frames": 100, "modes": 3, "paraview_stride": 1}
DISTRIBUTION_TIMES = 6  # times of Fig. 9 when run.json gives none
RESIDUE = "repeat"  # the run is one repeat of a duty cycle

STYLE = """
body { font-family: system-ui, sans-serif; max-width: 62rem; margin: 2rem auto; padding: 0 1rem; color: #222; }
h1 { font-size: 1.6rem; } h2 { border-bottom: 1px solid #ccc; padding-bottom: .2rem; margin-top: 2rem; }
table { border-collapse: collapse; margin: .6rem 0; font-size: .9rem; }
th, td { border: 1px solid #ccc; padding: .25rem .5rem; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
figure { margin: 1rem 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: .9rem; color: #444; }
.status { padding: .6rem 1rem; border-radius: .3rem; }
.completed { background: #e8f5e9; }
.failed, .interrupted, .running { background: #fdecea; border: 1px solid #e57373; }
pre { background: #f7f7f7; padding: .6rem; overflow-x: auto; font-size: .8rem; }
"""

PAGE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{title}</title>
<style>{style}</style>
</head>
<body>
<h1 id="headline">{title}</h1>
{body}
</body>
</html>
"""


@dataclass(frozen=True)
class Picture:
    """A written figure: its file, heading and caption."""

    path: Path
    heading: str
    caption: str


def _check_table(table: type[ReportTable | FatigueTable], value: Any, where: str) -> None:
    from pydantic import ValidationError

    try:
        table.model_validate(value)
    except ValidationError as e:
        problems = "; ".join(f"{'.'.join(map(str, (where, *err['loc'])))}: {err['msg']}" for err in e.errors())
        raise ValueError(problems) from None


def _check_run(run: dict[str, Any]) -> None:
    """ValueError naming the first field of ``run.json`` that is not what the job runner writes."""
    kinds: dict[str, Any] = {"title": str, "description": str, "model_file": str, "status": str, "message": str}
    kinds |= {"wall_time": float | int, "t_end": float | int, "assumptions": list, "overrides": list}
    for key, kind in kinds.items():
        value = run.get(key)
        if value is not None and (not isinstance(value, kind) or isinstance(value, bool)):
            raise ValueError(f"{key} = {str(value)[:40]!r} is not what flexmbd run writes")
    for key in ("assumptions", "overrides"):
        if not all(isinstance(item, str) for item in run.get(key) or []):
            raise ValueError(f"{key} must be a list of text")
    _check_table(ReportTable, run.get("report") or {}, "report")
    fatigue = run.get("fatigue")
    if isinstance(fatigue, dict):  # mean_stress may be null: the report reads it as "none"
        fatigue = {**fatigue, "mean_stress": fatigue.get("mean_stress") or "none"}
    if fatigue is not None:
        _check_table(FatigueTable, fatigue, "fatigue")
    study = run.get("mesh_study")
    if study is None:
        return
    named = isinstance(study, dict) and all(isinstance(study.get(k), str) for k in ("beam", "sensor"))
    if not named or not isinstance(study.get("runs"), list):
        raise ValueError("mesh_study must be null or {beam, sensor, runs}")
    for entry in study["runs"]:
        fields = isinstance(entry, dict) and isinstance(entry.get("elements"), int)
        fields = fields and all(isinstance(entry.get(k), str) for k in ("results", "status", "message"))
        # the results of a mesh study are in the run directory: a path out of it is not one flexmbd wrote
        if not fields or Path(entry["results"]).is_absolute() or ".." in Path(entry["results"]).parts:
            raise ValueError(f"mesh_study.runs: {str(entry)[:60]!r} is not a run written by flexmbd run")


def read_run(run_dir: Path) -> dict[str, Any]:
    """``run_dir/run.json``, checked, with the report settings completed by their defaults."""
    path = run_dir / "run.json"
    try:
        run = json.loads(path.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError, RecursionError) as e:
        raise ValueError(f"{path}: not valid JSON ({e})") from None
    if not isinstance(run, dict) or run.get("format") != RUN_FORMAT or run.get("version") != RUN_VERSION:
        raise ValueError(f"{path}: not a {RUN_FORMAT} version {RUN_VERSION} file")
    try:
        _check_run(run)
    except ValueError as e:
        raise ValueError(f"{path}: {e}") from None
    run["report"] = {**REPORT_DEFAULTS, **(run.get("report") or {})}
    return run


def deflection_columns(model: Model, run: dict[str, Any]) -> list[str]:
    """The sensor columns whose change from t = 0 is the tip deflection: the mesh study's sensor, else the x and y
    columns of the first position sensor (none if there is neither)."""
    if run.get("mesh_study"):
        return [run["mesh_study"]["sensor"]]
    columns = figures.sensor_columns(model)
    first = next((name for name, kind, _ in columns.values() if kind == "position"), None)
    return [] if first is None else [f"{first}_x", f"{first}_y"]


def largest_change(result: SimulationResult, columns: Sequence[str]) -> dict[str, float]:
    """The largest |c(t) − c(0)| over time of the vector of the given sensor columns (SI unit of the columns), with
    its time [s] and the columns' values then."""
    values = np.column_stack([result.sensors[c] for c in columns])
    change = np.linalg.norm(values - values[0], axis=1)
    k = int(np.argmax(change))
    return {
        "change": float(change[k]),
        "time": float(result.t[k]),
        **{c: float(values[k, j]) for j, c in enumerate(columns)},
    }


def key_numbers(model: Model, result: SimulationResult, run: dict[str, Any]) -> dict[str, Any]:
    """The numbers of ``summary.json``: maximum |σ| with where and when, the maximum tip deflection, the maximum
    deformation (largest node displacement), the first natural frequencies about the unloaded initial state,
    model size and solver statistics. SI units."""
    settings = run["report"]
    system = model.assemble()
    displacement = figures.largest_node_displacement(result)
    k = int(np.argmax(displacement))
    columns = deflection_columns(model, run)
    deflection = None
    if columns:
        deflection = {"columns": columns, "unit": figures.sensor_columns(model)[columns[0]][2]}
        deflection |= largest_change(result, columns)
    modes = min(settings["modes"], system.ndof - system.ncon)  # no more than the degrees of freedom
    return {
        "format": SUMMARY_FORMAT,
        "version": SUMMARY_VERSION,
        "units": "SI (m, s, N, Pa, J, Hz)",
        "title": run.get("title", ""),
        "status": run.get("status", result.status),
        "message": run.get("message", ""),
        "wall_time": run.get("wall_time"),
        "t_end": run.get("t_end"),
        "t_last": float(result.t[-1]),
        "outputs": len(result.t),
        "ndof": system.ndof,
        "ncon": system.ncon,
        "max_stress": result.max_stress(settings["points_per_element"]) if model.beams else None,
        "max_tip_deflection": deflection,
        "max_deformation": {"node_displacement": float(displacement[k]), "time": float(result.t[k])},
        "natural_frequencies": [float(f) for f in model.modal(modes).frequencies] if modes > 0 else [],
        "solver": result.stats,
    }


def _mesh_study(run_dir: Path, study: dict[str, Any]) -> tuple[dict[str, SimulationResult], list[dict[str, Any]]]:
    """The mesh study's results that exist (label → result) and a summary row per run."""
    results, rows = {}, []
    for entry in study["runs"]:
        row = {"elements": entry["elements"], "status": entry["status"], "message": entry.get("message", "")}
        path = run_dir / entry["results"]
        if path.exists():
            _, result = read_results(path)
            results[f"{entry['elements']} elements"] = result
            row |= largest_change(result, [study["sensor"]]) | {"final": float(result.sensors[study["sensor"]][-1])}
        rows.append(row)
    return results, rows


def _fatigue(
    run_dir: Path, result: SimulationResult, spec: dict[str, Any], points_per_element: int
) -> tuple[dict[str, Any], list[Picture]]:
    """Damage along the beam, the hot spots and life, and the rainflow pictures of the hot spot's history."""
    curve = parse_sn_curve(spec["sn"])
    correction = parse_mean_stress(spec.get("mean_stress") or "none")
    beam = spec["beam"]
    assessment = assess_beam(
        result, beam, curve, mean_stress=correction, points_per_element=points_per_element, residue=RESIDUE
    )
    p, f = np.unravel_index(int(np.argmax(assessment.damage)), assessment.damage.shape)
    history = result.stress_along(beam, points_per_element, ("top", "bottom")).stress[:, p, f]
    cycles = count_cycles(history, residue=RESIDUE)
    _, s, _, fibre = assessment.worst
    where = f"{beam}, s = {s:.4g} m, {fibre} fibre"
    summary = {
        "beam": beam,
        "sn_curve": curve.description,
        "mean_stress": {"kind": correction.kind, "parameter": correction.parameter},
        "residue": RESIDUE,
        **assessment.to_dict(),
        "hot_spot_cycles": float(cycles.count.sum()),
    }
    out = run_dir / "figures"
    pictures = [
        Picture(
            figures.fatigue_damage_along(assessment, out / "fatigue_damage.png"),
            "Fatigue damage along the beam",
            f"Palmgren–Miner damage per repeat of the simulated history at every evaluation point; "
            f"{curve.description}.",
        ),
        Picture(
            figures.rainflow_histogram(cycles, out / "rainflow_histogram.png", title=f"rainflow histogram, {where}"),
            "Rainflow histogram at the hot spot",
            f"Cycles per stress range at the hot spot ({where}); half cycles count ½, residue closed as a repeat.",
        ),
        Picture(
            figures.rainflow_matrix(cycles, out / "rainflow_matrix.png", title=f"rainflow matrix, {where}"),
            "Range–mean matrix at the hot spot",
            f"Cycle counts per stress range and mean stress at the hot spot ({where}).",
        ),
    ]
    return summary, pictures


def _figures(
    run_dir: Path, result: SimulationResult, run: dict[str, Any], study_results: dict[str, SimulationResult]
) -> list[Picture]:
    """The simulation's figures (paper Fig. 5, 6, 8, 9, 10, energies, constraint drift, animation)."""
    settings, out = run["report"], run_dir / "figures"
    ppe = settings["points_per_element"]
    pictures = []
    columns = deflection_columns(result.model, run)
    if columns:
        runs = study_results or {run.get("title") or "run": result}
        what = "for the meshes of the mesh study" if study_results else "of the main run"
        pictures.append(
            Picture(
                figures.sensor_history(runs, columns[-1], out / "sensor_history.png"),
                f"{columns[-1]} against time (paper Fig. 5)",
                f"Sensor column {columns[-1]} {what}.",
            )
        )
    pictures.append(
        Picture(
            figures.deformed_shapes(result, out / "deformed_shapes.png"),
            "Deformed shapes (paper Fig. 6)",
            "Beam centre lines (cubic element shape) and rigid-body centres of mass at ten evenly spaced times.",
        )
    )
    if figures.stress_sensor_columns(result.model):
        pictures.append(
            Picture(
                figures.stress_sensor_history(result, out / "stress_sensors.png"),
                "Stress at the stress sensors (paper Fig. 8)",
                "Fibre stress σ = E(ε − yκ) recorded by every stress sensor.",
            )
        )
    if result.model.beams:  # rigid bodies only: no stress to show
        times = settings["times"] or np.linspace(result.t[0], result.t[-1], DISTRIBUTION_TIMES)
        pictures += [
            Picture(
                figures.stress_distribution(result, times, out / "stress_along.png", points_per_element=ppe),
                "Stress along the beams (paper Fig. 9)",
                "Top and bottom fibre stress against arc length at the outputs nearest to the chosen times.",
            ),
            Picture(
                figures.stress_at_max_deformation(result, out / "stress_max_deformation.png", points_per_element=ppe),
                "Stress at maximum deformation (paper Fig. 10)",
                "Top and bottom fibre stress at the output where the largest displacement of any beam node from its "
                "initial position is greatest.",
            ),
        ]
    pictures += [
        Picture(
            figures.energy_balance(result, out / "energy_balance.png"),
            "Energy balance",
            "Energies and the change of the balance T + U + V_g + V_s − W_ext + D, constant for an exact solution.",
        ),
        Picture(
            figures.constraint_drift(result, out / "constraint_drift.png"),
            "Constraint drift",
            "Largest constraint residual max |Φ| at every output.",
        ),
        Picture(
            figures.motion_animation(result, out / "motion.gif", frames=settings["frames"], points_per_element=ppe),
            "Motion",
            "The beams coloured by their signed top-fibre stress (red tension, blue compression, fixed scale), "
            "rigid bodies as squares, at evenly spaced outputs played at about real time.",
        ),
    ]
    return pictures


# --- HTML -----------------------------------------------------------------------------------------------------------
def _text(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, list | tuple):
        return "(" + ", ".join(_text(v) for v in value) + ")"
    return str(value)


def _table(header: Sequence[str], rows: Iterable[Sequence[Any]]) -> str:
    head = "".join(f"<th>{escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{escape(_text(v))}</td>" for v in row) + "</tr>\n" for row in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>\n{body}</tbody></table>\n"


def _picture(picture: Picture) -> str:
    mime = "image/gif" if picture.path.suffix == ".gif" else "image/png"
    data = base64.b64encode(picture.path.read_bytes()).decode("ascii")
    return (
        f'<figure><img src="data:{mime};base64,{data}" alt="{escape(picture.heading)}">'
        f"<figcaption><b>{escape(picture.heading)}.</b> {escape(picture.caption)}</figcaption></figure>\n"
    )


def _marker(marker: dict[str, Any]) -> str:
    if marker["on"] == "beam":
        return f"{marker['beam']} at s = {marker['arc_length']:.6g} m"
    if marker["on"] == "body":
        return f"{marker['body']} at local {_text(marker['local'])} m"
    return f"ground at {_text(marker['position'])} m"


def _where(item: dict[str, Any]) -> str:
    """Where a joint, load, spring or sensor acts, in words."""
    if "coordinate" in item:
        c = item["coordinate"]
        owner = c.get("body") or f"{c['beam']} node {c['node']}"
        return f"{owner}, coordinate {c['coordinate']}"
    if "a" in item:
        return f"{_marker(item['a'])} – {_marker(item['b'])}"
    if "marker" in item:
        return _marker(item["marker"])
    if "joint" in item:
        return f"joint {item['joint']}"
    where = f"{item['beam']} at s = {item['arc_length']:.6g} m" if "arc_length" in item else f"beam {item['beam']}"
    return where + (f", fibre y = {item['fibre']:.6g} m" if "fibre" in item else "")


def _value(item: dict[str, Any]) -> str:
    """The magnitude of a load or spring, or the function of a prescribed coordinate, in words (SI units)."""
    scaled = f" × f(t) ({item['function']['kind']})" if "function" in item else ""
    if "force" in item:
        return f"{_text(item['force'])} N{scaled}"
    if "moment" in item:
        return f"{item['moment']:.6g} N·m{scaled}"
    if "load" in item:
        return f"{_text(item['load'])} N/m{scaled}"
    if "stiffness" in item:
        k, c = ("N/m", "N·s/m") if item["type"] == "translational" else ("N·m/rad", "N·m·s/rad")
        return f"k = {item['stiffness']:.6g} {k}, c = {item['damping']:.6g} {c}"
    return f"f(t) ({item['function']['kind']})" if "function" in item else ""


def _model_section(model: Model, numbers: dict[str, Any]) -> str:
    spec = model.to_spec()
    beams = _table(
        ("beam", "length [m]", "elements", "A [m²]", "I [m⁴]", "outer fibres [m]", "material", "E [Pa]", "ρ [kg/m³]"),
        (
            (
                b.name,
                b.length,
                b.elements,
                b.section.area,
                b.section.second_moment,
                (b.section.fibre_top, b.section.fibre_bottom),
                b.material.name,
                b.material.youngs_modulus,
                b.material.density,
            )
            for b in model.beams.values()
        ),
    )
    bodies = _table(
        ("rigid body", "m [kg]", "J [kg·m²]", "position [m]", "angle [rad]"),
        ((b["name"], b["mass"], b["inertia"], b["position"], b["angle"]) for b in model.rigid_bodies.values()),
    )
    items = [(kind, item) for kind in ("joints", "loads", "springs") for item in spec[kind]]
    connections = _table(
        ("item", "name", "type", "where", "value"),
        ((k[:-1], i["name"], i["type"], _where(i), _value(i)) for k, i in items),
    )
    columns = figures.sensor_columns(model)
    sensors = _table(
        ("sensor", "quantity", "where", "columns [unit]"),
        (
            (
                s["name"],
                s["quantity"]["type"],
                _where(s["quantity"]),
                ", ".join(f"{c} [{u}]" for c, (n, _, u) in columns.items() if n == s["name"]),
            )
            for s in spec["sensors"]
        ),
    )
    size = (
        f"<p>{numbers['ndof']} coordinates, {numbers['ncon']} constraint equations; "
        f"gravity {_text(model.gravity)} m/s².</p>"
    )
    return f"<h2>Model</h2>\n{beams}{bodies if model.rigid_bodies else ''}{connections if items else ''}{sensors}{size}"


def _numbers_section(numbers: dict[str, Any]) -> str:
    s = numbers["max_stress"]
    rows = []
    if s:
        rows.append(
            (
                "maximum |σ|",
                f"{s['abs_stress'] * 1e-6:.6g} MPa ({s['stress']:.6g} Pa)",
                f"t = {s['time']:.6g} s, {s['beam']} element {s['element']}, s = {s['arc_length']:.6g} m, "
                f"{s['fibre']} fibre (y = {s['fibre_y']:.6g} m)",
            )
        )
    if numbers["max_tip_deflection"]:
        d = numbers["max_tip_deflection"]
        rows.append(
            (
                f"maximum tip deflection |Δ({', '.join(d['columns'])})|",
                f"{d['change']:.6g} {d['unit']}",
                f"t = {d['time']:.6g} s",
            )
        )
    m = numbers["max_deformation"]
    rows.append(
        ("maximum deformation (largest node displacement)", f"{m['node_displacement']:.6g} m", f"t = {m['time']:.6g} s")
    )
    freqs = ", ".join(f"{f:.6g}" for f in numbers["natural_frequencies"])
    rows.append(("first natural frequencies (unloaded initial state)", f"{freqs} Hz" if freqs else "not asked", ""))
    return "<h2>Key numbers</h2>\n" + _table(("quantity", "value", "where / when"), rows)


def _run_section(run: dict[str, Any], numbers: dict[str, Any], run_dir: Path) -> str:
    status = numbers["status"]
    message = f": {escape(numbers['message'])}" if numbers["message"] else ""
    reached = f"outputs up to t = {numbers['t_last']:.6g} s of t_end = {_text(numbers['t_end'])} s"
    # run.json as written at the start: killed or running
    shown = UNFINISHED if status == "running" else status.replace("_", " ")
    html = f'<p class="status {escape(status)}" id="status"><b>Run {escape(shown)}</b>{message} ({reached}).</p>\n'
    if status == "running":
        html += "<p>The figures and numbers below come from the outputs written before the run stopped.</p>\n"
    elif status == "completed_with_warnings":
        html += "<p>The run reached its end, but its own quality checks found the problems above: treat its numbers "
        html += "with care.</p>\n"
    elif status != "completed":
        html += "<p>The figures and numbers below come from the partial results up to the last converged output.</p>\n"
    html += f"<p>{escape(run.get('description', ''))}</p>\n"
    html += f"<p>Model file: <code>{escape(str(run.get('model_file', '')))}</code>"
    overrides = run.get("overrides") or []
    html += f"; overrides: <code>{escape(' '.join(overrides))}</code></p>\n" if overrides else "</p>\n"
    assumptions = run.get("assumptions") or []
    if assumptions:
        html += "<h2>Assumptions</h2>\n<ul>" + "".join(f"<li>{escape(a)}</li>" for a in assumptions) + "</ul>\n"
    files = ("results.h5", "sensors.csv", "model.toml", "summary.json", "paraview/beams.pvd")
    html += "<p>Files: " + ", ".join(f'<a href="{f}">{f}</a>' for f in files if (run_dir / f).exists()) + "</p>\n"
    return html


def _solver_section(numbers: dict[str, Any]) -> str:
    stats = [(k, v) for k, v in numbers["solver"].items() if k != "warnings"]  # the warnings head the report
    rows = [*stats, ("outputs", numbers["outputs"]), ("wall time [s]", numbers["wall_time"])]
    return "<h2>Solver statistics</h2>\n" + _table(("quantity", "value"), rows)


def _mesh_section(study: dict[str, Any], rows: list[dict[str, Any]]) -> str:
    sensor = study["sensor"]
    table = _table(
        ("elements", "status", f"max |Δ{sensor}|", "at t [s]", f"{sensor} at the end", "message"),
        (
            (r["elements"], r["status"], r.get("change", "–"), r.get("time", "–"), r.get("final", "–"), r["message"])
            for r in rows
        ),
    )
    return (
        f"<h2>Mesh study</h2>\n<p>Beam {escape(study['beam'])} re-meshed; sensor column {escape(sensor)}.</p>\n{table}"
    )


def _fatigue_section(summary: dict[str, Any]) -> str:
    life, hours = summary["life_repeats"], summary["life_hours"]
    life_text = "unlimited" if life is None else f"{life:.6g} repeats = {hours:.6g} h"
    text = (
        f"<p>{escape(summary['sn_curve'])}; mean-stress correction {escape(summary['mean_stress']['kind'])}; "
        f"one repeat = the simulated {summary['history_duration_s']:.6g} s. Worst damage per repeat "
        f"{summary['worst_damage_per_repeat']:.6g} at s = {summary['arc_length']:.6g} m ({escape(summary['fibre'])} "
        f"fibre): life {life_text}.</p>\n"
    )
    hot = _table(
        ("damage per repeat", "s [m]", "element", "fibre"),
        ((h["damage"], h["arc_length"], h["element"], h["fibre"]) for h in summary["hot_spots"][:5]),
    )
    return f"<h2>Fatigue of {escape(summary['beam'])}</h2>\n{text}{hot}"


def write_report(run_dir: str | Path) -> Path:
    """Builds ``run_dir/report.html`` and its figures, ParaView series and ``summary.json`` from the run directory;
    also for failed or interrupted runs (from their partial results). Returns the HTML file's path."""
    run_dir = Path(run_dir)
    run = read_run(run_dir)
    model, result = read_results(run_dir / "results.h5")
    if result.q is None:
        raise ValueError(f"{run_dir / 'results.h5'}: the run kept no full state; the report needs record_state=True")
    ppe = run["report"]["points_per_element"]
    numbers = key_numbers(model, result, run)
    study, fatigue = run.get("mesh_study"), run.get("fatigue")
    study_results, numbers["mesh_study"] = _mesh_study(run_dir, study) if study else ({}, None)
    pictures = _figures(run_dir, result, run, study_results)
    numbers["fatigue"], fatigue_pictures = _fatigue(run_dir, result, fatigue, ppe) if fatigue else (None, [])
    if model.beams:
        write_vtk_series(result, run_dir / "paraview", points_per_element=ppe, stride=run["report"]["paraview_stride"])
    (run_dir / "summary.json").write_text(json.dumps(numbers, indent=2, allow_nan=False))

    sections = [_run_section(run, numbers, run_dir), _numbers_section(numbers), _model_section(model, numbers)]
    if study:
        sections.append(_mesh_section(study, numbers["mesh_study"]))
    sections.append("<h2>Figures</h2>\n" + "".join(_picture(p) for p in pictures))
    if fatigue:
        sections.append(_fatigue_section(numbers["fatigue"]) + "".join(_picture(p) for p in fatigue_pictures))
    sections.append(_solver_section(numbers))
    toml = run_dir / "model.toml"
    if toml.exists():
        sections.append(f"<details><summary>model.toml</summary><pre>{escape(toml.read_text())}</pre></details>\n")
    title = escape(run.get("title") or f"flexmbd run {run_dir.name}")
    path = run_dir / "report.html"
    path.write_text(PAGE.format(title=title, style=STYLE, body="".join(sections)), encoding="utf-8")
    return path
