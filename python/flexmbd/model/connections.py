"""Declaring joints, drivers, loads and springs between markers (SI units: m, rad, N, N·m, N/m, s)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, Literal

from flexmbd.errors import ModelError
from flexmbd.model import checks
from flexmbd.model.contact import Circle, Friction, Line, Obstacle, friction_spec
from flexmbd.model.declarations import Declarations, declared
from flexmbd.model.handles import Beam, Contact, Joint, Load, Spring
from flexmbd.model.markers import Marker
from flexmbd.model.time_functions import Expression, Integral, Spline, TimeFunction, UserFunction


class Connections(Declarations):
    """The joint, driver, load and spring declarations."""

    def _joint(self, kind: str, name: str, **markers_and_extra: Any) -> Joint:
        self._claim("joint", name)
        owner = f"joint '{name}'"
        spec: dict[str, Any] = {"type": kind, "name": name}
        for key, value in markers_and_extra.items():
            spec[key] = self._marker(name, owner, value) if key in ("a", "b", "marker") else value
        self._joints.append(spec)
        return Joint(name)

    @declared
    def add_revolute(self, name: str, a: Marker, b: Marker) -> Joint:
        """Pin joint: the points of markers a and b coincide (they must coincide initially)."""
        return self._joint("revolute", name, a=a, b=b)

    @declared
    def add_weld(self, name: str, a: Marker, b: Marker) -> Joint:
        """Weld: points coincide and the relative orientation keeps its initial value (for a beam marker the slope
        direction turns with the other side; its stretch stays free)."""
        return self._joint("fixed", name, a=a, b=b)

    @declared
    def add_clamp(self, name: str, marker: Marker) -> Joint:
        """Clamp a beam point or body to the ground where it is: position and direction held."""
        return self._joint("clamp", name, marker=marker)

    @declared
    def add_pin_to_ground(self, name: str, marker: Marker) -> Joint:
        """Pin a beam point or body point to the ground where it is."""
        return self._joint("pin_to_ground", name, marker=marker)

    @declared
    def add_prismatic(self, name: str, a: Marker, b: Marker, *, axis_angle: float = 0.0) -> Joint:
        """Slider: b moves along the axis through a at ``axis_angle`` [rad] in a's frame; no relative rotation.
        Markers on rigid bodies or the ground."""
        angle = checks.number(f"joint '{name}'", "axis_angle", axis_angle)
        return self._joint("prismatic", name, a=a, b=b, axis_angle=angle)

    @declared
    def add_sliding_joint(
        self,
        name: str,
        marker: Marker,
        beam: str | Beam,
        *,
        position: TimeFunction | UserFunction | float | None = None,
        friction: Friction | float | None = None,
    ) -> Joint:
        """Sliding joint: the point of ``marker`` (the ground or a rigid body) stays on the centre line of ``beam``
        at a reference arc length s [m] that is a coordinate of its own, crossing elements and corners (beyond the
        beam's ends the end elements' cubics continue). ``position`` None leaves s free, starting at the beam's
        point nearest the marker (the marker must start on the beam); a time function (or a number) prescribes
        s(t) [m], a guide or a moving support. The reaction is normal to the beam, unless ``friction`` (a
        coefficient μ or a :class:`Friction`) acts along it while s is free. ``add_sliding_sensor`` records s, ṡ
        and the forces."""
        owner = f"joint '{name}'"
        b = self._beam(owner, beam)
        extra: dict[str, Any] = {"beam": b.name}
        if position is not None:
            extra["position"] = checks.function(position, f"{owner}, position")
        spec = friction_spec(owner, friction)
        if spec is not None:
            extra["friction"] = spec
        return self._joint("sliding", name, marker=marker, **extra)

    @declared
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
        """Unilateral contact of a beam's surface with a rigid obstacle (``Circle(marker, radius)`` or
        ``Line(marker, angle)`` on the ground or a rigid body), anywhere along the beam. The surface lies ``offset``
        [m] from the centre line (None: the section's outer fibre). Where it penetrates the obstacle by δ [m], the
        obstacle presses with the line load p = max(0, kδ + cδ̇) [N/m], ``stiffness`` k [N/m²] and ``damping`` c
        [N·s/m²] per metre of beam, with Coulomb ``friction`` (a coefficient μ or a :class:`Friction`) along the
        surface. Choose k so that the penetration kδ = p is small for the expected line load p (the contact force
        over the contact length). ``add_contact_sensor`` records the gap, the forces and the contact point."""
        self._claim("contact", name)
        owner = f"contact '{name}'"
        b = self._beam(owner, beam)
        if not isinstance(obstacle, Circle | Line):
            raise ModelError(f"{owner}: obstacle {obstacle!r} must be a Circle(marker, radius) or Line(marker, angle)")
        shape: dict[str, Any] = {"marker": self._marker(name, owner, obstacle.marker)}
        if isinstance(obstacle, Circle):
            shape |= {"shape": "circle", "radius": checks.number(owner, "radius", obstacle.radius, minimum=0.0)}
        else:
            shape |= {"shape": "line", "angle": checks.number(owner, "angle", obstacle.angle)}
        surface = max(b.section.fibre_top, -b.section.fibre_bottom) if offset is None else offset
        self._contacts.append(
            {
                "name": name,
                "beam": b.name,
                "obstacle": shape,
                "stiffness": checks.number(owner, "stiffness", stiffness, minimum=0.0),
                "damping": checks.number(owner, "damping", damping, minimum=0.0),
                "friction": friction_spec(owner, friction),
                "offset": checks.number(owner, "offset", surface, minimum=0.0),
            }
        )
        return Contact(name)

    @declared
    def add_prescribed_motion(
        self,
        name: str,
        body: str,
        *,
        x: TimeFunction | UserFunction | None = None,
        y: TimeFunction | UserFunction | None = None,
        theta: TimeFunction | UserFunction | None = None,
    ) -> list[Joint]:
        """Prescribes x(t), y(t) [m] and/or θ(t) [rad] of a rigid body's centre of mass; one driver
        ``name.x`` / ``name.y`` / ``name.theta`` per given function."""
        if body not in self.rigid_bodies:
            raise ModelError(f"driver '{name}': no rigid body named '{body}'; known: {sorted(self.rigid_bodies)}")
        if x is None and y is None and theta is None:
            raise ModelError(f"driver '{name}': give at least one of x, y, theta")
        return self._prescribe(name, body, {"x": x, "y": y, "theta": theta})

    def _prescribe(
        self, name: str, body: str, functions: Mapping[str, TimeFunction | UserFunction | None]
    ) -> list[Joint]:
        """One driver ``name.COORD`` per given function of the body's coordinate COORD (x, y or theta)."""
        names = []
        for coord, f in functions.items():
            if f is not None:
                driver = self._claim("joint", f"{name}.{coord}")
                self._joints.append(
                    {
                        "type": "prescribed",
                        "name": driver,
                        "coordinate": {"of": "body", "body": str(body), "coordinate": coord},
                        "function": checks.function(f, f"driver '{driver}'"),
                    }
                )
                names.append(Joint(driver))
        return names

    @declared
    def add_motor(
        self,
        name: str,
        body: str,
        *,
        omega: TimeFunction | float | None = None,
        vx: TimeFunction | float | None = None,
        vy: TimeFunction | float | None = None,
    ) -> list[Joint]:
        """Drives a rigid body at a prescribed angular velocity ω(t) [rad/s] and/or velocity vx(t), vy(t) [m/s] of its
        centre of mass (a motor, a linear actuator): the coordinate follows as θ(t) = θ₀ + ∫₀ᵗ ω dτ from the body's
        initial angle θ₀ (x and y alike), integrated exactly (``Integral``). A number is a constant speed. One
        driver ``name.theta`` / ``name.x`` / ``name.y`` per given rate. Starting at full speed needs the initial
        velocities of that motion (``add_rigid_body(velocity=…)``, ``add_beam(velocity=…)``); a ``Ramp`` of the
        speed starts smoothly."""
        if body not in self.rigid_bodies:
            raise ModelError(f"motor '{name}': no rigid body named '{body}'; known: {sorted(self.rigid_bodies)}")
        initial = self.rigid_bodies[body]
        start = {"x": initial["position"][0], "y": initial["position"][1], "theta": initial["angle"]}
        rates = {"x": vx, "y": vy, "theta": omega}
        if all(rate is None for rate in rates.values()):
            raise ModelError(f"motor '{name}': give at least one of omega, vx, vy")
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

    @declared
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
        b = self._beam(f"driver '{name}'", beam)
        self._claim("joint", name)
        self._joints.append(
            {
                "type": "prescribed",
                "name": name,
                "coordinate": {"of": "beam_node", "beam": b.name, "node": node, "coordinate": coordinate},
                "function": checks.function(function, f"driver '{name}'"),
            }
        )
        return Joint(name)

    @declared
    def add_force(
        self,
        name: str,
        marker: Marker,
        force: Sequence[float],
        *,
        follower: bool = False,
        function: TimeFunction | UserFunction | None = None,
    ) -> Load:
        """Point force F(t) = f(t)·force [N], in the global frame or, with ``follower``, in the marker's frame
        (for a beam: x along the tangent, y along the left normal)."""
        self._claim("load", name)
        owner = f"load '{name}'"
        self._loads.append(
            {
                "type": "force",
                "name": name,
                "marker": self._marker(name, owner, marker),
                "force": list(checks.vector(owner, "force", force)),
                "follower": bool(follower),
                "function": checks.function(function, owner),
            }
        )
        return Load(name)

    @declared
    def add_moment(
        self, name: str, marker: Marker, moment: float, *, function: TimeFunction | UserFunction | None = None
    ) -> Load:
        """Point moment M(t) = f(t)·moment [N·m] about e_z."""
        self._claim("load", name)
        owner = f"load '{name}'"
        self._loads.append(
            {
                "type": "moment",
                "name": name,
                "marker": self._marker(name, owner, marker),
                "moment": checks.number(owner, "moment", moment),
                "function": checks.function(function, owner),
            }
        )
        return Load(name)

    @declared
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
        owner = f"load '{name}'"
        return self._beam_load(
            "moving_force",
            name,
            beam,
            function,
            position=checks.function(position, f"{owner}, position"),
            force=list(checks.vector(owner, "force", force)),
        )

    @declared
    def add_distributed_load(
        self, name: str, beam: str | Beam, load: Sequence[float], *, function: TimeFunction | UserFunction | None = None
    ) -> Load:
        """Uniform load f(t)·load [N/m] per unit reference length along a whole beam, global frame."""
        loads = list(checks.vector(f"load '{name}'", "load", load))
        return self._beam_load("distributed", name, beam, function, load=loads)

    def _beam_load(
        self, kind: str, name: str, beam: str | Beam, function: TimeFunction | UserFunction | None, **fields: Any
    ) -> Load:
        """A load of type ``kind`` along ``beam`` with its ``fields``, scaled by ``function``."""
        self._claim("load", name)
        owner = f"load '{name}'"
        b = self._beam(owner, beam)
        spec = {"type": kind, "name": name, "beam": b.name, **fields, "function": checks.function(function, owner)}
        self._loads.append(spec)
        return Load(name)

    @declared
    def add_spring(
        self,
        name: str,
        a: Marker,
        b: Marker,
        stiffness: float,
        *,
        damping: float = 0.0,
        rest_length: float | None = None,
    ) -> Spring:
        """Translational spring–damper between two points: k [N/m], c [N·s/m], rest length [m] (initial distance
        if None)."""
        owner = f"spring '{name}'"
        rest = None if rest_length is None else checks.number(owner, "rest_length", rest_length, minimum=0)
        return self._spring("translational", name, a, b, stiffness, damping, rest_length=rest)

    @declared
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
        φ₀ [rad] (initial relative angle if None)."""
        rest = None if rest_angle is None else checks.number(f"spring '{name}'", "rest_angle", rest_angle)
        return self._spring("rotational", name, a, b, stiffness, damping, rest_angle=rest)

    def _spring(
        self, kind: str, name: str, a: Marker, b: Marker, stiffness: float, damping: float, **rest: float | None
    ) -> Spring:
        self._claim("spring", name)
        owner = f"spring '{name}'"
        self._springs.append(
            {
                "type": kind,
                "name": name,
                "a": self._marker(name, owner, a),
                "b": self._marker(name, owner, b),
                "stiffness": checks.number(owner, "stiffness", stiffness, minimum=0),
                "damping": checks.number(owner, "damping", damping, minimum=0),
                **rest,
            }
        )
        return Spring(name)
