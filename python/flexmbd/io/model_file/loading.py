"""Reading a model file: TOML, overrides, validation and the build of the model through the API, with every error
located in the file (``ModelFileError``)."""

from __future__ import annotations

import copy
import re
import sys
import tomllib
import typing
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pydantic import (
    ValidationError,
)

from flexmbd.errors import ModelError, ModelFileError, OptionsError, SettingsWarning
from flexmbd.io.model_file.fields import COLLECTIONS, listed, override_field
from flexmbd.io.model_file.items import ITEMS, declare
from flexmbd.io.model_file.locations import SourceLines, validation_error
from flexmbd.io.model_file.overrides import apply_override
from flexmbd.io.model_file.schema import table_fields, table_types
from flexmbd.io.model_file.sections import section
from flexmbd.io.model_file.settings import ModelFile, clipped_to_the_run
from flexmbd.model.description import FieldPath, FileValueError
from flexmbd.model.model import Model
from flexmbd.units import (
    clipped,
    shown,
)

if TYPE_CHECKING:
    from flexmbd.post.results import SimulationResult


# --- reading ------------------------------------------------------------------------------------------------------
class LoadedModel:
    """A read model file: ``data`` (the TOML document after overrides, as written), ``tables`` (its tables: the run's
    settings validated, in SI; the items' tables as written, read when the model is built), ``path`` and the
    overrides applied; ``build()`` makes the ``Model``, the core checking every item."""

    def __init__(
        self, path: str, data: dict[str, Any], tables: ModelFile, overrides: list[str], lines: SourceLines
    ) -> None:
        self.path, self.data, self.tables, self.overrides, self._lines = path, data, tables, overrides, lines

    def variant(self, override: str) -> LoadedModel:
        """This model with one more ``key=value`` override (e.g. another mesh)."""
        data = copy.deepcopy(self.data)
        applied = apply_override(data, override, self.path)
        return _validated(self.path, data, [*self.overrides, applied], self._lines, said=True)

    def mesh_variant(self, elements: int) -> LoadedModel:
        """This model with the mesh study's beam meshed into ``elements`` elements."""
        study = self.tables.report.mesh_study
        assert study is not None, "the file defines no mesh study"
        return self.variant(f"beam.{study.beam}.elements={elements}")

    def prepare(self) -> Model:
        """Everything ``flexmbd run`` does before it simulates, so that ``flexmbd check`` refuses what the run would:
        the model, the solver options and the model of every mesh-study run; ``ModelFileError`` at the first
        problem."""
        model = self.build()
        try:
            model.check_simulation(self.tables.solver.t_end, self.tables.solver.options(record_state=True))
        except OptionsError as e:  # the core names the option
            raise self.error(("solver", *(e.option or "").split(".")), str(e)) from None
        study = self.tables.report.mesh_study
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
        [s] with its solver settings, from the model as drawn or (``[solver] start = "static"``) from its static
        equilibrium at t = 0 (solved as ``[static]`` says), the full state kept if ``record_state``; ``progress``
        and ``results_file`` as in ``Model.simulate``. The one way a model file is run: by ``flexmbd run``, the
        studies, the tests and the documentation."""
        model = self.build() if model is None else model
        solver = self.tables.solver
        initial = model.solve_static(self.tables.static.options()) if solver.start == "static" else None
        options = solver.options(record_state)
        return model.simulate(solver.t_end, options, initial=initial, progress=progress, results_file=results_file)

    def build(self) -> Model:
        """The ``Model`` this file describes; the core's checks of each item raise ``ModelFileError`` at the field
        concerned."""
        tables = self.tables
        model = Model(gravity=tables.gravity, dimension=tables.dimension)
        sections = {}
        for name, table in tables.section.items():
            try:
                sections[name] = section(table)
            except ModelError as e:
                raise self.error(("section", name), str(e)) from None
            except OverflowError:
                raise self.error(
                    ("section", name), "the section is too large: its second moment of area overflows (> 1.8e308 m⁴)"
                ) from None
        materials = {name: table.material(name) for name, table in tables.material.items()}
        for kind in ITEMS:
            for name, table in getattr(tables, kind).items():
                try:
                    declare(model, kind, name, table, sections, materials)
                except FileValueError as e:
                    field, message = _in_file_terms(str(e), kind, table, e.path)
                    raise self.error((kind, name, *field), message) from None
                except ArithmeticError as e:  # e.g. a length times the element count beyond the float range
                    raise self.error(
                        (kind, name), f"its values overflow the floating-point range (±1.8e308): {e}"
                    ) from None
        try:
            system = model.assemble()
        except ModelError as e:  # the core names the item at fault
            kinds = [k for k in COLLECTIONS if e.item is not None and e.item in getattr(tables, k)]
            if kinds:
                raise self.error((kinds[0], str(e.item)), str(e)) from None
            raise ModelFileError(str(e), path=self.path) from None
        columns = [column for column, *_ in system.sensor_columns]
        self._check_run_settings(model, columns)
        return model

    def _check_run_settings(self, model: Model, columns: list[str]) -> None:
        study = self.tables.report.mesh_study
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
        fatigue = self.tables.fatigue
        if fatigue is not None and fatigue.beam not in model.beams:
            raise self.error(
                ("fatigue", "beam"), f"no beam named {shown(fatigue.beam)}; defined: {listed(model.beams)}"
            )


def _in_file_terms(reason: str, kind: str, table: dict[str, Any], path: FieldPath) -> tuple[FieldPath, str]:
    """The field and message of the core's error about an unknown field or type of a table, in the file's terms:
    the fields or types the file's table allows (the core's list holds the item's name and older words)."""
    field = re.fullmatch(r"unknown field `(.*?)`, expected (?:one of )?(.*)", reason, re.DOTALL)
    variant = re.fullmatch(r"unknown variant `(.*?)`, expected .*", reason, re.DOTALL)
    if field and (not path or path == (field.group(1),)) and field.group(1) in table:
        allowed = ", ".join(table_fields(kind, table.get("type")))
        return (field.group(1),), f"unknown field {shown(field.group(1))}; the fields allowed here are {allowed}"
    if field:
        allowed = ", ".join(f for f in re.findall(r"`([^`]*)`", field.group(2)) if f != "name")
        return path, f"unknown field {shown(field.group(1))}; the fields allowed here are {allowed}"
    if variant and path in ((), ("type",)) and table.get("type") == variant.group(1):
        allowed = ", ".join(repr(t) for t in table_types(kind))
        return ("type",), f"type = {shown(variant.group(1))} is not allowed; use one of {allowed}"
    return path, reason


def load_model_file(path: str | Path, overrides: typing.Sequence[str] = (), *, report: bool = True) -> LoadedModel:
    """Reads a model file, applies the overrides and validates its settings and the form of its tables (each item is
    checked by the core when the model is built: ``LoadedModel.build`` or ``prepare``). ``overrides`` are
    ``key=value`` strings (``beam.FB.elements=12``; the item name may be left out when the file has one item of
    that kind: ``beam.elements=12``); the value is read as TOML (``12``, ``"207 GPa"``, ``[0, 0.4]``) or, failing
    that, as a string. With ``report=False`` (``flexmbd run --no-report``) the report is off whatever the file
    says, so its settings are not clipped to the run. ``ModelFileError`` on any problem."""
    name = str(path)
    text, data = read_toml(path, "a model file needs at least a [solver] table with t_end and the model's items")
    applied = [apply_override(data, o, name) for o in overrides]
    return _validated(name, data, applied, SourceLines(text), report=report)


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


def _validated(
    path: str, data: dict[str, Any], applied: list[str], lines: SourceLines, said: bool = False, report: bool = True
) -> LoadedModel:
    """The model file's tables validated (the report off unless ``report``) and clipped to the run, with a
    ``SettingsWarning`` for each clipped setting unless it was ``said`` already (a variant of a loaded file)."""
    try:
        tables = ModelFile.model_validate(data)
        if not report:
            tables = tables.model_copy(update={"report": tables.report.model_copy(update={"enabled": False})})
        tables, notes = clipped_to_the_run(tables)
    except ValidationError as e:
        raise validation_error(e, path, lines, applied) from None
    for note in [] if said else notes:
        warnings.warn(f"{path}: {note}", SettingsWarning, stacklevel=3)
    return LoadedModel(path, data, tables, applied, lines)
