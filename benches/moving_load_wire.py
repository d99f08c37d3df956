"""Benchmark: a pantograph force crossing a 2000-element tensioned contact wire at 80 m/s.

The model: a copper contact wire 100 m long, 100 mm² (E = 120 GPa, ρ = 8900 kg/m³, a round section of d = 11.3 mm:
EI = 95 N·m²), tensioned to T = 20 kN by the pre-strain ε_p = T/(EA) = 1.67e-3, so that the wave speed is
c = √(T/(ρA)) = 149.9 m/s; pinned at both ends, no gravity (the sag qL²/(8T) = 0.55 m of the span under its weight
would make it a catenary, which the check below leaves out), 2000 elements of 5 cm. A downward force F = 100 N enters
at the left pin at t = 0 and moves along the wire at v = 80 m/s (v/c = 0.53); the run ends at t_end = 1 s, the force
at 80 m. Generalized-α with fixed steps dt = 1e-4 s (the force moves 8 mm = 1/6 of an element per step, a wave
15 mm = 0.3 of an element), rho_inf = 0.9, modified Newton; position sensors every 2 m and the axial force at
mid-span, output every 1e-3 s, no state kept.

Choice of dt: against the modal series (below) at F = 10 N, where the wire is linear, the largest error of the 49
sensors' histories relative to the peak deflection falls from 1.1e-3 (dt = 4e-4 s) to 4.1e-4 (2e-4), 1.2e-4 (1e-4)
and 4.5e-5 (5e-5), the error under the force stays below 2e-4 at every dt: 1e-4 s resolves the wave fronts to about
1e-4 of the peak.

Checks (w positive along the force):
- the modal series of the pinned, tensioned Euler–Bernoulli beam (the linear continuum solution, exact for
  t ≤ L/v, 4000 modes): w(x, t) = (2F/(ρAL)) Σ_j sin(jπx/L)·(sin Ω_j t − (Ω_j/ω_j) sin ω_j t)/(ω_j² − Ω_j²),
  Ω_j = jπv/L, ω_j² = (jπ/L)²(T + EI(jπ/L)²)/(ρA): at each sensor as the force passes it, and over every sensor's
  whole history;
- the string's solution (EI = 0): before the wave reflected at the far end meets the force, at x = 2Lv/(c + v) =
  69.6 m, a wire at rest entered by the force at its pinned end is straight behind the force, w = Bx, and straight
  ahead of it down to the front x = ct, so the deflection under the force is w = F·x/(T(1 + v/c)) (continuity at the
  force, (T − ρAv²)·[w′] = −F across it); the wire's bending rounds the kink under the force over the length
  ℓ = √(EI/T′), T′ = T(1 − v²/c²) the tension the moving kink feels, which lowers the deflection there by F·ℓ/(2T′)
  = 0.29 mm (the series has it; the table shows the string's value less this). Near the meeting point the front of
  the reflected wave, dispersed by the bending (short waves run faster than c), arrives a little early, so the
  string is compared up to 0.9 of it;
- the quasi-static deflection F·x(L − x)/(TL) (the force at x on a string held at both ends; F/(2T)·… would be the
  slope on either side of a force at mid-span), the limit v → 0, to show the dynamic effect.
The series and the string are linear: the force's deflection stretches the wire and raises its tension (the axial
force at mid-span is printed: +0.7 % by the end at F = 100 N), which lowers the deflection, by up to 1 % at
F = 100 N once the reflected wave has met the force; at F = 10 N (--force 10) the wire matches the series within
1e-4 under the force and 1.3e-4 of the peak over the sensors' histories, the whole run.

Timing: the core's wall time (``stats["wall_time"]``); with --repeats R the run is repeated and the median printed.

Usage: python benches/moving_load_wire.py [--dt 1e-4] [--t-end 1.0] [--force 100] [--repeats 1]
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
LENGTH, ELEMENTS, TENSION, SPEED = 100.0, 2000, 20e3, 80.0  # m, -, N, m/s
EA = COPPER.youngs_modulus * WIRE.area
EI = COPPER.youngs_modulus * WIRE.second_moment
RHO_A = COPPER.density * WIRE.area
WAVE_SPEED = math.sqrt(TENSION / RHO_A)
SENSOR_SPACING, OUTPUT_INTERVAL, RHO_INF, MODES = 2.0, 1e-3, 0.9, 4000
SENSORS = SENSOR_SPACING * np.arange(1, round(LENGTH / SENSOR_SPACING))


def wire_model(force: float) -> fm.Model:
    """The wire with the moving force and its sensors (see the module's docstring)."""
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_beam("wire", [(0.0, 0.0), (LENGTH, 0.0)], ELEMENTS, WIRE, COPPER, prestrain=TENSION / EA)
    model.add_pin_to_ground("left", fm.BeamPoint("wire", 0.0))
    model.add_pin_to_ground("right", fm.BeamPoint("wire", LENGTH))
    model.add_moving_force("pantograph", "wire", fm.Linear(SPEED), (0.0, -force))
    for k, x in enumerate(SENSORS):
        model.add_sensor(f"p{k}", "position", fm.BeamPoint("wire", float(x)))
    model.add_strain_sensor("mid", "wire", LENGTH / 2)
    return model


def modal_series(x: np.ndarray, t: np.ndarray, force: float) -> np.ndarray:
    """w(x_i, t_i) [m] along the force of the pinned tensioned beam (``x``, ``t`` of the same shape, t ≤ L/v)."""
    j = np.arange(1, MODES + 1)
    k = j * math.pi / LENGTH
    omega = k * np.sqrt((TENSION + EI * k**2) / RHO_A)
    big = k * SPEED
    out = np.zeros(np.shape(t))
    for chunk in np.array_split(np.arange(MODES), 8):
        kc, oc, bc = k[chunk], omega[chunk], big[chunk]
        time = (np.sin(np.multiply.outer(t, bc)) - bc / oc * np.sin(np.multiply.outer(t, oc))) / (oc**2 - bc**2)
        out += (np.sin(np.multiply.outer(x, kc)) * time).sum(axis=-1)
    return 2 * force / (RHO_A * LENGTH) * out


def check(result: fm.SimulationResult, force: float, t_end: float) -> None:
    """The deflection under the force at each sensor it passed, against the series, the string and the
    quasi-static deflection; the sensors' histories against the series."""
    t = np.asarray(result.t)
    w = np.stack([-np.asarray(result.sensors[f"p{k}_y"]) for k in range(len(SENSORS))])
    exact = modal_series(np.broadcast_to(SENSORS[:, None], w.shape), np.broadcast_to(t, w.shape), force)
    history = np.abs(w - exact).max() / np.abs(exact).max()
    meeting = 2 * LENGTH * SPEED / (WAVE_SPEED + SPEED)
    passed = SENSORS[SENSORS <= SPEED * t_end + 1e-9]
    index = np.rint(passed / SPEED / OUTPUT_INTERVAL).astype(int)
    under = w[np.arange(len(passed)), index]
    series = modal_series(passed, passed / SPEED, force)
    moving_tension = TENSION * (1 - (SPEED / WAVE_SPEED) ** 2)
    rounding = force * math.sqrt(EI / moving_tension) / (2 * moving_tension)
    string = force * passed / (TENSION * (1 + SPEED / WAVE_SPEED))
    static = force * passed * (LENGTH - passed) / (TENSION * LENGTH)
    print(f"\nunder the force (w along it [mm]; the string's solution holds up to x = 2Lv/(c + v) = {meeting:.1f} m):")
    print(
        "| x [m] | flexmbd | modal series | flexmbd/series − 1 | string F·x/(T(1 + v/c)) | the same − F·ℓ/(2T′) | "
        "quasi-static F·x(L−x)/(TL) |"
    )
    print("|---|---|---|---|---|---|---|")
    for i in range(4, len(passed), 5):
        s, r = (f"{1e3 * string[i]:.2f}", f"{1e3 * (string[i] - rounding):.2f}") if passed[i] <= meeting else ("—",) * 2
        print(
            f"| {passed[i]:g} | {1e3 * under[i]:.2f} | {1e3 * series[i]:.2f} | {under[i] / series[i] - 1:+.2e} | "
            f"{s} | {r} | {1e3 * static[i]:.2f} |"
        )
    before = passed <= meeting
    # the front of the reflected wave, dispersed by the bending (short waves run faster than c), reaches the force a
    # little before the string's meeting point: the string is compared up to 0.9 of it
    clear = passed <= 0.9 * meeting
    error = np.abs(under / series - 1)
    print(
        f"\nunder the force, all {len(passed)} sensors passed: max |flexmbd/series − 1| = {error.max():.2e} "
        f"(before x = {meeting:.1f} m: {error[before].max():.2e}); "
        f"max |series − (string − F·ℓ/(2T′))| up to x = {0.9 * meeting:.1f} m = "
        f"{1e6 * np.abs(series - string + rounding)[clear].max():.1f} µm; "
        f"dynamic/quasi-static at x = {passed[-1]:g} m: {under[-1] / static[-1]:.3f}"
    )
    axial = np.asarray(result.sensors["mid_axial_force"])
    print(
        f"sensors' histories against the series: max |w − w_series| / max |w_series| = {history:.2e} "
        f"(peak {1e3 * np.abs(exact).max():.1f} mm); axial force at mid-span: {axial[0] / 1e3:.3f} kN at t = 0 "
        f"(c = √(N/ρA) = {math.sqrt(axial[0] / RHO_A):.1f} m/s), up to {axial.max() / 1e3:.3f} kN "
        f"(+{100 * (axial.max() / axial[0] - 1):.2f} %, the stretch)"
    )


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--dt", type=float, default=1e-4)
    p.add_argument("--t-end", type=float, default=1.0, help="≤ L/v = 1.25 s (the series holds while the force is on)")
    p.add_argument("--force", type=float, default=100.0, help="N")
    p.add_argument("--repeats", type=int, default=1)
    args = p.parse_args()
    if args.t_end > LENGTH / SPEED:
        p.error(f"--t-end must be at most L/v = {LENGTH / SPEED:g} s")
    options = fm.SolverOptions(dt=args.dt, rho_inf=RHO_INF, output_interval=OUTPUT_INTERVAL, record_state=False)
    print(
        f"wire: {LENGTH:g} m, {ELEMENTS} elements, T = {TENSION / 1e3:g} kN, c = {WAVE_SPEED:.1f} m/s; force "
        f"{args.force:g} N at v = {SPEED:g} m/s (v/c = {SPEED / WAVE_SPEED:.3f}); dt = {args.dt:g} s, "
        f"t_end = {args.t_end:g} s (force at {SPEED * args.t_end:g} m), rho_inf = {RHO_INF}\n"
    )
    walls, result = [], None
    for _ in range(args.repeats):
        result = wire_model(args.force).simulate(args.t_end, options)
        walls.append(result.stats["wall_time"])
    assert result is not None
    s = result.stats
    wall = median(walls)
    print("| steps | rejected | Newton it./step | matrices | wall [s] | µs/step | µs/step/element |")
    print("|---|---|---|---|---|---|---|")
    print(
        f"| {s['steps']} | {s['rejected_steps']} | {s['newton_iterations'] / s['steps']:.3f} | "
        f"{s['jacobian_evaluations']} | {wall:.2f} | {wall / s['steps'] * 1e6:.0f} | "
        f"{wall / s['steps'] / ELEMENTS * 1e6:.3f} |"
    )
    if args.repeats > 1:
        print(f"(median of {args.repeats} runs: {', '.join(f'{w:.2f}' for w in walls)} s)")
    print(f"target: no rejected step — {'met' if s['rejected_steps'] == 0 else 'NOT met'}")
    check(result, args.force, args.t_end)


if __name__ == "__main__":
    main()
