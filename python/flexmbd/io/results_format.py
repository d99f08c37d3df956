"""The results file's format (see ``flexmbd.io.results_file`` for its layout) and the HDF5 handling its writer and
reader share. All values SI."""

from __future__ import annotations

import contextlib
import os
import re
from collections.abc import Iterator
from pathlib import Path

import h5py

FORMAT, VERSION = "flexmbd-results", 2
STATUS_LENGTH = 32
"""The ``status`` dataset's fixed length in bytes (its longest value, ``completed_with_warnings``, has 23)."""
ENERGIES = ("kinetic", "strain", "gravity", "spring", "external_work", "dissipated", "balance")
STATE = ("q", "v", "a", "lambda")
STEPS = ("step_size", "accepted_steps", "rejected_steps")
"""The step history, datasets ``solver/<name>``, one row per output."""
UNITS = {
    "t": "s",
    "reactions": "N, N, N·m (planar), N, N, N, N·m, N·m, N·m (spatial)",
    "energies": "J",
    "sensor_recorded": "1 where the sensor was recorded, 0 where not (NaN in its columns)",
    "constraint_violation": "m (position rows), 1 (direction rows)",
    "solver/step_size": "s",
    "solver/accepted_steps": "1",
    "solver/rejected_steps": "1",
    "state/q": "m (positions), 1 (slopes), rad (angles)",
    "state/v": "m/s, 1/s, rad/s",
    "state/a": "m/s², 1/s², rad/s²",
    "state/lambda": "N for a position row, N·m for a direction or angle row",
    "state_recorded": "1 where the output kept its state (a row of state/*), 0 where not",
    "status": "text",
    "message": "UTF-8 text",
    "solver/stats_json": "UTF-8 JSON",
}
"""The ``unit`` attribute of every dataset, by name or by group (a sensor's is its column's unit); a dataset of
several columns (reactions: F_x, F_y, M_z planar; F_x, F_y, F_z, M_x, M_y, M_z spatial) lists one unit per column,
a state the units of its kinds of coordinates."""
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


def partial_path(path: Path) -> Path:
    """Where a file is written before it is complete enough to bear its name."""
    return path.with_name(path.name + ".partial")


def hdf5_reason(error: BaseException) -> str:
    """The system's reason in HDF5's multi-line message ("File too large (errno 27)"), else its first line."""
    text = str(error)
    found = re.search(r"errno = (\d+), error message = '([^']*)'", text)
    if found:
        return f"{found.group(2)} (errno {found.group(1)})"
    return text.splitlines()[0] if text else type(error).__name__


def abandon(file: h5py.File | None) -> None:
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


@contextlib.contextmanager
def written_whole(path: Path) -> Iterator[Path]:
    """A temporary path beside ``path`` to write to, renamed to ``path`` when the block ends without an error and
    removed otherwise: a file of that name is always whole, also if the process is killed while writing."""
    partial = partial_path(path)
    try:
        yield partial
        partial.replace(path)
    finally:
        partial.unlink(missing_ok=True)
