"""Time functions as real excitations need them: expressions in t and splines through measured data, with exact
first and second derivatives in the core, against the analytic derivatives and against scipy's spline; a signal
read from CSV; the same in model files; and a drive through a spline giving smooth accelerations."""

from __future__ import annotations

from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.io.model_file import load_model_file
from scipy.interpolate import CubicSpline

T = np.linspace(0.013, 1.9, 157)


def test_expressions_have_their_analytic_derivatives() -> None:
    w = 2 * np.pi * 5
    cases = {
        "6*t - 45": (6 * T - 45, 6 + 0 * T, 0 * T),
        "0.01*sin(2*pi*5*t)": (0.01 * np.sin(w * T), 0.01 * w * np.cos(w * T), -0.01 * w**2 * np.sin(w * T)),
        "exp(-t)*t^2": (np.exp(-T) * T**2, np.exp(-T) * (2 * T - T**2), np.exp(-T) * (2 - 4 * T + T**2)),
        "sqrt(1 + t) - log(2 + t)": (
            np.sqrt(1 + T) - np.log(2 + T),
            0.5 / np.sqrt(1 + T) - 1 / (2 + T),
            -0.25 / (1 + T) ** 1.5 + 1 / (2 + T) ** 2,
        ),
        "max(t - 1, 0)^3 + abs(cos(t))": (
            np.maximum(T - 1, 0) ** 3 + np.abs(np.cos(T)),
            3 * np.maximum(T - 1, 0) ** 2 - np.sign(np.cos(T)) * np.sin(T),
            6 * np.maximum(T - 1, 0) - np.sign(np.cos(T)) * np.cos(T),
        ),
        "if(t < 0.2, 375*t^2, 150*t - 15)": (
            np.where(T < 0.2, 375 * T**2, 150 * T - 15),
            np.where(T < 0.2, 750 * T, 150),
            np.where(T < 0.2, 750, 0),
        ),
    }
    for text, expected in cases.items():
        for got, want in zip(fm.Expression(text).evaluate(T), expected, strict=True):
            np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12, err_msg=text)


def test_a_bad_expression_is_refused_with_the_place() -> None:
    with pytest.raises(fm.ModelError, match=r"unknown name 'x'.* at character 3"):
        fm.Expression("6*x").evaluate(0.0)
    model = fm.Model()
    model.add_rigid_body("w", 1.0, 1e-3, (0.0, 0.0))
    model.add_pin_to_ground("axle", fm.BodyPoint("w"))
    with pytest.raises(fm.ModelError, match=r"'drive.theta'.*expression 'sin\(t': expected '\)'"):
        model.add_prescribed_motion("drive", "w", theta=fm.Expression("sin(t"))


def test_the_spline_is_scipy_s_clamped_spline() -> None:
    """Through 12 irregular samples of a measured-looking signal: value, slope and curvature equal scipy's
    CubicSpline with zero end slopes inside, and the end values are held outside."""
    rng = np.random.default_rng(3)
    times = np.cumsum(rng.uniform(0.05, 0.3, 12))
    values = np.sin(3 * times) + 0.1 * rng.normal(size=12)
    reference = CubicSpline(times, values, bc_type="clamped")
    t = np.linspace(times[0], times[-1], 401)
    f, d1, d2 = fm.Spline(times, values).evaluate(t)
    np.testing.assert_allclose(f, reference(t), atol=1e-12)
    np.testing.assert_allclose(d1, reference(t, 1), atol=1e-10)
    np.testing.assert_allclose(d2, reference(t, 2), atol=1e-8)
    outside = fm.Spline(times, values).evaluate([times[0] - 1, times[-1] + 1])
    np.testing.assert_array_equal(outside[0], [values[0], values[-1]])


def test_a_signal_is_read_from_csv(tmp_path: Path) -> None:
    """A header row and a units row (as flexmbd's own sensors.csv has), columns by name; a bad cell is named."""
    path = tmp_path / "signal.csv"
    path.write_text("time,force\ns,N\n0,0\n0.1,2.5\n0.25,1.0\n0.4,0\n", encoding="utf-8")
    spline = fm.Spline.from_csv(path, time="time", value="force")
    assert list(spline.times) == [0.0, 0.1, 0.25, 0.4] and list(spline.values) == [0.0, 2.5, 1.0, 0.0]
    assert fm.Spline.from_csv(path, 0, 1) == spline
    path.write_text("0,0\n0.1,oops\n", encoding="utf-8")
    with pytest.raises(fm.ModelError, match=r"signal.csv, line 2, column 2: 'oops' is not a number"):
        fm.Spline.from_csv(path)
    with pytest.raises(fm.ModelError, match="no column named 'speed'"):
        fm.Spline.from_csv(tmp_path / "signal.csv", value="speed")


def test_a_drive_through_a_spline_has_smooth_accelerations() -> None:
    """A slider driven through 6 position samples: the piecewise-linear table gives accelerations that jump (an
    impulse at each sample), the spline's follow its second derivative."""
    times, positions = [0, 0.1, 0.2, 0.3, 0.4, 0.5], [0, 0.01, 0.03, 0.04, 0.04, 0.04]
    accelerations = {}
    for function in (fm.Tabulated(times, positions), fm.Spline(times, positions)):
        model = fm.Model(gravity=(0.0, 0.0))
        model.add_rigid_body("slider", 1.0, 0.0, (0.0, 0.0))
        model.add_prismatic("guide", fm.Ground((0.0, 0.0)), fm.BodyPoint("slider"))
        model.add_prescribed_motion("drive", "slider", x=function)
        model.add_sensor("s", "acceleration", fm.BodyPoint("slider"))
        result = model.simulate(0.5, fm.SolverOptions(dt=1e-3, rho_inf=0.8, record_state=False))
        accelerations[type(function).__name__] = (result.t, result.sensors["s_ax"])
    t, a = accelerations["Spline"]
    _, _, exact = fm.Spline(times, positions).evaluate(t)
    assert np.abs(a - exact)[t > 0.05].max() < 0.02 * np.abs(exact).max()
    assert np.abs(accelerations["Tabulated"][1]).max() > 5 * np.abs(exact).max()


def test_model_files_take_expressions_and_splines(tmp_path: Path) -> None:
    """A plain string where a time function goes is an expression; `kind = "spline"` tables too."""
    text = (Path(__file__).parents[1] / "examples" / "resonant_cantilever" / "resonant_cantilever.toml").read_text()
    text = text.replace(
        'function = { kind = "harmonic", amplitude = 1.0, frequency = "18.56707 Hz" }',
        'function = "sin(2*pi*18.56707*t)"',
    )
    path = tmp_path / "expression.toml"
    path.write_text(text)
    (load,) = load_model_file(path).build().to_spec()["loads"]
    assert load["function"] == {"kind": "expression", "text": "sin(2*pi*18.56707*t)"}
    spline = 'function = { kind = "spline", times = [0, 0.5, 1], values = [0, 1, 0] }'
    path.write_text(text.replace('function = "sin(2*pi*18.56707*t)"', spline))
    (load,) = load_model_file(path).build().to_spec()["loads"]
    assert load["function"] == {"kind": "spline", "times": [0.0, 0.5, 1.0], "values": [0.0, 1.0, 0.0]}


def slider_driven_by(function: fm.TimeFunction | fm.UserFunction, speed: float = 0.0) -> fm.SimulationResult:
    """A 1 kg slider on a prismatic guide starting at ``speed`` [m/s], its x prescribed by ``function``; its
    acceleration and driving force recorded."""
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_rigid_body("slider", 1.0, 0.0, (0.0, 0.0), velocity=(speed, 0.0, 0.0))
    model.add_prismatic("guide", fm.Ground((0.0, 0.0)), fm.BodyPoint("slider"))
    model.add_prescribed_motion("drive", "slider", x=function)
    model.add_sensor("s", "acceleration", fm.BodyPoint("slider"))
    model.add_reaction_sensor("force", "drive.x")
    return model.simulate(0.5, fm.SolverOptions(dt=1e-3, rho_inf=0.8, record_state=False))


def test_a_python_callable_drives_as_the_expression_it_computes() -> None:
    """x(t) = 0.01 sin(2π·3t) as a Python function, returning (f, f′, f″) or f alone (f′, f″ by five-point
    differences, relative error (ωh)⁴/30 = 3e-10), against the same Expression evaluated exactly in the core: the
    slider's acceleration and the driving force m·ẍ agree exactly, or within 1e-5 of ω²·0.01 (the index-3 start
    turns an error δ in f′(0) into an acceleration error δ/(βh) ≈ 2e-7 at first, which then decays)."""
    w = 2 * np.pi * 3
    exact = slider_driven_by(fm.Expression("0.01*sin(2*pi*3*t)"), 0.01 * w)
    alone = slider_driven_by(lambda t: 0.01 * np.sin(w * t), 0.01 * w)
    full = slider_driven_by(
        lambda t: (0.01 * np.sin(w * t), 0.01 * w * np.cos(w * t), -0.01 * w * w * np.sin(w * t)), 0.01 * w
    )
    scale = 0.01 * w * w
    for result, tolerance in ((full, 1e-12), (alone, 1e-5)):
        assert np.abs(result.sensors["s_ax"] - exact.sensors["s_ax"]).max() < tolerance * scale
        assert np.abs(result.sensors["force_fx"] - exact.sensors["force_fx"]).max() < tolerance * scale
    assert np.abs(exact.sensors["s_ax"] + w * w * 0.01 * np.sin(w * exact.t))[exact.t > 0.05].max() < 0.01 * scale


def test_a_failing_callable_stops_the_run_with_its_own_exception() -> None:
    """The callable's exception ends the run, raised as it is, with the outputs computed before it attached."""

    def breaks(t: float) -> float:
        if t > 0.2:
            raise ZeroDivisionError("the signal ran out")
        return 0.01 * t**2

    with pytest.raises(ZeroDivisionError, match="the signal ran out") as caught:
        slider_driven_by(breaks)
    assert 0.19 < caught.value.results.t[-1] <= 0.2  # type: ignore[attr-defined]
    with pytest.raises(TypeError, match="must return a number f"):
        slider_driven_by(lambda t: "fast")  # type: ignore[arg-type,return-value]


def test_a_model_with_a_callable_cannot_be_rebuilt_from_its_description() -> None:
    model = fm.Model()
    model.add_rigid_body("slider", 1.0, 0.0, (0.0, 0.0))
    model.add_prescribed_motion("drive", "slider", x=lambda t: 0.0)
    with pytest.raises(fm.ModelError, match=r"the Python callable '.*<lambda>' as a time function"):
        fm.Model.from_dict(model.to_dict())
    with pytest.raises(fm.ModelError, match="rate of theta must be a speed whose integral is exact"):
        model.add_motor("spin", "slider", omega=lambda t: 1.0)
