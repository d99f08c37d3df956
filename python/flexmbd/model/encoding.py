"""A model as plain data for files (``Model.to_dict``): the core's model description, in which a Python callable
time function is named (``{"kind": "callable", "name": …}``) but cannot be rebuilt; and the replay of the
declarations that version 1 of the format listed."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from flexmbd.errors import ModelError
from flexmbd.model.contact import Circle, Friction, Line
from flexmbd.model.markers import BeamPoint, BodyPoint, Ground
from flexmbd.model.sections import Material, Section
from flexmbd.model.time_functions import Constant, Expression, Harmonic, Integral, Linear, Ramp, Spline, Tabulated

if TYPE_CHECKING:
    from flexmbd.model.model import Model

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


def named(value: Any) -> Any:
    """A model description with each Python callable replaced by its name."""
    if isinstance(value, dict):
        if value.get("kind") == "callable" and "function" in value:
            f = value["function"]
            return {"kind": "callable", "name": getattr(f, "__qualname__", repr(f))}
        return {k: named(v) for k, v in value.items()}
    if isinstance(value, list):
        return [named(v) for v in value]
    return value


def unnamed(value: Any) -> Any:
    """A model description read back; ``ModelError`` if it named a Python callable, which it cannot hold."""
    if isinstance(value, dict):
        if value.get("kind") == "callable":
            raise _callable(value.get("name"))
        return {k: unnamed(v) for k, v in value.items()}
    if isinstance(value, list):
        return [unnamed(v) for v in value]
    return value


def replayed(model: Model, declarations: list[Any]) -> Model:
    """``model`` with the ``add_*`` calls of a version-1 description replayed."""
    for name, args, kwargs in declarations:
        if not name.startswith("add_") or not hasattr(model, name):
            raise ModelError(f"unknown declaration {name!r} in the model description")
        getattr(model, name)(*_decoded(args), **_decoded(kwargs))
    return model


def _decoded(value: Any) -> Any:
    if isinstance(value, dict) and "type" in value:
        fields = dict(value)
        if fields["type"] == "PythonCallable":
            raise _callable(fields.get("name"))
        cls = _TYPES.get(fields.pop("type"))
        if cls is None:
            raise ModelError(f"unknown value type {value['type']!r} in the model description")
        if cls in (Circle, Line) and "marker" in fields:  # the field's name in version 1
            fields["at"] = fields.pop("marker")
        return cls(**{k: _decoded(v) for k, v in fields.items()})
    if isinstance(value, list):
        return [_decoded(v) for v in value]
    if isinstance(value, dict):
        return {k: _decoded(v) for k, v in value.items()}
    return value


def _callable(name: Any) -> ModelError:
    return ModelError(
        f"the model used the Python callable {name!r} as a time function, which a model description cannot hold; "
        "rebuild the model in Python (or use an Expression or a Spline)"
    )
