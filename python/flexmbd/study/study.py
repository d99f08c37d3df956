"""Study files (TOML): a base model file, the parameters to vary and what to collect from every run. SI units: a
parameter value is a plain number in SI or a string with its unit ("20 g"), exactly as in the model file.

```toml
[study]
model = "seed.toml"            # the base model file, relative to the study file
sampling = "grid"              # full factorial over the parameters' values, "latin_hypercube", or "list"
                               # (every parameter a list of the same length: case k takes each one's k-th value)
samples = 16                   # latin_hypercube: number of cases
seed = 1                       # latin_hypercube: random seed

[parameters]                   # dotted keys of the model file, as for `flexmbd run --set`
"rigid_body.RB.mass" = ["10 g", "20 g", "30 g"]                  # a list of values
"beam.FB.points.1.0" = { from = "0.3 m", to = "0.5 m", count = 3 }  # a range (grid: count values, ends included;
                                                                  # latin_hypercube: the interval sampled)
[collect]
max_stress = true              # largest |σ| over every beam and outer fibre, with where and when
deflection = ["tip"]           # position sensors: largest distance from the initial position [m]
sensors = [{ column = "tip_y", statistics = ["min", "max", "final"] }]
fatigue = { beam = "FB", sn = "eurocode3:160e6", mean_stress = "none" }  # damage and life at the hot spots
hot_spots = 3                  # with fatigue: how many of the most damaged points (and fibres) get columns
passages = true                # each pantograph P's EN 50318 statistics: P_mean, P_std, P_statistical_max,
                               # P_statistical_min, P_max, P_min [N], P_loss_of_contact [%], P_max_uplift [m]
```

Each case is the base model with one ``key=value`` override per parameter.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from annotated_types import Ge, Le
from pydantic import BaseModel, ConfigDict, Field, Strict, ValidationError, field_validator, model_validator

from flexmbd.io.model_file import (
    FatigueTable,
    ModelFileError,
    SourceLines,
    load_model_file,
    read_toml,
    validation_error,
)

# sensor statistics a study can collect: name → function of the column's history
Statistic = Literal["min", "max", "mean", "std", "rms", "range", "abs_max", "final"]
STATISTICS: dict[Statistic, Callable[[np.ndarray], Any]] = {
    "min": np.min,
    "max": np.max,
    "mean": np.mean,
    "std": np.std,
    "rms": lambda v: np.sqrt(np.mean(v**2)),
    "range": np.ptp,
    "abs_max": lambda v: np.max(np.abs(v)),
    "final": lambda v: v[-1],
}


class _Table(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Range(_Table):
    """A parameter range: ``count`` evenly spaced values from ``from`` to ``to`` (grid) or the interval sampled
    (Latin hypercube). Integer ends give integer values."""

    start: float | int | str = Field(alias="from")
    stop: float | int | str = Field(alias="to")
    count: Annotated[int, Strict(), Ge(2)] | None = None


class StudyTable(_Table):
    model: str
    sampling: Literal["grid", "latin_hypercube", "list"] = "grid"
    samples: Annotated[int, Strict(), Ge(1)] | None = None
    seed: Annotated[int, Strict()] = 0

    @model_validator(mode="after")
    def _samples(self) -> StudyTable:
        if self.sampling == "latin_hypercube" and self.samples is None:
            raise ValueError("latin_hypercube sampling needs samples = NUMBER of cases")
        return self


class SensorStatistics(_Table):
    column: str
    statistics: Annotated[list[Statistic], Field(min_length=1)] = ["min", "max"]


class CollectTable(_Table):
    max_stress: Annotated[bool, Strict()] = True
    deflection: list[str] = []
    sensors: list[SensorStatistics] = []
    fatigue: FatigueTable | None = None
    hot_spots: Annotated[int, Strict(), Ge(1), Le(10)] = 3
    passages: Annotated[bool, Strict()] = False


class StudyFile(_Table):
    study: StudyTable
    parameters: Annotated[dict[str, Annotated[list[Any], Field(min_length=1)] | Range], Field(min_length=1)]
    collect: CollectTable = CollectTable()

    @field_validator("parameters")
    @classmethod
    def _ranges(cls, parameters: dict[str, Any]) -> dict[str, Any]:
        for value in parameters.values():
            if isinstance(value, Range):
                for end in (value.start, value.stop):
                    si_value(end)  # raises ValueError for a malformed quantity
        return parameters


@dataclass(frozen=True)
class Case:
    """One run of a study: its name, the overrides of the base model and the parameter values in SI."""

    name: str
    overrides: tuple[str, ...]
    values: dict[str, float | int | str]

    @property
    def key(self) -> str:
        """A digest of the overrides: a finished case is reused only for exactly the same overrides."""
        return hashlib.sha256("\n".join(self.overrides).encode()).hexdigest()[:16]


@dataclass(frozen=True)
class Study:
    """A validated study: the study file, the base model file, its cases and what to collect."""

    path: Path
    model_path: Path
    tables: StudyFile
    cases: tuple[Case, ...]


def si_value(value: Any) -> float | int | str:
    """A parameter value in SI: numbers as they are, quantity strings converted to SI base units, other strings
    (names, options) unchanged."""
    if isinstance(value, bool) or not isinstance(value, str):
        return value
    if not re.match(r"^\s*[-+]?(\d|\.\d)", value):
        return value
    from flexmbd.units import registry

    try:
        quantity = registry().Quantity(value).to_base_units()
    except Exception:  # pint's parser raises several unrelated types for malformed text
        raise ValueError(f"'{value}' is not a quantity such as '20 g'") from None
    return float(quantity.magnitude)


def _toml_value(value: Any) -> str:
    return json.dumps(value) if isinstance(value, str | bool | list) else repr(value)


def _grid_values(r: Range) -> list[Any]:
    lo, hi = si_value(r.start), si_value(r.stop)
    if r.count is None:
        raise ValueError("a range in a grid study needs count = NUMBER of values")
    values = np.linspace(float(lo), float(hi), r.count)
    return [round(v) for v in values] if isinstance(lo, int) and isinstance(hi, int) else values.tolist()


def _latin_hypercube(parameters: dict[str, Any], samples: int, seed: int) -> list[dict[str, Any]]:
    """``samples`` points: each parameter's range cut into ``samples`` equal strata, one point in each, strata
    paired at random (McKay et al. 1979); a list parameter takes its values in equal shares, shuffled."""
    rng = np.random.default_rng(seed)
    columns: dict[str, list[Any]] = {}
    for key, value in parameters.items():
        if isinstance(value, Range):
            lo, hi = float(si_value(value.start)), float(si_value(value.stop))
            u = (rng.permutation(samples) + rng.random(samples)) / samples
            points = lo + u * (hi - lo)
            integer = isinstance(si_value(value.start), int) and isinstance(si_value(value.stop), int)
            columns[key] = [round(p) for p in points] if integer else points.tolist()
        else:
            columns[key] = [value[i] for i in rng.permutation(np.arange(samples) % len(value))]
    return [{k: columns[k][i] for k in parameters} for i in range(samples)]


def _listed(parameters: dict[str, Any], path: Path) -> list[dict[str, Any]]:
    """Case k takes every parameter's k-th value; ``ModelFileError`` unless each is a list of one length."""
    lengths = {k: len(v) for k, v in parameters.items() if not isinstance(v, Range)}
    for key, value in parameters.items():
        if isinstance(value, Range) or lengths[key] != max(lengths.values()):
            raise ModelFileError(
                f'sampling = "list" takes each parameter as a list of values, all of one length (case k takes '
                f"the k-th of each); the lengths are {lengths} and ranges are not lists",
                path=str(path),
                field=f"parameters.{key}",
            )
    count = next(iter(lengths.values()))
    return [{k: v[i] for k, v in parameters.items()} for i in range(count)]


def load_study(path: str | Path) -> Study:
    """Reads and validates a study file and its base model file; ``ModelFileError`` naming the file, line and field
    on any problem, including a case whose overrides make the model invalid for every case (checked on the first)."""
    path = Path(path)
    text, data = read_toml(path, "a study file needs a [study] table naming its model and a [parameters] table")
    try:
        spec = StudyFile.model_validate(data)
    except ValidationError as e:
        raise validation_error(e, str(path), SourceLines(text), [], root=StudyFile) from None
    model_path = (path.parent / spec.study.model).resolve()
    load_model_file(model_path)  # the base model must be valid by itself
    parameters = spec.parameters
    if spec.study.sampling == "grid":
        try:
            axes = {k: (_grid_values(v) if isinstance(v, Range) else list(v)) for k, v in parameters.items()}
        except ValueError as e:
            raise ModelFileError(str(e), path=str(path), field="parameters") from None
        points = [dict(zip(axes, combo, strict=True)) for combo in itertools.product(*axes.values())]
    elif spec.study.sampling == "list":
        points = _listed(parameters, path)
    else:
        points = _latin_hypercube(parameters, spec.study.samples or 1, spec.study.seed)
    width = len(str(len(points)))
    cases = tuple(
        Case(
            f"case_{i:0{width}d}",
            tuple(f"{k}={_toml_value(v)}" for k, v in point.items()),
            {k: si_value(v) for k, v in point.items()},
        )
        for i, point in enumerate(points)
    )
    return Study(path, model_path, spec, cases)
