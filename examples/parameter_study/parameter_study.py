"""A parameter study: a cantilever strip with a tip mass, over tip mass × Young's modulus, on Dask.

Model (SI units: m, kg, s, N, Pa). ``tip_mass.toml``: a steel strip of L = 0.3 m, 20 × 5 mm (A = 1e-4 m²,
I = bh³/12 = 2.083e-10 m⁴, ρ = 7850 kg/m³), clamped at one end, a body of mass M welded to its free end, released
straight and horizontal under gravity g = 9.81 m/s² and damped to rest by stiffness-proportional damping
β = 0.058 s (about critical in the first mode of the slowest case). ``tip_mass_study.toml`` varies M over
0.5, 1 and 2 kg and E over 105 and 210 GPa (6 cases) and collects the final tip deflection and root stress.

Expectation (Euler–Bernoulli statics, e.g. Gere & Timoshenko, Mechanics of Materials, cantilever tables): at rest
the tip deflects by δ = MgL³/(3EI) + qL⁴/(8EI) under the body's weight and the strip's own, q = ρAg, and the top
fibre at the root carries σ = (MgL + qL²/2)·(h/2)/I in tension. The deflection scales as 1/E and the stress does not
depend on E. Tolerance 0.5 %: the cubic elements give the static tip deflection of these loads exactly; what is
left is the geometric nonlinearity of a deflection of δ/L ≤ 2.7 % (a relative change of order (δ/L)² ≈ 1e-3 in
the deflection, less in the stress) and the remainder of the decay, e^(−ωt)(1 + ωt) < 1e-6 after 1 s with ω ≥ 34
rad/s.
"""

from __future__ import annotations

import sys
from pathlib import Path

from flexmbd.study.study import load_study
from flexmbd.study.sweep import run_study

HERE = Path(__file__).parent
LENGTH, WIDTH, HEIGHT, DENSITY, GRAVITY = 0.3, 0.02, 0.005, 7850.0, 9.81  # m, m, m, kg/m³, m/s²
AREA, SECOND_MOMENT = WIDTH * HEIGHT, WIDTH * HEIGHT**3 / 12  # m², m⁴
TOLERANCE = 5e-3


def static_tip_deflection(mass: float, youngs_modulus: float) -> float:
    """δ = MgL³/(3EI) + qL⁴/(8EI) [m], downwards."""
    q = DENSITY * AREA * GRAVITY
    ei = youngs_modulus * SECOND_MOMENT
    return mass * GRAVITY * LENGTH**3 / (3 * ei) + q * LENGTH**4 / (8 * ei)


def static_root_stress(mass: float) -> float:
    """σ = (MgL + qL²/2)·(h/2)/I [Pa] at the root's top fibre."""
    q = DENSITY * AREA * GRAVITY
    return (mass * GRAVITY * LENGTH + q * LENGTH**2 / 2) * (HEIGHT / 2) / SECOND_MOMENT


def check(out: Path, workers: int = 2) -> list[tuple[float, float, float, float]]:
    """Runs the study into ``out`` on a local cluster of ``workers`` processes and checks every case against the
    static deflection and stress; returns (M, E, relative error of δ, of σ) per case."""
    study = load_study(HERE / "tip_mass_study.toml")
    outcome = run_study(study, out, workers=workers, figures=False)
    assert not outcome.failed, outcome.failed
    errors = []
    for row in outcome.table.to_dict("records"):
        mass, youngs = row["rigid_body.weight.mass"], row["material.steel.youngs_modulus"]
        deflection = -row["tip_y_final"]
        stress = row["root_stress_final"]
        errors.append(
            (
                mass,
                youngs,
                deflection / static_tip_deflection(mass, youngs) - 1,
                stress / static_root_stress(mass) - 1,
            )
        )
    worst = max(max(abs(e[2]), abs(e[3])) for e in errors)
    print(f"parameter_study: {len(errors)} cases, largest error of the final deflection and root stress {worst:.1e}")
    assert worst <= TOLERANCE, errors
    return errors


def main(directory: Path, short: bool = False) -> Path:
    """Runs and checks the study into ``directory``/tip_mass_study and plots δ and σ against the tip mass (the
    study is small: ``short`` changes nothing)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    errors = check(directory / "tip_mass_study")
    fig, (left, right) = plt.subplots(1, 2, figsize=(9.0, 3.6), layout="constrained")
    masses = np.linspace(0.4, 2.1, 50)
    for youngs in sorted({e[1] for e in errors}):
        cases = sorted(e for e in errors if e[1] == youngs)
        m = np.array([c[0] for c in cases])
        measured = [static_tip_deflection(c[0], youngs) * (1 + c[2]) * 1e3 for c in cases]
        (line,) = left.plot(m, measured, "o", label=f"E = {youngs / 1e9:g} GPa")
        left.plot(masses, [static_tip_deflection(x, youngs) * 1e3 for x in masses], color=line.get_color(), lw=0.8)
    stress = [static_root_stress(e[0]) * (1 + e[3]) / 1e6 for e in errors]
    right.plot([e[0] for e in errors], stress, "o", label="flexmbd (both E)")
    right.plot(masses, [static_root_stress(x) / 1e6 for x in masses], color="k", lw=0.8, label="MgL + qL²/2")
    left.set(xlabel="tip mass M [kg]", ylabel="tip deflection at rest [mm]", title="δ = MgL³/3EI + qL⁴/8EI")
    right.set(xlabel="tip mass M [kg]", ylabel="root stress at rest [MPa]", title="σ = (MgL + qL²/2)(h/2)/I")
    for ax in (left, right):
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    path = directory / "parameter_study.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


if __name__ == "__main__":
    print(main(Path(sys.argv[1]) if len(sys.argv) > 1 else HERE))
