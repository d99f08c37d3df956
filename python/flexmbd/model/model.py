"""The model-building API: add beams, rigid bodies, joints, loads, springs and sensors, then assemble, solve statics,
compute modes or simulate. All quantities are SI (m, kg, s, N, Pa, rad).

A beam is meshed into planar ANCF elements along a polyline; a straight beam has two points. At an interior corner
of a polyline the beam is split into segments joined rigidly (the corner keeps its angle), since the element's slope
is continuous. Markers address a beam point by its reference arc length s from the first point.
"""

from __future__ import annotations

import functools
import itertools
import json
import math
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal, TypeVar

import numpy as np

from flexmbd import _core
from flexmbd.errors import ModelError, QualityWarning
from flexmbd.model.encoding import decode, encode
from flexmbd.model.markers import BeamPoint, BodyPoint, Ground, Marker
from flexmbd.model.options import SolverOptions, StaticOptions
from flexmbd.model.sections import Material, Section
from flexmbd.model.time_functions import Constant, TimeFunction
from flexmbd.post.results import ModalResult, SimulationResult, StaticResult, raise_with_results

Vector = tuple[float, float]


@dataclass(frozen=True)
class BeamSegment:
    """One straight segment of a beam, stored as its own element chain ``name``."""

    name: str
    start_arc_length: float
    length: float
    start: Vector
    direction: Vector
    elements: int


@dataclass(frozen=True)
class Beam:
    """A declared beam: its segments, section, material and element options."""

    name: str
    segments: tuple[BeamSegment, ...]
    section: Section
    material: Material

    @property
    def length(self) -> float:
        return sum(s.length for s in self.segments)

    @property
    def elements(self) -> int:
        return sum(s.elements for s in self.segments)

    def locate(self, arc_length: float, owner: str = "") -> tuple[BeamSegment, float]:
        """Segment and local arc length of the point at s [m]; a corner belongs to the segment before it.
        ``owner`` names the item asking, for the error message."""
        where = f"{owner}: " if owner else ""
        try:
            s = float(arc_length)
        except (TypeError, ValueError):
            raise ModelError(f"{where}parameter 'arc_length' = {arc_length!r} is not a number") from None
        total = self.length
        if not (math.isfinite(s) and -1e-12 * total <= s <= total * (1 + 1e-12)):
            raise ModelError(
                f"{where}parameter 'arc_length' = {arc_length!r} m is outside beam '{self.name}', "
                f"whose arc length runs from 0 to {total} m"
            )
        for seg in self.segments:
            if s <= seg.start_arc_length + seg.length * (1 + 1e-12) or seg is self.segments[-1]:
                return seg, min(max(s - seg.start_arc_length, 0.0), seg.length)
        raise AssertionError("unreachable")

    def position(self, arc_length: float) -> Vector:
        seg, s = self.locate(arc_length)
        return (seg.start[0] + s * seg.direction[0], seg.start[1] + s * seg.direction[1])


def _name(kind: str, name: str) -> str:
    if not isinstance(name, str) or not name.strip():
        raise ModelError(f"{kind}: name {name!r} must be a non-empty string")
    return name


def _vector(owner: str, parameter: str, value: Any) -> Vector:
    try:
        x, y = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ModelError(f"{owner}: parameter '{parameter}' = {value!r} must be a pair of numbers (x, y)") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise ModelError(f"{owner}: parameter '{parameter}' = {value!r} must be finite")
    return (x, y)


def _number(owner: str, parameter: str, value: Any, *, minimum: float | None = None) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ModelError(f"{owner}: parameter '{parameter}' = {value!r} is not a number") from None
    if not math.isfinite(v) or (minimum is not None and v < minimum):
        bound = "" if minimum is None else f" ≥ {minimum}"
        raise ModelError(f"{owner}: parameter '{parameter}' = {value!r} must be a finite number{bound}")
    return v


def _function(f: TimeFunction | float | None, owner: str = "time function") -> dict[str, Any]:
    if f is None:
        f = Constant(1.0)
    elif isinstance(f, int | float):
        f = Constant(float(f))
    try:
        return f.to_spec()
    except (AttributeError, TypeError, ValueError):
        raise ModelError(f"{owner}: {f!r} is not a time function with numeric parameters") from None


_Method = TypeVar("_Method", bound=Callable[..., Any])


def _declared(method: _Method) -> _Method:
    """Records a successful ``add_*`` call, so the model can be written to a file and rebuilt exactly."""

    @functools.wraps(method)
    def record(self: Model, *args: Any, **kwargs: Any) -> Any:
        out = method(self, *args, **kwargs)
        self._declarations.append((method.__name__, list(args), dict(kwargs)))
        return out

    return record  # type: ignore[return-value]


class Model:
    """A planar flexible multibody model (x–y plane; gravity [m/s²] defaults to (0, −9.81))."""

    def __init__(self, gravity: Sequence[float] = (0.0, -9.81)) -> None:
        self.gravity = _vector("model", "gravity", gravity)
        self.beams: dict[str, Beam] = {}
        self._beam_options: dict[str, dict[str, Any]] = {}
        self.rigid_bodies: dict[str, dict[str, Any]] = {}
        self._joints: list[dict[str, Any]] = []
        self._loads: list[dict[str, Any]] = []
        self._springs: list[dict[str, Any]] = []
        self._sensors: list[dict[str, Any]] = []
        self._names: set[str] = set()
        self._declarations: list[tuple[str, list[Any], dict[str, Any]]] = []

    def _claim(self, kind: str, name: str) -> str:
        _name(kind, name)
        if name in self._names:
            raise ModelError(f"{kind} '{name}': the name is already used in this model; names must be unique")
        self._names.add(name)
        return name

    # --- bodies -----------------------------------------------------------------------------------------------
    @_declared
    def add_beam(
        self,
        name: str,
        points: Sequence[Sequence[float]],
        elements: int,
        section: Section,
        material: Material,
        *,
        damping_beta: float = 0.0,
        axial_strain: Literal["engineering", "green"] = "engineering",
        curvature: Literal["material", "geometric"] = "material",
        axial_points: int = 3,
        bending_points: int = 3,
    ) -> Beam:
        """Adds a beam along the polyline ``points`` [m] meshed into ``elements`` ANCF elements in all (distributed
        over the segments by length, at least one each). ``damping_beta`` [s] is stiffness-proportional
        (Kelvin–Voigt) damping, σ_d = β E ε̇. ``axial_strain``: ε = |r′| − 1 or Green ½(r′·r′ − 1); ``curvature``:
        (r′ × r″)/|r′|² (material) or /|r′|³ (geometric); Gauss points for the axial and bending terms."""
        self._claim("beam", name)
        owner = f"beam '{name}'"
        if not isinstance(section, Section):
            raise ModelError(f"{owner}: parameter 'section' must be a Section, got {section!r}")
        if not isinstance(material, Material):
            raise ModelError(f"{owner}: parameter 'material' must be a Material, got {material!r}")
        pts = [_vector(owner, f"points[{i}]", p) for i, p in enumerate(points)]
        if len(pts) < 2:
            raise ModelError(f"{owner}: parameter 'points' needs at least two points, got {len(pts)}")
        if not isinstance(elements, int) or isinstance(elements, bool) or elements < len(pts) - 1:
            raise ModelError(
                f"{owner}: parameter 'elements' = {elements!r} must be an integer ≥ {len(pts) - 1} "
                "(at least one element per segment)"
            )
        _core.check_elements(name, float(elements + sum(b.elements for b in self.beams.values())))
        lengths = [math.dist(a, b) for a, b in itertools.pairwise(pts)]
        for i, seg_len in enumerate(lengths):
            if seg_len <= 0.0:
                raise ModelError(f"{owner}: points[{i}] and points[{i + 1}] coincide; segments need a length > 0")
        # straight runs are merged: only real corners split the beam
        runs: list[list[int]] = [[0, 1]]
        for i in range(1, len(pts) - 1):
            d0 = np.subtract(pts[i], pts[i - 1]) / lengths[i - 1]
            d1 = np.subtract(pts[i + 1], pts[i]) / lengths[i]
            if abs(d0[0] * d1[1] - d0[1] * d1[0]) < 1e-12 and float(np.dot(d0, d1)) > 0:
                runs[-1][1] = i + 1
            else:
                runs.append([i, i + 1])
        run_lengths = [math.dist(pts[a], pts[b]) for a, b in runs]
        total = sum(run_lengths)
        counts = [max(1, round(elements * rl / total)) for rl in run_lengths]
        counts[int(np.argmax(run_lengths))] += elements - sum(counts)
        if min(counts) < 1:
            raise ModelError(f"{owner}: parameter 'elements' = {elements} is too few for {len(runs)} segments")
        segments = []
        s0 = 0.0
        for k, ((a, b), rl, n) in enumerate(zip(runs, run_lengths, counts, strict=True)):
            direction = ((pts[b][0] - pts[a][0]) / rl, (pts[b][1] - pts[a][1]) / rl)
            seg_name = name if len(runs) == 1 else f"{name}[{k}]"
            segments.append(BeamSegment(seg_name, s0, rl, pts[a], direction, n))
            s0 += rl
        beam = Beam(name, tuple(segments), section, material)
        for key, value, allowed in (
            ("axial_strain", axial_strain, ("engineering", "green")),
            ("curvature", curvature, ("material", "geometric")),
        ):
            if value not in allowed:
                raise ModelError(f"{owner}: parameter '{key}' = {value!r} is not allowed; use one of {allowed}")
        self.beams[name] = beam
        self._beam_options[name] = {
            "damping_beta": _number(owner, "damping_beta", damping_beta, minimum=0.0),
            "axial_strain": axial_strain,
            "curvature": curvature,
            "integration": {"axial_points": axial_points, "bending_points": bending_points},
        }
        for k in range(1, len(segments)):
            a, b = segments[k - 1], segments[k]
            self._joints.append(
                {
                    "type": "fixed",
                    "name": f"{name}:corner{k}",
                    "a": {"on": "beam", "beam": a.name, "arc_length": a.length},
                    "b": {"on": "beam", "beam": b.name, "arc_length": 0.0},
                }
            )
        return beam

    @_declared
    def add_rigid_body(
        self,
        name: str,
        mass: float,
        inertia: float,
        position: Sequence[float],
        *,
        angle: float = 0.0,
        velocity: Sequence[float] = (0.0, 0.0, 0.0),
    ) -> str:
        """Adds a rigid body of mass m [kg] and inertia J [kg·m²] about its centre of mass at ``position`` [m],
        orientation ``angle`` [rad], initial velocity (vx, vy, ω) [m/s, m/s, rad/s]."""
        self._claim("rigid body", name)
        owner = f"rigid body '{name}'"
        vel = [_number(owner, f"velocity[{i}]", v) for i, v in enumerate(velocity)]
        if len(vel) != 3:
            raise ModelError(f"{owner}: parameter 'velocity' must have three entries (vx, vy, ω)")
        self.rigid_bodies[name] = {
            "name": name,
            "mass": _number(owner, "mass", mass),
            "inertia": _number(owner, "inertia", inertia),
            "position": list(_vector(owner, "position", position)),
            "angle": _number(owner, "angle", angle),
            "velocity": vel,
        }
        return name

    # --- markers ----------------------------------------------------------------------------------------------
    def _marker(self, owner: str, marker: Marker) -> dict[str, Any]:
        if isinstance(marker, Ground):
            return {
                "on": "ground",
                "position": list(_vector(owner, "position", marker.position)),
                "angle": marker.angle,
            }
        if isinstance(marker, BodyPoint):
            if marker.body not in self.rigid_bodies:
                raise ModelError(f"{owner}: no rigid body named '{marker.body}'; known: {sorted(self.rigid_bodies)}")
            return {
                "on": "body",
                "body": marker.body,
                "local": list(_vector(owner, "local", marker.local)),
                "angle": marker.angle,
            }
        if isinstance(marker, BeamPoint):
            if marker.beam not in self.beams:
                raise ModelError(f"{owner}: no beam named '{marker.beam}'; known: {sorted(self.beams)}")
            seg, s = self.beams[marker.beam].locate(marker.arc_length, owner)
            return {"on": "beam", "beam": seg.name, "arc_length": s}
        raise ModelError(f"{owner}: {marker!r} is not a marker (Ground, BodyPoint or BeamPoint)")

    def marker_position(self, marker: Marker) -> Vector:
        """Initial position [m] of a marker."""
        if isinstance(marker, Ground):
            return marker.position
        if isinstance(marker, BeamPoint):
            return self.beams[marker.beam].position(marker.arc_length)
        body = self.rigid_bodies[marker.body]
        c, s = math.cos(body["angle"]), math.sin(body["angle"])
        x, y = marker.local
        return (body["position"][0] + c * x - s * y, body["position"][1] + s * x + c * y)

    def _marker_angle(self, marker: Marker) -> float:
        if isinstance(marker, Ground):
            return marker.angle
        if isinstance(marker, BeamPoint):
            seg, _ = self.beams[marker.beam].locate(marker.arc_length)
            return math.atan2(seg.direction[1], seg.direction[0])
        return self.rigid_bodies[marker.body]["angle"] + marker.angle

    # --- joints -----------------------------------------------------------------------------------------------
    def _joint(self, kind: str, name: str, a: Marker, b: Marker, **extra: Any) -> str:
        self._claim("joint", name)
        owner = f"joint '{name}'"
        self._joints.append(
            {"type": kind, "name": name, "a": self._marker(owner, a), "b": self._marker(owner, b), **extra}
        )
        return name

    @_declared
    def add_revolute(self, name: str, a: Marker, b: Marker) -> str:
        """Pin joint: the points of markers a and b coincide (they must coincide initially)."""
        return self._joint("revolute", name, a, b)

    @_declared
    def add_weld(self, name: str, a: Marker, b: Marker) -> str:
        """Weld: points coincide and the relative orientation keeps its initial value (for a beam marker the slope
        direction turns with the other side; its stretch stays free)."""
        return self._joint("fixed", name, a, b)

    @_declared
    def add_clamp(self, name: str, marker: Marker) -> str:
        """Clamp a beam point or body to the ground where it is: position and direction held."""
        self._marker(f"joint '{name}'", marker)
        ground = Ground(self.marker_position(marker), self._marker_angle(marker))
        return self._joint("fixed", name, marker, ground)

    @_declared
    def add_pin_to_ground(self, name: str, marker: Marker) -> str:
        """Pin a beam point or body point to the ground where it is."""
        self._marker(f"joint '{name}'", marker)
        return self._joint("revolute", name, marker, Ground(self.marker_position(marker)))

    @_declared
    def add_prismatic(self, name: str, a: Marker, b: Marker, *, axis_angle: float = 0.0) -> str:
        """Slider: b moves along the axis through a at ``axis_angle`` [rad] in a's frame; no relative rotation.
        Markers on rigid bodies or the ground."""
        return self._joint("prismatic", name, a, b, axis_angle=_number(f"joint '{name}'", "axis_angle", axis_angle))

    @_declared
    def add_prescribed_motion(
        self,
        name: str,
        body: str,
        *,
        x: TimeFunction | None = None,
        y: TimeFunction | None = None,
        theta: TimeFunction | None = None,
    ) -> list[str]:
        """Prescribes x(t), y(t) [m] and/or θ(t) [rad] of a rigid body's centre of mass; one driver
        ``name.x`` / ``name.y`` / ``name.theta`` per given function."""
        if body not in self.rigid_bodies:
            raise ModelError(f"driver '{name}': no rigid body named '{body}'; known: {sorted(self.rigid_bodies)}")
        names = []
        for coord, f in (("x", x), ("y", y), ("theta", theta)):
            if f is not None:
                driver = self._claim("joint", f"{name}.{coord}")
                self._joints.append(
                    {
                        "type": "prescribed",
                        "name": driver,
                        "coordinate": {"of": "body", "body": body, "coordinate": coord},
                        "function": _function(f, f"driver '{driver}'"),
                    }
                )
                names.append(driver)
        if not names:
            raise ModelError(f"driver '{name}': give at least one of x, y, theta")
        return names

    @_declared
    def add_prescribed_node(
        self,
        name: str,
        beam: str,
        node: int,
        coordinate: Literal["x", "y", "slope_x", "slope_y"],
        function: TimeFunction,
    ) -> str:
        """Prescribes one coordinate of a beam node (numbered from 0 along the beam) as a function of time."""
        if beam not in self.beams:
            raise ModelError(f"driver '{name}': no beam named '{beam}'; known: {sorted(self.beams)}")
        segments = self.beams[beam].segments
        seg = segments[0]
        local = node
        for seg in segments:
            if local <= seg.elements:
                break
            local -= seg.elements
        self._claim("joint", name)
        self._joints.append(
            {
                "type": "prescribed",
                "name": name,
                "coordinate": {"of": "beam_node", "beam": seg.name, "node": local, "coordinate": coordinate},
                "function": _function(function, f"driver '{name}'"),
            }
        )
        return name

    # --- loads and springs ------------------------------------------------------------------------------------
    @_declared
    def add_force(
        self,
        name: str,
        marker: Marker,
        force: Sequence[float],
        *,
        follower: bool = False,
        function: TimeFunction | None = None,
    ) -> str:
        """Point force F(t) = f(t)·force [N], in the global frame or, with ``follower``, in the marker's frame
        (for a beam: x along the tangent, y along the left normal)."""
        self._claim("load", name)
        owner = f"load '{name}'"
        self._loads.append(
            {
                "type": "force",
                "name": name,
                "marker": self._marker(owner, marker),
                "force": list(_vector(owner, "force", force)),
                "follower": bool(follower),
                "function": _function(function, owner),
            }
        )
        return name

    @_declared
    def add_moment(self, name: str, marker: Marker, moment: float, *, function: TimeFunction | None = None) -> str:
        """Point moment M(t) = f(t)·moment [N·m] about e_z."""
        self._claim("load", name)
        owner = f"load '{name}'"
        self._loads.append(
            {
                "type": "moment",
                "name": name,
                "marker": self._marker(owner, marker),
                "moment": _number(owner, "moment", moment),
                "function": _function(function, owner),
            }
        )
        return name

    @_declared
    def add_distributed_load(
        self, name: str, beam: str, load: Sequence[float], *, function: TimeFunction | None = None
    ) -> str:
        """Uniform load f(t)·load [N/m] per unit reference length along a whole beam, global frame."""
        self._claim("load", name)
        owner = f"load '{name}'"
        if beam not in self.beams:
            raise ModelError(f"{owner}: no beam named '{beam}'; known: {sorted(self.beams)}")
        w = list(_vector(owner, "load", load))
        for k, seg in enumerate(self.beams[beam].segments):
            self._loads.append(
                {
                    "type": "distributed",
                    "name": name if k == 0 else f"{name}[{k}]",
                    "beam": seg.name,
                    "load": w,
                    "function": _function(function, owner),
                }
            )
        return name

    @_declared
    def add_spring(
        self,
        name: str,
        a: Marker,
        b: Marker,
        stiffness: float,
        *,
        damping: float = 0.0,
        rest_length: float | None = None,
    ) -> str:
        """Translational spring–damper between two points: k [N/m], c [N·s/m], rest length [m] (initial distance
        if None)."""
        rest = None if rest_length is None else _number(f"spring '{name}'", "rest_length", rest_length, minimum=0)
        return self._spring("translational", name, a, b, stiffness, damping, rest_length=rest)

    @_declared
    def add_torsion_spring(
        self,
        name: str,
        a: Marker,
        b: Marker,
        stiffness: float,
        *,
        damping: float = 0.0,
        rest_angle: float | None = None,
    ) -> str:
        """Rotational spring–damper M = k(φ_b − φ_a − φ₀) + c(φ̇_b − φ̇_a): k [N·m/rad], c [N·m·s/rad], rest angle
        φ₀ [rad] (initial relative angle if None)."""
        rest = None if rest_angle is None else _number(f"spring '{name}'", "rest_angle", rest_angle)
        return self._spring("rotational", name, a, b, stiffness, damping, rest_angle=rest)

    def _spring(
        self, kind: str, name: str, a: Marker, b: Marker, stiffness: float, damping: float, **rest: float | None
    ) -> str:
        self._claim("spring", name)
        owner = f"spring '{name}'"
        self._springs.append(
            {
                "type": kind,
                "name": name,
                "a": self._marker(owner, a),
                "b": self._marker(owner, b),
                "stiffness": _number(owner, "stiffness", stiffness, minimum=0),
                "damping": _number(owner, "damping", damping, minimum=0),
                **rest,
            }
        )
        return name

    # --- sensors ----------------------------------------------------------------------------------------------
    @_declared
    def add_sensor(self, name: str, quantity: Literal["position", "velocity", "acceleration"], marker: Marker) -> str:
        """Records a marker point's position [m], velocity [m/s] or acceleration [m/s²] at every output as columns
        ``name_x``/``name_y`` (``_vx``/``_vy``, ``_ax``/``_ay``)."""
        self._claim("sensor", name)
        if quantity not in ("position", "velocity", "acceleration"):
            raise ModelError(f"sensor '{name}': quantity {quantity!r} must be position, velocity or acceleration")
        self._sensors.append(
            {"name": name, "quantity": {"type": quantity, "marker": self._marker(f"sensor '{name}'", marker)}}
        )
        return name

    @_declared
    def add_strain_sensor(self, name: str, beam: str, arc_length: float) -> str:
        """Records the section state of a beam at arc length s [m] relative to its reference shape: axial strain ε [–],
        curvature κ [1/m] (exact, Eq. 16), axial force N = EAε [N] and bending moment M = EIκ [N·m], as columns
        ``name_strain``, ``name_curvature``, ``name_axial_force``, ``name_bending_moment``."""
        self._claim("sensor", name)
        seg_marker = self._marker(f"sensor '{name}'", BeamPoint(beam, arc_length))
        self._sensors.append(
            {
                "name": name,
                "quantity": {"type": "beam_strain", "beam": seg_marker["beam"], "arc_length": seg_marker["arc_length"]},
            }
        )
        return name

    @_declared
    def add_stress_sensor(
        self,
        name: str,
        beam: str,
        arc_length: float,
        fibre: float | str = "top",
        *,
        curvature: Literal["exact", "small_strain"] = "exact",
    ) -> str:
        """Records the fibre stress σ = E(ε − yκ) [Pa] of a beam at arc length s [m] and fibre y [m] along the left
        normal (or ``"top"``/``"bottom"``, the section's outer fibres) as column ``name``; curvature by Eq. 16
        (``"exact"``) or Eq. 17 (``"small_strain"``)."""
        self._claim("sensor", name)
        owner = f"sensor '{name}'"
        seg_marker = self._marker(owner, BeamPoint(beam, arc_length))
        section = self.beams[beam].section
        y = {"top": section.fibre_top, "bottom": section.fibre_bottom}.get(fibre) if isinstance(fibre, str) else fibre
        if y is None:
            raise ModelError(f"{owner}: parameter 'fibre' = {fibre!r} must be a number [m], 'top' or 'bottom'")
        y = _number(owner, "fibre", y)
        if not section.fibre_bottom * (1 + 1e-12) <= y <= section.fibre_top * (1 + 1e-12):
            raise ModelError(
                f"{owner}: parameter 'fibre' = {fibre!r} m lies outside the section of beam '{beam}'; allowed are "
                f"y from {section.fibre_bottom} m (bottom) to {section.fibre_top} m (top)"
            )
        if curvature not in ("exact", "small_strain"):
            raise ModelError(f"{owner}: parameter 'curvature' = {curvature!r} must be 'exact' or 'small_strain'")
        self._sensors.append(
            {
                "name": name,
                "quantity": {
                    "type": "beam_stress",
                    "beam": seg_marker["beam"],
                    "arc_length": seg_marker["arc_length"],
                    "fibre": y,
                    "curvature": curvature,
                },
            }
        )
        return name

    @_declared
    def add_reaction_sensor(self, name: str, joint: str) -> str:
        """Records a joint's reaction on its first marker's body (Fx, Fy [N], Mz [N·m]) as ``name_fx/fy/mz``."""
        self._claim("sensor", name)
        self._sensors.append({"name": name, "quantity": {"type": "reaction", "joint": joint}})
        return name

    # --- assembly and solution --------------------------------------------------------------------------------
    def to_spec(self) -> dict[str, Any]:
        """The model as plain data (the core's model description; SI units)."""
        beams = []
        for beam in self.beams.values():
            opts = self._beam_options[beam.name]
            for seg in beam.segments:
                n = seg.elements
                le = seg.length / n
                (x0, y0), (dx, dy) = seg.start, seg.direction
                beams.append(
                    {
                        "name": seg.name,
                        "nodes": [[x0 + i * le * dx, y0 + i * le * dy, dx, dy] for i in range(n + 1)],
                        "element_lengths": [le] * n,
                        "youngs_modulus": beam.material.youngs_modulus,
                        "density": beam.material.density,
                        "area": beam.section.area,
                        "second_moment": beam.section.second_moment,
                        **opts,
                    }
                )
        return {
            "gravity": list(self.gravity),
            "beams": beams,
            "rigid_bodies": list(self.rigid_bodies.values()),
            "joints": self._joints,
            "loads": self._loads,
            "springs": self._springs,
            "sensors": self._sensors,
        }

    def to_json(self) -> str:
        """The core's model description as JSON (SI units)."""
        return json.dumps(self.to_spec())

    def to_dict(self) -> dict[str, Any]:
        """The model as the sequence of its declarations (plain data, SI units), for files; see ``from_dict``."""
        return {
            "format": "flexmbd-model",
            "version": 1,
            "units": "SI",
            "gravity": list(self.gravity),
            "declarations": [[name, encode(args), encode(kwargs)] for name, args, kwargs in self._declarations],
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Model:
        """Rebuilds a model written by ``to_dict`` by replaying its declarations."""
        if data.get("format") != "flexmbd-model":
            raise ModelError(f"not a flexmbd model description (format = {data.get('format')!r})")
        model = cls(gravity=data["gravity"])
        for name, args, kwargs in data["declarations"]:
            if not name.startswith("add_") or not hasattr(model, name):
                raise ModelError(f"unknown declaration {name!r} in the model description")
            getattr(model, name)(*decode(args), **decode(kwargs))
        return model

    def assemble(self) -> dict[str, Any]:
        """Validates the whole model (raises ``ModelError`` naming the item and parameter) and returns its layout:
        number of coordinates ``ndof``, constraint rows ``ncon``, and where each beam, body and joint is."""
        return _core.check_model(self.to_json())

    def solve_static(self, options: StaticOptions | None = None) -> StaticResult:
        """Static equilibrium under gravity and the loads at ``options.time`` (loads stepped automatically)."""
        options = options or StaticOptions()
        layout = self.assemble()
        raw = _core.solve_static(self.to_json(), json.dumps(options.to_spec()))
        return StaticResult(self, layout, raw)

    def modal(self, n_modes: int, about: StaticResult | None = None) -> ModalResult:
        """The ``n_modes`` lowest natural frequencies [Hz] and mode shapes of the constrained system linearized
        about a static equilibrium (``about``; with its preload) or, if None, about the unloaded initial state."""
        layout = self.assemble()
        if about is None:
            q = layout["q0"]
            lam = np.zeros(layout["ncon"])
        else:
            q, lam = about.coordinates, about.multipliers
        raw = _core.modal(self.to_json(), list(map(float, q)), list(map(float, lam)), int(n_modes))
        return ModalResult(raw, layout["ndof"])

    def check_simulation(self, t_end: float, options: SolverOptions | None = None) -> None:
        """Checks, without running it, that ``simulate(t_end, options)`` can start: the model, the options' ranges
        and the memory its outputs need; raises ``ModelError`` or ``OptionsError`` otherwise."""
        options = options or SolverOptions()
        t_end = _number("simulate", "t_end", t_end, minimum=0.0)
        _core.check_run(self.to_json(), json.dumps(options.to_spec(t_end)))

    def simulate(
        self,
        t_end: float,
        options: SolverOptions | None = None,
        progress: Callable[[float], None] | None = None,
        results_file: str | Path | None = None,
    ) -> SimulationResult:
        """Integrates from the initial state (released at rest unless velocities were given) to ``t_end`` [s] with
        generalized-α. ``progress(t)`` is called about five times a second if given. With ``results_file`` the
        outputs are written to that HDF5 file while the run goes on (see ``flexmbd.io.results_file``). The GIL is
        released during the run; Ctrl-C stops it and raises ``KeyboardInterrupt`` with ``.results``. A solver
        failure raises ``SolverError`` with ``.results`` up to the last converged output; the results file then
        holds the same outputs and says how the run ended."""
        from flexmbd.io.results_file import ResultsWriter

        options = options or SolverOptions()
        t_end = _number("simulate", "t_end", t_end, minimum=0.0)
        layout = self.assemble()
        options_json = json.dumps(options.to_spec(t_end))
        writer = ResultsWriter(results_file, self, layout, options_json, t_end) if results_file else None
        raw, error = _core.simulate(self.to_json(), options_json, progress, writer.append if writer else None)
        result = SimulationResult(self, layout, raw)
        if writer:
            writer.append(raw, first=raw["delivered"])
            status = (
                result.status
                if error is None
                else ("interrupted" if isinstance(error, KeyboardInterrupt) else "failed")
            )
            writer.close(status, "; ".join(result.warnings) if error is None else str(error), result.stats)
        if error is not None:
            raise_with_results(error, result)
        for finding in result.warnings:
            warnings.warn(f"simulate: {finding}", QualityWarning, stacklevel=2)
        return result
