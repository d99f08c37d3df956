"""Scalar functions of time f(t) (t in s) that scale loads or prescribe coordinates."""

from __future__ import annotations

import csv
import dataclasses
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
from numpy.typing import ArrayLike

from flexmbd import _core
from flexmbd.errors import ModelError
from flexmbd.model.description import definition


def _default(kind: str, field: str) -> float:
    """The core's default of a time function's field (its model description's schema)."""
    (variant,) = [v for v in definition("TimeFunction")["oneOf"] if v["properties"]["kind"]["const"] == kind]
    return float(variant["properties"][field]["default"])


class _TimeFunction:
    """A function's description for the core: its ``kind`` and its parameters as floats."""

    kind: ClassVar[str]

    def to_spec(self) -> dict[str, Any]:
        fields = dataclasses.asdict(self)  # type: ignore[call-overload]
        return {"kind": self.kind, **{k: _floats(v) for k, v in fields.items()}}

    def evaluate(self, t: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(f, f′, f″) at the times ``t`` [s], as the solver evaluates them (``ModelError`` if invalid)."""
        times = np.atleast_1d(np.asarray(t, dtype=float))
        return _core.evaluate_time_function(self.to_spec(), times)


def _floats(value: Any) -> Any:
    """A number as a float, a sequence or array of numbers as a list of floats; anything else as it is, for the core
    to refuse."""
    if isinstance(value, int | float):
        return float(value)
    try:
        return np.asarray(value, dtype=float).ravel().tolist()
    except (TypeError, ValueError):
        return value


@dataclass(frozen=True)
class Constant(_TimeFunction):
    """f(t) = value."""

    kind: ClassVar[str] = "constant"
    value: float = _default("constant", "value")


@dataclass(frozen=True)
class Linear(_TimeFunction):
    """f(t) = offset + slope·t for every t (t in s): a drive at constant speed, θ = ω·t, that never stops."""

    kind: ClassVar[str] = "linear"
    slope: float
    offset: float = _default("linear", "offset")


@dataclass(frozen=True, kw_only=True)
class Ramp(_TimeFunction):
    """Linear from ``start_value`` at ``start_time`` to ``end_value`` at ``end_time`` [s], constant outside: it
    holds ``end_value`` after ``end_time`` (for θ = ω·t without end, use ``Linear``)."""

    kind: ClassVar[str] = "ramp"
    start_time: float
    end_time: float
    start_value: float = _default("ramp", "start_value")
    end_value: float = _default("ramp", "end_value")


@dataclass(frozen=True, kw_only=True)
class Harmonic(_TimeFunction):
    """f(t) = offset + amplitude·sin(2π·frequency·t + phase); frequency in Hz (cycles per second, not the angular
    frequency ω = 2π·frequency in rad/s), phase in rad."""

    kind: ClassVar[str] = "harmonic"
    amplitude: float
    frequency: float
    phase: float = _default("harmonic", "phase")
    offset: float = _default("harmonic", "offset")


@dataclass(frozen=True)
class Tabulated(_TimeFunction):
    """Piecewise linear through (times[i], values[i]), constant beyond the ends; times [s] strictly increasing
    (sequences or numpy arrays)."""

    kind: ClassVar[str] = "tabulated"
    times: Sequence[float]
    values: Sequence[float]


@dataclass(frozen=True)
class Expression(_TimeFunction):
    """f(t) written as an expression in t [s], parsed and differentiated exactly (f′, f″) in the core, never
    evaluated by Python: numbers, ``t``, ``pi``, ``+ - * / ^``, parentheses, ``sin cos tan exp log sqrt abs``,
    ``min(a, b)``, ``max(a, b)`` and ``if(a < b, then, else)`` (also ``<=``, ``>``, ``>=``) for pieces, e.g.
    ``"6*t - 45"`` or ``"if(t < 0.2, 375*t^2, 150*t - 15)"``."""

    kind: ClassVar[str] = "expression"
    text: str

    def to_spec(self) -> dict[str, Any]:
        return {"kind": self.kind, "text": str(self.text)}


@dataclass(frozen=True)
class Spline(_TimeFunction):
    """The cubic spline through (times[i], values[i]) with zero slopes at the ends, constant beyond them: twice
    continuously differentiable inside, so a motion prescribed through measured positions has finite
    accelerations (``Tabulated`` is piecewise linear). At least two samples, times [s] strictly increasing;
    ``from_csv`` reads them from a file."""

    kind: ClassVar[str] = "spline"
    times: Sequence[float]
    values: Sequence[float]

    @classmethod
    def from_csv(cls, path: str | Path, time: str | int = 0, value: str | int = 1) -> Spline:
        """The spline through a measured signal in a CSV file: columns ``time`` [s] and ``value`` by header name
        or index (from 0); a first row that is not numbers is the header, and a second such row (units) is
        skipped. A cell that is not a number raises ``ModelError`` naming the file, line and column."""
        return cls(*read_signal(Path(path), time, value))


def read_signal(path: Path, time: str | int, value: str | int) -> tuple[list[float], list[float]]:
    """Two columns of numbers from a CSV file (see ``Spline.from_csv``)."""
    try:
        with path.open(newline="", encoding="utf-8") as f:
            rows = [row for row in csv.reader(f) if row]
    except (OSError, UnicodeDecodeError) as e:
        raise ModelError(f"{path}: cannot read the signal: {e}") from None

    def numeric(row: list[str]) -> bool:
        try:
            [float(cell) for cell in row]
        except ValueError:
            return False
        return True

    header: list[str] = []
    start = 0
    if rows and not numeric(rows[0]):
        header, start = rows[0], 1
        if len(rows) > 1 and not numeric(rows[1]):  # a units row, as flexmbd's sensors.csv has
            start = 2
    columns = []
    for want in (time, value):
        if isinstance(want, int):
            columns.append(want)
        elif want in header:
            columns.append(header.index(want))
        else:
            raise ModelError(f"{path}: no column named {want!r}; the header has {header}")
    out: tuple[list[float], list[float]] = ([], [])
    for line, row in enumerate(rows[start:], start + 1):
        for k, column in enumerate(columns):
            try:
                out[k].append(float(row[column]))
            except (IndexError, ValueError):
                cell = row[column] if column < len(row) else "nothing"
                raise ModelError(f"{path}, line {line}, column {column + 1}: {cell!r} is not a number") from None
    return out


@dataclass(frozen=True)
class Integral(_TimeFunction):
    """f(t) = initial + ∫₀ᵗ rate(τ) dτ, integrated exactly in the core: the angle [rad] of a motor whose angular
    velocity [rad/s] is ``rate`` (or a position [m] from a velocity [m/s]); f′ = rate, f″ = rate′. ``rate`` is any
    other time function, or a number for a constant rate."""

    kind: ClassVar[str] = "integral"
    rate: Constant | Linear | Ramp | Harmonic | Tabulated | float
    initial: float = _default("integral", "initial")

    def to_spec(self) -> dict[str, Any]:
        rate = Constant(self.rate) if isinstance(self.rate, int | float) else self.rate
        spec = rate.to_spec() if isinstance(rate, _TimeFunction) else rate  # or the core's description of one
        return {"kind": self.kind, "rate": spec, "initial": float(self.initial)}


TimeFunction = Constant | Linear | Ramp | Harmonic | Tabulated | Expression | Spline | Integral

UserFunction = Callable[[float], float | tuple[float, float, float]]
"""A Python callable t ↦ f(t) [t in s], or t ↦ (f, f′, f″): for what the other functions do not cover. It is
called from the time loop wherever the function is needed — several times per Newton iteration, five times when it
gives f alone (f′ and f″ then come from five-point central differences with h = 5e-4·(1 + |t|) s, so f must be
smooth on that scale: errors (ωh)⁴/30 for a harmonic of ω) — so it is slower than the functions the core evaluates,
and a model that uses one cannot be written to a file."""
