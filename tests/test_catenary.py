"""The overhead contact line (``Model.add_catenary``, ``[catenary.NAME]``): its droppers' lengths found so that the
whole line hangs with the contact wire at its designed heights, the line starting in that equilibrium at rest, and
the errors a designer meets (SI units)."""

from __future__ import annotations

from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.io.model_file import ModelFileError, load_model_file

EXAMPLE = Path(__file__).parent.parent / "examples" / "catenary" / "catenary.toml"
POSITIONS = [5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]


def wire(tension: float, line_mass: float, bending_stiffness: float, e: float, area: float, d: float) -> fm.Wire:
    """A wire of tension T [N], line mass [kg/m], EI [N·m²], E [Pa], area [m²] and diameter d [m]."""
    section = fm.Section(area, bending_stiffness / e, d / 2, -d / 2)
    return fm.Wire(tension, section, fm.Material(youngs_modulus=e, density=line_mass / area))


def reference_line(
    model: fm.Model,
    spans: int = 10,
    presag: float = 0.055,
    positions: list[float] = POSITIONS,
    name: str = "line",
    steady_arm: fm.Support | None = None,
    elements_per_interval: int = 8,
    clamp_element_length: float | None = 0.05,
    evaluation_spans: list[int] | None = None,
) -> None:
    """The example's line, declared through the API."""
    model.add_catenary(
        name,
        spans=spans,
        span_length=60.0,
        encumbrance=1.2,
        presag=presag,
        contact_wire=wire(20e3, 1.35, 195.0, 1.2e11, 1.5e-4, 0.0132),
        messenger=wire(16e3, 1.07, 131.7, 1.0e11, 1.2e-4, 0.0126),
        droppers=fm.Droppers(positions, 1e5),
        steady_arm=steady_arm,
        elements_per_interval=elements_per_interval,
        clamp_element_length=clamp_element_length,
        evaluation_spans=evaluation_spans,
    )


def test_the_model_file_declares_the_line_the_api_does() -> None:
    """``[catenary.line]`` of examples/catenary, its wires naming section and material tables, is the API's line."""
    api = fm.Model()
    reference_line(api)
    file = load_model_file(EXAMPLE).build()
    (a,), (b,) = api.to_spec()["catenaries"], file.to_spec()["catenaries"]
    assert a.keys() == b.keys()
    for key in a:
        if isinstance(a[key], dict):
            for k in a[key]:
                assert a[key][k] == pytest.approx(b[key][k], rel=1e-5), f"{key}.{k}"
        else:
            assert a[key] == pytest.approx(b[key]), key
    assert set(file.beams) == {"line.contact_wire", "line.messenger"}


def test_the_line_hangs_with_its_contact_wire_at_the_designed_heights() -> None:
    """The whole line's static equilibrium under gravity has the contact wire at the supports' height less the
    pre-sag parabola 4·55 mm·ξ(1 − ξ), to 1e-6 m at every dropper (the issue's target: 1 mm); the droppers are
    shortest at mid-span; the dropper lengths, rest lengths and forces are reported; a static solve from the start
    the line was given moves it by less than 1e-6 m."""
    model = fm.Model()
    reference_line(model)
    (line,) = model.assemble().catenaries
    assert line["height_error"] < 1e-6
    droppers = line["droppers"]
    assert len(droppers) == 90
    span = droppers[36:45]  # span 5
    lengths = [d["length"] for d in span]
    assert np.argmin(lengths) == 4 and lengths[0] > lengths[4] + 0.3
    for d in droppers:
        assert d["force"] > 0.0 and d["length"] - d["rest_length"] == pytest.approx(d["force"] / 1e5, rel=1e-9)
    model.add_sensor("mid", "position", fm.BeamPoint("line.contact_wire", 270.0))
    settled = model.solve_static()
    assert settled.sensors["mid_y"] == pytest.approx(-0.055, abs=1e-6)
    assert settled.newton_iterations <= 2


def test_the_line_starts_at_rest_in_its_equilibrium() -> None:
    """Released at t = 0 without a static solve, the line stays where it hangs: after 0.2 s the contact wire at
    mid-span has moved by less than 1e-6 m (its start is the equilibrium, not a straight wire falling)."""
    model = fm.Model()
    reference_line(model, spans=3)
    model.add_sensor("mid", "position", fm.BeamPoint("line.contact_wire", 90.0))
    run = model.simulate(0.2, fm.SolverOptions(dt=2e-3, output_interval=0.02))
    assert np.ptp(run.sensors["mid_y"]) < 1e-6
    assert run.sensors["mid_y"][0] == pytest.approx(-0.055, abs=1e-6)


def test_a_line_that_droppers_cannot_hold_is_named_with_its_field(tmp_path: Path) -> None:
    """A pre-sag the droppers would have to push to hold, a dropper outside its span and a negative stiffness are
    refused, naming the catenary's field (and the file's line)."""
    model = fm.Model()
    with pytest.raises(fm.ModelError, match=r"droppers.positions\[9\].*inside the span"):
        reference_line(model, spans=2, positions=[*POSITIONS, 61.0], name="bad")
    steep = fm.Model()
    reference_line(steep, spans=2, presag=2.0, name="steep")
    with pytest.raises(fm.ModelError, match="would have to push"):
        steep.assemble()
    text = EXAMPLE.read_text().replace('stiffness = "100 kN/m"', 'stiffness = "-100 kN/m"')
    path = tmp_path / "line.toml"
    path.write_text(text)
    with pytest.raises(ModelFileError, match=r"line \d+, field 'catenary.line.droppers.stiffness'"):
        load_model_file(path).build()


def test_waves_run_along_the_tensioned_contact_wire_at_the_string_speed_with_the_bending_correction() -> None:
    """The reference contact wire (T = 20 kN, 1.35 kg/m, EI = 195 N·m²), 150 m of it in 300 elements, its end driven
    up and down at 20 Hz: the zero crossings reach 60 m later than 30 m by Δx/c_p, c_p = √(T/ρA + EI k²/ρA) with
    ω = c_p k, 122.34 m/s, against the string's √(T/ρA) = 121.72 m/s. Measured between t = 0.8 and 1.6 s (the wave
    is steady there, its reflection not back yet) at dt = 2.5e-4 s, ρ∞ = 1, whose phase error (ωh)²/12 is 8e-5:
    within 2e-4 of c_p, resolving the bending correction (0.5 %) to a tenth of itself."""
    tension, line_mass, ei, e, area = 20e3, 1.35, 195.0, 1.2e11, 1.5e-4
    length, f, amplitude = 150.0, 20.0, 1e-3
    model = fm.Model(gravity=(0.0, 0.0))
    section = fm.Section(area, ei / e, 0.0066, -0.0066)
    copper = fm.Material(youngs_modulus=e, density=line_mass / area)
    model.add_beam("w", [(0, 0), (length, 0)], 300, section, copper, prestrain=tension / (e * area))
    omega = 2 * np.pi * f
    drive = fm.Expression(f"{amplitude}*sin({omega}*t)*if(t < 0.25, 0.5 - 0.5*cos(pi*t/0.25), 1)")
    model.add_prescribed_node("drive", "w", 0, "y", drive)
    model.add_prescribed_node("hold", "w", 0, "x", fm.Constant(0.0))
    model.add_pin_to_ground("far", fm.BeamPoint("w", length))
    for x in (30, 60):
        model.add_sensor(f"at{x}", "position", fm.BeamPoint("w", float(x)))
    dt = 2.5e-4
    run = model.simulate(1.6, fm.SolverOptions(dt=dt, output_interval=dt, rho_inf=1.0))

    def rising_zeros(y: np.ndarray) -> np.ndarray:
        i = np.flatnonzero((y[:-1] <= 0) & (y[1:] > 0) & (run.t[:-1] >= 0.8))
        return run.t[i] - y[i] * (run.t[i + 1] - run.t[i]) / (y[i + 1] - y[i])

    string = np.sqrt(tension / line_mass)
    k = omega / string
    for _ in range(20):
        k = omega / np.sqrt((tension + ei * k**2) / line_mass)
    phase = omega / k
    near, far = rising_zeros(run.sensors["at30_y"]), rising_zeros(run.sensors["at60_y"])
    delays = [t - near[np.argmin(np.abs(near - (t - 30.0 / phase)))] for t in far]
    measured = 30.0 / np.median(delays)
    assert measured == pytest.approx(phase, rel=2e-4)
    assert (measured - string) / (phase - string) == pytest.approx(1.0, abs=0.1)


def test_the_static_elasticity_of_a_central_span_is_the_two_wires_string_at_the_droppers() -> None:
    """Uplift per newton of a 100 N static force on the contact wire along the central span of five, the steady arms
    stiff (1e8 N/m): at the droppers it is the string estimate of both wires pulled up together,
    x(L − x)/(L(T_c + T_m)), within 3 % (the wires' bending and the droppers' stretch apart); it dips at a dropper
    below the points between it and its neighbours, and vanishes at the support."""
    x0, span = 120.0, 60.0

    def uplift(x: float) -> float:
        heights = []
        for force in (0.0, 100.0):
            model = fm.Model()
            reference_line(model, spans=5, steady_arm=fm.Support(stiffness=1e8))
            model.add_force("lift", fm.BeamPoint("line.contact_wire", x), (0.0, force))
            model.add_sensor("at", "position", fm.BeamPoint("line.contact_wire", x))
            heights.append(model.solve_static().sensors["at_y"])
        return (heights[1] - heights[0]) / 100.0

    for d in (5.0, 17.0, 30.0):
        string = d * (span - d) / (span * 36e3)
        assert uplift(x0 + d) == pytest.approx(string, rel=0.03), d
    middle = uplift(x0 + 30.0)
    assert middle < uplift(x0 + 26.75) and middle < uplift(x0 + 33.25)
    assert abs(uplift(x0)) < 1e-3 * middle
