"""Benchmark: the cost per step of a sagged wire meshed along its sag, against the same wire meshed straight.

The model: a copper contact wire 60 m long, 100 mm² (E = 120 GPa, ρ = 8900 kg/m³), tensioned to T = 20 kN by the
pre-strain ε_p = T/(EA), pinned at both ends, under gravity (sag wL²/(8T) = 0.196 m), 600 elements of 0.1 m. Three
meshes of the same wire:
- straight: drawn straight between the pins (the static solve lets it sag);
- chords: drawn along its parabolic sag as a polyline of 60 chords (a weld at each of the 59 corners);
- smooth: drawn along its sag as one smooth curve through the same 61 points (``fm.smooth``).
Each runs from its static equilibrium (``simulate(initial=solve_static())``) for --t-end at dt = 5e-4 s (generalized-
α, rho_inf = 0.9, modified Newton, the defaults), with no outputs but the energies. The run at rest measures what
a step costs, which is what a pantograph run over the wire repeats.

Timing: the core's wall time per step (``stats["wall_time"] / stats["steps"]``), --repeats passes over the meshes,
every other pass in reverse order; per pass the ratio of each mesh's cost per step to the straight one's, and the
medians of those ratios. The target is chords and smooth within 1.3× of straight.

Usage: python benches/sagged_wire.py [--repeats 7] [--t-end 0.25]
"""

from __future__ import annotations

import argparse
import math
from statistics import median

import flexmbd as fm
import numpy as np

COPPER = fm.Material(youngs_modulus=120e9, density=8900.0)
AREA = 1e-4  # m²
WIRE = fm.circular_section(math.sqrt(4 * AREA / math.pi))
LENGTH, ELEMENTS, TENSION, CHORDS = 60.0, 600, 20e3, 60  # m, -, N, -
SAG = COPPER.density * AREA * 9.81 * LENGTH**2 / (8 * TENSION)
MESHES = ("straight", "chords", "smooth")


def path(mesh: str) -> list:
    """The wire's drawn path: straight, or points on the parabola of its sag as chords or one smooth curve."""
    if mesh == "straight":
        return [(0.0, 0.0), (LENGTH, 0.0)]
    x = np.linspace(0.0, LENGTH, CHORDS + 1)
    points = np.column_stack([x, -4 * SAG * x * (LENGTH - x) / LENGTH**2])
    return points.tolist() if mesh == "chords" else [fm.smooth(points)]


def cost_per_step(mesh: str, t_end: float) -> tuple[float, dict]:
    """Wall time per step [s] of the run at rest from the static equilibrium, and the run's statistics."""
    model = fm.Model(gravity=(0.0, -9.81))
    prestrain = TENSION / (COPPER.youngs_modulus * AREA)
    wire = model.add_beam("wire", path(mesh), ELEMENTS, WIRE, COPPER, prestrain=prestrain)
    model.add_pin_to_ground("left", fm.BeamPoint("wire", 0.0))
    model.add_pin_to_ground("right", fm.BeamPoint("wire", wire.length))
    rest = model.solve_static(fm.StaticOptions(load_steps=4))
    run = model.simulate(t_end, fm.SolverOptions(dt=5e-4, record_state=False, output_interval=t_end), initial=rest)
    return run.stats["wall_time"] / run.stats["steps"], run.stats


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--repeats", type=int, default=7)
    p.add_argument("--t-end", type=float, default=0.25)
    args = p.parse_args()
    costs: dict[str, list[float]] = {m: [] for m in MESHES}
    stats: dict[str, dict] = {}
    for k in range(args.repeats):
        for mesh in MESHES if k % 2 == 0 else MESHES[::-1]:
            cost, stats[mesh] = cost_per_step(mesh, args.t_end)
            costs[mesh].append(cost)
    print(f"sagged wire, {ELEMENTS} elements, {args.t_end} s at dt = 5e-4 s, {args.repeats} passes")
    for mesh in MESHES:
        ratios = [c / s for c, s in zip(costs[mesh], costs["straight"], strict=True)]
        s = stats[mesh]
        rejected = s["newton_rejections"] + s["error_rejections"]
        print(
            f"  {mesh:9s} {1e3 * median(costs[mesh]):.3f} ms per step, {median(ratios):.2f}× straight "
            f"(range {min(ratios):.2f}–{max(ratios):.2f}); Newton iterations per step "
            f"{s['newton_iterations'] / s['steps']:.2f}, rejected steps {rejected}"
        )


if __name__ == "__main__":
    main()
