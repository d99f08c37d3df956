"""Declaring sensors: quantities recorded at the outputs (SI units; the columns and their units come from the
core, ``Model.assemble().sensor_columns``).

Every ``add_*sensor`` takes ``output_interval`` [s]: the sensor is then recorded at the run's first output and at
the first output at or after each multiple of it, the others in between left out (None, the default: at every
output of the run). ``SimulationResult.sensor_times`` gives each column's times."""

from __future__ import annotations

from typing import Any, Literal

from flexmbd.model.declarations import Declarations, plain
from flexmbd.model.declarations import marker as encode_marker
from flexmbd.model.handles import Beam, Contact, Joint, Sensor, name_of
from flexmbd.model.markers import Marker
from flexmbd.post.stress import Method as StressMethod


class Sensors(Declarations):
    """The ``add_*sensor`` declarations."""

    def _add_sensor(self, name: str, quantity: dict[str, Any], output_interval: float | None) -> Sensor:
        self._add("sensors", {"name": name, "quantity": quantity, "output_interval": plain(output_interval)})
        return Sensor(name)

    def add_sensor(
        self,
        name: str,
        quantity: Literal["position", "velocity", "acceleration"],
        at: Marker,
        *,
        relative_to: Marker | None = None,
        output_interval: float | None = None,
    ) -> Sensor:
        """Records a marker point's position [m], velocity [m/s] or acceleration [m/s²] as columns
        ``name_x``/``name_y`` (``_vx``/``_vy``, ``_ax``/``_ay``). A position ``relative_to`` another marker is
        measured in that marker's frame: x along its direction (a body's angle, a beam point's tangent), y to
        its left."""
        spec: dict[str, Any] = {"type": quantity, "at": encode_marker(at)}
        if relative_to is not None:
            spec["relative_to"] = encode_marker(relative_to)
        return self._add_sensor(name, spec, output_interval)

    def add_chord_deflection_sensor(
        self, name: str, beam: str | Beam, arc_length: float, *, output_interval: float | None = None
    ) -> Sensor:
        """Records the deflection [m] of a beam's centre-line point at arc length s [m] from the chord through the
        beam's first and last points, positive to the left of the chord (first to last): the mid-span deflection
        of a connecting rod or a strip, whatever its rigid motion. One column ``name``."""
        quantity = {"type": "chord_deflection", "beam": name_of(beam), "arc_length": plain(arc_length)}
        return self._add_sensor(name, quantity, output_interval)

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
        axial strain ε [1] and curvature κ [1/m] (geometric, (r′ × r″)/|r′|³), and the axial force N [N] and bending
        moment M [N·m] from equilibrium (``method="equilibrium"``, docs/stress.md) or as EAε and EIκ (``"curvature"``),
        as columns
        ``name_strain``, ``name_curvature``, ``name_axial_force``, ``name_bending_moment``."""
        quantity = {"type": "strain", "beam": name_of(beam), "arc_length": plain(arc_length), "method": method}
        return self._add_sensor(name, quantity, output_interval)

    def add_stress_sensor(
        self,
        name: str,
        beam: str | Beam,
        arc_length: float,
        fibre: float | str = "top",
        *,
        method: StressMethod = "equilibrium",
        curvature: Literal["geometric", "small_strain"] = "geometric",
        follows: str | Contact | Joint | None = None,
        output_interval: float | None = None,
    ) -> Sensor:
        """Records the fibre stress σ = N/A − yM/I [Pa] of a beam at arc length s [m] and fibre y [m] along the left
        normal (or ``"top"``/``"bottom"``, the section's outer fibres) as column ``name``. N and M come from
        equilibrium (``method="equilibrium"``, docs/stress.md) or from the element's curvature
        (``"curvature"``, σ = E(ε − yκ), κ by Eq. 16 ``"geometric"`` or Eq. 17 ``"small_strain"``). With
        ``follows`` (a contact or sliding joint on the beam) the section moves with its point: at every output it
        lies ``arc_length`` [m] along the beam from the contact point (the centre of its normal force) or the joint's
        s (0: at it, negative: behind it); NaN while that is off the beam."""
        quantity = {
            "type": "stress",
            "beam": name_of(beam),
            "arc_length": plain(arc_length),
            "fibre": plain(fibre),
            "method": method,
            "curvature": curvature,
        }
        if follows is not None:
            quantity["follows"] = str(follows)
        return self._add_sensor(name, quantity, output_interval)

    def add_reaction_sensor(self, name: str, joint: str, *, output_interval: float | None = None) -> Sensor:
        """Records a joint's reaction on its first marker's body (Fx, Fy [N], Mz [N·m]) as ``name_fx/fy/mz``; for a
        driver (a prescribed coordinate or a motor) ``name_fx`` is the generalized force it applies along its
        coordinate [N or N·m] and the others are 0."""
        return self._add_sensor(name, {"type": "reaction", "joint": str(joint)}, output_interval)

    def add_sliding_sensor(self, name: str, joint: str, *, output_interval: float | None = None) -> Sensor:
        """Records a sliding joint's arc length s [m] and its rate ṡ [m/s], and the forces on its marker along the
        beam's left normal (in a spatial model the size of the force normal to the cable) and along its tangent [N]
        (friction, or the force driving a prescribed s) as ``name_arc_length``, ``name_velocity``,
        ``name_normal_force``, ``name_tangential_force``."""
        return self._add_sensor(name, {"type": "sliding", "joint": str(joint)}, output_interval)

    def add_contact_sensor(self, name: str, contact: str, *, output_interval: float | None = None) -> Sensor:
        """Records a contact's smallest gap between the beam's surface and the obstacle [m] (negative: the largest
        penetration), the normal and friction forces on the beam [N] (friction along e_z × n, n the normal from the
        obstacle to the beam) and the arc length [m] of the normal force's centre (of the nearest point while apart)
        as ``name_gap``, ``name_normal_force``, ``name_friction_force``, ``name_arc_length``."""
        return self._add_sensor(name, {"type": "contact", "contact": str(contact)}, output_interval)
