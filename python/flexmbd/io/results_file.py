"""Results files: everything a run produced in one self-describing HDF5 file, written in chunks while the run goes
on, and the sensors as CSV. All values SI (s, m, N, Pa, J, …).

Layout of ``*.h5`` (format ``flexmbd-results`` version 2):

- root attributes: ``format``, ``version``, ``flexmbd_version``, ``units`` = "SI", ``t_end`` [s];
- how the run ended: dataset ``status``, one fixed-length byte string (``running``, ``completed``,
  ``completed_with_warnings``, ``failed``, ``interrupted``), and dataset ``message``, the UTF-8 bytes of the error or
  of why the run was interrupted (empty otherwise); version 1 kept both as root attributes;
- ``model`` attribute ``json``: the model's description (``Model.to_dict``), enough to rebuild and re-run it;
- ``solver`` attribute ``options_json`` (the solver settings); its dataset ``stats_json``, the UTF-8 bytes of the
  run's statistics as JSON, written when the run has ended (version 1: an attribute); its datasets ``step_size`` [s]
  (the last step before each output), ``accepted_steps`` and ``rejected_steps`` (counts so far), one row per output
  (absent from files written before them);
- datasets, one row per output time: ``t`` [s]; ``sensors/<column>`` (NaN where the sensor was not recorded);
  ``sensor_recorded/<sensor>`` (1 where a sensor was recorded: one with an ``output_interval`` of its own is
  recorded at some outputs only; absent from files written before it); ``reactions/<joint>`` (n, 3) = Fx, Fy [N],
  Mz [N·m] (spatial: (n, 6) = Fx, Fy, Fz [N], Mx, My, Mz [N·m]);
  ``energies/<kinetic|strain|gravity|spring|external_work|dissipated|balance>`` [J] (the balance is recomputed for
  files written before it was stored); ``constraint_violation``; and with the full state
  ``state_recorded`` (1 where the output kept its state) and ``state/q``, ``state/v``, ``state/a`` (k, ndof) and
  ``state/lambda`` (k, ncon) for the k outputs that kept it (all of them in files written before
  ``state_recorded``). Every dataset has an attribute
  ``unit`` (``results_format.UNITS``; a sensor column's from the core; files written before it have none).

Crash consistency. The file is created as ``NAME.partial`` with every dataset, switched to HDF5's single-writer /
multiple-reader mode (SWMR, ``libver="latest"``), and only then renamed to ``NAME``: in that mode HDF5 orders its
writes so that the file on disk is valid whenever the writing process stops. Each chunk of outputs is written in two
flushes, every dataset but ``t`` first, then ``t``; ``t`` is filled with NaN where nothing was written, so the rows
of the file are those before the first ``t`` that is NaN or not greater than the one before (and within every
dataset's length). A run that is killed, or whose disk fills, leaves a file with every output up to the last chunk
written and status "running"; HDF5 marks it as still open for writing, so it opens only in SWMR mode
(``h5py.File(path, "r", swmr=True)``; ``read_results`` does so), not with a plain ``h5py.File(path)``. A run that
fails or is interrupted leaves a closed file with every output up to the last converged one and its status. The end
is written in SWMR mode too, the message and statistics first, then the status: a file whose status is not
``running`` holds them.

Reading never executes anything from the file: the model is the core's plain-JSON model description, checked by the
core item by item as it is declared again, every other record is numbers or JSON; a file that is not a results file,
is truncated or damaged raises ``ResultsFileError`` saying what is wrong. The numbers carry no checksums: of a file
of an unfinished run that was cut short (copied in part), the rows up to its first damaged time are read.
"""

from __future__ import annotations

import contextlib
import ctypes
import json
import os
import re
import warnings
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from flexmbd import _core
from flexmbd.errors import ResultsFileError, UnfinishedRunWarning
from flexmbd.io.results_format import (
    ENERGIES,
    FORMAT,
    READ_ATTEMPTS,
    SIGNATURE,
    STATE,
    STEPS,
    UNFINISHED,
    VERSION,
    hdf5_reason,
)
from flexmbd.model.model import Model
from flexmbd.post.results import SimulationResult, sensor_names
from flexmbd.units import shown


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
    return f"cannot be opened as HDF5: {hdf5_reason(error)}"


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


def _status(f: h5py.File, version: int) -> str:
    """How the run ended: the ``status`` dataset (version 1: attribute)."""
    if version == 1:
        if "status" not in f.attrs:
            raise ValueError("the status attribute is missing")
        return _text(f.attrs["status"], "status attribute")
    d = f.get("status")
    if not isinstance(d, h5py.Dataset) or d.shape != (1,) or d.dtype.kind != "S":
        raise ValueError("the status (dataset status, one byte string) is missing")
    return _text(d[0].rstrip(b"\0"), "status")


def _stats(f: h5py.File, version: int) -> Any:
    """The run's statistics: the bytes of the ``solver/stats_json`` dataset (version 1: attribute), {} while the
    run has not ended."""
    if version == 1:
        return _json_record(f["solver"] if "solver" in f else f, "stats_json", "solver statistics", default="{}")
    d = f.get("solver/stats_json")
    if not isinstance(d, h5py.Dataset) or d.ndim != 1 or d.dtype != np.uint8:
        raise ValueError("the solver statistics (dataset solver/stats_json, bytes) are missing")
    text = d[:].tobytes().decode("utf-8", "replace") or "{}"
    try:
        return json.loads(text)
    except (json.JSONDecodeError, RecursionError) as e:
        raise ValueError(f"the solver statistics (solver/stats_json) are not valid JSON: {e}") from None


def _dataset(f: h5py.File, name: str, row: tuple[int, ...]) -> np.ndarray:
    """A dataset as float64, checked for its shape (n, *row)."""
    if name not in f or not isinstance(f[name], h5py.Dataset):
        raise ValueError(f"the dataset {name} is missing")
    d = f[name]
    if d.ndim != 1 + len(row) or tuple(d.shape[1:]) != row or d.dtype.kind not in "fiu":
        raise ValueError(f"the dataset {name} has shape {d.shape} and type {d.dtype}; expected (n, {row}) numbers")
    return np.asarray(d[:], dtype=np.float64)


def _read(f: h5py.File, path: Path) -> tuple[Model, SimulationResult, str, float]:
    """The model, the results, the status and t_end of an open results file; ValueError naming the fault."""
    found = f.attrs.get("format")
    if found != FORMAT:
        raise ValueError(f"a valid HDF5 file but not a flexmbd results file (format attribute {_shown(found)})")
    version = f.attrs.get("version")
    if not isinstance(version, int | np.integer) or not 1 <= version <= VERSION:
        raise ValueError(f"format version {_shown(version)}: this flexmbd reads version {VERSION}")
    status = _status(f, int(version))
    record = _json_record(f["model"] if "model" in f else f, "json", "model record")
    try:
        model = Model.from_dict(record)
        system = model.assemble()
    except (AttributeError, KeyError, TypeError, ValueError, RecursionError) as e:
        detail = f"no {e}" if isinstance(e, KeyError) else str(e)
        raise ValueError(f"the model record (model/json) does not describe a valid model: {detail}") from None
    stats = _stats(f, int(version))
    if not isinstance(stats, dict):
        raise ValueError("the solver statistics (solver/stats_json) are not a JSON object")
    ndof, ncon = system.ndof, system.ncon
    joints = system.joints
    columns = [column for column, *_ in system.sensor_columns]
    sensors = sensor_names(system)
    data = {"t": _dataset(f, "t", ())}
    for c in columns:
        data[f"sensors/{c}"] = _dataset(f, f"sensors/{c}", ())
    recorded = [f"sensor_recorded/{s}" for s in sensors if f"sensor_recorded/{s}" in f]  # older files lack them
    for name in recorded:
        data[name] = _dataset(f, name, ())
    for j in joints:
        data[f"reactions/{j}"] = _dataset(f, f"reactions/{j}", (len(system.reaction_components),))
    stored = [e for e in ENERGIES if e != "balance" or "energies/balance" in f]  # older files lack the balance
    steps = [f"solver/{s}" for s in STEPS if f"solver/{s}" in f]  # older files lack the step history
    for name in (*(f"energies/{e}" for e in stored), "constraint_violation", *steps):
        data[name] = _dataset(f, name, ())
    states: dict[str, np.ndarray] = {}
    if "state/q" in f:
        for key, width in zip(STATE, (ndof, ndof, ndof, ncon), strict=True):
            if width:
                states[key] = _dataset(f, f"state/{key}", (width,))
        if "state_recorded" in f:
            data["state_recorded"] = _dataset(f, "state_recorded", ())
    # t is written last and increases: the rows end where it does not (space never written reads as NaN, its fill
    # value, or as zeros past the end of a file cut short)
    t = data["t"]
    broken = np.flatnonzero(~(np.diff(t, prepend=-np.inf) > 0))
    n = min(int(broken[0]) if broken.size else len(t), *(len(v) for v in data.values()))
    if states:
        # the states kept by those outputs (older files: one per output), written before their t
        kept = data["state_recorded"][:n] != 0 if "state_recorded" in data else np.ones(n, dtype=bool)
        while n and int(np.count_nonzero(kept[:n])) > min(len(v) for v in states.values()):
            n -= 1
        data["state_recorded"] = kept
    data = {k: v[:n] for k, v in data.items()}
    kept_states = int(np.count_nonzero(data["state_recorded"])) if states else 0
    raw: dict[str, Any] = {
        "t": data["t"],
        "sensors": np.column_stack([data[f"sensors/{c}"] for c in columns]) if columns else np.zeros((n, 0)),
        "sensor_recorded": np.column_stack([data[name] != 0 for name in recorded])
        if len(recorded) == len(sensors) and sensors
        else np.ones((n, len(sensors)), dtype=bool),
        "reactions": np.stack([data[f"reactions/{j}"] for j in joints], axis=1)
        if joints
        else np.zeros((n, 0, len(system.reaction_components))),
        "constraint_violation": data["constraint_violation"],
        "stats": stats,
    }
    for name in stored:
        raw[name] = data[f"energies/{name}"]
    for name in steps:
        raw[name.removeprefix("solver/")] = data[name]
    if "balance" not in stored:
        raw["balance"] = _core.energy_balance(*(raw[e] for e in ENERGIES if e != "balance"))
    for key, width in zip(STATE, (ndof, ndof, ndof, ncon), strict=True):
        raw[key] = states[key][:kept_states] if key in states else np.zeros((kept_states, width))
    if states:
        raw["state_recorded"] = data["state_recorded"]
    try:
        result = SimulationResult(model, system, raw)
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
        text = e.args[0] if isinstance(e, ValueError) and e.args else f"damaged or truncated: {hdf5_reason(e)}"
        raise ResultsFileError(f"{path}: {text}") from None
    if status == "running":
        reached = f"up to t = {result.t[-1]:.6g} s" if len(result.t) else "none"
        warnings.warn(
            f"{path}: the run {UNFINISHED}; the file holds the outputs written so far ({reached}, t_end = {t_end:g} s)",
            UnfinishedRunWarning,
            stacklevel=2,
        )
    return model, result
