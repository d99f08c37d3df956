"""The report's motion viewer in headless Chromium, on a short run of the seed model whose states are kept less
often than its outputs (so the frames' times are ``state_t``, not ``t``): the slider redraws the beam and shows the
time of the output, the hover readout is the stress from ``result.stress_along`` at that frame and point, and Play
toggles with Pause."""

from __future__ import annotations

import math
import re
import time
from collections.abc import Iterator
from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
from conftest import readout_at, report_of_run, viewer_in_chromium
from flexmbd.examples import seed_model
from flexmbd.report import figures
from flexmbd.report.viewer import DIGITS

ELEMENTS = 4
POINTS_PER_ELEMENT = 5
FRAMES = 12
OPTIONS = fm.SolverOptions(dt=1e-3, output_interval=5e-3, state_interval=1e-2, record_state=True)


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, fm.SimulationResult]:
    """A 0.3 s run of the seed model with its report (FRAMES frames): the page and the results."""
    d = tmp_path_factory.mktemp("viewer")
    result = seed_model(ELEMENTS).simulate(0.3, OPTIONS, results_file=d / "results.h5")
    page = report_of_run(d, result, "seed", points_per_element=POINTS_PER_ELEMENT, frames=FRAMES, modes=0)
    return page, result


@pytest.fixture(scope="module")
def browser(request: pytest.FixtureRequest) -> Iterator:
    """Headless Chromium with the report loaded and the viewer in sight (``conftest.viewer_in_chromium``)."""
    yield from viewer_in_chromium(request, "--disable-gpu")


def show_frame(driver, k: int) -> tuple[str, str]:
    """Moves the slider to frame k as dragging it does; returns the beam's rim path and the shown time."""
    return tuple(
        driver.execute_script(
            """
            const slider = document.getElementById('viewer-slider');
            slider.value = arguments[0];
            slider.dispatchEvent(new Event('input'));
            return [document.querySelector('#viewer-plot path.rim').getAttribute('d'),
                    document.getElementById('viewer-time').textContent];
            """,
            k,
        )
    )


def test_the_viewer_is_inline_and_has_one_frame_per_chosen_output(browser, run: tuple) -> None:
    _, result = run
    assert len(result.state_t) < len(result.t)  # the states are thinned: the frames must use state_t
    seen = browser.execute_script(
        "return [document.querySelectorAll('script[src], link[href], iframe, object, embed').length,"
        " Number(document.getElementById('viewer-slider').max) + 1]"
    )
    assert seen == [0, len(figures.evenly_spaced_outputs(result, FRAMES))]


def test_the_slider_redraws_the_beam_and_shows_the_time_of_the_output(browser, run: tuple) -> None:
    _, result = run
    outputs = figures.evenly_spaced_outputs(result, FRAMES)
    drawn = [show_frame(browser, k) for k in range(len(outputs))]
    assert len({d for d, _ in drawn}) == len(outputs)  # every frame draws the beam elsewhere
    for (_, shown), i in zip(drawn, outputs, strict=True):
        value = re.fullmatch(r"t = (\S+) s", shown)
        assert value and float(value[1]) == float(f"{result.state_t[i]:.6g}"), shown


@pytest.mark.parametrize(("k", "point"), [(7, 2 * POINTS_PER_ELEMENT + 2), (FRAMES - 1, 3)])
def test_hovering_over_a_point_reads_its_stress_at_the_frame(browser, run: tuple, k: int, point: int) -> None:
    """The pointer on a point inside an element (not at a node, where two points coincide) reads that point's arc
    length and top-fibre stress of the frame's output, to the digits shown: half a unit of the 4th significant digit,
    and half a step of the page's data, which holds the stresses to ``DIGITS`` digits of max|σ_top|."""
    _, result = run
    show_frame(browser, k)
    x, y = browser.execute_script(
        """
        const svg = document.getElementById('viewer-plot');
        const d = svg.querySelector('path.rim').getAttribute('d');
        const [x, y] = d.split(/[ML]/).filter(Boolean)[arguments[0]].split(' ').map(Number);
        const p = new DOMPoint(x, y).matrixTransform(svg.getScreenCTM());
        return [p.x, p.y];
        """,
        point,
    )
    readout = readout_at(browser, x, y)
    match = re.fullmatch(r"FB: s = (\S+) m, σ_top = (\S+) MPa", readout)
    assert match, readout
    table = result.stress_along("FB", POINTS_PER_ELEMENT, ("top",))
    assert float(match[1]) == float(f"{table.points.arc_length[point]:.6g}")
    outputs = figures.evenly_spaced_outputs(result, FRAMES)
    expected = table.stress[outputs[k], point, 0] * figures.MPA
    shown = 0.5 * 10.0 ** (math.floor(math.log10(abs(expected))) - 3)
    data = 0.5 * 10.0 ** (math.ceil(math.log10(np.abs(table.stress[outputs]).max())) - DIGITS) * figures.MPA
    assert abs(float(match[2]) - expected) <= (shown + data) * (1 + 1e-9), readout


def test_play_runs_the_frames_and_pause_stops_them(browser) -> None:
    show_frame(browser, 0)
    play = browser.find_element("id", "viewer-play")
    slider = browser.find_element("id", "viewer-slider")
    assert play.text == "Play"
    play.click()
    assert play.text == "Pause"
    deadline = time.monotonic() + 2.0
    while slider.get_attribute("value") == "0" and time.monotonic() < deadline:
        time.sleep(0.02)
    # it moved (a slow click may yet catch it back at frame 0: the 12 frames loop every 0.3 s)
    assert slider.get_attribute("value") != "0"
    play.click()
    assert play.text == "Play"
    stopped = slider.get_attribute("value")
    time.sleep(0.2)  # more than four frames at the viewer's rate (40 per s here)
    assert slider.get_attribute("value") == stopped
