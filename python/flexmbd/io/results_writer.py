"""Writing a results file while the run goes on, crash-consistently (see ``flexmbd.io.results_file``)."""

from __future__ import annotations

import contextlib
import json
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from flexmbd import _core
from flexmbd._core import __version__
from flexmbd.errors import ResultsWriteError
from flexmbd.io.results_format import (
    ENERGIES,
    FORMAT,
    INTERRUPTED,
    STATE,
    STATUS_LENGTH,
    STEPS,
    UNITS,
    VERSION,
    WRITE_FAILURES,
    abandon,
    hdf5_reason,
    partial_path,
)
from flexmbd.post.results import sensor_names, sensor_units


class ResultsWriter:
    """Creates the file and appends outputs (the dicts the core hands over) as they come. A failed write raises
    ``ResultsWriteError`` and stops all further writing; the file keeps the outputs written before."""

    def __init__(self, path: str | Path, model: dict[str, Any], system: _core.System, options: dict[str, Any]) -> None:
        """A new results file at ``path`` for a run of ``system`` (compiled from the declarations ``model``,
        ``Model.to_dict()``) with the solver options ``options`` (SI units)."""
        self.path = Path(path)
        self._joints = system.joints
        self._columns = [column for column, *_ in system.sensor_columns]
        self._sensors = sensor_names(system)
        self._units = {f"sensors/{column}": unit for column, unit in sensor_units(system).items()}
        self._reaction = system.reaction_components
        self._units |= {f"reactions/{joint}": ", ".join(u for _, u in self._reaction) for joint in self._joints}
        self._written = 0  # rows written to every dataset and flushed (states: outputs written)
        self._states_written = 0  # rows written to the state datasets (the states kept of those outputs)
        self._t_written = 0.0  # the time of the last of them [s]
        self._failure = ""  # why writing stopped
        ndof, ncon = system.ndof, system.ncon
        recorded = options.get("record_state", True)
        self._state_widths = {k: w for k, w in zip(STATE, (ndof, ndof, ndof, ncon), strict=True) if recorded and w}
        partial = partial_path(self.path)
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
                    "t_end": options["t_end"],
                }
            )
            f.create_group("model").attrs["json"] = json.dumps(model)
            f.create_group("solver").attrs["options_json"] = json.dumps(options)
            # how the run ended, in datasets: an SWMR writer can write them, where it cannot change an attribute
            self._sets["status"] = f.create_dataset("status", data=np.array([b"running"], dtype=f"S{STATUS_LENGTH}"))
            for name in ("message", "solver/stats_json"):
                self._sets[name] = f.create_dataset(name, shape=(0,), maxshape=(None,), dtype="u1", chunks=(4096,))
            for name in ("status", "message", "solver/stats_json"):
                self._sets[name].attrs["unit"] = UNITS[name]
            self._create("t", (), np.nan)
            for column in self._columns:
                self._create(f"sensors/{column}", ())
            for sensor in self._sensors:
                self._create(f"sensor_recorded/{sensor}", (), dtype="u1")
            for joint in self._joints:
                self._create(f"reactions/{joint}", (len(self._reaction),))
            for name in ENERGIES:
                self._create(f"energies/{name}", ())
            self._create("constraint_violation", ())
            for name in STEPS:
                self._create(f"solver/{name}", ())
            for key, width in self._state_widths.items():
                self._create(f"state/{key}", (width,))
            if self._state_widths:
                self._create("state_recorded", (), dtype="u1")
            # written out first: HDF5 cannot recover from a write failing inside the switch to SWMR (its close then
            # crashes), it can from a failed flush
            f.flush()
            f.swmr_mode = True  # every object exists: from here on the file stays valid whenever writing stops
            partial.replace(self.path)
        except WRITE_FAILURES as e:
            self._stop(e)
            with contextlib.suppress(OSError):
                partial.unlink(missing_ok=True)
            raise ResultsWriteError(f"cannot create the results file {self.path}: {self._failure}") from None

    def _create(self, name: str, row: tuple[int, ...], fill: float = 0.0, dtype: str = "f8") -> None:
        """An extendable dataset of rows ``row`` with its ``unit`` attribute (``UNITS``)."""
        assert self._file is not None
        # kept open: closing a dataset flushes it, and a failure there could not be caught
        self._sets[name] = dataset = self._file.create_dataset(
            name, shape=(0, *row), maxshape=(None, *row), dtype=dtype, chunks=(1024, *row), fillvalue=fill
        )
        dataset.attrs["unit"] = self._units.get(name) or UNITS.get(name) or UNITS[name.split("/")[0]]

    def _stop(self, error: BaseException) -> None:
        self._failure = hdf5_reason(error)
        abandon(self._file)

    def _saved(self) -> str:
        if not self._written:
            return "it holds no outputs"
        return f"it keeps the outputs up to t = {self._t_written:.6g} s and opens with flexmbd.read_results"

    def _error(self) -> ResultsWriteError:
        return ResultsWriteError(f"cannot write the results file {self.path}: {self._failure}; {self._saved()}")

    def _rows(self, raw: dict[str, Any], start: int) -> dict[str, np.ndarray]:
        """Rows ``start:`` of ``raw`` per dataset, ``t`` last."""
        rows: dict[str, np.ndarray] = {}
        for k, column in enumerate(self._columns):
            rows[f"sensors/{column}"] = raw["sensors"][start:, k]
        for k, sensor in enumerate(self._sensors):
            rows[f"sensor_recorded/{sensor}"] = raw["sensor_recorded"][start:, k]
        for k, joint in enumerate(self._joints):
            rows[f"reactions/{joint}"] = raw["reactions"][start:, k, :]
        for name in ENERGIES:
            rows[f"energies/{name}"] = raw[name][start:]
        rows["constraint_violation"] = raw["constraint_violation"][start:]
        for name in STEPS:
            rows[f"solver/{name}"] = raw[name][start:]
        kept = int(np.count_nonzero(raw["state_recorded"][:start]))  # the state rows of the outputs before start
        for key in self._state_widths:
            rows[f"state/{key}"] = raw[key][kept:]
        if self._state_widths:
            rows["state_recorded"] = raw["state_recorded"][start:]
        rows["t"] = raw["t"][start:]
        return rows

    def append(self, raw: dict[str, Any], first: int = 0) -> None:
        """Appends the outputs of a core results dict not yet in the file: those after the last time written. They
        are found by time, not from ``first`` (the outputs the core had handed over before), so that the outputs of
        a call stopped part-way (Ctrl-C, SIGTERM) are written by the next one; the final call gets the whole results
        (they carry ``delivered``)."""
        if self._failure:
            return
        assert self._file is not None
        start = int(np.searchsorted(raw["t"], self._t_written, side="right")) if self._written else 0
        n = len(raw["t"]) - start
        if n <= 0:
            return
        rows = self._rows(raw, start)
        t = rows.pop("t")
        states = len(rows[f"state/{STATE[0]}"]) if self._state_widths else 0
        try:
            for name, values in rows.items():
                self._put(name, values, self._states_written if name.startswith("state/") else self._written)
            self._file.flush()  # every other dataset holds the rows before t does
            self._put("t", t, self._written)
            self._file.flush()
        except WRITE_FAILURES as e:
            self._stop(e)
            raise self._error() from None
        # stored after every call, so no signal handler can run between them
        self._written, self._states_written, self._t_written = (
            self._written + n,
            self._states_written + states,
            float(t[-1]),
        )

    def _put(self, name: str, values: np.ndarray, written: int) -> None:
        """Writes ``values`` as the rows of dataset ``name`` after its first ``written``."""
        d = self._sets[name]
        d.resize(written + len(values), axis=0)
        d[written:] = values

    def close(self, status: str, message: str, stats: dict[str, Any]) -> None:
        """Closes the file and records how the run ended; ``ResultsWriteError`` if writing failed at any point, the
        file then keeping the outputs written before."""
        if self._failure:
            raise self._error()
        assert self._file is not None
        message = message or (INTERRUPTED if status == "interrupted" else "")
        try:
            # the message and statistics first, then the status that says they are there, all in SWMR mode: the
            # file on disk stays valid whenever the process stops
            for name, text in (("message", message), ("solver/stats_json", json.dumps(stats))):
                if text:
                    self._put(name, np.frombuffer(text.encode(), dtype=np.uint8), 0)
            self._file.flush()
            self._sets["status"][0] = status.encode()
            self._file.flush()
            self._file.close()
        except WRITE_FAILURES as e:
            self._failure = hdf5_reason(e)
            abandon(self._file)
            raise self._error() from None
