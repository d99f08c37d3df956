"""Invalid input raises ModelError/OptionsError naming the item and the parameter; interrupted and failed runs keep
their results."""

from __future__ import annotations

import math
import re
import time
from collections.abc import Callable

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.examples import seed_model

SECTION = fm.circular_section(1e-3)
MATERIAL = fm.Material(youngs_modulus=2.07e11, density=7850.0)


def _model() -> fm.Model:
    """A 1 m beam 'wire' along +x and a rigid body 'block' at its end."""
    model = fm.Model()
    model.add_beam("wire", [(0.0, 0.0), (1.0, 0.0)], 4, SECTION, MATERIAL)
    model.add_rigid_body("block", 0.1, 1e-4, (1.0, 0.0))
    return model


MISSING_BODY_JOINTS: dict[str, Callable[[fm.Model], object]] = {
    "revolute": lambda m: m.add_revolute("hinge", fm.BodyPoint("ghost"), fm.Ground((1.0, 0.0))),
    "weld": lambda m: m.add_weld("hinge", fm.BeamPoint("wire", 1.0), fm.BodyPoint("ghost")),
    "clamp": lambda m: m.add_clamp("hinge", fm.BodyPoint("ghost")),
    "pin_to_ground": lambda m: m.add_pin_to_ground("hinge", fm.BodyPoint("ghost")),
    "clamp of a missing beam": lambda m: m.add_clamp("hinge", fm.BeamPoint("ghost", 0.0)),
    "pin of a missing beam": lambda m: m.add_pin_to_ground("hinge", fm.BeamPoint("ghost", 0.0)),
}


@pytest.mark.parametrize("kind", list(MISSING_BODY_JOINTS))
def test_joint_naming_a_missing_body(kind: str) -> None:
    model = _model()
    with pytest.raises(fm.ModelError) as info:
        MISSING_BODY_JOINTS[kind](model)
    message = str(info.value)
    assert "hinge" in message
    assert "ghost" in message


@pytest.mark.parametrize("elements", [-3, 0])
def test_non_positive_element_count(elements: int) -> None:
    with pytest.raises(fm.ModelError) as info:
        fm.Model().add_beam("wire", [(0.0, 0.0), (1.0, 0.0)], elements, SECTION, MATERIAL)
    message = str(info.value)
    assert "wire" in message
    assert "elements" in message
    assert str(elements) in message


def test_zero_length_beam() -> None:
    with pytest.raises(fm.ModelError) as info:
        fm.Model().add_beam("wire", [(0.3, 0.2), (0.3, 0.2)], 2, SECTION, MATERIAL)
    message = str(info.value)
    assert "wire" in message
    assert "points" in message


@pytest.mark.parametrize("parameter", ["mass", "inertia"])
def test_nan_mass_or_inertia(parameter: str) -> None:
    values = {"mass": 1.0, "inertia": 1.0, parameter: math.nan}
    with pytest.raises(fm.ModelError) as info:
        fm.Model().add_rigid_body("block", values["mass"], values["inertia"], (0.0, 0.0))
    message = str(info.value)
    assert "block" in message
    assert parameter in message


@pytest.mark.parametrize("parameter", ["mass", "inertia"])
def test_negative_mass_or_inertia_is_rejected_when_the_body_is_added(parameter: str) -> None:
    values = {"mass": 1.0, "inertia": 1.0, parameter: -1.0}
    with pytest.raises(fm.ModelError) as info:
        fm.Model().add_rigid_body("block", values["mass"], values["inertia"], (0.0, 0.0))
    message = str(info.value)
    assert "block" in message
    assert parameter in message


@pytest.mark.parametrize(
    "add",
    [
        lambda m: m.add_beam("block", [(0.0, 0.0), (0.0, 1.0)], 2, SECTION, MATERIAL),
        lambda m: m.add_rigid_body("wire", 1.0, 1.0, (0.0, 0.0)),
        lambda m: m.add_sensor("block", "position", fm.BodyPoint("block")),
    ],
    ids=["beam", "rigid body", "sensor"],
)
def test_names_are_unique_within_each_kind_of_item(add: Callable[[fm.Model], object]) -> None:
    """As in the core and in model files (``[beam.NAME]``, ``[sensor.NAME]``): a beam and a body may share a name,
    two beams may not."""
    model = _model()
    add(model)
    with pytest.raises(fm.ModelError) as info:
        add(model)
    assert re.search(r"two .* are named '(block|wire)'; names must be unique", str(info.value))


def test_duplicate_joint_name() -> None:
    model = _model()
    model.add_clamp("fix", fm.BeamPoint("wire", 0.0))
    with pytest.raises(fm.ModelError, match=r"two joints are named 'fix'"):
        model.add_weld("fix", fm.BeamPoint("wire", 1.0), fm.BodyPoint("block"))


@pytest.mark.parametrize("arc_length", [1.5, -0.1])
@pytest.mark.parametrize(
    "use",
    [
        lambda m, s: m.add_clamp("support", fm.BeamPoint("wire", s)),
        lambda m, s: m.add_revolute("support", fm.BeamPoint("wire", s), fm.Ground((0.0, 0.0))),
        lambda m, s: m.add_force("support", fm.BeamPoint("wire", s), (0.0, -1.0)),
    ],
    ids=["clamp", "revolute", "force"],
)
def test_arc_length_outside_the_beam(use: Callable[[fm.Model, float], object], arc_length: float) -> None:
    """The message names the item using the marker ('support'), the beam and the parameter with its range."""
    model = _model()
    with pytest.raises(fm.ModelError) as info:
        use(model, arc_length)
    message = str(info.value)
    assert "arc_length" in message
    assert "wire" in message
    assert "support" in message


def test_revolute_points_must_coincide() -> None:
    model = _model()
    with pytest.raises(fm.ModelError) as info:
        model.add_revolute("hinge", fm.BodyPoint("block", (0.0, 0.25)), fm.Ground((1.0, 0.05)))
    message = str(info.value)
    assert "hinge" in message
    # the body point is at (1.0, 0.25), the ground point at (1.0, 0.05): 0.2 m apart
    distance = re.search(r"([0-9.]+e[+-]?[0-9]+|[0-9]*\.[0-9]+) m apart", message)
    assert distance is not None, message
    assert float(distance.group(1)) == pytest.approx(0.2, rel=1e-3)


@pytest.mark.parametrize(
    ("options", "parameter"),
    [
        (dict(rho_inf=1.5), "rho_inf"),
        (dict(rho_inf=-0.1), "rho_inf"),
        (dict(dt=0.0), "dt"),
        (dict(dt=-1e-3), "dt"),
        (dict(dt=math.nan), "dt"),
    ],
    ids=["rho_inf=1.5", "rho_inf=-0.1", "dt=0", "dt<0", "dt=nan"],
)
def test_invalid_solver_options(options: dict[str, float], parameter: str) -> None:
    with pytest.raises(fm.OptionsError) as info:
        fm.SolverOptions(**options)
    message = str(info.value)
    assert f"'{parameter}'" in message and info.value.option == parameter
    assert f"{options[parameter]:g}".lower() in message.lower()


def test_keyboard_interrupt_keeps_results() -> None:
    """A progress callback raising KeyboardInterrupt after ~0.3 s stops a long run with the results so far."""
    t_end = 1000.0
    start = time.monotonic()
    reported: list[float] = []

    def progress(t: float) -> None:
        reported.append(t)
        if time.monotonic() - start > 0.3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt) as info:
        seed_model(8).simulate(t_end, fm.SolverOptions(dt=1e-3), progress=progress)
    elapsed = time.monotonic() - start
    results = info.value.results  # type: ignore[attr-defined]
    print(f"\n[interrupt] after {elapsed:.2f} s, {len(results.t)} outputs, last t = {results.t[-1]:.4f} s")
    assert elapsed < 5.0
    assert len(results.t) > 1
    assert 0.0 < results.t[-1] < t_end
    assert results.t[-1] >= reported[-1] - 1e-12
    # 10⁶ outputs of the state would exceed the states' budget: they are kept at fewer outputs
    assert results.state_interval is not None and results.q.shape[0] == len(results.state_t) < len(results.t)
    assert np.isin(results.state_t, results.t).all()
    assert len(results.reactions["clamp"]) == len(results.t)


def _unreachable_drive() -> fm.Model:
    """A crank of radius 0.5 m pinned to the ground, its centre driven along x from 0.3 m to 0.8 m in 1 s: beyond
    x = 0.5 m (t = 0.4 s) the constraints have no solution, so the run must stop there."""
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_rigid_body("crank", 1.0, 0.01, (0.3, 0.4))
    model.add_pin_to_ground("pivot", fm.BodyPoint("crank", (-0.3, -0.4)))
    model.add_prescribed_motion(
        "drive", "crank", x=fm.Ramp(start_time=0.0, end_time=1.0, start_value=0.3, end_value=0.8)
    )
    return model


def test_solver_error_keeps_results_and_says_where() -> None:
    min_step = 1e-5
    with pytest.raises(fm.SolverError) as info:
        _unreachable_drive().simulate(1.0, fm.SolverOptions(dt=1e-3, min_step=min_step))
    message = str(info.value)
    results = info.value.results  # type: ignore[attr-defined]
    print(f"\n[solver error] {message}; {len(results.t)} outputs, last t = {results.t[-1]:.6f} s")
    number = r"([-+]?[0-9.]+(?:e[-+]?[0-9]+)?)"
    time_match = re.search(rf"t = {number} s", message)
    step_match = re.search(rf"h = {number} s", message)
    # the criterion that failed, with its value
    criterion_match = re.search(rf"last correction was {number} times the tolerance", message)
    assert time_match and step_match and criterion_match, message
    # the failure is where the drive leaves the crank's reach (x = 0.5 m at t = 0.4 s), not before 0.39 s
    assert 0.39 < results.t[-1] <= 0.4
    assert float(time_match.group(1)) == pytest.approx(results.t[-1], rel=1e-5)
    assert float(step_match.group(1)) >= min_step
    assert float(criterion_match.group(1)) > 1.0
    assert results.q.shape[0] == len(results.t)


def test_solver_statistics_respect_min_step() -> None:
    """The reported smallest step is a step the step control actually used, hence not below min_step."""
    min_step = 1e-5
    with pytest.raises(fm.SolverError) as info:
        _unreachable_drive().simulate(1.0, fm.SolverOptions(dt=1e-3, min_step=min_step))
    stats = info.value.results.stats  # type: ignore[attr-defined]
    print(f"\n[solver stats] {stats}")
    assert stats["smallest_step"] >= min_step


def test_every_flexmbd_exception_is_a_flexmbd_error() -> None:
    """``except flexmbd.FlexmbdError`` missed ModelError, OptionsError and the model-file and fatigue errors."""
    from flexmbd.errors import FatigueInputError, ResultsFileError
    from flexmbd.io.model_file import ModelFileError

    for error, also in (
        (fm.ModelError, ValueError),
        (fm.OptionsError, ValueError),
        (fm.SolverError, RuntimeError),
        (fm.InternalError, RuntimeError),
        (FatigueInputError, ValueError),
        (ModelFileError, ValueError),
        (ResultsFileError, ValueError),
    ):
        assert issubclass(error, fm.FlexmbdError) and issubclass(error, also), error


def test_the_core_error_fields_travel_as_attributes() -> None:
    """The item, parameter, option, time, step size and residual reach Python as attributes, not only as text."""
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_rigid_body("a", 1.0, 0.1, (0.0, 0.0))
    model.add_rigid_body("b", 1.0, 0.1, (1.0, 0.0))
    with pytest.raises(fm.ModelError) as model_error:
        model.add_revolute("pin", fm.BodyPoint("a"), fm.BodyPoint("b"))
    assert (model_error.value.item, model_error.value.parameter) == ("pin", "b")
    with pytest.raises(fm.OptionsError) as options_error:
        _unreachable_drive().simulate(1e6, fm.SolverOptions(dt=1e-6))
    assert options_error.value.option == "output_interval"
    with pytest.raises(fm.SolverError) as solver_error:
        _unreachable_drive().simulate(1.0, fm.SolverOptions(dt=1e-3, min_step=1e-5))
    e = solver_error.value
    assert e.time == pytest.approx(e.results.t[-1]) and 1e-5 <= e.step < 1e-3  # type: ignore[attr-defined]
    stated = re.search(r"at t = ([-+0-9.e]+) s with step size h = ([-+0-9.e]+) s", str(e))
    assert stated and float(stated.group(1)) == pytest.approx(e.time, rel=1e-6)
    assert float(stated.group(2)) == pytest.approx(e.step, rel=1e-3) and math.isfinite(e.residual)


def test_states_that_do_not_fit_the_compiled_system_are_refused() -> None:
    """The compiled system's stress evaluation names the array whose rows do not fit, and the method it does not
    know."""
    import numpy as np

    model = seed_model(2)
    system = model.assemble()
    q = np.atleast_2d(model.solve_static().coordinates)
    lam = np.zeros((1, system.ncon))
    point = (np.array([0]), np.array([0.5]), np.array([0.0]))
    cases = [
        ((q, q, q, np.zeros((1, system.ncon + 1)), np.zeros(1)), "equilibrium", "multipliers: 7 values per row"),
        ((q, q, q, lam, np.zeros(2)), "equilibrium", "2 times need as many rows"),
        ((q, q, q, lam, np.zeros(1)), "balance", "method 'balance': unknown variant `balance`, expected `equilibrium`"),
    ]
    for motion, method, says in cases:
        with pytest.raises(fm.OptionsError, match=re.escape(says)):
            system.section("FB", *point, motion, method, "geometric")
