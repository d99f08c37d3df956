"""Static large-deflection benchmarks of the planar ANCF beam (SPEC §2.2, §6)."""

from __future__ import annotations

import dataclasses
import math

import flexmbd as fm
import numpy as np
import pytest
from conftest import TIGHT_NEWTON, cantilever, report, segment_nodes, steel

WIRE_LENGTH = 0.4  # m
WIRE_DIAMETER = 1e-3  # m
WIRE_E = 2.07e11  # Pa


@pytest.mark.parametrize(
    ("alpha", "v_ref", "u_ref"),
    [(1.0, 0.3017207738, 0.0564332363), (3.0, 0.6032534411, 0.2544201846), (10.0, 0.8106090, 0.5549956)],
    ids=["alpha=1", "alpha=3", "alpha=10"],
)
def test_elastica_tip_load(alpha: float, v_ref: float, u_ref: float) -> None:
    """Inextensible elastica under a tip load P = α EI/L² (Bisshopp & Drucker 1945), slender wire L/d = 400."""
    section = fm.circular_section(WIRE_DIAMETER)
    ei = WIRE_E * section.second_moment
    load = alpha * ei / WIRE_LENGTH**2
    model = cantilever(WIRE_LENGTH, 16, section, steel(youngs_modulus=WIRE_E))
    model.add_force("P", fm.BeamPoint("beam", WIRE_LENGTH), (0.0, -load))
    result = model.solve_static(fm.StaticOptions(load_steps=4))
    tip = result.beam_nodes("beam")[-1]
    v = -tip[1] / WIRE_LENGTH
    u = (WIRE_LENGTH - tip[0]) / WIRE_LENGTH
    report(f"elastica alpha={alpha:g}", v_over_L=v, dv=v - v_ref, u_over_L=u, du=u - u_ref)
    # Tolerance 1e-3 (the bound). The reference is inextensible; the model's extensibility changes the tip by
    # about the axial strain P/EA = α d²/(16 L²) ≤ 3.9e-6, and the 16 cubic elements (l/L = 1/16) resolve the root
    # curvature α·x_tip/L² (element turning angle ≤ 0.28 rad at α = 10), so the remaining error must be well below
    # 1e-3; a locking element (L/d = 400) would be stiff by orders of magnitude more.
    assert abs(v - v_ref) <= 1e-3
    assert abs(u - u_ref) <= 1e-3


@pytest.mark.parametrize(
    ("elements", "reference", "rel_tol"),
    [
        # Converged value. The 8-element value differs from it by 5.5e-5 (x) and 3.5e-5 (y) relative; with the
        # element's h⁴ convergence 32 elements are off by about 5.5e-5/4⁴ = 2e-7 < 1e-6.
        (32, (-0.508537304326, -1.207239854550), 1e-6),
        # Published 8-element value of the same formulation (ε = |r'| − 1, κ = r'×r''/|r'|², 5 axial Gauss points,
        # set below), printed to 8 digits:
        # rounding is ≤ 5e-9/0.5085 = 1e-8 relative, so 1e-7 leaves room only for arithmetic differences.
        (8, (-0.50850924, -1.20719776), 1e-7),
    ],
    ids=["n=32", "n=8"],
)
def test_gerstmayr_irschik_extensible_cantilever(elements: int, reference: tuple[float, float], rel_tol: float) -> None:
    """Extensible large-deflection benchmark (Gerstmayr & Irschik 2008): L = 2 m, b = h = 0.1 m, P = 3EI/L²."""
    length = 2.0
    section = fm.rectangular_section(0.1, 0.1)
    load = 3.0 * WIRE_E * section.second_moment / length**2
    model = cantilever(length, elements, section, steel(youngs_modulus=WIRE_E), axial_points=5 if elements == 8 else 3)
    model.add_force("P", fm.BeamPoint("beam", length), (0.0, -load))
    # tight Newton: the iteration error must not enter at the 1e-7 level
    result = model.solve_static(fm.StaticOptions(load_steps=4, newton=TIGHT_NEWTON))
    tip = result.beam_nodes("beam")[-1]
    ux, uy = tip[0] - length, tip[1]
    ex = (ux - reference[0]) / abs(reference[0])
    ey = (uy - reference[1]) / abs(reference[1])
    report(f"Gerstmayr-Irschik n={elements}", ux=ux, uy=uy, rel_err_x=ex, rel_err_y=ey)
    assert abs(ex) <= rel_tol
    assert abs(ey) <= rel_tol


@pytest.mark.parametrize(("phi", "elements"), [(math.pi / 2, 16), (3 * math.pi / 2, 32)], ids=["phi=pi/2", "phi=3pi/2"])
def test_tip_moment_bends_into_circular_arc(phi: float, elements: int) -> None:
    """A tip moment M bends the cantilever into a circle of radius R = EI/M; with ε = |r'| − 1 a pure moment leaves
    no axial force, so the arc is inextensible: node at s lies at (R sin(s/R), R(1 − cos(s/R)))."""
    section = fm.circular_section(WIRE_DIAMETER)
    ei = WIRE_E * section.second_moment
    moment = phi * ei / WIRE_LENGTH
    radius = ei / moment
    model = cantilever(WIRE_LENGTH, elements, section, steel(youngs_modulus=WIRE_E))
    model.add_moment("M", fm.BeamPoint("beam", WIRE_LENGTH), moment)
    result = model.solve_static(fm.StaticOptions(load_steps=8, newton=TIGHT_NEWTON))
    nodes = result.beam_nodes("beam")
    s = np.linspace(0.0, WIRE_LENGTH, elements + 1)
    exact = np.column_stack([radius * np.sin(s / radius), radius * (1.0 - np.cos(s / radius))])
    position_error = float(np.max(np.hypot(*(nodes[:, :2] - exact).T)))
    tip_exact = (WIRE_LENGTH * math.sin(phi) / phi, WIRE_LENGTH * (1.0 - math.cos(phi)) / phi)
    tip_error = math.dist(nodes[-1, :2], tip_exact)
    stretch = float(np.max(np.abs(np.hypot(nodes[:, 2], nodes[:, 3]) - 1.0)))
    # Interpolation error budget: a cubic Hermite interpolant of a circular arc of turning angle θ = l/R deviates
    # from it by R θ⁴/384 (the Hermite remainder l⁴ max|r''''|/384 with |r''''| = 1/R³). Summed over the n
    # elements between clamp and tip this gives n R (l/R)⁴/384 = L φ³/(384 n³):
    # φ = π/2, n = 16 → 2.5e-6 L = 9.9e-7 m; φ = 3π/2, n = 32 → 8.3e-6 L = 3.3e-6 m.
    tolerance = WIRE_LENGTH * phi**3 / (384.0 * elements**3)
    theta = WIRE_LENGTH / elements / radius
    report(
        f"tip moment phi={phi:.4f} n={elements}",
        tip_error_over_L=tip_error / WIRE_LENGTH,
        max_node_error_over_L=position_error / WIRE_LENGTH,
        tolerance_over_L=tolerance / WIRE_LENGTH,
        max_stretch=stretch,
    )
    assert tip_error <= tolerance
    assert position_error <= tolerance
    # the exact arc has |r'| = 1; the discrete one may stretch by the relative interpolation error, (l/R)⁴ at most
    assert stretch <= theta**4


def test_polyline_corner_keeps_its_angle() -> None:
    """An L-shaped wire clamped at its start and loaded by its own weight: the corner is rigid, so the slopes on the
    two sides of it stay perpendicular while the corner itself rotates."""
    model = fm.Model(gravity=(0.0, -9.81))
    model.add_beam("L", [(0.0, 0.0), (0.2, 0.0), (0.2, -0.2)], 8, fm.circular_section(1e-3), steel())
    model.add_clamp("clamp", fm.BeamPoint("L", 0.0))
    result = model.solve_static(fm.StaticOptions(load_steps=4, newton=TIGHT_NEWTON))
    before = segment_nodes(model, result.coordinates, "L", 0)[-1]
    after = segment_nodes(model, result.coordinates, "L", 1)[0]
    t0 = before[2:4] / np.linalg.norm(before[2:4])
    t1 = after[2:4] / np.linalg.norm(after[2:4])
    angle = math.atan2(t0[0] * t1[1] - t0[1] * t1[0], float(t0 @ t1))
    corner_rotation = math.atan2(t0[1], t0[0])
    gap = float(np.linalg.norm(before[:2] - after[:2]))
    report("polyline corner", corner_angle_error=angle + math.pi / 2, corner_rotation=corner_rotation, gap=gap)
    # the corner must have moved (a rotation of a few 1e-2 rad for this wire) for the check to mean something
    assert abs(corner_rotation) > 1e-3
    # a rigid corner keeps −90° up to round-off and the constraint tolerance (1e-13): 1e-9 is a generous margin
    assert abs(angle + math.pi / 2) <= 1e-9
    assert gap <= 1e-9
    # the beam's own node list runs continuously through the corner
    nodes = result.beam_nodes("L")
    assert nodes.shape == (model.beams["L"].elements + 1, 4)
    corner_index = model.beams["L"].segments[0][2]
    assert np.allclose(nodes[corner_index, :2], before[:2], rtol=0.0, atol=1e-12)


def test_follower_tension_with_tip_moment_loops_as_the_exact_solution() -> None:
    """A tip moment M = (π/2) EI/L with a follower tension T = 10 EI/L² along the tip tangent turns the tip through
    227°: the beam loops. With ψ = θ − θ_L, the moment balance of the inextensible beam, EI θ′ = M + (r_L − r) × T t_L,
    differentiates to EI ψ″ = T sin ψ with ψ(L) = 0 and EI ψ′(L) = M: an initial value problem from the tip, so the
    equilibrium is unique; θ_L = −ψ(0) and r_L = ∫ (cos θ, sin θ) ds. Integrated to 1e-13 here (scipy).

    Tolerance 2e-5 L: with 64 elements the error is 4e-6 L (32 elements: 1.3e-4, 128: 6e-7, then bounded by the
    axial stretch T/EA = 8e-7 that the inextensible reference leaves out)."""
    from scipy.integrate import solve_ivp

    length, side = 1.0, 1e-3
    section = fm.rectangular_section(side, side)
    material = steel(youngs_modulus=2e11)
    ei = material.youngs_modulus * section.second_moment
    moment, tension = 0.5 * math.pi * ei / length, 10.0 * ei / length**2
    backwards = solve_ivp(
        lambda _s, y: [y[1], tension / ei * math.sin(y[0])],
        [length, 0.0],
        [0.0, moment / ei],
        rtol=1e-13,
        atol=1e-15,
        dense_output=True,
    )
    tip_angle = -backwards.y[0, -1]
    s = np.linspace(0.0, length, 200_001)
    theta = backwards.sol(s)[0] + tip_angle
    exact_tip = np.array([np.trapezoid(np.cos(theta), s), np.trapezoid(np.sin(theta), s)])

    model = cantilever(length, 64, section, material)
    model.add_moment("M", fm.BeamPoint("beam", length), moment)
    model.add_force("T", fm.BeamPoint("beam", length), (tension, 0.0), follower=True)
    # the static solver's own iteration limit (25): the loop is hard enough that 12 iterations at 1e-12 may not
    # suffice at some load factor, depending on round-off
    newton = dataclasses.replace(TIGHT_NEWTON, max_iterations=25)
    tip = model.solve_static(fm.StaticOptions(newton=newton)).beam_nodes("beam")[-1]
    error = float(np.linalg.norm(tip[:2] - exact_tip)) / length
    turned = math.degrees(math.atan2(tip[3], tip[2])) % 360.0
    report("follower tension + moment", tip_angle_deg=math.degrees(tip_angle), turned_deg=turned, error_over_L=error)
    assert math.degrees(tip_angle) == pytest.approx(227.08, abs=0.01)  # the reference itself loops
    assert turned == pytest.approx(math.degrees(tip_angle), abs=0.01)
    assert error < 2e-5


def test_a_static_failure_names_no_time_step() -> None:
    """A static solve that failed said "… with step size h = 6.1e-5 s", a step statics does not take."""
    model = fm.Model()
    model.add_beam(
        "free", [(0.0, 0.0), (1.0, 0.0)], 2, fm.circular_section(0.01), fm.Material(youngs_modulus=2e11, density=7850.0)
    )
    with pytest.raises(fm.SolverError) as e:
        model.solve_static()
    assert "step size" not in str(e.value) and e.value.step is None
    assert "static equilibrium not found" in str(e.value)


def test_a_redundant_sliding_joint_is_named_in_statics_as_in_dynamics() -> None:
    """A body pinned where it also slides on a wire that is pinned there too holds one direction twice: statics said
    "the structure may be unstable or unconstrained", dynamics only that its matrix was singular. Both now name the
    joints."""
    model = fm.Model()
    model.add_beam(
        "wire", [(0.0, 0.0), (2.0, 0.0)], 8, fm.circular_section(0.01), fm.Material(youngs_modulus=2e11, density=7850.0)
    )
    model.add_clamp("root", fm.BeamPoint("wire", 0.0))
    model.add_pin_to_ground("mid", fm.BeamPoint("wire", 1.0))
    model.add_rigid_body("bead", mass=1.0, inertia=1e-3, position=(1.0, 0.0))
    model.add_sliding_joint("slide", fm.BodyPoint("bead"), "wire")
    model.add_pin_to_ground("held", fm.BodyPoint("bead"))
    for solve in (model.solve_static, lambda: model.simulate(0.01)):
        with pytest.raises(fm.ModelError) as e:
            solve()
        assert e.value.item == "held"
        assert "redundant constraints" in str(e.value) and "'mid', 'slide'" in str(e.value)
