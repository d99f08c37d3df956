"""How a model and a run show themselves in Jupyter (``_repr_html_``): small self-contained HTML tables, SI units."""

from __future__ import annotations

import html
import math
from collections import Counter
from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from flexmbd.model.model import Model
    from flexmbd.post.results import SimulationResult


def _table(caption: str, header: Sequence[str], rows: Iterable[Sequence[object]]) -> str:
    cells = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(_shown(v))}</td>" for v in row) + "</tr>" for row in rows)
    return f"<table><caption>{html.escape(caption)}</caption><tr>{cells}</tr>{body}</table>"


def _shown(value: object) -> str:
    if isinstance(value, float):
        return f"{value:.6g}" if math.isfinite(value) else str(value)
    return str(value)


def model_html(model: Model) -> str:
    """The model's declarations: its beams (length [m], elements, material), rigid bodies, joints, loads, springs,
    contacts and sensors."""
    beams = [
        (b.name, b.length, b.elements, b.material.youngs_modulus, b.material.density, b.section.area)
        for b in model.beams.values()
    ]
    header = ("beam", "length [m]", "elements", "E [Pa]", "ρ [kg/m³]", "A [m²]")
    parts = [_table("beams", header, beams)]
    bodies = [(b["name"], b["mass"], b["inertia"]) for b in model.rigid_bodies.values()]
    if bodies:
        parts.append(_table("rigid bodies", ("body", "mass [kg]", "J [kg·m²]"), bodies))
    items = [
        ("joints", [j["type"] for j in model.items["joints"]]),
        ("loads", [load["type"] for load in model.items["loads"]]),
        ("springs", [s["type"] for s in model.items["springs"]]),
        ("contacts", ["contact" for _ in model.items["contacts"]]),
        ("point contacts", ["point contact" for _ in model.items["point_contacts"]]),
        ("catenaries", ["catenary" for _ in model.items["catenaries"]]),
        ("sensors", [s["quantity"]["type"] for s in model.items["sensors"]]),
    ]
    counts = [(what, ", ".join(f"{n} {kind}" for kind, n in Counter(kinds).items())) for what, kinds in items if kinds]
    parts.append(_table("items", ("", "count and type"), counts))
    return f"<div><strong>flexmbd Model</strong>, gravity {tuple(model.gravity)} m/s²{''.join(parts)}</div>"


def result_html(result: SimulationResult) -> str:
    """A run's status, span and solver counts, and every sensor column's range and final value with its unit."""
    s = result.stats
    t = result.t
    span = f"t = {t[0]:.6g} … {t[-1]:.6g} s, {len(t)} outputs" if len(t) else "no outputs"
    run = [
        ("status", result.status),
        ("steps", s.get("steps")),
        ("rejected steps", s.get("rejected_steps")),
        ("Newton iterations", s.get("newton_iterations")),
        ("wall time [s]", s.get("wall_time")),
        ("energy error (relative)", s.get("energy_error")),
    ]
    run += [("warning", w) for w in result.warnings]
    sensors = [
        (c, result.sensor_units[c], float(np.min(v)), float(np.max(v)), float(v[-1]))
        for c, v in result.sensors.items()
        if len(v)
    ]
    parts = [_table("run", ("", ""), run)]
    if sensors:
        parts.append(_table("sensors", ("column", "unit", "min", "max", "final"), sensors))
    return f"<div><strong>flexmbd SimulationResult</strong>, {html.escape(span)}{''.join(parts)}</div>"
