"""A fatigue duty cycle: a cantilever strip under a tip force made of sine blocks of three amplitudes after a preload.

Model (SI units: m, kg, s, N, Pa). A steel strip (L = 0.2 m, 20 × 5 mm, E = 210 GPa, ρ = 7850 kg/m³; first
natural frequency f₁ = 104.4 Hz, stiffness-proportional damping β = 1.52e-4 s, i.e. ζ = 5 % in mode 1) clamped at
x = 0, loaded at its free end by a downward force F(t). Start-up: F rises smoothly from 0 to the preload F_m over
t_s = 0.5 s, F = F_m(1 − cos(πt/t_s))/2. Then the duty: three blocks of n_i sine cycles at f = 2 Hz,
F = F_m + F_i sin(2πf(t − t_i)), each block starting and ending at F_m. The loads are chosen for the root stress:
σ = FLc/I (c = h/2 the outer fibre), a mean of σ_m = 100 MPa and ranges Δσ_i = 180, 110 and 45 MPa in blocks of
n_i = 2, 5 and 20 cycles (1, 2 and 5 when shortened).

Expectations:

1. Quasi-static stress: f/f₁ = 0.019, so the dynamic amplification 1/(1 − (f/f₁)²) adds 3.7e-4 to every range,
   and the free vibration started by the change of slope at each block's start (a few tenths of a MPa) decays by
   e^(−2πζf₁/(4f)) ≈ e⁻⁴ before the block's first peak. The rainflow count (ASTM E1049-85) of the root stress over
   the duty (``count_cycles``, ``residue="repeat"``: the duty repeats) must give n_i cycles of Δσ_i in each block,
   each range within 1e-3.
2. Miner's rule with the S–N curve of EN 1993-1-9:2005 (Eq. 7.1, Fig. 7.1) for detail category Δσ_C = 71 MPa,
   written out here independently of the library: N = 2·10⁶(Δσ_C/Δσ)³ for Δσ ≥ Δσ_D = (2/5)^(1/3)Δσ_C = 52.3 MPa,
   N = 5·10⁶(Δσ_D/Δσ)⁵ down to the cut-off Δσ_L = (5/100)^(1/5)Δσ_D = 28.7 MPa, none below. The damage per duty
   is D = Σ n_i/N(Δσ_i) (the 45 MPa block lies on the slope-5 branch); ``miner_damage`` of the counted cycles and
   the whole-beam assessment ``assess_beam`` with ``t_start = t_s`` (its hot spot at the clamp) must meet it
   within 5e-3: a range error of 4e-4 is 1.2e-3 in damage at slope 3 and 2e-3 at slope 5.
3. The window: assessed from t = 0, the start-up from the unloaded strip is counted in every repeat (its rise from
   0 to the preload joins the largest cycle), which raises the damage; ``t_start`` leaves it out.

No mean-stress correction (EN 1993-1-9 assesses a welded detail by its range alone).
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path

import flexmbd as fm
import numpy as np

LENGTH, WIDTH, THICKNESS = 0.2, 0.02, 0.005  # m
STEEL = fm.Material(youngs_modulus=210e9, density=7850.0)
SECTION = fm.rectangular_section(WIDTH, THICKNESS)
DAMPING = 1.52e-4  # s, β = 2ζ/ω₁ for ζ = 5 % at 104.4 Hz
STRESS_PER_NEWTON = LENGTH * (THICKNESS / 2) / SECTION.second_moment  # Pa/N at the root's outer fibre
START_UP = 0.5  # s, t_s
FREQUENCY = 2.0  # Hz
MEAN_STRESS = 100e6  # Pa
#: the duty: (cycles, stress range [Pa]) per block, full and shortened
BLOCKS = ((2, 180e6), (5, 110e6), (20, 45e6))
SHORT_BLOCKS = ((1, 180e6), (2, 110e6), (5, 45e6))
DETAIL_CATEGORY = 71e6  # Pa, Δσ_C


def load_function(blocks: tuple[tuple[int, float], ...]) -> tuple[fm.Expression, float]:
    """F(t)/1 N as an expression, and the end of the duty [s]."""
    preload = MEAN_STRESS / STRESS_PER_NEWTON
    t, pieces = START_UP, []
    for cycles, stress_range in blocks:
        pieces.append((t, t + cycles / FREQUENCY, stress_range / 2 / STRESS_PER_NEWTON))
        t += cycles / FREQUENCY
    text = f"{preload!r}"
    for start, end, amplitude in reversed(pieces):
        text = f"if(t < {end!r}, {preload!r} + {amplitude!r}*sin({2 * math.pi * FREQUENCY!r}*(t - {start!r})), {text})"
    ramp = f"{preload / 2!r}*(1 - cos({math.pi / START_UP!r}*t))"
    return fm.Expression(f"if(t < {START_UP!r}, {ramp}, {text})"), t


def build(blocks: tuple[tuple[int, float], ...] = BLOCKS) -> tuple[fm.Model, float]:
    """The clamped strip under the duty's tip force (downward: tension on the top fibre at the root), with the
    root's top-fibre stress as sensor ``root_stress``; and the end of the duty [s]."""
    force, t_end = load_function(blocks)
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_beam("strip", [(0.0, 0.0), (LENGTH, 0.0)], 4, SECTION, STEEL, damping_beta=DAMPING)
    model.add_clamp("clamp", fm.BeamPoint("strip", 0.0))
    model.add_force("tip_load", fm.BeamPoint("strip", LENGTH), (0.0, -1.0), function=force)
    model.add_stress_sensor("root_stress", "strip", 0.0, "top")
    return model, t_end


def cycles_to_failure(stress_range: float, category: float = DETAIL_CATEGORY) -> float:
    """N(Δσ) of EN 1993-1-9:2005 Eq. 7.1 for detail category Δσ_C [Pa] (written out, not the library's curve)."""
    constant = (2 / 5) ** (1 / 3) * category  # Δσ_D at 5·10⁶ cycles
    cut_off = (5 / 100) ** (1 / 5) * constant  # Δσ_L at 10⁸ cycles
    if stress_range >= constant:
        return 2e6 * (category / stress_range) ** 3
    if stress_range >= cut_off:
        return 5e6 * (constant / stress_range) ** 5
    return math.inf


@dataclass(frozen=True)
class DutyCycle:
    """What ``check`` measured: the root stress history [Pa] at times t [s], the counted ranges [Pa] of the duty,
    the damage per duty analytic, from the counted cycles and from the whole-beam assessment with and without the
    window, and the damage along the beam (arc length [m], top fibre)."""

    t: np.ndarray
    stress: np.ndarray
    ranges: np.ndarray
    analytic: float
    counted: float
    assessed: float
    unwindowed: float
    arc_length: np.ndarray
    damage_along: np.ndarray


def check(short: bool = False) -> DutyCycle:
    """Runs the start-up and the duty (``short``: 1, 2 and 5 cycles per block instead of 2, 5 and 20) and asserts
    the counted cycles, the damage against Σ n_i/N(Δσ_i) and the effect of the window."""
    blocks = SHORT_BLOCKS if short else BLOCKS
    model, t_end = build(blocks)
    result = model.simulate(t_end, fm.SolverOptions(dt=1e-3, rho_inf=0.8))
    stress = np.asarray(result.sensors["root_stress"])
    duty = result.t >= START_UP - 1e-9
    cycles = fm.fatigue.count_cycles(stress[duty], residue="repeat")
    large = cycles.range > 1e6  # Pa: the duty's cycles, not the wiggles of the decaying free vibration
    for n, stress_range in blocks:
        mine = large & (np.abs(cycles.range / stress_range - 1) < 1e-3)
        assert cycles.count[mine].sum() == n, f"{cycles.count[mine].sum()} cycles of {stress_range / 1e6} MPa, not {n}"
    assert cycles.count[large].sum() == sum(n for n, _ in blocks), "cycles of other ranges were counted"

    curve = fm.fatigue.SNCurve.eurocode3(DETAIL_CATEGORY)
    analytic = sum(n / cycles_to_failure(r) for n, r in blocks)
    counted = fm.fatigue.miner_damage(cycles, curve).total
    beam = fm.fatigue.assess_beam(result, "strip", curve, t_start=START_UP)
    damage, arc_length, _, fibre = beam.worst
    assert arc_length == 0.0 and beam.window == (START_UP, t_end)
    for what, value in (("counted", counted), ("assess_beam", damage)):
        assert abs(value / analytic - 1) < 5e-3, f"{what} damage {value:.4e} against Σ n/N = {analytic:.4e}"
    unwindowed = fm.fatigue.assess_beam(result, "strip", curve).worst.damage
    assert unwindowed > (1 + 1e-2) * damage, "the start-up should count when the window is left open"
    print(
        f"duty_cycle: damage per duty {damage:.4e} ({fibre} fibre at the clamp) against Σ n_i/N_i = {analytic:.4e} "
        f"({damage / analytic - 1:+.1e}); counted cycles {counted / analytic - 1:+.1e}; with the start-up "
        f"{unwindowed / damage - 1:+.1%}"
    )
    top = beam.damage[:, 0]
    return DutyCycle(result.t, stress, cycles.range[large], analytic, counted, damage, unwindowed, beam.arc_length, top)


def figure(result: DutyCycle, path: Path) -> None:
    """The root stress history with the window, and the damage along the strip."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8), layout="constrained", width_ratios=(2, 1))
    axes[0].plot(result.t, result.stress / 1e6, lw=0.8)
    axes[0].axvspan(0, START_UP, color="grey", alpha=0.2, label="start-up, left out (t_start)")
    axes[0].set(xlabel="t [s]", ylabel="root stress, top fibre [MPa]", title="duty: 180, 110, 45 MPa blocks")
    axes[0].legend(loc="lower right")
    axes[1].semilogy(result.arc_length, np.maximum(result.damage_along, 1e-16), ".-")
    axes[1].axhline(result.analytic, color="k", ls="--", lw=0.8, label="Σ nᵢ/Nᵢ at the clamp")
    axes[1].set(xlabel="s [m]", ylabel="damage per duty, top fibre", title="assess_beam(t_start = 0.5 s)")
    axes[1].legend()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(out_dir: Path, short: bool = False) -> Path:
    """Runs ``check`` and writes ``duty_cycle.png`` into ``out_dir``."""
    path = Path(out_dir) / "duty_cycle.png"
    figure(check(short), path)
    return path


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).parent)
