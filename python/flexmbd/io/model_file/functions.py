"""The time-function tables of a model file (values SI or strings with units)."""

from __future__ import annotations

from typing import Annotated, Literal, overload

from annotated_types import Ge
from pydantic import (
    BeforeValidator,
    Field,
    GetJsonSchemaHandler,
    model_validator,
)
from pydantic.json_schema import JsonSchemaValue
from pydantic_core import CoreSchema

from flexmbd.io.model_file.fields import Table
from flexmbd.model import time_functions as tf
from flexmbd.units import (
    Angle,
    Frequency,
    Number,
    Time,
    shown,
)


# --- time functions ---------------------------------------------------------------------------------------------
class ConstantFunction(Table):
    """f(t) = value."""

    kind: Literal["constant"]
    value: Number = 1.0


class LinearFunction(Table):
    """f(t) = offset + slope·t for every t (θ = ω·t of a drive at constant speed)."""

    kind: Literal["linear"]
    slope: Number
    offset: Number = 0.0


class RampFunction(Table):
    """Linear from start_value at start_time to end_value at end_time [s], constant outside."""

    kind: Literal["ramp"]
    start_time: Time
    end_time: Time
    start_value: Number = 0.0
    end_value: Number = 1.0

    @model_validator(mode="after")
    def _increasing(self) -> RampFunction:
        if self.end_time <= self.start_time:
            raise ValueError(f"end_time = {self.end_time} s must be later than start_time = {self.start_time} s")
        return self


class HarmonicFunction(Table):
    """f(t) = offset + amplitude·sin(2π·frequency·t + phase), frequency in Hz ("16 rad/s" is 16/(2π) Hz)."""

    kind: Literal["harmonic"]
    amplitude: Number
    frequency: Annotated[Frequency, Ge(0)]
    phase: Angle = 0.0
    offset: Number = 0.0


class TabulatedFunction(Table):
    """Piecewise linear through (times[i], values[i]), times strictly increasing [s]."""

    kind: Literal["tabulated"]
    times: Annotated[list[Time], Field(min_length=1)]
    values: Annotated[list[Number], Field(min_length=1)]

    @model_validator(mode="after")
    def _table(self) -> TabulatedFunction:
        if len(self.times) != len(self.values):
            raise ValueError(f"times has {len(self.times)} entries but values has {len(self.values)}")
        if any(b <= a for a, b in zip(self.times, self.times[1:], strict=False)):
            raise ValueError(f"times = {shown(self.times)} must be strictly increasing")
        return self


class ExpressionFunction(Table):
    """An expression in t, e.g. "6*t - 45" (see ``flexmbd.Expression``); a plain string where a time function
    is expected is one."""

    kind: Literal["expression"]
    text: str


class SplineFunction(TabulatedFunction):
    """The C² cubic spline through (times[i], values[i]) with zero end slopes, constant beyond the ends."""

    kind: Literal["spline"]  # type: ignore[assignment]
    times: Annotated[list[Time], Field(min_length=2)]


def _expression_text(value: object) -> object:
    """A plain string where a time function is expected is an expression."""
    return {"kind": "expression", "text": value} if isinstance(value, str) else value


class OrExpression:
    """In the JSON Schema, a time function's table or the string of an expression (see ``_expression_text``)."""

    def __get_pydantic_json_schema__(self, schema: CoreSchema, handler: GetJsonSchemaHandler) -> JsonSchemaValue:
        text = {"type": "string", "description": "an expression in t [s], e.g. '0.5*sin(2*pi*t)'"}
        return {"anyOf": [handler(schema), text]}


RateFunction = Annotated[
    ConstantFunction | LinearFunction | RampFunction | HarmonicFunction | TabulatedFunction,
    Field(discriminator="kind"),
]


class IntegralFunction(Table):
    """f(t) = initial + ∫₀ᵗ rate dτ (a motor's angle from its angular velocity), integrated exactly."""

    kind: Literal["integral"]
    rate: RateFunction
    initial: Number = 0.0


TimeFunction = Annotated[
    ConstantFunction
    | LinearFunction
    | RampFunction
    | HarmonicFunction
    | TabulatedFunction
    | ExpressionFunction
    | SplineFunction
    | IntegralFunction,
    Field(discriminator="kind"),
    BeforeValidator(_expression_text),
    OrExpression(),
]


@overload
def _time_function(f: TimeFunction) -> tf.TimeFunction: ...
@overload
def _time_function(f: None) -> None: ...
def _time_function(f: TimeFunction | RateFunction | None) -> tf.TimeFunction | None:
    if f is None:
        return None
    if isinstance(f, IntegralFunction):
        return tf.Integral(_time_function(f.rate), initial=f.initial)  # type: ignore[arg-type]
    fields = f.model_dump(exclude={"kind"})
    return {
        "constant": tf.Constant,
        "linear": tf.Linear,
        "ramp": tf.Ramp,
        "harmonic": tf.Harmonic,
        "tabulated": tf.Tabulated,
        "expression": tf.Expression,
        "spline": tf.Spline,
    }[f.kind](**fields)
