"""Figures of a simulation as PNG files (and one GIF), drawn off-screen with matplotlib's Agg renderer: the paper's
Fig. 5 (a sensor for several meshes), Fig. 6 (deformed shapes), Fig. 8 (stress histories), Fig. 9 and 10 (stress
along the beams), the energy balance, the constraint drift, an animation of the motion and the fatigue pictures.
A spatial model's shapes are drawn in projections onto coordinate planes (``VIEWS``, ``view_plane``) and its
stresses are the largest and smallest around the section where a planar model's are top and bottom
(``flexmbd.post.extremes``).

Every figure function takes results and an output path and returns the path. Axes are in SI units (s, m, J), except
stresses, shown in MPa. Figures that need beam shapes or stresses need the full state (``record_state=True``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from matplotlib import colormaps
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.cm import ScalarMappable
from matplotlib.collections import LineCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from PIL import Image

from flexmbd.post.extremes import LABEL, NAMES, WHERE, extreme_fibres

if TYPE_CHECKING:
    from flexmbd.model.model import Model
    from flexmbd.post.fatigue import BeamFatigue, Cycles
    from flexmbd.post.results import SimulationResult
    from flexmbd.post.stress import Method

MPA = 1e-6  # MPa per Pa
LEGEND_ENTRIES = 12  # more lines than this are drawn without a legend, which would cover the axes
DPI = 110


def sensor_columns(model: Model) -> dict[str, tuple[str, str, str]]:
    """Every sensor column of a model → (sensor name, quantity, SI unit), in the order of the declarations (the
    core's columns)."""
    return {column: (sensor, kind, unit) for column, sensor, kind, unit in model.assemble().sensor_columns}


def stress_sensor_columns(model: Model) -> list[str]:
    """The columns of the model's ``stress`` sensors (fibre stress [Pa])."""
    return [c for c, (_, kind, _) in sensor_columns(model).items() if kind == "stress"]


def contact_sensor_names(model: Model) -> list[str]:
    """The names of the model's ``contact`` sensors."""
    return list(dict.fromkeys(sensor for sensor, kind, _ in sensor_columns(model).values() if kind == "contact"))


def largest_node_displacement(result: SimulationResult) -> np.ndarray:
    """Per output (n_out,): the largest distance |r(t) − r(0)| [m] of any beam node from its initial position."""
    largest = np.zeros(len(result.state_t))
    for beam in result.model.beams:
        nodes = result.centre_line(beam, 2)[1]  # the element ends: the nodes, in a plane or in space
        largest = np.maximum(largest, np.linalg.norm(nodes - nodes[0], axis=-1).max(axis=-1))
    return largest


def max_deformation_index(result: SimulationResult) -> int:
    """The output of maximum deformation: the one at which ``largest_node_displacement`` is greatest."""
    return int(np.argmax(largest_node_displacement(result)))


def output_indices(result: SimulationResult, times: Sequence[float] | np.ndarray) -> np.ndarray:
    """The outputs nearest to the given times [s], each once, in time order."""
    return np.unique(np.abs(result.state_t[None, :] - np.asarray(times, dtype=float)[:, None]).argmin(axis=1))


def evenly_spaced_outputs(result: SimulationResult, count: int) -> np.ndarray:
    """Up to ``count`` outputs evenly spaced in index from the first to the last."""
    return np.unique(np.linspace(0, len(result.state_t) - 1, min(count, len(result.state_t))).round().astype(int))


def _figure(rows: int = 1, size: tuple[float, float] = (7.0, 4.2), sharex: bool = False) -> tuple[Figure, np.ndarray]:
    fig = Figure(figsize=size, layout="constrained")
    FigureCanvasAgg(fig)
    return fig, fig.subplots(rows, 1, squeeze=False, sharex=sharex).ravel()


def _save(fig: Figure, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=DPI)
    return path


def sensor_history(runs: Mapping[str, SimulationResult], column: str, path: str | Path) -> Path:
    """Fig. 5: one sensor column (SI unit) against time t [s] for several runs, e.g. meshes, overlaid."""
    fig, (ax,) = _figure()
    unit = sensor_columns(next(iter(runs.values())).model)[column][2]
    for label, result in runs.items():
        ax.plot(result.sensor_times[column], result.sensors[column], lw=1.0, label=label)
    ax.set(xlabel="t [s]", ylabel=f"{column} [{unit}]", title=f"{column} against time")
    ax.grid(alpha=0.3)
    if len(runs) > 1:  # one run needs no legend (a long title in it would cover the curve)
        ax.legend(fontsize="small")
    return _save(fig, path)


#: the smallest extent of a drawing in one direction, as a fraction of the other, drawn with equal axes
FLAT_MOTION = 0.1
AXES = "xyz"
#: the projections of a spatial model's shapes, as the coordinates drawn across and up: onto the x–y, x–z and
#: z–y planes (front, top and side views when y is up)
VIEWS = ((0, 1), (0, 2), (2, 1))


def view_plane(points: np.ndarray) -> tuple[int, int]:
    """The two coordinates, in order, in which points (n, 2 or 3) [m] span the most: the plane a single projection
    of a spatial motion shows ((0, 1), x–y, in a plane)."""
    i, j = sorted(int(k) for k in np.argsort(np.ptp(points, axis=0), kind="stable")[-2:])
    return i, j


def drawn_to_scale(points: np.ndarray) -> bool:
    """Whether points (n, 2) [m] are drawn with equal axes: unless their extent in one direction is below
    ``FLAT_MOTION`` of the other."""
    span = np.ptp(points, axis=0)
    return bool(span.min() >= FLAT_MOTION * span.max())


def deformed_shapes(
    result: SimulationResult, path: str | Path, *, shapes: int = 10, points_per_element: int = 8
) -> Path:
    """Fig. 6: the beam centre lines (cubic element shape between the nodes) and the rigid bodies' centres of mass
    [m] at ``shapes`` evenly spaced outputs, coloured by time; a spatial model's in its three ``VIEWS``, one panel
    each. Drawn to scale (equal axes) unless the motion spans less than ``FLAT_MOTION`` of the drawing's width in
    one direction: then that axis is stretched, and the title says so (a 20 mm deflection of a 0.5 m beam would
    otherwise be a flat line)."""
    t, dimension = result.state_t, result.model.dimension
    indices = evenly_spaced_outputs(result, shapes)
    norm, cmap = Normalize(t[0], t[-1]), colormaps["viridis"]
    lines = [result.centre_line(beam, points_per_element)[1][indices] for beam in result.model.beams]
    centres = [result.body(body)[indices, :dimension] for body in result.model.rigid_bodies]
    views = VIEWS if dimension == 3 else ((0, 1),)
    fig, axes = _figure(len(views), size=(7.0, 4.8) if dimension == 2 else (7.0, 11.0))
    for ax, (i, j) in zip(axes, views, strict=True):
        for line in lines:
            for shape, time in zip(line, t[indices], strict=True):
                ax.plot(shape[:, i], shape[:, j], color=cmap(norm(time)), lw=1.2)
        for centre in centres:
            ax.scatter(
                centre[:, i], centre[:, j], c=t[indices], cmap=cmap, norm=norm, marker="s", edgecolors="k", zorder=3
            )
        drawn = [points.reshape(-1, dimension)[:, [i, j]] for points in (*lines, *centres)]
        to_scale = drawn_to_scale(np.concatenate(drawn)) if drawn else True
        title = f"{AXES[i]}–{AXES[j]} projection" if dimension == 3 else "deformed shapes"
        title += "" if to_scale else " (axes not to scale)"
        ax.set(xlabel=f"{AXES[i]} [m]", ylabel=f"{AXES[j]} [m]", title=title, aspect="equal" if to_scale else "auto")
        ax.grid(alpha=0.3)
    fig.colorbar(ScalarMappable(norm, cmap), ax=axes, label="t [s]")
    return _save(fig, path)


def stress_sensor_history(result: SimulationResult, path: str | Path) -> Path:
    """Fig. 8: the fibre stress σ [MPa] of every ``stress`` sensor against time t [s]."""
    columns = stress_sensor_columns(result.model)
    if not columns:
        raise ValueError("the model has no stress sensors (Model.add_stress_sensor)")
    fig, (ax,) = _figure()
    for column in columns:
        ax.plot(result.sensor_times[column], result.sensors[column] * MPA, lw=1.0, label=column)
    title = "stress at the stress sensors"
    ax.set(
        xlabel="t [s]", ylabel="σ [MPa]", title=title if len(columns) <= LEGEND_ENTRIES else f"{title} ({len(columns)})"
    )
    ax.grid(alpha=0.3)
    if len(columns) <= LEGEND_ENTRIES:
        ax.legend()
    return _save(fig, path)


def contact_forces(result: SimulationResult, path: str | Path) -> Path:
    """The normal and friction force [N] of every ``contact`` sensor against time t [s] (top), and where the contact
    acts, its arc length s [m] while it touches (bottom)."""
    names = contact_sensor_names(result.model)
    if not names:
        raise ValueError("the model has no contact sensors (Model.add_contact_sensor)")
    fig, (forces, where) = _figure(rows=2, size=(7.0, 6.0), sharex=True)
    for name in names:
        normal, t = result.sensors[f"{name}_normal_force"], result.sensor_times[f"{name}_normal_force"]
        (line,) = forces.plot(t, normal, lw=1.0, label=f"{name}: normal")
        forces.plot(
            t,
            result.sensors[f"{name}_friction_force"],
            lw=1.0,
            ls="--",
            color=line.get_color(),
            label=f"{name}: friction",
        )
        touching = np.where(normal > 0, result.sensors[f"{name}_arc_length"], np.nan)
        where.plot(t, touching, lw=1.0, color=line.get_color(), label=name)
    forces.set(ylabel="force on the beam [N]", title="contact forces")
    where.set(xlabel="t [s]", ylabel="contact point s [m]")
    for ax in (forces, where):
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    return _save(fig, path)


def stress_distribution(
    result: SimulationResult,
    times: Sequence[float] | np.ndarray,
    path: str | Path,
    *,
    points_per_element: int = 5,
    method: Method = "equilibrium",
    title: str = "stress along the beams",
) -> Path:
    """Fig. 9: top (solid) and bottom (dashed) fibre stress σ [MPa] by ``method`` (around a spatial beam's section
    the largest and the smallest, ``extreme_fibres``) against arc length s [m], one panel per beam, at the outputs
    nearest to ``times`` [s], with the other method's stress in thin dotted lines (their difference is the mesh
    error)."""
    indices = output_indices(result, times)
    other: Method = "curvature" if method == "equilibrium" else "equilibrium"
    beams = list(result.model.beams)
    fig, axes = _figure(len(beams), size=(7.0, 1.0 + 3.2 * len(beams)))
    colours = colormaps["viridis"](np.linspace(0.0, 0.9, len(indices)))
    for ax, beam in zip(axes, beams, strict=True):
        table = extreme_fibres(result, beam, points_per_element, method)
        compared = extreme_fibres(result, beam, points_per_element, other)
        s = table.points.arc_length
        for i, colour in zip(indices, colours, strict=True):
            ax.plot(s, table.stress[i, :, 0] * MPA, color=colour, lw=1.2, label=f"t = {result.state_t[i]:.3f} s")
            ax.plot(s, table.stress[i, :, 1] * MPA, color=colour, lw=1.2, ls="--")
            ax.plot(s, compared.stress[i] * MPA, color=colour, lw=0.7, ls=":")
        ax.set(xlabel=f"arc length s of {beam} [m]", ylabel="σ [MPa]")
        ax.grid(alpha=0.3)
    (first, second), where = NAMES[result.model.dimension], WHERE[result.model.dimension]
    wrap = "\n" if result.model.dimension == 3 else " "  # the spatial names are longer
    axes[0].set_title(f"{title}\n(solid: {first}, dashed: {second} {where},{wrap}from {method}; dotted: from {other})")
    axes[0].legend(fontsize="small", ncols=2)
    return _save(fig, path)


def stress_at_max_deformation(
    result: SimulationResult, path: str | Path, *, points_per_element: int = 5, method: Method = "equilibrium"
) -> Path:
    """Fig. 10: ``stress_distribution`` at the output of maximum deformation (``max_deformation_index``)."""
    i = max_deformation_index(result)
    d = largest_node_displacement(result)[i]
    title = f"at maximum deformation ({d:.4g} m)"
    return stress_distribution(
        result, [result.state_t[i]], path, points_per_element=points_per_element, method=method, title=title
    )


def stress_mesh_error(result: SimulationResult, path: str | Path, *, points_per_element: int = 5) -> Path:
    """The mesh-error indicator of every element (``stress_mesh_error``: the largest difference between the stress
    from equilibrium and the curvature stress over the run) as a percentage of the beam's largest |σ|, one bar
    per element at its arc-length span [m], one panel per beam."""
    beams = list(result.model.beams)
    fig, axes = _figure(len(beams), size=(7.0, 1.0 + 3.2 * len(beams)))
    for ax, beam in zip(axes, beams, strict=True):
        error = result.stress_mesh_error(beam, points_per_element)
        table = extreme_fibres(result, beam, 2)
        peak = float(np.abs(table.stress).max()) or 1.0
        start, end = table.points.arc_length[0::2], table.points.arc_length[1::2]
        ax.bar(start, 100.0 * error / peak, width=end - start, align="edge", edgecolor="k", lw=0.5)
        ax.set(xlabel=f"arc length s of {beam} [m]", ylabel="mesh error [% of max |σ|]")
        ax.grid(alpha=0.3)
    axes[0].set_title("mesh-error indicator: largest |σ_equilibrium − σ_curvature| over the run")
    return _save(fig, path)


def energy_balance(result: SimulationResult, path: str | Path) -> Path:
    """The energies [J] against time: kinetic T, strain U, gravity V_g, spring V_s, external work W_ext,
    dissipated D (above), and the change of the balance T + U + V_g + V_s − W_ext + D since t = 0 (below)."""
    e = result.energies
    fig, (top, bottom) = _figure(2, size=(7.0, 6.0), sharex=True)
    for label, values in (
        ("kinetic T", e.kinetic),
        ("strain U", e.strain),
        ("gravity V_g", e.gravity),
        ("spring V_s", e.spring),
        ("external work W_ext", e.external_work),
        ("dissipated D", e.dissipated),
        ("balance", e.balance),
    ):
        top.plot(result.t, values, lw=1.0, label=label)
    top.set(ylabel="energy [J]", title="energy balance")
    top.legend(fontsize="small", ncols=2)
    bottom.plot(result.t, e.balance - e.balance[0], lw=1.0, color="k")
    bottom.set(xlabel="t [s]", ylabel="balance − balance(0) [J]")
    for ax in (top, bottom):
        ax.grid(alpha=0.3)
    return _save(fig, path)


def constraint_drift(result: SimulationResult, path: str | Path) -> Path:
    """The largest constraint residual max |Φ| (m for positions) against time t [s], log scale (linear if all
    zero)."""
    fig, (ax,) = _figure()
    ax.plot(result.t, result.constraint_violation, lw=1.0)
    if (result.constraint_violation > 0).any():
        ax.set_yscale("log")
    ax.set(xlabel="t [s]", ylabel="max |Φ|", title="constraint drift")
    ax.grid(alpha=0.3, which="both")
    return _save(fig, path)


def step_history(result: SimulationResult, path: str | Path) -> Path:
    """The step size h [s] of the last step before each output against time t [s] (log scale), the rejected steps
    marked at their start and size (x: Newton failed, o: error test), and the accepted and rejected steps so far
    (below)."""
    steps = result.steps
    fig, (top, bottom) = _figure(2, size=(7.0, 5.5), sharex=True)
    top.step(result.t, steps.step_size, where="pre", lw=1.0, label="step size")
    for cause, marker in (("newton", "x"), ("error", "o")):
        rejected = [(t, h) for t, h, c in result.stats.get("rejections", []) if c == cause]
        if rejected:
            t, h = np.array(rejected).T
            top.plot(t, h, marker, ms=3, mfc="none", label=f"rejected ({cause})")
    if np.nanmin(steps.step_size, initial=np.inf) > 0:
        top.set_yscale("log")
    top.set(ylabel="h [s]", title="step history")
    top.legend(fontsize="small")
    bottom.plot(result.t, steps.accepted, lw=1.0, label="accepted")
    bottom.plot(result.t, steps.rejected, lw=1.0, label="rejected")
    bottom.set(xlabel="t [s]", ylabel="steps so far")
    bottom.legend(fontsize="small")
    for ax in (top, bottom):
        ax.grid(alpha=0.3, which="both")
    return _save(fig, path)


def frame_rate(times: np.ndarray) -> float:
    """Frames per second that play frames at these times [s] at about real time, within 1 to 50."""
    span = float(times[-1] - times[0])
    return float(np.clip(len(times) / span if span > 0 else 1.0, 1.0, 50.0))


def motion_animation(
    result: SimulationResult,
    path: str | Path,
    *,
    frames: int = 120,
    points_per_element: int = 4,
    dpi: int = 80,
    method: Method = "equilibrium",
) -> Path:
    """A GIF of the motion at up to ``frames`` evenly spaced outputs, played at about real time (1 to 50 frames per
    second): each beam is its centre line coloured by the signed top-fibre stress σ_top [MPa] (around a spatial
    beam's section the largest, ``extreme_fibres``; diverging colour map, red tension, blue compression; one fixed
    scale ±max|σ| over the whole run), each rigid body a square at its centre of mass [m]; a spatial model
    projected on the coordinate plane in which it spans the most (``view_plane``)."""
    model, t, dimension = result.model, result.state_t, result.model.dimension
    indices = evenly_spaced_outputs(result, frames)
    positions = {beam: result.centre_line(beam, points_per_element)[1] for beam in model.beams}
    # the table of the extreme fibres, which the other figures use too (it is computed once)
    extremes = {beam: extreme_fibres(result, beam, points_per_element, method) for beam in positions}
    stress = {beam: table.stress[..., 0] * MPA for beam, table in extremes.items()}
    centres = {body: result.body(body)[:, :dimension] for body in model.rigid_bodies}
    scale = max((float(np.abs(s[indices]).max()) for s in stress.values()), default=0.0) or 1.0
    norm, cmap = Normalize(-scale, scale), colormaps["RdBu_r"]
    drawn = [p[indices].reshape(-1, dimension) for p in (*positions.values(), *centres.values())]
    i, j = view_plane(np.concatenate(drawn))
    shapes = {beam: p[..., [i, j]] for beam, p in positions.items()}
    bodies = {body: p[..., [i, j]] for body, p in centres.items()}
    every = np.concatenate([xy[indices].reshape(-1, 2) for xy in (*shapes.values(), *bodies.values())])
    low, high = every.min(axis=0), every.max(axis=0)
    pad = 0.05 * max(high - low) + 1e-9
    fig, (ax,) = _figure(size=(6.4, 4.4))
    ax.set(xlim=(low[0] - pad, high[0] + pad), ylim=(low[1] - pad, high[1] + pad), aspect="equal")
    ax.set(xlabel=f"{AXES[i]} [m]", ylabel=f"{AXES[j]} [m]")
    ax.grid(alpha=0.3)
    # a dark rim under each beam keeps beams at low stress (near white in the colour map) visible: one wider line,
    # not a path effect, which matplotlib draws segment by segment (minutes for a line of a thousand elements)
    rims = {beam: ax.plot([], [], color="0.35", lw=4.0, solid_capstyle="round")[0] for beam in shapes}
    lines = {beam: ax.add_collection(LineCollection([], cmap=cmap, norm=norm, lw=2.5)) for beam in shapes}
    markers = {body: ax.plot([], [], "ks", ms=7)[0] for body in bodies}
    fig.colorbar(ScalarMappable(norm, cmap), ax=ax, label=f"{LABEL[dimension]} [MPa]")
    ax.set_title(f"t = {t[indices[-1]]:.3f} s")  # the layout leaves room for the title it is drawn with
    moving = [*rims.values(), *lines.values(), *markers.values(), ax.title]
    for artist in moving:
        artist.set_animated(True)
    # blitting: the still parts are drawn once, each frame redraws only the moving artists (a full redraw per
    # frame, as matplotlib.animation's writers do, made the seed model's GIF four to five times slower)
    fig.set_dpi(dpi)
    canvas = fig.canvas
    assert isinstance(canvas, FigureCanvasAgg)  # attached by _figure; blitting and the pixels need Agg
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    images = []
    for i in indices:
        canvas.restore_region(background)
        for beam, line in lines.items():
            xy, sigma = shapes[beam][i], stress[beam][i]
            rims[beam].set_data(xy[:, 0], xy[:, 1])
            line.set_segments(np.stack([xy[:-1], xy[1:]], axis=1))
            line.set_array(0.5 * (sigma[:-1] + sigma[1:]))
        for body, marker in markers.items():
            marker.set_data(bodies[body][i, :1], bodies[body][i, 1:])
        ax.set_title(f"t = {t[i]:.3f} s")
        for artist in moving:
            fig.draw_artist(artist)
        images.append(Image.fromarray(np.asarray(canvas.buffer_rgba())[..., :3]))
    fps = frame_rate(t[indices])
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    images[0].save(path, save_all=True, append_images=images[1:], duration=round(1000.0 / fps), loop=0)
    return path


DAMAGE_DECADES = 1e-6
"""The damage figure shows six decades below the largest damage: a point a million times less damaged than the hot
spot does not matter for the life."""


def fatigue_damage_along(fatigue: BeamFatigue, path: str | Path) -> Path:
    """Palmgren–Miner damage per repeat of the history [–] against arc length s [m], top and bottom fibre; of a
    spatial beam the worst of its fibres around the section at every point."""
    fig, (ax,) = _figure()
    if fatigue.fibres.ndim == 1:  # y of a planar beam's fibres
        curves = {f"{fibre} fibre": fatigue.damage[:, k] for k, fibre in enumerate(("top", "bottom"))}
    else:
        curves = {"worst fibre around the section": fatigue.damage.max(axis=1)}
    for label, damage in curves.items():
        ax.plot(fatigue.arc_length, damage, lw=1.2, marker=".", label=label)
    if (fatigue.damage > 0).any():
        ax.set_yscale("log")
        top = float(fatigue.damage.max())
        ax.set_ylim(top * DAMAGE_DECADES, top * 2.0)  # the decades that matter, not down to the smallest damage
    ax.set(xlabel=f"arc length s of {fatigue.beam} [m]", ylabel="damage per repeat", title="fatigue damage")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    return _save(fig, path)


def rainflow_histogram(cycles: Cycles, path: str | Path, *, bins: int = 32, title: str = "rainflow histogram") -> Path:
    """Cycle counts (half cycles count ½) per stress-range bin Δσ [MPa]."""
    counts, edges = cycles.histogram(bins)
    fig, (ax,) = _figure()
    ax.bar(edges[:-1] * MPA, counts, width=np.diff(edges) * MPA, align="edge", edgecolor="k", lw=0.5)
    ax.set(xlabel="stress range Δσ [MPa]", ylabel="cycles", title=title)
    ax.grid(alpha=0.3)
    return _save(fig, path)


def rainflow_matrix(cycles: Cycles, path: str | Path, *, bins: int = 16, title: str = "rainflow matrix") -> Path:
    """The range–mean matrix: cycle counts per (mean σ_m, range Δσ) bin [MPa]; empty bins blank."""
    counts, range_edges, mean_edges = cycles.matrix(bins, bins)
    fig, (ax,) = _figure(size=(6.0, 4.8))
    mesh = ax.pcolormesh(
        mean_edges * MPA, range_edges * MPA, np.ma.masked_equal(counts, 0.0), cmap="viridis", shading="flat"
    )
    ax.set(xlabel="mean stress σ_m [MPa]", ylabel="stress range Δσ [MPa]", title=title)
    fig.colorbar(mesh, ax=ax, label="cycles")
    return _save(fig, path)
