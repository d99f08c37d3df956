"""Benchmark: the cost per step of a pantograph head carried along a 600-element wire by a contact, against the same
wire under a moving force of the head's push.

The model: a copper contact wire 60 m long, 120 mm² (E = 120 GPa, 1.08 kg/m), tensioned to T = 20 kN by its
pre-strain, pinned at both ends, no gravity, 600 elements of 0.1 m. Two loadings of the same wire:
- force: a force of 120 N moving along it at 50 m/s from x = 10 m (``add_moving_force``);
- head: a 10 kg rigid body driven along x at 50 m/s (its height free) and pushed down by 120 N, pressing the wire
  through a contact, a circle of R = 50 mm on the body (k = 9e6 N/m²): the body's coordinates join the system
  (the bordered band LU keeps them in its border) and the contact's narrow phase runs at every residual.
Each runs 0.1 s at dt = 1e-4 s (generalized-α, rho_inf = 0.9, modified Newton), outputs every 1 ms, no state kept.
The wire at rest, with nothing on it, would take one Newton iteration per step where these take two: it is not the
comparison.

Timing: the core's wall time per step (``stats["wall_time"] / stats["steps"]``), --repeats passes over the two,
every other pass in reverse order; per pass the ratio of the head's cost to the force's, and the median of those
ratios. The target is the head within +25 % of the force.

Usage: python benches/pantograph_head.py [--repeats 7] [--t-end 0.1]
"""

from __future__ import annotations

import argparse
from statistics import median

import flexmbd as fm

TENSION, LINE_MASS, E, DIAMETER = 2e4, 1.08, 1.2e11, 0.0124  # N, kg/m, Pa, m
SECTION = fm.circular_section(DIAMETER)
LENGTH, ELEMENTS, SPEED, PUSH, RADIUS = 60.0, 600, 50.0, 120.0, 0.05  # m, -, m/s, N, m
LOADINGS = ("force", "head")


def cost_per_step(loading: str, t_end: float) -> tuple[float, dict]:
    """Wall time per step [s] of the run, and the run's statistics."""
    m = fm.Model(gravity=(0.0, 0.0))
    copper = fm.Material(youngs_modulus=E, density=LINE_MASS / SECTION.area)
    m.add_beam("wire", [(0.0, 0.0), (LENGTH, 0.0)], ELEMENTS, SECTION, copper, prestrain=TENSION / (E * SECTION.area))
    m.add_pin_to_ground("left", fm.BeamPoint("wire", 0.0))
    m.add_pin_to_ground("right", fm.BeamPoint("wire", LENGTH))
    drive = fm.Linear(SPEED, offset=10.0)
    if loading == "force":
        m.add_moving_force("pantograph", "wire", drive, (0.0, -PUSH))
    else:
        lift = RADIUS + DIAMETER / 2
        m.add_rigid_body("head", mass=10.0, inertia=1e-3, position=(10.0, lift), velocity=(SPEED, 0.0, 0.0))
        m.add_prescribed_motion("run", "head", x=drive, theta=fm.Constant(0.0))
        m.add_contact("shoe", "wire", fm.Circle(fm.BodyPoint("head"), RADIUS), stiffness=9e6)
        m.add_force("push", fm.BodyPoint("head"), (0.0, -PUSH))
    run = m.simulate(t_end, fm.SolverOptions(dt=1e-4, output_interval=1e-3, record_state=False))
    return run.stats["wall_time"] / run.stats["steps"], run.stats


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--repeats", type=int, default=7)
    p.add_argument("--t-end", type=float, default=0.1)
    args = p.parse_args()
    costs: dict[str, list[float]] = {k: [] for k in LOADINGS}
    stats: dict[str, dict] = {}
    for k in range(args.repeats):
        for loading in LOADINGS if k % 2 == 0 else LOADINGS[::-1]:
            cost, stats[loading] = cost_per_step(loading, args.t_end)
            costs[loading].append(cost)
    ratios = [h / f for h, f in zip(costs["head"], costs["force"], strict=True)]
    print(f"pantograph head, {ELEMENTS} elements, {args.t_end} s at dt = 1e-4 s, {args.repeats} passes")
    for loading in LOADINGS:
        s = stats[loading]
        print(
            f"  {loading:5s} {1e6 * median(costs[loading]):.0f} µs per step; Newton iterations per step "
            f"{s['newton_iterations'] / s['steps']:.3f}, contact updates per step "
            f"{s['contact_updates'] / s['steps']:.3f}, rejected steps {s['rejected_steps']}"
        )
    print(f"  head / force: {median(ratios):.3f} (range {min(ratios):.3f}–{max(ratios):.3f})")


if __name__ == "__main__":
    main()
