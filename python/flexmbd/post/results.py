"""Results of static, modal and dynamic solutions as numpy arrays (SI units)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn

import numpy as np

from flexmbd.post.stress import BeamPoints, StressAccess, grid

if TYPE_CHECKING:
    from flexmbd.model.model import Model


#: statuses of a run that reached its end time (the second: its own quality checks found problems)
COMPLETED = ("completed", "completed_with_warnings")


def joint_rows(layout: dict[str, Any]) -> dict[str, int]:
    """Index of each joint among the constraints (order of the reaction triples)."""
    return {name: k for k, name in enumerate(sorted(layout["joints"], key=lambda n: layout["joints"][n][0]))}


def shape_functions(xi: np.ndarray, element_length: float) -> np.ndarray:
    """The ANCF element's cubic Hermite functions (4, n) at ξ ∈ [0, 1] for an element of length l [m]:
    S1 = 1 − 3ξ² + 2ξ³, S2 = l(ξ − 2ξ² + ξ³), S3 = 3ξ² − 2ξ³, S4 = l(−ξ² + ξ³)."""
    xi = np.asarray(xi, dtype=float)
    return np.array(
        [
            1 - 3 * xi**2 + 2 * xi**3,
            element_length * (xi - 2 * xi**2 + xi**3),
            3 * xi**2 - 2 * xi**3,
            element_length * (-(xi**2) + xi**3),
        ]
    )


class _StateAccess:
    """Coordinates of beams and bodies out of a coordinate array whose last axis is ndof."""

    def __init__(self, model: Model, layout: dict[str, Any]) -> None:
        self._model = model
        self._layout = layout

    @property
    def model(self) -> Model:
        """The model that was solved."""
        return self._model

    def _segment_nodes(self, q: np.ndarray, segment: str) -> np.ndarray:
        first, n_el = self._layout["beams"][segment]
        return q[..., first : first + 4 * (n_el + 1)].reshape(*q.shape[:-1], n_el + 1, 4)

    def _beam_nodes(self, q: np.ndarray, beam: str) -> np.ndarray:
        parts = []
        for k, seg in enumerate(self._model.beams[beam].segments):
            block = self._segment_nodes(q, seg.name)
            parts.append(block if k == 0 else block[..., 1:, :])
        return np.concatenate(parts, axis=-2)

    def centre_line(self, beam: str, points_per_element: int = 5) -> tuple[BeamPoints, np.ndarray]:
        """The points of ``stress_along``'s grid and their positions r(ξ) = S1 r_A + S2 r′_A + S3 r_B + S4 r′_B [m]
        for every state, (n_states, n_points, 2), from the nodal coordinates of each element."""
        b = self._model.beams[beam]
        points = grid(b, points_per_element)
        q = self._states()
        out = np.empty((q.shape[0], len(points.element), 2))
        first = 0
        for seg in b.segments:
            nodes = self._segment_nodes(q, seg.name)
            mask = (points.element >= first) & (points.element < first + seg.elements)
            k = points.element[mask] - first
            s = shape_functions(points.xi[mask], seg.length / seg.elements)[:, :, None]
            start, end = nodes[:, k, :], nodes[:, k + 1, :]
            out[:, mask] = s[0] * start[..., 0:2] + s[1] * start[..., 2:4] + s[2] * end[..., 0:2] + s[3] * end[..., 2:4]
            first += seg.elements
        return points, out

    def _body(self, q: np.ndarray, body: str) -> np.ndarray:
        first = self._layout["rigid_bodies"][body]
        return q[..., first : first + 3]


@dataclass(frozen=True)
class Energies:
    """Energies [J] at the output times; work and dissipation accumulated from t = 0."""

    kinetic: np.ndarray
    strain: np.ndarray
    gravity: np.ndarray
    spring: np.ndarray
    external_work: np.ndarray
    dissipated: np.ndarray

    @property
    def balance(self) -> np.ndarray:
        """T + U + V_g + V_s − W_ext + D: constant for an exact solution."""
        return self.kinetic + self.strain + self.gravity + self.spring - self.external_work + self.dissipated


class StaticResult(_StateAccess, StressAccess):
    """A static equilibrium: ``coordinates`` q, ``multipliers`` λ, ``reactions`` (joint name → (Fx, Fy [N],
    Mz [N·m]) on the joint's first marker's body, moment about that marker's point) and solver counts."""

    def __init__(self, model: Model, layout: dict[str, Any], raw: dict[str, Any]) -> None:
        super().__init__(model, layout)
        self.coordinates: np.ndarray = raw["coordinates"]
        self.multipliers: np.ndarray = raw["multipliers"]
        rows = joint_rows(layout)
        reactions = raw["reactions"].reshape(len(rows), 3)
        self.reactions: dict[str, np.ndarray] = {name: reactions[k] for name, k in rows.items()}
        self.load_increments: int = raw["load_increments"]
        self.newton_iterations: int = raw["newton_iterations"]

    def _states(self) -> np.ndarray:
        return self.coordinates[None, :]

    def _times(self) -> np.ndarray:
        return np.zeros(1)

    def beam_nodes(self, beam: str) -> np.ndarray:
        """Nodal coordinates (n_nodes, 4): x, y [m], ∂x/∂s, ∂y/∂s [–] along the whole beam (at a polyline corner,
        the node of the segment before it)."""
        return self._beam_nodes(self.coordinates, beam)

    def body(self, name: str) -> np.ndarray:
        """(x, y, θ) of a rigid body [m, m, rad]."""
        return self._body(self.coordinates, name)


class ModalResult:
    """Natural ``frequencies`` [Hz] (ascending), ``angular_frequencies`` [rad/s] and mass-normalized
    ``mode_shapes`` (n_modes, ndof). A negative frequency marks an unstable direction."""

    def __init__(self, raw: dict[str, Any], ndof: int) -> None:
        self.frequencies: np.ndarray = raw["frequencies"]
        self.angular_frequencies: np.ndarray = raw["angular_frequencies"]
        self.mode_shapes: np.ndarray = raw["mode_shapes"].reshape(len(self.frequencies), ndof)


class SimulationResult(_StateAccess, StressAccess):
    """Time series at the output times ``t`` [s].

    ``q``, ``v``, ``a`` (n_out, ndof) and ``lam`` (n_out, ncon) if the full state was recorded (else None);
    ``sensors`` maps column names to arrays; ``reactions`` maps joint names to (n_out, 3) arrays (Fx, Fy [N],
    Mz [N·m] on the joint's first marker's body); ``energies``; ``constraint_violation`` max |Φ|;
    ``stats`` (steps, rejected steps, Newton iterations, iteration-matrix evaluations, smallest step [s], largest
    relative energy drift ``energy_error``, largest constraint residual, ``warnings``); ``warnings`` and ``status``.
    """

    def __init__(self, model: Model, layout: dict[str, Any], raw: dict[str, Any]) -> None:
        super().__init__(model, layout)
        self.t: np.ndarray = raw["t"]
        n, ndof, ncon = len(self.t), raw["ndof"], raw["ncon"]
        recorded = raw["q"].size == n * ndof and n > 0
        self.q = raw["q"].reshape(n, ndof) if recorded else None
        self.v = raw["v"].reshape(n, ndof) if recorded else None
        self.a = raw["a"].reshape(n, ndof) if recorded else None
        self.lam = raw["lambda"].reshape(n, ncon) if recorded else None
        columns = raw["sensor_columns"]
        values = raw["sensors"].reshape(n, len(columns))
        self.sensors: dict[str, np.ndarray] = {c: values[:, k] for k, c in enumerate(columns)}
        rows = joint_rows(layout)
        reactions = raw["reactions"].reshape(n, len(rows), 3)
        self.reactions: dict[str, np.ndarray] = {name: reactions[:, k, :] for name, k in rows.items()}
        self.energies = Energies(
            raw["kinetic"], raw["strain"], raw["gravity"], raw["spring"], raw["external_work"], raw["dissipated"]
        )
        self.constraint_violation: np.ndarray = raw["constraint_violation"]
        self.stats: dict[str, Any] = raw["stats"]
        #: what the run said about its own quality (energy balance, a collapsed step, constraint drift)
        self.warnings: list[str] = list(self.stats.get("warnings", []))
        #: "completed", "completed_with_warnings", or how a run read back from a results file ended ("failed",
        #: "interrupted", "running")
        self.status = "completed_with_warnings" if self.warnings else "completed"

    def _states(self) -> np.ndarray:
        if self.q is None:
            raise ValueError("the full state was not recorded; run with SolverOptions(record_state=True)")
        return self.q

    def _times(self) -> np.ndarray:
        return self.t

    def beam_nodes(self, beam: str) -> np.ndarray:
        """Nodal coordinates over time (n_out, n_nodes, 4): x, y [m], ∂x/∂s, ∂y/∂s."""
        return self._beam_nodes(self._states(), beam)

    def to_csv(self, path: str | Path) -> None:
        """Writes the sensors as CSV: column ``t`` [s] and one column per sensor column (SI units)."""
        from flexmbd.io.results_file import write_sensors_csv

        write_sensors_csv(self, path)

    def body(self, name: str) -> np.ndarray:
        """(x, y, θ) of a rigid body over time (n_out, 3)."""
        return self._body(self._states(), name)


def raise_with_results(error: BaseException, result: SimulationResult) -> NoReturn:
    """Raises ``error`` with the partial results attached as ``error.results``."""
    error.results = result  # type: ignore[attr-defined]
    raise error
