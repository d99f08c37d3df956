"""Sizes that cannot fit are refused before anything is allocated, with the estimate in the message."""

from __future__ import annotations

import resource
import time

import flexmbd as fm
import pytest
from reliability import tally

STEEL = fm.Material(youngs_modulus=2.07e11, density=7850.0)


def _peak_rss() -> int:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KiB on Linux


def test_a_hundred_million_elements_are_refused_before_allocation() -> None:
    """A beam of 10⁸ elements (about 600 GB) was built node by node until the machine ran out of memory."""
    before, start = _peak_rss(), time.perf_counter()
    with pytest.raises(fm.ModelError, match=r"'wire'.*'elements'.*100000000 elements.*GiB of memory, more than"):
        fm.Model().add_beam("wire", [(0.0, 0.0), (1.0, 0.0)], 10**8, fm.circular_section(1e-3), STEEL)
    assert time.perf_counter() - start < 1.0 and _peak_rss() - before < 10_000
    tally("sizes: 10⁸ elements", "refused before allocation", "Model.add_beam with 10⁸ elements")


def test_an_output_request_of_petabytes_is_refused_before_the_run() -> None:
    """10¹² outputs (a 10⁶ s run at dt = 1 µs, every step kept) would fill the memory long after the run started
    (its states are thinned to 256 MiB, but its sensors, reactions and energies alone take 218 TiB)."""
    model = fm.Model()
    model.add_beam("wire", [(0.0, 0.0), (1.0, 0.0)], 4, fm.circular_section(1e-3), STEEL)
    model.add_clamp("clamp", fm.BeamPoint("wire", 0.0))
    start = time.perf_counter()
    with pytest.raises(fm.OptionsError, match=r"'output_interval'.*outputs of \d+ values would need about [\d.]+ TiB"):
        model.simulate(1e6, fm.SolverOptions(dt=1e-6))
    assert time.perf_counter() - start < 1.0
    # the same run with outputs every second fits
    assert model.simulate(2e-3, fm.SolverOptions(dt=1e-3, output_interval=1.0)).t[-1] == pytest.approx(2e-3)
    tally("sizes: 10¹² outputs", "refused before the run", "Model.simulate asking for 1 PiB of outputs")
