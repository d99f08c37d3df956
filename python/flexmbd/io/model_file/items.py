"""The tables of a model file's joints, loads, springs, contacts and sensors (values SI or strings with units)."""

from __future__ import annotations

from typing import Annotated, Literal

from annotated_types import Ge
from pydantic import (
    Field,
    Strict,
    model_validator,
)

from flexmbd.io.model_file.fields import FibrePosition, Flag, ItemName, Table
from flexmbd.io.model_file.functions import RateFunction, TimeFunction, _time_function
from flexmbd.io.model_file.parts import MarkerTable
from flexmbd.model import time_functions as tf
from flexmbd.model.contact import Friction
from flexmbd.post.stress import Method as StressMethod
from flexmbd.units import (
    Angle,
    AngularVelocity,
    Force,
    Length,
    LineLoad,
    Moment,
    NonNegativeDamping,
    NonNegativeLineDamping,
    NonNegativeRotationalDamping,
    NonNegativeRotationalStiffness,
    NonNegativeStiffness,
    Number,
    PositiveLineStiffness,
    PositiveTime,
    Velocity,
)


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


class TorsionSpring(Table):
    type: Literal["torsion"]
    a: MarkerTable
    b: MarkerTable
    stiffness: NonNegativeRotationalStiffness
    damping: NonNegativeRotationalDamping = 0.0
    rest_angle: Angle | None = None


SpringTable = Annotated[TranslationalSpring | TorsionSpring, Field(discriminator="type")]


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
