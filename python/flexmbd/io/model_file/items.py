"""The tables of a model file's items: time functions, markers, materials, sections, beams, rigid bodies, joints,
loads, springs and sensors (values SI or strings with units)."""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from typing import Annotated, Literal, overload

from annotated_types import Ge, Le
from pydantic import (
    BeforeValidator,
    Field,
    Strict,
    model_validator,
)

from flexmbd.io.model_file.fields import ArcLength, Elements, FibrePosition, Flag, ItemName, Point, Table
from flexmbd.model import time_functions as tf
from flexmbd.model.contact import Friction
from flexmbd.model.sections import (
    Section,
    circular_section,
    hollow_circular_section,
    rectangular_section,
)
from flexmbd.post.stress import Method as StressMethod
from flexmbd.units import (
    Angle,
    AngularVelocity,
    Force,
    Frequency,
    Length,
    LineLoad,
    Moment,
    NegativeLength,
    NonNegativeDamping,
    NonNegativeInertia,
    NonNegativeLineDamping,
    NonNegativeRotationalDamping,
    NonNegativeRotationalStiffness,
    NonNegativeStiffness,
    NonNegativeTime,
    Number,
    PositiveArea,
    PositiveDensity,
    PositiveLength,
    PositiveLineStiffness,
    PositiveMass,
    PositivePressure,
    PositiveSecondMoment,
    PositiveTime,
    Time,
    Velocity,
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


# --- markers ------------------------------------------------------------------------------------------------------
class MarkerTable(Table):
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
class MaterialTable(Table):
    """Linear elastic material."""

    youngs_modulus: PositivePressure
    density: PositiveDensity


class CircularSectionTable(Table):
    shape: Literal["circular"]
    diameter: PositiveLength


class HollowCircularSectionTable(Table):
    shape: Literal["hollow_circular"]
    outer_diameter: PositiveLength
    inner_diameter: PositiveLength

    @model_validator(mode="after")
    def _wall(self) -> HollowCircularSectionTable:
        if self.inner_diameter >= self.outer_diameter:
            inner, outer = self.inner_diameter, self.outer_diameter
            raise ValueError(f"inner_diameter = {inner} m must be smaller than outer_diameter = {outer} m")
        return self


class RectangularSectionTable(Table):
    shape: Literal["rectangular"]
    width: PositiveLength
    height: PositiveLength


class GeneralSectionTable(Table):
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
    makers: dict[str, Callable[..., Section]] = {
        "circular": circular_section,
        "hollow_circular": hollow_circular_section,
        "rectangular": rectangular_section,
        "general": Section,
    }
    return makers[table.shape](**fields)


class BeamTable(Table):
    """A beam along the polyline ``points``, meshed into ``elements`` ANCF elements."""

    points: Annotated[list[Point], Field(min_length=2)]
    elements: Elements
    section: ItemName
    material: ItemName
    damping_beta: NonNegativeTime = 0.0
    axial_strain: Literal["engineering", "green"] = "engineering"
    curvature: Literal["material", "geometric"] = "material"
    axial_points: Annotated[int, Strict(), Ge(1), Le(5)] = 3
    bending_points: Annotated[int, Strict(), Ge(2), Le(5)] = 3
    velocity: tuple[Velocity, Velocity] = (0.0, 0.0)
    angular_velocity: AngularVelocity = 0.0
    about: Point | None = None
    node_velocities: list[tuple[Number, Number, Number, Number]] | None = None
    prestrain: Number = 0.0
    natural_length: PositiveLength | None = None

    @model_validator(mode="after")
    def _one_velocity(self) -> BeamTable:
        rigid = self.velocity != (0.0, 0.0) or self.angular_velocity != 0.0 or self.about is not None
        if self.node_velocities is not None and rigid:
            raise ValueError("give node_velocities or velocity/angular_velocity/about, not both")
        return self

    @model_validator(mode="after")
    def _finite_length(self) -> BeamTable:
        if not math.isfinite(sum(itertools.starmap(math.dist, itertools.pairwise(self.points)))):
            raise ValueError(f"points = {shown(self.points)} give a length beyond the floating-point range (1.8e308 m)")
        return self


class RigidBodyTable(Table):
    mass: PositiveMass
    inertia: NonNegativeInertia
    position: Point
    angle: Angle = 0.0
    velocity: tuple[Velocity, Velocity, AngularVelocity] = (0.0, 0.0, 0.0)


# --- joints -------------------------------------------------------------------------------------------------------
class ClampJoint(Table):
    type: Literal["clamp"]
    at: MarkerTable


class PinToGroundJoint(Table):
    type: Literal["pin_to_ground"]
    at: MarkerTable


class RevoluteJoint(Table):
    type: Literal["revolute"]
    a: MarkerTable
    b: MarkerTable


class WeldJoint(Table):
    type: Literal["weld"]
    a: MarkerTable
    b: MarkerTable


class PrismaticJoint(Table):
    type: Literal["prismatic"]
    a: MarkerTable
    b: MarkerTable
    axis_angle: Angle = 0.0


class FrictionTable(Table):
    """Coulomb friction μ, regularized below the sliding speed ``regularization_velocity`` [m/s] (by default the
    core's, 1 mm/s)."""

    coefficient: Annotated[Number, Ge(0)]
    regularization_velocity: Annotated[Velocity, Field(gt=0)] | None = None

    def friction(self) -> Friction:
        """The API's :class:`Friction`."""
        return Friction(self.coefficient, self.regularization_velocity)


class SlidingJoint(Table):
    """The point ``at`` (ground or rigid body) held on the centre line of ``beam`` at a free arc length, or at
    s(t) = ``position`` [m]; ``friction`` a coefficient μ or a table { coefficient, regularization_velocity }."""

    type: Literal["sliding"]
    at: MarkerTable
    beam: ItemName
    position: TimeFunction | None = None
    friction: Annotated[Number, Ge(0)] | FrictionTable | None = None

    def friction_law(self) -> Friction | float | None:
        """The API's ``friction``."""
        return self.friction.friction() if isinstance(self.friction, FrictionTable) else self.friction


class PrescribedMotion(Table):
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


class Motor(Table):
    """A rigid body driven at angular velocity ``omega`` [rad/s] and/or velocity ``vx``, ``vy`` [m/s] (a number or
    a time function of the speed); the angle and position follow from the body's initial ones."""

    type: Literal["motor"]
    body: ItemName
    omega: RateFunction | AngularVelocity | None = None
    vx: RateFunction | Velocity | None = None
    vy: RateFunction | Velocity | None = None

    @model_validator(mode="after")
    def _any(self) -> Motor:
        if self.omega is None and self.vx is None and self.vy is None:
            raise ValueError("give at least one of omega, vx, vy")
        return self

    def rates(self) -> dict[str, tf.TimeFunction | float | None]:
        """The API's ``omega``, ``vx``, ``vy``."""
        return {
            k: v if v is None or isinstance(v, float) else _time_function(v)
            for k, v in (("omega", self.omega), ("vx", self.vx), ("vy", self.vy))
        }


class PrescribedNode(Table):
    """One coordinate of a beam node (numbered from 0 along the beam) as a function of time [m or –]."""

    type: Literal["prescribed_node"]
    beam: ItemName
    node: Annotated[int, Strict(), Ge(0)]
    coordinate: Literal["x", "y", "slope_x", "slope_y"]
    function: TimeFunction


JointTable = Annotated[
    ClampJoint
    | PinToGroundJoint
    | RevoluteJoint
    | WeldJoint
    | PrismaticJoint
    | SlidingJoint
    | PrescribedMotion
    | Motor
    | PrescribedNode,
    Field(discriminator="type"),
]


# --- loads, springs, sensors --------------------------------------------------------------------------------------
class ForceLoad(Table):
    """F(t) = f(t)·force [N], global or, with ``follower``, in the marker's frame."""

    type: Literal["force"]
    at: MarkerTable
    force: tuple[Force, Force]
    follower: Flag = False
    function: TimeFunction | None = None


class MomentLoad(Table):
    type: Literal["moment"]
    at: MarkerTable
    moment: Moment
    function: TimeFunction | None = None


class MovingForceLoad(Table):
    """F(t) = f(t)·force [N], global frame, at arc length s(t) = ``position`` [m] of ``beam`` (off it outside)."""

    type: Literal["moving_force"]
    beam: ItemName
    position: TimeFunction
    force: tuple[Force, Force]
    function: TimeFunction | None = None


class DistributedLoad(Table):
    """f(t)·load [N/m] per unit reference length along a whole beam, global frame."""

    type: Literal["distributed"]
    beam: ItemName
    load: tuple[LineLoad, LineLoad]
    function: TimeFunction | None = None


LoadTable = Annotated[ForceLoad | MomentLoad | MovingForceLoad | DistributedLoad, Field(discriminator="type")]


class TranslationalSpring(Table):
    type: Literal["translational"]
    a: MarkerTable
    b: MarkerTable
    stiffness: NonNegativeStiffness
    damping: NonNegativeDamping = 0.0
    rest_length: Annotated[Length, Ge(0)] | None = None


class RotationalSpring(Table):
    type: Literal["torsion"]
    a: MarkerTable
    b: MarkerTable
    stiffness: NonNegativeRotationalStiffness
    damping: NonNegativeRotationalDamping = 0.0
    rest_angle: Angle | None = None


SpringTable = Annotated[TranslationalSpring | RotationalSpring, Field(discriminator="type")]


class ObstacleTable(Table):
    """A rigid circle (``shape = "circle"``, ``radius``) about the point ``at``, or a line (``shape = "line"``) through
    it at ``angle`` from its direction with the solid on the line's right; ``at`` on the ground or a rigid body."""

    shape: Literal["circle", "line"]
    at: MarkerTable
    radius: Annotated[Length, Ge(0)] | None = None
    angle: Angle = 0.0

    @model_validator(mode="after")
    def _radius(self) -> ObstacleTable:
        if (self.shape == "circle") != (self.radius is not None):
            raise ValueError("a circle needs a radius, a line none")
        return self


class ContactTable(Table):
    """Contact of ``beam``'s surface (``offset`` from the centre line; default the section's outer fibre) with a rigid
    ``obstacle``: line load p = max(0, kδ + cδ̇) [N/m] with ``stiffness`` k [N/m²] and ``damping`` c [N·s/m²] per
    metre of beam, ``friction`` a coefficient μ or a table { coefficient, regularization_velocity }."""

    beam: ItemName
    obstacle: ObstacleTable
    stiffness: PositiveLineStiffness
    damping: NonNegativeLineDamping = 0.0
    friction: Annotated[Number, Ge(0)] | FrictionTable | None = None
    offset: Annotated[Length, Ge(0)] | None = None

    def friction_law(self) -> Friction | float | None:
        """The API's ``friction``."""
        return self.friction.friction() if isinstance(self.friction, FrictionTable) else self.friction


class SensorBase(Table):
    """What every sensor table takes: ``output_interval`` [s], the time between its outputs (left out: every
    output of the run)."""

    output_interval: PositiveTime | None = Field(
        None, description="time between the sensor's outputs (first output, then the first at or after each multiple)"
    )


class KinematicSensor(SensorBase):
    """Position [m], velocity [m/s] or acceleration [m/s²] of a marker: columns NAME_x, NAME_y (_vx/_vy, _ax/_ay); a
    position ``relative_to`` a second marker is in that marker's frame (x along its direction, y to its left)."""

    type: Literal["position", "velocity", "acceleration"]
    at: MarkerTable
    relative_to: MarkerTable | None = None


class ChordDeflectionSensor(SensorBase):
    """Deflection [m] of a beam point from the chord through the beam's end points, positive to its left: column
    NAME."""

    type: Literal["chord_deflection"]
    at: MarkerTable


class StrainSensor(SensorBase):
    """The element's ε and κ [1/m], and N [N], M [N·m] by the stress method ("equilibrium", or "curvature": EAε,
    EIκ) at a beam point: columns NAME_strain, NAME_curvature, NAME_axial_force, NAME_bending_moment."""

    type: Literal["strain"]
    at: MarkerTable
    method: StressMethod = "equilibrium"


class StressSensor(SensorBase):
    """Fibre stress σ = N/A − yM/I [Pa] at a beam point and fibre y [m] (or the outer fibre "top"/"bottom"), N and M
    from equilibrium or (method "curvature") EAε, EIκ with κ "geometric" (Eq. 16) or "small_strain" (Eq. 17): column
    NAME."""

    type: Literal["stress"]
    at: MarkerTable
    fibre: FibrePosition = "top"
    method: StressMethod = "equilibrium"
    curvature: Literal["geometric", "small_strain"] = "geometric"


class ReactionSensor(SensorBase):
    """A joint's reaction on its first marker's body: columns NAME_fx, NAME_fy [N], NAME_mz [N·m]."""

    type: Literal["reaction"]
    joint: ItemName


class ContactSensor(SensorBase):
    """A contact's smallest gap [m] (negative: penetration), normal and friction force on the beam [N] and contact
    point arc length [m]: columns NAME_gap, NAME_normal_force, NAME_friction_force, NAME_arc_length."""

    type: Literal["contact"]
    contact: ItemName


class SlidingSensor(SensorBase):
    """A sliding joint's arc length and rate, and the normal and tangential force on its marker: columns
    NAME_arc_length [m], NAME_velocity [m/s], NAME_normal_force, NAME_tangential_force [N]."""

    type: Literal["sliding"]
    joint: ItemName


SensorTable = Annotated[
    KinematicSensor
    | ChordDeflectionSensor
    | StrainSensor
    | StressSensor
    | ReactionSensor
    | SlidingSensor
    | ContactSensor,
    Field(discriminator="type"),
]
