"""Benchmark: the seed model (SPEC §4) — a 0.4 m steel wire, d = 1 mm, clamped at x = 0 with a 20 g tip body
welded at its free end, released horizontal under gravity — integrated with generalized-α.

One run prints ``n=N dt=H steps=S newton=K wall_s=W us_per_step=U``; with ``--csv FILE`` it writes samples every
1e-3 s (columns t, tip_x, tip_y [m], kappa_e1_mid [1/m]: curvature at the middle of the first element); with
``--compare-exudyn`` it alternates the run with the same model in Exudyn (see exudyn_seed.py) in its modified-Newton
configurations, ``--pairs`` times, and prints each one's median ``speedup=…`` and the fastest one's. ``--sizes``
prints the table for n = 2 … 16384 (each size in its own process, so the peak resident memory of each is measured
separately).

``--tolerance TOL`` runs with error-controlled steps (dt is then the first step).

``--flatness SMALL LARGE`` measures how the cost per element and step grows from SMALL to LARGE elements on a
machine whose speed drifts by tens of percent within minutes: blocks of one LARGE run and of as many SMALL runs as
fill the same wall time alternate (L S S L L S S L …, ``--blocks`` L blocks), so that each side averages the
machine over the same stretch of time; each L block is set against the mean of the S blocks beside it, and the
median of those ratios is printed with their range.

Usage: python benches/seed_case.py --elements 8 --t-end 3 --dt 1e-4 [--tolerance TOL] [--csv FILE] [--compare-exudyn]
       python benches/seed_case.py --sizes [--t-end 3]
       python benches/seed_case.py --flatness 512 16384 --t-end 1 [--blocks 4]
"""

from __future__ import annotations

import argparse
import csv
import json
import resource
import subprocess
import sys
import time
from pathlib import Path
from statistics import median

import flexmbd as fm
from flexmbd.examples import seed_model

SIZES = (2, 6, 8, 12, 32, 128, 512, 2048, 8192, 16384)
SAMPLE_INTERVAL = 1e-3


def add_stress_sensors(model: fm.Model, elements: int, points_per_element: int, method: str) -> None:
    """Stress sensors by ``method`` at ``points_per_element`` equally spaced points of every element, both outer
    fibres."""
    le = model.beams["FB"].length / elements
    for e in range(elements):
        for k in range(points_per_element):
            s = (e + (k + 0.5) / points_per_element) * le
            for fibre in ("top", "bottom"):
                model.add_stress_sensor(f"sigma_e{e + 1}_p{k}_{fibre}", "FB", s, fibre, method=method)


def solver_options(args: argparse.Namespace) -> fm.SolverOptions:
    """The solver settings of the command line, with samples every SAMPLE_INTERVAL and no states kept."""
    return fm.SolverOptions(
        dt=args.dt,
        tolerance=args.tolerance,
        linear_solver=args.linear_solver,
        rho_inf=args.rho_inf,
        output_interval=SAMPLE_INTERVAL,
        record_state=False,
        newton=fm.NewtonSettings(relative_tolerance=args.newton_tol, modified=not args.full_newton),
    )


def run_flexmbd(args: argparse.Namespace, stress_points: int = 0, method: str = "equilibrium") -> dict:
    """Runs the seed model as the command line says (with stress sensors by ``method`` at ``stress_points`` points
    per element and both fibres if > 0); returns timing, counters and the sampled tip and curvature histories."""
    elements, t_end, dt = args.elements, args.t_end, args.dt
    model = seed_model(elements, axial_points=args.axial_points)
    if stress_points:
        add_stress_sensors(model, elements, stress_points, method)
    start = time.perf_counter()
    result = model.simulate(t_end, solver_options(args))
    wall = time.perf_counter() - start
    steps = result.stats["steps"]
    return {
        "n": elements,
        "dt": dt,
        "steps": steps,
        "newton": result.stats["newton_iterations"],
        "jacobians": result.stats["jacobian_evaluations"],
        "wall_s": wall,
        "us_per_step": wall / steps * 1e6,
        "us_per_simulated_s": wall / t_end * 1e6,
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "t": result.t,
        "tip_x": result.sensors["tip_x"],
        "tip_y": result.sensors["tip_y"],
        "kappa_e1_mid": result.sensors["e1_mid_curvature"],
    }


def summary_line(r: dict) -> str:
    return (
        f"n={r['n']} dt={r['dt']:g} steps={r['steps']} newton={r['newton']} wall_s={r['wall_s']:.3f} "
        f"us_per_step={r['us_per_step']:.2f}"
    )


def write_csv(path: Path, r: dict) -> None:
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t", "tip_x", "tip_y", "kappa_e1_mid"])
        for row in zip(r["t"], r["tip_x"], r["tip_y"], r["kappa_e1_mid"], strict=True):
            w.writerow([f"{v:.12g}" for v in row])


def sizes_table(args: argparse.Namespace) -> None:
    """Each size in a fresh process (so its peak memory is its own); prints a Markdown table."""
    print(
        f"seed model, dt={args.dt:g} s, rho_inf={args.rho_inf}, t_end={args.t_end:g} s, modified Newton="
        f"{not args.full_newton}"
    )
    print("| n | steps | Newton it./step | wall [s] | µs/step | µs/step/element | s per simulated s | peak RSS [MB] |")
    print("|---|---|---|---|---|---|---|---|")
    for n in SIZES:
        cmd = [
            sys.executable,
            __file__,
            "--elements",
            str(n),
            "--t-end",
            str(args.t_end),
            "--dt",
            str(args.dt),
            "--rho-inf",
            str(args.rho_inf),
            "--newton-tol",
            str(args.newton_tol),
            "--axial-points",
            str(args.axial_points),
            "--json",
        ]
        if args.full_newton:
            cmd.append("--full-newton")
        out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
        r = json.loads(out.strip().splitlines()[-1])
        print(
            f"| {n} | {r['steps']} | {r['newton'] / r['steps']:.2f} | {r['wall_s']:.2f} | {r['us_per_step']:.1f} | "
            f"{r['us_per_step'] / n:.2f} | {r['us_per_simulated_s'] / 1e6:.2f} | {r['peak_rss_mb']:.0f} |",
            flush=True,
        )


def flatness(args: argparse.Namespace) -> None:
    """Alternates blocks of one run of the larger mesh and of runs of the smaller one that fill the last larger
    run's wall time; prints each block's µs per element-step and the ratios larger/smaller of neighbouring
    blocks."""
    small, large = args.flatness
    models = {n: seed_model(n, axial_points=args.axial_points) for n in (small, large)}
    options = solver_options(args)
    blocks: list[tuple[int, float]] = []
    window = 0.0
    for n in ([large, small, small, large] * args.blocks)[: 2 * args.blocks]:
        costs: list[float] = []
        while not costs or (n == small and sum(costs) < window):
            stats = models[n].simulate(args.t_end, options).stats
            costs.append(stats["wall_time"])
        if n == large:
            window = costs[0]
        steps = stats["steps"]
        us = sum(costs) / len(costs) / steps / n * 1e6
        print(
            f"n={n} runs={len(costs)} us_per_element_step={us:.4f} newton_per_step="
            f"{stats['newton_iterations'] / steps:.3f} matrices_per_step={stats['jacobian_evaluations'] / steps:.3f}",
            flush=True,
        )
        blocks.append((n, us))
    ratios = []
    for i, (n, us) in enumerate(blocks):
        beside = [blocks[j][1] for j in (i - 1, i + 1) if 0 <= j < len(blocks) and blocks[j][0] == small]
        if n == large and beside:
            ratios.append(us / (sum(beside) / len(beside)))
    print(
        f"flatness {small} -> {large} elements: {median(ratios):.3f}x "
        f"(median of {len(ratios)} blocks; range {min(ratios):.3f}...{max(ratios):.3f})",
        flush=True,
    )


def stress_overhead(args: argparse.Namespace, repeats: int = 7) -> None:
    """The extra wall time of stress sensors at ``args.stress_overhead`` points per element on both fibres, by
    each method: runs without and with sensors alternate, and the median of the ratios is printed."""
    sensors = 2 * args.stress_overhead * args.elements
    for method in ("equilibrium", "curvature"):
        ratios = []
        for _ in range(repeats):
            bare = run_flexmbd(args)["wall_s"]
            ratios.append(run_flexmbd(args, args.stress_overhead, method)["wall_s"] / bare)
        low, mid, high = (100 * (x - 1) for x in (min(ratios), median(ratios), max(ratios)))
        print(
            f"stress_sensors={sensors} ({method}) every {SAMPLE_INTERVAL:g} s: overhead={mid:.1f}% "
            f"(median of {repeats} alternating pairs; range {low:.1f}…{high:.1f}%)",
            flush=True,
        )


def parser() -> argparse.ArgumentParser:
    """The command line's options (their defaults: the seed model's run as documented)."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--elements", type=int, default=8)
    p.add_argument("--t-end", type=float, default=3.0)
    p.add_argument("--dt", type=float, default=1e-4)
    p.add_argument("--rho-inf", type=float, default=0.9)
    p.add_argument("--newton-tol", type=float, default=1e-8, help="relative Newton tolerance (both codes)")
    p.add_argument("--full-newton", action="store_true", help="rebuild the iteration matrix at every iteration")
    p.add_argument("--tolerance", type=float, help="error-controlled steps at this tolerance (dt: the first step)")
    p.add_argument("--linear-solver", default="auto", choices=("auto", "dense", "sparse"))
    p.add_argument(
        "--axial-points",
        type=int,
        default=5,
        help="Gauss points of the axial term (5: the rule of Exudyn's ANCFCable2D, for a like-for-like run)",
    )
    p.add_argument("--csv", type=Path)
    p.add_argument("--compare-exudyn", action="store_true")
    p.add_argument("--pairs", type=int, default=3, help="alternated runs of each code with --compare-exudyn")
    p.add_argument(
        "--stress-overhead",
        type=int,
        metavar="K",
        default=0,
        help="also run with stress sensors at K points per element, both fibres, and print the extra cost",
    )
    p.add_argument("--sizes", action="store_true")
    p.add_argument("--flatness", type=int, nargs=2, metavar=("SMALL", "LARGE"))
    p.add_argument("--blocks", type=int, default=4, help="blocks of the larger mesh with --flatness")
    p.add_argument("--json", action="store_true", help=argparse.SUPPRESS)
    return p


def main() -> None:
    args = parser().parse_args()
    if args.sizes:
        sizes_table(args)
        return
    if args.flatness:
        flatness(args)
        return
    r = run_flexmbd(args)
    if args.json:
        print(json.dumps({k: v for k, v in r.items() if not hasattr(v, "shape")}))
        return
    print(summary_line(r), flush=True)
    if args.csv:
        write_csv(args.csv, r)
    if args.stress_overhead:
        stress_overhead(args)
    if args.compare_exudyn:
        compare_exudyn(args, r)


def compare_exudyn(args: argparse.Namespace, first: dict) -> None:
    """Alternates flexmbd's run (``first`` is the first pair's) with Exudyn's modified-Newton configurations (its
    fastest at every size measured; dense solvers only up to 32 elements) ``args.pairs`` times, flexmbd first in even
    pairs and last in odd ones, and prints each configuration's median ratio of wall times and the fastest one's."""
    sys.path.insert(0, str(Path(__file__).parent))
    from exudyn_seed import simulate_seed_exudyn

    solvers = ("EigenSparse", "EigenDense", "EXUdense") if args.elements <= 32 else ("EigenSparse",)
    walls: dict[str, list[float]] = {s: [] for s in solvers}
    ratios: dict[str, list[float]] = {s: [] for s in solvers}
    ours = []
    for k in range(args.pairs):
        r = first if k == 0 else run_flexmbd(args) if k % 2 == 0 else None
        for solver in solvers:
            ex = simulate_seed_exudyn(
                args.elements,
                args.t_end,
                args.dt,
                args.rho_inf,
                args.newton_tol,
                SAMPLE_INTERVAL,
                modified_newton=True,
                linear_solver=solver,
            )
            walls[solver].append(ex["wall_s"])
        r = r or run_flexmbd(args)
        ours.append(r["wall_s"])
        n = min(len(ex["tip_y"]), len(r["tip_y"]))
        diff = max(abs(a - b) for a, b in zip(ex["tip_y"][:n], r["tip_y"][:n], strict=True))
        print(f"pair {k + 1}: wall_s={r['wall_s']:.3f} max_tip_y_difference_m={diff:.2e}", flush=True)
        for solver in solvers:
            ratios[solver].append(walls[solver][-1] / r["wall_s"])
    for solver in solvers:
        rs = ratios[solver]
        print(
            f"exudyn=modified/{solver} median_wall_s={median(walls[solver]):.3f} speedup={median(rs):.2f} "
            f"(range {min(rs):.2f}…{max(rs):.2f})"
        )
    best = min(solvers, key=lambda s: median(walls[s]))
    print(
        f"fastest exudyn=modified/{best}: speedup={median(ratios[best]):.2f} over {args.pairs} pairs "
        f"(flexmbd median wall_s={median(ours):.3f})",
        flush=True,
    )


if __name__ == "__main__":
    main()
