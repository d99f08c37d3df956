"""Results files: everything a run produced in one self-describing HDF5 file, written in chunks while the run goes
on, and the sensors as CSV. All values SI (s, m, N, Pa, J, …).

Layout of ``*.h5`` (format ``flexmbd-results`` version 1):

- root attributes: ``format``, ``version``, ``flexmbd_version``, ``units`` = "SI", ``status`` (``running``,
  ``completed``, ``completed_with_warnings``, ``failed``, ``interrupted``), ``message`` (the error or why the run was
  interrupted), ``t_end`` [s];
- ``model`` attribute ``json``: the model's declarations (``Model.to_dict``), enough to rebuild and re-run it;
- ``solver`` attributes ``options_json`` (the solver settings) and, when the run has ended, ``stats_json``;
- datasets, one row per output time: ``t`` [s]; ``sensors/<column>``; ``reactions/<joint>`` (n, 3) = Fx, Fy [N],
  Mz [N·m]; ``energies/<kinetic|strain|gravity|spring|external_work|dissipated>`` [J]; ``constraint_violation``;
  and with the full state ``state/q``, ``state/v``, ``state/a`` (n, ndof) and ``state/lambda`` (n, ncon).

Crash consistency. The file is created as ``NAME.partial`` with every dataset, switched to HDF5's single-writer /
multiple-reader mode (SWMR, ``libver="latest"``), and only then renamed to ``NAME``: in that mode HDF5 orders its
writes so that the file on disk is valid whenever the writing process stops. Each chunk of outputs is written in two
flushes, every dataset but ``t`` first, then ``t``; ``t`` is filled with NaN where nothing was written, so the rows
of the file are those before the first ``t`` that is NaN or not greater than the one before (and within every
dataset's length). A run that is killed, or whose disk fills, leaves a file with every output up to the last chunk
written and status "running"; HDF5 marks it as still open for writing, so it opens only in SWMR mode
(``h5py.File(path, "r", swmr=True)``; ``read_results`` does so), not with a plain ``h5py.File(path)``. A run that
fails or is interrupted leaves a closed file with every output up to the last converged one and its status.

Reading never executes anything from the file: the model is plain JSON replayed through ``Model``'s ``add_*``
declarations, every other record is numbers or JSON; a file that is not a results file, is truncated or damaged
raises ``ResultsFileError`` saying what is wrong. The numbers carry no checksums: of a file of an unfinished run that
was cut short (copied in part), the rows up to its first damaged time are read.
"""

from __future__ import annotations

import contextlib
import ctypes
import json
import os
import re
import warnings
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any

import h5py
import numpy as np

from flexmbd._core import __version__
from flexmbd.errors import ResultsFileError, ResultsWriteError, UnfinishedRunWarning
from flexmbd.post.results import SimulationResult, joint_rows
from flexmbd.units import shown

if TYPE_CHECKING:
    from flexmbd.model.model import Model

FORMAT, VERSION = "flexmbd-results", 1
ENERGIES = ("kinetic", "strain", "gravity", "spring", "external_work", "dissipated")
STATE = ("q", "v", "a", "lambda")
INTERRUPTED = "interrupted by the user (Ctrl-C)"
UNFINISHED = "did not finish (killed or still running)"
# HDF5's exceptions for a failed write (disk full, file-size limit, I/O error): OSError from writes, RuntimeError
# from flushes and closes
WRITE_FAILURES = (OSError, RuntimeError)
SIGNATURE = b"\x89HDF\r\n\x1a\n"
# HDF5 retries a metadata read that fails its checksum, for a writer may be changing it; its default of 100 tries
# in SWMR mode, with waits doubling up to 36 s, makes a damaged file take about 40 minutes to fail; 30 tries take
# about 1 s in all
READ_ATTEMPTS = 30


def _partial(path: Path) -> Path:
    """Where a file is written before it is complete enough to bear its name."""
    return path.with_name(path.name + ".partial")


def _hdf5_reason(error: BaseException) -> str:
    """The system's reason in HDF5's multi-line message ("File too large (errno 27)"), else its first line."""
    text = str(error)
    found = re.search(r"errno = (\d+), error message = '([^']*)'", text)
    if found:
        return f"{found.group(2)} (errno {found.group(1)})"
    return text.splitlines()[0] if text else type(error).__name__


def _abandon(file: h5py.File | None) -> None:
    """Closes a file whose last write failed. HDF5 still holds the changes it could not write and would try again on
    closing, fail, and leave h5py printing errors at exit (or crash it); pointing the file's descriptor at
    /dev/null first lets the close succeed while the file on disk keeps what its last successful flush wrote."""
    if file is None or not file.id.valid:
        return
    try:
        null = os.open(os.devnull, os.O_RDWR)
        os.dup2(null, file.id.get_vfd_handle())
        os.close(null)
        file.close()
    except WRITE_FAILURES:  # nothing more can be done for this handle; the file on disk is already as it stays
        pass


class ResultsWriter:
    """Creates the file and appends outputs (the dicts the core hands over) as they come. A failed write raises
    ``ResultsWriteError`` and stops all further writing; the file keeps the outputs written before."""

    def __init__(self, path: str | Path, model: Model, layout: dict[str, Any], options_json: str, t_end: float) -> None:
        self.path = Path(path)
        self._model, self._layout = model, layout
        self._joints = joint_rows(layout)
        self._columns = list(layout["sensor_columns"])
        self._written = 0  # rows written to every dataset and flushed
        self._t_written = 0.0  # the time of the last of them [s]
        self._failure = ""  # why writing stopped
        self._complete: dict[str, Any] | None = None  # the whole results, once the core has handed them over
        ndof, ncon = layout["ndof"], layout["ncon"]
        recorded = json.loads(options_json).get("record_state", True)
        self._state_widths = {k: w for k, w in zip(STATE, (ndof, ndof, ndof, ncon), strict=True) if recorded and w}
        partial = _partial(self.path)
        self._file: h5py.File | None = None
        self._sets: dict[str, h5py.Dataset] = {}
        try:
            self.path.unlink(missing_ok=True)  # a file left by an earlier run must not pass for this one's
            # no file lock, so the file can be looked at while the run goes on (it is flushed after every chunk)
            self._file = f = h5py.File(partial, "w", libver="latest", locking=False)
            f.attrs.update(
                {
                    "format": FORMAT,
                    "version": VERSION,
                    "flexmbd_version": __version__,
                    "units": "SI",
                    "status": "running",
                    "message": "",
                    "t_end": t_end,
                }
            )
            f.create_group("model").attrs["json"] = json.dumps(model.to_dict())
            f.create_group("solver").attrs["options_json"] = options_json
            self._create("t", (), np.nan)
            for column in self._columns:
                self._create(f"sensors/{column}", ())
            for joint in self._joints:
                self._create(f"reactions/{joint}", (3,))
            for name in ENERGIES:
                self._create(f"energies/{name}", ())
            self._create("constraint_violation", ())
            for key, width in self._state_widths.items():
                self._create(f"state/{key}", (width,))
            f.swmr_mode = True  # every object exists: from here on the file stays valid whenever writing stops
            partial.replace(self.path)
        except WRITE_FAILURES as e:
            self._stop(e)
            with contextlib.suppress(OSError):
                partial.unlink(missing_ok=True)
            raise ResultsWriteError(f"cannot create the results file {self.path}: {self._failure}") from None

    def _create(self, name: str, row: tuple[int, ...], fill: float = 0.0) -> None:
        assert self._file is not None
        # kept open: closing a dataset flushes it, and a failure there could not be caught
        self._sets[name] = self._file.create_dataset(
            name, shape=(0, *row), maxshape=(None, *row), dtype="f8", chunks=(1024, *row), fillvalue=fill
        )

    def _stop(self, error: BaseException) -> None:
        self._failure = _hdf5_reason(error)
        _abandon(self._file)

    def _saved(self) -> str:
        if not self._written:
            return "it holds no outputs"
        return f"it keeps the outputs up to t = {self._t_written:.6g} s and opens with flexmbd.read_results"

    def _error(self) -> ResultsWriteError:
        """The failure, with the run's results so far when the core has handed them all over."""
        error = ResultsWriteError(f"cannot write the results file {self.path}: {self._failure}; {self._saved()}")
        if self._complete is not None:
            error.results = SimulationResult(self._model, self._layout, self._complete)  # type: ignore[attr-defined]
        return error

    def _rows(self, raw: dict[str, Any], start: int) -> dict[str, np.ndarray]:
        """Rows ``start:`` of ``raw`` per dataset, ``t`` last."""
        total = len(raw["t"])
        rows: dict[str, np.ndarray] = {}
        sensors = raw["sensors"].reshape(total, len(self._columns))
        for k, column in enumerate(self._columns):
            rows[f"sensors/{column}"] = sensors[start:, k]
        reactions = raw["reactions"].reshape(total, len(self._joints), 3)
        for joint, k in self._joints.items():
            rows[f"reactions/{joint}"] = reactions[start:, k, :]
        for name in ENERGIES:
            rows[f"energies/{name}"] = raw[name][start:]
        rows["constraint_violation"] = raw["constraint_violation"][start:]
        for key, width in self._state_widths.items():
            rows[f"state/{key}"] = raw[key].reshape(total, width)[start:]
        rows["t"] = raw["t"][start:]
        return rows

    def append(self, raw: dict[str, Any], first: int = 0) -> None:
        """Appends the outputs of a core results dict not yet in the file: those after the last time written. They
        are found by time, not from ``first`` (the outputs the core had handed over before), so that the outputs of
        a call stopped part-way (Ctrl-C, SIGTERM) are written by the next one; the final call gets the whole results
        (they carry ``delivered``)."""
        if "delivered" in raw:
            self._complete = raw
        if self._failure:
            return
        assert self._file is not None
        start = int(np.searchsorted(raw["t"], self._t_written, side="right")) if self._written else 0
        n = len(raw["t"]) - start
        if n <= 0:
            return
        rows = self._rows(raw, start)
        t = rows.pop("t")
        try:
            for name, values in rows.items():
                self._put(name, values)
            self._file.flush()  # every other dataset holds the rows before t does
            self._put("t", t)
            self._file.flush()
        except WRITE_FAILURES as e:
            self._stop(e)
            raise self._error() from None
        # both stored after every call, so no signal handler can run between them
        self._written, self._t_written = self._written + n, float(t[-1])

    def _put(self, name: str, values: np.ndarray) -> None:
        d = self._sets[name]
        d.resize(self._written + len(values), axis=0)
        d[self._written :] = values

    def close(self, status: str, message: str, stats: dict[str, Any]) -> None:
        """Closes the file and records how the run ended; ``ResultsWriteError`` (with the results) if writing failed
        at any point, the file then keeping the outputs written before."""
        if self._failure:
            raise self._error()
        assert self._file is not None
        final: h5py.File | None = None
        try:
            self._file.close()
            final = h5py.File(self.path, "r+", libver="latest", locking=False)  # attributes cannot change in SWMR
            final.attrs["status"] = status
            final.attrs["message"] = message or (INTERRUPTED if status == "interrupted" else "")
            final["solver"].attrs["stats_json"] = json.dumps(stats)
            final.close()
        except WRITE_FAILURES as e:
            self._failure = _hdf5_reason(e)
            _abandon(self._file)
            _abandon(final)
            raise self._error() from None


def _unclosed(path: Path) -> bool:
    """Whether HDF5 marks the file as open for writing, as a writer that stopped without closing leaves it: a
    version-3 superblock at the start with file-consistency flag 0 (written) or 2 (SWMR written) set in byte 11."""
    with open(path, "rb") as probe:
        head = probe.read(12)
    return len(head) == 12 and head[:8] == SIGNATURE and head[8] == 3 and bool(head[11] & 0b101)


def _open(path: Path) -> h5py.File:
    """The file for reading. A file left open for writing (killed, disk full, or still being written) can only be
    opened in SWMR mode, with few metadata read attempts (``READ_ATTEMPTS``); any other normally."""
    if not _unclosed(path):
        return h5py.File(path, "r", locking=False)
    fapl = h5py.h5p.create(h5py.h5p.FILE_ACCESS)
    fapl.set_file_locking(False, False)
    with contextlib.suppress(AttributeError, OSError):  # a build whose module does not expose HDF5's own symbols
        limit = ctypes.CDLL(h5py.h5p.__file__).H5Pset_metadata_read_attempts  # found in the HDF5 h5py links to
        limit.argtypes, limit.restype = [ctypes.c_int64, ctypes.c_uint], ctypes.c_int
        limit(fapl.id, READ_ATTEMPTS)
    return h5py.File(h5py.h5f.open(os.fsencode(path), h5py.h5f.ACC_RDONLY | h5py.h5f.ACC_SWMR_READ, fapl=fapl))


def _reason_to_open(error: Exception) -> str:
    text = str(error)
    if "file signature not found" in text:
        return "not an HDF5 file (a results file is written by flexmbd run or Model.simulate(results_file=...))"
    truncated = re.search(r"eof = (\d+).*stored_eof = (\d+)", text)
    if truncated:
        return f"the file is truncated: {truncated.group(1)} of its {truncated.group(2)} bytes are there"
    return f"cannot be opened as HDF5: {_hdf5_reason(error)}"


def _shown(value: Any) -> str:
    """An attribute's value for a message: numpy scalars as plain numbers or text, cut to 40 characters."""
    return shown(value.item() if isinstance(value, np.generic) else value, 40)


def _text(value: Any, what: str) -> str:
    if isinstance(value, bytes):
        value = value.decode("utf-8", "replace")
    if not isinstance(value, str):
        raise ValueError(f"the {what} is not text")
    return value


def _json_record(node: h5py.Group, key: str, what: str, default: str | None = None) -> Any:
    if key not in node.attrs and default is not None:
        return json.loads(default)
    if key not in node.attrs:
        raise ValueError(f"the {what} ({node.name.lstrip('/')}/{key}) is missing")
    try:
        return json.loads(_text(node.attrs[key], what))
    except (json.JSONDecodeError, RecursionError) as e:
        raise ValueError(f"the {what} ({node.name.lstrip('/')}/{key}) is not valid JSON: {e}") from None


def _dataset(f: h5py.File, name: str, row: tuple[int, ...]) -> np.ndarray:
    """A dataset as float64, checked for its shape (n, *row)."""
    if name not in f or not isinstance(f[name], h5py.Dataset):
        raise ValueError(f"the dataset {name} is missing")
    d = f[name]
    if d.ndim != 1 + len(row) or tuple(d.shape[1:]) != row or d.dtype.kind not in "fiu":
        raise ValueError(f"the dataset {name} has shape {d.shape} and type {d.dtype}; expected (n, {row}) numbers")
    return d[:].astype(np.float64, copy=False)


def _read(f: h5py.File, path: Path) -> tuple[Model, SimulationResult, str, float]:
    """The model, the results, the status and t_end of an open results file; ValueError naming the fault."""
    from flexmbd.model.model import Model

    found = f.attrs.get("format")
    if found != FORMAT:
        raise ValueError(f"a valid HDF5 file but not a flexmbd results file (format attribute {_shown(found)})")
    version = f.attrs.get("version")
    if not isinstance(version, int | np.integer) or not 1 <= version <= VERSION:
        raise ValueError(f"format version {_shown(version)}: this flexmbd reads version {VERSION}")
    if "status" not in f.attrs:
        raise ValueError("the status attribute is missing")
    status = _text(f.attrs["status"], "status attribute")
    record = _json_record(f["model"] if "model" in f else f, "json", "model record")
    try:
        model = Model.from_dict(record)
        layout = model.assemble()
    except (AttributeError, KeyError, TypeError, ValueError, RecursionError) as e:
        detail = f"no {e}" if isinstance(e, KeyError) else str(e)
        raise ValueError(f"the model record (model/json) does not describe a valid model: {detail}") from None
    stats = _json_record(f["solver"] if "solver" in f else f, "stats_json", "solver statistics", default="{}")
    if not isinstance(stats, dict):
        raise ValueError("the solver statistics (solver/stats_json) are not a JSON object")
    ndof, ncon = layout["ndof"], layout["ncon"]
    joints = joint_rows(layout)
    columns = list(layout["sensor_columns"])
    data = {"t": _dataset(f, "t", ())}
    for c in columns:
        data[f"sensors/{c}"] = _dataset(f, f"sensors/{c}", ())
    for j in joints:
        data[f"reactions/{j}"] = _dataset(f, f"reactions/{j}", (3,))
    for name in (*(f"energies/{e}" for e in ENERGIES), "constraint_violation"):
        data[name] = _dataset(f, name, ())
    if "state/q" in f:
        for key, width in zip(STATE, (ndof, ndof, ndof, ncon), strict=True):
            if width:
                data[f"state/{key}"] = _dataset(f, f"state/{key}", (width,))
    # t is written last and increases: the rows end where it does not (space never written reads as NaN, its fill
    # value, or as zeros past the end of a file cut short)
    t = data["t"]
    broken = np.flatnonzero(~(np.diff(t, prepend=-np.inf) > 0))
    n = min(int(broken[0]) if broken.size else len(t), *(len(v) for v in data.values()))
    data = {k: v[:n] for k, v in data.items()}
    raw: dict[str, Any] = {
        "ndof": ndof,
        "ncon": ncon,
        "t": data["t"],
        "sensor_columns": columns,
        "sensors": np.column_stack([data[f"sensors/{c}"] for c in columns]).ravel() if columns else np.zeros(0),
        "reactions": np.stack([data[f"reactions/{j}"] for j in joints], axis=1).ravel() if joints else np.zeros(0),
        "constraint_violation": data["constraint_violation"],
        "stats": stats,
    }
    for name in ENERGIES:
        raw[name] = data[f"energies/{name}"]
    for key in STATE:
        raw[key] = data[f"state/{key}"].ravel() if f"state/{key}" in data else np.zeros(0)
    try:
        result = SimulationResult(model, layout, raw)
    except (TypeError, ValueError) as e:
        raise ValueError(f"the solver statistics (solver/stats_json) are damaged: {e}") from None
    result.status = status
    t_end = f.attrs.get("t_end")
    return model, result, status, float(t_end) if isinstance(t_end, float | int | np.number) else float("nan")


def read_results(path: str | Path) -> tuple[Model, SimulationResult]:
    """The model (rebuilt, ready to re-run) and the results stored in a results file, numbers bit for bit;
    ``result.status`` is how the run ended. A file left by a run that did not finish (status "running": killed or
    still running) is read up to its last chunk written, with an ``UnfinishedRunWarning``. A file that cannot be
    read raises ``ResultsFileError`` (a missing file, a directory or no permission: the ``OSError``)."""
    path = Path(path)
    with open(path, "rb") as probe:  # the operating system's own error for a missing or unreadable file
        if not probe.read(1):
            raise ResultsFileError(f"{path}: the file is empty (0 bytes), not a results file")
    try:
        f = _open(path)
    except (OSError, RuntimeError) as e:
        raise ResultsFileError(f"{path}: {_reason_to_open(e)}") from None
    try:
        with f:
            model, result, status, t_end = _read(f, path)
    except (ValueError, KeyError, OSError, RuntimeError) as e:  # but ValueError: HDF5 could not read a damaged part
        text = e.args[0] if isinstance(e, ValueError) and e.args else f"damaged or truncated: {_hdf5_reason(e)}"
        raise ResultsFileError(f"{path}: {text}") from None
    if status == "running":
        reached = f"up to t = {result.t[-1]:.6g} s" if len(result.t) else "none"
        warnings.warn(
            f"{path}: the run {UNFINISHED}; the file holds the outputs written so far ({reached}, t_end = {t_end:g} s)",
            UnfinishedRunWarning,
            stacklevel=2,
        )
    return model, result


@contextlib.contextmanager
def written_whole(path: Path) -> Iterator[Path]:
    """A temporary path beside ``path`` to write to, renamed to ``path`` when the block ends without an error and
    removed otherwise: a file of that name is always whole, also if the process is killed while writing."""
    partial = _partial(path)
    try:
        yield partial
        partial.replace(path)
    finally:
        partial.unlink(missing_ok=True)


def write_sensors_csv(result: SimulationResult, path: str | Path) -> None:
    """Sensors as CSV: a ``t`` column [s] and one column per sensor column, 17 significant digits (exact); always
    whole (``written_whole``)."""
    names = list(result.sensors)
    table = np.column_stack([result.t, *(result.sensors[c] for c in names)])
    with written_whole(Path(path)) as partial:
        np.savetxt(partial, table, delimiter=",", header=",".join(["t", *names]), comments="", fmt="%.17g")
