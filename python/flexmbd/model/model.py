"""The model-building API: add beams, rigid bodies, joints, loads, springs and sensors, then assemble, solve statics,
compute modes or simulate. All quantities are SI (m, kg, s, N, Pa, rad).

A beam is meshed into planar ANCF elements along a polyline; a straight beam has two points. At an interior corner
of a polyline the core splits the beam into segments joined rigidly (the corner keeps its angle), since the
element's slope is continuous. Markers address a beam point by its reference arc length s from the first point.
``Model`` keeps the declarations; ``assemble()`` compiles them once into the core's system, which every solution
and all post-processing call.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from flexmbd import _core
from flexmbd.errors import ModelError, OptionsError, QualityWarning, ResultsWriteError
from flexmbd.io.results_writer import ResultsWriter
from flexmbd.model.bodies import Bodies
from flexmbd.model.catenary import Catenaries
from flexmbd.model.connections import Connections
from flexmbd.model.declarations import numbered
from flexmbd.model.encoding import named, replayed, unnamed
from flexmbd.model.options import SolverOptions, StaticOptions
from flexmbd.model.sensors import Sensors
from flexmbd.post.notebook import model_html
from flexmbd.post.results import ModalResult, SimulationResult, StaticResult, raise_with_results
from flexmbd.progress import ProgressBars


class Model(Catenaries, Bodies, Connections, Sensors):
    """A flexible multibody model, planar (the x–y plane, ``dimension=2``) or spatial (``dimension=3``: points and
    vectors (x, y, z), where (x, y) stands for (x, y, 0)); ``gravity`` [m/s²], None for the core's standard gravity
    (0, −9.81) or (0, −9.81, 0).

    A spatial model's beams are ANCF cables (bending about both axes of a round section, no torsional stiffness)
    along straight lines or one smooth curve each (``fm.smooth``; stress-free there, or
    ``reference_shape="straight"``: a straight cable installed bent). The ground holds their points
    (``add_clamp``, ``add_pin_to_ground``, a weld or a pin to a ground point), drivers move their nodes'
    coordinates; gravity, point forces fixed in space and distributed loads act on them; position, velocity,
    acceleration and reaction sensors (reactions (Fx, Fy, Fz, Mx, My, Mz)) observe them, and strain and stress
    sensors by the curvature method (``method="curvature"``; a stress sensor gives the largest stress on the circle
    through its fibre). Any other item is refused with a ``ModelError`` naming it.

    Examples
    --------
    A steel strip (10 × 5 mm, 0.5 m) clamped at one end, sagging under its own weight: the root's bending stress
    is the beam theory's 3qL²/(bh²) with q = ρAg.

    >>> import flexmbd as fm
    >>> model = fm.Model()
    >>> steel = fm.Material(youngs_modulus=210e9, density=7850.0, name="steel")
    >>> b, h, length = 0.01, 0.005, 0.5
    >>> strip = model.add_beam("strip", [(0.0, 0.0), (length, 0.0)], 8, fm.rectangular_section(b, h), steel)
    >>> root = model.add_clamp("root", fm.BeamPoint("strip", 0.0))
    >>> peak = model.solve_static().max_stress()
    >>> f"{peak.abs_stress / 1e6:.3f} MPa at s = {peak.arc_length} m"
    '11.551 MPa at s = 0.0 m'
    >>> f"{3 * 7850.0 * b * h * 9.81 * length**2 / (b * h**2) / 1e6:.3f} MPa"
    '11.551 MPa'
    """

    def __init__(self, gravity: Sequence[float] | None = None, *, dimension: int = 2) -> None:
        super().__init__(gravity, dimension)

    def _repr_html_(self) -> str:
        return model_html(self)

    def to_dict(self) -> dict[str, Any]:
        """The model as plain data for files (SI units): the core's model description, a Python callable time
        function named but not kept; see ``from_dict``."""
        return {"format": "flexmbd-model", "version": 2, "units": "SI", "description": named(self.to_spec())}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Model:
        """Rebuilds a model written by ``to_dict`` (or, version 1, by replaying the declarations it lists)."""
        if data.get("format") != "flexmbd-model":
            raise ModelError(f"not a flexmbd model description (format = {data.get('format')!r})")
        if data.get("version") == 1:
            return replayed(cls(gravity=data["gravity"]), data["declarations"])
        description = dict(data["description"])
        model = cls(gravity=description.pop("gravity"), dimension=description.pop("dimension", 2))
        for collection, items in description.items():
            for item in items:
                model.add_described(collection, unnamed(item))
        return model

    def assemble(self) -> _core.System:
        """The model compiled by the core (validated, meshed, its matrices' structure built), once until the next
        declaration; raises ``ModelError`` naming the item and parameter. It holds the layout: ``ndof``, ``ncon``,
        ``joints`` (in the order of the reactions), ``sensor_columns`` (with their units), each beam's nodes."""
        if self._system is None:
            callables: list[Any] = []
            self._system = _core.System(numbered(self.to_spec(), callables), callables)
        return self._system

    def solve_static(self, options: StaticOptions | None = None) -> StaticResult:
        """Static equilibrium under gravity and the loads at ``options.time`` (loads stepped automatically)."""
        system = self.assemble()
        return StaticResult(self, system, system.solve_static((options or StaticOptions()).to_spec()))

    def modal(self, n_modes: int, about: StaticResult | None = None) -> ModalResult:
        """The ``n_modes`` lowest natural frequencies [Hz] and mode shapes of the constrained system linearized
        about a static equilibrium (``about``; with its preload) or, if None, about the unloaded initial state."""
        system = self.assemble()
        if about is None:
            q, lam = system.q0, np.zeros(system.ncon)
        else:
            q, lam = about.coordinates, about.multipliers
        return ModalResult(system.modal(np.asarray(q, dtype=float), np.asarray(lam, dtype=float), n_modes))

    def check_simulation(self, t_end: float, options: SolverOptions | None = None) -> None:
        """Checks, without running it, that ``simulate(t_end, options)`` can start: the model, the options' ranges
        and the memory its outputs need; raises ``ModelError`` or ``OptionsError`` otherwise."""
        self.assemble().check_run((options or SolverOptions()).to_spec(t_end))

    def simulate(
        self,
        t_end: float,
        options: SolverOptions | None = None,
        *,
        initial: StaticResult | SimulationResult | None = None,
        progress: Callable[[float], None] | bool | None = None,
        results_file: str | Path | None = None,
    ) -> SimulationResult:
        """Integrates from the initial state at t = 0 (released at rest unless velocities were given), from the
        static equilibrium ``initial`` at its time with the model's initial velocities (at rest unless velocities
        were given, e.g. a pantograph's head at its running speed; ``solve_static()``: a tensioned wire at its sag, a
        preloaded mechanism), or on from the last state of an earlier run ``initial`` of this model (its positions
        and velocities at its last output, which it must have kept: ``SolverOptions(record_state=True)``), to
        ``t_end`` [s] with generalized-α; the outputs start at the start's time. ``progress(t)`` is called about
        five times a second if given; ``progress=True`` shows a progress bar (``flexmbd.progress``; in a terminal,
        and in Jupyter with ipywidgets) once the run has taken a second. With ``results_file`` the outputs are
        written to that HDF5 file while the run goes on (see ``flexmbd.io.results_file``). The GIL is released
        during the run; Ctrl-C stops it and raises ``KeyboardInterrupt`` with ``.results``. A solver failure raises
        ``SolverError`` with ``.results`` up to the last converged output; the results file then holds the same
        outputs and says how the run ended."""
        start = _start(self, initial)
        spec = (options or SolverOptions()).to_spec(t_end)
        system = self.assemble()
        writer = ResultsWriter(results_file, self.to_dict(), system, spec) if results_file else None
        bars = ProgressBars()
        with bars.shown():
            update = bars("simulate", t_end) if progress is True else progress or None
            raw, error = system.simulate(spec, update, writer.append if writer else None, **start)
        result = SimulationResult(self, system, raw, initial)
        if writer:
            try:
                writer.append(raw, first=raw["delivered"])
                status = (
                    result.status
                    if error is None
                    else "interrupted"
                    if isinstance(error, KeyboardInterrupt)
                    else "failed"
                )
                writer.close(status, "; ".join(result.warnings) if error is None else str(error), result.stats)
            except ResultsWriteError as failure:
                raise_with_results(failure, result)
        if error is not None:
            raise_with_results(error, result)
        for finding in result.warnings:
            warnings.warn(f"simulate: {finding}", QualityWarning, stacklevel=2)
        return result


def _start(model: Model, initial: StaticResult | SimulationResult | None) -> dict[str, Any]:
    """The state a run of ``model`` starts from, as ``System.simulate`` takes it: the static equilibrium ``initial``
    at rest at its time, or the last state of the run ``initial`` (none: the model's initial state at t = 0)."""
    if initial is None:
        return {}
    if not isinstance(initial, StaticResult | SimulationResult) or initial.model is not model:
        raise OptionsError(
            f"initial = {type(initial).__name__}: a run starts from a static equilibrium or an earlier run of the same "
            "model (model.solve_static(), model.simulate())",
            option="initial",
        )
    if isinstance(initial, StaticResult):
        return {"start": np.asarray(initial.coordinates, dtype=float), "start_time": initial.time}
    if initial.q is None or initial.v is None or initial.state_t[-1] != initial.t[-1]:
        raise OptionsError(
            "initial: the earlier run did not keep its last state; run it with SolverOptions(record_state=True)",
            option="initial",
        )
    return {"start": initial.q[-1], "start_time": float(initial.t[-1]), "start_velocities": initial.v[-1]}
