"""Contact against small-deflection beam theory: a cantilever pushed onto a rigid flat at a known gap (the contact
force and the tip deflection, and how the penalty's penetration vanishes as the stiffness grows), a cantilever
pressed by a rigid cylinder (force against deflection, where the contact point lies); the model file and bad
input. The dynamics (friction over a pulley, an impact) are in test_contact_dynamics.py."""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.io.model_file import load_model_file

E, WIDTH, HEIGHT, LENGTH = 2.1e11, 0.02, 0.002, 0.5
EI = E * WIDTH * HEIGHT**3 / 12
STEEL = fm.Material(youngs_modulus=E, density=7850.0)
STRIP = fm.rectangular_section(WIDTH, HEIGHT)


def strip(elements: int = 16) -> fm.Model:
    """A 0.5 m steel strip 20 × 2 mm clamped at s = 0, no gravity."""
    m = fm.Model(gravity=(0.0, 0.0))
    m.add_beam("strip", [(0.0, 0.0), (LENGTH, 0.0)], elements, STRIP, STEEL)
    m.add_clamp("root", fm.BeamPoint("strip", 0.0))
    return m


def flat_contact(stiffness: float, gap: float = 0.005, force: float = 1.0) -> fm.StaticResult:
    """The strip's tip pushed down by ``force`` onto a flat ``gap`` below its lower surface."""
    m = strip()
    m.add_force("push", fm.BeamPoint("strip", LENGTH), (0.0, -force))
    m.add_contact("stop", "strip", fm.Line(fm.Ground((0.0, -HEIGHT / 2 - gap))), stiffness=stiffness)
    return m.solve_static(fm.StaticOptions(load_steps=10))


def test_a_cantilever_pushed_onto_a_flat_meets_the_small_deflection_result() -> None:
    """Tip force F = 1 N would deflect the tip F L³/(3EI) = 14.9 mm; a flat 5 mm below stops it, so the flat takes
    R = F − 3EI g/L³ = 0.664 N at the tip. The penalty lets the tip sink by δ; the beam then touches over δ/θ
    (θ = the tip slope ≈ 3g/(2L)) and R = kδ²/(2θ), so δ = √(2θR/k) falls as k^(−1/2). R within 0.05 % once the
    penetration is below 1e-3 of the gap (the theory's own error, w/L ~ 1 %, enters squared)."""
    gap = 0.005
    expected = 1.0 - 3 * EI * gap / LENGTH**3
    theta = 1.5 * gap / LENGTH
    sinks = []
    for k in (1e8, 1e9, 1e10):
        result = flat_contact(k, gap)
        contact = 1.0 - result.reactions["root"][1]  # the clamp takes the rest of F
        sink = -result.beam_nodes("strip")[-1][1] - gap
        sinks.append(sink)
        assert sink == pytest.approx(math.sqrt(2 * theta * expected / k), rel=0.1)
        if k >= 1e9:
            assert contact == pytest.approx(expected, rel=5e-4)
    order = math.log10(sinks[0] / sinks[-1]) / 2
    assert order == pytest.approx(0.5, abs=0.02)


def test_a_flat_out_of_reach_leaves_the_cantilever_free() -> None:
    """A flat 20 mm below: the tip deflects its free 14.9 mm and the clamp takes all of F."""
    result = flat_contact(1e9, gap=0.02)
    assert result.reactions["root"][1] == pytest.approx(1.0, rel=1e-9)
    assert -result.beam_nodes("strip")[-1][1] == pytest.approx(LENGTH**3 / (3 * EI), rel=2e-3)


def test_a_cantilever_pressed_by_a_rigid_cylinder() -> None:
    """A cylinder of radius 20 mm above s = 0.3 m, lowered 4 mm from touching. Where the strip bends to slope θ the
    cylinder touches it at a − R sin θ (the point whose normal passes through the centre), with the centre line
    lowered by d − R(1 − cos θ); a cantilever under a point load P at a_c deflects there by P a_c³/(3EI). So P from
    the clamp's force and a_c from its moment must agree with both. The contact force is normal to the strip, so it
    has a horizontal part H = Pθ acting at the surface point's height y_s ≈ h/2 − d: M = P a_c − H y_s."""
    a, radius, d = 0.3, 0.02, 0.004
    m = strip(20)
    centre = HEIGHT / 2 + radius
    m.add_rigid_body("roller", mass=0.1, inertia=1e-5, position=(a, centre))
    m.add_prescribed_motion("press", "roller", x=fm.Constant(a), y=fm.Linear(-d, offset=centre), theta=fm.Constant(0.0))
    m.add_contact("touch", "strip", fm.Circle(fm.BodyPoint("roller"), radius), stiffness=1e10)
    result = m.solve_static(fm.StaticOptions(load_steps=4, time=1.0))
    horizontal, force, moment = result.reactions["root"]
    arm = (moment + horizontal * (HEIGHT / 2 - d)) / force
    _, positions = result.centre_line("strip", 40)
    line = positions[0]
    deflection = -np.interp(arm, line[:, 0], line[:, 1])
    assert force == pytest.approx(3 * EI * deflection / arm**3, rel=2e-3)
    slope = force * arm**2 / (2 * EI)
    assert arm == pytest.approx(a - radius * math.sin(slope), abs=2e-5)
    assert deflection == pytest.approx(d - radius * (1 - math.cos(slope)), abs=5e-6)
    assert force == pytest.approx(3 * EI * d / a**3, rel=0.01)


def test_contact_from_a_model_file(tmp_path: Path) -> None:
    """The strip resting on a pin (a 5 mm circle) touching its lower surface at s = a = 0.45 m, as a model file, run
    dynamically under gravity: once settled, the pin props the cantilever, R = w(6L² − 4La + a²)/(8a) for the
    weight w per length (the prop's deflection under R cancels that of the load), and R + F_clamp = wL. (Had the
    pin been below the strip, the strip would hit it at 0.2 m/s: the penalty's period 2π√(ρA/k) = 0.1 ms then wants
    steps well below 1 ms, or error control.)"""
    text = """
title = "strip on a stop"

[material.steel]
youngs_modulus = "210 GPa"
density = 7850

[section.strip]
shape = "rectangular"
width = "20 mm"
height = "2 mm"

[beam.strip]
points = [[0, 0], [0.5, 0]]
elements = 8
material = "steel"
section = "strip"
damping_beta = 1e-3

[joint.root]
type = "clamp"
at = { beam = "strip", arc_length = 0 }

[contact.stop]
beam = "strip"
obstacle = { shape = "circle", at = { ground = [0.45, -0.006] }, radius = "5 mm" }
stiffness = "1e9 N/m^2"
damping = 100

[sensor.stop_state]
type = "contact"
contact = "stop"

[sensor.clamp]
type = "reaction"
joint = "root"

[solver]
t_end = 0.5
dt = 1e-3
"""
    path = tmp_path / "stop.toml"
    path.write_text(text)
    loaded = load_model_file(path)
    result = loaded.simulate(record_state=False)
    weight = 7850 * WIDTH * HEIGHT * LENGTH * 9.81
    normal = result.sensors["stop_state_normal_force"][-1]
    a = result.sensors["stop_state_arc_length"][-1]
    assert a == pytest.approx(0.45, abs=2e-4)
    w = weight / LENGTH
    assert normal == pytest.approx(w * (6 * LENGTH**2 - 4 * LENGTH * a + a**2) / (8 * a), rel=2e-3)
    assert normal + result.sensors["clamp_fy"][-1] == pytest.approx(weight, rel=1e-3)
    assert result.sensors["stop_state_gap"][-1] < 0


def test_bad_contacts_get_clear_errors() -> None:
    m = strip()
    with pytest.raises(fm.ModelError, match="must be a Circle"):
        m.add_contact("c", "strip", fm.Ground((0.0, 0.0)), stiffness=1e9)  # type: ignore[arg-type]
    with pytest.raises(fm.ModelError, match=r"stiffness.*must be a finite number > 0"):
        m.add_contact("d", "strip", fm.Line(fm.Ground((0.0, -0.01))), stiffness=-1.0)
    with pytest.raises(fm.ModelError, match="on the ground or on a rigid body, not on a beam"):
        m.add_contact("on_beam", "strip", fm.Circle(fm.BeamPoint("strip", 0.2), 0.01), stiffness=1e9)
    with pytest.raises(fm.ModelError, match=r"zero.*stiffness"):
        m.add_contact("zero", "strip", fm.Line(fm.Ground((0.0, -0.01))), stiffness=0.0)
    with pytest.raises(fm.ModelError, match="no contact named 'nothing'"):
        m.add_contact_sensor("s", "nothing")
    assert not m.items["contacts"] and not m.items["sensors"], "a refused item is not kept"
    m.solve_static()


def rope_on_drum_model(stiffness: float) -> fm.Model:
    """A slack rope (E = 1e7 Pa, d = 10 mm) clamped at (±1, 0) m over a drum whose top just touches its lower
    surface at mid-span, under its weight."""
    m = fm.Model(gravity=(0.0, -9.81))
    rope = fm.Material(youngs_modulus=1e7, density=1000.0)
    m.add_beam("rope", [(-1.0, 0.0), (1.0, 0.0)], 20, fm.circular_section(0.01), rope)
    m.add_clamp("left", fm.BeamPoint("rope", 0.0))
    m.add_clamp("right", fm.BeamPoint("rope", 2.0))
    m.add_contact("drum", "rope", fm.Circle(fm.Ground((0.0, -0.755)), 0.75), stiffness=stiffness)
    m.add_contact_sensor("on_drum", "drum")
    return m


def rope_on_drum(stiffness: float) -> fm.StaticResult:
    """The rope settled onto the drum."""
    return rope_on_drum_model(stiffness).solve_static()


def test_a_static_result_gives_its_contacts_and_warns_of_a_deep_penetration() -> None:
    """The drum carries the rope's weight less what the clamps hold: the normal force ∫p ds is that vertical load
    over the mean cos θ of the wrap (θ ≤ 0.14 rad, so within 0.3 % and never below it); the contact sensor at the
    equilibrium reads the same; a soft drum that lets the rope sink by most of its half depth (5 mm) is
    a warning that names it."""
    result = rope_on_drum(1e6)
    gap, normal, friction, arc_length = result.contacts["drum"]
    weight = 1000.0 * math.pi * 0.01**2 / 4 * 9.81 * 2.0
    clamps = result.reactions["left"][1] + result.reactions["right"][1]
    assert 1.0 < normal / (weight - clamps) < 1.003
    assert friction == 0.0 and arc_length == pytest.approx(1.0, abs=1e-9)
    assert -5e-4 < gap < 0.0 and result.warnings == []
    assert result.sensors["on_drum_normal_force"] == normal and result.sensors["on_drum_gap"] == gap
    soft = rope_on_drum(1e3)
    assert -soft.contacts["drum"][0] > 5e-4
    (warning,) = soft.warnings
    assert "contact 'drum'" in warning and "raise the stiffness" in warning


def test_the_rope_started_on_the_drum_from_its_static_equilibrium_stays_there() -> None:
    """Statics and dynamics share the contact's law: run from the static equilibrium, the rope on the drum does not
    move (within 1e-12 m over 0.5 s) and the drum keeps carrying what the static result said."""
    model = rope_on_drum_model(1e6)
    rest = model.solve_static()
    with warnings.catch_warnings():
        warnings.simplefilter("error", fm.QualityWarning)
        run = model.simulate(0.5, fm.SolverOptions(dt=1e-3), initial=rest)
    assert run.q is not None and np.max(np.abs(run.q - rest.coordinates)) < 1e-12
    assert run.sensors["on_drum_normal_force"] == pytest.approx(rest.contacts["drum"][1], rel=1e-9)
