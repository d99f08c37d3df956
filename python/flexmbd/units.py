"""Physical quantities in input files. A plain number is in SI units; a string carries its own unit ("207 GPa",
"1 mm", "20 g", "90 deg") and is converted to SI with pint. A unit of the wrong dimension is an error.

Angles are told from cycles, which pint does not do (it takes the radian as a plain number): a frequency (cycles per
second, Hz) written with an angle per time counts 2π rad as one cycle ("16 rad/s" is 16/(2π) Hz, "960 rpm" is
16 Hz), and a hertz in any other quantity is one cycle, 2π rad, per second ("1 Hz" as an angular velocity is
2π rad/s).

Each quantity type below is a pydantic type annotation: ``Annotated[float, ...]`` that accepts a number or a
quantity string and validates to the SI value as a float.
"""

from __future__ import annotations

import functools
import math
import re
from dataclasses import dataclass
from typing import Annotated, Any

from annotated_types import Ge, Gt, Lt
from pydantic import BeforeValidator, GetCoreSchemaHandler, GetJsonSchemaHandler
from pydantic.json_schema import JsonSchemaValue
from pydantic_core import CoreSchema

SHOWN = 80  # characters of an input value echoed in a message
LONGEST = 200  # characters of a quantity string (pint's parser slows down on long text)
# a power of a unit: a number of at most three digits, not raised again (pint evaluates "9**9**9" exactly)
_POWER = re.compile(r"(?:\*\*|\^)(?!\s*[-+]?\d{1,3}(?:\.\d+)?(?!\s*(?:\*\*|\^|\d|\.)))")


def clipped(text: str, limit: int = SHOWN) -> str:
    """``text`` cut to ``limit`` characters with "…"."""
    return text if len(text) <= limit else text[: limit - 1] + "…"


def shown(value: Any, limit: int = SHOWN) -> str:
    """``repr(value)`` for a message: on one line, cut to ``limit`` characters with "…"."""
    try:
        text = repr(value)
    except ValueError:  # an integer with more digits than Python converts to text
        text = f"<{type(value).__name__} too large to print>"
    return clipped(text, limit)


@dataclass(frozen=True)
class Dimension:
    """A physical dimension: its name, the SI unit values are converted to, and an example for messages;
    ``cycles`` for a frequency, whose SI unit (Hz) counts cycles rather than radians."""

    name: str
    si_unit: str
    example: str
    cycles: bool = False


@functools.cache
def registry() -> Any:
    """The pint unit registry, made on first use (it takes about 0.3 s)."""
    import pint

    return pint.UnitRegistry()


def to_si(value: Any, dimension: Dimension) -> float:
    """The SI value of a number (taken as SI) or a quantity string; ``ValueError`` saying what is allowed."""
    unit, example = dimension.si_unit, dimension.example
    allowed = (
        "a plain number"
        if unit == "dimensionless"
        else f"a number (in {unit}) or a string with a unit of {dimension.name}, e.g. '{example}'"
    )
    if isinstance(value, bool) or not isinstance(value, int | float | str):
        raise ValueError(f"expected {allowed}")
    try:
        number = _magnitude(value, dimension) if isinstance(value, str) else float(value)
    except OverflowError:
        raise ValueError(f"{shown(value)} is too large; expected {allowed}") from None
    except ValueError as e:
        raise ValueError(f"{shown(value)} {e}; expected {allowed}") from None
    except Exception:  # pint fails in several unrelated types on unusual units
        raise ValueError(f"{shown(value)} is not a quantity; expected {allowed}") from None
    if not math.isfinite(number):
        raise ValueError(f"{shown(value)} is not finite; expected {allowed}")
    return number


def _magnitude(text: str, dimension: Dimension) -> float:
    """The magnitude of a quantity string in the SI unit of ``dimension``; ``ValueError`` saying what is wrong with
    the text, ``OverflowError`` if it does not fit a float."""
    if len(text) > LONGEST:
        raise ValueError(f"is too long for a quantity ({len(text)} characters, at most {LONGEST})")
    if "," in text:
        raise ValueError("is not a quantity (decimals take a point: '1.5 mm')")
    if _POWER.search(text):
        raise ValueError("is not a quantity (a power takes a number of at most three digits: 'mm^4')")
    ureg = registry()
    try:
        quantity = ureg.Quantity(text)
    except OverflowError:
        raise
    except Exception:  # pint's parser raises several unrelated types for malformed text
        raise ValueError("is not a quantity") from None
    target = ureg.Unit(dimension.si_unit)
    if quantity.dimensionality != target.dimensionality:
        unit = f"{quantity.units:~}"
        raise ValueError(f"is in {unit}, which is not a unit of {dimension.name}" if unit else "has no unit")
    angle = dict(quantity.to_root_units().unit_items()).get("radian", 0)
    if dimension.cycles:
        if angle not in (0, 1):
            raise ValueError(f"is in {quantity.units:~}, which is not a unit of {dimension.name}")
        quantity = quantity / ureg.turn**angle  # 2π rad per cycle
    else:
        hertz = sum(power for name, power in quantity.unit_items() if name.endswith("hertz"))
        quantity = quantity * ureg.turn**hertz  # a hertz is a cycle per second
    return float(quantity.to(target).magnitude)


@dataclass(frozen=True)
class si:  # noqa: N801 (used as an annotation marker, like pydantic's own)
    """The pydantic marker of a quantity of ``dimension``: a number (SI) or a quantity string, read as its SI value;
    in the JSON Schema of model files a number or a string, with the SI unit under ``"unit"``."""

    dimension: Dimension

    def __get_pydantic_core_schema__(self, source: Any, handler: GetCoreSchemaHandler) -> CoreSchema:
        validator = BeforeValidator(functools.partial(to_si, dimension=self.dimension))
        return validator.__get_pydantic_core_schema__(source, handler)

    def __get_pydantic_json_schema__(self, schema: CoreSchema, handler: GetJsonSchemaHandler) -> JsonSchemaValue:
        number = handler(schema)
        text = {"type": "string", "description": f"a number with its unit, e.g. {self.dimension.example!r}"}
        return {"anyOf": [number, text], "unit": self.dimension.si_unit}


def quantity(dimension: Dimension) -> Any:
    """The pydantic type of a quantity of ``dimension`` (made at run time: for annotations write
    ``Annotated[float, si(dimension)]``, which type checkers read as ``float``)."""
    return Annotated[float, si(dimension)]


LENGTH = Dimension("length", "m", "1 mm")
AREA = Dimension("area", "m^2", "785.4 mm^2")
SECOND_MOMENT = Dimension("second moment of area", "m^4", "0.04909 mm^4")
MASS = Dimension("mass", "kg", "20 g")
INERTIA = Dimension("moment of inertia", "kg*m^2", "1.58e-6 kg*m^2")
TIME = Dimension("time", "s", "1 ms")
FREQUENCY = Dimension("frequency", "Hz", "5 Hz", cycles=True)
PRESSURE = Dimension("pressure (modulus, stress)", "Pa", "207 GPa")
DENSITY = Dimension("density", "kg/m^3", "7850 kg/m^3")
ANGLE = Dimension("angle", "rad", "90 deg")
VELOCITY = Dimension("velocity", "m/s", "0.5 m/s")
ANGULAR_VELOCITY = Dimension("angular velocity", "rad/s", "2 rad/s")
ACCELERATION = Dimension("acceleration", "m/s^2", "9.81 m/s^2")
FORCE = Dimension("force", "N", "10 N")
MOMENT = Dimension("moment", "N*m", "0.1 N*m")
LINE_LOAD = Dimension("force per length (a line load or a stiffness)", "N/m", "5 N/m")
STIFFNESS = Dimension("translational stiffness", "N/m", "100 N/m")
DAMPING = Dimension("translational damping", "N*s/m", "0.5 N*s/m")
LINE_STIFFNESS = Dimension("stiffness per length", "N/m^2", "1e9 N/m^2")
LINE_DAMPING = Dimension("damping per length", "N*s/m^2", "100 N*s/m^2")
ROTATIONAL_STIFFNESS = Dimension("rotational stiffness", "N*m/rad", "0.2 N*m/rad")
ROTATIONAL_DAMPING = Dimension("rotational damping", "N*m*s/rad", "0.01 N*m*s/rad")
DIMENSIONLESS = Dimension("dimensionless number", "dimensionless", "0.5")

ONE_PER_SECOND = Dimension("rate", "1/s", "2 1/s")

BY_UNIT = {
    "1": DIMENSIONLESS,
    "1/s": ONE_PER_SECOND,
    "Hz": FREQUENCY,
    "N": FORCE,
    "N/m": LINE_LOAD,
    "N/m²": LINE_STIFFNESS,
    "N·m": MOMENT,
    "N·m/rad": ROTATIONAL_STIFFNESS,
    "N·m·s/rad": ROTATIONAL_DAMPING,
    "N·s/m": DAMPING,
    "N·s/m²": LINE_DAMPING,
    "Pa": PRESSURE,
    "kg": MASS,
    "kg/m³": DENSITY,
    "kg·m²": INERTIA,
    "m": LENGTH,
    "m/s": VELOCITY,
    "m/s²": ACCELERATION,
    "m²": AREA,
    "m⁴": SECOND_MOMENT,
    "rad": ANGLE,
    "rad/s": ANGULAR_VELOCITY,
    "s": TIME,
}
"""The dimension of each SI unit the core's model description names (its schema's ``"unit"``)."""

Length = Annotated[float, si(LENGTH)]
PositiveLength = Annotated[Length, Gt(0)]
NegativeLength = Annotated[Length, Lt(0)]
PositiveArea = Annotated[float, si(AREA), Gt(0)]
PositiveSecondMoment = Annotated[float, si(SECOND_MOMENT), Gt(0)]
NonNegativeInertia = Annotated[float, si(INERTIA), Ge(0)]
Time = Annotated[float, si(TIME)]
NonNegativeTime = Annotated[Time, Ge(0)]
PositiveTime = Annotated[Time, Gt(0)]
Frequency = Annotated[float, si(FREQUENCY)]
PositivePressure = Annotated[float, si(PRESSURE), Gt(0)]
PositiveDensity = Annotated[float, si(DENSITY), Gt(0)]
Angle = Annotated[float, si(ANGLE)]
Velocity = Annotated[float, si(VELOCITY)]
AngularVelocity = Annotated[float, si(ANGULAR_VELOCITY)]
Acceleration = Annotated[float, si(ACCELERATION)]
Number = Annotated[float, si(DIMENSIONLESS)]
