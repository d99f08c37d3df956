"""Benchmark: flexmbd's spatial ANCF cable against Exudyn's ``ObjectANCFCable`` at equal settings.

The case of ``benches/exudyn_spatial_pendulum.py`` (SI units throughout): a steel wire (E = 2.1e11 Pa,
rho = 7850 kg/m³, 2 mm diameter: A = pi·1e-6 m², I = pi·1e-12/4 m⁴) of 1 m, straight along +x from the origin,
meshed with n cable elements (5 axial, 3 bending Gauss points in both codes), pinned at x = 0 (its position held)
and released at rest under gravity (0, -9.81, 0) with a constant force (0, 0, 0.02) N at its free end. Both codes
integrate with generalized-α (rho_inf = 0.9, index 3), fixed steps, modified Newton (the increment test of
relative tolerance ``--newton-tol``, as in ``benches/exudyn_seed.py``) and one thread; only the time integration is
timed (flexmbd's ``Model.simulate`` after ``Model.assemble``, Exudyn's ``SolveDynamic`` after ``Assemble``).

For each size the codes alternate ``--pairs`` times (flexmbd first in even pairs, Exudyn first in odd ones). The
script prints each configuration's median wall time — flexmbd with its default linear solver ("auto": banded) and
"sparse", Exudyn with EigenSparse and, up to 32 elements, EXUdense — the median over the pairs of Exudyn's fastest
configuration's time / flexmbd's "auto" time, and the largest difference of the tip positions at the end.

Usage: python benches/spatial_case.py [--sizes 8 512] [--pairs 5] [--newton-tol 1e-8]
       (needs the ``bench`` extra: pip install -e ".[bench]")
"""

from __future__ import annotations

import argparse
import time
import warnings
from statistics import median
from typing import NamedTuple

import exudyn as exu
import flexmbd as fm
import numpy as np
from exudyn_spatial_pendulum import DENSITY, LENGTH, RHO_INF, TIP_FORCE, E, add_wire, simulation_settings

DIAMETER = 0.002
GRAVITY = (0.0, -9.81, 0.0)
COARSE_UP_TO = 32  # default runs: 0.5 s at dt = 1e-3 s up to this many elements, else 0.05 s at 1e-4 s
DENSE_UP_TO = 32  # Exudyn's EXUdense is tried up to this many elements


class Run(NamedTuple):
    """One run: wall time of the time integration [s], tip position at the end [m], steps taken, Newton
    iterations and iteration matrices computed."""

    wall: float
    tip: np.ndarray
    steps: int
    newton: int
    jacobians: int


def run_flexmbd(n: int, t_end: float, dt: float, tol: float, linear_solver: str) -> Run:
    """One run: the wall time of ``Model.simulate``."""
    model = fm.Model(GRAVITY, dimension=3)
    steel = fm.Material(youngs_modulus=E, density=DENSITY, name="steel")
    section = fm.circular_section(DIAMETER)
    model.add_beam("wire", [(0.0, 0.0, 0.0), (LENGTH, 0.0, 0.0)], n, section, steel, axial_points=5)
    model.add_pin_to_ground("pivot", fm.BeamPoint("wire", 0.0))
    model.add_force("push", fm.BeamPoint("wire", LENGTH), (0.0, 0.0, TIP_FORCE))
    model.add_sensor("tip", "position", fm.BeamPoint("wire", LENGTH))
    model.assemble()
    options = fm.SolverOptions(
        dt=dt,
        rho_inf=RHO_INF,
        newton=fm.NewtonSettings(modified=True, relative_tolerance=tol),
        linear_solver=linear_solver,
        record_state=False,
        output_interval=t_end / 10,
    )
    start = time.perf_counter()
    result = model.simulate(t_end, options)
    wall = time.perf_counter() - start
    tip = np.array([result.sensors[f"tip_{c}"][-1] for c in "xyz"])
    return Run(
        wall, tip, result.stats["steps"], result.stats["newton_iterations"], result.stats["jacobian_evaluations"]
    )


def run_exudyn(n: int, t_end: float, dt: float, tol: float, linear_solver: str) -> Run:
    """One run: the wall time of ``SolveDynamic``."""
    mbs = exu.SystemContainer().AddSystem()
    nodes = add_wire(mbs, n)
    mbs.Assemble()
    settings = simulation_settings(t_end, dt, tol, modified=True)
    settings.linearSolver.solverType = getattr(exu.LinearSolverType, linear_solver)
    settings.parallel.numberOfThreads = 1
    start = time.perf_counter()
    success = mbs.SolveDynamic(settings, storeSolver=True)
    wall = time.perf_counter() - start
    if not success:
        raise RuntimeError(f"Exudyn's SolveDynamic failed (n={n}, dt={dt:g}, {linear_solver})")
    tip = np.array(mbs.GetNodeOutput(nodes[-1], exu.OutputVariableType.Position))
    it = mbs.sys["dynamicSolver"].it
    return Run(wall, tip, it.currentStepIndex - 1, it.newtonStepsCount, it.newtonJacobiCount)


def compare(n: int, t_end: float, dt: float, tol: float, pairs: int) -> tuple[list[str], str]:
    """Alternates the codes ``pairs`` times at ``n`` elements; returns the size's rows of the table and its
    summary line."""
    ours = {f"flexmbd/{s}": (run_flexmbd, s) for s in ("auto", "sparse")}
    theirs = {f"exudyn/{s}": (run_exudyn, s) for s in ("EigenSparse", "EXUdense")[: 2 if n <= DENSE_UP_TO else 1]}
    runs: dict[str, list[Run]] = {name: [] for name in ours | theirs}
    for k in range(pairs):
        for group in (ours, theirs) if k % 2 == 0 else (theirs, ours):
            for name, (run, solver) in group.items():
                runs[name].append(run(n, t_end, dt, tol, solver))
    walls = {name: [r.wall for r in rs] for name, rs in runs.items()}
    best = min(theirs, key=lambda name: median(walls[name]))
    ratios = [a / b for a, b in zip(walls[best], walls["flexmbd/auto"], strict=True)]
    diff = max(np.max(np.abs(runs[a][-1].tip - runs[b][-1].tip)) for a in ours for b in theirs)
    rows = []
    for name, rs in runs.items():
        r, w = rs[-1], median(walls[name])
        mark = " (fastest Exudyn)" if name == best else ""
        rows.append(
            f"| {n} | {t_end:g} | {dt:g} | {name}{mark} | {r.steps} | {r.newton / r.steps:.2f} | {r.jacobians} | "
            f"{w:.3f} | {w / r.steps * 1e6:.1f} |"
        )
    tip = ", ".join(f"{x:.6f}" for x in runs["flexmbd/auto"][-1].tip)
    summary = (
        f"n={n}: {best} / flexmbd/auto = {median(ratios):.2f} (median of {pairs} pairs, range "
        f"{min(ratios):.2f}…{max(ratios):.2f}); tip at t={t_end:g} s ({tip}) m, largest difference between the "
        f"codes {diff:.1e} m"
    )
    return rows, summary


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--sizes", type=int, nargs="+", default=[8, 512], help="numbers of elements")
    p.add_argument("--pairs", type=int, default=5, help="alternated runs of each code per size")
    p.add_argument("--t-end", type=float, help="simulated time [s] (default: 0.5 up to 32 elements, else 0.05)")
    p.add_argument("--dt", type=float, help="fixed step [s] (default: 1e-3 up to 32 elements, else 1e-4)")
    p.add_argument("--newton-tol", type=float, default=1e-8, help="relative Newton tolerance (both codes)")
    args = p.parse_args()
    warnings.simplefilter("ignore", DeprecationWarning)
    rows, summaries = [], []
    for n in args.sizes:
        t_end, dt = (0.5, 1e-3) if n <= COARSE_UP_TO else (0.05, 1e-4)
        r, line = compare(n, args.t_end or t_end, args.dt or dt, args.newton_tol, args.pairs)
        rows += r
        summaries.append(line)
    print(f"spatial wire, 1 m, rho_inf={RHO_INF}, modified Newton, newton_tol={args.newton_tol:g}, 1 thread")
    print("| n | t_end [s] | dt [s] | code/linear solver | steps | it./step | matrices | median wall [s] | µs/step |")
    print("|---|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    print("\n".join(summaries))


if __name__ == "__main__":
    main()
