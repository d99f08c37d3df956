"""Benchmark: the cost per step of contact between two beams, and how it grows with the elements.

The model: a steel strip 10 × 1 mm, pinned at its left end, lying along its whole length on a rail 20 × 10 mm
clamped every metre, under gravity, k = 1e6 N/m², c = 500 N·s/m²; n elements of 10 mm in each (n/100 m long: the
element length, not the count, sets how many of the rail's elements each of the strip's may reach). Two variants:
- beams: the strip's contact is with the rail's surface (``BeamSurface``), the rail a beam of its own;
- rigid: the same strip on a rigid line where the rail's top would be, the rail alone beside it (same unknowns).
Each runs from its static equilibrium for --t-end at dt = 1e-4 s (the defaults otherwise).

Timing: the core's wall time per step, --repeats passes alternating the variants; per pass the ratio of the beams'
cost to the rigid line's, and the medians of those ratios and of the µs per step per element. The contact along
the whole strip touches every element at every residual: the cost per element and step should stay flat with n.

Usage: python benches/beam_contact.py [--repeats 5] [--t-end 0.02] [--sizes 100 400 1600]
"""

from __future__ import annotations

import argparse
from statistics import median

import flexmbd as fm

STEEL = fm.Material(youngs_modulus=2.1e11, density=7850.0)
STRIP = fm.rectangular_section(0.01, 0.001)
RAIL = fm.rectangular_section(0.02, 0.01)
TOP = 0.005 + 0.0005 - 1e-6  # the strip's centre line, sunk 1 µm into the rail's top


def cost_per_step(variant: str, n: int, t_end: float) -> tuple[float, dict]:
    """Wall time per step [s] of the run from the static equilibrium, and the run's statistics."""
    m = fm.Model(gravity=(0.0, -9.81))
    length = n / 100
    m.add_beam("rail", [(0.0, 0.0), (length, 0.0)], n, RAIL, STEEL)
    for k in range(round(length) + 1):
        m.add_clamp(f"support{k}", fm.BeamPoint("rail", float(k)))
    m.add_beam("strip", [(0.0, TOP), (length, TOP)], n, STRIP, STEEL)
    m.add_pin_to_ground("pin", fm.BeamPoint("strip", 0.0))
    obstacle = fm.BeamSurface("rail") if variant == "beams" else fm.Line(fm.Ground((0.0, 0.005)))
    m.add_contact("lying", "strip", obstacle, stiffness=1e6, damping=500.0)
    rest = m.solve_static()
    run = m.simulate(t_end, fm.SolverOptions(dt=1e-4, record_state=False, output_interval=t_end), initial=rest)
    return run.stats["wall_time"] / run.stats["steps"], run.stats


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--t-end", type=float, default=0.02)
    p.add_argument("--sizes", type=int, nargs="+", default=[100, 400, 1600])
    args = p.parse_args()
    print(f"strip on a rail, dt = 1e-4 s, {args.t_end} s, {args.repeats} passes")
    for n in args.sizes:
        ratios, per_element, stats = [], [], {}
        for k in range(args.repeats):
            order = ("beams", "rigid") if k % 2 == 0 else ("rigid", "beams")
            cost = {}
            for variant in order:
                cost[variant], stats[variant] = cost_per_step(variant, n, args.t_end)
            ratios.append(cost["beams"] / cost["rigid"])
            per_element.append(cost["beams"] / (2 * n) * 1e6)
        beams = stats["beams"]
        print(
            f"  n = {n:5d} per beam: {median(per_element):.3f} µs per step per element, "
            f"beams / rigid line {median(ratios):.2f}× (range {min(ratios):.2f}–{max(ratios):.2f}); "
            f"Newton iterations per step {beams['newton_iterations'] / beams['steps']:.2f}, "
            f"rejected steps {beams.get('rejected_steps', 0)}"
        )


if __name__ == "__main__":
    main()
