"""Exceptions raised by flexmbd, one tree under ``FlexmbdError``; the core raises these same classes, with the
fields of its error as attributes.

- ``ModelError`` (a ``ValueError``): the model is invalid; the message and ``item``, ``parameter`` name the item
  and the parameter.
- ``OptionsError`` (a ``ValueError``): a solver option is out of range (``option``).
- ``SolverError`` (a ``RuntimeError``): the solver could not continue; the message gives the time, the step size
  and the criterion that failed with its value (``time``, ``step``, ``residual``). When raised by
  ``Model.simulate`` it carries ``.results``, everything computed up to the last converged output.
- ``InternalError``: an unexpected failure inside flexmbd (please report it).
- ``ModelFileError`` (a ``ModelError``): a model file is invalid; ``path``, ``line`` and ``field`` locate it.
- ``FatigueInputError`` (a ``ValueError``): invalid input to the fatigue functions.

A run stopped with Ctrl-C raises ``KeyboardInterrupt`` carrying ``.results`` in the same way.

A run that completed but whose own quality checks failed (energy balance, a collapsed step, constraint drift) emits a
``QualityWarning`` per finding; its result has ``status == "completed_with_warnings"`` and the findings in
``.warnings``.

Files (``flexmbd.io.results_file``, ``flexmbd.job``, ``flexmbd.study.sweep``):

- ``ResultsFileError`` (a ``FlexmbdError`` and a ``ValueError``): a results file that cannot be read (not HDF5,
  truncated, not in flexmbd's format, a damaged record, a missing dataset); the message names the file and the fault.
- ``ResultsWriteError`` (a ``FlexmbdError`` and an ``OSError``): a results file could not be written (disk full,
  file-size limit, I/O error); the file keeps every output written before, and the message says up to when. Raised
  by ``Model.simulate`` with ``.results`` like ``SolverError``.
- ``OutputError`` (a ``FlexmbdError`` and a ``ValueError``): an output directory that cannot be used (it is a file,
  or it cannot be created or written); raised before anything is computed.
- ``UnfinishedRunWarning``: a results file read back was left by a run that did not finish (killed or still running).
"""

from flexmbd.units import shown

__all__ = [
    "FatigueInputError",
    "FlexmbdError",
    "InternalError",
    "ModelError",
    "ModelFileError",
    "OptionsError",
    "OutputError",
    "QualityWarning",
    "ResultsFileError",
    "ResultsWriteError",
    "SolverError",
    "UnfinishedRunWarning",
]


class FlexmbdError(Exception):
    """Base class of every flexmbd exception: ``except flexmbd.FlexmbdError`` catches them all."""


class ModelError(FlexmbdError, ValueError):
    """The model is invalid: ``item`` names the beam, body, joint, load, spring, contact or sensor and ``parameter``
    its field (each None when the check is not about one); ``reason`` is the message without them."""

    def __init__(
        self, message: str, *, item: str | None = None, parameter: str | None = None, reason: str | None = None
    ) -> None:
        super().__init__(message)
        self.item, self.parameter, self.reason = item, parameter, message if reason is None else reason


class ModelFileError(ModelError):
    """A model file (or an override of it) is invalid: ``path`` of the file, ``line`` (None when unknown or the
    value came from an override), ``field`` (dotted), and ``reason``, the message naming the bad value and what is
    allowed."""

    def __init__(self, message: str, *, path: str = "", line: int | None = None, field: str = "") -> None:
        located = (path, f"line {line}" if line else "", f"field {shown(field)}" if field else "")
        where = ", ".join(p for p in located if p)
        super().__init__(f"{where}: {message}" if where else message, reason=message)
        self.path, self.line, self.field = path, line, field


class OptionsError(FlexmbdError, ValueError):
    """A solver option is invalid: ``option`` names it (None when not known)."""

    def __init__(self, message: str, *, option: str | None = None) -> None:
        super().__init__(message)
        self.option = option


class SolverError(FlexmbdError, RuntimeError):
    """The solver could not continue: at ``time`` [s] with step size ``step`` [s] (None for a static or modal
    solution, which takes no time steps); ``residual`` is the last residual norm (NaN where none applies). Raised by
    ``Model.simulate`` with ``.results``, and by ``solve_static`` and ``modal``."""

    def __init__(
        self, message: str, *, time: float | None = None, step: float | None = None, residual: float | None = None
    ) -> None:
        super().__init__(message)
        self.time, self.step, self.residual = time, step, residual


class InternalError(FlexmbdError, RuntimeError):
    """An unexpected failure inside flexmbd (a bug: please report it with the message)."""


class FatigueInputError(FlexmbdError, ValueError):
    """Invalid fatigue input; the message names the value and what is allowed."""


class QualityWarning(UserWarning):
    """A completed run did not pass its own quality checks; the result may be inaccurate (see the message)."""


class SettingsWarning(UserWarning):
    """A run's setting was adapted to the run (a report time or a fatigue window beyond a shortened ``t_end``,
    clipped to it); the message says which and how."""


class ResultsFileError(FlexmbdError, ValueError):
    """A results file that cannot be read; the message names the file and what is wrong with it."""


class ResultsWriteError(FlexmbdError, OSError):
    """A results file could not be written; it keeps every output written before (the message says up to when)."""


class OutputError(FlexmbdError, ValueError):
    """An output directory that cannot be used: the message names it and says why."""


class UnfinishedRunWarning(UserWarning):
    """A results file of a run that did not finish (killed or still running): it holds the outputs written so far."""
