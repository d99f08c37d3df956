"""Scalar functions of time f(t) (t in s) that scale loads or prescribe coordinates."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, ClassVar


class _TimeFunction:
    """A function's description for the core: its ``kind`` and its parameters as floats."""

    kind: ClassVar[str]

    def to_spec(self) -> dict[str, Any]:
        fields = dataclasses.asdict(self)  # type: ignore[call-overload]
        return {"kind": self.kind, **{k: _floats(v) for k, v in fields.items()}}


def _floats(value: Any) -> Any:
    return [float(v) for v in value] if isinstance(value, list | tuple) else float(value)


@dataclass(frozen=True)
class Constant(_TimeFunction):
    """f(t) = value."""

    kind: ClassVar[str] = "constant"
    value: float = 1.0


@dataclass(frozen=True, kw_only=True)
class Ramp(_TimeFunction):
    """Linear from ``start_value`` at ``start_time`` to ``end_value`` at ``end_time`` [s], constant outside."""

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
    """Piecewise linear through (times[i], values[i]), constant beyond the ends; times strictly increasing."""

    kind: ClassVar[str] = "tabulated"
    times: Sequence[float]
    values: Sequence[float]


TimeFunction = Constant | Ramp | Harmonic | Tabulated
