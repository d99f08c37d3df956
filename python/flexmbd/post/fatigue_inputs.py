"""The inputs of a fatigue assessment: stress arrays, mean-stress corrections (``MeanStress``) and the short text
forms of the command line and model files for S–N curves (``parse_sn_curve``) and corrections
(``parse_mean_stress``); a stress is a plain number in Pa or a number with its unit ("900 MPa").
``FatigueInputError`` says what is wrong and what is allowed."""

from __future__ import annotations

import re
import reprlib
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from flexmbd import _core
from flexmbd.errors import FatigueInputError
from flexmbd.units import DIMENSIONLESS, PRESSURE, Dimension, shown, to_si

SNCurve = _core.SNCurve


def _vector(values: Any, what: str, kind: str = "stresses [Pa]") -> np.ndarray:
    """``values`` as a contiguous 1-D float64 array, or ``FatigueInputError`` saying what is needed."""
    try:
        raw = np.asarray(values)
        array = np.ascontiguousarray(raw, dtype=np.float64) if raw.dtype.kind in "biufO" else None
    except (TypeError, ValueError):
        array = None
    if array is None:
        got = reprlib.repr(values)
    elif raw.ndim == 1:
        return array
    else:
        got = f"an array of shape {raw.shape}"
    raise FatigueInputError(f"{what}: a 1-D sequence of finite {kind} is needed, got {got}")


@dataclass(frozen=True)
class MeanStress:
    """A mean-stress correction: ``kind`` and its material parameter [Pa] (γ for Walker)."""

    kind: Literal["none", "goodman", "gerber", "soderberg", "morrow", "swt", "walker"] = "none"
    parameter: float | None = None

    def __post_init__(self) -> None:
        _core.check_mean_stress(self.kind, self.parameter)

    @classmethod
    def goodman(cls, ultimate: float) -> MeanStress:
        return cls("goodman", ultimate)

    @classmethod
    def gerber(cls, ultimate: float) -> MeanStress:
        return cls("gerber", ultimate)

    @classmethod
    def soderberg(cls, yield_strength: float) -> MeanStress:
        return cls("soderberg", yield_strength)

    @classmethod
    def morrow(cls, sigma_f_prime: float) -> MeanStress:
        return cls("morrow", sigma_f_prime)

    @classmethod
    def swt(cls) -> MeanStress:
        return cls("swt")

    @classmethod
    def walker(cls, gamma: float) -> MeanStress:
        return cls("walker", gamma)

    def equivalent_range(self, stress_range: np.ndarray, mean: np.ndarray) -> np.ndarray:
        """Equivalent fully reversed ranges [Pa] of (range, mean) pairs."""
        r, m = _vector(stress_range, "the ranges"), _vector(mean, "the means")
        return _core.equivalent_ranges(r, m, self.kind, self.parameter)


# One number of a short form: a plain number, or a number followed by a unit such as MPa, N/mm^2 or ksi; small
# integer powers only, so that no text can make pint evaluate a huge power.
_NUMBER = r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
_FACTOR = r"[^\W\d_]+(?: *(?:\*\*|\^) *[+-]?[0-9]{1,2})?"
_TOKEN = re.compile(rf" *(?P<number>{_NUMBER}) *(?P<unit>{_FACTOR}(?: *[*/] *{_FACTOR})*)? *")


# Curve name → (constructor, its parameters as (name, dimension), an example).
def _basquin_through(amplitude: float, cycles: float, b: float) -> SNCurve:
    """Basquin's σ_a = σ_f′ (2N)^b through the stress amplitude σ_a at N cycles."""
    if not cycles > 0:
        raise FatigueInputError(f"the cycles of the basquin curve's point are {cycles:g}; they must be > 0")
    return SNCurve.basquin(amplitude / (2.0 * cycles) ** b, b)


def _range_through(stress_range: float, cycles: float, m: float) -> SNCurve:
    """The single slope Δσ^m N = const through the stress range Δσ at N cycles."""
    return SNCurve.piecewise(stress_range, cycles, [m], [])


_CURVES: dict[str, tuple[Any, tuple[tuple[str, Dimension], ...], str]] = {
    "eurocode3": (SNCurve.eurocode3, (("detail category", PRESSURE),), "eurocode3:71 MPa"),
    "iiw": (SNCurve.iiw_steel, (("FAT class", PRESSURE),), "iiw:90 MPa"),
    "basquin": (SNCurve.basquin, (("sigma_f", PRESSURE), ("exponent b", DIMENSIONLESS)), "basquin:900 MPa,-0.09"),
    "basquin@": (
        _basquin_through,
        (("amplitude", PRESSURE), ("cycles", DIMENSIONLESS), ("exponent b", DIMENSIONLESS)),
        "basquin:300 MPa@1e3,-0.1",
    ),
    "range@": (
        _range_through,
        (("range", PRESSURE), ("cycles", DIMENSIONLESS), ("slope m", DIMENSIONLESS)),
        "range:100 MPa@2e6,3",
    ),
    "haibach": (
        SNCurve.haibach,
        (("range", PRESSURE), ("cycles", DIMENSIONLESS), ("slope m", DIMENSIONLESS), ("knee cycles", DIMENSIONLESS)),
        "haibach:100 MPa,2e6,3,5e6",
    ),
}
# Correction → (its parameter, the parameter's dimension, an example); None for those without a parameter.
_CORRECTIONS: dict[str, tuple[str, Dimension, str] | None] = {
    "none": None,
    "goodman": ("ultimate strength", PRESSURE, "goodman:1200 MPa"),
    "gerber": ("ultimate strength", PRESSURE, "gerber:1200 MPa"),
    "soderberg": ("yield strength", PRESSURE, "soderberg:350 MPa"),
    "morrow": ("fatigue strength coefficient", PRESSURE, "morrow:1.5 GPa"),
    "swt": None,
    "walker": ("exponent gamma (0 to 1)", DIMENSIONLESS, "walker:0.5"),
}
_STRENGTHS = ("goodman", "gerber", "soderberg", "morrow")


def _value(text: str, dimension: Dimension, what: str) -> float:
    """One number of a short form in SI: a plain number (taken as SI), or for a stress a number with its unit."""
    stress = dimension is PRESSURE
    allowed = "a number in Pa or a number with a unit of stress, e.g. '900 MPa'" if stress else "a plain number"
    match = _TOKEN.fullmatch(text) if len(text) <= 80 else None
    if match is None or (match["unit"] and not stress):
        given = shown(text.strip()) if text.strip() else "empty"
        raise FatigueInputError(f"{what} is {given}; expected {allowed}")
    try:
        return to_si(text.strip() if match["unit"] else float(match["number"]), dimension)
    except ValueError as e:
        raise FatigueInputError(f"{what} is {shown(text.strip())}: {e}") from None


def parse_sn_curve(text: str) -> SNCurve:
    """An S–N curve from its short text form: ``eurocode3:DETAIL_CATEGORY``, ``iiw:FAT``, ``basquin:SIGMA_F,B``
    or through a stress amplitude at N cycles ``basquin:AMPLITUDE@N,B``, a single slope through a stress range at
    N cycles ``range:RANGE@N,M``, ``haibach:RANGE,CYCLES,M,KNEE``; an optional ``;cutoff=RANGE`` or
    ``;limit=CYCLES`` may follow. A stress is a plain number in Pa or a number with its unit
    (``eurocode3:71 MPa``). ``FatigueInputError`` (a ``ValueError``) says what is wrong and what is allowed.

    Examples
    --------
    A detail category is the stress range that the detail endures for two million cycles:

    >>> curve = parse_sn_curve("eurocode3:71 MPa")
    >>> round(curve.cycles_to_failure(71e6))
    2000000
    """
    if not isinstance(text, str):
        raise FatigueInputError(f"an S–N curve is a text such as 'eurocode3:71 MPa', got {reprlib.repr(text)}")
    head, *options = text.split(";")
    kind, _, args = head.partition(":")
    kind = kind.strip()
    if "@" in args or kind == "range":  # a point of the curve: AMPLITUDE@CYCLES (basquin) or RANGE@CYCLES
        kind, args = f"{kind}@", args.replace("@", ",", 1)
    if kind not in _CURVES:
        examples = ", ".join(repr(example) for _, _, example in _CURVES.values())
        if kind.endswith("@") and kind[:-1] in _CURVES:
            raise FatigueInputError(f"'{kind[:-1]}' takes no point STRESS@CYCLES; use one of {examples}")
        raise FatigueInputError(f"unknown S–N curve {shown(kind)}; use one of {examples}")
    make, parameters, example = _CURVES[kind]
    values = args.split(",") if args.strip() else []
    if len(values) != len(parameters):
        names = ", ".join(name for name, _ in parameters)
        raise FatigueInputError(
            f"'{kind.rstrip('@')}' takes {len(parameters)} value(s) ({names}), got {len(values)}; write e.g. "
            f"'{example}'"
        )
    numbers = [
        _value(v, dim, f"the {kind.rstrip('@')} {name}") for v, (name, dim) in zip(values, parameters, strict=True)
    ]
    try:
        curve: SNCurve = make(*numbers)
    except FatigueInputError as e:
        raise FatigueInputError(f"{e}; write e.g. '{example}'") from None
    for option in options:
        key, _, value = option.partition("=")
        if key.strip() == "cutoff":
            curve = curve.with_cutoff(_value(value, PRESSURE, "the cut-off range"))
        elif key.strip() == "limit":
            curve = curve.with_endurance_limit_at(_value(value, DIMENSIONLESS, "the endurance limit (cycles)"))
        else:
            raise FatigueInputError(
                f"unknown curve option {shown(key.strip())}; use ';cutoff=RANGE' or ';limit=CYCLES'"
            )
    return curve


def parse_mean_stress(text: str) -> MeanStress:
    """A mean-stress correction from its short text form: ``none``, ``goodman:ULTIMATE``, ``gerber:ULTIMATE``,
    ``soderberg:YIELD``, ``morrow:SIGMA_F``, ``swt``, ``walker:GAMMA``. A strength is a plain number in Pa or a
    number with its unit (``goodman:1200 MPa``). ``FatigueInputError`` (a ``ValueError``) says what is wrong and
    what is allowed."""
    if not isinstance(text, str):
        raise FatigueInputError(
            f"a mean-stress correction is a text such as 'goodman:1200 MPa', got {reprlib.repr(text)}"
        )
    kind, colon, value = text.partition(":")
    kind = kind.strip()
    if kind not in _CORRECTIONS:
        raise FatigueInputError(f"unknown mean-stress correction {shown(kind)}; use one of {', '.join(_CORRECTIONS)}")
    spec = _CORRECTIONS[kind]
    if spec is None:
        if colon:
            raise FatigueInputError(f"'{kind}' takes no value, got {shown(value)}; write just '{kind}'")
        return MeanStress(kind)  # type: ignore[arg-type]
    name, dimension, example = spec
    if not value.strip():
        raise FatigueInputError(f"'{kind}' needs its {name}; write e.g. '{example}'")
    parameter = _value(value, dimension, f"the {kind} {name}")
    try:
        return MeanStress(kind, parameter)  # type: ignore[arg-type]
    except FatigueInputError as e:
        raise FatigueInputError(f"{e}; write e.g. '{example}'") from None
