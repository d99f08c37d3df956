"""Time windows of a run's outputs: the outputs from t_start to t_end, for the fatigue window and the envelopes."""

from __future__ import annotations

import math

import numpy as np

WINDOW_TOLERANCE = 1e-9
"""How close [s] a window's bound must be to an output time to include it."""


def output_window(
    t: np.ndarray, t_start: float | None = None, t_end: float | None = None, error: type[Exception] = ValueError
) -> slice:
    """The outputs at times ``t`` [s] with t_start ≤ t ≤ t_end (None: the first / last output; a time within
    1e-9 s of an output counts as that output) as a slice; without bounds, every output. ``error`` (the caller's
    exception type) when a bound is not finite, the window is empty or reversed, or it holds fewer than two
    outputs."""
    if t_start is None and t_end is None:
        return slice(0, len(t))
    for name, value in (("t_start", t_start), ("t_end", t_end)):
        if value is not None and not math.isfinite(value):
            raise error(f"{name} = {value!r} s: a finite time is needed")
    first, last = float(t[0]), float(t[-1])
    low = first if t_start is None else float(t_start)
    high = last if t_end is None else float(t_end)
    if low >= high:
        raise error(f"t_start = {low:g} s must be less than t_end = {high:g} s")
    i = int(np.searchsorted(t, low - WINDOW_TOLERANCE, "left"))
    j = int(np.searchsorted(t, high + WINDOW_TOLERANCE, "right"))
    if j - i < 2:
        raise error(
            f"the window {low:g} … {high:g} s holds {j - i} output(s) of the run, which has {len(t)} from "
            f"{first:g} to {last:g} s; at least two are needed"
        )
    return slice(i, j)
