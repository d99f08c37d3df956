"""The tables of a run's settings (solver, report, mesh study, fatigue) and of the whole model file. SI units; the
solver's defaults and ranges are the core's."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from annotated_types import Ge, Gt, Le, Lt
from pydantic import (
    Field,
    Strict,
    ValidationInfo,
    field_validator,
)

from flexmbd.io.model_file.fields import MAX_STEPS, Elements, Flag, ItemName, Name, Table
from flexmbd.io.model_file.sections import MaterialTable, SectionTable
from flexmbd.model.options import DEFAULTS, LinearSolver, NewtonSettings, SolverOptions, StaticOptions
from flexmbd.post.stress import Method as StressMethod
from flexmbd.units import (
    Acceleration,
    Length,
    NonNegativeTime,
    Number,
    PositiveTime,
    shown,
)

# --- run settings -------------------------------------------------------------------------------------------------
_DYNAMIC, _STATIC = DEFAULTS["dynamic"], DEFAULTS["static"]
_NEWTON = _DYNAMIC["newton"]


class NewtonTable(Table):
    """Newton settings; defaults and ranges are the core's (``flexmbd.model.options``)."""

    relative_tolerance: Number = _NEWTON["relative_tolerance"]
    absolute_tolerance: Number = _NEWTON["absolute_tolerance"]
    multiplier_tolerance: Number | None = _NEWTON["multiplier_tolerance"]
    constraint_tolerance: Length = _NEWTON["constraint_tolerance"]
    max_iterations: Annotated[int, Strict(), Ge(1), Le(1000)] = _NEWTON["max_iterations"]
    modified: Flag = _NEWTON["modified"]


class SolverTable(Table):
    """Generalized-α time integration from t = 0 to ``t_end`` [s]: fixed steps of ``dt`` [s], or with ``tolerance``
    (relative, of the error accumulated over the run) steps chosen by the error control, starting from ``dt``."""

    t_end: PositiveTime
    dt: PositiveTime = Field(_DYNAMIC["dt"], validate_default=True)
    tolerance: Annotated[float, Gt(0), Lt(1)] | None = _DYNAMIC["tolerance"]
    rho_inf: Number = _DYNAMIC["rho_inf"]
    output_interval: PositiveTime | None = _DYNAMIC["output_interval"]
    state_interval: PositiveTime | None = _DYNAMIC["state_interval"]
    min_step: PositiveTime | None = _DYNAMIC["min_step"]
    linear_solver: LinearSolver = _DYNAMIC["linear_solver"]
    newton: NewtonTable = NewtonTable()
    start: Literal["initial", "static"] = Field(
        "initial",
        description='where the run starts: "initial", the model as drawn (at rest unless velocities are given), or '
        '"static", its static equilibrium at t = 0 (solved as [static] says), at rest',
    )

    @field_validator("dt", "output_interval")
    @classmethod
    def _steps(cls, step: float | None, info: ValidationInfo) -> float | None:
        t_end = info.data.get("t_end")
        if step is None or t_end is None:
            return step
        if info.field_name == "dt" and step > t_end:
            raise ValueError(f"dt = {step} s must not be larger than t_end = {t_end} s")
        if t_end / step > MAX_STEPS:  # the steps also end at every output
            raise ValueError(
                f"{info.field_name} = {step} s divides t_end = {t_end} s into {t_end / step:.3g} steps; at most "
                f"{MAX_STEPS:.0e} are allowed"
            )
        return step

    @field_validator("min_step")
    @classmethod
    def _min_step(cls, min_step: float | None, info: ValidationInfo) -> float | None:
        dt = info.data.get("dt")
        if min_step is not None and dt is not None and min_step > dt:
            raise ValueError(f"min_step = {min_step} s must not be larger than dt = {dt} s")
        return min_step

    def options(self, record_state: bool) -> SolverOptions:
        newton = NewtonSettings(**self.newton.model_dump())
        return SolverOptions(
            dt=self.dt,
            tolerance=self.tolerance,
            rho_inf=self.rho_inf,
            output_interval=self.output_interval,
            record_state=record_state,
            state_interval=self.state_interval,
            min_step=self.min_step,
            linear_solver=self.linear_solver,
            newton=newton,
        )


class StaticTable(Table):
    """The static solve of ``[solver] start = "static"``: the loads and the forming of beams installed in another
    shape than their stress-free one applied in ``load_steps`` equal increments to start with, halved on failure
    down to ``min_load_increment``, each with at most ``max_iterations`` Newton iterations (a cable pressed onto
    guides needs more than the default: its contacts close one after another); defaults are the core's."""

    load_steps: Annotated[int, Strict(), Ge(1)] = _STATIC["load_steps"]
    min_load_increment: Annotated[float, Gt(0), Le(1)] = _STATIC["min_load_increment"]
    max_iterations: Annotated[int, Strict(), Ge(1), Le(1000)] = _STATIC["newton"]["max_iterations"]

    def options(self) -> StaticOptions:
        newton = NewtonSettings(**(_STATIC["newton"] | {"max_iterations": self.max_iterations}))
        return StaticOptions(load_steps=self.load_steps, min_load_increment=self.min_load_increment, newton=newton)


class MeshStudyTable(Table):
    """The model re-run with ``beam`` meshed into each of ``elements``; ``sensor`` (a sensor column) compared."""

    beam: ItemName
    elements: Annotated[list[Elements], Field(min_length=1)]
    sensor: ItemName


class ReportTable(Table):
    """What the report shows: stress distributions at ``times`` [s] (None: 6 evenly spaced), evaluated at
    ``points_per_element`` points, by ``stress_method`` ("equilibrium": section forces from equilibrium, or
    "curvature": paper Eq. 16–18; the figures show the other as well); ``frames`` of the animation; the first
    ``modes`` natural frequencies; every ``paraview_stride``-th output in the ParaView series (None: as many as
    keep the series within ``PARAVIEW_FILES`` files, see ``flexmbd.report``)."""

    enabled: Flag = True
    times: list[NonNegativeTime] | None = None
    points_per_element: Annotated[int, Strict(), Ge(2), Le(50)] = 5
    stress_method: StressMethod = "equilibrium"
    frames: Annotated[int, Strict(), Ge(2), Le(1000)] = 100
    modes: Annotated[int, Strict(), Ge(0), Le(50)] = 3
    paraview_stride: Annotated[int, Strict(), Ge(1), Le(1_000_000)] | None = None
    mesh_study: MeshStudyTable | None = None


class FatigueTable(Table):
    """Fatigue of ``beam`` per repeat of the simulated history: S–N curve and mean-stress correction in the short
    forms of ``flexmbd.post.fatigue.parse_sn_curve`` / ``parse_mean_stress``, checked here as the CLI checks them
    (a stress is a plain number in Pa or a number with its unit, "eurocode3:71 MPa"). Only the outputs from
    ``t_start`` to ``t_end`` [s] count (default: the whole run): a ``t_start`` after the start-up leaves its
    transient out, and one repeat is then the window."""

    beam: Name
    sn: Name
    mean_stress: Name = "none"
    t_start: NonNegativeTime | None = None
    t_end: PositiveTime | None = None
    cycle: PositiveTime | None = Field(
        None, description="one of the duty's own cycles [s] (a stroke, a revolution): the life is given in them too"
    )

    @field_validator("sn")
    @classmethod
    def _curve(cls, text: str) -> str:
        from flexmbd.post.fatigue import parse_sn_curve

        try:
            parse_sn_curve(text)
        except ValueError as e:
            raise ValueError(f"{shown(text)}: {e}") from None
        return text

    @field_validator("t_end")
    @classmethod
    def _after_start(cls, t_end: float | None, info: ValidationInfo) -> float | None:
        t_start = info.data.get("t_start")
        if t_end is not None and t_start is not None and t_end <= t_start:
            raise ValueError(f"{t_end:g} s must be greater than t_start = {t_start:g} s")
        return t_end

    @field_validator("mean_stress")
    @classmethod
    def _correction(cls, text: str) -> str:
        from flexmbd.post.fatigue import parse_mean_stress

        try:
            parse_mean_stress(text)
        except ValueError as e:
            raise ValueError(f"{shown(text)}: {e}") from None
        return text


ItemTable = dict[str, Any]
"""A table of one of the model's items, read in the core's terms when the model is built (``items``)."""


class ModelFile(Table):
    """A whole model file."""

    title: str = ""
    description: str = ""
    assumptions: list[str] = Field(default_factory=list)
    dimension: Literal[2, 3] = Field(
        default=2, description="Space dimensions: 2 (planar, the x–y plane) or 3 (spatial: points [x, y, z])"
    )
    gravity: list[Acceleration] | None = Field(
        default=None,
        min_length=2,
        max_length=3,
        description="Gravitational acceleration [m/s²], [x, y] or (spatial) [x, y, z]; left out: the core's standard"
        " gravity",
    )
    material: dict[ItemName, MaterialTable] = Field(default_factory=dict)
    section: dict[ItemName, SectionTable] = Field(default_factory=dict)
    catenary: dict[ItemName, ItemTable] = Field(default_factory=dict)
    pantograph: dict[ItemName, ItemTable] = Field(default_factory=dict)
    beam: dict[ItemName, ItemTable] = Field(default_factory=dict)
    rigid_body: dict[ItemName, ItemTable] = Field(default_factory=dict)
    joint: dict[ItemName, ItemTable] = Field(default_factory=dict)
    load: dict[ItemName, ItemTable] = Field(default_factory=dict)
    spring: dict[ItemName, ItemTable] = Field(default_factory=dict)
    contact: dict[ItemName, ItemTable] = Field(default_factory=dict)
    point_contact: dict[ItemName, ItemTable] = Field(default_factory=dict)
    sensor: dict[ItemName, ItemTable] = Field(default_factory=dict)
    solver: SolverTable
    static: StaticTable = StaticTable()
    report: ReportTable = ReportTable()
    fatigue: FatigueTable | None = None


def clipped_to_the_run(tables: ModelFile) -> tuple[ModelFile, list[str]]:
    """``tables`` with the settings that lie beyond the run's ``t_end`` clipped to it (report times after it left
    out, a fatigue window's end brought back to it, a fatigue window that starts after it widened to the whole
    run), and what was changed: a short trial run (``--set solver.t_end=0.2``) is not refused for them. A report
    that is off (``report.enabled = false``) has no settings to clip."""
    t_end, notes = tables.solver.t_end, []
    report, fatigue = tables.report, tables.fatigue
    late = [t for t in report.times or [] if t > t_end] if report.enabled else []
    if late:
        kept = [t for t in report.times or [] if t <= t_end] or None
        notes.append(
            f"report.times {shown(late)} s lie after solver.t_end = {t_end:g} s and are left out"
            + ("" if kept else "; the report shows 6 evenly spaced times")
        )
        report = report.model_copy(update={"times": kept})
    if fatigue is not None and fatigue.t_start is not None and fatigue.t_start >= t_end:
        notes.append(
            f"fatigue.t_start = {fatigue.t_start:g} s is not before solver.t_end = {t_end:g} s; the whole run is "
            "assessed"
        )
        fatigue = fatigue.model_copy(update={"t_start": None, "t_end": None})
    if fatigue is not None and fatigue.t_end is not None and fatigue.t_end > t_end:
        notes.append(
            f"fatigue.t_end = {fatigue.t_end:g} s lies after solver.t_end = {t_end:g} s and is brought back to it"
        )
        fatigue = fatigue.model_copy(update={"t_end": None})
    return tables.model_copy(update={"report": report, "fatigue": fatigue}), notes
