"""Plain-data (JSON-compatible) encoding of the model-building values: markers, sections, materials and time
functions become ``{"type": class name, **fields}``; tuples and arrays become lists; a Python callable is named
(``{"type": "PythonCallable", "name": …}``) but cannot be decoded."""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from flexmbd.errors import ModelError
from flexmbd.model.contact import Circle, Friction, Line
from flexmbd.model.markers import BeamPoint, BodyPoint, Ground
from flexmbd.model.sections import Material, Section
from flexmbd.model.time_functions import Constant, Expression, Harmonic, Integral, Linear, Ramp, Spline, Tabulated

_TYPES = {
    cls.__name__: cls
    for cls in (
        Ground,
        BodyPoint,
        BeamPoint,
        Section,
        Material,
        Constant,
        Linear,
        Ramp,
        Harmonic,
        Tabulated,
        Expression,
        Spline,
        Integral,
        Friction,
        Circle,
        Line,
    )
}


def encode(value: Any) -> Any:
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {
            "type": type(value).__name__,
            **{f.name: encode(getattr(value, f.name)) for f in dataclasses.fields(value)},
        }
    if isinstance(value, list | tuple):
        return [encode(v) for v in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, dict):
        return {k: encode(v) for k, v in value.items()}
    if callable(value):
        return {"type": "PythonCallable", "name": getattr(value, "__qualname__", repr(value))}
    return value


def decode(value: Any) -> Any:
    if isinstance(value, dict) and "type" in value:
        fields = dict(value)
        if fields["type"] == "PythonCallable":
            raise ModelError(
                f"the model used the Python callable {fields.get('name')!r} as a time function, which a model "
                "description cannot hold; rebuild the model in Python (or use an Expression or a Spline)"
            )
        cls = _TYPES.get(fields.pop("type"))
        if cls is None:
            raise ModelError(f"unknown value type {value['type']!r} in the model description")
        return cls(**{k: decode(v) for k, v in fields.items()})
    if isinstance(value, list):
        return [decode(v) for v in value]
    if isinstance(value, dict):
        return {k: decode(v) for k, v in value.items()}
    return value
