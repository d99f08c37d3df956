"""The report of a run: one self-contained HTML file, ``run_dir/report.html`` (images embedded as base64 data URIs,
inline CSS, the motion viewer's script and data inline, nothing loaded from elsewhere), built from a run directory
written by the job runner (``flexmbd.job``), with the figures as files, the ParaView series and the key numbers as
``summary.json``.

Reads (the contract with the job runner, docs/report.md): ``results.h5`` (the main run with the full state),
``run.json`` (format ``flexmbd-run`` version 1: title, description, assumptions, overrides, status, message,
wall time [s], t_end [s], report settings, mesh study, fatigue settings), ``model.toml``. Writes
``figures/*.png``, ``figures/motion.gif``, ``paraview/beams.pvd`` with its ``.vtu`` files, ``summary.json`` and
``report.html``. Values are SI (m, s, N, Pa, J, Hz); stresses are also given in MPa.

A run directory is input like any file: ``run.json`` is checked against the tables of the model file before it is
used (a damaged one raises ``ValueError`` naming the field), and nothing read executes code.
"""

from __future__ import annotations

import json
import math
from html import escape
from pathlib import Path
from typing import Any

import numpy as np

from flexmbd.examples import SEED_TITLE
from flexmbd.io.paraview import write_vtk_series
from flexmbd.io.results_file import read_results
from flexmbd.post.extremes import NAMES, WHERE
from flexmbd.post.fatigue import (
    Residue,
    assess_beam,
    count_cycles,
    output_window,
    parse_mean_stress,
    parse_sn_curve,
)
from flexmbd.post.passage import pantographs, passage
from flexmbd.post.results import SimulationResult
from flexmbd.post.stress import surface_fibres
from flexmbd.report import figures
from flexmbd.report import passage as passage_report
from flexmbd.report.html import (
    PAGE,
    STYLE,
    Picture,
    fatigue_section,
    mesh_section,
    model_section,
    numbers_section,
    picture,
    run_section,
    solver_section,
)
from flexmbd.report.summary import deflection_columns, key_numbers, largest_change, read_run
from flexmbd.report.viewer import STYLE as VIEWER_STYLE
from flexmbd.report.viewer import viewer_data, viewer_figure
from flexmbd.report.viewer3d import STYLE as VIEWER3D_STYLE
from flexmbd.report.viewer3d import viewer3d_data, viewer3d_figure

#: the ParaView series holds at most this many outputs unless ``paraview_stride`` is given: a 4 s run at every
#: 1e-3 s step would otherwise write 4001 files (32 MB) and take most of the report's time
PARAVIEW_FILES = 200
DISTRIBUTION_TIMES = 6  # times of Fig. 9 when run.json gives none
RESIDUE: Residue = "repeat"  # the run is one repeat of a duty cycle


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
    run_dir: Path, result: SimulationResult, fatigue: dict[str, Any], settings: dict[str, Any]
) -> tuple[dict[str, Any], list[Picture]]:
    """Damage along the beam, the hot spots and life, and the rainflow pictures of the hot spot's history."""
    curve = parse_sn_curve(fatigue["sn"])
    correction = parse_mean_stress(fatigue.get("mean_stress") or "none")
    beam, ppe, method = fatigue["beam"], settings["points_per_element"], settings["stress_method"]
    t_start, t_end = fatigue.get("t_start"), fatigue.get("t_end")
    assessment = assess_beam(
        result,
        beam,
        curve,
        mean_stress=correction,
        points_per_element=ppe,
        residue=RESIDUE,
        method=method,
        t_start=t_start,
        t_end=t_end,
        cycle=fatigue.get("cycle"),
    )
    p, f = np.unravel_index(int(np.argmax(assessment.damage)), assessment.damage.shape)
    window = output_window(result.state_t, t_start, t_end)
    fibres = surface_fibres(result.model.dimension)  # those assess_beam searched
    history = result.stress_along(beam, ppe, fibres, method=method).stress[window, p, f]
    cycles = count_cycles(history, residue=RESIDUE)
    _, s, _, fibre = assessment.worst
    where = f"{beam}, s = {s:.4g} m, {fibre} fibre"
    around = " (the worst of the fibres every 15° around the section)" if result.model.dimension == 3 else ""
    summary = {"beam": beam, **assessment.to_dict(), "hot_spot_cycles": float(cycles.count.sum())}
    out = run_dir / "figures"
    pictures = [
        Picture(
            figures.fatigue_damage_along(assessment, out / "fatigue_damage.png"),
            "Fatigue damage along the beam",
            f"Palmgren–Miner damage per repeat of the simulated history at every evaluation point{around}, stress "
            f"from {method}; {curve.description}.",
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


def _passages(run_dir: Path, result: SimulationResult, run: dict[str, Any]) -> tuple[list[dict[str, Any]], str]:
    """Each pantograph's passage along its catenary: its key numbers and its section of the page (tables and
    figures), its clamps' fatigue by the run's S–N curve where it has one."""
    settings, fatigue = run["report"], run.get("fatigue")
    numbers, html = [], ""
    for name in pantographs(result):
        p = passage(result, name)
        damage = None
        if fatigue:
            damage = p.fatigue(parse_sn_curve(fatigue["sn"]), parse_mean_stress(fatigue.get("mean_stress") or "none"))
        pictures = passage_report.pictures(
            result,
            p,
            run_dir / "figures",
            points_per_element=settings["points_per_element"],
            method=settings["stress_method"],
        )
        summary = p.to_dict()
        if damage is not None:
            clamp, fibre, worst = damage.worst
            summary["fatigue"] = {"sn_curve": damage.description, "clamp": clamp.name, "fibre": fibre, "damage": worst}
        numbers.append(summary)
        html += passage_report.section(p, damage) + "".join(picture(q) for q in pictures)
    return numbers, html


def _figures(
    run_dir: Path, result: SimulationResult, run: dict[str, Any], study_results: dict[str, SimulationResult]
) -> list[Picture]:
    """The simulation's figures (those of the paper's Fig. 5, 6, 8, 9, 10, energies, constraint drift, steps);
    captions refer to the paper's figures only in a report of the paper's example (``SEED_TITLE``)."""
    settings, out = run["report"], run_dir / "figures"
    model = run.get("title") or "the model"

    def paper(figure: str) -> str:
        return f" (paper {figure})" if run.get("title") == SEED_TITLE else f" of {model}"

    ppe, method = settings["points_per_element"], settings["stress_method"]
    spatial = result.model.dimension == 3
    pictures = []
    columns = deflection_columns(result.model, run)
    if columns:
        runs = study_results or {run.get("title") or "run": result}
        what = "for the meshes of the mesh study" if study_results else "of the main run"
        # in a plane the last (y, across a beam along x); in space the component that changes the most
        column = max(columns, key=lambda c: largest_change(result, [c])["change"]) if spatial else columns[-1]
        pictures.append(
            Picture(
                figures.sensor_history(runs, column, out / "sensor_history.png"),
                f"{column} against time{paper('Fig. 5')}",
                f"Sensor column {column} {what}" + (", the component of the largest change." if spatial else "."),
            )
        )
    views = " projected on the x–y, x–z and z–y planes" if spatial else ""
    pictures.append(
        Picture(
            figures.deformed_shapes(result, out / "deformed_shapes.png"),
            f"Deformed shapes{paper('Fig. 6')}",
            "Beam centre lines (cubic element shape) and rigid-body centres of mass at ten evenly spaced times"
            f"{views}.",
        )
    )
    if figures.stress_sensor_columns(result.model):
        pictures.append(
            Picture(
                figures.stress_sensor_history(result, out / "stress_sensors.png"),
                f"Stress at the stress sensors{paper('Fig. 8')}",
                f"Fibre stress σ = {'N/A − M_z y/I + M_y z/I' if spatial else 'N/A − yM/I'} recorded by every "
                "stress sensor (N and M by the sensor's method).",
            )
        )
    if figures.contact_sensor_names(result.model):
        pictures.append(
            Picture(
                figures.contact_forces(result, out / "contact_forces.png"),
                f"Contact forces of {model}",
                "Normal and friction force on the beam recorded by every contact sensor ("
                + (
                    "the friction force's size"
                    if spatial
                    else "the friction along e_z × n, n the normal from the obstacle to the beam"
                )
                + "), and the arc length of the contact point while it touches.",
            )
        )
    if result.model.beams:  # rigid bodies only: no stress to show
        times = settings["times"] or np.linspace(result.state_t[0], result.state_t[-1], DISTRIBUTION_TIMES)
        first, second = NAMES[result.model.dimension]
        both = (
            f"Stress from {method} (solid: {first}, dashed: {second} {WHERE[result.model.dimension]}) and by the "
            "other method (dotted)"
        )
        pictures += [
            Picture(
                figures.stress_distribution(
                    result, times, out / "stress_along.png", points_per_element=ppe, method=method
                ),
                f"Stress along the beams{paper('Fig. 9')}",
                f"{both} against arc length at the outputs nearest to the chosen times.",
            ),
            Picture(
                figures.stress_at_max_deformation(
                    result, out / "stress_max_deformation.png", points_per_element=ppe, method=method
                ),
                f"Stress at maximum deformation{paper('Fig. 10')}",
                f"{both} at the output where the largest displacement of any beam node from its initial position "
                "is greatest.",
            ),
            Picture(
                figures.stress_mesh_error(result, out / "stress_mesh_error.png", points_per_element=ppe),
                "Mesh-error indicator",
                "Per element, the largest difference over the run between the stress from equilibrium and the "
                "curvature stress (E(ε − yκ), Eq. 16–18 of Seo, Jung & Park 2004), as a percentage of the beam's "
                "largest stress: where it is large, refine the mesh (docs/stress.md).",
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
            figures.step_history(result, out / "step_history.png"),
            "Step history",
            "The step size before every output, the rejected steps (Newton failures and, with a tolerance, "
            "error-test failures) and the steps taken so far.",
        ),
    ]
    return pictures


def _motion(run_dir: Path, result: SimulationResult, settings: dict[str, Any]) -> str:
    """The motion viewer; writes the same frames as ``figures/motion.gif``, a file beside the page (for slides,
    or where scripts do not run), not embedded: it would double the page."""
    frames, ppe, method = settings["frames"], settings["points_per_element"], settings["stress_method"]
    figures.motion_animation(
        result, run_dir / "figures" / "motion.gif", frames=frames, points_per_element=ppe, method=method
    )
    if result.model.dimension == 3:
        return viewer3d_figure(
            viewer3d_data(result, frames=frames, points_per_element=ppe, method=method),
            heading="Motion",
            caption="The beams as tubes coloured by their largest stress around the section (red tension, blue "
            "compression, one fixed scale for the run), rigid bodies as boxes, at evenly spaced outputs, with the x "
            "(red), y (green) and z (blue) axes at the origin and a grid under the model: drag to turn the view, "
            "the wheel zooms, a right drag pans; Play runs the frames at about real time, the slider picks one, "
            "and the pointer over a beam reads the stress and its angle round the section at the nearest point.",
        )
    return viewer_figure(
        viewer_data(result, frames=frames, points_per_element=ppe, method=method),
        heading="Motion",
        caption="The beams coloured by their signed top-fibre stress (red tension, blue compression, one fixed "
        "scale for the run), rigid bodies as squares, at evenly spaced outputs: Play runs them at about real time, "
        "the slider picks one, and the pointer over a beam reads the stress at the nearest point.",
    )


def write_report(run_dir: str | Path, result: SimulationResult | None = None) -> Path:
    """Builds ``run_dir/report.html`` and its figures, ParaView series and ``summary.json`` from the run directory;
    also for failed or interrupted runs (from their partial results). ``result`` is the run's result when it is still
    in memory (it is then not read back from ``results.h5``). Returns the HTML file's path."""
    run_dir = Path(run_dir)
    run = read_run(run_dir)
    model, result = (result.model, result) if result is not None else read_results(run_dir / "results.h5")
    if result.q is None:
        raise ValueError(f"{run_dir / 'results.h5'}: the run kept no full state; the report needs record_state=True")
    ppe = run["report"]["points_per_element"]
    numbers = key_numbers(model, result, run)
    study, fatigue = run.get("mesh_study"), run.get("fatigue")
    study_results, numbers["mesh_study"] = _mesh_study(run_dir, study) if study else ({}, None)
    pictures = _figures(run_dir, result, run, study_results)
    settings = run["report"]
    numbers["fatigue"], fatigue_pictures = _fatigue(run_dir, result, fatigue, settings) if fatigue else (None, [])
    numbers["passages"], passages = _passages(run_dir, result, run)
    if model.beams:
        stride = settings.get("paraview_stride") or math.ceil(len(result.state_t) / PARAVIEW_FILES)
        write_vtk_series(
            result, run_dir / "paraview", points_per_element=ppe, stride=stride, method=settings["stress_method"]
        )
        chosen = settings.get("paraview_stride") is not None
        numbers["paraview"] = {"stride": stride, "files": math.ceil(len(result.state_t) / stride), "chosen": chosen}
    (run_dir / "summary.json").write_text(json.dumps(numbers, indent=2, allow_nan=False))

    sections = [run_section(run, numbers, run_dir), numbers_section(numbers), model_section(model, numbers)]
    if study:
        sections.append(mesh_section(study, numbers["mesh_study"]))
    sections.append("<h2>Figures</h2>\n" + "".join(picture(p) for p in pictures) + _motion(run_dir, result, settings))
    if passages:
        sections.append(passages)
    if fatigue:
        sections.append(fatigue_section(numbers["fatigue"]) + "".join(picture(p) for p in fatigue_pictures))
    sections.append(solver_section(numbers))
    toml = run_dir / "model.toml"
    if toml.exists():
        sections.append(f"<details><summary>model.toml</summary><pre>{escape(toml.read_text())}</pre></details>\n")
    title = escape(run.get("title") or f"flexmbd run {run_dir.name}")
    path = run_dir / "report.html"
    style = STYLE + VIEWER_STYLE + (VIEWER3D_STYLE if model.dimension == 3 else "")
    path.write_text(PAGE.format(title=title, style=style, body="".join(sections)), encoding="utf-8")
    return path
