"""The key numbers of a run (summary.json) and the run record it is built from: largest stress, tip deflection,
deformation, natural frequencies, model size and solver statistics. SI units."""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from flexmbd.io.model_file import FatigueTable, ReportTable, StaticTable
from flexmbd.io.run_record import RUN_FORMAT, RUN_VERSION
from flexmbd.model.model import Model
from flexmbd.post.results import SimulationResult, StaticResult
from flexmbd.report import figures

SUMMARY_FORMAT, SUMMARY_VERSION = "flexmbd-report-summary", 1
REPORT_DEFAULTS = ReportTable().model_dump(exclude={"mesh_study", "enabled"})


def _check_table(table: type[ReportTable | FatigueTable | StaticTable], value: Any, where: str) -> None:
    from pydantic import ValidationError

    try:
        table.model_validate(value)
    except ValidationError as e:
        problems = "; ".join(f"{'.'.join(map(str, (where, *err['loc'])))}: {err['msg']}" for err in e.errors())
        raise ValueError(problems) from None


def _check_run(run: dict[str, Any]) -> None:
    """ValueError naming the first field of ``run.json`` that is not what the job runner writes."""
    kinds: dict[str, Any] = {"title": str, "description": str, "model_file": str, "status": str, "message": str}
    kinds |= {"wall_time": float | int, "t_end": float | int, "assumptions": list, "overrides": list, "start": str}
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
    if run.get("static") is not None:
        _check_table(StaticTable, run["static"], "static")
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
    columns (in space x, y and z) of the first position sensor relative to a base (``relative_to``), else of the
    first position sensor (none if there is neither)."""
    if run.get("mesh_study"):
        return [run["mesh_study"]["sensor"]]
    positions = [s for s in model.items["sensors"] if s["quantity"]["type"] == "position"]
    relative = [s for s in positions if s["quantity"].get("relative_to") is not None]
    chosen = relative or positions
    return [f"{chosen[0]['name']}_{axis}" for axis in "xyz"[: model.dimension]] if chosen else []


def deflection_basis(model: Model, columns: Sequence[str]) -> str:
    """What the tip deflection of ``columns`` is measured from: a base the sensor is relative to, or the ground,
    with the drivers that move the model (their prescribed motion is in an absolute deflection)."""
    sensor = next((s for s in model.items["sensors"] if columns and columns[0] in (f"{s['name']}_x", s["name"])), None)
    base = sensor["quantity"].get("relative_to") if sensor and sensor["quantity"]["type"] == "position" else None
    if base is not None:
        return f"relative to {marker_text(base)}"
    drivers = [j["name"] for j in model.items["joints"] if j["type"] == "prescribed" or j.get("position") is not None]
    if drivers:
        return (
            f"absolute: with the prescribed motion of {', '.join(drivers)} (a position sensor with relative_to "
            "measures the deflection from its base)"
        )
    return "absolute"


def marker_text(marker: dict[str, Any]) -> str:
    """A marker of the core's description in words: "cable at s = 0.5 m", "carriage at local (0, 0) m",
    "ground at (0, 0) m" (three coordinates in space)."""
    if "beam" in marker:
        return f"{marker['beam']} at s = {marker['arc_length']:.6g} m"
    if "body" in marker:
        return f"{marker['body']} at local ({_coordinates(marker['local'])}) m"
    return f"ground at ({_coordinates(marker['ground'])}) m"


def _coordinates(point: Sequence[float]) -> str:
    return ", ".join(f"{value:.6g}" for value in point)


def largest_change(result: SimulationResult, columns: Sequence[str]) -> dict[str, float]:
    """The largest |c(t) − c(0)| over time of the vector of the given sensor columns (SI unit of the columns), with
    its time [s] and the columns' values then."""
    values = np.column_stack([result.sensors[c] for c in columns])
    change = np.linalg.norm(values - values[0], axis=1)
    k = int(np.argmax(change))
    return {
        "change": float(change[k]),
        "time": float(result.sensor_times[columns[0]][k]),
        **{c: float(values[k, j]) for j, c in enumerate(columns)},
    }


REFINE_SHARE = 0.05
"""The share of a beam's largest |σ| above which an element's mesh-error indicator asks for a finer mesh there."""


def mesh_error(result: SimulationResult, points_per_element: int) -> dict[str, Any]:
    """Per beam, the mesh-error indicator (``stress_mesh_error``: the largest difference between the stress from
    equilibrium and the curvature stress) of every element [Pa], its largest value, where, its ratio to the
    beam's largest |σ| from equilibrium, and the elements to refine (``refine``: those above ``REFINE_SHARE`` of
    it)."""
    out = {}
    for beam in result.model.beams:
        per_element = result.stress_mesh_error(beam, points_per_element)
        peak = float(np.abs(result.stress_along(beam, points_per_element).stress).max())
        k = int(np.argmax(per_element))
        out[beam] = {
            "per_element": [float(x) for x in per_element],
            "largest": float(per_element[k]),
            "element": k,
            "relative": float(per_element[k] / peak) if peak > 0 else 0.0,
            "refine": [int(e) for e in np.flatnonzero(per_element > REFINE_SHARE * peak)] if peak > 0 else [],
        }
    return out


def key_numbers(model: Model, result: SimulationResult, run: dict[str, Any]) -> dict[str, Any]:
    """The numbers of ``summary.json``: maximum |σ| with where and when, the maximum tip deflection, the maximum
    deformation (largest node displacement), the first natural frequencies about the state the run starts from,
    model size and solver statistics. SI units."""
    settings = run["report"]
    system = model.assemble()
    displacement = figures.largest_node_displacement(result)
    k = int(np.argmax(displacement))
    columns = deflection_columns(model, run)
    deflection: dict[str, Any] | None = None
    if columns:
        deflection = {
            "columns": columns,
            "unit": figures.sensor_columns(model)[columns[0]][2],
            "measured": deflection_basis(model, columns),
        }
        deflection |= largest_change(result, columns)
    modes = min(settings["modes"], system.ndof - system.ncon)  # no more than the degrees of freedom
    method = settings["stress_method"]
    stress = result.max_stress(settings["points_per_element"], method=method)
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
        "output_interval": run.get("output_interval"),
        "states": len(result.state_t) if result.q is not None else 0,
        "state_interval": result.state_interval,
        "state_interval_chosen": run.get("state_interval") is None,
        "ndof": system.ndof,
        "ncon": system.ncon,
        "max_stress": stress.to_dict() | {"method": method} if stress else None,
        "stress_mesh_error": mesh_error(result, settings["points_per_element"]),
        "max_tip_deflection": deflection,
        "max_deformation": {"node_displacement": float(displacement[k]), "time": float(result.state_t[k])},
        **modal_numbers(
            model, modes, static_start=run.get("start") == "static", start=_static(result.initial, model, run)
        ),
        "solver": result.stats,
    }


def _static(initial: StaticResult | SimulationResult | None, model: Model, run: dict[str, Any]) -> StaticResult | None:
    """The static start of a run: its own, or for a run read back, solved again as its ``[static]`` table said."""
    if isinstance(initial, StaticResult):
        return initial
    table = run.get("static")
    return model.solve_static(StaticTable(**table).options()) if run.get("start") == "static" and table else None


MODAL_COORDINATES = 3000
"""The report's natural frequencies are computed for models of up to this many coordinates: the modal analysis is
dense, O(n³) (12 s for 3,200 coordinates here)."""


def modal_numbers(
    model: Model, modes: int, static_start: bool = False, start: StaticResult | None = None
) -> dict[str, Any]:
    """The first ``modes`` natural frequencies [Hz] and their damping ratios (None for a mode without a positive
    frequency) about the state the run starts from, which ``modes_about`` names: the unloaded initial state, or
    with ``static_start`` the static equilibrium at t = 0 (a tensioned wire's modes are those of its tension), the
    run's own ``start`` (solved again with the default options where it is not known)."""
    about = "the static equilibrium at t = 0" if static_start else "the unloaded initial state"
    if modes <= 0:
        return {"natural_frequencies": [], "damping_ratios": [], "modes_about": about}
    ndof = model.assemble().ndof
    if ndof > MODAL_COORDINATES:
        skipped = f"not computed: the dense modal analysis of {ndof} coordinates takes minutes; Model.modal() gives it"
        return {"natural_frequencies": [], "damping_ratios": [], "modes_about": about, "modes_skipped": skipped}
    if static_start and start is None:
        start = model.solve_static()
    modal = model.modal(modes, about=start if static_start else None)
    ratios = [float(z) if math.isfinite(z) else None for z in modal.damping_ratios]
    frequencies = [float(f) for f in modal.frequencies]
    return {"natural_frequencies": frequencies, "damping_ratios": ratios, "modes_about": about}
