"""Benchmark: what contact adds to the cost of a step on a 512-element beam with 10 obstacles.

The model, a paper path or cable guide: a steel band 2.56 m long, 20 × 0.5 mm (512 elements of 5 mm), pre-tensioned
to T = EAε_p = 210 N (ε_p = 1e-4), pinned at both ends, lightly damped (β = 1e-5 s), released straight under gravity
over ten rollers of radius 20 mm at x = (k + ½)·L/10. The five rollers k = 0, 2, 4, 6, 8 touch the band's lower
surface at rest and carry it as it sags; the five others lie 10 mm lower and are never reached (the band sags
< 0.3 mm). Contact stiffness k = 1e7 N/m² (the band sinks 10–40 µm into a roller), no damping, no friction.
Generalized-α, dt = 1e-4 s, rho_inf = 0.9, modified Newton (the defaults), outputs every 1e-3 s, no state kept.

Configurations (each run from a fresh model; the wall time is the core's, ``stats["wall_time"]``):
- bare: the band without contacts (what "without" means for ``ground``, ``far``);
- ground: the ten rollers on the ground (``Circle(Ground(…))``);
- far: the same ten contacts with the rollers 1 m below the band: nothing touches, so what they cost is only
  looking (every element's Bézier box against each roller's box) — and what the solver does differently when a
  model has contacts;
- bare-full: the bare band with full Newton (sparse LU): a matrix at every iteration, to price one matrix
  (evaluation + factorization) against one iteration with a kept matrix (see the decomposition below);
- bodies-bare, bodies: the rollers on rigid bodies (0.1 kg) whose x and θ are held and y oscillates by ±0.2 mm at
  20 Hz (prescribed motion: moving obstacles, a vibrating guide), without and with the ten contacts;
- bodies-far (only with ``--configs``): the moving rollers 1 m below the band.

Timing: every configuration runs --repeats times in passes over all of them (every other pass in reverse order), so
the runs with and without contact alternate and a burst of load hits both alike. Per pair (the same pass) the ratio
of the wall time per step with / without contact, and per Newton iteration; their medians are reported with their
range. The target is at most +20 % per step.

Decomposition: from bare and bare-full, per step w = b·(Newton iterations) + c·(matrices), b the cost of an
iteration with a kept matrix (residual + solve), c that of forming and factorizing a matrix. For each configuration
with contacts, b·n + c·m at its own counts is what the same iterations and matrices would cost without contact; the
rest is the contacts' own evaluation (looking for touching elements, forces, tangents, the touching fingerprint
Newton's method compares) and the contact updates of the kept matrix (its contact tangents and a factorization,
``stats["contact_updates"]``) plus, with rollers on bodies, the dearer solves of a matrix whose border holds the ten
bodies.

Each contact has a contact sensor (gap, forces, contact point at every output); --no-sensors leaves them out.

Usage: python benches/contact_cost.py [--repeats 5] [--t-end 0.2] [--configs bare ground far ...] [--no-sensors]
       python benches/contact_cost.py --quick   # t_end = 0.02 s, 2 repeats: a check that it works
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass, field
from statistics import median

import flexmbd as fm

STEEL = fm.Material(youngs_modulus=2.1e11, density=7850.0)
WIDTH, THICKNESS = 0.02, 0.5e-3
BAND = fm.rectangular_section(WIDTH, THICKNESS)
LENGTH, ELEMENTS, PRESTRAIN, DAMPING_BETA = 2.56, 512, 1e-4, 1e-5
ROLLERS, RADIUS, CLEARANCE, FAR = 10, 0.02, 0.01, 1.0  # -, m, m, m
STIFFNESS = 1e7  # N/m²
ROLLER_MASS = 0.1  # kg
SHAKE, SHAKE_HZ = 0.2e-3, 20.0  # m, Hz: the vertical motion of the rollers on bodies
DT, RHO_INF, OUTPUT_INTERVAL = 1e-4, 0.9, 1e-3
TARGET = 0.20  # at most +20 % per step

CONFIGS = ("bare", "ground", "far", "bare-full", "bodies-bare", "bodies", "bodies-far")
DEFAULT_CONFIGS = ("bare", "ground", "far", "bare-full", "bodies-bare", "bodies")
#: the configuration without contact each one is compared with
WITHOUT = {"ground": "bare", "far": "bare", "bodies": "bodies-bare", "bodies-far": "bodies-bare"}


def roller_y(k: int, far: bool) -> float:
    """Height of roller k's centre: its top at the band's lower surface (even k) or CLEARANCE below it (odd k);
    FAR below it for ``far``."""
    gap = FAR if far else (0.0 if k % 2 == 0 else CLEARANCE)
    return -THICKNESS / 2 - gap - RADIUS


def band_model(config: str, sensors: bool = True) -> fm.Model:
    """The band and, as ``config`` says, its rollers and contacts (see the module's docstring), with a contact
    sensor on each contact if ``sensors``."""
    model = fm.Model(gravity=(0.0, -9.81))
    model.add_beam(
        "band", [(0.0, 0.0), (LENGTH, 0.0)], ELEMENTS, BAND, STEEL, prestrain=PRESTRAIN, damping_beta=DAMPING_BETA
    )
    model.add_pin_to_ground("left", fm.BeamPoint("band", 0.0))
    model.add_pin_to_ground("right", fm.BeamPoint("band", LENGTH))
    on_bodies = config.startswith("bodies")
    contacts = config not in ("bare", "bare-full", "bodies-bare")
    far = config.endswith("far")
    for k in range(ROLLERS):
        x, y = (k + 0.5) * LENGTH / ROLLERS, roller_y(k, far)
        if on_bodies:
            body = f"roller{k}"
            omega = 2 * math.pi * SHAKE_HZ
            inertia = 0.5 * ROLLER_MASS * RADIUS**2
            model.add_rigid_body(body, ROLLER_MASS, inertia, (x, y), velocity=(0.0, SHAKE * omega, 0.0))
            shake = fm.Expression(f"{y} + {SHAKE}*sin({omega}*t)")
            model.add_prescribed_motion(f"guide{k}", body, x=fm.Constant(x), y=shake, theta=fm.Constant(0.0))
            centre: fm.BodyPoint | fm.Ground = fm.BodyPoint(body)
        else:
            centre = fm.Ground((x, y))
        if contacts:
            model.add_contact(f"contact{k}", "band", fm.Circle(centre, RADIUS), stiffness=STIFFNESS)
            if sensors:
                model.add_contact_sensor(f"touch{k}", f"contact{k}")
    return model


def options(config: str) -> fm.SolverOptions:
    """The solver options of ``config``: full Newton with the sparse LU for bare-full, the defaults otherwise."""
    full = config == "bare-full"
    return fm.SolverOptions(
        dt=DT,
        rho_inf=RHO_INF,
        output_interval=OUTPUT_INTERVAL,
        record_state=False,
        linear_solver="sparse" if full else "auto",
        newton=fm.NewtonSettings(modified=not full),
    )


@dataclass
class Runs:
    """The counters of a configuration (the same in every repeat) and its wall times [s]."""

    steps: int = 0
    rejected: int = 0
    newton: int = 0
    matrices: int = 0
    contact_updates: int = 0
    walls: list[float] = field(default_factory=list)
    normal: list[float] = field(default_factory=list)
    gap: list[float] = field(default_factory=list)

    @property
    def wall(self) -> float:
        return median(self.walls)

    @property
    def per_step(self) -> float:
        """Median wall time per step [s]."""
        return self.wall / self.steps

    @property
    def per_iteration(self) -> float:
        """Median wall time per Newton iteration [s]."""
        return self.wall / self.newton


def run(config: str, t_end: float, sensors: bool, runs: Runs) -> float:
    """One run of ``config``: records its counters (checked to repeat) and returns its wall time [s]."""
    result = band_model(config, sensors).simulate(t_end, options(config))
    s = result.stats
    counts = (s["steps"], s["rejected_steps"], s["newton_iterations"], s["jacobian_evaluations"], s["contact_updates"])
    if runs.walls and counts != (runs.steps, runs.rejected, runs.newton, runs.matrices, runs.contact_updates):
        raise RuntimeError(f"{config}: the counters changed between repeats: {counts}")
    runs.steps, runs.rejected, runs.newton, runs.matrices, runs.contact_updates = counts
    if config in WITHOUT and sensors:
        runs.normal = [float(result.sensors[f"touch{k}_normal_force"][-1]) for k in range(ROLLERS)]
        runs.gap = [float(result.sensors[f"touch{k}_gap"][-1]) for k in range(ROLLERS)]
    runs.walls.append(s["wall_time"])
    return s["wall_time"]


def measure(configs: list[str], t_end: float, repeats: int, sensors: bool) -> dict[str, Runs]:
    """Every configuration ``repeats`` times, in passes over all of them (every other pass reversed)."""
    out = {c: Runs() for c in configs}
    for k in range(repeats):
        order = configs if k % 2 == 0 else configs[::-1]
        for i, config in enumerate(order, 1):
            wall = run(config, t_end, sensors, out[config])
            print(f"pass {k + 1}/{repeats} {i}/{len(order)} {config}: {wall:.3f} s", file=sys.stderr, flush=True)
    return out


def spread(values: list[float]) -> str:
    """Median and range of ratios as per cent changes."""
    low, mid, high = (100 * (v - 1) for v in (min(values), median(values), max(values)))
    return f"{mid:+.1f} % ({low:+.1f}…{high:+.1f})"


def report(runs: dict[str, Runs], t_end: float, repeats: int) -> None:
    print(
        f"band: {ELEMENTS} elements, {ROLLERS} rollers; dt={DT:g} s, t_end={t_end:g} s, rho_inf={RHO_INF}, "
        f"modified Newton (bare-full: full); medians of {repeats} interleaved repeats\n"
    )
    print(
        "| configuration | steps | rejected | Newton it./step | matrices/step | contact updates/step | wall [s] "
        "| µs/step | µs/Newton it. | per step vs without | per Newton it. vs without |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for config, r in runs.items():
        versus = ["", ""]
        base = runs.get(WITHOUT.get(config, ""))
        if base is not None:
            pairs = list(zip(r.walls, base.walls, strict=True))
            versus = [
                spread([(w / r.steps) / (b / base.steps) for w, b in pairs]),
                spread([(w / r.newton) / (b / base.newton) for w, b in pairs]),
            ]
        print(
            f"| {config} | {r.steps} | {r.rejected} | {r.newton / r.steps:.3f} | {r.matrices / r.steps:.3f} | "
            f"{r.contact_updates / r.steps:.3f} | "
            f"{r.wall:.3f} | {r.per_step * 1e6:.0f} | {r.per_iteration * 1e6:.0f} | {versus[0]} | {versus[1]} |"
        )
    matrices = {c: r.matrices / r.steps for c, r in runs.items()}
    with_contact = [c for c in runs if c in WITHOUT]
    without = [c for c in runs if c not in WITHOUT and c != "bare-full"]
    if with_contact and without and min(matrices[c] for c in with_contact) > 0.5 > max(matrices[c] for c in without):
        print(
            f"\nnote: with contacts the iteration matrix is formed at nearly every step "
            f"({min(matrices[c] for c in with_contact):.3f}… matrices/step, without "
            f"{max(matrices[c] for c in without):.3f}){', even where nothing touches (far)' if 'far' in runs else ''}"
        )
    for config in ("ground", "bodies"):
        if config in runs and runs[config].normal:
            r = runs[config]
            touching = [k for k, n in enumerate(r.normal) if n > 0]
            forces = ", ".join(f"{n:.3f}" for n in r.normal)
            gaps = ", ".join(f"{g * 1e3:.3f}" for g in r.gap)
            print(f"\n{config} at t_end: rollers touching {touching}; normal forces [N] {forces}; gaps [mm] {gaps}")
    if "bare" in runs and "bare-full" in runs:
        decomposition(runs)
    print()
    for config in ("ground", "bodies"):
        if config in runs and WITHOUT[config] in runs:
            r, base = runs[config], runs[WITHOUT[config]]
            ratio = median((w / r.steps) / (b / base.steps) for w, b in zip(r.walls, base.walls, strict=True))
            verdict = "met" if ratio - 1 <= TARGET else "NOT met"
            print(f"target ≤ +{100 * TARGET:.0f} % per step, {config}: {100 * (ratio - 1):+.1f} % — {verdict}")


def decomposition(runs: dict[str, Runs]) -> None:
    """b (an iteration with a kept matrix) and c (a matrix) from bare and bare-full, and for each configuration with
    contacts the part of its step that the same iterations and matrices do not explain."""
    bare, full = runs["bare"], runs["bare-full"]
    n1, m1, w1 = bare.newton / bare.steps, bare.matrices / bare.steps, bare.per_step
    n2, m2, w2 = full.newton / full.steps, full.matrices / full.steps, full.per_step
    det = n1 * m2 - n2 * m1
    b = (w1 * m2 - w2 * m1) / det
    c = (n1 * w2 - n2 * w1) / det
    print(
        f"\ndecomposition (from bare and bare-full): an iteration with a kept matrix b = {b * 1e6:.0f} µs, "
        f"a matrix (evaluation + sparse LU) c = {c * 1e6:.0f} µs"
    )
    print(
        "| configuration | µs/step measured | b·it + c·matrices | contacts' own [µs/step] | own per Newton it. [µs] |"
    )
    print("|---|---|---|---|---|")
    for config, r in runs.items():
        if config not in WITHOUT:
            continue
        explained = b * r.newton / r.steps + c * r.matrices / r.steps
        own = r.per_step - explained
        print(
            f"| {config} | {r.per_step * 1e6:.0f} | {explained * 1e6:.0f} | {own * 1e6:.0f} | "
            f"{own * r.steps / r.newton * 1e6:.0f} |"
        )


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--t-end", type=float, default=0.2, help="simulated time of every run [s]")
    p.add_argument("--configs", nargs="+", choices=CONFIGS, default=list(DEFAULT_CONFIGS))
    p.add_argument("--no-sensors", action="store_true", help="without the contact sensors (recorded every 1e-3 s)")
    p.add_argument("--quick", action="store_true", help="t_end = 0.02 s, 2 repeats")
    args = p.parse_args()
    t_end, repeats = (0.02, 2) if args.quick else (args.t_end, args.repeats)
    runs = measure(list(args.configs), t_end, repeats, not args.no_sensors)
    report(runs, t_end, repeats)


if __name__ == "__main__":
    main()
