"""The tables of a model file's materials and sections, which beams name (values SI or strings with units)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Annotated, Literal

from pydantic import (
    Field,
    model_validator,
)

from flexmbd.io.model_file.fields import Table
from flexmbd.model.sections import (
    Material,
    Section,
    circular_section,
    hollow_circular_section,
    rectangular_section,
)
from flexmbd.units import (
    NegativeLength,
    PositiveArea,
    PositiveDensity,
    PositiveLength,
    PositivePressure,
    PositiveSecondMoment,
)


class MaterialTable(Table):
    """Linear elastic material."""

    youngs_modulus: PositivePressure
    density: PositiveDensity

    def material(self, name: str) -> Material:
        """The API's ``Material`` of this table, named ``name``."""
        return Material(youngs_modulus=self.youngs_modulus, density=self.density, name=name)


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


def section(table: SectionTable) -> Section:
    """The API's ``Section`` of a section table (SI units)."""
    fields = table.model_dump(exclude={"shape"})
    makers: dict[str, Callable[..., Section]] = {
        "circular": circular_section,
        "hollow_circular": hollow_circular_section,
        "rectangular": rectangular_section,
        "general": Section,
    }
    return makers[table.shape](**fields)
