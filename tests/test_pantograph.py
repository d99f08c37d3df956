"""Pantographs running along a catenary (``Model.add_pantograph``, ``[pantograph.NAME]``) and the EN 50318 statistics
of their contact force (``fm.contact_force_statistics``), against what needs no one else's numbers: a filtered
signal of known content, the static balance of the uplift, and the long-run mean of the contact force (SI units)."""

from __future__ import annotations

import math
from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.io.model_file import load_model_file
from test_catenary import reference_line

PANTOGRAPH = {
    "masses": [7.2, 15.0],
    "stiffnesses": [4200.0, 50.0],
    "dampings": [10.0, 90.0],
    "static_force": 120.0,
}


def test_the_statistics_filter_at_20_hz_without_delay() -> None:
    """F = 100 + 30 sin(2π·2 t) + 20 sin(2π·150 t) N sampled at 2 kHz for 10 s, its point running at 50 m/s: over
    the section 100–400 m the 150 Hz part is gone (a 4th-order Butterworth run both ways attenuates it by (20/150)⁸),
    the 2 Hz part passes unshifted: F_m = 100 N, σ = 30/√2 N, the extremes 100 ± 30 N, each within 1e-3; a force
    10 + 30 sin(2π·2 t) N is lost (≤ 0) for 1/2 − arcsin(1/3)/π = 39.2 % of the time (to a sample
    per crossing, 0.1 %)."""
    t = np.arange(0.0, 10.0, 5e-4)
    force = 100 + 30 * np.sin(2 * np.pi * 2 * t) + 20 * np.sin(2 * np.pi * 150 * t)
    stats = fm.contact_force_statistics(t, force, 50 * t, (100.0, 400.0))
    assert stats.mean == pytest.approx(100.0, rel=1e-3)
    assert stats.std == pytest.approx(30 / math.sqrt(2), rel=1e-3)
    assert stats.max == pytest.approx(130.0, rel=1e-3) and stats.min == pytest.approx(70.0, rel=1e-3)
    assert stats.statistical_max == pytest.approx(stats.mean + 3 * stats.std)
    assert stats.loss_of_contact == 0.0
    lifted = fm.contact_force_statistics(t, 10 + 30 * np.sin(2 * np.pi * 2 * t), 50 * t, (100.0, 400.0))
    assert lifted.loss_of_contact == pytest.approx(100 * (0.5 - math.asin(1 / 3) / math.pi), abs=0.15)
    with pytest.raises(ValueError, match="evaluation section"):
        fm.contact_force_statistics(t, force, 50 * t, (600.0, 700.0))


def pantograph_on_line(speed: float, spans: int = 3) -> fm.Model:
    """The reference pantograph at ``speed`` [m/s] on the reference line of ``spans`` spans, from 10 m."""
    model = fm.Model()
    reference_line(model, spans=spans)
    model.add_pantograph("panto", "line.contact_wire", start=10.0, speed=speed, **PANTOGRAPH)
    model.add_contact_sensor("head", "panto.contact")
    model.add_sensor("frame", "position", fm.BodyPoint("panto.mass.2"))
    return model


def test_the_pantograph_presses_the_wire_with_its_static_force_less_the_base_springs_share() -> None:
    """At rest the head presses the line with F₀ less the base spring's pull k₂Δy as the frame rises by Δy with the
    wire it lifts (0.05 m and 2.5 N on the reference line), to 1e-6."""
    model = pantograph_on_line(0.0)
    start = model.assemble().q0[model.assemble().rigid_bodies["panto.mass.2"] + 1]
    static = model.solve_static()
    rise = static.sensors["frame_y"] - start
    assert rise > 0.02
    assert static.sensors["head_normal_force"] == pytest.approx(120.0 - 50.0 * rise, rel=1e-6)


def test_running_at_250_km_h_the_mean_contact_force_is_the_static_one() -> None:
    """At 250 km/h along three spans the contact force never pulls (≥ 0: a loss of contact is no force), and its
    mean over the middle span is the static contact force of the pantograph standing there, within 2 %: the
    dampers and the springs carry no mean force, and the base spring's share stays what the uplift left."""
    speed = 250 / 3.6
    model = pantograph_on_line(speed)
    static = model.solve_static()
    run = model.simulate((150.0 - 10.0) / speed, fm.SolverOptions(dt=5e-4, output_interval=5e-4), initial=static)
    force, s = run.sensors["head_normal_force"], run.sensors["head_arc_length"]
    assert force.min() >= 0.0
    stats = fm.contact_force_statistics(run.t, force, s, (60.0, 120.0))
    standing = pantograph_on_line(0.0)
    standing.items["pantographs"][0]["start"] = 90.0
    standing._system = None
    assert stats.mean == pytest.approx(standing.solve_static().sensors["head_normal_force"], rel=0.02)


def test_a_model_file_declares_the_pantograph_the_api_does() -> None:
    """examples/catenary's ``[pantograph.panto]`` table, with its units, is the API's pantograph."""
    example = Path(__file__).parent.parent / "examples" / "catenary" / "catenary.toml"
    (file,) = load_model_file(example).build().to_spec()["pantographs"]
    model = fm.Model()
    reference_line(model)
    api = model.add_pantograph("panto", "line.contact_wire", start=30.0, speed=250 / 3.6, **PANTOGRAPH)
    assert file.keys() == api.keys()
    for key, value in api.items():
        assert file[key] == (value if isinstance(value, str) else pytest.approx(value, rel=1e-9)), key


def test_a_three_mass_pantograph_presses_with_its_static_force_less_the_base_springs_share() -> None:
    """A 3-mass chain (head 6 kg on 8 kN/m, upper frame 9 kg on 5 kN/m, lower frame 17 kg on 80 N/m to the base) at
    rest on the reference line: the inner springs carry the uplift through, so the head presses with F₀ less the
    base spring's pull k₃Δy₃ as the lowest mass rises by Δy₃ with the wire, to 1e-6."""
    model = fm.Model()
    reference_line(model, spans=3)
    model.add_pantograph(
        "panto",
        "line.contact_wire",
        start=90.0,
        speed=0.0,
        masses=[6.0, 9.0, 17.0],
        stiffnesses=[8000.0, 5000.0, 80.0],
        dampings=[10.0, 20.0, 70.0],
        static_force=120.0,
    )
    model.add_sensor("lowest", "position", fm.BodyPoint("panto.mass.3"))
    start = model.assemble().q0[model.assemble().rigid_bodies["panto.mass.3"] + 1]
    static = model.solve_static()
    rise = static.sensors["lowest_y"] - start
    assert rise > 0.02
    assert static.sensors["panto.contact_normal_force"] == pytest.approx(120.0 - 80.0 * rise, rel=1e-6)
