"""Solver options as frozen keyword-only dataclasses (SI units). Their defaults and their ranges are the core's
(``_core.option_defaults``, ``_core.check_options``): a value out of range raises ``OptionsError`` naming it."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any, Literal

from flexmbd import _core
from flexmbd.errors import OptionsError

DEFAULTS: dict[str, Any] = _core.option_defaults()
_DYNAMIC, _STATIC = DEFAULTS["dynamic"], DEFAULTS["static"]
_NEWTON = _DYNAMIC["newton"]

LinearSolver = Literal["auto", "banded", "dense", "sparse"]
"""Factorization of the Newton systems: "dense" LU, "sparse" LU, "banded" (in dynamics, a band LU over the beams'
chains of nodes and the joints beside them, the rest — bodies coupled with many elements, sliding coordinates —
eliminated through a small dense Schur complement; the sparse LU where the model has no narrow band, in statics, and
for the rest of a run once a matrix fails its accuracy probe), or "auto" (dense up to ``DENSE_LIMIT`` unknowns when
every Newton iteration factorizes — full Newton, statics —; otherwise banded in dynamics and sparse in statics)."""
DENSE_LIMIT: int = _core.DENSE_LIMIT


def _checked(kind: str, settings: dict[str, Any]) -> None:
    """The core's range check of the options; a value of the wrong type is named too."""
    try:
        _core.check_options(kind, settings)
    except OptionsError:
        raise
    except (TypeError, ValueError, OverflowError) as e:
        raise OptionsError(f"solver options: {e}") from None


@dataclass(frozen=True, kw_only=True)
class NewtonSettings:
    """Newton iteration: converged when every coordinate's estimated error is below
    ``absolute_tolerance + relative_tolerance·|q_i|``, that of the multipliers (reactions) below
    ``multiplier_tolerance·max|λ|`` relative to the largest multiplier so far
    (None: max(100 × relative_tolerance, 1e-9)), and every constraint residual below
    ``constraint_tolerance`` (m).
    ``modified`` keeps the factorized iteration matrix while convergence is fast."""

    relative_tolerance: float = _NEWTON["relative_tolerance"]
    absolute_tolerance: float = _NEWTON["absolute_tolerance"]
    multiplier_tolerance: float | None = _NEWTON["multiplier_tolerance"]
    constraint_tolerance: float = _NEWTON["constraint_tolerance"]
    max_iterations: int = _NEWTON["max_iterations"]
    modified: bool = _NEWTON["modified"]

    def __post_init__(self) -> None:
        _checked("newton", self.to_spec())

    def to_spec(self) -> dict[str, Any]:
        """The settings as the core reads them."""
        return asdict(self)


@dataclass(frozen=True, kw_only=True)
class SolverOptions:
    """Generalized-α time integration.

    dt: the fixed step size [s], or with a ``tolerance`` the first step; tolerance: relative tolerance of the error
    accumulated over the run, with the model's size (its largest initial coordinate, m) as the absolute floor — the
    solver then chooses the steps from a local error estimate and meets every output time exactly (None: fixed
    steps of ``dt``); rho_inf: spectral radius at infinite frequency in [0, 1] (1: no numerical damping);
    output_interval: time between outputs [s] (None: every step; the last step is always output);
    record_state: keep q, q̇, q̈, λ at the outputs (8·(3·ndof + ncon) bytes per state; sensors, reactions and
    energies are always kept); state_interval: time between the states kept [s] — at the first output and at the
    first output at or after each multiple of it (None: at every output while the run's states take at most 256 MiB,
    else at the interval that keeps them within it; ``result.state_interval`` says which); min_step: smallest step
    the step control may use [s] (None: dt/1024); linear_solver: factorization of the Newton systems (see
    ``LinearSolver``).
    """

    dt: float = _DYNAMIC["dt"]
    tolerance: float | None = _DYNAMIC["tolerance"]
    rho_inf: float = _DYNAMIC["rho_inf"]
    output_interval: float | None = _DYNAMIC["output_interval"]
    record_state: bool = _DYNAMIC["record_state"]
    state_interval: float | None = _DYNAMIC["state_interval"]
    min_step: float | None = _DYNAMIC["min_step"]
    linear_solver: LinearSolver = _DYNAMIC["linear_solver"]
    newton: NewtonSettings = field(default_factory=NewtonSettings)

    def __post_init__(self) -> None:
        if not isinstance(self.newton, NewtonSettings):
            raise OptionsError(f"option 'newton' = {self.newton!r} must be a NewtonSettings")
        _checked("dynamic", self._settings())

    def _settings(self) -> dict[str, Any]:
        return {**{k: v for k, v in asdict(self).items() if k != "newton"}, "newton": self.newton.to_spec()}

    def to_spec(self, t_end: float) -> dict[str, Any]:
        """The options of a run to ``t_end`` [s] as the core reads them."""
        return {"t_end": t_end, **self._settings()}


@dataclass(frozen=True, kw_only=True)
class StaticOptions:
    """Static equilibrium: loads applied in ``load_steps`` equal increments to start with (halved on failure down to
    ``min_load_increment``), evaluated at ``time`` [s]; ``linear_solver`` as in ``SolverOptions``."""

    load_steps: int = _STATIC["load_steps"]
    min_load_increment: float = _STATIC["min_load_increment"]
    time: float = _STATIC["time"]
    linear_solver: LinearSolver = _STATIC["linear_solver"]
    newton: NewtonSettings = field(default_factory=lambda: NewtonSettings(**_STATIC["newton"]))

    def __post_init__(self) -> None:
        if not isinstance(self.newton, NewtonSettings):
            raise OptionsError(f"option 'newton' = {self.newton!r} must be a NewtonSettings")
        _checked("static", self.to_spec())

    def to_spec(self) -> dict[str, Any]:
        """The options as the core reads them."""
        return {**{k: v for k, v in asdict(self).items() if k != "newton"}, "newton": self.newton.to_spec()}
