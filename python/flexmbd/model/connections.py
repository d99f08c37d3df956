"""Declaring joints, drivers, loads and springs between markers (SI units: m, rad, N, N·m, N/m, s)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, Literal

from flexmbd.errors import ModelError
from flexmbd.model.contact import BeamSurface, Circle, Friction, Line, Obstacle, friction_spec
from flexmbd.model.declarations import Declarations, plain
from flexmbd.model.declarations import function as encode_function
from flexmbd.model.declarations import marker as encode_marker
from flexmbd.model.handles import Beam, Contact, Joint, Load, Spring, name_of
from flexmbd.model.markers import Marker
from flexmbd.model.time_functions import Expression, Integral, Spline, TimeFunction, UserFunction

MOTOR_RATES = {"vx": ("x", "m/s"), "vy": ("y", "m/s"), "vz": ("z", "m/s"), "omega": ("theta", "rad/s")}
"""The rates ``add_motor`` takes: the coordinate each drives and its SI unit."""


class Connections(Declarations):
    """The joint, driver, load and spring declarations."""

    def _joint(self, kind: str, name: str, **markers_and_extra: Any) -> Joint:
        spec: dict[str, Any] = {"type": kind, "name": name}
        for key, value in markers_and_extra.items():
            spec[key] = encode_marker(value) if key in ("a", "b", "at") else plain(value)
        self._add("joints", spec)
        return Joint(name)

    def add_revolute(
        self, name: str, a: Marker, b: Marker, *, angle: TimeFunction | UserFunction | float | None = None
    ) -> Joint:
        """Pin joint: the points of markers a and b coincide (they must coincide initially); in a spatial model it
        turns about marker a's z axis (a beam's tangent stays normal to it). With ``angle`` f(t) [rad], f(0) = 0, it
        is driven (a motor): b turns from a by f(t) since the start, counter-clockwise about the axis (between rigid
        bodies or a body and the ground); its reaction's moment about the axis is the motor's torque. Starting at a
        speed ḟ(0) ≠ 0 needs the bodies' initial velocities of that motion."""
        extra = {} if angle is None else {"angle": encode_function(angle)}
        return self._joint("revolute", name, a=a, b=b, **extra)

    def add_weld(self, name: str, a: Marker, b: Marker) -> Joint:
        """Weld: points coincide and the relative orientation keeps its initial value (for a beam marker the slope
        direction turns with the other side; its stretch stays free)."""
        return self._joint("weld", name, a=a, b=b)

    def add_clamp(self, name: str, at: Marker) -> Joint:
        """Clamp a beam point or body to the ground where it is: position and direction held."""
        return self._joint("clamp", name, at=at)

    def add_pin_to_ground(self, name: str, at: Marker) -> Joint:
        """Pin a beam point or body point to the ground where it is."""
        return self._joint("pin_to_ground", name, at=at)

    def add_prismatic(self, name: str, a: Marker, b: Marker, *, axis_angle: float = 0.0) -> Joint:
        """Slider: b moves along the axis through a at ``axis_angle`` [rad] in a's frame; no relative rotation.
        Markers on rigid bodies or the ground."""
        return self._joint("prismatic", name, a=a, b=b, axis_angle=axis_angle)

    def add_sliding_joint(
        self,
        name: str,
        at: Marker,
        beam: str | Beam,
        *,
        position: TimeFunction | UserFunction | float | None = None,
        friction: Friction | float | None = None,
    ) -> Joint:
        """Sliding joint: the point of ``at`` (the ground or a rigid body) stays on the centre line of ``beam``
        at a reference arc length s [m] that is a coordinate of its own, crossing elements and corners (beyond the
        beam's ends the end elements' cubics continue). ``position`` None leaves s free, starting at the beam's
        point nearest the marker (the marker must start on the beam); a time function (or a number) prescribes
        s(t) [m], a guide or a moving support. The reaction is normal to the beam, unless ``friction`` (a
        coefficient μ or a :class:`Friction`) acts along it while s is free. ``add_sliding_sensor`` records s, ṡ
        and the forces. In a spatial model the beam is a cable and the point is held in three components."""
        extra: dict[str, Any] = {"beam": name_of(beam), "friction": friction_spec(friction)}
        extra["position"] = None if position is None else encode_function(position)
        return self._joint("sliding", name, at=at, **extra)

    def add_contact(
        self,
        name: str,
        beam: str | Beam,
        obstacle: Obstacle,
        *,
        stiffness: float,
        damping: float = 0.0,
        friction: Friction | float | None = None,
        offset: float | None = None,
    ) -> Contact:
        """Unilateral contact of a beam's surface with an obstacle, anywhere along the beam: a rigid
        ``Circle(at, radius)`` or ``Line(at, angle)`` on the ground or a rigid body, or a ``BeamSurface(beam)``,
        another beam's surface or this beam's own (in a spatial model a circle is a cylinder and a line a plane, on
        the ground or a body; the friction acts at the centre line against its slip). The surface lies ``offset`` [m]
        from the centre line (None: the section's outer fibre). Where it penetrates the obstacle by δ [m], the
        obstacle presses with the line load p = max(0, kδ + cδ̇) [N/m], ``stiffness`` k [N/m²] and ``damping`` c
        [N·s/m²] per metre of beam, with Coulomb ``friction`` (a coefficient μ or a :class:`Friction`) along the
        surface. Choose k so that the penetration kδ = p is small for the expected line load p (the contact force
        over the contact length). ``add_contact_sensor`` records the gap, the forces and the contact point."""
        shape: dict[str, Any]
        if isinstance(obstacle, Circle):
            shape = {"shape": "circle", "at": encode_marker(obstacle.at), "radius": plain(obstacle.radius)}
            if obstacle.length is not None:
                shape["length"] = plain(obstacle.length)
        elif isinstance(obstacle, Line):
            shape = {"shape": "line", "at": encode_marker(obstacle.at), "angle": plain(obstacle.angle)}
        elif isinstance(obstacle, BeamSurface):
            shape = {"shape": "beam", "beam": name_of(obstacle.beam), "offset": plain(obstacle.offset)}
        else:
            raise ModelError(
                f"contact '{name}': obstacle {obstacle!r} must be a Circle(at, radius), Line(at, angle) or "
                "BeamSurface(beam)"
            )
        self._add(
            "contacts",
            {
                "name": name,
                "beam": name_of(beam),
                "obstacle": shape,
                "stiffness": plain(stiffness),
                "damping": plain(damping),
                "friction": plain(friction_spec(friction)),
                "offset": plain(offset),
            },
        )
        return Contact(name)

    def add_point_contact(
        self,
        name: str,
        at: Marker,
        beam: str | Beam,
        position: TimeFunction | UserFunction,
        *,
        stiffness: float,
        damping: float = 0.0,
        offset: float | None = None,
        direction: Sequence[float] = (0.0, 1.0),
    ) -> Contact:
        """A point ``at`` (a body's) pressing ``beam`` at the beam point at reference arc length s(t) = ``position``
        [m], the point under it as it runs along the beam (a pantograph's head on a contact wire). While the
        penetration δ = offset − (r(s) − p)·d [m] is positive, F = max(0, kδ + cδ̇) [N] pushes the beam along the unit
        ``direction`` d (default upwards) and the point against it, with ``stiffness`` k [N/m] and ``damping`` c
        [N·s/m]; apart (a loss of contact), nothing. ``offset`` [m] is where the beam is touched from its centre line
        (None: the section's outer fibre). ``add_contact_sensor`` records the gap, the force (as the normal force)
        and s(t); a stress sensor may follow its point."""
        self._add(
            "point_contacts",
            {
                "name": name,
                "at": encode_marker(at),
                "beam": name_of(beam),
                "position": encode_function(position),
                "stiffness": plain(stiffness),
                "damping": plain(damping),
                "offset": plain(offset),
                "direction": plain(direction),
            },
        )
        return Contact(name)

    def add_prescribed_motion(
        self,
        name: str,
        body: str,
        *,
        x: TimeFunction | UserFunction | None = None,
        y: TimeFunction | UserFunction | None = None,
        z: TimeFunction | UserFunction | None = None,
        theta: TimeFunction | UserFunction | None = None,
    ) -> list[Joint]:
        """Prescribes x(t), y(t), z(t) [m] of a rigid body's centre of mass (z in a spatial model) and/or its
        θ(t) [rad] (a planar body's; a spatial body is turned by a driven revolute joint); one driver ``name.x`` /
        ``name.y`` / ``name.z`` / ``name.theta`` per given function."""
        functions = {"x": x, "y": y, "z": z, "theta": theta}
        if all(f is None for f in functions.values()):
            raise ModelError(f"driver '{name}': give at least one of x, y, z, theta")
        return self._prescribe(name, body, functions)

    def _prescribe(
        self, name: str, body: str, functions: Mapping[str, TimeFunction | UserFunction | None]
    ) -> list[Joint]:
        """One driver ``name.COORD`` per given function of the body's coordinate COORD (x, y, z or theta)."""
        names = []
        for coord, f in functions.items():
            if f is not None:
                driver = f"{name}.{coord}"
                self._add(
                    "joints",
                    {
                        "type": "prescribed",
                        "name": driver,
                        "coordinate": {"of": "body", "body": str(body), "coordinate": coord},
                        "function": encode_function(f),
                    },
                )
                names.append(Joint(driver))
        return names

    def add_motor(
        self,
        name: str,
        body: str,
        *,
        omega: TimeFunction | float | None = None,
        vx: TimeFunction | float | None = None,
        vy: TimeFunction | float | None = None,
        vz: TimeFunction | float | None = None,
    ) -> list[Joint]:
        """Drives a rigid body at a prescribed angular velocity ω(t) [rad/s] (a planar body's; a spatial body is
        turned by a driven revolute joint) and/or velocity vx(t), vy(t), vz(t) [m/s] of its centre of mass (a motor,
        a linear actuator; vz in a spatial model): the coordinate follows as θ(t) = θ₀ + ∫₀ᵗ ω dτ from the body's
        initial angle θ₀ (x, y and z alike), integrated exactly (``Integral``). A number is a constant speed. One
        driver ``name.theta`` / ``name.x`` / ``name.y`` / ``name.z`` per given rate. Starting at full speed needs the
        initial velocities of that motion (``add_rigid_body(velocity=…)``, ``add_beam(velocity=…)``); a ``Ramp`` of
        the speed starts smoothly."""
        initial = self.rigid_bodies.get(str(body))
        if initial is None:
            known = sorted(self.rigid_bodies)
            raise ModelError(
                f"motor '{name}': no rigid body named '{body}'; known: {known}", item=name, parameter="body"
            )
        position = [*initial["position"], 0.0]
        start = {"x": position[0], "y": position[1], "z": position[2], "theta": initial["angle"]}
        given = {"omega": omega, "vx": vx, "vy": vy, "vz": vz}
        rates = {coordinate: given[rate] for rate, (coordinate, _) in MOTOR_RATES.items()}
        if all(rate is None for rate in rates.values()):
            raise ModelError(f"motor '{name}': give at least one of omega, vx, vy, vz")
        angles: dict[str, TimeFunction | None] = {}
        for coord, rate in rates.items():
            if isinstance(rate, Integral | Expression | Spline) or (callable(rate) and not isinstance(rate, float)):
                raise ModelError(
                    f"motor '{name}': the rate of {coord} must be a speed whose integral is exact (a number, Constant, "
                    f"Linear, Ramp, Harmonic or Tabulated), not {type(rate).__name__}; prescribe the angle itself "
                    "with an Expression, a Spline or a callable instead"
                )
            angles[coord] = None if rate is None else Integral(rate, initial=start[coord])
        return self._prescribe(name, body, angles)

    def add_prescribed_node(
        self,
        name: str,
        beam: str | Beam,
        node: int,
        coordinate: Literal["x", "y", "slope_x", "slope_y"],
        function: TimeFunction | UserFunction,
    ) -> Joint:
        """Prescribes one coordinate of a beam node (numbered from 0 along the beam; at a corner, the node of the
        segment before it) as a function of time."""
        self._add(
            "joints",
            {
                "type": "prescribed",
                "name": name,
                "coordinate": {"of": "beam_node", "beam": name_of(beam), "node": plain(node), "coordinate": coordinate},
                "function": encode_function(function),
            },
        )
        return Joint(name)

    def add_force(
        self,
        name: str,
        at: Marker,
        force: Sequence[float],
        *,
        follower: bool = False,
        function: TimeFunction | UserFunction | None = None,
    ) -> Load:
        """Point force F(t) = f(t)·force [N], in the global frame or, with ``follower``, in the marker's frame
        (for a beam: x along the tangent, y along the left normal). In a spatial model (Fx, Fy, Fz) on a beam point
        (fixed in space) or a rigid body's point (fixed in space, or turning with the body's marker frame)."""
        self._add(
            "loads",
            {
                "type": "force",
                "name": name,
                "at": encode_marker(at),
                "force": plain(force),
                "follower": plain(follower),
                "function": encode_function(function),
            },
        )
        return Load(name)

    def add_moment(
        self,
        name: str,
        at: Marker,
        moment: float | Sequence[float],
        *,
        follower: bool = False,
        function: TimeFunction | UserFunction | None = None,
    ) -> Load:
        """Point moment M(t) = f(t)·moment [N·m] about e_z; in a spatial model (Mx, My, Mz) on a rigid body (a number
        is about z), in the global frame or, with ``follower``, in the marker's frame, turning with the body."""
        self._add(
            "loads",
            {
                "type": "moment",
                "name": name,
                "at": encode_marker(at),
                "moment": plain(moment),
                "follower": plain(follower),
                "function": encode_function(function),
            },
        )
        return Load(name)

    def add_moving_force(
        self,
        name: str,
        beam: str | Beam,
        position: TimeFunction | UserFunction | float,
        force: Sequence[float],
        *,
        function: TimeFunction | UserFunction | None = None,
    ) -> Load:
        """A force f(t)·force [N] (global frame) that moves along a beam: applied at the centre-line point of
        reference arc length s(t) = ``position`` [m] (e.g. ``Linear(speed)`` for a constant speed [m/s], an
        ``Expression`` or ``Spline`` otherwise), and off the beam while s(t) lies outside it. The stress from
        equilibrium sees it inside the element it is on."""
        return self._beam_load(
            "moving_force", name, beam, function, position=encode_function(position), force=plain(force)
        )

    def add_distributed_load(
        self, name: str, beam: str | Beam, load: Sequence[float], *, function: TimeFunction | UserFunction | None = None
    ) -> Load:
        """Uniform load f(t)·load [N/m] per unit reference length along a whole beam, global frame."""
        return self._beam_load("distributed", name, beam, function, load=plain(load))

    def _beam_load(
        self, kind: str, name: str, beam: str | Beam, function: TimeFunction | UserFunction | None, **fields: Any
    ) -> Load:
        """A load of type ``kind`` along ``beam`` with its ``fields``, scaled by ``function``."""
        self._add(
            "loads",
            {"type": kind, "name": name, "beam": name_of(beam), **fields, "function": encode_function(function)},
        )
        return Load(name)

    def add_spring(
        self,
        name: str,
        a: Marker,
        b: Marker,
        stiffness: float,
        *,
        damping: float = 0.0,
        rest_length: float | None = None,
        tension_only: bool = False,
    ) -> Spring:
        """Translational spring–damper between two points: k [N/m], c [N·s/m], rest length [m] (initial distance
        if None). With ``tension_only`` it only pulls, max(0, k(L − L₀) + cL̇) while longer than L₀, and is slack
        while shorter (a dropper, a cable)."""
        return self._spring(
            "translational", name, a, b, stiffness, damping, rest_length=rest_length, tension_only=tension_only
        )

    def add_torsion_spring(
        self,
        name: str,
        a: Marker,
        b: Marker,
        stiffness: float,
        *,
        damping: float = 0.0,
        rest_angle: float | None = None,
    ) -> Spring:
        """Rotational spring–damper M = k(φ_b − φ_a − φ₀) + c(φ̇_b − φ̇_a): k [N·m/rad], c [N·m·s/rad], rest angle
        φ₀ [rad] (initial relative angle if None). In a spatial model between two frames (rigid bodies or the
        ground), about a's z axis: φ is the angle b has turned from a about it, the twist taken within ±π of φ₀ (use
        it with a revolute joint, whose axis it is)."""
        return self._spring("torsion", name, a, b, stiffness, damping, rest_angle=rest_angle)

    def _spring(
        self, kind: str, name: str, a: Marker, b: Marker, stiffness: float, damping: float, **rest: float | bool | None
    ) -> Spring:
        self._add(
            "springs",
            {
                "type": kind,
                "name": name,
                "a": encode_marker(a),
                "b": encode_marker(b),
                "stiffness": plain(stiffness),
                "damping": plain(damping),
                **plain(rest),
            },
        )
        return Spring(name)
