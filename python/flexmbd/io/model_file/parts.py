"""The tables of a model file's markers, materials, sections, beams and rigid bodies (values SI or strings with
units)."""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from typing import Annotated, Literal

from annotated_types import Ge, Le
from pydantic import (
    Field,
    Strict,
    model_validator,
)

from flexmbd.io.model_file.fields import ArcLength, Elements, ItemName, Point, Table
from flexmbd.model.sections import (
    Section,
    circular_section,
    hollow_circular_section,
    rectangular_section,
)
from flexmbd.units import (
    Angle,
    AngularVelocity,
    NegativeLength,
    NonNegativeInertia,
    NonNegativeTime,
    Number,
    PositiveArea,
    PositiveDensity,
    PositiveLength,
    PositiveMass,
    PositivePressure,
    PositiveSecondMoment,
    Velocity,
    shown,
)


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
