"""The report's section on a pantograph's passage along a catenary (``flexmbd.post.passage``): the EN 50318
statistics, the uplift at the supports and the stress and fatigue at the clamps as tables, and four figures — the
contact force raw and filtered against the head's position, the uplift against it, the wave pattern of the contact
wire and its stress along the evaluation section at the worst instant. Forces in N, lengths in m (uplift in mm),
stresses in MPa."""

from __future__ import annotations

from html import escape
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from flexmbd.report.figures import MPA, _figure, _save
from flexmbd.report.html import Picture, _table

if TYPE_CHECKING:
    from flexmbd.post.passage import ClampFatigue, Passage
    from flexmbd.post.results import SimulationResult
    from flexmbd.post.stress import Method

MM = 1e3  # mm per m


def _section_marks(ax: Any, passage: Passage) -> None:
    """The evaluation section shaded and its supports as dotted lines."""
    ax.axvspan(*passage.section, color="0.92", zorder=0, label="evaluation section")
    for s in passage.supports:
        ax.axvline(s, color="0.5", ls=":", lw=0.8)


def contact_force(passage: Passage, path: str | Path) -> Path:
    """The contact force [N] raw and filtered at 20 Hz against the head's position [m], with F_m and F_m ± 3σ over
    the evaluation section."""
    fig, (ax,) = _figure(size=(8.0, 4.2))
    _section_marks(ax, passage)
    ax.plot(passage.position, passage.force, color="0.6", lw=0.5, label="raw")
    ax.plot(passage.position, passage.filtered, color="C0", lw=1.2, label="filtered, 20 Hz")
    stats = passage.statistics
    if stats is not None:
        for value, style, label in (
            (stats.mean, "-", "F_m"),
            (stats.statistical_max, "--", "F_m ± 3σ"),
            (stats.statistical_min, "--", None),
        ):
            ax.hlines(value, *passage.section, colors="C3", linestyles=style, lw=1.0, label=label)
    ax.set(xlabel="head position along the contact wire [m]", ylabel="contact force [N]")
    ax.set_title(f"{passage.pantograph} on {passage.catenary}")
    ax.legend(fontsize="small", ncols=3)
    return _save(fig, path)


def uplift(passage: Passage, path: str | Path) -> Path:
    """The head's rise and the contact wire's uplift at each support of the section [mm] against the head's
    position [m]; a marker at each support's largest uplift."""
    fig, (ax,) = _figure(size=(8.0, 4.2))
    _section_marks(ax, passage)
    ax.plot(passage.position, MM * passage.head_rise, color="C0", lw=1.2, label="head's rise")
    for k, s in enumerate(passage.supports):
        history = MM * passage.uplift[:, k]
        ax.plot(
            passage.position, history, lw=0.8, color="C1", alpha=0.7, label="uplift at the supports" if k == 0 else None
        )
        ax.plot(s, history.max(), "v", color="C3", label="largest at a support" if k == 0 else None)
    ax.set(xlabel="head position along the contact wire [m]", ylabel="rise above the start [mm]")
    ax.legend(fontsize="small")
    return _save(fig, path)


def wave_pattern(result: SimulationResult, passage: Passage, path: str | Path) -> Path:
    """The contact wire's rise above its start [mm] over the evaluation section and the kept states' times, with the
    head's path."""
    points, xy = result.centre_line(f"{passage.catenary}.contact_wire", 2)
    inside = (points.arc_length >= passage.section[0]) & (points.arc_length <= passage.section[1])
    s, order = points.arc_length[inside], np.argsort(points.arc_length[inside], kind="stable")
    rise = MM * (xy[:, inside, 1] - xy[0, inside, 1])
    fig, (ax,) = _figure(size=(8.0, 4.6))
    scale = float(np.abs(rise).max()) or 1.0
    mesh = ax.pcolormesh(s[order], result.state_t, rise[:, order], cmap="RdBu_r", vmin=-scale, vmax=scale)
    fig.colorbar(mesh, ax=ax, label="rise of the contact wire [mm]")
    ax.plot(passage.position, passage.t, color="k", lw=1.0, label="head")
    ax.set(xlim=passage.section, ylim=(result.state_t[0], result.state_t[-1]))
    ax.set(xlabel="arc length along the contact wire [m]", ylabel="t [s]", title="wave pattern")
    ax.legend(fontsize="small", loc="upper left")
    return _save(fig, path)


def worst_output(passage: Passage) -> int:
    """The output at which a clamp's stress departs most from its start."""
    change = np.abs(passage.stress - passage.stress[0])
    return int(np.unravel_index(int(np.argmax(change)), change.shape)[0])


def stress_at_worst(
    result: SimulationResult, passage: Passage, path: str | Path, *, points_per_element: int, method: Method
) -> Path:
    """The contact wire's top and bottom fibre stress [MPa] along the evaluation section at the kept state nearest
    the worst instant (``worst_output``) and at the start, the clamps marked."""
    beam = f"{passage.catenary}.contact_wire"
    table = result.stress_along(beam, points_per_element, ("top", "bottom"), method=method)
    s = table.points.arc_length
    inside = (s >= passage.section[0]) & (s <= passage.section[1])
    t_worst = passage.t[worst_output(passage)]
    k = int(np.argmin(np.abs(result.state_t - t_worst)))
    fig, (ax,) = _figure(size=(8.0, 4.2))
    for f, (fibre, colour) in enumerate((("top", "C3"), ("bottom", "C0"))):
        ax.plot(s[inside], MPA * table.stress[0, inside, f], color=colour, lw=0.8, ls=":", label=f"{fibre}, start")
        ax.plot(
            s[inside],
            MPA * table.stress[k, inside, f],
            color=colour,
            lw=1.2,
            label=f"{fibre}, t = {result.state_t[k]:.3f} s",
        )
    for clamp in passage.clamps:
        ax.axvline(clamp.arc_length, color="0.75", lw=0.6, zorder=0)
    ax.axvline(float(np.interp(result.state_t[k], passage.t, passage.position)), color="k", lw=1.0, ls="--")
    ax.set(xlabel="arc length along the contact wire [m]", ylabel="fibre stress [MPa]")
    ax.set_title("at the worst instant (dashed: the head; grey: clamps)")
    ax.legend(fontsize="small", ncols=2)
    return _save(fig, path)


def pictures(
    result: SimulationResult, passage: Passage, out: Path, *, points_per_element: int, method: Method
) -> list[Picture]:
    """The passage's four figures in ``out``, named after the pantograph."""
    name = passage.pantograph
    section = f"{passage.section[0]:.1f}–{passage.section[1]:.1f} m"
    return [
        Picture(
            contact_force(passage, out / f"{name}_contact_force.png"),
            f"Contact force of {name}",
            "Raw (grey) and low-pass filtered at 20 Hz, zero-phase (a 4th-order Butterworth filter run forward and "
            f"backward), against the head's position; F_m and F_m ± 3σ over the evaluation section {section} "
            "(shaded), supports dotted.",
        ),
        Picture(
            uplift(passage, out / f"{name}_uplift.png"),
            f"Uplift under {name}",
            "The head's rise and the contact wire's uplift at each support of the section (the rise above the "
            "first output), against the head's position; triangles: each support's largest uplift.",
        ),
        Picture(
            wave_pattern(result, passage, out / f"{name}_wave_pattern.png"),
            f"Wave pattern under {name}",
            "The contact wire's rise above its start over the evaluation section at the kept states, and the "
            "head's path: the waves run ahead of the head at √(T/ρA) and are reflected at the supports.",
        ),
        Picture(
            stress_at_worst(
                result, passage, out / f"{name}_stress_along.png", points_per_element=points_per_element, method=method
            ),
            f"Stress along the contact wire under {name}",
            f"Top and bottom fibre stress from {method} over the evaluation section at the kept state nearest "
            "the output where a clamp's stress departs most from its start, and at the start.",
        ),
    ]


def section(passage: Passage, fatigue: ClampFatigue | None) -> str:
    """The passage's tables: the statistics, the largest uplift at each support and the clamps' stress ranges (and
    with ``fatigue`` their damage and life in passages)."""
    st = passage.statistics
    stats = (
        "<p>The head did not reach the evaluation section: no statistics.</p>\n"
        if st is None
        else _table(
            ("F_m [N]", "σ [N]", "F_m + 3σ [N]", "F_m − 3σ [N]", "max [N]", "min [N]", "loss of contact [%]"),
            [(st.mean, st.std, st.statistical_max, st.statistical_min, st.max, st.min, st.loss_of_contact)],
        )
    )
    uplift = _table(
        ("support at s [m]", "largest uplift [mm]"),
        ((float(s), MM * float(u)) for s, u in zip(passage.supports, passage.max_uplift, strict=True)),
    )
    ranges = MPA * passage.stress_range
    header = ["clamp", "s [m]", "range top [MPa]", "range bottom [MPa]"]
    rows: list[list[Any]] = [
        [c.name, c.arc_length, *map(float, r)] for c, r in zip(passage.clamps, ranges, strict=True)
    ]
    text = ""
    if fatigue is not None:
        header += ["damage per passage", "life [passages]"]
        for row, damage, life in zip(rows, fatigue.damage.max(axis=1), fatigue.life.min(axis=1), strict=True):
            row += [float(damage), "unlimited" if np.isinf(life) else float(life)]
        clamp, fibre, damage = fatigue.worst
        text = (
            f"<p>{escape(fatigue.description)}; rainflow cycles of each clamp's history, its residue closed as a "
            f"repeat. Worst: {escape(clamp.name)}, {fibre} fibre, {damage:.6g} per passage.</p>\n"
        )
    return (
        f"<h2>Passage of {escape(passage.pantograph)} along {escape(passage.catenary)}</h2>\n"
        f"<p>EN 50318 statistics of the contact force filtered at 20 Hz, zero-phase, over the evaluation section "
        f"{passage.section[0]:.6g}–{passage.section[1]:.6g} m of the contact wire.</p>\n"
        f"{stats}{uplift}{text}{_table(header, rows)}"
    )
