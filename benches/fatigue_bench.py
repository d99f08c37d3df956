"""Benchmark of the fatigue assessment (stresses in Pa):

1. rainflow counting of a 1,000,000-sample seeded random walk through the Python API (best of 5);
2. the whole-beam assessment of the seed run: 8 elements × 5 points × 2 fibres, 3 s simulated with outputs every
   1 ms (3001 samples per point), Eurocode 3 detail 71, repeat residue (best of 3; the simulation is not timed).

Usage: python benches/fatigue_bench.py [--t-end 3]
"""

from __future__ import annotations

import argparse
import time

import flexmbd as fm
import numpy as np
from flexmbd.examples import seed_model
from flexmbd.post import fatigue


def best_of(n: int, f) -> float:
    times = []
    for _ in range(n):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--t-end", type=float, default=3.0)
    args = p.parse_args()
    walk = np.cumsum(np.random.default_rng(0).normal(size=1_000_000))
    n_cycles = len(fatigue.count_cycles(walk))
    rf = best_of(5, lambda: fatigue.count_cycles(walk))
    print(f"rainflow samples=1000000 cycles={n_cycles} ms={rf * 1e3:.1f}", flush=True)

    result = seed_model(8).simulate(args.t_end, fm.SolverOptions(dt=1e-4, output_interval=1e-3))
    curve = fatigue.SNCurve.eurocode3(71e6)
    beam = fatigue.assess_beam(result, "FB", curve)
    wall = best_of(3, lambda: fatigue.assess_beam(result, "FB", curve))
    damage, s, _, fibre = beam.worst
    print(
        f"beam_assessment points={beam.damage.size} samples={len(result.t)} s={wall:.3f} "
        f"worst_damage={damage:.3e} at s={s:.4f} m ({fibre})",
        flush=True,
    )


if __name__ == "__main__":
    main()
