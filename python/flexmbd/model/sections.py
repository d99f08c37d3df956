"""Materials and cross-sections of beams (SI units: Pa, kg/m³, m, m², m⁴).

A section knows its area A, second moment of area I about the bending axis and the distances of its outer fibres
from the centre line, measured along the beam's left normal: ``fibre_top`` (> 0, the side the normal points to)
and ``fibre_bottom`` (< 0). The core checks a material and a section when a beam is added with them; the shape
functions check their own dimensions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from flexmbd.errors import ModelError


def _positive(owner: str, name: str, value: float) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ModelError(f"{owner}: parameter '{name}' = {value!r} is not a number") from None
    if not math.isfinite(v) or v <= 0.0:
        raise ModelError(f"{owner}: parameter '{name}' = {value!r} is not allowed; it must be a finite number > 0")
    return v


@dataclass(frozen=True, kw_only=True)
class Material:
    """Linear elastic material: Young's modulus E [Pa] and density ρ [kg/m³]."""

    youngs_modulus: float
    density: float
    name: str = "material"


@dataclass(frozen=True)
class Section:
    """General section: area A [m²], second moment I [m⁴], outer fibres along the left normal [m]."""

    area: float
    second_moment: float
    fibre_top: float
    fibre_bottom: float

    def to_spec(self) -> dict[str, float]:
        """The core's description of the section."""
        return {
            "area": self.area,
            "second_moment": self.second_moment,
            "fibre_top": self.fibre_top,
            "fibre_bottom": self.fibre_bottom,
        }


def circular_section(diameter: float) -> Section:
    """Solid circle of diameter d [m]: A = πd²/4, I = πd⁴/64, fibres at ±d/2.

    Examples
    --------
    >>> wire = circular_section(1e-3)
    >>> f"A = {wire.area:.4e} m², I = {wire.second_moment:.4e} m⁴, fibres at ±{wire.fibre_top} m"
    'A = 7.8540e-07 m², I = 4.9087e-14 m⁴, fibres at ±0.0005 m'
    """
    d = _positive("circular section", "diameter", diameter)
    return Section(math.pi * d**2 / 4.0, math.pi * d**4 / 64.0, d / 2.0, -d / 2.0)


def hollow_circular_section(outer_diameter: float, inner_diameter: float) -> Section:
    """Tube: A = π(D² − d²)/4, I = π(D⁴ − d⁴)/64, fibres at ±D/2."""
    big = _positive("hollow circular section", "outer_diameter", outer_diameter)
    small = _positive("hollow circular section", "inner_diameter", inner_diameter)
    if small >= big:
        raise ModelError(
            f"hollow circular section: inner_diameter = {small} must be smaller than outer_diameter = {big}"
        )
    return Section(math.pi * (big**2 - small**2) / 4.0, math.pi * (big**4 - small**4) / 64.0, big / 2.0, -big / 2.0)


def rectangular_section(width: float, height: float) -> Section:
    """Rectangle of width b and height h [m] (h in the plane of bending): A = bh, I = bh³/12, fibres at ±h/2."""
    b = _positive("rectangular section", "width", width)
    h = _positive("rectangular section", "height", height)
    return Section(b * h, b * h**3 / 12.0, h / 2.0, -h / 2.0)
