"""The Python cost of one ``Model.simulate`` call beyond the solve itself.

A 2-element cantilever (steel wire, 0.4 m, d = 1 mm, clamped, under gravity, one tip position sensor) is
integrated for 10 steps of 1e-4 s. Its system is compiled once (``Model.assemble()``); each call then costs
the core's integration (``stats["wall_time"]``, timed around the time loop inside the core) plus everything
around it: the options' checks, crossing into the core, building the result object from the arrays the core
hands back. The overhead per call is total − wall_time; its median over the calls is reported in ms. A second
line times the first call after a declaration (which recompiles the system) for comparison.

Usage: ``python benches/python_overhead.py [--calls 2000]``.
"""

from __future__ import annotations

import argparse
import statistics
import time

import flexmbd as fm


def wire() -> fm.Model:
    """The 2-element clamped wire with a tip sensor (SI units)."""
    model = fm.Model()
    section = fm.circular_section(1e-3)
    model.add_beam("wire", [(0.0, 0.0), (0.4, 0.0)], 2, section, fm.Material(youngs_modulus=2.07e11, density=7957.7))
    model.add_clamp("clamp", fm.BeamPoint("wire", 0.0))
    model.add_sensor("tip", "position", fm.BeamPoint("wire", 0.4))
    return model


def overheads(calls: int) -> tuple[list[float], list[float]]:
    """(overheads of calls on the compiled system, overheads of first calls after a declaration) [s]."""
    options = fm.SolverOptions(dt=1e-4)
    model = wire()
    model.simulate(10e-4, options)  # warm-up
    cached = []
    for _ in range(calls):
        start = time.perf_counter()
        result = model.simulate(10e-4, options)
        cached.append(time.perf_counter() - start - result.stats["wall_time"])
    fresh = []
    for k in range(max(calls // 20, 10)):
        model.add_sensor(f"s{k}", "velocity", fm.BeamPoint("wire", 0.4))  # invalidates the compiled system
        start = time.perf_counter()
        result = model.simulate(10e-4, options)
        fresh.append(time.perf_counter() - start - result.stats["wall_time"])
    return cached, fresh


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--calls", type=int, default=2000)
    args = parser.parse_args()
    cached, fresh = overheads(args.calls)
    print(
        f"Python overhead of simulate (2 elements, 10 steps), median of {len(cached)} calls: "
        f"{1e3 * statistics.median(cached):.3f} ms (p90 {1e3 * statistics.quantiles(cached, n=10)[-1]:.3f} ms)"
    )
    print(
        f"first call after a declaration (compiles the system), median of {len(fresh)}: "
        f"{1e3 * statistics.median(fresh):.3f} ms"
    )


if __name__ == "__main__":
    main()
