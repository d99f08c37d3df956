"""The report page: HTML of the model, the key numbers, the run, the solver, the mesh study and the fatigue
assessment, with the figures as pictures."""

from __future__ import annotations

import base64
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from html import escape
from pathlib import Path
from typing import Any

from flexmbd import _core
from flexmbd.io.results_format import UNFINISHED
from flexmbd.model.model import Model
from flexmbd.post.stress import fibre_name
from flexmbd.report import figures
from flexmbd.report.summary import REFINE_SHARE, marker_text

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


def picture(picture: Picture) -> str:
    mime = "image/gif" if picture.path.suffix == ".gif" else "image/png"
    data = base64.b64encode(picture.path.read_bytes()).decode("ascii")
    return (
        f'<figure><img src="data:{mime};base64,{data}" alt="{escape(picture.heading)}">'
        f"<figcaption><b>{escape(picture.heading)}.</b> {escape(picture.caption)}</figcaption></figure>\n"
    )


def _where(item: dict[str, Any]) -> str:
    """Where a joint, load, spring or sensor acts, in words."""
    if "coordinate" in item:
        c = item["coordinate"]
        owner = c.get("body") or f"{c['beam']} node {c['node']}"
        return f"{owner}, coordinate {c['coordinate']}"
    if "a" in item:
        return f"{marker_text(item['a'])} – {marker_text(item['b'])}"
    if "at" in item:
        return marker_text(item["at"])
    if "joint" in item:
        return f"joint {item['joint']}"
    if "contact" in item:
        return f"contact {item['contact']}"
    if "obstacle" in item:
        return f"{item['beam']} – {item['obstacle']['shape']} at {marker_text(item['obstacle']['at'])}"
    where = f"{item['beam']} at s = {item['arc_length']:.6g} m" if "arc_length" in item else f"beam {item['beam']}"
    fibre = item.get("fibre")
    if fibre is None:
        return where
    return f"{where}, fibre {fibre_name(fibre)}"


def _value(item: dict[str, Any]) -> str:
    """The magnitude of a load or spring, or the function of a prescribed coordinate, in words (SI units)."""
    scaled = f" × f(t) ({item['function']['kind']})" if "function" in item else ""
    if "force" in item:
        return f"{_text(item['force'])} N{scaled}"
    if "moment" in item:
        return f"{_text(item['moment'])} N·m{scaled}"
    if "load" in item:
        return f"{_text(item['load'])} N/m{scaled}"
    if "obstacle" in item:
        mu = item["friction"]["coefficient"] if item["friction"] else 0.0
        return f"k = {item['stiffness']:.6g} N/m², c = {item['damping']:.6g} N·s/m², μ = {mu:.6g}"
    if "stiffness" in item:
        k, c = ("N·m/rad", "N·m·s/rad") if item.get("type") == "torsion" else ("N/m", "N·s/m")
        return f"k = {item['stiffness']:.6g} {k}, c = {item['damping']:.6g} {c}"
    return f"f(t) ({item['function']['kind']})" if "function" in item else ""


def model_section(model: Model, numbers: dict[str, Any]) -> str:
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
    kinds = ("joints", "loads", "springs", "contacts", "point_contacts")
    items = [(kind, item) for kind in kinds for item in spec[kind]]
    connections = _table(
        ("item", "name", "type", "where", "value"),
        ((k[:-1].replace("_", " "), i["name"], i.get("type", "penalty"), _where(i), _value(i)) for k, i in items),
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


def numbers_section(numbers: dict[str, Any]) -> str:
    s = numbers["max_stress"]
    rows = []
    if s:
        # a spatial beam's fibre is named by its angle round the section, a planar one's by its y
        spatial = s["fibre"].startswith("φ")
        fibre = s["fibre"] + (" round the section" if spatial else f" fibre (y = {s['fibre_y']:.6g} m)")
        rows.append(
            (
                f"maximum |σ| (from {s['method']})",
                f"{s['abs_stress'] * 1e-6:.6g} MPa ({s['stress']:.6g} Pa)",
                f"t = {s['time']:.6g} s, {s['beam']} element {s['element']}, s = {s['arc_length']:.6g} m, {fibre}",
            )
        )
    for beam, e in (numbers.get("stress_mesh_error") or {}).items():
        rows.append(
            (
                f"mesh-error indicator of {beam} (|equilibrium − curvature stress|)",
                f"{e['largest'] * 1e-6:.6g} MPa ({100 * e['relative']:.3g} % of max |σ|)",
                f"element {e['element']}; " + _refine(e.get("refine", [])),
            )
        )
    if numbers["max_tip_deflection"]:
        d = numbers["max_tip_deflection"]
        rows.append(
            (
                f"maximum tip deflection |Δ({', '.join(d['columns'])})|, {d.get('measured', 'absolute')}",
                f"{d['change']:.6g} {d['unit']}",
                f"t = {d['time']:.6g} s",
            )
        )
    m = numbers["max_deformation"]
    rows.append(
        ("maximum deformation (largest node displacement)", f"{m['node_displacement']:.6g} m", f"t = {m['time']:.6g} s")
    )
    freqs = ", ".join(f"{f:.6g}" for f in numbers["natural_frequencies"])
    about = numbers.get("modes_about", "the unloaded initial state")
    shown = f"{freqs} Hz" if freqs else numbers.get("modes_skipped", "not asked")
    rows.append((f"first natural frequencies (about {about})", shown, ""))
    ratios = numbers.get("damping_ratios") or []
    if any(ratios):
        text = ", ".join("—" if z is None else f"{100 * z:.4g} %" for z in ratios)
        rows.append(("their damping ratios ζ (beam damping and dampers)", text, ""))
    return "<h2>Key numbers</h2>\n" + _table(("quantity", "value", "where / when"), rows)


def run_section(run: dict[str, Any], numbers: dict[str, Any], run_dir: Path) -> str:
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
    paraview = numbers.get("paraview")
    if paraview:
        which = "every output" if paraview["stride"] == 1 else f"one output in {paraview['stride']}"
        why = (
            "as paraview_stride asks" if paraview["chosen"] else "chosen to keep the series small: set paraview_stride"
        )
        html += f"<p>ParaView series: {which}, {paraview['files']} files ({why}).</p>\n"
    return html


def solver_section(numbers: dict[str, Any]) -> str:
    # the warnings head the report; the rejected steps are counted in the table, listed in the results
    stats = [(k, v) for k, v in numbers["solver"].items() if k not in ("warnings", "rejections")]
    every = numbers.get("output_interval")
    outputs = f"{numbers['outputs']}, " + (
        f"every {every:.6g} s ([solver] output_interval)"
        if every
        else "at every step (the default, which keeps every peak of the stress history; [solver] output_interval "
        "thins them)"
    )
    kept = numbers.get("state_interval")
    states = f"{numbers.get('states', 0)}, " + (
        "at every output"
        if kept is None
        else f"every {kept:.6g} s ("
        + (
            f"chosen to keep them within {_core.STATE_BUDGET / 2**20:.0f} MiB; "
            if numbers.get("state_interval_chosen")
            else ""
        )
        + "[solver] state_interval)"
    )
    rows = [*stats, ("outputs", outputs), ("full states kept", states), ("wall time [s]", numbers["wall_time"])]
    return "<h2>Solver statistics</h2>\n" + _table(("quantity", "value"), rows)


def mesh_section(study: dict[str, Any], rows: list[dict[str, Any]]) -> str:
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


def fatigue_section(summary: dict[str, Any]) -> str:
    life, hours, cycles = summary["life_repeats"], summary["life_hours"], summary.get("life_cycles")
    life_text = "unlimited" if life is None else f"{life:.6g} repeats = {hours:.6g} h"
    if life is not None and cycles is not None:
        life_text += f" = {cycles:.6g} cycles of {summary['cycle_s']:.6g} s"
    text = (
        f"<p>{escape(summary['sn_curve'])}; mean-stress correction {escape(summary['mean_stress']['kind'])}; "
        f"one repeat = the outputs from t = {summary['window_s'][0]:.6g} s to {summary['window_s'][1]:.6g} s "
        f"({summary['history_duration_s']:.6g} s). Worst damage per repeat "
        f"{summary['worst_damage_per_repeat']:.6g} at s = {summary['arc_length']:.6g} m ({escape(summary['fibre'])} "
        f"fibre): life {life_text}.</p>\n"
    )
    hot = _table(
        ("damage per repeat", "s [m]", "element", "fibre"),
        ((h["damage"], h["arc_length"], h["element"], h["fibre"]) for h in summary["hot_spots"][:5]),
    )
    return f"<h2>Fatigue of {escape(summary['beam'])}</h2>\n{text}{hot}"


def _refine(elements: list[int]) -> str:
    """The advice of the mesh-error indicator: the elements above its share of the beam's largest stress."""
    share = f"{100 * REFINE_SHARE:g} % of max |σ|"
    if not elements:
        return f"every element below {share}: the mesh resolves the stress"
    runs: list[list[int]] = []
    for e in elements:
        if runs and e == runs[-1][-1] + 1:
            runs[-1].append(e)
        else:
            runs.append([e])
    listed = ", ".join(f"{r[0]}" if len(r) == 1 else f"{r[0]}–{r[-1]}" for r in runs)
    return f"refine elements {listed} (above {share}), e.g. twice as many elements there"
