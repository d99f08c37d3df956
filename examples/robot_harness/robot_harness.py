"""A robot harness: a cable across the elbow of a two-axis arm, wrapped over a guide, through ±90° at both joints.

Model (SI units: m, kg, s, N, Pa). The upper arm (2 kg, 0.4 m) turns on the shoulder about the vertical y axis, the
forearm (1 kg) on the elbow at 0.4 m about the upper arm's horizontal z axis: the joints' axes are perpendicular,
and both are driven through ±90°, θ(t) = (π/2) sin³(2πt/T) with T = 2 s (starting at rest). The harness: a jacketed
cable (d = 4 mm, an effective E = 2 GPa, 3000 kg/m³) made straight and installed bent, from a tensioner on the upper
arm (a spring of 100 N/m pulling its end back along the arm, 0.45 m behind the elbow's guide top), along the top of a
guide drum on the upper arm coaxial with the elbow (R = 50 mm, 30 mm long, frictionless: a roller), round its front
and down to a bracket on the forearm 0.1 m below it, where it is clamped. As the elbow turns, the cable's wrap on the
guide goes from a quarter turn to none (+90°), back and on to half a turn (−90°), the tensioner taking up and paying
out its length. The harness is started from its static equilibrium.

Expectations (``tests/test_examples.py``):

1. Where the cable lies on the guide it bends to the drum's radius ρ = R + d/2: the largest stress around the
   section is T/A + E (d/2)/ρ. At rest (T = 30 N, a quarter turn of wrap, and EI/(Tρ²) = 0.31: the cable lifts off
   towards the ends of so short a wrap) it meets the guide's curvature in the middle of the wrap: 79.3 MPa within
   2 % (measured −0.3 %). In motion (T = 23–37 N, estimate 78.7–79.9 MPa) the wrap grows to half a turn and the
   stress is that plateau, at most 6 % above it (measured 83.5 MPa: the cable's inertia as it runs over the guide
   and the arm yaws). At the forearm's bracket the cable leaves the guide straight: its stress stays below a
   fifth of the guide's.
2. The guide carries ∫T dθ = T × wrap: T·π/2 at rest within 2 %, nothing at +90°.
3. Fatigue: the worst section wraps onto the guide and off it once per arm cycle, a range of about the bending
   stress E(d/2)/ρ; with the stress from equilibrium (the largest around the section) the life in arm cycles is the
   S–N curve's N(Δσ) of that section's range within 1 %.

Run: ``python examples/robot_harness/robot_harness.py [out_dir]`` (prints the stresses and the life, and writes
``robot_harness.png``).
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path

import flexmbd as fm
import numpy as np

PERIOD = 2.0  # s
GUIDE, CABLE = 0.05, 0.004  # guide radius, cable diameter [m]
RHO = GUIDE + CABLE / 2  # radius of the cable's centre line on the guide [m]
YOUNGS = 2e9  # Pa
TENSIONER = 100.0  # N/m
CONTACT = 1e6  # N/m²
ELBOW = np.array([0.4, 0.0, 0.0])
CURVE = "basquin:40 MPa@1e7,-0.12"  # a polymer jacket's S–N curve (amplitude 40 MPa at 10⁷ cycles)


def drive() -> fm.Expression:
    """θ(t) = (π/2) sin³(2πt/T): through ±90°, from rest."""
    return fm.Expression(f"{math.pi / 2}*sin(2*pi*t/{PERIOD})^3")


def build() -> fm.Model:
    """The arm, its drives, the guide and the harness."""
    model = fm.Model(dimension=3)
    model.add_rigid_body("upper", 2.0, (1e-3, 0.03, 0.03), (0.2, 0.0, 0.0))
    model.add_rigid_body("fore", 1.0, (5e-4, 0.008, 0.008), (0.55, 0.0, 0.0))
    vertical = (-math.pi / 2, 0.0, 0.0)  # a frame whose z axis is the global y axis
    shoulder = fm.BodyPoint("upper", (-0.2, 0.0, 0.0), angle=vertical)
    model.add_revolute("shoulder", fm.Ground((0.0, 0.0, 0.0), angle=vertical), shoulder, angle=drive())
    model.add_revolute(
        "elbow", fm.BodyPoint("upper", (0.2, 0.0, 0.0)), fm.BodyPoint("fore", (-0.15, 0.0, 0.0)), angle=drive()
    )
    cable = fm.Material(youngs_modulus=YOUNGS, density=3000.0, name="jacketed cable")
    top = [ELBOW + np.array([-0.15 + 0.03 * k, RHO, 0.0]) for k in range(6)]
    arc = np.linspace(math.pi / 2, 0.0, 10)[1:-1]
    front = [ELBOW + np.array([RHO * math.cos(a), RHO * math.sin(a), 0.0]) for a in arc]
    down = [ELBOW + np.array([RHO, -0.02 * k, 0.0]) for k in range(6)]
    path = [tuple(p) for p in (*top, *front, *down)]
    beam = model.add_beam("cable", [fm.smooth(path)], 40, fm.circular_section(CABLE), cable, reference_shape="straight")
    model.add_weld("bracket", fm.BeamPoint("cable", beam.length), fm.BodyPoint("fore", (-0.15 + RHO, -0.1, 0.0)))
    model.add_spring(
        "tensioner", fm.BodyPoint("upper", (-0.25, RHO, 0.0)), fm.BeamPoint("cable", 0.0), TENSIONER, rest_length=0.0
    )
    guide = fm.Circle(fm.BodyPoint("upper", (0.2, 0.0, 0.0)), GUIDE, length=0.03)
    model.add_contact("guide", "cable", guide, stiffness=CONTACT, damping=20.0)
    model.add_contact_sensor("on_guide", "guide")
    return model


@dataclass
class Harness:
    """What ``check`` measured: the largest stress along the cable at rest and over the cycle [Pa], its estimates,
    the worst section's history [Pa] and the guide's load [N] at the output times [s], and the life [arm cycles]."""

    t: np.ndarray
    arc_length: np.ndarray
    at_rest: np.ndarray
    in_motion: np.ndarray
    estimate: tuple[float, float]
    worst: np.ndarray
    guide_load: np.ndarray
    life: float


def estimate(tension: float) -> float:
    """T/A + E (d/2)/ρ [Pa]: the largest stress of the cable where it lies on the guide under the tension T [N]."""
    return tension / (math.pi * CABLE**2 / 4) + YOUNGS * CABLE / 2 / RHO


def check(short: bool = False) -> Harness:
    """Runs the harness from rest through one arm cycle (the same when ``short``: it takes about a second) and
    asserts the stresses against the estimates, the guide's load and the life."""
    del short
    model = build()
    rest = model.solve_static()
    load = rest.contacts["guide"][1]
    tension = float(rest.section_forces("cable", np.array([0.05])).axial_force[0, 0])
    along_rest = rest.stress_along("cable", 5, ("largest",))
    peak_rest = float(along_rest.stress.max())
    assert abs(peak_rest / estimate(tension) - 1) < 0.02, f"at rest {peak_rest / 1e6:.1f} MPa"
    assert abs(load / (tension * math.pi / 2) - 1) < 0.02, f"the guide's load {load:.1f} N at rest"
    result = model.simulate(PERIOD, fm.SolverOptions(dt=1e-3, output_interval=0.01), initial=rest)
    along = result.stress_along("cable", 5, ("largest",))
    tensions = result.section_forces("cable", np.array([0.05])).axial_force[:, 0]
    low, high = estimate(tensions.min()), estimate(tensions.max())
    peak = float(along.stress.max())
    assert low < peak < 1.06 * high, f"in motion {peak / 1e6:.1f} MPa against {low / 1e6:.1f}–{high / 1e6:.1f}"
    bracket = result.section("cable", np.array([model.beams["cable"].length - 0.003]), ("largest",)).stress
    assert np.abs(bracket).max() < 0.2 * peak, f"at the bracket {np.abs(bracket).max() / 1e6:.1f} MPa"
    assert result.sensors["on_guide_normal_force"].min() < 0.01 * load  # at +90° it leaves the guide
    curve = fm.fatigue.parse_sn_curve(CURVE)
    fatigue = fm.fatigue.assess_beam(result, "cable", curve, cycle=PERIOD, fibres=("largest",))
    worst = result.section("cable", np.array([fatigue.worst.arc_length]), ("largest",)).stress[:, 0, 0]
    stress_range = float(worst.max() - worst.min())
    assert stress_range > 0.95 * YOUNGS * CABLE / 2 / RHO, "the worst section wraps fully onto the guide and off"
    expected = curve.cycles_to_failure(stress_range)
    assert fatigue.life_cycles is not None and abs(fatigue.life_cycles / expected - 1) < 0.01
    print(
        f"robot_harness: largest stress on the guide {peak_rest / 1e6:.1f} MPa at rest (estimate "
        f"{estimate(tension) / 1e6:.1f}), {peak / 1e6:.1f} MPa in motion ({low / 1e6:.1f}–{high / 1e6:.1f}); "
        f"at the bracket {np.abs(bracket).max() / 1e6:.1f} MPa; life {fatigue.life_cycles:.3g} arm cycles "
        f"(N(Δσ) {expected:.3g}) at s = {fatigue.worst.arc_length:.3f} m"
    )
    return Harness(
        result.t,
        along.points.arc_length,
        along_rest.stress[0, :, 0],
        along.stress[:, :, 0].max(axis=0),
        (low, high),
        worst,
        result.sensors["on_guide_normal_force"],
        fatigue.life_cycles,
    )


def figure(result: Harness, path: Path) -> None:
    """The largest stress along the cable (at rest, and its envelope over the cycle) with the estimate, and the worst
    section's stress with the guide's load over the cycle."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8), layout="constrained")
    axes[0].plot(result.arc_length, result.at_rest / 1e6, label="at rest")
    axes[0].plot(result.arc_length, result.in_motion / 1e6, label="largest over the arm's cycle")
    low, high = (e / 1e6 for e in result.estimate)
    axes[0].axhspan(low, high, color="grey", alpha=0.3, label="T/A + Er/ρ")
    axes[0].set(xlabel="s [m] (tensioner 0 … bracket)", ylabel="largest stress round the section [MPa]")
    axes[0].legend()
    axes[1].plot(result.t, result.worst / 1e6, label="worst section [MPa]")
    axes[1].plot(result.t, result.guide_load, label="guide's load [N]")
    axes[1].set(xlabel="t [s]", title=f"life {result.life:.3g} arm cycles")
    axes[1].legend()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(out_dir: Path, short: bool = False) -> Path:
    """Runs ``check`` and writes ``robot_harness.png`` into ``out_dir``."""
    path = Path(out_dir) / "robot_harness.png"
    figure(check(short), path)
    return path


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).parent)
