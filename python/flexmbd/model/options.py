"""Solver options as frozen keyword-only dataclasses with range checks (SI units)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from flexmbd.errors import OptionsError


def _check(name: str, value: float, ok: bool, allowed: str) -> None:
    if not ok:
        raise OptionsError(f"option '{name}' = {value!r} is not allowed; {allowed}")


def _positive(name: str, value: float | None) -> None:
    if value is not None:
        _check(name, value, isinstance(value, int | float) and math.isfinite(value) and value > 0, "it must be > 0")


@dataclass(frozen=True, kw_only=True)
class NewtonSettings:
    """Newton iteration: converged when every coordinate's estimated error is below
    ``absolute_tolerance + relative_tolerance·|q_i|``, that of the multipliers (reactions) below
    ``multiplier_tolerance·max|λ|`` relative to the largest multiplier so far
    (None: max(100 × relative_tolerance, 1e-9)), and every constraint residual below
    ``constraint_tolerance`` (m).
    ``modified`` keeps the factorized iteration matrix while convergence is fast."""

    relative_tolerance: float = 1e-8
    absolute_tolerance: float = 1e-10
    multiplier_tolerance: float | None = None
    constraint_tolerance: float = 1e-11
    max_iterations: int = 12
    modified: bool = True

    def __post_init__(self) -> None:
        _check("relative_tolerance", self.relative_tolerance, 0 < self.relative_tolerance < 1, "it must be in (0, 1)")
        _positive("absolute_tolerance", self.absolute_tolerance)
        if self.multiplier_tolerance is not None:
            _check(
                "multiplier_tolerance",
                self.multiplier_tolerance,
                0 < self.multiplier_tolerance < 1,
                "it must be in (0, 1)",
            )
        _positive("constraint_tolerance", self.constraint_tolerance)
        _check(
            "max_iterations",
            self.max_iterations,
            isinstance(self.max_iterations, int) and self.max_iterations >= 1,
            "it must be an integer ≥ 1",
        )

    def to_spec(self) -> dict[str, Any]:
        return {
            "relative_tolerance": self.relative_tolerance,
            "absolute_tolerance": self.absolute_tolerance,
            "multiplier_tolerance": self.multiplier_tolerance,
            "constraint_tolerance": self.constraint_tolerance,
            "max_iterations": self.max_iterations,
            "modified": self.modified,
        }


@dataclass(frozen=True, kw_only=True)
class SolverOptions:
    """Generalized-α time integration.

    dt: nominal step size [s]; rho_inf: spectral radius at infinite frequency in [0, 1] (1: no numerical damping);
    output_interval: time between outputs [s] (None: every step; the last step is always output);
    record_state: keep q, q̇, q̈, λ at every output (8·(3·ndof + ncon) bytes per output; sensors, reactions and
    energies are always kept); min_step: smallest step the step control may use [s] (None: dt/1024).
    """

    dt: float = 1e-4
    rho_inf: float = 0.9
    output_interval: float | None = None
    record_state: bool = True
    min_step: float | None = None
    newton: NewtonSettings = NewtonSettings()

    def __post_init__(self) -> None:
        _positive("dt", self.dt)
        _check(
            "rho_inf",
            self.rho_inf,
            isinstance(self.rho_inf, int | float) and 0 <= self.rho_inf <= 1,
            "it must be in [0, 1]",
        )
        _positive("output_interval", self.output_interval)
        _positive("min_step", self.min_step)

    def to_spec(self, t_end: float) -> dict[str, Any]:
        return {
            "t_end": t_end,
            "dt": self.dt,
            "rho_inf": self.rho_inf,
            "output_interval": self.output_interval,
            "record_state": self.record_state,
            "min_step": self.min_step,
            "newton": self.newton.to_spec(),
        }


@dataclass(frozen=True, kw_only=True)
class StaticOptions:
    """Static equilibrium: loads applied in ``load_steps`` equal increments to start with (halved on failure down to
    ``min_load_increment``), evaluated at ``time`` [s]."""

    load_steps: int = 1
    min_load_increment: float = 1e-4
    time: float = 0.0
    newton: NewtonSettings = NewtonSettings(max_iterations=25)

    def __post_init__(self) -> None:
        _check(
            "load_steps",
            self.load_steps,
            isinstance(self.load_steps, int) and self.load_steps >= 1,
            "it must be an integer ≥ 1",
        )
        _check("min_load_increment", self.min_load_increment, 0 < self.min_load_increment <= 1, "it must be in (0, 1]")

    def to_spec(self) -> dict[str, Any]:
        return {
            "load_steps": self.load_steps,
            "min_load_increment": self.min_load_increment,
            "time": self.time,
            "newton": self.newton.to_spec(),
        }
