"""Benchmark and validation run: the EN 50318:2002 reference case (examples/catenary: ten spans of 60 m, the
2-mass pantograph at 120 N) at 250 and 300 km/h, its contact-force statistics over the two central spans beside the
standard's acceptance ranges (as published in a peer-reviewed validation table; the inputs are those commonly
reproduced in the literature, see docs/catenary.md), with the run's wall time, Newton iterations and cost per
element-step.

The pantograph starts 30 m into the line and runs to 60 m before its end (the statistics need the wave field of
the spans before the section); ``fm.passage`` gives the statistics over the evaluation section, the two central
spans (240–360 m), the force filtered at 20 Hz, zero-phase; the uplift is the largest rise of the contact wire
above its static position at the supports 240, 300 and 360 m; the clamps' stress range is max − min of the
contact wire's fibre stress at each of the section's 21 clamps and steady arms (their mean and largest).

With --sensitivity it runs 250 km/h once more for each variant of the line's support and clamp modelling in
VARIANTS (each value illustrative, not the standard's), to show how much each moves the statistics.

With --compare-seed it runs the seed model (seed_case.py, its defaults but 512 elements) and the reference case at
each speed alternately, --repeats times, and prints both costs per element-step and the median of their ratios
(alternating pairs share the machine's state: a ratio is steadier than either time).

Usage: python benches/catenary_en50318.py [--speeds 250 300] [--elements 8] [--clamp 0.05] [--dt 5e-4]
       python benches/catenary_en50318.py --sensitivity [--elements 4 --clamp 0]
       python benches/catenary_en50318.py --compare-seed [--repeats 3] --speeds 300 --elements 8 --dt 2.5e-4
"""

from __future__ import annotations

import argparse
import resource
import sys
import time
from pathlib import Path
from statistics import median

import flexmbd as fm
from flexmbd.io.model_file import load_model_file

sys.path.insert(0, str(Path(__file__).parent))
import seed_case

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "catenary" / "catenary.toml"
OUTPUT = 1e-3
"""The outputs' interval [s], as in examples/catenary."""
RANGES = {  # EN 50318:2002, reference model: (250 km/h, 300 km/h)
    "mean": ((110, 120), (110, 120)),
    "std": ((26, 31), (32, 40)),
    "statistical_max": ((190, 210), (210, 230)),
    "statistical_min": ((20, 40), (-5, 20)),
    "max": ((175, 210), (190, 225)),
    "min": ((50, 75), (30, 55)),
    "uplift": ((48, 55), (55, 65)),
    "loss_of_contact": ((0, 0), (0, 0)),
}


VARIANTS = {
    "steady arms of 1 kg": {"steady_arm": {"mass": 1.0, "stiffness": 0.0, "damping": 0.0}},
    "droppers of 0.2 kg, clamps of 0.165 kg (contact wire) and 0.195 kg (messenger)": {
        "droppers": {"mass": 0.2},
        "contact_wire": {"clamp_mass": 0.165},
        "messenger": {"clamp_mass": 0.195},
    },
    "messenger supports of 2 kg on 1 MN/m": {"messenger_support": {"mass": 2.0, "stiffness": 1e6, "damping": 0.0}},
    "droppers damped, 10 N·s/m": {"droppers": {"damping": 10.0}},
}
"""Changes to the line's description (merged into its fields) whose effect --sensitivity shows."""

SEED_ELEMENTS = 512
"""Elements of the seed model that --compare-seed runs."""


def run(speed_kmh: float, elements: int, clamp: float, dt: float, changes: dict | None = None) -> dict:
    """The reference case at ``speed_kmh`` on ``elements`` per interval (graded from ``clamp`` [m] at the clamps; 0:
    equal) with the line's description changed by ``changes``: its statistics [N, mm, %], the clamps' stress ranges
    [MPa] and the run's figures."""
    loaded = load_model_file(EXAMPLE).build()
    line = loaded.items["catenaries"][0] | {"elements_per_interval": elements, "clamp_element_length": clamp or None}
    for key, value in (changes or {}).items():
        line[key] = (line[key] or {}) | value if isinstance(value, dict) else value
    speed = speed_kmh / 3.6
    model = fm.Model()
    model.add_described("catenaries", {k: v for k, v in line.items() if v is not None})
    model.add_described("pantographs", loaded.items["pantographs"][0] | {"speed": speed})
    static = model.solve_static()
    start = time.perf_counter()
    result = model.simulate(
        (600.0 - 60.0 - 30.0) / speed,
        fm.SolverOptions(dt=dt, output_interval=OUTPUT, record_state=False),
        initial=static,
    )
    wall = time.perf_counter() - start
    passage = fm.passage(result)
    stats = passage.statistics
    assert stats is not None
    ranges = 1e-6 * passage.stress_range.max(axis=1)
    n_elements = sum(b.elements for b in model.beams.values())
    steps = result.stats["steps"]
    return {
        **{k: getattr(stats, k) for k in ("mean", "std", "statistical_max", "statistical_min", "max", "min")},
        "uplift": 1e3 * float(passage.max_uplift.max()),
        "loss_of_contact": stats.loss_of_contact,
        "clamp_range_mean": float(ranges.mean()),
        "clamp_range_max": float(ranges.max()),
        "wall": wall,
        "steps": steps,
        "iterations": result.stats["newton_iterations"] / steps,
        "element_step_us": 1e6 * wall / (steps * n_elements),
        "elements": n_elements,
        "memory_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
    }


def compare_seed(speeds: list[float], elements: int, clamp: float, dt: float, repeats: int) -> None:
    """The seed model at SEED_ELEMENTS elements and the reference case at each of ``speeds``, alternately,
    ``repeats`` times: the medians of both costs per element-step [µs], of their iterations per step, and the median
    of the ratios of the pairs with their range."""
    seed_args = seed_case.parser().parse_args(["--elements", str(SEED_ELEMENTS)])
    for v in speeds:
        seeds, lines = [], []
        for _ in range(repeats):
            seeds.append(seed_case.run_flexmbd(seed_args))
            lines.append(run(v, elements, clamp, dt))
        seed_cost = [r["us_per_step"] / r["n"] for r in seeds]
        line_cost = [r["element_step_us"] for r in lines]
        ratios = [a / b for a, b in zip(line_cost, seed_cost, strict=True)]
        print(
            f"{v:g} km/h, {lines[0]['elements']} elements: {median(line_cost):.3f} µs per element-step, "
            f"{median(r['iterations'] for r in lines):.2f} iterations per step; seed model, {SEED_ELEMENTS} elements: "
            f"{median(seed_cost):.3f} µs, {median(r['newton'] / r['steps'] for r in seeds):.2f} iterations per step; "
            f"ratio {median(ratios):.3f} (median of {repeats} alternating pairs; range {min(ratios):.3f}…"
            f"{max(ratios):.3f})",
            flush=True,
        )


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--speeds", type=float, nargs="+", default=[250.0, 300.0])
    p.add_argument("--elements", type=int, default=8, help="elements per interval between droppers")
    p.add_argument("--clamp", type=float, default=0.05, help="elements beside the clamps [m] (0: equal elements)")
    p.add_argument("--dt", type=float, default=5e-4)
    p.add_argument("--sensitivity", action="store_true", help="the variants of VARIANTS at 250 km/h")
    p.add_argument(
        "--compare-seed", action="store_true", help="cost per element-step beside the seed model's, runs alternating"
    )
    p.add_argument("--repeats", type=int, default=3, help="pairs of runs of --compare-seed")
    args = p.parse_args()
    if args.compare_seed:
        compare_seed(args.speeds, args.elements, args.clamp, args.dt, args.repeats)
        return
    if args.sensitivity:
        keys = ("mean", "std", "statistical_max", "statistical_min", "max", "min", "uplift", "loss_of_contact")
        print("| line | " + " | ".join(keys) + " |")
        for name, changes in {"as in examples/catenary": {}, **VARIANTS}.items():
            r = run(250.0, args.elements, args.clamp, args.dt, changes)
            print(f"| {name} | " + " | ".join(f"{r[k]:.1f}" for k in keys) + " |")
        return
    results = {v: run(v, args.elements, args.clamp, args.dt) for v in args.speeds}
    print(f"{args.elements} elements per interval (from {args.clamp:g} m at the clamps), dt = {args.dt:g} s")
    print("| quantity | " + " | ".join(f"{v:g} km/h | range" for v in args.speeds) + " |")
    for key, ranges in RANGES.items():
        cells = []
        for v in args.speeds:
            low, high = ranges[0 if v == 250.0 else 1] if v in (250.0, 300.0) else ("", "")
            cells.append(f"{results[v][key]:.1f} | {low}–{high}")
        print(f"| {key} | " + " | ".join(cells) + " |")
    for v in args.speeds:
        r = results[v]
        print(
            f"{v:g} km/h: {r['elements']} elements, {r['steps']} steps, {r['iterations']:.2f} iterations per step, "
            f"{r['wall']:.1f} s, {r['element_step_us']:.3f} µs per element-step, peak memory {r['memory_mb']:.0f} MB; "
            f"clamps' stress range mean {r['clamp_range_mean']:.1f} MPa, largest {r['clamp_range_max']:.1f} MPa"
        )


if __name__ == "__main__":
    main()
