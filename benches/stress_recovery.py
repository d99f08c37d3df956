"""Study: stress from equilibrium against the curvature stress (paper Eq. 16–18) on the seed model, for meshes of
2 … 128 elements (dt = 1e-4 s, outputs every 1e-3 s), against 256 elements over the first swing and 128 elements
over 3 s. Prints the tables of docs/stress.md and docs/fatigue.md:

- first swing (0–0.6 s): max-norm error of the top-fibre stress history at s = 0, 0.05, 0.1, 0.2 m relative to
  the converged peak, for both methods, and the fitted convergence order;
- 3 s: the error of the largest top-fibre stress at those points, and the phase of the coarse meshes' motion (times
  of the tip's lowest points against the fine mesh's);
- fatigue (the seed example's Eurocode 3 detail category 160 MPa): hot-spot damage per repeat of the 3 s history,
  by both methods.

Usage: python benches/stress_recovery.py
"""

from __future__ import annotations

import flexmbd as fm
import numpy as np
from flexmbd.examples import seed_model
from flexmbd.post.fatigue import assess_beam, parse_sn_curve
from scipy.signal import find_peaks

POINTS = np.array([0.0, 0.05, 0.1, 0.2])  # m
MESHES = (2, 4, 8, 16, 32, 64, 128)
METHODS = ("equilibrium", "curvature")


def run(elements: int, t_end: float) -> fm.SimulationResult:
    return seed_model(elements).simulate(t_end, fm.SolverOptions(dt=1e-4, output_interval=1e-3))


def top(result: fm.SimulationResult, method: str) -> np.ndarray:
    return result.section("FB", POINTS, ("top",), method=method).stress[:, :, 0]  # type: ignore[arg-type]


def row(label: object, values: np.ndarray, digits: int = 2) -> str:
    return f"| {label} | " + " | ".join(f"{v:+.{digits}f}" for v in values) + " |"


def first_swing() -> None:
    reference = top(run(256, 0.6), "equilibrium")
    peak = np.abs(reference).max(axis=0)
    errors = {m: [] for m in METHODS}
    print("First swing, max-norm error of the top-fibre stress history / converged peak [%], s = 0, 0.05, 0.1, 0.2 m")
    print("| elements | equilibrium | | | | curvature | | | |")
    for n in MESHES:
        result = run(n, 0.6)
        for m in METHODS:
            errors[m].append(np.abs(top(result, m) - reference).max(axis=0) / peak)
        print(row(n, 100 * np.concatenate([errors["equilibrium"][-1], errors["curvature"][-1]])))
    h = np.log(np.array(MESHES, dtype=float))
    for m in METHODS:
        e = np.array(errors[m])
        fit = slice(2, 5)  # 8 … 32 elements
        print(f"order {m} (8 … 32 elements):", np.round(-np.polyfit(h[fit], np.log(e[fit]), 1)[0], 2))


def tip_minima(result: fm.SimulationResult) -> np.ndarray:
    y = result.sensors["tip_y"]
    k, _ = find_peaks(-y, prominence=1e-3)
    return result.t[k]


def three_seconds() -> None:
    results = {n: run(n, 3.0) for n in MESHES}
    reference = np.abs(top(results[128], "equilibrium")).max(axis=0)
    print("\n3 s, error of the largest top-fibre stress [%], s = 0, 0.05, 0.1, 0.2 m")
    print("| elements | equilibrium | | | | curvature | | | |")
    for n, result in results.items():
        e = [np.abs(top(result, m)).max(axis=0) / reference - 1 for m in METHODS]
        print(row(n, 100 * np.concatenate(e)))
    print("\nphase: times of the tip's lowest points [s] and their shift against 128 elements [ms]")
    fine = tip_minima(results[128])
    print("128:", np.round(fine, 3))
    for n in (8, 16, 32):
        coarse = tip_minima(results[n])
        k = min(len(coarse), len(fine))
        print(f"{n}: shift", np.round(1e3 * (coarse[:k] - fine[:k]), 1))
    print("\nfatigue, eurocode3:160e6, hot-spot damage per repeat (the clamp, top fibre) and its error against 128")
    curve = parse_sn_curve("eurocode3:160e6")
    converged = assess_beam(results[128], "FB", curve).worst.damage
    for n in (8, 16, 32, 64, 128):
        cells = []
        for m in METHODS:
            a = assess_beam(results[n], "FB", curve, method=m)
            cells.append(f"{a.worst.damage:.4e} ({100 * (a.worst.damage / converged - 1):+.1f} %)")
        print(f"| {n} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    first_swing()
    three_seconds()
