"""Declaring sensors: quantities recorded at the outputs (SI units; the columns and their units come from the
core, ``Model.assemble().sensor_columns``).

Every ``add_*sensor`` takes ``output_interval`` [s]: the sensor is then recorded at the run's first output and at
the first output at or after each multiple of it, the others in between left out (None, the default: at every
output of the run). ``SimulationResult.sensor_times`` gives each column's times."""

from __future__ import annotations

from typing import Any, Literal

from flexmbd.errors import ModelError
from flexmbd.model import checks
from flexmbd.model.declarations import Declarations, declared
from flexmbd.model.handles import Beam, Sensor
from flexmbd.model.markers import BeamPoint, Marker
from flexmbd.post.stress import METHODS as STRESS_METHODS
from flexmbd.post.stress import Method as StressMethod


class Sensors(Declarations):
    """The ``add_*sensor`` declarations."""

    def _add_sensor(self, name: str, quantity: dict[str, Any], output_interval: float | None) -> Sensor:
        spec: dict[str, Any] = {"name": name, "quantity": quantity}
        if output_interval is not None:
            spec["output_interval"] = checks.number(f"sensor '{name}'", "output_interval", output_interval)
        self._sensors.append(spec)
        return Sensor(name)

    @declared
    def add_sensor(
        self,
        name: str,
        quantity: Literal["position", "velocity", "acceleration"],
        marker: Marker,
        *,
        relative_to: Marker | None = None,
        output_interval: float | None = None,
    ) -> Sensor:
        """Records a marker point's position [m], velocity [m/s] or acceleration [m/s²] as columns
        ``name_x``/``name_y`` (``_vx``/``_vy``, ``_ax``/``_ay``). A position ``relative_to`` another marker is
        measured in that marker's frame: x along its direction (a body's angle, a beam point's tangent), y to
        its left."""
        self._claim("sensor", name)
        owner = f"sensor '{name}'"
        if quantity not in ("position", "velocity", "acceleration"):
            raise ModelError(f"{owner}: quantity {quantity!r} must be position, velocity or acceleration")
        spec: dict[str, Any] = {"type": quantity, "marker": self._marker(name, owner, marker)}
        if relative_to is not None:
            if quantity != "position":
                raise ModelError(f"{owner}: relative_to is for a position, not a {quantity}")
            spec |= {"type": "relative_position", "relative_to": self._marker(name, owner, relative_to)}
        return self._add_sensor(name, spec, output_interval)

    @declared
    def add_chord_deflection_sensor(
        self, name: str, beam: str | Beam, arc_length: float, *, output_interval: float | None = None
    ) -> Sensor:
        """Records the deflection [m] of a beam's centre-line point at arc length s [m] from the chord through the
        beam's first and last points, positive to the left of the chord (first to last): the mid-span deflection
        of a connecting rod or a strip, whatever its rigid motion. One column ``name``."""
        self._claim("sensor", name)
        point = self._marker(name, f"sensor '{name}'", BeamPoint(beam, arc_length))
        quantity = {"type": "chord_deflection", "beam": point["beam"], "arc_length": point["arc_length"]}
        return self._add_sensor(name, quantity, output_interval)

    @declared
    def add_strain_sensor(
        self,
        name: str,
        beam: str | Beam,
        arc_length: float,
        *,
        method: StressMethod = "equilibrium",
        output_interval: float | None = None,
    ) -> Sensor:
        """Records the section state of a beam at arc length s [m] relative to its reference shape: the element's
        axial strain ε [–] and curvature κ [1/m] (exact, Eq. 16), and the axial force N [N] and bending moment M [N·m]
        from equilibrium (``method="equilibrium"``, docs/stress.md) or as EAε and EIκ (``"curvature"``), as columns
        ``name_strain``, ``name_curvature``, ``name_axial_force``, ``name_bending_moment``."""
        self._claim("sensor", name)
        point = self._marker(name, f"sensor '{name}'", BeamPoint(beam, arc_length))
        quantity = {"type": "beam_strain", "beam": point["beam"], "arc_length": point["arc_length"]}
        quantity["method"] = checks.choice(f"sensor '{name}'", "method", method, STRESS_METHODS)
        return self._add_sensor(name, quantity, output_interval)

    @declared
    def add_stress_sensor(
        self,
        name: str,
        beam: str | Beam,
        arc_length: float,
        fibre: float | str = "top",
        *,
        method: StressMethod = "equilibrium",
        curvature: Literal["exact", "small_strain"] = "exact",
        output_interval: float | None = None,
    ) -> Sensor:
        """Records the fibre stress σ = N/A − yM/I [Pa] of a beam at arc length s [m] and fibre y [m] along the left
        normal (or ``"top"``/``"bottom"``, the section's outer fibres) as column ``name``. N and M come from
        equilibrium (``method="equilibrium"``, docs/stress.md) or from the element's curvature
        (``"curvature"``, σ = E(ε − yκ), κ by Eq. 16 ``"exact"`` or Eq. 17 ``"small_strain"``)."""
        self._claim("sensor", name)
        owner = f"sensor '{name}'"
        point = self._marker(name, owner, BeamPoint(beam, arc_length))
        section = self.beams[point["beam"]].section
        y = {"top": section.fibre_top, "bottom": section.fibre_bottom}.get(fibre) if isinstance(fibre, str) else fibre
        if y is None:
            raise ModelError(f"{owner}: parameter 'fibre' = {fibre!r} must be a number [m], 'top' or 'bottom'")
        y = checks.number(owner, "fibre", y)
        if not section.fibre_bottom * (1 + 1e-12) <= y <= section.fibre_top * (1 + 1e-12):
            raise ModelError(
                f"{owner}: parameter 'fibre' = {fibre!r} m lies outside the section of beam '{point['beam']}'; allowed "
                f"are y from {section.fibre_bottom} m (bottom) to {section.fibre_top} m (top)"
            )
        method = checks.choice(owner, "method", method, STRESS_METHODS)
        curvature = checks.choice(owner, "curvature", curvature, ("exact", "small_strain"))
        if curvature != "exact" and method != "curvature":
            raise ModelError(
                f"{owner}: parameter 'curvature' = {curvature!r} sets the curvature of the curvature stress (Eq. 17); "
                f"it needs method = 'curvature', not {method!r}"
            )
        quantity = {
            "type": "beam_stress",
            "beam": point["beam"],
            "arc_length": point["arc_length"],
            "fibre": y,
            "method": method,
            "curvature": curvature,
        }
        return self._add_sensor(name, quantity, output_interval)

    @declared
    def add_reaction_sensor(self, name: str, joint: str, *, output_interval: float | None = None) -> Sensor:
        """Records a joint's reaction on its first marker's body (Fx, Fy [N], Mz [N·m]) as ``name_fx/fy/mz``; for a
        driver (a prescribed coordinate or a motor) ``name_fx`` is the generalized force it applies along its
        coordinate [N or N·m] and the others are 0."""
        self._claim("sensor", name)
        return self._add_sensor(name, {"type": "reaction", "joint": str(joint)}, output_interval)

    @declared
    def add_sliding_sensor(self, name: str, joint: str, *, output_interval: float | None = None) -> Sensor:
        """Records a sliding joint's arc length s [m] and its rate ṡ [m/s], and the forces on its marker along the
        beam's left normal and along its tangent [N] (friction, or the force driving a prescribed s) as
        ``name_s``, ``name_velocity``, ``name_normal_force``, ``name_tangential_force``."""
        self._claim("sensor", name)
        return self._add_sensor(name, {"type": "sliding", "joint": str(joint)}, output_interval)

    @declared
    def add_contact_sensor(self, name: str, contact: str, *, output_interval: float | None = None) -> Sensor:
        """Records a contact's smallest gap between the beam's surface and the obstacle [m] (negative: the largest
        penetration), the normal and friction forces on the beam [N] (friction along e_z × n, n the normal from the
        obstacle to the beam) and the arc length [m] of the normal force's centre (of the nearest point while apart)
        as ``name_gap``, ``name_normal_force``, ``name_friction_force``, ``name_arc_length``."""
        self._claim("sensor", name)
        return self._add_sensor(name, {"type": "contact", "contact": str(contact)}, output_interval)
