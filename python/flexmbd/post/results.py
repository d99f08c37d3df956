"""Results of static, modal and dynamic solutions as numpy arrays (SI units), read out of the compiled system's
layout (``Model.assemble()``): the coordinates of each beam node and rigid body, the reactions in the core's
order, the sensor columns."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn

import numpy as np

from flexmbd import _core
from flexmbd.errors import ModelError
from flexmbd.io.sensors_csv import write_sensors_csv
from flexmbd.post import notebook, tables
from flexmbd.post.stress import BeamPoints, StressAccess

if TYPE_CHECKING:
    import pandas as pd
    import xarray as xr

    from flexmbd.model.model import Model


def sensor_names(system: _core.System) -> list[str]:
    """The compiled system's sensors in their order (each of its ``sensor_columns`` names its sensor)."""
    return list(dict.fromkeys(sensor for _, sensor, *_ in system.sensor_columns))


def sensor_units(system: _core.System) -> dict[str, str]:
    """Every sensor column's SI unit."""
    return {column: unit for column, _, _, unit in system.sensor_columns}


#: statuses of a run that reached its end time (the second: its own quality checks found problems)
COMPLETED = ("completed", "completed_with_warnings")


class _StateAccess:
    """Coordinates of beams and bodies out of a coordinate array whose last axis is ndof."""

    def __init__(self, model: Model, system: _core.System) -> None:
        self._model = model
        self._system = system

    @property
    def model(self) -> Model:
        """The model that was solved."""
        return self._model

    @property
    def reaction_components(self) -> list[tuple[str, str]]:
        """The components of each joint's reaction with their SI units: (Fx, Fy, Mz) in a planar model, (Fx, Fy, Fz,
        Mx, My, Mz) in a spatial one."""
        return self._system.reaction_components

    @property
    def catenaries(self) -> list[dict[str, Any]]:
        """What each catenary's shape finding found (``Model.assemble().catenaries``): its droppers' lengths and
        forces, its supports' preloads, its evaluation section and the points it records there."""
        return self._system.catenaries

    def _states(self) -> np.ndarray:
        """The coordinates of every state (n_states, ndof); each result defines it."""
        raise NotImplementedError

    def _beam_nodes(self, q: np.ndarray, beam: str) -> np.ndarray:
        first = self._system.node_dofs(beam)
        return q[..., first[:, None] + np.arange(2 * self._system.dimension)]

    def centre_line(self, beam: str, points_per_element: int = 5) -> tuple[BeamPoints, np.ndarray]:
        """The points of ``stress_along``'s grid and their positions r(ξ) = S1 r_A + S2 r′_A + S3 r_B + S4 r′_B [m]
        for every state, (n_states, n_points, 2), from the nodal coordinates of each element."""
        points = BeamPoints(*self._system.grid(beam, points_per_element))
        return points, self._system.centre_line(beam, points.element, points.xi, self._states())

    def _body(self, q: np.ndarray, body: str) -> np.ndarray:
        first = self._system.rigid_bodies.get(body)
        if first is None:
            raise ModelError(f"no rigid body named {body!r}; rigid bodies are {sorted(self._system.rigid_bodies)}")
        return q[..., first : first + (7 if self._system.dimension == 3 else 3)]


@dataclass(frozen=True)
class Energies:
    """Energies [J] at the output times; work and dissipation accumulated from t = 0; ``balance`` = T + U + V_g +
    V_s − W_ext + D, constant for an exact solution."""

    kinetic: np.ndarray
    strain: np.ndarray
    gravity: np.ndarray
    spring: np.ndarray
    external_work: np.ndarray
    dissipated: np.ndarray
    balance: np.ndarray


@dataclass(frozen=True)
class StepHistory:
    """What the integrator did up to each output time: ``step_size`` [s] of the last step before it (the first step
    at t = 0), and the ``accepted`` and ``rejected`` steps so far (rejected by Newton or by the error test). NaN where
    a results file predates the step history."""

    step_size: np.ndarray
    accepted: np.ndarray
    rejected: np.ndarray


class StaticResult(_StateAccess, StressAccess):
    """A static equilibrium: ``coordinates`` q, ``multipliers`` λ, ``reactions`` (joint name → (Fx, Fy [N],
    Mz [N·m]) on the joint's first marker's body, moment about that marker's point), ``contacts`` (contact name →
    (gap [m], negative where the beam sinks into the obstacle, normal and friction force [N], arc length [m] of the
    contact point), as a contact sensor records them), ``sensors`` (column name → the model's sensors' values at
    the equilibrium, SI units), ``warnings`` (a contact whose beam sinks deeper than a tenth of its section's half
    depth) and solver counts."""

    def __init__(self, model: Model, system: _core.System, raw: dict[str, Any]) -> None:
        super().__init__(model, system)
        self.coordinates: np.ndarray = raw["coordinates"]
        self.multipliers: np.ndarray = raw["multipliers"]
        self.reactions: dict[str, np.ndarray] = dict(zip(system.joints, raw["reactions"], strict=True))
        self.load_increments: int = raw["load_increments"]
        #: the time the loads and drivers were evaluated at [s]
        self.time: float = raw.get("time", 0.0)
        self.newton_iterations: int = raw["newton_iterations"]
        self.contacts: dict[str, np.ndarray] = dict(zip(system.contacts, raw["contacts"], strict=True))
        self.sensors: dict[str, float] = {
            column: float(value) for (column, *_), value in zip(system.sensor_columns, raw["sensors"], strict=True)
        }
        self.warnings: list[str] = list(raw["warnings"])

    def _states(self) -> np.ndarray:
        return self.coordinates[None, :]

    def _times(self) -> np.ndarray:
        return np.full(1, self.time)

    def _motion(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        zeros = np.zeros_like(self.coordinates)[None, :]
        return self.coordinates[None, :], zeros, zeros, self.multipliers[None, :]

    def beam_nodes(self, beam: str) -> np.ndarray:
        """Nodal coordinates (n_nodes, 4): x, y [m], ∂x/∂s, ∂y/∂s [–] along the whole beam (at a polyline corner,
        the node of the segment before it); of a spatial beam (n_nodes, 6): x, y, z [m], ∂x/∂s, ∂y/∂s, ∂z/∂s [–]."""
        return self._beam_nodes(self.coordinates, beam)

    def body(self, name: str) -> np.ndarray:
        """(x, y, θ) of a rigid body [m, m, rad]; in a spatial model (x, y, z, p₀, p₁, p₂, p₃), its centre of mass
        [m] and the Euler parameters of its orientation [1]."""
        return self._body(self.coordinates, name)


class ModalResult:
    """Natural ``frequencies`` [Hz] (ascending), ``angular_frequencies`` [rad/s], mass-normalized ``mode_shapes``
    (n_modes, ndof) and ``damping_ratios`` ζ = φᵀCφ/(2ω) of the beams' damping and the dampers (exact for
    proportional damping, e.g. one β for every beam: ζ = βω/2). A negative frequency marks an unstable direction
    (its ζ is NaN)."""

    def __init__(self, raw: dict[str, Any]) -> None:
        self.frequencies: np.ndarray = raw["frequencies"]
        self.angular_frequencies: np.ndarray = raw["angular_frequencies"]
        self.mode_shapes: np.ndarray = raw["mode_shapes"]
        self.damping_ratios: np.ndarray = raw["damping_ratios"]


class SimulationResult(_StateAccess, StressAccess):
    """Time series at the output times ``t`` [s].

    ``q``, ``v``, ``a`` (n_states, ndof) and ``lam`` (n_states, ncon) if the full state was recorded (else None), at
    the times ``state_t`` [s] (every output, ``t`` itself, unless the states were kept ``state_interval`` [s] apart:
    ``SolverOptions.state_interval``, or chosen to keep them within 256 MiB; None: every output); every stress and
    section-force table and ``stress_along`` is at ``state_t``;
    ``sensors`` maps column names to arrays, recorded at the times ``sensor_times[column]`` [s] (all outputs, ``t``
    itself, unless the sensor has an ``output_interval`` of its own); ``reactions`` maps joint names to (n_out, 3)
    arrays (Fx, Fy [N], Mz [N·m] on the joint's first marker's body; spatial: (n_out, 6), Fx, Fy, Fz [N], Mx, My,
    Mz [N·m]); ``energies``; ``constraint_violation`` max |Φ|;
    ``steps`` (``StepHistory``: step size and accepted and rejected steps at each output); ``stats`` (steps,
    ``rejected_steps`` in all, of which ``newton_rejections`` by Newton and ``error_rejections`` by the error test,
    Newton iterations, iteration-matrix evaluations, smallest and largest step [s], ``rejections``: (t [s], h [s],
    "newton" | "error") of the first 1000 rejected steps, largest relative energy drift ``energy_error``, largest
    constraint residual, ``warnings``); ``warnings`` and ``status``; ``initial``, the static equilibrium or the earlier
    run it started from (``Model.simulate(initial=…)``; None for a run from the model as drawn or read back).
    """

    def __init__(
        self,
        model: Model,
        system: _core.System,
        raw: dict[str, Any],
        initial: StaticResult | SimulationResult | None = None,
    ) -> None:
        super().__init__(model, system)
        self.initial = initial
        self.t: np.ndarray = raw["t"]
        kept = np.asarray(raw.get("state_recorded", np.full(len(self.t), len(raw["q"]) > 0)), dtype=bool)
        recorded = len(self.t) > 0 and len(raw["q"]) == int(kept.sum()) > 0
        self.state_interval: float | None = raw.get("state_interval")
        self.state_t: np.ndarray = self.t if kept.all() else self.t[kept]
        self.q = raw["q"] if recorded else None
        self.v = raw["v"] if recorded else None
        self.a = raw["a"] if recorded else None
        self.lam = raw["lambda"] if recorded else None
        names = sensor_names(system)
        n = len(self.t)
        taken = np.reshape(raw.get("sensor_recorded", np.ones((n, len(names)), dtype=bool)), (n, len(names)))
        #: every sensor column's SI unit
        self.sensor_units = sensor_units(system)
        self.sensors: dict[str, np.ndarray] = {}
        self.sensor_times: dict[str, np.ndarray] = {}
        for k, (column, sensor, *_) in enumerate(system.sensor_columns):
            rows = taken[:, names.index(sensor)].astype(bool)
            every = bool(rows.all())
            self.sensors[column] = raw["sensors"][:, k] if every else raw["sensors"][rows, k]
            self.sensor_times[column] = self.t if every else self.t[rows]
        self.reactions: dict[str, np.ndarray] = {j: raw["reactions"][:, k, :] for k, j in enumerate(system.joints)}
        self.energies = Energies(
            raw["kinetic"],
            raw["strain"],
            raw["gravity"],
            raw["spring"],
            raw["external_work"],
            raw["dissipated"],
            raw["balance"],
        )
        self.constraint_violation: np.ndarray = raw["constraint_violation"]
        unknown = np.full(len(self.t), np.nan)
        self.steps = StepHistory(
            *(np.asarray(raw.get(k, unknown), dtype=float) for k in ("step_size", "accepted_steps", "rejected_steps"))
        )
        self.stats: dict[str, Any] = raw["stats"]
        #: what the run said about its own quality (energy balance, a collapsed step, constraint drift)
        self.warnings: list[str] = list(self.stats.get("warnings", []))
        #: "completed", "completed_with_warnings", or how a run read back from a results file ended ("failed",
        #: "interrupted", "running")
        self.status = "completed_with_warnings" if self.warnings else "completed"

    def _states(self) -> np.ndarray:
        if self.q is None:
            raise ValueError("the full state was not recorded; run with SolverOptions(record_state=True)")
        return np.asarray(self.q)

    def _times(self) -> np.ndarray:
        return self.state_t

    def _motion(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        if self.q is None or self.v is None or self.a is None or self.lam is None:
            raise ValueError("the full state was not recorded; run with SolverOptions(record_state=True)")
        return np.asarray(self.q), self.v, self.a, self.lam

    def beam_nodes(self, beam: str) -> np.ndarray:
        """Nodal coordinates at the times ``state_t`` (n_states, n_nodes, 4): x, y [m], ∂x/∂s, ∂y/∂s; of a spatial
        beam (n_states, n_nodes, 6): x, y, z [m], ∂x/∂s, ∂y/∂s, ∂z/∂s."""
        return self._beam_nodes(self._states(), beam)

    def to_csv(self, path: str | Path) -> None:
        """Writes the sensors as CSV: column ``t`` [s] and one column per sensor column (SI units)."""
        write_sensors_csv(self, path)

    def body(self, name: str) -> np.ndarray:
        """(x, y, θ) of a rigid body at the times ``state_t`` (n_states, 3); in a spatial model its centre of mass
        and Euler parameters (x, y, z, p₀, p₁, p₂, p₃) (n_states, 7)."""
        return self._body(self._states(), name)

    def sensor_on_outputs(self, column: str) -> np.ndarray:
        """A sensor column at every output time ``t``: NaN where a sensor with its own ``output_interval`` was not
        recorded."""
        if self.sensor_times[column] is self.t:
            return self.sensors[column]
        out = np.full(len(self.t), np.nan)
        out[np.searchsorted(self.t, self.sensor_times[column])] = self.sensors[column]
        return out

    def to_pandas(self) -> pd.DataFrame:
        """The sensors, energies [J], reactions, constraint violation and step history as a DataFrame indexed by the
        output time ``t`` [s], the SI unit of each column in ``attrs["units"]`` (``flexmbd.post.tables``)."""
        return tables.result_frame(self)

    def to_xarray(self) -> xr.Dataset:
        """The same time series as ``to_pandas`` as an xarray Dataset over the coordinate ``t`` [s], each variable's
        SI unit in its ``attrs["units"]``."""
        return tables.result_dataset(self)

    def _repr_html_(self) -> str:
        return notebook.result_html(self)


def raise_with_results(error: BaseException, result: SimulationResult) -> NoReturn:
    """Raises ``error`` with the partial results attached as ``error.results``."""
    error.results = result  # type: ignore[attr-defined]
    raise error
