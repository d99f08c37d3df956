"""Scalar functions of time f(t) (t in s) that scale loads or prescribe coordinates."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np


class _TimeFunction:
    """A function's description for the core: its ``kind`` and its parameters as floats."""

    kind: ClassVar[str]

    def to_spec(self) -> dict[str, Any]:
        fields = dataclasses.asdict(self)  # type: ignore[call-overload]
        return {"kind": self.kind, **{k: _floats(v) for k, v in fields.items()}}


def _floats(value: Any) -> Any:
    """A number as a float, a sequence or array of numbers as a list of floats."""
    if isinstance(value, int | float):
        return float(value)
    return np.asarray(value, dtype=float).ravel().tolist()


@dataclass(frozen=True)
class Constant(_TimeFunction):
    """f(t) = value."""

    kind: ClassVar[str] = "constant"
    value: float = 1.0


@dataclass(frozen=True)
class Linear(_TimeFunction):
    """f(t) = offset + slope·t for every t (t in s): a drive at constant speed, θ = ω·t, that never stops."""

    kind: ClassVar[str] = "linear"
    slope: float
    offset: float = 0.0


@dataclass(frozen=True, kw_only=True)
class Ramp(_TimeFunction):
    """Linear from ``start_value`` at ``start_time`` to ``end_value`` at ``end_time`` [s], constant outside: it
    holds ``end_value`` after ``end_time`` (for θ = ω·t without end, use ``Linear``)."""

    kind: ClassVar[str] = "ramp"
    start_time: float
    end_time: float
    start_value: float = 0.0
    end_value: float = 1.0


@dataclass(frozen=True, kw_only=True)
class Harmonic(_TimeFunction):
    """f(t) = offset + amplitude·sin(2π·frequency·t + phase); frequency in Hz (cycles per second, not the angular
    frequency ω = 2π·frequency in rad/s), phase in rad."""

    kind: ClassVar[str] = "harmonic"
    amplitude: float
    frequency: float
    phase: float = 0.0
    offset: float = 0.0


@dataclass(frozen=True)
class Tabulated(_TimeFunction):
    """Piecewise linear through (times[i], values[i]), constant beyond the ends; times [s] strictly increasing
    (sequences or numpy arrays)."""

    kind: ClassVar[str] = "tabulated"
    times: Sequence[float]
    values: Sequence[float]


@dataclass(frozen=True)
class Integral(_TimeFunction):
    """f(t) = initial + ∫₀ᵗ rate(τ) dτ, integrated exactly in the core: the angle [rad] of a motor whose angular
    velocity [rad/s] is ``rate`` (or a position [m] from a velocity [m/s]); f′ = rate, f″ = rate′. ``rate`` is any
    other time function, or a number for a constant rate."""

    kind: ClassVar[str] = "integral"
    rate: Constant | Linear | Ramp | Harmonic | Tabulated | float
    initial: float = 0.0

    def to_spec(self) -> dict[str, Any]:
        rate = Constant(self.rate) if isinstance(self.rate, int | float) else self.rate
        return {"kind": self.kind, "rate": rate.to_spec(), "initial": float(self.initial)}


TimeFunction = Constant | Linear | Ramp | Harmonic | Tabulated | Integral
