"""Property-based fuzzing of the fatigue functions with NaN, ±inf, huge, empty, constant and one-sample inputs and
random text: every generated case must end in the right answer (the independent ``rainflow`` package, closed forms
and invariants) or in a clear ``FatigueInputError``. Each case is tallied in the reliability ledger."""

from __future__ import annotations

import math
from collections import Counter

import flexmbd as fm
import numpy as np
import pytest
import rainflow
import typer
from flexmbd import cli
from flexmbd.io.model_file import FatigueTable
from flexmbd.post import fatigue
from flexmbd.units import PRESSURE, to_si
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import ValidationError
from reliability import tally

pytestmark = pytest.mark.slow  # processes, fuzz cases, studies or examples: the full tier

MAX_SAMPLE = np.finfo(np.float64).max / 2
RESIDUES = ("half_cycles", "repeat", "discard", "return")
SPECIAL = [math.nan, math.inf, -math.inf, 0.0, -0.0, 1e308, -1e308, MAX_SAMPLE, -MAX_SAMPLE, 5e-324, 1e-300]


def _mostly(good: st.SearchStrategy, bad: st.SearchStrategy, odds: int = 6) -> st.SearchStrategy:
    """``good``, and ``bad`` once in ``odds`` draws."""
    return st.integers(1, odds).flatmap(lambda k: bad if k == 1 else good)


samples = st.one_of(
    st.floats(-1e6, 1e6),
    st.integers(-3, 3).map(float),  # plateaus and repeated values
    st.sampled_from(SPECIAL),
    st.floats(),
)
signals = st.one_of(
    st.lists(samples, max_size=60),
    st.lists(st.floats(-1e6, 1e6), max_size=60),
    st.just([]),
    st.builds(lambda v, n: [v] * n, st.floats(-1e3, 1e3), st.integers(1, 10)),  # constant
    st.lists(samples, min_size=1, max_size=1),  # one sample
)


def _clear(e: BaseException, *needles: str) -> str:
    """The message of a clear fatigue error: a FlexmbdError and a ValueError, one paragraph, of bounded length,
    naming what the test expects."""
    assert isinstance(e, fatigue.FatigueInputError) and isinstance(e, fm.FlexmbdError) and isinstance(e, ValueError)
    message = str(e)
    assert "\n" not in message and 0 < len(message) < 1000, message
    for needle in needles:
        assert needle in message, (needle, message)
    return message


def _bad_samples(x: np.ndarray) -> np.ndarray:
    return np.flatnonzero(~(np.abs(x) <= MAX_SAMPLE))


def _multiset(ranges, means, counts) -> Counter:
    out: Counter = Counter()
    for r, m, c in zip(ranges, means, counts, strict=True):
        out[(float(r), float(m))] += float(c)
    return Counter({k: v for k, v in out.items() if v})


def _rainflow_package(x: np.ndarray) -> tuple[Counter, Counter]:
    """All cycles and the closed cycles by the ``rainflow`` package, without its zero-range half cycle of a
    constant signal."""
    with np.errstate(over="ignore"):  # products of huge differences: only their sign is used
        theirs = [c for c in rainflow.extract_cycles(x) if c[0] > 0]
    closed = [c for c in theirs if c[2] == 1.0]
    return (
        _multiset([c[0] for c in theirs], [c[1] for c in theirs], [c[2] for c in theirs]),
        _multiset([c[0] for c in closed], [c[1] for c in closed], [c[2] for c in closed]),
    )


def _turning_point_count(x: np.ndarray) -> int:
    """Turning points of a signal, independently of flexmbd: plateaus collapsed, first and last sample kept."""
    if len(x) == 0:
        return 0
    y = x[np.concatenate(([True], np.diff(x) != 0))]
    if len(y) <= 2:
        return len(y)
    d = np.sign(np.diff(y))
    return 2 + int(np.count_nonzero(d[:-1] * d[1:] < 0))


def _check_cycles(cycles: fatigue.Cycles) -> None:
    assert np.isfinite(cycles.range).all() and (cycles.range >= 0).all()
    assert np.isfinite(cycles.mean).all()
    assert set(np.unique(cycles.count)) <= {0.5, 1.0}


@settings(max_examples=400)
@given(signal=signals, residue=st.sampled_from(RESIDUES))
def test_count_cycles(signal: list[float], residue: str) -> None:
    x = np.array(signal, dtype=np.float64)
    bad = _bad_samples(x)
    what = "signals of ≤ 60 samples with NaN, ±inf, huge, constant, empty and one-sample cases; every residue policy"
    try:
        cycles = fatigue.count_cycles(x, residue=residue)
    except fatigue.FatigueInputError as e:
        assert bad.size, f"a valid signal was refused: {e}"
        _clear(e, f"sample {bad[0]} ")
        tally("fatigue: count_cycles", "clear error", what)
        return
    assert not bad.size
    _check_cycles(cycles)
    ours = _multiset(cycles.range, cycles.mean, cycles.count)
    steps = np.abs(np.diff(x))
    if np.any((steps > 0) & (steps < 1e-150)):
        # the package finds reversals from products of successive differences, which underflow below ~1e-154:
        # such signals are checked by their turning points alone
        if residue == "half_cycles":
            assert 2 * cycles.count.sum() == max(_turning_point_count(x) - 1, 0)
        tally("fatigue: count_cycles", "right answer", what)
        return
    half, full = _rainflow_package(x)
    if residue == "half_cycles":
        assert ours == half
        assert 2 * cycles.count.sum() == max(_turning_point_count(x) - 1, 0)
    elif residue == "discard":
        assert ours == full
    elif residue == "return":
        r = cycles.residue_values
        rest = _multiset(np.abs(np.diff(r)), 0.5 * (r[1:] + r[:-1]), np.full(max(len(r) - 1, 0), 0.5))
        assert ours == full and ours + rest == half
    else:
        twice, once = fatigue.count_cycles(np.concatenate([x, x])), fatigue.count_cycles(x)
        expected = _multiset(twice.range, twice.mean, twice.count)
        expected.subtract(_multiset(once.range, once.mean, once.count))
        assert ours == Counter({k: v for k, v in expected.items() if v}) and (cycles.count == 1.0).all()
    tally("fatigue: count_cycles", "right answer", what)


@settings(max_examples=250)
@given(
    signal=signals,
    cuts=st.lists(st.integers(0, 60), max_size=6),
    hysteresis=st.one_of(st.just(0.0), st.floats(0, 5), st.sampled_from([math.nan, -1.0, math.inf])),
    residue=st.sampled_from(RESIDUES),
)
def test_streaming_equals_batch(signal: list[float], cuts: list[int], hysteresis: float, residue: str) -> None:
    x = np.array(signal, dtype=np.float64)
    what = "the signals above pushed in random chunks, random hysteresis gates; a rejected chunk is left out"
    try:
        counter = fatigue.RainflowCounter(hysteresis)
    except fatigue.FatigueInputError as e:
        assert not (math.isfinite(hysteresis) and hysteresis >= 0)
        _clear(e, "hysteresis")
        tally("fatigue: RainflowCounter streaming vs batch", "clear error", what)
        return
    kept, rejected = [], 0
    for chunk in np.split(x, sorted(min(c, len(x)) for c in cuts)):
        try:
            counter.push(chunk)
            kept.append(chunk)
        except fatigue.FatigueInputError as e:
            assert _bad_samples(chunk).size
            _clear(e, "sample ")
            rejected += 1
    streamed = counter.finish(residue)
    batch = fatigue.count_cycles(np.concatenate(kept) if kept else [], hysteresis=hysteresis, residue=residue)
    for name in ("range", "mean", "count", "start_index", "end_index", "residue_values", "residue_indices"):
        np.testing.assert_array_equal(getattr(streamed, name), getattr(batch, name))
    _check_cycles(streamed)
    outcome = "clear error for a chunk, the rest equal to batch" if rejected else "right answer"
    tally("fatigue: RainflowCounter streaming vs batch", outcome, what)


curve_specs = st.one_of(
    st.tuples(st.just("basquin"), st.floats(1e6, 1e10), st.floats(-0.3, -0.01)),
    st.tuples(st.just("eurocode3"), st.floats(1e6, 1e9)),
    st.tuples(st.just("iiw_steel"), st.floats(1e6, 1e9)),
    st.tuples(st.just("haibach"), st.floats(1e6, 1e9), st.floats(1e4, 1e7), st.floats(1.0, 10.0), st.just(1e8)),
)


def _curve(spec: tuple) -> fatigue.SNCurve:
    return getattr(fatigue.SNCurve, spec[0])(*spec[1:])


ranges_in = st.one_of(st.floats(0, 1e10), st.sampled_from([*SPECIAL, -1.0, 1e-10, 1e200]), st.floats())
stress_inputs = st.one_of(
    ranges_in,
    st.lists(ranges_in, max_size=20),
    st.integers(0, 4).flatmap(lambda n: st.lists(st.lists(ranges_in, min_size=n, max_size=n), max_size=4)),
)


@settings(max_examples=300)
@given(spec=curve_specs, stress=stress_inputs)
def test_cycles_to_failure(spec: tuple, stress) -> None:
    curve = _curve(spec)
    x = np.asarray(stress, dtype=np.float64)
    what = "Basquin, Eurocode 3, IIW and Haibach curves; floats, lists and 2-D lists of ranges with NaN, ±inf, < 0"
    try:
        n = curve.cycles_to_failure(stress)
    except fatigue.FatigueInputError as e:
        assert not (np.isfinite(x) & (x >= 0)).all()
        _clear(e, "stress range")
        tally("fatigue: SNCurve.cycles_to_failure", "clear error", what)
        return
    assert (np.isfinite(x) & (x >= 0)).all()
    if x.ndim == 0:
        assert isinstance(n, float)
    assert np.shape(n) == x.shape
    n = np.asarray(n)
    assert not np.isnan(n).any() and (n >= 0).all() and (n[x == 0] == math.inf).all()
    by_range = n.flat[np.argsort(x, axis=None)]
    assert (by_range[1:] <= by_range[:-1]).all(), "N must not increase with the range"
    if spec[0] == "basquin":  # N = ½ (σ_a/σ′f)^(1/b)
        _, sigma_f, b = spec
        with np.errstate(divide="ignore", over="ignore"):
            exact = 0.5 * (0.5 * x / sigma_f) ** (1.0 / b)
        ok = (x > 0) & (exact > 1e-300) & (exact < 1e300)
        np.testing.assert_allclose(n[ok], exact[ok], rtol=1e-9)
    tally("fatigue: SNCurve.cycles_to_failure", "right answer", what)


KINDS = ("none", "goodman", "gerber", "soderberg", "morrow", "swt", "walker")
STRENGTHS = ("goodman", "gerber", "soderberg", "morrow")
bad_parameters = st.one_of(
    st.none(), st.sampled_from([0.0, -1.0, math.nan, math.inf, -math.inf, 5.0, 1e-300]), st.floats()
)


def _good_parameter(kind: str) -> st.SearchStrategy:
    if kind in STRENGTHS:
        return st.floats(1e6, 2e9)
    return st.floats(0, 1) if kind == "walker" else st.none()


corrections_in = st.sampled_from(KINDS).flatmap(
    lambda kind: st.tuples(st.just(kind), _mostly(_good_parameter(kind), bad_parameters, 4))
)
range_values = _mostly(st.one_of(st.floats(0, 2e9), st.just(0.0)), st.sampled_from([*SPECIAL, -5.0]), 12)
mean_values = _mostly(st.one_of(st.floats(-2e9, 2e9), st.just(0.0)), st.sampled_from(SPECIAL), 12)


def _valid_correction(kind: str, parameter: float | None) -> bool:
    if kind in ("none", "swt"):
        return parameter is None
    if parameter is None or not math.isfinite(parameter):
        return False
    return 0 <= parameter <= 1 if kind == "walker" else parameter > 0


def _expected_equivalent(kind: str, p: float | None, r: float, m: float) -> float:
    """The closed forms, written independently of the crate (amplitude a = r/2, σ_max = m + a)."""
    a, t = 0.5 * r, max(m, 0.0)
    if r == 0:
        return 0.0
    if kind == "none":
        return r
    if kind in ("goodman", "soderberg", "morrow"):
        return r / (1 - t / p)
    if kind == "gerber":
        return r / (1 - (t / p) ** 2)
    gamma = 0.5 if kind == "swt" else p
    smax = m + a
    return 0.0 if smax <= 0 else 2 * smax ** (1 - gamma) * a**gamma


@settings(max_examples=400)
@given(correction_in=corrections_in, pairs=st.lists(st.tuples(range_values, mean_values), min_size=1, max_size=6))
def test_mean_stress_corrections(correction_in: tuple[str, float | None], pairs: list[tuple[float, float]]) -> None:
    kind, parameter = correction_in
    target, what = "fatigue: mean-stress corrections", "every kind with random (also invalid) parameters and pairs"
    try:
        correction = fatigue.MeanStress(kind, parameter)  # type: ignore[arg-type]
    except fatigue.FatigueInputError as e:
        assert not _valid_correction(kind, parameter)
        _clear(e)
        tally(target, "clear error: invalid parameter", what)
        return
    assert _valid_correction(kind, parameter)
    r = np.array([p[0] for p in pairs])
    m = np.array([p[1] for p in pairs])
    invalid = ~(np.isfinite(r) & (r >= 0) & np.isfinite(m))
    static = (kind in ("goodman", "gerber", "soderberg", "morrow")) & (r > 0) & (m >= (parameter or 0))
    try:
        out = correction.equivalent_range(r, m)
    except fatigue.FatigueInputError as e:
        message = _clear(e)
        if invalid.any():
            outcome = "clear error: invalid input"
        elif static.any():
            assert "fails statically" in message
            outcome = "clear error: static failure"
        else:
            assert "overflows" in message and max(r.max(), abs(m).max()) > 1e100, message
            outcome = "clear error: overflow"
        tally(target, outcome, what)
        return
    assert not invalid.any() and not static.any()
    assert np.isfinite(out).all() and (out >= 0).all()
    expected = [_expected_equivalent(kind, parameter, ri, mi) for ri, mi in zip(r, m, strict=True)]
    np.testing.assert_allclose(out, expected, rtol=1e-9, atol=1e-300)
    np.testing.assert_allclose(correction.equivalent_range(r, np.zeros_like(m)), r, rtol=1e-12)  # fully reversed
    try:
        larger = correction.equivalent_range(1.5 * r, m)
    except fatigue.FatigueInputError as e:  # a larger amplitude may only overflow
        _clear(e, "overflows")
    else:
        assert (larger >= out).all(), "the equivalent range must grow with the amplitude"
    tally(target, "right answer", what)


cycle_lists = st.lists(
    st.tuples(
        _mostly(st.floats(0, 1e9), st.sampled_from([0.0, -1.0, math.nan, math.inf, 1e300]), 20),
        _mostly(st.floats(-5e8, 5e8), st.sampled_from([math.nan, 2e9]), 20),
        _mostly(st.one_of(st.sampled_from([0.5, 1.0]), st.floats(0, 10)), st.sampled_from([-1.0, math.inf, 0.0]), 20),
    ),
    max_size=12,
)
corrections = st.sampled_from(
    [fatigue.MeanStress(), fatigue.MeanStress.goodman(1e9), fatigue.MeanStress.gerber(1.2e9), fatigue.MeanStress.swt()]
)


@settings(max_examples=300)
@given(spec=curve_specs, correction=corrections, rows=cycle_lists)
def test_miner_damage(spec: tuple, correction: fatigue.MeanStress, rows: list[tuple[float, float, float]]) -> None:
    target, what = "fatigue: miner_damage", "random curves, corrections and cycles with NaN, ±inf, < 0 and huge ranges"
    curve = _curve(spec)
    r, m, n = (np.array([row[k] for row in rows], dtype=np.float64) for k in range(3))
    cycles = fatigue.Cycles(r, m, n, np.zeros(len(r), np.uint64), np.zeros(len(r), np.uint64))
    try:
        damage = fatigue.miner_damage(cycles, curve, correction)
    except fatigue.FatigueInputError as e:
        message = _clear(e)
        invalid = ~(np.isfinite(r) & (r >= 0) & np.isfinite(m) & np.isfinite(n) & (n >= 0))
        assert invalid.any() or "fails statically" in message or ("overflows" in message and r.max() >= 1e100)
        tally(target, "clear error", what)
        return
    assert np.isfinite(damage.total) and damage.total >= 0 and (damage.per_cycle >= 0).all()
    assert damage.total == pytest.approx(damage.per_cycle.sum(), rel=1e-12, abs=0)
    life = curve.cycles_to_failure(correction.equivalent_range(r, m))
    with np.errstate(divide="ignore", invalid="ignore"):
        expected = np.where(n == 0, 0.0, n / life)
    np.testing.assert_allclose(damage.per_cycle, expected, rtol=1e-12)
    try:
        larger = fatigue.miner_damage(fatigue.Cycles(2 * r, m, n, cycles.start_index, cycles.end_index), curve)
        smaller = fatigue.miner_damage(cycles, curve)
    except fatigue.FatigueInputError as e:
        _clear(e, "overflows")
    else:
        assert larger.total >= smaller.total, "damage must not fall when the amplitudes grow"
    tally(target, "right answer", what)


number_texts = st.one_of(
    st.floats().map(repr),
    st.floats(-1e3, 1e3).map(lambda v: f"{v} MPa"),
    st.sampled_from(
        [
            *("900 MPa", "-0.09", "1e400", "nan", "", "71 N/mm^2", "10 ksi", "1 m", "abc", "2e6", " 5 ", "3", "0.5"),
            *("1e8", "160e6", "2 GPa", "1 MPa^2", "5\nMPa", "1_000", "٣", "1 Pa**99**99", "1e5 kPa"),
        ]
    ),
    st.text(max_size=10),
)


good_stress_texts = st.one_of(
    st.floats(1e7, 1e9).map(repr),
    st.floats(10, 1000).map(lambda v: f"{v:g} MPa"),
    st.sampled_from(["71 N/mm^2", "10 ksi", "0.2 GPa", "160e6", " 90 MPa "]),
)
GOOD_ARGUMENTS = {
    "eurocode3": [good_stress_texts],
    "iiw": [good_stress_texts],
    "basquin": [good_stress_texts, st.floats(-0.3, -0.01).map(repr)],
    "haibach": [good_stress_texts, st.floats(1e4, 1e7).map(repr), st.floats(1, 10).map(repr), st.just("1e8")],
}


@st.composite
def sn_short_forms(draw) -> str:
    """``kind:values;option``, mostly well formed, with a bad value, kind, arity or option now and then."""
    kind = draw(_mostly(st.sampled_from(list(GOOD_ARGUMENTS)), st.sampled_from(["bogus", "", " iiw ", "IIW"])))
    values = [draw(_mostly(good, number_texts)) for good in GOOD_ARGUMENTS.get(kind, [good_stress_texts])]
    values = draw(_mostly(st.just(values), st.lists(number_texts, max_size=5)))
    options = st.sampled_from([";cutoff=30 MPa", ";limit=1e8", ";cutoff=-1", ";limit=2 MPa", ";foo=1", ";"])
    return f"{kind}:{','.join(values)}{draw(_mostly(st.just(''), options, 3))}"


sn_texts = st.one_of(st.text(max_size=40), sn_short_forms())


def _cli_outcome(parse, text: str, option: str):
    """The parsed value, or None after checking the BadParameter message (exit code 2)."""
    try:
        return parse(text)
    except typer.BadParameter as e:
        message = e.message
        assert message.startswith(f"{option} '") or message.startswith(f'{option} "'), message
        assert "\n" not in message and len(message) < 1200, message
        assert isinstance(e.__context__, fatigue.FatigueInputError)
        return None


def _model_file_accepts(**fields: str) -> bool:
    """Whether a model file's [fatigue] table with these fields passes validation."""
    try:
        FatigueTable(beam="FB", **fields)
    except ValidationError:
        return False
    return True


@settings(max_examples=500)
@given(text=sn_texts)
def test_parse_sn_curve(text: str) -> None:
    what = "random text and the short forms with random numbers, units and options, through the CLI and model files"
    curve = _cli_outcome(cli.parse_sn_curve, text, "--sn")
    assert _model_file_accepts(sn=text) == (curve is not None and text != "")
    if curve is None:
        tally("fatigue: parse_sn_curve", "clear error", what)
        return
    kind, _, rest = text.partition(":")
    if kind.strip() in ("eurocode3", "iiw") and ";" not in rest:  # the detail category is the range at 2e6 cycles
        token = rest.strip()
        try:
            expected = float(token)
        except ValueError:
            expected = to_si(token, PRESSURE)
        assert curve.range_at(2e6) == pytest.approx(expected, rel=1e-12)
    # ≥ 0, not > 0: a steep curve's range may round to 0 (basquin:1,-52 gives 1 Pa × (2·10⁶)⁻⁵² < 5e-324 Pa)
    assert 0 <= curve.range_at(1e6) < math.inf and not math.isnan(curve.cycles_to_failure(1e8))
    tally("fatigue: parse_sn_curve", "right answer", what)


good_parameter_texts = {
    **dict.fromkeys(STRENGTHS, st.one_of(st.floats(1e8, 2e9).map(repr), st.sampled_from(["1200 MPa", "1.2 GPa"]))),
    "walker": st.floats(0, 1).map(repr),
}


@st.composite
def mean_stress_short_forms(draw) -> str:
    """``kind:value``, mostly well formed, with a bad kind, value or separator now and then."""
    kind = draw(_mostly(st.sampled_from(KINDS), st.sampled_from(["bogus", "", "Goodman"])))
    good = good_parameter_texts.get(kind)
    if good is None:
        return kind + draw(_mostly(st.just(""), st.sampled_from([":", ":0", ": 1"]), 3))
    return f"{kind}{draw(_mostly(st.just(':'), st.sampled_from(['', ': '])))}{draw(_mostly(good, number_texts))}"


mean_stress_texts = st.one_of(st.text(max_size=30), mean_stress_short_forms())


@settings(max_examples=400)
@given(text=mean_stress_texts)
def test_parse_mean_stress(text: str) -> None:
    what = "random text and kind:value forms with random numbers and units, through the CLI and model files"
    correction = _cli_outcome(cli.parse_mean_stress, text, "--mean-stress")
    assert _model_file_accepts(sn="eurocode3:71e6", mean_stress=text) == (correction is not None and text != "")
    if correction is None:
        tally("fatigue: parse_mean_stress", "clear error", what)
        return
    assert _valid_correction(correction.kind, correction.parameter)
    if correction.parameter is not None:
        token = text.partition(":")[2].strip()
        try:
            expected = float(token)
        except ValueError:
            expected = to_si(token, PRESSURE)
        assert correction.parameter == pytest.approx(expected, rel=1e-12)
    tally("fatigue: parse_mean_stress", "right answer", what)


def test_ten_million_samples() -> None:
    """A random walk of 10⁷ samples: batch equals streaming in uneven chunks, the counts sum to the turning points,
    the damage is finite; a NaN as the last sample is named by its index."""
    x = np.cumsum(np.random.default_rng(7).normal(scale=1e6, size=10_000_000))
    cycles = fatigue.count_cycles(x)
    _check_cycles(cycles)
    assert 2 * cycles.count.sum() == _turning_point_count(x) - 1
    counter = fatigue.RainflowCounter()
    for chunk in np.array_split(x, [1, 3_000_000, 3_000_001, 7_777_777]):
        counter.push(chunk)
    streamed = counter.finish()
    for name in ("range", "mean", "count", "start_index", "end_index"):
        np.testing.assert_array_equal(getattr(streamed, name), getattr(cycles, name))
    damage = fatigue.miner_damage(cycles, fatigue.SNCurve.eurocode3(71e6), fatigue.MeanStress.goodman(5e10))
    assert np.isfinite(damage.total) and damage.total > 0
    x[-1] = math.nan
    with pytest.raises(fatigue.FatigueInputError, match="sample 9999999 "):
        fatigue.count_cycles(x)
    tally("fatigue: count_cycles, 10⁷ samples", "right answer", "a random walk, batch and streamed, then ending in NaN")
