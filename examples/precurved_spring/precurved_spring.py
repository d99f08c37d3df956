"""A pre-curved spring: a quarter-circle steel strip clamped at one end, loaded at its free end, solved statically.

Model (SI units: m, N, Pa). A strip of 10 × 1 mm (E = 210 GPa, EI = 0.175 N·m²) bent to a quarter circle of radius
R = 50 mm about the origin: clamped at (R, 0), where its tangent points along +y, and free at (0, R). The beam is a
polyline through n + 1 points on the arc, one element per chord; a polyline's corners are rigid joints, so the model
is the inscribed polygon of n straight segments welded together, stress-free in that shape. A tip force P is applied
either along +y (radial at the tip: away from the centre) or along +x (tangential at the tip, along the strip).

Expectation (Castigliano's second theorem for a thin curved beam, bending energy U = ∫M²/(2EI) R dφ). At the section
at angle φ, r(φ) = R(cos φ, sin φ), the tip force (Px, Py) has the moment M(φ) = −R cos φ·Py − R(1 − sin φ)·Px, so
δ = ∂U/∂P gives

    radial load Py = P:      δ_y = (π/4) PR³/EI (parallel),      δ_x = ½ PR³/EI (perpendicular),
    tangential load Px = P:  δ_x = (3π/4 − 2) PR³/EI (parallel),  δ_y = ½ PR³/EI (perpendicular),

from ∫cos²φ dφ = π/4, ∫(1 − sin φ)² dφ = 3π/4 − 2 and ∫cos φ(1 − sin φ) dφ = ½ over [0, π/2], each times
R·R²/EI (the arc element R dφ and the two lever arms). By statics the clamp's moment is −RP for
both loads; the model's, from equilibrium, must meet it within 1e-5 (the central difference below leaves (δ/R)² ≈
1e-6 of the deformed lever arm). Two checks of the deflections:

1. The polygon that the model is: the same theorem applied to its straight segments (M linear along each,
   integrated exactly by Simpson's rule, with the axial energy N²/(2EA) included) must give the model's
   flexibility to 1e-4: the cubic elements are exact for a linear moment, and the load's geometric nonlinearity
   (δ/R ≈ 1e-3) is removed by taking the central difference of the solutions for +P and −P, which leaves
   (δ/R)² ≈ 1e-6.
2. The quarter circle: the inscribed polygon's chords are shorter than their arcs by the factor
   sin(Δ/2)/(Δ/2) ≈ 1 − Δ²/24 and lie inside the arc by up to RΔ²/8, with Δ = π/(2n) the angle of one chord, so
   its flexibility differs from the arc's by a multiple of Δ²; the tolerance is Δ² relative to each coefficient
   (6.0e-4 for n = 64), and the error falls with n² (the figure). The axial energy of the thin strip adds
   I/(AR²) = 3e-5 relative.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path

import flexmbd as fm
import numpy as np

RADIUS = 0.05  # m
WIDTH, THICKNESS = 0.01, 0.001  # m
YOUNGS_MODULUS = 210e9  # Pa
LOAD = 0.1  # N
STEEL = fm.Material(youngs_modulus=YOUNGS_MODULUS, density=7850.0)
SECTION = fm.rectangular_section(WIDTH, THICKNESS)
BENDING_STIFFNESS = YOUNGS_MODULUS * SECTION.second_moment  # N·m²
AXIAL_STIFFNESS = YOUNGS_MODULUS * SECTION.area  # N
#: the flexibility of the quarter circle [m/N] in units of R³/EI, rows (δx, δy), columns (Px, Py)
ARC_FLEXIBILITY = np.array([[3 * math.pi / 4 - 2, 0.5], [0.5, math.pi / 4]])


def arc_points(segments: int) -> np.ndarray:
    """The n + 1 points [m] of the inscribed polygon, from the clamp at (R, 0) to the tip at (0, R)."""
    phi = np.linspace(0.0, math.pi / 2, segments + 1)
    return RADIUS * np.column_stack([np.cos(phi), np.sin(phi)])


def build(segments: int, force: tuple[float, float]) -> fm.Model:
    """The spring as a polyline of ``segments`` chords, clamped at its first point, the force [N] at its tip."""
    points = arc_points(segments)
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_beam("spring", points.tolist(), segments, SECTION, STEEL)
    model.add_clamp("clamp", fm.BeamPoint("spring", 0.0))
    length = float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())
    model.add_force("tip_load", fm.BeamPoint("spring", length), force)
    return model


def polygon_flexibility(segments: int) -> np.ndarray:
    """Castigliano's theorem on the polygon itself: C_ij = Σ ∫ M_i M_j/EI dx + N_i N_j ℓ/EA over its straight
    segments, for unit tip forces along x (i = 0) and y (i = 1) [m/N]."""
    points = arc_points(segments)
    tip = points[-1]

    def moments(r: np.ndarray) -> np.ndarray:
        arm = tip - r  # from the section to the tip: M = arm × F
        return np.column_stack([-arm[:, 1], arm[:, 0]])

    start, end = points[:-1], points[1:]
    length = np.linalg.norm(end - start, axis=1)
    tangent = (end - start) / length[:, None]
    m0, m1, mm = moments(start), moments(end), moments((start + end) / 2)
    flexibility = np.zeros((2, 2))
    for i in range(2):
        for j in range(2):
            simpson = length / 6 * (m0[:, i] * m0[:, j] + 4 * mm[:, i] * mm[:, j] + m1[:, i] * m1[:, j])
            axial = tangent[:, i] * tangent[:, j] * length
            flexibility[i, j] = simpson.sum() / BENDING_STIFFNESS + axial.sum() / AXIAL_STIFFNESS
    return flexibility


def solve(segments: int) -> tuple[np.ndarray, np.ndarray]:
    """The model's flexibility [m/N] (columns: Px, Py; rows: δx, δy) and the clamp's bending moment per unit load
    [m] (Px, Py), each the central difference of the static solutions for +P and −P."""
    flexibility, root_moment = np.zeros((2, 2)), np.zeros(2)
    for j in range(2):
        tips, moments = [], []
        for sign in (1.0, -1.0):
            force = sign * LOAD * np.eye(2)[j]
            static = build(segments, (float(force[0]), float(force[1]))).solve_static()
            tips.append(static.beam_nodes("spring")[-1, :2])
            moments.append(static.section_forces("spring", 0.0).bending_moment[0, 0])
        flexibility[:, j] = (tips[0] - tips[1]) / (2 * LOAD)
        root_moment[j] = (moments[0] - moments[1]) / (2 * LOAD)
    return flexibility, root_moment


@dataclass(frozen=True)
class Spring:
    """What ``check`` measured for each mesh: the model's and the polygon's flexibility in units of R³/EI, and the
    largest relative differences, from the polygon and from the arc, with the arc's tolerance (π/(2n))²."""

    segments: list[int]
    flexibility: list[np.ndarray]
    polygon: list[np.ndarray]
    polygon_error: list[float]
    arc_error: list[float]
    moment_error: float


def check(short: bool = False) -> Spring:
    """Solves the spring with 8, 16, 32 and 64 chords (8 and 16 when ``short``) and asserts both expectations for
    every mesh, and the clamp's moment −RP."""
    unit = RADIUS**3 / BENDING_STIFFNESS
    meshes = [8, 16] if short else [8, 16, 32, 64]
    flexibilities, polygons, polygon_errors, arc_errors, moment_error = [], [], [], [], 0.0
    for n in meshes:
        flexibility, root_moment = solve(n)
        polygon = polygon_flexibility(n)
        polygon_error = float(np.abs(flexibility / polygon - 1).max())
        arc_error = float(np.abs(flexibility / (ARC_FLEXIBILITY * unit) - 1).max())
        assert polygon_error < 1e-4, f"{n} chords: off the polygon's own flexibility by {polygon_error:.2e}"
        assert arc_error < (math.pi / (2 * n)) ** 2, f"{n} chords: off the quarter circle's by {arc_error:.2e}"
        moment_error = max(moment_error, float(np.abs(root_moment / -RADIUS - 1).max()))
        flexibilities.append(flexibility / unit)
        polygons.append(polygon / unit)
        polygon_errors.append(polygon_error)
        arc_errors.append(arc_error)
    assert moment_error < 1e-5, f"the clamp's moment is off −RP by {moment_error:.2e}"
    n = meshes[-1]
    print(
        f"precurved_spring: {n} chords, δ/(PR³/EI) = {flexibilities[-1][1, 1]:.5f} (π/4 = {math.pi / 4:.5f}), "
        f"{flexibilities[-1][0, 0]:.5f} (3π/4−2 = {3 * math.pi / 4 - 2:.5f}), {flexibilities[-1][0, 1]:.5f} (½): "
        f"within {arc_errors[-1]:.1e} of the arc (tolerance {(math.pi / (2 * n)) ** 2:.1e}), {polygon_errors[-1]:.1e} "
        f"of the polygon; clamp moment −RP within {moment_error:.1e}"
    )
    return Spring(meshes, flexibilities, polygons, polygon_errors, arc_errors, moment_error)


def figure(result: Spring, path: Path) -> None:
    """The spring and its deflected shapes (magnified), and the error against the arc with the number of chords."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), layout="constrained")
    n = result.segments[-1]
    for j, label in ((1, "radial load +y"), (0, "tangential load +x")):
        force = LOAD * np.eye(2)[j]
        static = build(n, (float(force[0]), float(force[1]))).solve_static()
        nodes = static.beam_nodes("spring")[:, :2]
        shape = arc_points(n) + (nodes - arc_points(n)) * 100
        axes[0].plot(shape[:, 0] * 1e3, shape[:, 1] * 1e3, label=f"{label}, deflection × 100")
    axes[0].plot(*(arc_points(n).T * 1e3), "k--", lw=0.8, label="unloaded")
    axes[0].set(xlabel="x [mm]", ylabel="y [mm]", aspect="equal", title=f"quarter-circle spring, {n} chords")
    axes[0].legend(fontsize=8)
    segments = np.array(result.segments)
    axes[1].loglog(segments, result.arc_error, "o-", label="|flexmbd / Castigliano (arc) − 1|")
    axes[1].loglog(segments, np.maximum(result.polygon_error, 1e-12), "s-", label="against the polygon itself")
    axes[1].loglog(segments, (np.pi / (2 * segments)) ** 2, "k--", label="tolerance (π/2n)²")
    axes[1].set(xlabel="chords n", ylabel="largest relative error of the flexibility", title="mesh study")
    axes[1].legend(fontsize=8)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(out_dir: Path, short: bool = False) -> Path:
    """Runs ``check`` and writes ``precurved_spring.png`` into ``out_dir``."""
    path = Path(out_dir) / "precurved_spring.png"
    figure(check(short), path)
    return path


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).parent)
