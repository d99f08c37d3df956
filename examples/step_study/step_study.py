"""A mesh and step study: the observed convergence orders of the beam element in space and of generalized-α in time.

Model (SI units: m, kg, s, Pa, Hz). Two models:

- Space: a steel strip (L = 0.4 m, 20 × 2 mm, E = 210 GPa, ρ = 7850 kg/m³) clamped at one end, meshed with 2, 4,
  8 and 16 elements; its first two natural frequencies (``Model.modal`` about the unloaded state) against the exact
  Euler–Bernoulli values f_k = (β_kL)²/(2πL²)·√(EI/ρA), with β₁L = 1.8751041 and β₂L = 4.6940911 the roots of
  cos βL cosh βL = −1. Expectation: the element interpolates with cubic Hermite polynomials (degree p = 3) and the
  bending energy has second derivatives (m = 2), so the Rayleigh–Ritz eigenvalues ω² converge from above at the rate
  h^(2(p + 1 − m)) = h⁴ (Strang & Fix, An Analysis of the Finite Element Method, 1973, §6.3), and so do the
  frequencies. The order observed between the two finest meshes, log₂(e_n/e_2n), must lie within 4 ± 0.2 for both
  modes (measured 3.99 and 3.97); the next term of the expansion, relative h², moves it by less than that at 8 to 16
  elements, where it changes by 0.02–0.1 from one mesh pair to the next.
- Time: the same strip with 8 elements under a tip force F(t) = F₀ sin²(πt/τ) along y, F₀ = 0.5 N, τ = 0.1 s (a
  smooth push at about its first natural frequency, 10.4 Hz, starting with zero force and rate), its tip position
  over 0.5 s, run with steps of 2, 1, 0.5 and 0.25 ms (ρ∞ = 0.5) against a run with 1/8 of the smallest step.
  Expectation: generalized-α with the parameters of Chung & Hulbert (1993) from ρ∞ is second-order accurate, also
  for the positions of the index-3 constrained system (Arnold & Brüls, Multibody Syst. Dyn. 18 (2007) 185–202), so
  the largest error of the tip position over the run falls with dt². The order observed between the two smallest
  steps must lie within 2 ± 0.15 (measured 2.00): the reference's own error is 1/64 of the finest run's (0.02 in
  the order), the next term of the expansion is relative dt. A sudden load does not show the order so cleanly: on
  the built-in ``flexmbd.examples.seed_model(8)``, released under gravity, the order falls from 2.0 to 1.84 as the
  step goes from 2 ms to 0.125 ms, because the release excites every mode and the part of the error in the modes
  that the steps do not resolve is not in the asymptotic range.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path

import flexmbd as fm
import numpy as np

LENGTH, WIDTH, THICKNESS = 0.4, 0.02, 0.002  # m
STEEL = fm.Material(youngs_modulus=210e9, density=7850.0)
SECTION = fm.rectangular_section(WIDTH, THICKNESS)
#: β_kL of the clamped–free Euler–Bernoulli beam, the first two roots of cos βL cosh βL = −1
BETA_L = (1.8751040687, 4.6940911330)
PUSH_FORCE = 0.5  # N, F₀
PUSH_TIME = 0.1  # s, τ
DURATION = 0.5  # s


def exact_frequencies() -> np.ndarray:
    """f_k = (β_kL)²/(2πL²)·√(EI/ρA) [Hz] of the strip."""
    c = math.sqrt(STEEL.youngs_modulus * SECTION.second_moment / (STEEL.density * SECTION.area))
    return np.array([b**2 / (2 * math.pi * LENGTH**2) * c for b in BETA_L])


def build(elements: int) -> fm.Model:
    """The clamped strip meshed with ``elements`` elements (for the spatial study)."""
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_beam("strip", [(0.0, 0.0), (LENGTH, 0.0)], elements, SECTION, STEEL)
    model.add_clamp("root", fm.BeamPoint("strip", 0.0))
    return model


def tip_history(dt: float) -> np.ndarray:
    """The strip's tip position (n_outputs, 2) [m] every 10 ms under the push, with steps of ``dt`` [s]."""
    model = build(8)
    push = fm.Expression(f"sin({math.pi / PUSH_TIME!r}*t)^2")
    model.add_force("push", fm.BeamPoint("strip", LENGTH), (0.0, PUSH_FORCE), function=push)
    model.add_sensor("tip", "position", fm.BeamPoint("strip", LENGTH))
    options = fm.SolverOptions(dt=dt, rho_inf=0.5, output_interval=0.01, record_state=False)
    result = model.simulate(DURATION, options)
    return np.column_stack([result.sensors["tip_x"], result.sensors["tip_y"]])


def orders(sizes: np.ndarray, errors: np.ndarray) -> np.ndarray:
    """Observed orders log(e_i/e_{i+1})/log(h_i/h_{i+1}) between successive sizes."""
    return np.log(errors[:-1] / errors[1:]) / np.log(sizes[:-1] / sizes[1:])


@dataclass(frozen=True)
class StepStudy:
    """The element counts, the relative frequency errors (n_meshes, 2 modes) and their observed orders; the steps
    [s], the largest tip position errors [m] and their observed orders."""

    elements: np.ndarray
    frequency_errors: np.ndarray
    spatial_orders: np.ndarray
    steps: np.ndarray
    tip_errors: np.ndarray
    temporal_orders: np.ndarray


def check(short: bool = False) -> StepStudy:
    """Runs both studies (``short``: the three finest meshes and the three smallest steps) and asserts the observed
    orders: 4 ± 0.2 in space between the finest meshes (both modes, errors positive), 2 ± 0.15 in time."""
    elements = np.array([4, 8, 16] if short else [2, 4, 8, 16])
    exact = exact_frequencies()
    errors = np.array([build(int(n)).modal(2).frequencies[:2] / exact - 1 for n in elements])
    assert np.all(errors > 0), "the Rayleigh–Ritz frequencies must lie above the exact ones"
    spatial = np.column_stack([orders(1.0 / elements, errors[:, k]) for k in range(2)])
    assert np.all(np.abs(spatial[-1] - 4) < 0.2), f"spatial orders {spatial[-1]} between the finest meshes, not 4"

    steps = np.array([1e-3, 5e-4, 2.5e-4] if short else [2e-3, 1e-3, 5e-4, 2.5e-4])
    reference = tip_history(steps[-1] / 8)
    tip_errors = np.array([np.abs(tip_history(float(dt)) - reference).max() for dt in steps])
    temporal = orders(steps, tip_errors)
    assert abs(temporal[-1] - 2) < 0.15, f"temporal order {temporal[-1]:.2f} between the smallest steps, not 2"
    print(
        f"step_study: frequency errors of modes 1, 2 with {elements[-1]} elements {errors[-1, 0]:.1e}, "
        f"{errors[-1, 1]:.1e}, orders {spatial[-1, 0]:.2f}, {spatial[-1, 1]:.2f} (expected 4); tip error "
        f"{tip_errors[-1]:.1e} m at dt = {steps[-1]:.2e} s, order {temporal[-1]:.2f} (expected 2)"
    )
    return StepStudy(elements, errors, spatial, steps, tip_errors, temporal)


def figure(result: StepStudy, path: Path) -> None:
    """The frequency errors against the element size and the tip errors against the step, with slopes 4 and 2."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4), layout="constrained")
    h = LENGTH / result.elements
    for k in range(2):
        axes[0].loglog(h, result.frequency_errors[:, k], "o-", label=f"mode {k + 1}")
    axes[0].loglog(h, result.frequency_errors[-1, 0] * (h / h[-1]) ** 4, "k--", label="slope 4")
    axes[0].set(xlabel="element length h [m]", ylabel="f / f_exact − 1", title="space: clamped strip, modal")
    axes[0].legend()
    axes[1].loglog(result.steps, result.tip_errors, "o-", label="largest tip position error")
    steps = result.steps
    axes[1].loglog(steps, result.tip_errors[-1] * (steps / steps[-1]) ** 2, "k--", label="slope 2")
    axes[1].set(xlabel="step dt [s]", ylabel="error [m]", title="time: strip under a smooth push, ρ∞ = 0.5")
    axes[1].legend()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(out_dir: Path, short: bool = False) -> Path:
    """Runs ``check`` and writes ``step_study.png`` into ``out_dir``."""
    path = Path(out_dir) / "step_study.png"
    figure(check(short), path)
    return path


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).parent)
