"""Spin-up of a flexible beam on a driven hub: the classic manoeuvre of Kane, Ryan & Banerjee (1987) with the beam of
Simo & Vu-Quoc (1986).

Model (SI units: m, kg, s, N, Pa, rad). A beam of length L = 10 m, mass per length ρA = 1.2 kg/m, bending
stiffness EI = 1.4e4 N·m² and axial stiffness EA = 2.8e7 N (Simo & Vu-Quoc, J. Appl. Mech. 53 (1986) 855–863) is
clamped to a hub turning about the ground axle through the beam's root, in the horizontal plane (no gravity). The hub's
angle follows the spin-up profile of Kane, Ryan & Banerjee (J. Guidance 10 (1987) 139–151),

    θ(t) = (ω_s/T)(t²/2 + (T/2π)²(cos(2πt/T) − 1))   for t < T,
    θ(t) = ω_s t − ω_s T/2                             for t ≥ T,

with ω_s = 4 rad/s and T = 15 s: the angular acceleration α = θ̈ = (ω_s/T)(1 − cos(2πt/T)) rises from 0 to 2ω_s/T
and back to 0, so the speed reaches ω_s smoothly. The profile is an ``fm.Expression``, differentiated exactly by the
core, prescribing the hub's angle (``add_prescribed_motion``).

Expectations, each exact for its limit:

1. At constant spin ω_s the beam is straight along the hub's radius and carries the centrifugal axial force of a
   rotating bar, from the balance of the part beyond s, N(s) = ∫ₛᴸ ρA ω² x dx = ρAω²(L² − s²)/2 (960 N at the root).
   Tolerance 1e-3 of N(0): the bar's stretch ε = N/EA ≤ 3.4e-5 moves its mass outwards by that fraction, and the
   bending vibration left by the spin-up (5 mm at the tip, without damping) changes the radius of its mass by
   (5 mm/L)² ≈ 3e-7 and the axial force by its Coriolis load, which averages out over the window.
2. A beam 1000 times stiffer in bending (first natural frequency 19 Hz against the manoeuvre's 1/T = 0.07 Hz)
   follows the hub quasi-statically: it is a cantilever under the inertial load ρAα(t)x transverse to it, which
   gives the tip the lag v(L) = −11ρAαL⁵/(120EI) in the hub's frame (the cantilever under a linearly increasing
   load q₀x/L: v = 11q₀L⁴/(120EI)). Tolerance 2 % of its peak: the centrifugal stiffening ρAω²L⁴/(EI) is below
   1.4e-2 while α is large (it is 3.4e-3 at the peak of α, where ω = ω_s/2), the dynamic response to the smooth
   load is of order (1/(T f₁))² ≈ 1e-5.

The flexible beam's tip lags by about 0.40 m at the end of the spin-up and then vibrates about the hub's radius.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path

import flexmbd as fm
import numpy as np

LENGTH = 10.0  # m
LINE_MASS = 1.2  # kg/m, ρA
BENDING_STIFFNESS = 1.4e4  # N·m², EI
AXIAL_STIFFNESS = 2.8e7  # N, EA
SPIN_SPEED = 4.0  # rad/s, ω_s
SPIN_UP_TIME = 15.0  # s, T
YOUNGS_MODULUS = 70e9  # Pa: the section follows from EA and EI
DEPTH = math.sqrt(12 * BENDING_STIFFNESS / AXIAL_STIFFNESS)  # m, of the rectangle with these A and I


def spin_up_angle(spin_speed: float = SPIN_SPEED, duration: float = SPIN_UP_TIME) -> fm.Expression:
    """The hub's angle θ(t) [rad] of the Kane–Ryan–Banerjee spin-up to ``spin_speed`` [rad/s] in ``duration`` [s]."""
    w, big_t = spin_speed, duration
    k = (big_t / (2 * math.pi)) ** 2
    return fm.Expression(
        f"if(t < {big_t!r}, {w / big_t!r}*(t^2/2 + {k!r}*(cos({2 * math.pi / big_t!r}*t) - 1)), "
        f"{w!r}*t - {w * big_t / 2!r})"
    )


def angular_acceleration(t: np.ndarray, spin_speed: float = SPIN_SPEED, duration: float = SPIN_UP_TIME) -> np.ndarray:
    """α(t) = θ̈ [rad/s²] of the spin-up profile."""
    return np.where(t < duration, spin_speed / duration * (1 - np.cos(2 * np.pi * t / duration)), 0.0)


def build(bending_stiffness: float = BENDING_STIFFNESS, elements: int = 10) -> fm.Model:
    """The hub (a rigid body pinned to the ground, its angle prescribed) and the beam clamped to it (a weld at the
    axle). Sensors: ``tip`` (the tip in the hub's frame: x along the radius, y the lag, negative behind the hub)."""
    area = AXIAL_STIFFNESS / YOUNGS_MODULUS
    second_moment = bending_stiffness / YOUNGS_MODULUS
    depth = DEPTH * math.sqrt(bending_stiffness / BENDING_STIFFNESS)
    material = fm.Material(youngs_modulus=YOUNGS_MODULUS, density=LINE_MASS / area)
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_rigid_body("hub", mass=1.0, inertia=1.0, position=(0.0, 0.0))
    model.add_pin_to_ground("axle", fm.BodyPoint("hub"))
    model.add_prescribed_motion("spin", "hub", theta=spin_up_angle())
    section = fm.Section(area, second_moment, depth / 2, -depth / 2)
    model.add_beam("arm", [(0.0, 0.0), (LENGTH, 0.0)], elements, section, material)
    model.add_weld("root", fm.BodyPoint("hub"), fm.BeamPoint("arm", 0.0))
    model.add_sensor("tip", "position", fm.BeamPoint("arm", LENGTH), relative_to=fm.BodyPoint("hub"))
    return model


@dataclass(frozen=True)
class SpinUp:
    """What ``check`` measured: the flexible beam's tip history in the hub's frame [m], the axial force along it
    averaged over the steady window [N] with the expectation, the stiff beam's tip lag and its quasi-static
    estimate [m], and the relative errors of the two checks."""

    t: np.ndarray
    tip_lag: np.ndarray
    arc_length: np.ndarray
    axial_force: np.ndarray
    centrifugal_force: np.ndarray
    stiff_t: np.ndarray
    stiff_lag: np.ndarray
    quasi_static_lag: np.ndarray
    axial_error: float
    lag_error: float


def check(short: bool = False) -> SpinUp:
    """Runs the flexible beam through the spin-up and a steady window of 10 s (5 s when ``short``) and the stiff
    beam through the spin-up, in steps of 10 ms (the stiff beam's first period is 52 ms), and asserts both
    expectations."""
    steady = 5.0 if short else 10.0
    options = fm.SolverOptions(dt=1e-2, rho_inf=0.9, output_interval=0.05)
    flexible = build().simulate(SPIN_UP_TIME + 5.0 + steady, options)
    window = flexible.t >= SPIN_UP_TIME + 5.0
    s = np.linspace(0.0, LENGTH, 9)
    axial = flexible.section_forces("arm", s).axial_force[window].mean(axis=0)
    centrifugal = LINE_MASS * SPIN_SPEED**2 * (LENGTH**2 - s**2) / 2
    axial_error = float(np.abs(axial - centrifugal).max() / centrifugal[0])
    assert axial_error < 1e-3, f"axial force off the centrifugal N(s) by {axial_error:.2e} of N(0)"

    stiff_ei = 1000 * BENDING_STIFFNESS
    stiff = build(stiff_ei).simulate(SPIN_UP_TIME + 1.0, options)
    alpha = angular_acceleration(stiff.t)
    quasi_static = -11 * LINE_MASS * alpha * LENGTH**5 / (120 * stiff_ei)
    lag = np.asarray(stiff.sensors["tip_y"])
    lag_error = float(np.abs(lag - quasi_static).max() / np.abs(quasi_static).max())
    assert lag_error < 0.02, f"stiff beam's tip lag off the quasi-static one by {lag_error:.2e} of its peak"
    print(
        f"spin_up: N(s) at {SPIN_SPEED} rad/s within {axial_error:.1e} of ρAω²(L²−s²)/2 = {centrifugal[0]:.0f} N at "
        f"the root; stiff beam's tip lag within {lag_error:.1e} of the quasi-static {quasi_static.min() * 1e3:.3f} mm"
    )
    return SpinUp(
        flexible.t,
        np.asarray(flexible.sensors["tip_y"]),
        s,
        axial,
        centrifugal,
        stiff.t,
        lag,
        quasi_static,
        axial_error,
        lag_error,
    )


def figure(result: SpinUp, path: Path) -> None:
    """The flexible tip's lag, the axial force along the beam and the stiff tip's lag against the estimates."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8), layout="constrained")
    axes[0].plot(result.t, result.tip_lag)
    axes[0].axvline(SPIN_UP_TIME, color="grey", lw=0.8, ls="--")
    axes[0].set(xlabel="t [s]", ylabel="tip deflection in the hub frame [m]", title="flexible beam (Simo & Vu-Quoc)")
    axes[1].plot(result.arc_length, result.axial_force, "o", label="flexmbd, mean over the steady window")
    axes[1].plot(result.arc_length, result.centrifugal_force, "-", label="ρAω²(L² − s²)/2")
    axes[1].set(xlabel="s [m]", ylabel="axial force N [N]", title=f"at ω = {SPIN_SPEED} rad/s")
    axes[1].legend()
    axes[2].plot(result.stiff_t, result.stiff_lag * 1e3, label="flexmbd")
    axes[2].plot(result.stiff_t, result.quasi_static_lag * 1e3, "--", label="−11ρAαL⁵/(120EI)")
    axes[2].set(xlabel="t [s]", ylabel="tip deflection [mm]", title="1000 × stiffer beam")
    axes[2].legend()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(out_dir: Path, short: bool = False) -> Path:
    """Runs ``check`` and writes ``spin_up.png`` into ``out_dir``."""
    path = Path(out_dir) / "spin_up.png"
    figure(check(short), path)
    return path


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).parent)
