"""Randomly generated valid models through the API: each either simulates or raises a typed flexmbd exception — never
``InternalError``, a panic, NaN in a result that claims success, or a silent wrong answer.

A successful run is checked independently of the solver's own watch: its energy balance T + U + V − W + D must hold
to 1 % of the largest energy exchanged and its constraint residuals to 100 × the Newton constraint tolerance, or the
result must carry a warning saying otherwise (status ``completed_with_warnings``).
"""

from __future__ import annotations

import math
import warnings

import flexmbd as fm
import numpy as np
import pytest
from conftest import accepted_energy_drift, energy_drift
from hypothesis import given, settings
from hypothesis import strategies as st
from reliability import tally

pytestmark = pytest.mark.slow  # processes, fuzz cases, studies or examples: the full tier

TARGET = "API: random valid models through Model.simulate"
WHAT = (
    "1–3 beams (straight or polyline, free, clamped or pinned), 0–2 bodies welded or pinned to them, springs, a "
    "driven slider, forces, moments, distributed loads, sensors, dt 2e-4…5e-3, ρ∞ 0.5…1"
)


@st.composite
def models(draw: st.DrawFn) -> tuple[fm.Model, float, fm.SolverOptions]:
    """A valid model (every joint's points coincide, every marker on its body) with a short run's settings."""
    gravity = draw(st.sampled_from([(0.0, -9.81), (0.0, 0.0), (3.0, -9.81)]))
    model = fm.Model(gravity=gravity)
    n_beams = draw(st.integers(1, 3))
    ends: list[tuple[str, float, tuple[float, float]]] = []  # (beam, length, end point)
    for i in range(n_beams):
        name = f"beam{i}"
        start = (float(i), 0.0)
        n_seg = draw(st.integers(1, 3))
        points = [start]
        angle = draw(st.floats(-math.pi, math.pi))
        for _ in range(n_seg):
            length = draw(st.floats(0.05, 0.6))
            angle += draw(st.floats(-1.2, 1.2)) if len(points) > 1 else 0.0
            x, y = points[-1]
            points.append((x + length * math.cos(angle), y + length * math.sin(angle)))
        elements = draw(st.integers(n_seg, 2 * n_seg + 3))
        section = fm.circular_section(draw(st.floats(5e-4, 2e-2)))
        material = fm.Material(youngs_modulus=draw(st.floats(1e9, 2.1e11)), density=draw(st.floats(1000.0, 8000.0)))
        beam = model.add_beam(
            name,
            points,
            elements,
            section,
            material,
            damping_beta=draw(st.sampled_from([0.0, 0.0, 1e-4])),
        )
        support = draw(st.sampled_from(["clamp", "pin", "free"]))
        if support == "clamp":
            model.add_clamp(f"{name}_clamp", fm.BeamPoint(name, 0.0))
        elif support == "pin":
            model.add_pin_to_ground(f"{name}_pin", fm.BeamPoint(name, 0.0))
        ends.append((name, beam.length, points[-1]))
    for k in range(draw(st.integers(0, 2))):
        beam, length, end = ends[k % len(ends)]
        body = f"body{k}"
        mass = draw(st.floats(1e-3, 0.5))
        model.add_rigid_body(body, mass, mass * draw(st.floats(1e-5, 1e-2)), end, angle=draw(st.floats(-3.0, 3.0)))
        joint = draw(st.sampled_from(["weld", "revolute"]))
        (model.add_weld if joint == "weld" else model.add_revolute)(
            f"{body}_{joint}", fm.BeamPoint(beam, length), fm.BodyPoint(body)
        )
    for k in range(draw(st.integers(0, 2))):
        beam, length, _ = ends[draw(st.integers(0, len(ends) - 1))]
        s = draw(st.floats(0.0, 1.0)) * length
        anchor = fm.Ground(model.beams[beam].position(s))
        stiffness, damping = draw(st.floats(1.0, 1e4)), draw(st.sampled_from([0.0, 0.5]))
        if draw(st.booleans()):
            model.add_spring(f"spring{k}", fm.BeamPoint(beam, s), anchor, stiffness, damping=damping, rest_length=0.0)
        else:
            model.add_torsion_spring(f"spring{k}", fm.BeamPoint(beam, s), anchor, stiffness * 1e-3, damping=damping)
    if draw(st.booleans()):  # a slider on the ground, optionally driven along its axis
        angle = draw(st.floats(-1.5, 1.5))
        model.add_rigid_body("slider", 0.2, 1e-3, (-1.0, -1.0), angle=angle)
        model.add_prismatic("rail", fm.Ground((-1.0, -1.0)), fm.BodyPoint("slider"), axis_angle=angle)
        if draw(st.booleans()):
            model.add_prescribed_motion(
                "drive", "slider", x=fm.Harmonic(amplitude=0.01, frequency=draw(st.floats(0.5, 20.0)), offset=-1.0)
            )
    for k in range(draw(st.integers(0, 3))):
        beam, length, _ = ends[draw(st.integers(0, len(ends) - 1))]
        where = fm.BeamPoint(beam, draw(st.floats(0.0, 1.0)) * length)
        kind = draw(st.sampled_from(["force", "moment", "distributed"]))
        if kind == "force":
            model.add_force(
                f"load{k}",
                where,
                (draw(st.floats(-2.0, 2.0)), draw(st.floats(-2.0, 2.0))),
                follower=draw(st.booleans()),
                function=draw(st.sampled_from([None, fm.Harmonic(amplitude=1.0, frequency=5.0)])),
            )
        elif kind == "moment":
            model.add_moment(f"load{k}", where, draw(st.floats(-0.05, 0.05)))
        else:
            model.add_distributed_load(f"load{k}", beam, (0.0, draw(st.floats(-5.0, 5.0))))
    for k in range(draw(st.integers(0, 3))):
        beam, length, _ = ends[draw(st.integers(0, len(ends) - 1))]
        s = draw(st.floats(0.0, 1.0)) * length
        kind = draw(st.sampled_from(["position", "velocity", "acceleration", "strain", "stress"]))
        if kind == "strain":
            model.add_strain_sensor(f"sensor{k}", beam, s)
        elif kind == "stress":
            model.add_stress_sensor(f"sensor{k}", beam, s, draw(st.sampled_from(["top", "bottom"])))
        else:
            model.add_sensor(f"sensor{k}", kind, fm.BeamPoint(beam, s))  # type: ignore[arg-type]
    options = fm.SolverOptions(
        dt=draw(st.sampled_from([2e-4, 1e-3, 5e-3])),
        rho_inf=draw(st.sampled_from([0.5, 0.9, 1.0])),
        output_interval=draw(st.sampled_from([None, 5e-3])),
    )
    return model, draw(st.sampled_from([0.02, 0.1, 0.5])), options


@settings(max_examples=300)
@given(models())
def test_random_valid_models_simulate_or_fail_clearly(case: tuple[fm.Model, float, fm.SolverOptions]) -> None:
    model, t_end, options = case
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", fm.QualityWarning)
            result = model.simulate(t_end, options)
    except fm.InternalError as e:  # a bug, never acceptable
        raise AssertionError(f"internal error: {e}") from e
    except (fm.ModelError, fm.OptionsError) as e:
        tally(TARGET, f"refused: {type(e).__name__}", WHAT)
        return
    except fm.SolverError as e:
        partial = e.results  # type: ignore[attr-defined]
        assert len(partial.t) >= 1 and np.all(np.isfinite(partial.t))
        tally(TARGET, "failed with SolverError, partial results kept", WHAT)
        return
    assert result.t[-1] == t_end or math.isclose(result.t[-1], t_end, rel_tol=1e-9)
    for name, values in {"q": result.q, "v": result.v, "a": result.a, "lambda": result.lam, **result.sensors}.items():
        assert values is not None and np.all(np.isfinite(values)), f"{name} holds NaN or inf in a completed run"
    drift = energy_drift(result)
    violation = float(result.constraint_violation.max())
    trustworthy = (
        accepted_energy_drift(drift, options.rho_inf) and violation <= 100 * options.newton.constraint_tolerance
    )
    if trustworthy:
        tally(TARGET, "completed, energy and constraints checked", WHAT)
    else:
        assert result.warnings and result.status == "completed_with_warnings", (
            f"silent wrong answer: energy drift {drift:.3e}, constraint residual {violation:.3e}, no warning"
        )
        assert len(caught) == len(result.warnings)
        tally(TARGET, "completed with a quality warning", WHAT)
