"""Fatigue through the Python API: rainflow against ASTM E1049-85 and the independent ``rainflow`` package, residue
policies, streaming, mean-stress corrections, Miner damage by hand, the whole-beam assessment and the CLI."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from collections import Counter
from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
import rainflow
from flexmbd.cli import app
from flexmbd.examples import seed_model
from flexmbd.post import fatigue
from typer.testing import CliRunner


def _multiset(ranges, means, counts) -> Counter:
    """Total count per (range, mean), rounded to 1e-9 (the values are sums/differences of the samples)."""
    out: Counter = Counter()
    for r, m, c in zip(ranges, means, counts, strict=True):
        out[(round(r, 9), round(m, 9))] += c
    return Counter({k: v for k, v in out.items() if v})


def test_astm_example_history() -> None:
    cycles = fatigue.count_cycles(np.array([-2, 1, -3, 5, -1, 3, -4, 4, -2], dtype=float))
    by_range: Counter = Counter()
    for r, c in zip(cycles.range, cycles.count, strict=True):
        by_range[r] += c
    assert by_range == {3.0: 0.5, 4.0: 1.5, 6.0: 0.5, 8.0: 1.0, 9.0: 0.5}


@pytest.mark.parametrize("seed", range(20))
def test_equals_the_rainflow_package_on_random_signals(seed: int) -> None:
    rng = np.random.default_rng(seed)
    signal = np.cumsum(rng.normal(size=500)) * (1 + seed)
    ours = fatigue.count_cycles(signal)
    theirs = list(rainflow.extract_cycles(signal))
    assert _multiset(ours.range, ours.mean, ours.count) == _multiset(
        [c[0] for c in theirs], [c[1] for c in theirs], [c[2] for c in theirs]
    )


def test_constant_shift_and_scaling() -> None:
    rng = np.random.default_rng(1)
    y = np.cumsum(rng.normal(size=300))
    base = fatigue.count_cycles(y)
    shifted = fatigue.count_cycles(y + 7.5)
    scaled = fatigue.count_cycles(3.0 * y)
    np.testing.assert_allclose(shifted.range, base.range, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(shifted.mean, base.mean + 7.5, rtol=1e-12)
    np.testing.assert_allclose(scaled.range, 3.0 * base.range, rtol=1e-12)


def test_streaming_equals_one_shot() -> None:
    rng = np.random.default_rng(2)
    y = np.cumsum(rng.normal(size=2000))
    counter = fatigue.RainflowCounter()
    cuts = np.sort(rng.choice(np.arange(1, len(y)), size=17, replace=False))
    for chunk in np.split(y, cuts):
        counter.push(chunk)
    streamed, one_shot = counter.finish(), fatigue.count_cycles(y)
    for name in ("range", "mean", "count", "start_index", "end_index"):
        np.testing.assert_array_equal(getattr(streamed, name), getattr(one_shot, name))


@pytest.mark.parametrize("seed", range(5))
def test_repeat_is_twice_the_history_minus_once(seed: int) -> None:
    rng = np.random.default_rng(seed)
    y = np.round(np.cumsum(rng.normal(size=200)), 3)
    rep = fatigue.count_cycles(y, residue="repeat")
    twice = fatigue.count_cycles(np.concatenate([y, y]))
    once = fatigue.count_cycles(y)
    expected = _multiset(twice.range, twice.mean, twice.count)
    expected.subtract(_multiset(once.range, once.mean, once.count))
    assert _multiset(rep.range, rep.mean, rep.count) == Counter({k: v for k, v in expected.items() if v})


def test_short_histories_and_a_single_load_unload() -> None:
    assert len(fatigue.count_cycles(np.array([]))) == 0
    assert len(fatigue.count_cycles(np.array([1.0]))) == 0
    two = fatigue.count_cycles(np.array([0.0, 2.0]))
    assert list(two.range) == [2.0] and list(two.count) == [0.5]
    unload = fatigue.count_cycles(np.array([0.0, 1.0, 0.0]))
    assert sorted(unload.count) == [0.5, 0.5] and set(unload.range) == {1.0}
    repeated = fatigue.count_cycles(np.array([0.0, 1.0, 0.0]), residue="repeat")
    assert list(repeated.range) == [1.0] and list(repeated.count) == [1.0]


def test_non_finite_sample_names_its_index() -> None:
    with pytest.raises(fatigue.FatigueInputError, match="7"):
        fatigue.count_cycles(np.array([0, 1, 0, 1, 0, 1, 0, np.nan, 1.0]))


@pytest.mark.parametrize(
    "correction",
    [
        fatigue.MeanStress(),
        fatigue.MeanStress.goodman(1e9),
        fatigue.MeanStress.gerber(1e9),
        fatigue.MeanStress.soderberg(5e8),
        fatigue.MeanStress.morrow(1.2e9),
        fatigue.MeanStress.swt(),
        fatigue.MeanStress.walker(0.6),
    ],
)
def test_fully_reversed_sine_is_unchanged_by_every_correction(correction: fatigue.MeanStress) -> None:
    sine = 100e6 * np.sin(np.linspace(0, 20 * math.pi, 2001))
    cycles = fatigue.count_cycles(sine, residue="repeat")  # the run repeats: ten closed ±100 MPa cycles
    assert np.allclose(cycles.mean, 0.0, atol=1e-6) and np.allclose(cycles.range, 200e6, rtol=1e-12)
    equivalent = correction.equivalent_range(cycles.range, cycles.mean)
    np.testing.assert_allclose(equivalent, cycles.range, rtol=1e-9)


def test_miner_sum_by_hand_on_a_two_slope_curve() -> None:
    # Δσ = 100 MPa at 1e6 cycles, m = 3 above the knee at 1e7 cycles, m = 5 below it
    curve = fatigue.SNCurve.piecewise(100e6, 1e6, [3.0, 5.0], [1e7])
    knee_range = 100e6 * (1e6 / 1e7) ** (1 / 3)
    cycles = fatigue.Cycles(
        range=np.array([200e6, 30e6, 100e6]),
        mean=np.zeros(3),
        count=np.array([1.0, 0.5, 2.0]),
        start_index=np.zeros(3, dtype=np.uint64),
        end_index=np.zeros(3, dtype=np.uint64),
    )
    # 30 MPa lies below the knee range (46.4 MPa): on the m = 5 segment
    n = [1e6 * (100e6 / 200e6) ** 3, 1e7 * (knee_range / 30e6) ** 5, 1e6]
    expected = 1.0 / n[0] + 0.5 / n[1] + 2.0 / n[2]
    damage = fatigue.miner_damage(cycles, curve)
    assert damage.total == pytest.approx(expected, rel=1e-12)
    assert damage.life_repeats == pytest.approx(1 / expected, rel=1e-12)
    assert fatigue.damage_equivalent_range(cycles, 3.0, 1e6) == pytest.approx(
        ((200e6**3 + 0.5 * 30e6**3 + 2 * 100e6**3) / 1e6) ** (1 / 3), rel=1e-12
    )


def _seed_run(tmp_path, t_end: float = 0.3):
    model = seed_model(8)
    path = tmp_path / "seed.h5"
    result = model.simulate(t_end, fm.SolverOptions(dt=1e-4, output_interval=1e-3), results_file=path)
    return result, path


def test_beam_assessment_finds_the_root_and_matches_a_single_point(tmp_path) -> None:
    result, _ = _seed_run(tmp_path)
    curve = fatigue.SNCurve.eurocode3(71e6)
    beam = fatigue.assess_beam(result, "FB", curve)
    damage, s, element, fibre = beam.worst
    # the clamped root carries the largest bending moment of the swinging cantilever
    assert element == 0 and s < 0.02 and damage > 0
    single = fatigue.miner_damage(fatigue.count_cycles(result.fibre_stress("FB", s, fibre), residue="repeat"), curve)
    assert single.total == pytest.approx(damage, rel=1e-12)
    assert beam.damage.shape == (8 * 5, 2)
    summary = beam.to_dict()
    assert (summary["worst_damage_per_repeat"], summary["arc_length"], summary["fibre"]) == (damage, s, fibre)
    assert summary["life_repeats"] == 1.0 / damage and summary["life_hours"] == beam.life_hours


def test_beam_summary_has_no_life_without_damage(tmp_path) -> None:
    result, _ = _seed_run(tmp_path, t_end=0.05)
    beam = fatigue.assess_beam(result, "FB", fatigue.SNCurve.eurocode3(71e6).with_cutoff(1e12))
    summary = beam.to_dict()
    assert summary["worst_damage_per_repeat"] == 0.0
    assert summary["life_repeats"] is None and summary["life_hours"] is None
    json.dumps(summary, allow_nan=False)


def test_cli_writes_a_table_and_a_json_summary(tmp_path) -> None:
    _, path = _seed_run(tmp_path)
    out = tmp_path / "fatigue.json"
    run = CliRunner().invoke(app, ["fatigue", str(path), "--sn", "eurocode3:71e6", "--json", str(out)])
    assert run.exit_code == 0, run.output
    summary = json.loads(out.read_text())
    assert summary["units"].startswith("SI") and summary["beams"]["FB"]["element"] == 0
    assert summary["stress_method"] == "equilibrium" == summary["beams"]["FB"]["stress_method"]
    bad = CliRunner().invoke(app, ["fatigue", str(path), "--sn", "eurocode3:-5"])
    assert bad.exit_code == 2 and "--sn" in bad.output and "Traceback" not in bad.output
    curvature = tmp_path / "curvature.json"
    args = ["fatigue", str(path), "--sn", "eurocode3:71e6", "--stress-method", "curvature", "--json", str(curvature)]
    assert CliRunner().invoke(app, args).exit_code == 0
    by_curvature = json.loads(curvature.read_text())["beams"]["FB"]
    assert by_curvature["stress_method"] == "curvature"
    assert by_curvature["worst_damage_per_repeat"] != summary["beams"]["FB"]["worst_damage_per_repeat"]
    unknown = CliRunner().invoke(app, ["fatigue", str(path), "--sn", "eurocode3:71e6", "--stress-method", "beam"])
    assert unknown.exit_code == 2 and "--stress-method" in unknown.output and "Traceback" not in unknown.output


# --- regression tests of input handling ------------------------------------------------------------------------
@pytest.fixture(scope="module")
def short_run(tmp_path_factory) -> Path:
    """A results file of the seed example over 0.1 s (steel, E = 207 GPa)."""
    path = tmp_path_factory.mktemp("fatigue") / "seed.h5"
    seed_model(8).simulate(0.1, fm.SolverOptions(dt=1e-4, output_interval=1e-3), results_file=path)
    return path


def _fatigue_cli(*args: str):
    return CliRunner().invoke(app, ["fatigue", *args])


def test_sn_parameters_without_units_gave_a_huge_damage_without_warning(short_run, tmp_path) -> None:
    """`--sn basquin:900,-0.09` (meant in MPa) gave a damage of 3.7e60 with exit 0 and no word of warning, and
    `--sn "basquin:900 MPa,-0.09"` was refused although model files accept units."""
    with_unit = fatigue.parse_sn_curve("basquin:900 MPa,-0.09")
    assert with_unit.range_at(2e6) == pytest.approx(fatigue.SNCurve.basquin(900e6, -0.09).range_at(2e6), rel=1e-12)
    assert fatigue.parse_sn_curve("eurocode3:71 N/mm^2;cutoff=30 MPa").range_at(2e6) == pytest.approx(71e6)
    assert fatigue.parse_mean_stress("goodman:1.2 GPa") == fatigue.MeanStress.goodman(1.2e9)
    out = tmp_path / "summary.json"
    run = _fatigue_cli(str(short_run), "--sn", "basquin:900,-0.09", "--mean-stress", "none", "--json", str(out))
    assert run.exit_code == 0, run.output
    assert "warning" in run.stderr and "458.2 Pa" in run.stderr and "MPa" in run.stderr
    warnings = json.loads(out.read_text())["beams"]["FB"]["warnings"]
    assert len(warnings) == 1 and "2e6 cycles" in warnings[0]
    good = _fatigue_cli(str(short_run), "--sn", "basquin:900 MPa,-0.09", "--json", str(out))
    assert good.exit_code == 0 and "warning" not in good.stderr, good.output
    assert json.loads(out.read_text())["beams"]["FB"]["warnings"] == []
    assert fatigue.plausibility_warnings(with_unit, fatigue.MeanStress.goodman(1200.0), 2.07e11)[0].startswith(
        "the goodman ultimate strength is 1200 Pa"
    )


@pytest.mark.parametrize(
    ("option", "text", "expected"),
    [
        ("--mean-stress", "goodman:0", "ultimate strength = 0"),
        ("--mean-stress", "goodman:nan", "'nan'; expected a number in Pa"),
        ("--mean-stress", "walker:5", "0 <= gamma <= 1"),
        ("--mean-stress", "goodman", "needs its ultimate strength"),
        ("--mean-stress", "gerber:-3 MPa", "ultimate strength = -3000000"),
        ("--mean-stress", "swt:2", "takes no value"),
        ("--mean-stress", "goodman:1200 m", "not a unit of pressure"),
        ("--sn", "basquin", "takes 2 value(s)"),
        ("--sn", "eurocode3:nan", "'nan'; expected a number in Pa"),
        ("--sn", "eurocode3:0", "reference stress = 0"),
        ("--sn", "haibach:1,2", "takes 4 value(s)"),
        ("--sn", "eurocode3:71 MPa;limit=2 MPa", "expected a plain number"),
        ("--sn", "eurocode3:71e6;cutof=1", "unknown curve option 'cutof'"),
    ],
)
def test_option_mistakes_were_reported_as_internal_errors(option: str, text: str, expected: str) -> None:
    """Mistakes in --mean-stress and --sn (goodman:0, goodman:nan, walker:5, bare goodman) ended in "internal error,
    please report it" with exit 1 instead of exit 2 naming the mistake and what is allowed."""
    sn = [] if option == "--sn" else ["--sn", "eurocode3:71e6"]
    run = _fatigue_cli("no-such-file.h5", *sn, option, text)
    assert run.exit_code == 2, run.output
    message = " ".join(run.stderr.replace("│", " ").split())
    assert f"{option} '{text}'" in message and expected in message, message
    assert any(allowed in message for allowed in ("e.g.", "expected", "write", "use")), message
    assert "internal error" not in message and isinstance(run.exception, SystemExit)


def test_internal_error_path_of_the_console_script_is_not_taken_for_a_bad_mean_stress(tmp_path) -> None:
    """The console script turned `--mean-stress goodman:0` into "internal error, please report it" (exit 1)."""
    run = subprocess.run(
        [
            str(Path(sys.executable).parent / "flexmbd"),
            "fatigue",
            str(tmp_path / "x.h5"),
            "--sn",
            "eurocode3:71e6",
            "--mean-stress",
            "goodman:0",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 2 and "internal error" not in run.stderr, run.stderr
    assert "ultimate strength = 0" in " ".join(run.stderr.replace("│", " ").split())


def test_check_passed_a_model_file_whose_fatigue_failed_only_after_the_run(tmp_path) -> None:
    """`flexmbd check` passed `[fatigue] mean_stress = "goodman:0"`; the run failed only after the whole
    simulation. Units in [fatigue] strings were refused."""
    seed = (Path(__file__).resolve().parent.parent / "examples" / "seed" / "seed.toml").read_text()
    assert 'sn = "eurocode3:160e6"' in seed and 'mean_stress = "none"' in seed
    bad = tmp_path / "bad.toml"
    bad.write_text(seed.replace('mean_stress = "none"', 'mean_stress = "goodman:0"'))
    run = CliRunner().invoke(app, ["check", str(bad)])
    assert run.exit_code == 2 and "fatigue.mean_stress" in run.output and "goodman:0" in run.output, run.output
    with_units = tmp_path / "units.toml"
    with_units.write_text(
        seed.replace('sn = "eurocode3:160e6"', 'sn = "eurocode3:160 MPa"').replace(
            'mean_stress = "none"', 'mean_stress = "goodman:1.2 GPa"'
        )
    )
    assert CliRunner().invoke(app, ["check", str(with_units)]).exit_code == 0


def test_count_cycles_of_samples_near_the_float_limit_returned_an_infinite_range() -> None:
    """`count_cycles([0, 1e308, -1e308, 0])` returned a range of inf."""
    with pytest.raises(fatigue.FatigueInputError, match=r"sample 1 of the signal is 1e308, beyond ±8\.988e307"):
        fatigue.count_cycles([0, 1e308, -1e308, 0])
    edge = fatigue.count_cycles([0, 8.98e307, -8.98e307, 0], residue="repeat")
    assert np.isfinite(edge.range).all() and np.isfinite(edge.mean).all()


def test_pushing_a_2d_array_raised_a_raw_type_error() -> None:
    """`RainflowCounter().push` of a 2-D array raised numpy's TypeError instead of saying what is needed."""
    counter = fatigue.RainflowCounter()
    for bad, got in ((np.zeros((2, 3)), "shape (2, 3)"), ("abc", "'abc'"), (5.0, "shape ()"), ([[1], [2, 3]], "[[1]")):
        with pytest.raises(fatigue.FatigueInputError, match="a 1-D sequence of finite stresses") as e:
            counter.push(bad)
        assert got in str(e.value)
    counter.push([0.0, 1.0, 0.0])  # the counter is still usable
    assert list(counter.finish("repeat").range) == [1.0]


@pytest.mark.parametrize("correction", [fatigue.MeanStress.goodman(1e9), fatigue.MeanStress.gerber(1e9)])
def test_goodman_with_a_mean_above_the_ultimate_strength_returned_infinity(correction, short_run) -> None:
    """A Goodman or Gerber correction with the mean stress above the ultimate strength returned an infinite range
    (and an infinite damage) silently."""
    with pytest.raises(fatigue.FatigueInputError, match=r"mean stress 1\.5e9 Pa .* ultimate strength 1e9 Pa"):
        correction.equivalent_range([100e6], [1.5e9])
    cycles = fatigue.Cycles(*(np.array(v) for v in ([100e6], [1e9], [1.0], [0], [1])))
    with pytest.raises(fatigue.FatigueInputError, match="fails statically"):
        fatigue.miner_damage(cycles, fatigue.SNCurve.eurocode3(71e6), correction)
    run = _fatigue_cli(str(short_run), "--sn", "eurocode3:71 MPa", "--mean-stress", f"{correction.kind}:1")
    message = " ".join(run.stderr.split())
    assert run.exit_code == 2 and "FB at s = " in message and "ultimate strength 1e0 Pa" in message, run.output


def test_fatigue_input_error_was_not_a_flexmbd_error() -> None:
    """`FatigueInputError` was a plain ValueError, so `except flexmbd.FlexmbdError` missed it."""
    assert issubclass(fatigue.FatigueInputError, fm.FlexmbdError)
    assert issubclass(fatigue.FatigueInputError, ValueError)
    with pytest.raises(fm.FlexmbdError):
        fatigue.SNCurve.eurocode3(-1.0)


def test_cycles_to_failure_refused_floats_and_lists() -> None:
    """`SNCurve.cycles_to_failure(1e8)` raised a raw TypeError: it took only float64 numpy arrays."""
    curve = fatigue.SNCurve.eurocode3(71e6)
    n = curve.cycles_to_failure(71e6)
    assert isinstance(n, float) and n == pytest.approx(2e6, rel=1e-12)
    assert curve.cycles_to_failure([[71e6, 0.0]]).shape == (1, 2)
    with pytest.raises(fatigue.FatigueInputError, match=r"stress range -1 Pa \(element 1"):
        curve.cycles_to_failure([1e8, -1.0])


def test_fully_reversed_smallest_range_was_halved_to_zero() -> None:
    """The equivalent range of a fully reversed cycle of range 5e-324 Pa (and of any range under "none" with a
    mean) came back as 0, because σ_a = Δσ/2 rounds to zero; found by the fuzz tests."""
    tiny = np.array([5e-324, 5e-324])
    for correction in (fatigue.MeanStress(), fatigue.MeanStress.goodman(1e9), fatigue.MeanStress.walker(0.3)):
        np.testing.assert_array_equal(correction.equivalent_range(tiny, np.zeros(2)), tiny)
    np.testing.assert_array_equal(fatigue.MeanStress().equivalent_range(tiny, np.array([1e6, -1e6])), tiny)
    np.testing.assert_array_equal(
        fatigue.MeanStress.walker(0.0).equivalent_range(tiny, np.array([1e6, 0.0])), [2e6, tiny[1]]
    )


def test_reversals_of_a_tiny_amplitude_are_counted():
    """A reversal of amplitude 3.9e-216 Pa, below where a product of differences underflows, is still two half
    cycles of that range."""
    cycles = fatigue.count_cycles([0.0, 3.910822588432614e-216, 0.0], residue="half_cycles")
    assert list(cycles.range) == [3.910822588432614e-216] * 2 and list(cycles.count) == [0.5, 0.5]


def test_a_hysteresis_that_is_not_a_number_raised_a_raw_value_error():
    """``count_cycles(..., hysteresis="abc")`` raised Python's own ValueError from float()."""
    for call in (lambda: fatigue.count_cycles([1.0, 2.0, 1.0], hysteresis="abc"), lambda: fatigue.RainflowCounter([])):
        with pytest.raises(fatigue.FatigueInputError, match=r"hysteresis .*a stress range ≥ 0 \[Pa\] is needed"):
            call()


def test_a_steep_basquin_curve_whose_range_underflows_is_zero_not_nan():
    """basquin:1,-52 has a range of 1 Pa × (2·10⁶)⁻⁵² at 10⁶ cycles, below the smallest float: 0, and its life at
    any range is finite or unlimited, never NaN."""
    curve = fatigue.parse_sn_curve("basquin:1,-52")
    assert curve.range_at(1e6) == 0.0
    assert not math.isnan(curve.cycles_to_failure(1e8))


def test_a_window_assesses_only_its_outputs(tmp_path) -> None:
    """A window from t_start to t_end: the damage is that of the stress history cut to its outputs (counted here
    independently), one repeat is the window, and bounds between outputs take the outputs inside."""
    result, _ = _seed_run(tmp_path)
    curve = fatigue.SNCurve.eurocode3(71e6)
    beam = fatigue.assess_beam(result, "FB", curve, t_start=0.1004, t_end=0.25)
    assert beam.window == pytest.approx((0.101, 0.25), abs=1e-12)
    assert beam.history_duration == pytest.approx(0.149, abs=1e-12)
    damage, s, _, fibre = beam.worst
    inside = (result.t >= 0.101 - 1e-12) & (result.t <= 0.25 + 1e-12)
    history = result.fibre_stress("FB", s, fibre)[inside]
    single = fatigue.miner_damage(fatigue.count_cycles(history, residue="repeat"), curve)
    assert single.total == pytest.approx(damage, rel=1e-12)
    assert beam.life_hours == pytest.approx(0.149 / damage / 3600, rel=1e-12)
    assert beam.to_dict()["window_s"] == list(beam.window)
    whole = fatigue.assess_beam(result, "FB", curve)
    assert whole.window == (0.0, pytest.approx(0.3)) and whole.worst.damage != damage


@pytest.mark.parametrize(
    ("t_start", "t_end", "says"),
    [
        (0.2, 0.1, "t_start = 0.2 s must be less than t_end = 0.1 s"),
        (0.5, None, "t_start = 0.5 s must be less than t_end = 0.3 s"),
        (0.1002, 0.1008, "holds 0 output(s) of the run, which has 301 from 0 to 0.3 s"),
        (math.nan, None, "t_start = nan s: a finite time is needed"),
    ],
)
def test_a_window_without_two_outputs_is_refused(tmp_path, t_start, t_end, says) -> None:
    result, _ = _seed_run(tmp_path)
    with pytest.raises(fatigue.FatigueInputError) as err:
        fatigue.assess_beam(result, "FB", fatigue.SNCurve.eurocode3(71e6), t_start=t_start, t_end=t_end)
    assert says in str(err.value)


def test_cli_assesses_a_window(tmp_path) -> None:
    """``--from``/``--to``: the JSON summary gives the window; a window outside the run exits with code 2."""
    _, path = _seed_run(tmp_path)
    out = tmp_path / "window.json"
    args = ["fatigue", str(path), "--sn", "eurocode3:71e6", "--from", "0.1", "--to", "0.2", "--json", str(out)]
    run = CliRunner().invoke(app, args)
    assert run.exit_code == 0, run.output
    assert json.loads(out.read_text())["beams"]["FB"]["window_s"] == pytest.approx([0.1, 0.2])
    assert "outputs from t = 0.1 s to 0.2 s" in run.output
    bad = CliRunner().invoke(app, ["fatigue", str(path), "--sn", "eurocode3:71e6", "--from", "1"])
    assert bad.exit_code == 2 and "t_start = 1 s must be less than t_end = 0.3 s" in bad.output
    assert "Traceback" not in bad.output


def test_an_sn_curve_is_given_as_a_stress_at_a_number_of_cycles_and_its_slope() -> None:
    """S–N curves could not be entered as a point of the curve (``basquin:300 MPa@1e3,-0.1``), the way data sheets
    give them; the point and the slope now define it: Basquin σ_a = σ_f′(2N)^b through σ_a at N, and the single
    slope Δσ^m N = const through Δσ at N."""
    basquin = fatigue.parse_sn_curve("basquin:300 MPa@1e3,-0.1")
    assert basquin.cycles_to_failure(600e6) == pytest.approx(1e3, rel=1e-12)  # the range of a 300 MPa amplitude
    assert basquin.cycles_to_failure(2 * 300e6 * 2**-0.1) == pytest.approx(2e3, rel=1e-12)  # (2N)^b at twice N
    single = fatigue.parse_sn_curve("range:100 MPa@2e6,3")
    assert single.cycles_to_failure(100e6) == pytest.approx(2e6, rel=1e-12)
    assert single.cycles_to_failure(200e6) == pytest.approx(2e6 / 8, rel=1e-12)
    assert fatigue.parse_sn_curve("range:71 MPa@2e6,3").cycles_to_failure(150e6) == pytest.approx(
        fatigue.SNCurve.eurocode3(71e6).cycles_to_failure(150e6), rel=1e-12
    )  # Eurocode 3's curve above its knee
    with pytest.raises(fatigue.FatigueInputError, match="'eurocode3' takes no point STRESS@CYCLES"):
        fatigue.parse_sn_curve("eurocode3:71 MPa@2e6")


def test_life_is_given_in_the_dutys_own_cycles(tmp_path) -> None:
    """Life was given per "repeat" of the simulated window and in hours, not in the duty's own cycles (strokes);
    with ``cycle`` [s] it is also (1/D)·T/cycle cycles, in the API, the CLI's table and its JSON."""
    result, path = _seed_run(tmp_path)
    beam = fatigue.assess_beam(result, "FB", fatigue.SNCurve.eurocode3(71e6), cycle=0.01)
    assert beam.life_cycles == pytest.approx(beam.life_repeats * beam.history_duration / 0.01, rel=1e-14)
    assert beam.to_dict()["life_cycles"] == beam.life_cycles and beam.to_dict()["cycle_s"] == 0.01
    assert fatigue.assess_beam(result, "FB", fatigue.SNCurve.eurocode3(71e6)).life_cycles is None
    out = tmp_path / "fatigue.json"
    run = CliRunner().invoke(
        app, ["fatigue", str(path), "--sn", "eurocode3:71e6", "--cycle", "0.01", "--json", str(out)]
    )
    assert run.exit_code == 0, run.output
    assert json.loads(out.read_text())["beams"]["FB"]["life_cycles"] == pytest.approx(beam.life_cycles, rel=1e-12)
    with pytest.raises(fatigue.FatigueInputError, match="cycle = 0 s is not allowed"):
        fatigue.assess_beam(result, "FB", fatigue.SNCurve.eurocode3(71e6), cycle=0)
