"""Reading a model file: TOML, overrides, validation and the build of the model through the API, with every error
located in the file (``ModelFileError``)."""

from __future__ import annotations

import copy
import re
import sys
import tomllib
import typing
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pydantic import (
    ValidationError,
)

from flexmbd.errors import ModelError, ModelFileError, OptionsError
from flexmbd.io.model_file.fields import COLLECTIONS, listed, override_field
from flexmbd.io.model_file.functions import _time_function
from flexmbd.io.model_file.items import (
    ChordDeflectionSensor,
    ClampJoint,
    ContactSensor,
    ContactTable,
    DistributedLoad,
    ForceLoad,
    JointTable,
    KinematicSensor,
    LoadTable,
    Motor,
    MovingForceLoad,
    PinToGroundJoint,
    PrescribedMotion,
    PrescribedNode,
    PrismaticJoint,
    ReactionSensor,
    RevoluteJoint,
    SensorTable,
    SlidingJoint,
    SlidingSensor,
    SpringTable,
    StrainSensor,
    TranslationalSpring,
)
from flexmbd.io.model_file.locations import SourceLines, validation_error
from flexmbd.io.model_file.overrides import apply_override
from flexmbd.io.model_file.parts import BeamTable, MarkerTable, RigidBodyTable, _section
from flexmbd.io.model_file.settings import ModelFile
from flexmbd.model.contact import Circle, Line
from flexmbd.model.markers import BeamPoint, BodyPoint, Ground, Marker
from flexmbd.model.model import Model
from flexmbd.model.sections import (
    Material,
)
from flexmbd.units import (
    clipped,
    shown,
)

if TYPE_CHECKING:
    from flexmbd.post.results import SimulationResult


# --- reading ------------------------------------------------------------------------------------------------------
class LoadedModel:
    """A validated model file: ``data`` (the TOML document after overrides, as written), ``spec`` (the validated
    tables, SI values), ``path`` and the overrides applied; ``build()`` makes the ``Model``."""

    def __init__(
        self, path: str, data: dict[str, Any], spec: ModelFile, overrides: list[str], lines: SourceLines
    ) -> None:
        self.path, self.data, self.spec, self.overrides, self._lines = path, data, spec, overrides, lines

    def variant(self, override: str) -> LoadedModel:
        """This model with one more ``key=value`` override (e.g. another mesh)."""
        data = copy.deepcopy(self.data)
        applied = apply_override(data, override, self.path)
        return _validated(self.path, data, [*self.overrides, applied], self._lines)

    def mesh_variant(self, elements: int) -> LoadedModel:
        """This model with the mesh study's beam meshed into ``elements`` elements."""
        study = self.spec.report.mesh_study
        assert study is not None, "the file defines no mesh study"
        return self.variant(f"beam.{study.beam}.elements={elements}")

    def prepare(self) -> Model:
        """Everything ``flexmbd run`` does before it simulates, so that ``flexmbd check`` refuses what the run would:
        the model, the solver options and the model of every mesh-study run; ``ModelFileError`` at the first
        problem."""
        model = self.build()
        try:
            model.check_simulation(self.spec.solver.t_end, self.spec.solver.options(record_state=True))
        except OptionsError as e:  # the core names the option
            raise self.error(("solver", *(e.option or "").split(".")), str(e)) from None
        study = self.spec.report.mesh_study
        if study is None:
            return model
        for n in study.elements:
            try:
                self.mesh_variant(n).build()
            except ModelFileError as e:
                where = f"field {shown(e.field)}" + (f", line {e.line}" if e.line else "")
                raise self.error(
                    ("report", "mesh_study", "elements"),
                    f"the mesh study's run with {n} elements in beam {shown(study.beam)} cannot be built: "
                    f"{where}: {e.reason}",
                ) from None
        return model

    def error(self, field: tuple[str | int, ...], message: str) -> ModelFileError:
        """An error at ``field`` (a path into the document), located in the file or in the override."""
        dotted = ".".join(map(str, field))
        for override in self.overrides:
            key = override_field(override)
            if dotted == key or dotted.startswith(key + "."):  # the value at fault came from the override
                return ModelFileError(f"{message} (set by --set {clipped(override)})", path=self.path, field=dotted)
        return ModelFileError(message, path=self.path, line=self._lines.find(field), field=dotted)

    def simulate(
        self,
        record_state: bool = True,
        *,
        model: Model | None = None,
        progress: Callable[[float], None] | bool | None = None,
        results_file: str | Path | None = None,
    ) -> SimulationResult:
        """The run the file describes: its model (``model`` if it was built already) simulated to ``[solver] t_end``
        [s] with its solver settings, the full state kept if ``record_state``; ``progress`` and ``results_file`` as
        in ``Model.simulate``. The one way a model file is run: by ``flexmbd run``, the studies, the tests and the
        documentation."""
        model = self.build() if model is None else model
        options = self.spec.solver.options(record_state)
        return model.simulate(self.spec.solver.t_end, options, progress, results_file=results_file)

    def build(self) -> Model:
        """The ``Model`` this file describes; cross-references and the model's own checks raise ``ModelFileError``
        at the item concerned."""
        spec = self.spec
        model = Model(gravity=spec.gravity)
        for name, section in spec.section.items():
            try:
                _section(section)
            except ModelError as e:
                raise self.error(("section", name), str(e)) from None
            except OverflowError:
                raise self.error(
                    ("section", name), "the section is too large: its second moment of area overflows (> 1.8e308 m⁴)"
                ) from None
        for name, beam in spec.beam.items():
            for key, known in (("section", spec.section), ("material", spec.material)):
                if getattr(beam, key) not in known:
                    ref = shown(getattr(beam, key))
                    raise self.error(
                        ("beam", name, key),
                        f"no {key} named {ref}; defined: {listed(known)} (add a [{key}.NAME] table)",
                    )
        steps: list[tuple[str, str, Callable[[Model, str, Any], None]]] = [
            *(("beam", n, self._add_beam) for n in spec.beam),
            *(("rigid_body", n, self._add_rigid_body) for n in spec.rigid_body),
            *(("joint", n, self._add_joint) for n in spec.joint),
            *(("load", n, self._add_load) for n in spec.load),
            *(("spring", n, self._add_spring) for n in spec.spring),
            *(("contact", n, self._add_contact) for n in spec.contact),
            *(("sensor", n, self._add_sensor) for n in spec.sensor),
        ]
        for kind, name, add in steps:
            try:
                add(model, name, getattr(spec, kind)[name])
            except ModelFileError:
                raise
            except ModelError as e:
                raise self.error((kind, name), e.reason) from None
            except ArithmeticError as e:  # e.g. a length times the element count beyond the float range
                raise self.error(
                    (kind, name), f"its values overflow the floating-point range (±1.8e308): {e}"
                ) from None
        try:
            system = model.assemble()
        except ModelError as e:  # the core names the item at fault
            kinds = [k for k in COLLECTIONS if e.item is not None and e.item in getattr(spec, k)]
            if kinds:
                raise self.error((kinds[0], str(e.item)), str(e)) from None
            raise ModelFileError(str(e), path=self.path) from None
        columns = [column for column, *_ in system.sensor_columns]
        self._check_run_settings(model, columns)
        return model

    # builders of the items
    def _marker(self, model: Model, field: tuple[str, ...], m: MarkerTable) -> Marker:
        if m.ground is not None:
            return Ground(m.ground, m.angle or 0.0)
        if m.body is not None:
            if m.body not in model.rigid_bodies:
                raise self.error(
                    (*field, "body"), f"no rigid body named {shown(m.body)}; defined: {listed(model.rigid_bodies)}"
                )
            return BodyPoint(m.body, m.local or (0.0, 0.0), m.angle or 0.0)
        assert m.beam is not None
        if m.beam not in model.beams:
            raise self.error((*field, "beam"), f"no beam named {shown(m.beam)}; defined: {listed(model.beams)}")
        beam = model.beams[m.beam]
        if m.element is not None:
            if m.element >= beam.elements:
                raise self.error(
                    (*field, "element"),
                    f"element = {shown(m.element)} is not allowed; beam {shown(m.beam)} has elements 0 … "
                    f"{beam.elements - 1}",
                )
            return BeamPoint(m.beam, beam.geometry.arc_length(m.element, m.xi or 0.0))
        s = {"start": 0.0, "end": beam.length}.get(m.s, m.s)  # type: ignore[arg-type]
        if not 0.0 <= float(s) <= beam.length * (1 + 1e-12):  # type: ignore[arg-type]
            raise self.error(
                (*field, "s"), f"s = {m.s} m is not allowed; beam '{m.beam}' runs from s = 0 to {beam.length} m"
            )
        return BeamPoint(m.beam, float(s))  # type: ignore[arg-type]

    def _add_beam(self, model: Model, name: str, b: BeamTable) -> None:
        spec = self.spec
        material = spec.material[b.material]
        model.add_beam(
            name,
            b.points,
            b.elements,
            _section(spec.section[b.section]),
            Material(youngs_modulus=material.youngs_modulus, density=material.density, name=b.material),
            damping_beta=b.damping_beta,
            axial_strain=b.axial_strain,
            curvature=b.curvature,
            axial_points=b.axial_points,
            bending_points=b.bending_points,
            velocity=b.velocity,
            angular_velocity=b.angular_velocity,
            about=b.about,
            node_velocities=b.node_velocities,
            prestrain=b.prestrain,
            natural_length=b.natural_length,
        )

    def _add_rigid_body(self, model: Model, name: str, b: RigidBodyTable) -> None:
        model.add_rigid_body(name, b.mass, b.inertia, b.position, angle=b.angle, velocity=b.velocity)

    def _add_joint(self, model: Model, name: str, j: JointTable) -> None:
        field = ("joint", name)
        if isinstance(j, ClampJoint | PinToGroundJoint):
            add = model.add_clamp if isinstance(j, ClampJoint) else model.add_pin_to_ground
            add(name, self._marker(model, (*field, "at"), j.at))
            return
        if isinstance(j, PrescribedMotion):
            if j.body not in model.rigid_bodies:
                raise self.error(
                    (*field, "body"), f"no rigid body named {shown(j.body)}; defined: {listed(model.rigid_bodies)}"
                )
            model.add_prescribed_motion(
                name, j.body, x=_time_function(j.x), y=_time_function(j.y), theta=_time_function(j.theta)
            )
            return
        if isinstance(j, Motor):
            if j.body not in model.rigid_bodies:
                raise self.error(
                    (*field, "body"), f"no rigid body named {shown(j.body)}; defined: {listed(model.rigid_bodies)}"
                )
            model.add_motor(name, j.body, **j.rates())
            return
        if isinstance(j, SlidingJoint):
            if j.beam not in model.beams:
                raise self.error((*field, "beam"), f"no beam named {shown(j.beam)}; defined: {listed(model.beams)}")
            at = self._marker(model, (*field, "at"), j.at)
            model.add_sliding_joint(name, at, j.beam, position=_time_function(j.position), friction=j.friction_law())
            return
        if isinstance(j, PrescribedNode):
            if j.beam not in model.beams:
                raise self.error((*field, "beam"), f"no beam named {shown(j.beam)}; defined: {listed(model.beams)}")
            if j.node > model.beams[j.beam].elements:
                raise self.error(
                    (*field, "node"),
                    f"node = {shown(j.node)} is not allowed; beam {shown(j.beam)} has nodes 0 … "
                    f"{model.beams[j.beam].elements}",
                )
            model.add_prescribed_node(name, j.beam, j.node, j.coordinate, _time_function(j.function))
            return
        a, b = self._marker(model, (*field, "a"), j.a), self._marker(model, (*field, "b"), j.b)
        if isinstance(j, PrismaticJoint):
            model.add_prismatic(name, a, b, axis_angle=j.axis_angle)
        else:
            (model.add_revolute if isinstance(j, RevoluteJoint) else model.add_weld)(name, a, b)

    def _add_load(self, model: Model, name: str, load: LoadTable) -> None:
        f = _time_function(load.function)
        if isinstance(load, DistributedLoad | MovingForceLoad):
            if load.beam not in model.beams:
                raise self.error(
                    ("load", name, "beam"), f"no beam named {shown(load.beam)}; defined: {listed(model.beams)}"
                )
            if isinstance(load, MovingForceLoad):
                model.add_moving_force(name, load.beam, _time_function(load.position), load.force, function=f)
            else:
                model.add_distributed_load(name, load.beam, load.load, function=f)
            return
        at = self._marker(model, ("load", name, "at"), load.at)
        if isinstance(load, ForceLoad):
            model.add_force(name, at, load.force, follower=load.follower, function=f)
        else:
            model.add_moment(name, at, load.moment, function=f)

    def _add_spring(self, model: Model, name: str, s: SpringTable) -> None:
        a, b = self._marker(model, ("spring", name, "a"), s.a), self._marker(model, ("spring", name, "b"), s.b)
        if isinstance(s, TranslationalSpring):
            model.add_spring(name, a, b, s.stiffness, damping=s.damping, rest_length=s.rest_length)
        else:
            model.add_torsion_spring(name, a, b, s.stiffness, damping=s.damping, rest_angle=s.rest_angle)

    def _add_contact(self, model: Model, name: str, c: ContactTable) -> None:
        if c.beam not in model.beams:
            known = listed(model.beams)
            raise self.error(("contact", name, "beam"), f"no beam named {shown(c.beam)}; defined: {known}")
        at = self._marker(model, ("contact", name, "obstacle", "at"), c.obstacle.at)
        obstacle = Circle(at, c.obstacle.radius) if c.obstacle.radius is not None else Line(at, c.obstacle.angle)
        model.add_contact(
            name,
            c.beam,
            obstacle,
            stiffness=c.stiffness,
            damping=c.damping,
            friction=c.friction_law(),
            offset=c.offset,
        )

    def _add_sensor(self, model: Model, name: str, s: SensorTable) -> None:
        if isinstance(s, ContactSensor):
            if s.contact not in self.spec.contact:
                raise self.error(
                    ("sensor", name, "contact"),
                    f"no contact named {shown(s.contact)}; defined: {listed(self.spec.contact)}",
                )
            model.add_contact_sensor(name, s.contact, output_interval=s.output_interval)
            return
        if isinstance(s, ReactionSensor | SlidingSensor):
            joints = self.spec.joint if isinstance(s, ReactionSensor) else self._sliding_joints()
            if s.joint not in joints:
                what = "joint" if isinstance(s, ReactionSensor) else "sliding joint"
                raise self.error(
                    ("sensor", name, "joint"), f"no {what} named {shown(s.joint)}; defined: {listed(joints)}"
                )
            add = model.add_reaction_sensor if isinstance(s, ReactionSensor) else model.add_sliding_sensor
            add(name, s.joint, output_interval=s.output_interval)
            return
        at = self._marker(model, ("sensor", name, "at"), s.at)
        if isinstance(s, KinematicSensor):
            relative = (
                None if s.relative_to is None else self._marker(model, ("sensor", name, "relative_to"), s.relative_to)
            )
            model.add_sensor(name, s.type, at, relative_to=relative, output_interval=s.output_interval)
            return
        if not isinstance(at, BeamPoint):
            raise self.error(("sensor", name, "at"), f"a {s.type} sensor needs a beam marker {{ beam = NAME, s = … }}")
        every = s.output_interval
        if isinstance(s, ChordDeflectionSensor):
            model.add_chord_deflection_sensor(name, at.beam, at.arc_length, output_interval=every)
        elif isinstance(s, StrainSensor):
            model.add_strain_sensor(name, at.beam, at.arc_length, method=s.method, output_interval=every)
        else:
            model.add_stress_sensor(
                name, at.beam, at.arc_length, s.fibre, method=s.method, curvature=s.curvature, output_interval=every
            )

    def _sliding_joints(self) -> list[str]:
        return [name for name, j in self.spec.joint.items() if isinstance(j, SlidingJoint)]

    def _check_run_settings(self, model: Model, columns: list[str]) -> None:
        study = self.spec.report.mesh_study
        if study is not None:
            if study.beam not in model.beams:
                raise self.error(
                    ("report", "mesh_study", "beam"),
                    f"no beam named {shown(study.beam)}; defined: {listed(model.beams)}",
                )
            if study.sensor not in columns:
                raise self.error(
                    ("report", "mesh_study", "sensor"),
                    f"no sensor column named {shown(study.sensor)}; the model's sensor columns are {listed(columns)}",
                )
        fatigue = self.spec.fatigue
        if fatigue is not None and fatigue.beam not in model.beams:
            raise self.error(
                ("fatigue", "beam"), f"no beam named {shown(fatigue.beam)}; defined: {listed(model.beams)}"
            )
        t_end = self.spec.solver.t_end
        if fatigue is not None and fatigue.t_start is not None and fatigue.t_start >= t_end:
            raise self.error(
                ("fatigue", "t_start"), f"{fatigue.t_start} s is not before solver.t_end = {t_end} s: nothing to assess"
            )
        times = self.spec.report.times or []
        late = [t for t in times if t > self.spec.solver.t_end]
        if late:
            raise self.error(
                ("report", "times"), f"times {shown(late)} s lie after solver.t_end = {self.spec.solver.t_end} s"
            )


def load_model_file(path: str | Path, overrides: typing.Sequence[str] = ()) -> LoadedModel:
    """Reads, overrides and validates a model file. ``overrides`` are ``key=value`` strings (``beam.FB.elements=12``;
    the item name may be left out when the file has one item of that kind: ``beam.elements=12``); the value is
    read as TOML (``12``, ``"207 GPa"``, ``[0, 0.4]``) or, failing that, as a string. ``ModelFileError`` on any
    problem."""
    name = str(path)
    text, data = read_toml(path, "a model file needs at least a [solver] table with t_end and the model's items")
    applied = [apply_override(data, o, name) for o in overrides]
    return _validated(name, data, applied, SourceLines(text))


def read_toml(path: str | Path, needs: str) -> tuple[str, dict[str, Any]]:
    """The text and the parsed document of a TOML file; ``ModelFileError`` naming the file (and the line) when it
    cannot be read or is not TOML. ``needs`` says what an empty file lacks."""
    name = str(path)
    try:
        raw = Path(path).read_bytes()
    except OSError as e:
        raise ModelFileError(f"cannot read the file: {e.strerror or e}", path=name) from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise ModelFileError("not a text file (not UTF-8); the file must be TOML text", path=name) from None
    if not text.strip():
        raise ModelFileError(f"the file is empty; {needs}", path=name)
    try:
        return text, tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        message = str(e)
        found = re.search(r"\(at line (\d+), column \d+\)", message)
        line = int(found.group(1)) if found else None
        reason = re.sub(r"\s*\(at line \d+, column \d+\)", "", message) or "invalid TOML"
        raise ModelFileError(f"not valid TOML: {reason}", path=name, line=line) from None
    except ValueError:  # an integer with more digits than Python reads
        limit = sys.get_int_max_str_digits()
        long = re.search(rf"\d{{{limit + 1},}}", text)
        line = text.count("\n", 0, long.start()) + 1 if long else None
        raise ModelFileError(f"not valid TOML: a number has more than {limit} digits", path=name, line=line) from None


def _validated(path: str, data: dict[str, Any], applied: list[str], lines: SourceLines) -> LoadedModel:
    try:
        spec = ModelFile.model_validate(data)
    except ValidationError as e:
        raise validation_error(e, path, lines, applied) from None
    return LoadedModel(path, data, spec, applied, lines)
