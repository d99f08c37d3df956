"""Checks of the values given to the model-building API; a ``ModelError`` names the item and the parameter."""

from __future__ import annotations

import math
import reprlib
from typing import Any

from flexmbd.errors import ModelError
from flexmbd.model.time_functions import Constant, TimeFunction, UserFunction, _TimeFunction

Vector = tuple[float, float]


def name(kind: str, value: str) -> str:
    """A non-empty name of an item of ``kind``."""
    if not isinstance(value, str) or not value.strip():
        raise ModelError(f"{kind}: name {value!r} must be a non-empty string")
    return str(value)


def vector(owner: str, parameter: str, value: Any) -> Vector:
    """A finite pair (x, y)."""
    try:
        x, y = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ModelError(f"{owner}: parameter '{parameter}' = {value!r} must be a pair of numbers (x, y)") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise ModelError(f"{owner}: parameter '{parameter}' = {value!r} must be finite")
    return (x, y)


def number(owner: str, parameter: str, value: Any, *, minimum: float | None = None) -> float:
    """A finite number, at least ``minimum`` if given."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ModelError(f"{owner}: parameter '{parameter}' = {value!r} is not a number") from None
    if not math.isfinite(v) or (minimum is not None and v < minimum):
        bound = "" if minimum is None else f" ≥ {minimum}"
        raise ModelError(f"{owner}: parameter '{parameter}' = {value!r} must be a finite number{bound}")
    return v


def choice(owner: str, parameter: str, value: Any, allowed: tuple[str, ...]) -> Any:
    """One of the names ``allowed``."""
    if value not in allowed:
        raise ModelError(f"{owner}: parameter '{parameter}' = {value!r} is not allowed; use one of {allowed}")
    return value


def function(f: TimeFunction | UserFunction | float | None, owner: str = "time function") -> dict[str, Any]:
    """The core's description of a time function; None is f(t) = 1 and a number a constant."""
    if f is None:
        f = Constant(1.0)
    elif isinstance(f, int | float):
        f = Constant(float(f))
    elif not isinstance(f, _TimeFunction) and callable(f):
        return {"kind": "callable", "function": f}  # numbered when the model is assembled
    try:
        return f.to_spec()  # anything else is refused below
    except (AttributeError, TypeError, ValueError):
        raise ModelError(f"{owner}: {reprlib.repr(f)} is not a time function with numeric parameters") from None
