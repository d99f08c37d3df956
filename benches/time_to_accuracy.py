"""Benchmark: time to accuracy on the seed model (see seed_case.py) — the error against a converged reference versus
wall time, for flexmbd and Exudyn (see exudyn_seed.py), and the speed ratio Exudyn / flexmbd at errors 1e-2, 1e-3
and 1e-4.

Error measure: max |tip_y − tip_y_ref| over the samples (every 1e-3 s; every dt for the fixed steps dt > 1e-3 s, at
the reference's samples of those times) divided by the peak max |tip_y_ref|.

Reference: flexmbd with fixed steps dt = 1e-5 s and dt = 5e-6 s, Newton relative tolerance 1e-10 (modified Newton;
full Newton if that fails). The dt = 5e-6 s solution is the reference; the error measure of the dt = 1e-5 s solution
against it is printed as the floor: errors below it are not resolved. If the floor is above 1e-5, the pair is
recomputed with a tighter Newton tolerance (1e-12; the Newton error can accumulate over the run) and a warning says
so if it stays above. The reference is cached in benches/.cache/ per (elements, t_end); --no-cache recomputes it.

Runs (rho_inf = 0.9, Newton relative tolerance 1e-8, 5 Gauss points of the axial term in both codes):
- Exudyn, fixed steps on a dt ladder (2e-3 … 2.5e-5 s, about 3 per decade, each dt a divisor or multiple of the
  1e-3 s sampling and a divisor of t_end), in every configuration: modified and full Newton × EigenSparse, EXUdense,
  EigenDense;
- flexmbd, fixed steps on the same ladder (modified Newton; linear solver auto, sparse and dense; flexmbd shortens a
  step whose Newton iteration fails, so its step count can exceed t_end/dt), and error-controlled steps
  (linear solver auto) with tolerance 1e-1 … 1e-6 (2 per decade), first step 1e-4 s.

Timing: wall time of ``Model.simulate`` only (flexmbd) and of ``SolveDynamic`` only (Exudyn's ``wall_s``). The
machine may be noisy, so every point is run --repeats times and the median is reported: each pass runs all points
once, the runs of the two codes interleaved (alternating while both have runs left), every other pass in reverse
order, so the repeats of a point are spread over the whole benchmark and a burst of load hits both codes alike.
A run that fails is not repeated.

Time to accuracy at error E: per configuration, the wall time at which its (wall, error) curve along the ladder
(coarse to fine) crosses E, interpolated log-log between the two ladder points around the crossing; '≤' marks a
ladder point that already reaches E without a coarser point above E to interpolate from (so E may be reachable
sooner). Exudyn's time is that of its fastest configuration at each E (named), flexmbd fixed's that of its fastest
linear solver.

Usage: python benches/time_to_accuracy.py [--elements 8] [--t-end 3] [--repeats 3] [--csv FILE] [--no-cache]
       python benches/time_to_accuracy.py --quick   # t_end = 0.5 s, fewer points: a check that it works
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from statistics import median
from typing import cast

import flexmbd as fm
import numpy as np
from flexmbd.examples import seed_model
from flexmbd.model.options import LinearSolver

sys.path.insert(0, str(Path(__file__).parent))
from exudyn_seed import _import_exudyn, simulate_seed_exudyn
from seed_case import SAMPLE_INTERVAL

RHO_INF = 0.9
NEWTON_TOL = 1e-8
AXIAL_POINTS = 5
REFERENCE_DTS = (1e-5, 5e-6)
REFERENCE_NEWTON_TOLS = (1e-10, 1e-12)
FLOOR_LIMIT = 1e-5
ERROR_LEVELS = (1e-2, 1e-3, 1e-4)
ADAPTIVE_FIRST_STEP = 1e-4
DT_LADDER = (2e-3, 1e-3, 5e-4, 2.5e-4, 1e-4, 5e-5, 2.5e-5)
TOL_LADDER = tuple(10 ** (-k / 2) for k in range(2, 13))
QUICK_T_END = 0.5
QUICK_DT_LADDER = (2e-3, 1e-3, 2.5e-4, 1e-4)
QUICK_TOL_LADDER = (1e-1, 1e-2, 1e-3, 1e-4)
EXUDYN_SOLVERS = ("EigenSparse", "EXUdense", "EigenDense")
FLEXMBD_SOLVERS = ("auto", "sparse", "dense")
CACHE_DIR = Path(__file__).parent / ".cache"


@dataclass(frozen=True)
class Reference:
    """The reference tip_y at every 1e-3 s (from the finer step) and how far the coarser step is from it."""

    tip_y: np.ndarray
    coarse_tip_y: np.ndarray
    newton_tol: float
    full_newton: bool
    walls: tuple[float, float]

    @property
    def peak(self) -> float:
        return float(np.abs(self.tip_y).max())

    @property
    def floor(self) -> float:
        return float(np.abs(self.coarse_tip_y - self.tip_y).max()) / self.peak


@dataclass(frozen=True)
class Point:
    """One run of the benchmark: a code, its configuration and a step size (fixed) or tolerance (adaptive)."""

    code: str
    config: str
    dt: float
    tol: float | None = None


@dataclass
class Outcome:
    """What the runs of a point gave: counters and error (the same in every repeat), wall times, or the failure."""

    steps: int = 0
    newton: int = 0
    error: float = math.nan
    walls: list[float] = field(default_factory=list)
    failure: str | None = None

    @property
    def wall(self) -> float:
        return median(self.walls)


def relative_error(t: np.ndarray, tip_y: np.ndarray, reference: Reference, t_end: float, interval: float) -> float:
    """max |tip_y − tip_y_ref| / max |tip_y_ref| over the samples; they must be every ``interval`` up to t_end."""
    expected = round(t_end / interval) + 1
    index = np.rint(t / SAMPLE_INTERVAL).astype(int)
    if len(t) != expected or np.abs(t - index * SAMPLE_INTERVAL).max() > 1e-9:
        raise RuntimeError(f"samples are not every {interval:g} s up to {t_end:g} s ({len(t)} samples)")
    return float(np.abs(tip_y - reference.tip_y[index]).max()) / reference.peak


def flexmbd_options(
    dt: float, tol: float | None, linear_solver: LinearSolver, newton_tol: float, full: bool
) -> fm.SolverOptions:
    """The options of a flexmbd run: fixed steps (samples every max(1e-3 s, dt)) or error-controlled (every 1e-3 s)."""
    return fm.SolverOptions(
        dt=dt,
        tolerance=tol,
        rho_inf=RHO_INF,
        output_interval=max(SAMPLE_INTERVAL, dt) if tol is None else SAMPLE_INTERVAL,
        record_state=False,
        linear_solver=linear_solver,
        newton=fm.NewtonSettings(relative_tolerance=newton_tol, modified=not full),
    )


def simulate_tip_y(model: fm.Model, t_end: float, dt: float, newton_tol: float, full: bool) -> tuple[np.ndarray, float]:
    """tip_y with fixed steps dt (linear solver auto) and the wall time of ``simulate``."""
    options = flexmbd_options(dt, None, "auto", newton_tol, full)
    start = time.perf_counter()
    result = model.simulate(t_end, options)
    wall = time.perf_counter() - start
    return np.asarray(result.sensors["tip_y"]), wall


def reference_run(model: fm.Model, t_end: float, dt: float, newton_tol: float) -> tuple[np.ndarray, bool, float]:
    """tip_y with fixed steps dt, by modified Newton or, if that fails, full Newton; returns it, whether full Newton
    was needed, and the wall time."""
    try:
        tip_y, wall = simulate_tip_y(model, t_end, dt, newton_tol, False)
        return tip_y, False, wall
    except fm.SolverError as err:
        print(f"reference dt={dt:g}: modified Newton failed ({err}); full Newton", file=sys.stderr, flush=True)
    tip_y, wall = simulate_tip_y(model, t_end, dt, newton_tol, True)
    return tip_y, True, wall


def compute_reference(elements: int, t_end: float) -> Reference:
    """The pair of reference runs at REFERENCE_DTS; with a tighter Newton tolerance if the floor is above
    FLOOR_LIMIT."""
    model = seed_model(elements, axial_points=AXIAL_POINTS)
    for newton_tol in REFERENCE_NEWTON_TOLS:
        coarse, coarse_full, coarse_wall = reference_run(model, t_end, REFERENCE_DTS[0], newton_tol)
        fine, fine_full, fine_wall = reference_run(model, t_end, REFERENCE_DTS[1], newton_tol)
        reference = Reference(fine, coarse, newton_tol, coarse_full or fine_full, (coarse_wall, fine_wall))
        if reference.floor <= FLOOR_LIMIT:
            break
        print(
            f"reference floor {reference.floor:.3e} > {FLOOR_LIMIT:g} with Newton tolerance {newton_tol:g}",
            file=sys.stderr,
            flush=True,
        )
    return reference


def load_reference(elements: int, t_end: float, use_cache: bool) -> tuple[Reference, Path, bool]:
    """The reference from the cache, or computed (and cached); returns it, the cache file and whether it was read."""
    path = CACHE_DIR / f"time_to_accuracy_ref_n{elements}_t{t_end:g}.npz"
    if use_cache and path.exists():
        with np.load(path) as f:
            walls = (float(f["walls"][0]), float(f["walls"][1]))
            reference = Reference(f["tip_y"], f["coarse_tip_y"], float(f["newton_tol"]), bool(f["full_newton"]), walls)
        return reference, path, True
    reference = compute_reference(elements, t_end)
    CACHE_DIR.mkdir(exist_ok=True)
    np.savez(
        path,
        tip_y=reference.tip_y,
        coarse_tip_y=reference.coarse_tip_y,
        newton_tol=reference.newton_tol,
        full_newton=reference.full_newton,
        walls=np.array(reference.walls),
    )
    return reference, path, False


def run_point(point: Point, model: fm.Model, elements: int, t_end: float, reference: Reference) -> Outcome:
    """One run of ``point``: its wall time, steps, Newton iterations and error (RuntimeError if the solver fails)."""
    interval = max(SAMPLE_INTERVAL, point.dt) if point.tol is None else SAMPLE_INTERVAL
    if point.code == "exudyn":
        newton, solver = point.config.split("/")
        r = simulate_seed_exudyn(
            elements,
            t_end,
            point.dt,
            RHO_INF,
            NEWTON_TOL,
            interval,
            modified_newton=newton == "modified",
            linear_solver=solver,
        )
        error = relative_error(r["t"], r["tip_y"], reference, t_end, interval)
        return Outcome(r["steps"], r["newton_iterations"], error, [r["wall_s"]])
    solver = cast(LinearSolver, point.config.split("/")[1])
    options = flexmbd_options(point.dt, point.tol, solver, NEWTON_TOL, False)
    start = time.perf_counter()
    result = model.simulate(t_end, options)
    wall = time.perf_counter() - start
    error = relative_error(np.asarray(result.t), np.asarray(result.sensors["tip_y"]), reference, t_end, interval)
    return Outcome(result.stats["steps"], result.stats["newton_iterations"], error, [wall])


def interleave(first: list[Point], second: list[Point]) -> list[Point]:
    """Both lists merged, each spread evenly over the result (they alternate while both have points left)."""
    keyed = [((i + 0.5) / len(first), 0, p) for i, p in enumerate(first)]
    keyed += [((i + 0.5) / len(second), 1, p) for i, p in enumerate(second)]
    return [p for *_, p in sorted(keyed, key=lambda k: (k[0], k[1]))]


def measure(
    points: list[Point], elements: int, t_end: float, reference: Reference, repeats: int
) -> dict[Point, Outcome]:
    """Every point ``repeats`` times, in passes over all points (every other pass reversed); failures run once."""
    model = seed_model(elements, axial_points=AXIAL_POINTS)
    outcomes: dict[Point, Outcome] = {}
    for k in range(repeats):
        order = points if k % 2 == 0 else points[::-1]
        for i, point in enumerate(order, 1):
            known = outcomes.get(point)
            if known is not None and known.failure is not None:
                continue
            step = f"dt={point.dt:g}" if point.tol is None else f"tol={point.tol:.3g}"
            label = f"{point.code} {point.config} {step}"
            try:
                outcome = run_point(point, model, elements, t_end, reference)
            except RuntimeError as err:
                outcomes[point] = Outcome(failure=str(err).splitlines()[0])
                print(f"pass {k + 1}/{repeats} {i}/{len(order)} {label}: failed ({err})", file=sys.stderr, flush=True)
                continue
            if known is None:
                outcomes[point] = outcome
            else:
                known.walls += outcome.walls
            print(
                f"pass {k + 1}/{repeats} {i}/{len(order)} {label}: {outcome.walls[0]:.4f} s",
                file=sys.stderr,
                flush=True,
            )
    return outcomes


def time_to_accuracy(curve: list[Outcome], level: float) -> tuple[float, bool] | None:
    """The least wall time at which ``curve`` (ladder order, coarse to fine) reaches error ≤ ``level``: interpolated
    log-log where it crosses the level from above; ``True`` marks a ladder point not preceded by a point above the
    level (an upper bound). None if no point reaches the level."""
    best: tuple[float, bool] | None = None
    previous: Outcome | None = None
    for outcome in curve:
        if outcome.failure is None and outcome.error <= level:
            if previous is not None and previous.error > level:
                slope = math.log(outcome.wall / previous.wall) / math.log(outcome.error / previous.error)
                candidate = (previous.wall * (level / previous.error) ** slope, False)
            else:
                candidate = (outcome.wall, True)
            if best is None or candidate[0] < best[0]:
                best = candidate
        previous = outcome if outcome.failure is None else None
    return best


def fastest(curves: dict[str, list[Outcome]], level: float) -> tuple[str, float, bool] | None:
    """The configuration among ``curves`` with the least time to accuracy at ``level``: name, time, bound flag."""
    found = [(name, *tta) for name, curve in curves.items() if (tta := time_to_accuracy(curve, level)) is not None]
    return min(found, key=lambda f: f[1]) if found else None


def fmt_time(entry: tuple[str, float, bool] | None) -> str:
    """A time to accuracy, '≤' for an upper bound."""
    if entry is None:
        return "not reached"
    return f"{'≤ ' if entry[2] else ''}{entry[1]:.4g}"


def fmt_ratio(exudyn: tuple[str, float, bool] | None, flexmbd: tuple[str, float, bool] | None) -> str:
    """Exudyn / flexmbd, with the direction of the bound when one of the two times is an upper bound."""
    if exudyn is None or flexmbd is None:
        return "—"
    ratio = exudyn[1] / flexmbd[1]
    if exudyn[2] and flexmbd[2]:
        return f"{ratio:.3g} (both times upper bounds)"
    return f"{'≤ ' if exudyn[2] else '≥ ' if flexmbd[2] else ''}{ratio:.3g}"


def point_table(points: list[Point], outcomes: dict[Point, Outcome]) -> None:
    """One Markdown table of a configuration's ladder."""
    adaptive = points[0].tol is not None
    print(f"| {'tol' if adaptive else 'dt [s]'} | steps | Newton it/step | error | wall [s] (median) | min–max [s] |")
    print("|---|---|---|---|---|---|")
    for p in points:
        o = outcomes[p]
        key = f"{p.tol:.3g}" if adaptive else f"{p.dt:g}"
        if o.failure is not None:
            print(f"| {key} | failed: {o.failure} | | | | |")
            continue
        print(
            f"| {key} | {o.steps} | {o.newton / o.steps:.3f} | {o.error:.3e} | {o.wall:.4g} | "
            f"{min(o.walls):.4g}–{max(o.walls):.4g} |"
        )
    print()


def write_csv(path: Path, points: list[Point], outcomes: dict[Point, Outcome]) -> None:
    """Every point: code, config, dt, tol, steps, newton, error, wall (median; empty for a failed run)."""
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["code", "config", "dt", "tol", "steps", "newton", "error", "wall"])
        for p in points:
            o = outcomes[p]
            tol = "" if p.tol is None else f"{p.tol:.6g}"
            if o.failure is not None:
                w.writerow([p.code, p.config, f"{p.dt:g}", tol, "", "", "", ""])
            else:
                w.writerow([p.code, p.config, f"{p.dt:g}", tol, o.steps, o.newton, f"{o.error:.6e}", f"{o.wall:.6f}"])


def report(
    configs: dict[str, list[Point]],
    outcomes: dict[Point, Outcome],
    dts: tuple[float, ...],
) -> None:
    """Per-configuration tables, Exudyn's fastest configuration per dt, and time to accuracy."""
    for name, points in configs.items():
        print(f"### {name}\n")
        point_table(points, outcomes)

    exudyn = {name.removeprefix("exudyn "): ps for name, ps in configs.items() if name.startswith("exudyn")}
    print("### Exudyn: wall [s] (median) per dt and configuration\n")
    print(f"| dt [s] | {' | '.join(exudyn)} | fastest |")
    print(f"|---|{'---|' * len(exudyn)}---|")
    for i, dt in enumerate(dts):
        row = {name: outcomes[ps[i]] for name, ps in exudyn.items()}
        cells = [f"{o.wall:.4g}" if o.failure is None else "failed" for o in row.values()]
        done = {name: o.wall for name, o in row.items() if o.failure is None}
        best = f"{min(done, key=done.__getitem__)}" if done else "none"
        print(f"| {dt:g} | {' | '.join(cells)} | {best} |")
    print()

    curves = {name: [outcomes[p] for p in ps] for name, ps in configs.items()}
    exudyn_curves = {name.removeprefix("exudyn "): c for name, c in curves.items() if name.startswith("exudyn")}
    fixed_curves = {name.removeprefix("flexmbd "): c for name, c in curves.items() if name.startswith("flexmbd fixed")}
    adaptive_curves = {name.removeprefix("flexmbd "): c for name, c in curves.items() if "adaptive" in name}
    print("### Time to accuracy\n")
    print(
        "Wall time [s] at which error = E, interpolated log-log between the ladder points around the crossing "
        "('≤': a ladder point that already reaches E, no coarser point above E to interpolate from).\n"
    )
    print(
        "| E | Exudyn [s] | Exudyn config | flexmbd fixed [s] | flexmbd fixed config | flexmbd adaptive [s] | "
        "Exudyn / flexmbd fixed | Exudyn / flexmbd adaptive |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for level in ERROR_LEVELS:
        ex, fx, ad = (fastest(c, level) for c in (exudyn_curves, fixed_curves, adaptive_curves))
        print(
            f"| {level:g} | {fmt_time(ex)} | {ex[0] if ex else '—'} | {fmt_time(fx)} | {fx[0] if fx else '—'} | "
            f"{fmt_time(ad)} | {fmt_ratio(ex, fx)} | {fmt_ratio(ex, ad)} |"
        )
    print()


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--elements", type=int, default=8)
    p.add_argument("--t-end", type=float, help=f"end time [s] (default 3, or {QUICK_T_END:g} with --quick)")
    p.add_argument("--repeats", type=int, default=3, help="runs per point; the median wall time is reported")
    p.add_argument("--csv", type=Path, help="write every point to this CSV file")
    p.add_argument("--no-cache", action="store_true", help="recompute the reference")
    p.add_argument("--quick", action="store_true", help=f"t_end = {QUICK_T_END:g} s and fewer points: a check")
    args = p.parse_args()
    t_end = args.t_end if args.t_end is not None else QUICK_T_END if args.quick else 3.0
    dts, tols = (QUICK_DT_LADDER, QUICK_TOL_LADDER) if args.quick else (DT_LADDER, TOL_LADDER)
    for dt in dts:
        interval = max(SAMPLE_INTERVAL, dt)
        if abs(t_end / interval - round(t_end / interval)) > 1e-9 or abs(interval / dt - round(interval / dt)) > 1e-9:
            p.error(f"dt = {dt:g} s must divide t_end = {t_end:g} s and be a divisor or multiple of 1e-3 s")
    exu, _ = _import_exudyn()
    exu.config.printToConsole = False  # a failed solve is reported in the tables, not by Exudyn's banner

    load = os.getloadavg()
    print(
        f"# Time to accuracy, seed model: n={args.elements} elements, t_end={t_end:g} s, rho_inf={RHO_INF}, "
        f"Newton relative tolerance {NEWTON_TOL:g}, {AXIAL_POINTS} axial Gauss points; Exudyn {exu.__version__}; "
        f"{args.repeats} repeats (median); {os.cpu_count()} CPUs, load average at start {load[0]:.2f}\n"
    )
    start = time.perf_counter()
    reference, path, cached = load_reference(args.elements, t_end, not args.no_cache)
    floor = reference.floor
    print("## Reference\n")
    print(
        f"flexmbd, fixed steps dt = {REFERENCE_DTS[0]:g} s and {REFERENCE_DTS[1]:g} s, "
        f"{'full' if reference.full_newton else 'modified'} Newton, relative tolerance {reference.newton_tol:g} "
        f"(wall {reference.walls[0]:.4g} s and {reference.walls[1]:.4g} s); the reference is the dt = "
        f"{REFERENCE_DTS[1]:g} s solution; peak |tip_y| = {reference.peak:.6f} m; "
        f"{'read from' if cached else 'written to'} {path}.\n"
    )
    print(
        f"Floor: max|tip_y(dt={REFERENCE_DTS[0]:g}) − tip_y(dt={REFERENCE_DTS[1]:g})| / peak = {floor:.3e} "
        "(errors below this are not resolved).\n"
    )
    if floor > FLOOR_LIMIT:
        print(
            f"**WARNING: the floor {floor:.3e} is above {FLOOR_LIMIT:g} even with Newton tolerance "
            f"{reference.newton_tol:g}: errors near 1e-4 are not measured reliably.**\n"
        )

    configs: dict[str, list[Point]] = {}
    for modified in (True, False):
        for solver in EXUDYN_SOLVERS:
            config = f"{'modified' if modified else 'full'}/{solver}"
            configs[f"exudyn {config}"] = [Point("exudyn", config, dt) for dt in dts]
    for solver in FLEXMBD_SOLVERS:
        configs[f"flexmbd fixed/{solver}"] = [Point("flexmbd", f"fixed/{solver}", dt) for dt in dts]
    configs["flexmbd adaptive/auto"] = [Point("flexmbd", "adaptive/auto", ADAPTIVE_FIRST_STEP, tol) for tol in tols]

    by_ladder = sorted(
        (pt for ps in configs.values() for pt in ps), key=lambda pt: (pt.tol is not None, -(pt.tol or pt.dt))
    )
    points = interleave(
        [pt for pt in by_ladder if pt.code == "exudyn"], [pt for pt in by_ladder if pt.code != "exudyn"]
    )
    outcomes = measure(points, args.elements, t_end, reference, args.repeats)

    print("## Runs\n")
    report(configs, outcomes, dts)
    load = os.getloadavg()
    print(f"Benchmark wall time {time.perf_counter() - start:.0f} s; load average at end {load[0]:.2f}.")
    if args.csv:
        write_csv(args.csv, [pt for ps in configs.values() for pt in ps], outcomes)


if __name__ == "__main__":
    main()
