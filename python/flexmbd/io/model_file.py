"""Model files (TOML): everything the Python API can build, plus the solver, report and fatigue settings of a run.

Plain numbers are SI (m, kg, s, N, Pa, rad); a value may carry its unit as a string ("207 GPa", "1 mm", "20 g",
"90 deg"), converted with pint (``flexmbd.units``). The file is validated with pydantic; every error names the file,
the line, the field, the bad value and what is allowed (``ModelFileError``). ``docs/model_files.md`` describes every
table; ``examples/seed/seed.toml`` is a complete example.

Named items are tables keyed by their name: ``[material.steel]``, ``[section.wire]``, ``[beam.FB]``,
``[rigid_body.RB]``, ``[joint.clamp]``, ``[load.push]``, ``[spring.k1]``, ``[sensor.tip]``. A point on the model
(a *marker*) is an inline table: ``{ ground = [x, y] }``, ``{ body = "RB", local = [x, y] }``,
``{ beam = "FB", s = 0.2 }`` (arc length, or ``"start"``/``"end"``) or ``{ beam = "FB", element = 0, xi = 0.5 }``
(local coordinate ξ ∈ [0, 1] of an element numbered from 0 along the beam).
"""

from __future__ import annotations

import collections
import copy
import itertools
import json
import math
import re
import sys
import tomllib
import typing
from pathlib import Path
from typing import Annotated, Any, Literal

from annotated_types import Ge, Le
from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    Strict,
    ValidationError,
    ValidationInfo,
    field_validator,
    model_validator,
)

from flexmbd.errors import ModelError, OptionsError
from flexmbd.model import time_functions as tf
from flexmbd.model.markers import BeamPoint, BodyPoint, Ground, Marker
from flexmbd.model.model import Model
from flexmbd.model.options import DEFAULTS, NewtonSettings, SolverOptions
from flexmbd.model.sections import (
    Material,
    Section,
    circular_section,
    hollow_circular_section,
    rectangular_section,
)
from flexmbd.units import (
    LENGTH,
    Acceleration,
    Angle,
    AngularVelocity,
    Force,
    Frequency,
    Length,
    LineLoad,
    Moment,
    NegativeLength,
    NonNegativeDamping,
    NonNegativeRotationalDamping,
    NonNegativeRotationalStiffness,
    NonNegativeStiffness,
    NonNegativeTime,
    Number,
    PositiveArea,
    PositiveDensity,
    PositiveInertia,
    PositiveLength,
    PositiveMass,
    PositivePressure,
    PositiveSecondMoment,
    PositiveTime,
    Time,
    Velocity,
    clipped,
    shown,
    to_si,
)

MAX_STEPS = 1e9  # time steps of a run: t_end / min(dt, output_interval)
Elements = Annotated[int, Strict(), Ge(1)]
Flag = Annotated[bool, Strict()]
Name = Annotated[str, Field(min_length=1)]


def _item_name(name: str) -> str:
    """A name of an item: it becomes part of sensor columns (CSV headers) and of paths in the results file."""
    if name in (".", "..") or re.search(r"[\x00-\x1f\x7f/,]", name):
        raise ValueError(
            f"{shown(name)} is not allowed as a name; a name is text without '/', ',' or control characters, "
            "and not '.' or '..'"
        )
    return name


ItemName = Annotated[Name, AfterValidator(_item_name)]
Point = tuple[Length, Length]


def _or_length(words: tuple[str, ...]) -> Any:
    def validate(value: Any) -> Any:
        if isinstance(value, str) and value in words:
            return value
        try:
            return to_si(value, LENGTH)
        except ValueError as e:
            raise ValueError(f"{e}, or one of {', '.join(repr(w) for w in words)}") from None

    return Annotated[float | str, BeforeValidator(validate)]


ArcLength = _or_length(("start", "end"))
FibrePosition = _or_length(("top", "bottom"))
# the collections of named items, in the order they are built
COLLECTIONS = ("material", "section", "beam", "rigid_body", "joint", "load", "spring", "sensor")


class ModelFileError(ModelError):
    """A model file (or an override of it) is invalid: ``path`` of the file, ``line`` (None when unknown or the
    value came from an override), ``field`` (dotted), and ``reason``, the message naming the bad value and what is
    allowed."""

    def __init__(self, message: str, *, path: str = "", line: int | None = None, field: str = "") -> None:
        where = ", ".join(
            p for p in (path, f"line {line}" if line else "", f"field {shown(field)}" if field else "") if p
        )
        super().__init__(f"{where}: {message}" if where else message)
        self.path, self.line, self.field, self.reason = path, line, field, message


class _Table(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


# --- time functions ---------------------------------------------------------------------------------------------
class ConstantFunction(_Table):
    """f(t) = value."""

    kind: Literal["constant"]
    value: Number = 1.0


class RampFunction(_Table):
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


class HarmonicFunction(_Table):
    """f(t) = offset + amplitude·sin(2π·frequency·t + phase), frequency in Hz ("16 rad/s" is 16/(2π) Hz)."""

    kind: Literal["harmonic"]
    amplitude: Number
    frequency: Annotated[Frequency, Ge(0)]
    phase: Angle = 0.0
    offset: Number = 0.0


class TabulatedFunction(_Table):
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


TimeFunction = Annotated[
    ConstantFunction | RampFunction | HarmonicFunction | TabulatedFunction, Field(discriminator="kind")
]


def _time_function(f: TimeFunction | None) -> tf.TimeFunction | None:
    if f is None:
        return None
    fields = f.model_dump(exclude={"kind"})
    return {
        "constant": tf.Constant,
        "ramp": tf.Ramp,
        "harmonic": tf.Harmonic,
        "tabulated": tf.Tabulated,
    }[f.kind](**fields)


# --- markers ------------------------------------------------------------------------------------------------------
class MarkerTable(_Table):
    """A point on the ground, on a rigid body or on a beam (exactly one of ``ground``, ``body``, ``beam``)."""

    ground: Point | None = None
    body: ItemName | None = None
    local: Point | None = None
    beam: ItemName | None = None
    s: ArcLength | None = None
    element: Annotated[int, Strict(), Ge(0)] | None = None
    xi: Annotated[Number, Ge(0), Le(1)] | None = None
    angle: Angle | None = None

    @model_validator(mode="after")
    def _one_place(self) -> MarkerTable:
        places = [k for k in ("ground", "body", "beam") if getattr(self, k) is not None]
        if len(places) != 1:
            raise ValueError(
                f"a marker names exactly one of ground = [x, y], body = NAME or beam = NAME; this one has "
                f"{', '.join(places) or 'none'}"
            )
        if self.beam is not None:
            if self.local is not None or self.angle is not None:
                raise ValueError("a beam marker takes s or element and xi, not local or angle")
            if (self.s is None) == (self.element is None) or (self.element is None) != (self.xi is None):
                raise ValueError("a beam marker takes either s (arc length) or both element and xi")
        elif self.s is not None or self.element is not None or self.xi is not None:
            raise ValueError("s, element and xi belong to beam markers only")
        if self.ground is not None and self.local is not None:
            raise ValueError("a ground marker takes ground = [x, y] and angle, not local")
        return self


# --- materials, sections, bodies ----------------------------------------------------------------------------------
class MaterialTable(_Table):
    """Linear elastic material."""

    youngs_modulus: PositivePressure
    density: PositiveDensity


class CircularSectionTable(_Table):
    shape: Literal["circular"]
    diameter: PositiveLength


class HollowCircularSectionTable(_Table):
    shape: Literal["hollow_circular"]
    outer_diameter: PositiveLength
    inner_diameter: PositiveLength

    @model_validator(mode="after")
    def _wall(self) -> HollowCircularSectionTable:
        if self.inner_diameter >= self.outer_diameter:
            inner, outer = self.inner_diameter, self.outer_diameter
            raise ValueError(f"inner_diameter = {inner} m must be smaller than outer_diameter = {outer} m")
        return self


class RectangularSectionTable(_Table):
    shape: Literal["rectangular"]
    width: PositiveLength
    height: PositiveLength


class GeneralSectionTable(_Table):
    shape: Literal["general"]
    area: PositiveArea
    second_moment: PositiveSecondMoment
    fibre_top: PositiveLength
    fibre_bottom: NegativeLength


SectionTable = Annotated[
    CircularSectionTable | HollowCircularSectionTable | RectangularSectionTable | GeneralSectionTable,
    Field(discriminator="shape"),
]


def _section(table: SectionTable) -> Section:
    fields = table.model_dump(exclude={"shape"})
    return {
        "circular": circular_section,
        "hollow_circular": hollow_circular_section,
        "rectangular": rectangular_section,
        "general": Section,
    }[table.shape](**fields)


class BeamTable(_Table):
    """A beam along the polyline ``points``, meshed into ``elements`` ANCF elements."""

    points: Annotated[list[Point], Field(min_length=2)]
    elements: Elements
    section: ItemName
    material: ItemName
    damping_beta: NonNegativeTime = 0.0
    axial_strain: Literal["engineering", "green"] = "engineering"
    curvature: Literal["material", "geometric"] = "material"
    axial_points: Annotated[int, Strict(), Ge(2), Le(5)] = 3
    bending_points: Annotated[int, Strict(), Ge(2), Le(5)] = 3

    @model_validator(mode="after")
    def _finite_length(self) -> BeamTable:
        if not math.isfinite(sum(itertools.starmap(math.dist, itertools.pairwise(self.points)))):
            raise ValueError(f"points = {shown(self.points)} give a length beyond the floating-point range (1.8e308 m)")
        return self


class RigidBodyTable(_Table):
    mass: PositiveMass
    inertia: PositiveInertia
    position: Point
    angle: Angle = 0.0
    velocity: tuple[Velocity, Velocity, AngularVelocity] = (0.0, 0.0, 0.0)


# --- joints -------------------------------------------------------------------------------------------------------
class ClampJoint(_Table):
    type: Literal["clamp"]
    at: MarkerTable


class PinToGroundJoint(_Table):
    type: Literal["pin_to_ground"]
    at: MarkerTable


class RevoluteJoint(_Table):
    type: Literal["revolute"]
    a: MarkerTable
    b: MarkerTable


class WeldJoint(_Table):
    type: Literal["weld"]
    a: MarkerTable
    b: MarkerTable


class PrismaticJoint(_Table):
    type: Literal["prismatic"]
    a: MarkerTable
    b: MarkerTable
    axis_angle: Angle = 0.0


class PrescribedMotion(_Table):
    """x(t), y(t) [m] and θ(t) [rad] of a rigid body's centre of mass (at least one)."""

    type: Literal["prescribed_motion"]
    body: ItemName
    x: TimeFunction | None = None
    y: TimeFunction | None = None
    theta: TimeFunction | None = None

    @model_validator(mode="after")
    def _any(self) -> PrescribedMotion:
        if self.x is None and self.y is None and self.theta is None:
            raise ValueError("give at least one of x, y, theta")
        return self


class PrescribedNode(_Table):
    """One coordinate of a beam node (numbered from 0 along the beam) as a function of time [m or –]."""

    type: Literal["prescribed_node"]
    beam: ItemName
    node: Annotated[int, Strict(), Ge(0)]
    coordinate: Literal["x", "y", "slope_x", "slope_y"]
    function: TimeFunction


JointTable = Annotated[
    ClampJoint | PinToGroundJoint | RevoluteJoint | WeldJoint | PrismaticJoint | PrescribedMotion | PrescribedNode,
    Field(discriminator="type"),
]


# --- loads, springs, sensors --------------------------------------------------------------------------------------
class ForceLoad(_Table):
    """F(t) = f(t)·force [N], global or, with ``follower``, in the marker's frame."""

    type: Literal["force"]
    at: MarkerTable
    force: tuple[Force, Force]
    follower: Flag = False
    function: TimeFunction | None = None


class MomentLoad(_Table):
    type: Literal["moment"]
    at: MarkerTable
    moment: Moment
    function: TimeFunction | None = None


class DistributedLoad(_Table):
    """f(t)·load [N/m] per unit reference length along a whole beam, global frame."""

    type: Literal["distributed"]
    beam: ItemName
    load: tuple[LineLoad, LineLoad]
    function: TimeFunction | None = None


LoadTable = Annotated[ForceLoad | MomentLoad | DistributedLoad, Field(discriminator="type")]


class TranslationalSpring(_Table):
    type: Literal["translational"]
    a: MarkerTable
    b: MarkerTable
    stiffness: NonNegativeStiffness
    damping: NonNegativeDamping = 0.0
    rest_length: Annotated[Length, Ge(0)] | None = None


class RotationalSpring(_Table):
    type: Literal["rotational"]
    a: MarkerTable
    b: MarkerTable
    stiffness: NonNegativeRotationalStiffness
    damping: NonNegativeRotationalDamping = 0.0
    rest_angle: Angle | None = None


SpringTable = Annotated[TranslationalSpring | RotationalSpring, Field(discriminator="type")]


class KinematicSensor(_Table):
    """Position [m], velocity [m/s] or acceleration [m/s²] of a marker: columns NAME_x, NAME_y (_vx/_vy, _ax/_ay)."""

    type: Literal["position", "velocity", "acceleration"]
    at: MarkerTable


class StrainSensor(_Table):
    """ε, κ [1/m], N [N], M [N·m] at a beam point: columns NAME_strain, NAME_curvature, NAME_axial_force,
    NAME_bending_moment."""

    type: Literal["strain"]
    at: MarkerTable


class StressSensor(_Table):
    """Fibre stress σ = E(ε − yκ) [Pa] at a beam point and fibre y [m] (or the outer fibre "top"/"bottom"):
    column NAME."""

    type: Literal["stress"]
    at: MarkerTable
    fibre: FibrePosition = "top"
    curvature: Literal["exact", "small_strain"] = "exact"


class ReactionSensor(_Table):
    """A joint's reaction on its first marker's body: columns NAME_fx, NAME_fy [N], NAME_mz [N·m]."""

    type: Literal["reaction"]
    joint: ItemName


SensorTable = Annotated[KinematicSensor | StrainSensor | StressSensor | ReactionSensor, Field(discriminator="type")]


# --- run settings -------------------------------------------------------------------------------------------------
_DYNAMIC = DEFAULTS["dynamic"]
_NEWTON = _DYNAMIC["newton"]


class NewtonTable(_Table):
    """Newton settings; defaults and ranges are the core's (``flexmbd.model.options``)."""

    relative_tolerance: Number = _NEWTON["relative_tolerance"]
    absolute_tolerance: Number = _NEWTON["absolute_tolerance"]
    multiplier_tolerance: Number | None = _NEWTON["multiplier_tolerance"]
    constraint_tolerance: Length = _NEWTON["constraint_tolerance"]
    max_iterations: Annotated[int, Strict(), Ge(1), Le(1000)] = _NEWTON["max_iterations"]
    modified: Flag = _NEWTON["modified"]


class SolverTable(_Table):
    """Generalized-α time integration from t = 0 to ``t_end``."""

    t_end: PositiveTime
    dt: PositiveTime = Field(_DYNAMIC["dt"], validate_default=True)
    rho_inf: Number = _DYNAMIC["rho_inf"]
    output_interval: PositiveTime | None = _DYNAMIC["output_interval"]
    min_step: PositiveTime | None = _DYNAMIC["min_step"]
    newton: NewtonTable = NewtonTable()

    @field_validator("dt", "output_interval")
    @classmethod
    def _steps(cls, step: float | None, info: ValidationInfo) -> float | None:
        t_end = info.data.get("t_end")
        if step is None or t_end is None:
            return step
        if info.field_name == "dt" and step > t_end:
            raise ValueError(f"dt = {step} s must not be larger than t_end = {t_end} s")
        if t_end / step > MAX_STEPS:  # the steps also end at every output
            raise ValueError(
                f"{info.field_name} = {step} s divides t_end = {t_end} s into {t_end / step:.3g} steps; at most "
                f"{MAX_STEPS:.0e} are allowed"
            )
        return step

    @field_validator("min_step")
    @classmethod
    def _min_step(cls, min_step: float | None, info: ValidationInfo) -> float | None:
        dt = info.data.get("dt")
        if min_step is not None and dt is not None and min_step > dt:
            raise ValueError(f"min_step = {min_step} s must not be larger than dt = {dt} s")
        return min_step

    def options(self, record_state: bool) -> SolverOptions:
        newton = NewtonSettings(**self.newton.model_dump())
        return SolverOptions(
            dt=self.dt,
            rho_inf=self.rho_inf,
            output_interval=self.output_interval,
            record_state=record_state,
            min_step=self.min_step,
            newton=newton,
        )


class MeshStudyTable(_Table):
    """The model re-run with ``beam`` meshed into each of ``elements``; ``sensor`` (a sensor column) compared."""

    beam: ItemName
    elements: Annotated[list[Elements], Field(min_length=1)]
    sensor: ItemName


class ReportTable(_Table):
    """What the report shows: stress distributions at ``times`` [s] (None: 6 evenly spaced), evaluated at
    ``points_per_element`` points; ``frames`` of the animation; the first ``modes`` natural frequencies; every
    ``paraview_stride``-th output in the ParaView series."""

    enabled: Flag = True
    times: list[NonNegativeTime] | None = None
    points_per_element: Annotated[int, Strict(), Ge(2), Le(50)] = 5
    frames: Annotated[int, Strict(), Ge(2), Le(1000)] = 100
    modes: Annotated[int, Strict(), Ge(0), Le(50)] = 3
    paraview_stride: Annotated[int, Strict(), Ge(1), Le(1_000_000)] = 1
    mesh_study: MeshStudyTable | None = None


class FatigueTable(_Table):
    """Fatigue of ``beam`` per repeat of the simulated history: S–N curve and mean-stress correction in the short
    forms of ``flexmbd.post.fatigue.parse_sn_curve`` / ``parse_mean_stress``, checked here as the CLI checks them
    (a stress is a plain number in Pa or a number with its unit, "eurocode3:71 MPa")."""

    beam: Name
    sn: Name
    mean_stress: Name = "none"

    @field_validator("sn")
    @classmethod
    def _curve(cls, text: str) -> str:
        from flexmbd.post.fatigue import parse_sn_curve

        try:
            parse_sn_curve(text)
        except ValueError as e:
            raise ValueError(f"{shown(text)}: {e}") from None
        return text

    @field_validator("mean_stress")
    @classmethod
    def _correction(cls, text: str) -> str:
        from flexmbd.post.fatigue import parse_mean_stress

        try:
            parse_mean_stress(text)
        except ValueError as e:
            raise ValueError(f"{shown(text)}: {e}") from None
        return text


class ModelFile(_Table):
    """A whole model file."""

    title: str = ""
    description: str = ""
    assumptions: list[str] = []
    gravity: tuple[Acceleration, Acceleration] = (0.0, -9.81)
    material: dict[ItemName, MaterialTable] = {}
    section: dict[ItemName, SectionTable] = {}
    beam: dict[ItemName, BeamTable] = {}
    rigid_body: dict[ItemName, RigidBodyTable] = {}
    joint: dict[ItemName, JointTable] = {}
    load: dict[ItemName, LoadTable] = {}
    spring: dict[ItemName, SpringTable] = {}
    sensor: dict[ItemName, SensorTable] = {}
    solver: SolverTable
    report: ReportTable = ReportTable()
    fatigue: FatigueTable | None = None


# --- reading ------------------------------------------------------------------------------------------------------
class LoadedModel:
    """A validated model file: ``data`` (the TOML document after overrides, as written), ``spec`` (the validated
    tables, SI values), ``path`` and the overrides applied; ``build()`` makes the ``Model``."""

    def __init__(
        self, path: str, data: dict[str, Any], spec: ModelFile, overrides: list[str], lines: SourceLines
    ) -> None:
        self.path, self.data, self.spec, self.overrides, self._lines = path, data, spec, overrides, lines

    def variant(self, override: str) -> LoadedModel:
        """This model with one more ``key=value`` override (e.g. another mesh)."""
        data = copy.deepcopy(self.data)
        applied = apply_override(data, override, self.path)
        return _validated(self.path, data, [*self.overrides, applied], self._lines)

    def mesh_variant(self, elements: int) -> LoadedModel:
        """This model with the mesh study's beam meshed into ``elements`` elements."""
        study = self.spec.report.mesh_study
        assert study is not None, "the file defines no mesh study"
        return self.variant(f"beam.{study.beam}.elements={elements}")

    def prepare(self) -> Model:
        """Everything ``flexmbd run`` does before it simulates, so that ``flexmbd check`` refuses what the run would:
        the model, the solver options and the model of every mesh-study run; ``ModelFileError`` at the first
        problem."""
        model = self.build()
        try:
            model.check_simulation(self.spec.solver.t_end, self.spec.solver.options(record_state=True))
        except OptionsError as e:  # the core names the option
            raise self.error(("solver", *(e.option or "").split(".")), str(e)) from None
        study = self.spec.report.mesh_study
        if study is None:
            return model
        for n in study.elements:
            try:
                self.mesh_variant(n).build()
            except ModelFileError as e:
                where = f"field {shown(e.field)}" + (f", line {e.line}" if e.line else "")
                raise self.error(
                    ("report", "mesh_study", "elements"),
                    f"the mesh study's run with {n} elements in beam {shown(study.beam)} cannot be built: "
                    f"{where}: {e.reason}",
                ) from None
        return model

    def error(self, field: tuple[str | int, ...], message: str) -> ModelFileError:
        """An error at ``field`` (a path into the document), located in the file or in the override."""
        dotted = ".".join(map(str, field))
        for override in self.overrides:
            key = _override_field(override)
            if dotted == key or dotted.startswith(key + "."):  # the value at fault came from the override
                return ModelFileError(f"{message} (set by --set {clipped(override)})", path=self.path, field=dotted)
        return ModelFileError(message, path=self.path, line=self._lines.find(field), field=dotted)

    def build(self) -> Model:
        """The ``Model`` this file describes; cross-references and the model's own checks raise ``ModelFileError``
        at the item concerned."""
        spec = self.spec
        model = Model(gravity=spec.gravity)
        for name, section in spec.section.items():
            try:
                _section(section)
            except ModelError as e:
                raise self.error(("section", name), str(e)) from None
            except OverflowError:
                raise self.error(
                    ("section", name), "the section is too large: its second moment of area overflows (> 1.8e308 m⁴)"
                ) from None
        for name, beam in spec.beam.items():
            for key, known in (("section", spec.section), ("material", spec.material)):
                if getattr(beam, key) not in known:
                    ref = shown(getattr(beam, key))
                    raise self.error(
                        ("beam", name, key),
                        f"no {key} named {ref}; defined: {_names(known)} (add a [{key}.NAME] table)",
                    )
        steps = [
            *(("beam", n, self._add_beam) for n in spec.beam),
            *(("rigid_body", n, self._add_rigid_body) for n in spec.rigid_body),
            *(("joint", n, self._add_joint) for n in spec.joint),
            *(("load", n, self._add_load) for n in spec.load),
            *(("spring", n, self._add_spring) for n in spec.spring),
            *(("sensor", n, self._add_sensor) for n in spec.sensor),
        ]
        for kind, name, add in steps:
            try:
                add(model, name, getattr(spec, kind)[name])
            except ModelFileError:
                raise
            except ModelError as e:
                raise self.error((kind, name), str(e)) from None
            except ArithmeticError as e:  # e.g. a length times the element count beyond the float range
                raise self.error(
                    (kind, name), f"its values overflow the floating-point range (±1.8e308): {e}"
                ) from None
        try:
            system = model.assemble()
        except ModelError as e:  # the core names the item at fault
            kinds = [k for k in COLLECTIONS if e.item is not None and e.item in getattr(spec, k)]
            if kinds:
                raise self.error((kinds[0], str(e.item)), str(e)) from None
            raise ModelFileError(str(e), path=self.path) from None
        columns = [column for column, *_ in system.sensor_columns]
        twice = [c for c, n in collections.Counter(columns).items() if n > 1]
        if twice:  # the results file keeps one dataset per column
            owners = [n for n in spec.sensor if twice[0] == n or twice[0].startswith(f"{n}_")]
            raise self.error(
                ("sensor", owners[-1]),
                f"the sensor column {shown(twice[0])} is made by sensors {_names(owners)}; sensor columns must be "
                "unique (rename one of the sensors)",
            )
        self._check_run_settings(model, columns)
        return model

    # builders of the items
    def _marker(self, model: Model, field: tuple[str, ...], m: MarkerTable) -> Marker:
        if m.ground is not None:
            return Ground(m.ground, m.angle or 0.0)
        if m.body is not None:
            if m.body not in model.rigid_bodies:
                raise self.error(
                    (*field, "body"), f"no rigid body named {shown(m.body)}; defined: {_names(model.rigid_bodies)}"
                )
            return BodyPoint(m.body, m.local or (0.0, 0.0), m.angle or 0.0)
        assert m.beam is not None
        if m.beam not in model.beams:
            raise self.error((*field, "beam"), f"no beam named {shown(m.beam)}; defined: {_names(model.beams)}")
        beam = model.beams[m.beam]
        if m.element is not None:
            if m.element >= beam.elements:
                raise self.error(
                    (*field, "element"),
                    f"element = {shown(m.element)} is not allowed; beam {shown(m.beam)} has elements 0 … "
                    f"{beam.elements - 1}",
                )
            return BeamPoint(m.beam, beam.geometry.arc_length(m.element, m.xi or 0.0))
        s = {"start": 0.0, "end": beam.length}.get(m.s, m.s)  # type: ignore[arg-type]
        if not 0.0 <= float(s) <= beam.length * (1 + 1e-12):  # type: ignore[arg-type]
            raise self.error(
                (*field, "s"), f"s = {m.s} m is not allowed; beam '{m.beam}' runs from s = 0 to {beam.length} m"
            )
        return BeamPoint(m.beam, float(s))  # type: ignore[arg-type]

    def _add_beam(self, model: Model, name: str, b: BeamTable) -> None:
        spec = self.spec
        material = spec.material[b.material]
        model.add_beam(
            name,
            b.points,
            b.elements,
            _section(spec.section[b.section]),
            Material(youngs_modulus=material.youngs_modulus, density=material.density, name=b.material),
            damping_beta=b.damping_beta,
            axial_strain=b.axial_strain,
            curvature=b.curvature,
            axial_points=b.axial_points,
            bending_points=b.bending_points,
        )

    def _add_rigid_body(self, model: Model, name: str, b: RigidBodyTable) -> None:
        model.add_rigid_body(name, b.mass, b.inertia, b.position, angle=b.angle, velocity=b.velocity)

    def _add_joint(self, model: Model, name: str, j: JointTable) -> None:
        field = ("joint", name)
        if isinstance(j, ClampJoint | PinToGroundJoint):
            add = model.add_clamp if isinstance(j, ClampJoint) else model.add_pin_to_ground
            add(name, self._marker(model, (*field, "at"), j.at))
            return
        if isinstance(j, PrescribedMotion):
            if j.body not in model.rigid_bodies:
                raise self.error(
                    (*field, "body"), f"no rigid body named {shown(j.body)}; defined: {_names(model.rigid_bodies)}"
                )
            model.add_prescribed_motion(
                name, j.body, x=_time_function(j.x), y=_time_function(j.y), theta=_time_function(j.theta)
            )
            return
        if isinstance(j, PrescribedNode):
            if j.beam not in model.beams:
                raise self.error((*field, "beam"), f"no beam named {shown(j.beam)}; defined: {_names(model.beams)}")
            if j.node > model.beams[j.beam].elements:
                raise self.error(
                    (*field, "node"),
                    f"node = {shown(j.node)} is not allowed; beam {shown(j.beam)} has nodes 0 … "
                    f"{model.beams[j.beam].elements}",
                )
            model.add_prescribed_node(name, j.beam, j.node, j.coordinate, _time_function(j.function))
            return
        a, b = self._marker(model, (*field, "a"), j.a), self._marker(model, (*field, "b"), j.b)
        if isinstance(j, PrismaticJoint):
            model.add_prismatic(name, a, b, axis_angle=j.axis_angle)
        else:
            (model.add_revolute if isinstance(j, RevoluteJoint) else model.add_weld)(name, a, b)

    def _add_load(self, model: Model, name: str, load: LoadTable) -> None:
        f = _time_function(load.function)
        if isinstance(load, DistributedLoad):
            if load.beam not in model.beams:
                raise self.error(
                    ("load", name, "beam"), f"no beam named {shown(load.beam)}; defined: {_names(model.beams)}"
                )
            model.add_distributed_load(name, load.beam, load.load, function=f)
            return
        at = self._marker(model, ("load", name, "at"), load.at)
        if isinstance(load, ForceLoad):
            model.add_force(name, at, load.force, follower=load.follower, function=f)
        else:
            model.add_moment(name, at, load.moment, function=f)

    def _add_spring(self, model: Model, name: str, s: SpringTable) -> None:
        a, b = self._marker(model, ("spring", name, "a"), s.a), self._marker(model, ("spring", name, "b"), s.b)
        if isinstance(s, TranslationalSpring):
            model.add_spring(name, a, b, s.stiffness, damping=s.damping, rest_length=s.rest_length)
        else:
            model.add_torsion_spring(name, a, b, s.stiffness, damping=s.damping, rest_angle=s.rest_angle)

    def _add_sensor(self, model: Model, name: str, s: SensorTable) -> None:
        if isinstance(s, ReactionSensor):
            if s.joint not in self.spec.joint:
                raise self.error(
                    ("sensor", name, "joint"), f"no joint named {shown(s.joint)}; defined: {_names(self.spec.joint)}"
                )
            model.add_reaction_sensor(name, s.joint)
            return
        at = self._marker(model, ("sensor", name, "at"), s.at)
        if isinstance(s, KinematicSensor):
            model.add_sensor(name, s.type, at)
            return
        if not isinstance(at, BeamPoint):
            raise self.error(("sensor", name, "at"), f"a {s.type} sensor needs a beam marker {{ beam = NAME, s = … }}")
        if isinstance(s, StrainSensor):
            model.add_strain_sensor(name, at.beam, at.arc_length)
        else:
            model.add_stress_sensor(name, at.beam, at.arc_length, s.fibre, curvature=s.curvature)

    def _check_run_settings(self, model: Model, columns: list[str]) -> None:
        study = self.spec.report.mesh_study
        if study is not None:
            if study.beam not in model.beams:
                raise self.error(
                    ("report", "mesh_study", "beam"),
                    f"no beam named {shown(study.beam)}; defined: {_names(model.beams)}",
                )
            if study.sensor not in columns:
                raise self.error(
                    ("report", "mesh_study", "sensor"),
                    f"no sensor column named {shown(study.sensor)}; the model's sensor columns are {_names(columns)}",
                )
        fatigue = self.spec.fatigue
        if fatigue is not None and fatigue.beam not in model.beams:
            raise self.error(
                ("fatigue", "beam"), f"no beam named {shown(fatigue.beam)}; defined: {_names(model.beams)}"
            )
        times = self.spec.report.times or []
        late = [t for t in times if t > self.spec.solver.t_end]
        if late:
            raise self.error(
                ("report", "times"), f"times {shown(late)} s lie after solver.t_end = {self.spec.solver.t_end} s"
            )


def _overlap(field: str, key: str) -> bool:
    """Whether one dotted path lies within the other (a schema error may sit above an override that created keys:
    ``beam.FB.typo.x=1`` fails at ``beam.FB.typo``)."""
    return field == key or field.startswith(key + ".") or key.startswith(field + ".")


def _names(items: Any) -> str:
    names = sorted(items)
    return ", ".join(map(shown, names)) if names else "none"


def load_model_file(path: str | Path, overrides: typing.Sequence[str] = ()) -> LoadedModel:
    """Reads, overrides and validates a model file. ``overrides`` are ``key=value`` strings (``beam.FB.elements=12``;
    the item name may be left out when the file has one item of that kind: ``beam.elements=12``); the value is
    read as TOML (``12``, ``"207 GPa"``, ``[0, 0.4]``) or, failing that, as a string. ``ModelFileError`` on any
    problem."""
    name = str(path)
    text, data = read_toml(path, "a model file needs at least a [solver] table with t_end and the model's items")
    applied = [apply_override(data, o, name) for o in overrides]
    return _validated(name, data, applied, SourceLines(text))


def read_toml(path: str | Path, needs: str) -> tuple[str, dict[str, Any]]:
    """The text and the parsed document of a TOML file; ``ModelFileError`` naming the file (and the line) when it
    cannot be read or is not TOML. ``needs`` says what an empty file lacks."""
    name = str(path)
    try:
        raw = Path(path).read_bytes()
    except OSError as e:
        raise ModelFileError(f"cannot read the file: {e.strerror or e}", path=name) from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise ModelFileError("not a text file (not UTF-8); the file must be TOML text", path=name) from None
    if not text.strip():
        raise ModelFileError(f"the file is empty; {needs}", path=name)
    try:
        return text, tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        message = str(e)
        found = re.search(r"\(at line (\d+), column \d+\)", message)
        line = int(found.group(1)) if found else None
        reason = re.sub(r"\s*\(at line \d+, column \d+\)", "", message) or "invalid TOML"
        raise ModelFileError(f"not valid TOML: {reason}", path=name, line=line) from None
    except ValueError:  # an integer with more digits than Python reads
        limit = sys.get_int_max_str_digits()
        long = re.search(rf"\d{{{limit + 1},}}", text)
        line = text.count("\n", 0, long.start()) + 1 if long else None
        raise ModelFileError(f"not valid TOML: a number has more than {limit} digits", path=name, line=line) from None


def _validated(path: str, data: dict[str, Any], applied: list[str], lines: SourceLines) -> LoadedModel:
    try:
        spec = ModelFile.model_validate(data)
    except ValidationError as e:
        raise validation_error(e, path, lines, applied) from None
    return LoadedModel(path, data, spec, applied, lines)


def _override_parts(data: dict[str, Any], override: str) -> tuple[list[str], str] | None:
    """The key of ``key=value`` as its parts, and the value text (None without '='). An item name is matched
    against the names in ``data`` first, so that a name with '.' or '=' needs no quotes (``beam.a.b.elements=4``
    sets the elements of beam 'a.b'); a key part may also be quoted as in TOML (``beam."a.b".elements=4``)."""
    kind, dot, rest = override.partition(".")
    items = data.get(kind.strip()) if dot and kind.strip() in COLLECTIONS else None
    for name in sorted(items, key=len, reverse=True) if isinstance(items, dict) else ():
        for written in (name, json.dumps(name, ensure_ascii=False), f"'{name}'"):
            if rest.startswith(f"{written}."):
                key, eq, text = rest[len(written) + 1 :].partition("=")
                if eq:
                    return [kind.strip(), name, *_split_key(key)], text
    found = re.fullmatch(rf"((?:{_STRING}|[^=\"'])*)=(.*)", override, re.DOTALL)
    return (list(_split_key(found.group(1))), found.group(2)) if found else None


def _override_field(override: str) -> str:
    """The dotted field that an applied override (as ``apply_override`` returns it) sets."""
    found = re.match(rf"(?:{_STRING}|[^=\"'])*", override)
    return ".".join(_split_key(found.group() if found else override))


def _written_key(part: str) -> str:
    """A key part as written in an override: quoted if it holds '.', '=' or quotes."""
    return json.dumps(part, ensure_ascii=False) if re.search(r"[.=\"']", part) else part


def apply_override(data: dict[str, Any], override: str, path: str = "") -> str:
    """Sets ``key=value`` in the document ``data`` in place; returns it with the item name filled in (and quoted
    if it holds '.' or '=')."""
    split = _override_parts(data, override)
    if split is None or not all(split[0]):
        raise ModelFileError(
            f"--set {shown(override)} is not of the form key=value (e.g. beam.FB.elements=12)", path=path
        )
    parts, text = split
    override = shown(override)
    try:
        value = tomllib.loads(f"v = {text}")["v"]
    except ValueError:  # not TOML (or a number TOML cannot hold): the text itself
        value = text.strip()
    node: Any = data
    full: list[str] = []
    for i, part in enumerate(parts):
        if i == 1 and full[0] in COLLECTIONS and isinstance(node, dict) and part not in node:
            # the item name left out: there must be exactly one item of this kind
            if len(node) != 1:
                raise ModelFileError(
                    f"--set {override}: no {full[0]} named {shown(part)}; defined: {_names(node)}", path=path
                )
            only = next(iter(node))
            node = node[only]
            full.append(only)
        full.append(part)
        if i == len(parts) - 1:
            if not isinstance(node, dict):
                raise ModelFileError(f"--set {override}: {shown('.'.join(full[:-1]))} is not a table", path=path)
            node[part] = value
        else:
            node = node.setdefault(part, {}) if isinstance(node, dict) else None
            if not isinstance(node, dict):
                raise ModelFileError(f"--set {override}: {shown('.'.join(full))} is not a table", path=path)
    return f"{'.'.join(map(_written_key, full))}={text}"


# --- error locations ----------------------------------------------------------------------------------------------
_TAGS = ("type", "kind", "shape")


class SourceLines:
    """The line on which each dotted key of a TOML document is written (tables, keys, keys of inline tables)."""

    def __init__(self, text: str) -> None:
        self._at: dict[tuple[str, ...], int] = {}
        table: tuple[str, ...] = ()
        depth = 0  # brackets still open from a value spanning lines
        in_string = False  # inside a multi-line string
        for number, line in enumerate(text.splitlines(), 1):
            opens_or_closes = (line.count('"""') + line.count("'''")) % 2 == 1
            if in_string:
                in_string = not opens_or_closes
                continue
            in_string = opens_or_closes
            code = _without_comment(line)
            blanked = re.sub(_STRING, '""', code)
            if depth:
                depth += blanked.count("[") + blanked.count("{") - blanked.count("]") - blanked.count("}")
                continue
            header = re.fullmatch(r"\[\[?(.+?)\]\]?", code)
            if header:
                table = _split_key(header.group(1))
                for n in range(1, len(table) + 1):
                    self._at.setdefault(table[:n], number)
                continue
            key = re.match(r"([^=]+?)\s*=", code)
            if key:
                path = (*table, *_split_key(key.group(1)))
                self._at.setdefault(path, number)
                for inner in re.finditer(r"[{,]\s*([A-Za-z0-9_\-]+)\s*=", code):
                    self._at.setdefault((*path, inner.group(1)), number)
                depth = blanked.count("[") + blanked.count("{") - blanked.count("]") - blanked.count("}")

    def find(self, field: tuple[str | int, ...]) -> int | None:
        """The line of ``field`` or of the nearest enclosing key that is written in the file."""
        keys = tuple(str(k) for k in field if not isinstance(k, int))
        for n in range(len(keys), 0, -1):
            if keys[:n] in self._at:
                return self._at[keys[:n]]
        return None


_STRING = r"\"(?:[^\"\\]|\\.)*\"|'[^']*'"


def _without_comment(line: str) -> str:
    """The line without its comment (a # outside strings), stripped."""
    for found in re.finditer(rf"{_STRING}|#", line):
        if found.group() == "#":
            return line[: found.start()].strip()
    return line.strip()


def _split_key(key: str) -> tuple[str, ...]:
    """The parts of a dotted TOML key (bare or quoted); an empty part stays empty."""
    parts = [""]
    for token in re.findall(rf"{_STRING}|[^.\"']+|.", key):
        if token == ".":
            parts.append("")
        else:
            parts[-1] += token.strip()
    return tuple(p[1:-1] if len(p) > 1 and p[0] == p[-1] and p[0] in "\"'" else p for p in parts)


def _unwrap(annotation: Any) -> Any:
    while True:
        if typing.get_origin(annotation) is Annotated:
            annotation = typing.get_args(annotation)[0]
            continue
        members = [a for a in typing.get_args(annotation) if a is not type(None)]
        if typing.get_origin(annotation) in (typing.Union, type(int | str)) and len(members) == 1:
            annotation = members[0]
            continue
        return annotation


def _tables(annotation: Any) -> dict[str, type[BaseModel]]:
    """The tables of a tagged union by their tag value ({} if ``annotation`` is not one)."""
    members = typing.get_args(_unwrap(annotation))
    tagged = {}
    for member in members:
        if isinstance(member, type) and issubclass(member, BaseModel):
            for tag in _TAGS:
                if tag in member.model_fields:
                    for value in typing.get_args(member.model_fields[tag].annotation):
                        tagged[value] = member
    return tagged


def _walk(loc: tuple[str | int, ...], root: type[BaseModel]) -> tuple[tuple[str | int, ...], Any]:
    """The document path of a pydantic error location (tags of unions removed) and the annotation found there."""
    annotation: Any = root
    shown: list[str | int] = []
    for key in loc:
        tagged = _tables(annotation)
        if isinstance(key, str) and key in tagged:
            annotation = tagged[key]
            continue
        annotation = _unwrap(annotation)
        origin = typing.get_origin(annotation)
        if isinstance(annotation, type) and issubclass(annotation, BaseModel):
            info = annotation.model_fields.get(str(key))
            annotation = info.annotation if info else None
        elif origin is dict:
            annotation = typing.get_args(annotation)[1]
        elif origin in (list, tuple):
            args = typing.get_args(annotation)
            annotation = args[key] if origin is tuple and isinstance(key, int) and key < len(args) else args[0]
        else:
            annotation = None
        shown.append(key)
    return tuple(shown), annotation


def _explain(error: dict[str, Any], root: type[BaseModel]) -> tuple[tuple[str | int, ...], str]:
    loc = tuple(error["loc"])
    if loc[-1:] == ("[key]",):  # the name of an item
        loc = loc[:-1]
    field, _ = _walk(loc, root)
    kind, value = error["type"], error.get("input")
    if kind == "missing":
        return field, f"the required field '{field[-1]}' is missing"
    if kind == "extra_forbidden":
        _, parent = _walk(loc[:-1], root)
        parent = _unwrap(parent)
        allowed = list(parent.model_fields) if isinstance(parent, type) and issubclass(parent, BaseModel) else []
        return field, f"unknown field {shown(field[-1])}; the fields allowed here are {', '.join(allowed)}"
    if kind in ("union_tag_not_found", "union_tag_invalid"):
        tag = error["ctx"]["discriminator"].strip("'")
        tags = ", ".join(f"'{t}'" for t in _tables(_walk(loc, root)[1]))
        if kind == "union_tag_not_found":
            return field, f"the table needs {tag} = one of {tags}"
        return (*field, tag), f"{tag} = {shown(error['ctx']['tag'])} is not allowed; use one of {tags}"
    message = error["msg"].removeprefix("Value error, ")
    if kind in ("model_type", "dict_type") and not isinstance(value, dict):
        message = "expected a table"
    got = shown(value) if not isinstance(value, dict) else "a table"
    return field, f"{message}; got {got}" if "got" not in message and kind != "value_error" else message


def validation_error(
    e: ValidationError, path: str, lines: SourceLines, applied: list[str], root: type[BaseModel] | None = None
) -> ModelFileError:
    """A ``ModelFileError`` for pydantic's errors on a document validated as ``root`` (default ``ModelFile``): the
    first error located in the file (or in the override that set it), the other fields named."""
    explained = [_explain(err, root or ModelFile) for err in e.errors()]
    field, message = explained[0]
    dotted = ".".join(map(str, field))
    others = sorted({".".join(map(str, f)) for f, _ in explained[1:]} - {dotted})
    if others:
        message += f". Further problems in: {', '.join(map(shown, others[:5]))}{' …' if len(others) > 5 else ''}"
    for override in applied:
        if _overlap(dotted, _override_field(override)):
            return ModelFileError(f"{message} (set by --set {clipped(override)})", path=path, field=dotted)
    return ModelFileError(message, path=path, line=lines.find(field), field=dotted)
