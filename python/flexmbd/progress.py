"""Progress bars of simulations, in a terminal and in Jupyter (rich renders them there; live updates need
ipywidgets): one bar per simulation that takes longer than ``after`` seconds of wall time, with the simulated time
[s], the rate (simulated s per wall s) and the time remaining."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager

from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn


class ProgressBars:
    """Calling it with a label and the end time t_end [s] gives the ``progress(t)`` callback of one simulation; the
    bars show while ``shown()`` is entered."""

    def __init__(self, console: Console | None = None, after: float = 1.0) -> None:
        self._progress = Progress(
            TextColumn("{task.description}"),
            BarColumn(),
            TextColumn("t = {task.completed:.3f} / {task.total:.3f} s"),
            TextColumn("{task.fields[rate]}"),
            TimeRemainingColumn(),
            console=console or Console(stderr=True),
        )
        self._after = after
        self._started = False

    def __call__(self, label: str, t_end: float) -> Callable[[float], None]:
        start = time.perf_counter()
        task = None

        def update(t: float) -> None:
            nonlocal task
            elapsed = time.perf_counter() - start
            if task is None:
                if elapsed < self._after:
                    return
                if not self._started:
                    self._progress.start()
                    self._started = True
                task = self._progress.add_task(label, total=t_end, rate="")
            self._progress.update(task, completed=t, rate=f"{t / max(elapsed, 1e-9):.3g} s/s")

        return update

    @contextmanager
    def shown(self) -> Iterator[ProgressBars]:
        try:
            yield self
        finally:
            if self._started:
                self._progress.stop()
