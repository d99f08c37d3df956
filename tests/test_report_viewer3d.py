"""The 3D motion viewer of a spatial model's report in headless Chromium (WebGL by SwiftShader, the software
renderer), on a short run of a wire swinging out of its plane with a bob at its tip: the page loads without console
errors, WebGL draws the tube, the slider moves the tube and the box to that frame's positions and colours the tube
by that frame's largest stress, dragging orbits the camera and the wheel zooms, and the hover readout is the stress
at the point under the pointer."""

from __future__ import annotations

import math
import re
from collections.abc import Iterator
from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
from conftest import readout_at, report_of_run, viewer_in_chromium
from flexmbd.report import figures
from flexmbd.report.viewer import PALETTE

ELEMENTS, POINTS_PER_ELEMENT, FRAMES = 4, 4, 12
WEBGL = ("--enable-unsafe-swiftshader", "--use-angle=swiftshader")  # WebGL without a GPU


def wire() -> fm.Model:
    """A 0.5 m steel wire of 4 mm pinned at one end, a 50 g bob welded to the other, pushed along z."""
    model = fm.Model(dimension=3)
    steel = fm.Material(youngs_modulus=2.1e11, density=7850.0, name="steel")
    model.add_beam("wire", [(0.0, 0.0, 0.0), (0.5, 0.0, 0.0)], ELEMENTS, fm.circular_section(0.004), steel)
    model.add_rigid_body("bob", 0.05, (1e-6, 1e-6, 1e-6), (0.5, 0.0, 0.0))
    model.add_pin_to_ground("pivot", fm.BeamPoint("wire", 0.0))
    model.add_weld("hook", fm.BeamPoint("wire", 0.5), fm.BodyPoint("bob"))
    model.add_force("push", fm.BodyPoint("bob"), (0.0, 0.0, 0.3))
    return model


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, fm.SimulationResult]:
    """A 0.05 s run with its report (FRAMES frames): the page and the results."""
    d = tmp_path_factory.mktemp("viewer3d")
    options = fm.SolverOptions(dt=1e-3, output_interval=1e-3, record_state=True)
    result = wire().simulate(0.05, options, results_file=d / "results.h5")
    page = report_of_run(d, result, "wire", points_per_element=POINTS_PER_ELEMENT, frames=FRAMES, modes=0)
    return page, result


@pytest.fixture(scope="module")
def browser(request: pytest.FixtureRequest) -> Iterator:
    """Headless Chromium with WebGL, the report loaded and the viewer in sight (``conftest.viewer_in_chromium``)."""
    yield from viewer_in_chromium(request, *WEBGL)


def show_frame(driver, k: int) -> None:
    """Moves the slider to frame k as dragging it does."""
    driver.execute_script(
        "const slider = document.getElementById('viewer-slider');"
        "slider.value = arguments[0]; slider.dispatchEvent(new Event('input'));",
        k,
    )


def tube(driver) -> tuple[np.ndarray, np.ndarray]:
    """The drawn tube's ring centres (n_points, 3) [m] (the mean of each ring's vertices) and the colours of its
    rings (n_points, 3) in three.js's linear working space."""
    position, colour, sides = driver.execute_script(
        """
        const view = document.getElementById('viewer3d').scene, geometry = view.tubes[0].geometry;
        return [Array.from(geometry.attributes.position.array), Array.from(geometry.attributes.color.array),
                view.sides];
        """
    )
    rings = np.array(position).reshape(-1, sides, 3)
    return rings.mean(axis=1), np.array(colour).reshape(-1, sides, 3)[:, 0]


def linear(srgb: np.ndarray) -> np.ndarray:
    """sRGB components in [0, 1] as linear ones (IEC 61966-2-1), the conversion three.js makes of a colour set in
    sRGB."""
    return np.where(srgb <= 0.04045, srgb / 12.92, ((srgb + 0.055) / 1.055) ** 2.4)


def palette_colour(sigma: np.ndarray, scale: float) -> np.ndarray:
    """The palette's colour (sRGB in [0, 1]) of stresses σ on the scale ±scale, linear between its samples."""
    samples = np.array([[int(c[1 + 2 * k : 3 + 2 * k], 16) for k in range(3)] for c in PALETTE]) / 255
    u = np.clip((sigma / scale + 1) / 2, 0, 1) * (len(PALETTE) - 1)
    return np.stack([np.interp(u, np.arange(len(PALETTE)), samples[:, k]) for k in range(3)], axis=-1)


def test_the_3d_viewer_loads_without_errors_and_has_one_frame_per_chosen_output(browser, run: tuple) -> None:
    _, result = run
    errors = [entry for entry in browser.get_log("browser") if entry["level"] == "SEVERE"]
    assert errors == []
    seen = browser.execute_script(
        "return [document.querySelectorAll('script[src], link[href], iframe, object, embed').length,"
        " Number(document.getElementById('viewer-slider').max) + 1,"
        " Boolean(document.getElementById('viewer3d').scene)]"
    )
    assert seen == [0, len(figures.evenly_spaced_outputs(result, FRAMES)), True]


def test_webgl_draws_the_tube_in_the_canvas(browser) -> None:
    """The canvas's pixels: most are the white background, some (the tube, box, grid and axes) are not, and some
    are the tube's red of tension at the frame of the largest stress."""
    show_frame(browser, FRAMES - 2)
    pixels = browser.execute_script(
        """
        const canvas = document.getElementById('viewer3d');
        const gl = canvas.getContext('webgl2') || canvas.getContext('webgl');
        const out = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4);
        gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, out);
        return Array.from(out);
        """
    )
    rgb = np.array(pixels).reshape(-1, 4)[:, :3].astype(int)
    background = np.all(rgb == 255, axis=1)
    assert 0.5 < background.mean() < 0.999
    reddish = (rgb[:, 0] > 120) & (rgb[:, 0] > rgb[:, 1] + 60) & (rgb[:, 0] > rgb[:, 2] + 60)
    assert reddish.sum() > 20


@pytest.mark.parametrize("k", [3, FRAMES - 1])
def test_the_slider_moves_the_tube_and_the_box_to_the_frame_and_colours_it_by_its_stress(
    browser, run: tuple, k: int
) -> None:
    """The tube's ring centres are the centre line of the frame's output (to the page's rounding, a millionth of
    the scene, and float32), the box is at the bob's centre and turned by its Euler parameters, and each ring's
    colour is the palette's at the largest stress of its point (to float32 and the rounding of the stress)."""
    _, result = run
    show_frame(browser, k)
    i = figures.evenly_spaced_outputs(result, FRAMES)[k]
    centres, colours = tube(browser)
    _, r = result.centre_line("wire", POINTS_PER_ELEMENT)
    size, scale = browser.execute_script(
        "const data = JSON.parse(document.getElementById('viewer-data').textContent); return [data.size, data.scale]"
    )
    assert np.max(np.abs(centres - r[i])) <= 1e-6 * size
    box, turn = browser.execute_script(
        "const box = document.getElementById('viewer3d').scene.boxes[0];"
        "return [box.position.toArray(), box.quaternion.toArray()];"
    )
    state = result.body("bob")[i]
    assert np.max(np.abs(np.array(box) - state[:3])) <= 1e-6 * size
    assert np.max(np.abs(np.array(turn) - state[[4, 5, 6, 3]])) <= 1e-6
    largest = result.stress_along("wire", POINTS_PER_ELEMENT, ("largest",)).stress[i, :, 0]
    assert np.max(np.abs(colours - linear(palette_colour(largest, scale)))) < 1e-4
    assert np.ptp(colours[:, 0]) > 0.1  # the stress differs along the wire: so do the colours


def camera(driver) -> tuple[np.ndarray, np.ndarray]:
    position, target = driver.execute_script(
        "const view = document.getElementById('viewer3d').scene;"
        "return [view.camera.position.toArray(), view.controls.target.toArray()];"
    )
    return np.array(position), np.array(target)


def test_dragging_orbits_the_camera_and_the_wheel_zooms(browser) -> None:
    """A drag turns the camera about its target at the same distance; the wheel brings it nearer."""
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.actions.wheel_input import ScrollOrigin

    canvas = browser.find_element("id", "viewer3d")
    before, target = camera(browser)
    ActionChains(browser).move_to_element(canvas).click_and_hold().move_by_offset(120, 40).release().perform()
    after, still = camera(browser)
    np.testing.assert_allclose(still, target, rtol=0, atol=1e-12)
    distance = np.linalg.norm(before - target)
    assert np.linalg.norm(after - before) > 0.1 * distance
    assert np.linalg.norm(after - target) == pytest.approx(distance, rel=1e-6)
    ActionChains(browser).scroll_from_origin(ScrollOrigin.from_element(canvas), 0, -300).perform()
    nearer, _ = camera(browser)
    assert np.linalg.norm(nearer - target) < 0.95 * distance


def test_hovering_over_the_tube_reads_the_largest_stress_and_its_angle(browser, run: tuple) -> None:
    """The pointer on the tube over an interior point of an element reads that point's arc length, largest stress
    (4 significant digits) and its angle round the section (whole degrees)."""
    _, result = run
    k, j = FRAMES - 1, POINTS_PER_ELEMENT + 2  # inside the second element, not at a node
    show_frame(browser, k)
    x, y = browser.execute_script(
        """
        const canvas = document.getElementById('viewer3d'), view = canvas.scene, r = view.tubes[0].userData.beam.r;
        const k = arguments[0], j = arguments[1];
        const p = new THREE.Vector3(r[k][3 * j], r[k][3 * j + 1], r[k][3 * j + 2]).project(view.camera);
        const box = canvas.getBoundingClientRect();
        return [box.left + (p.x + 1) / 2 * box.width, box.top + (1 - p.y) / 2 * box.height];
        """,
        k,
        j,
    )
    readout = readout_at(browser, x, y)
    match = re.fullmatch(r"wire: s = (\S+) m, σ_max = (\S+) MPa at φ = (\d+)°", readout)
    assert match, readout
    i = figures.evenly_spaced_outputs(result, FRAMES)[k]
    table = result.stress_along("wire", POINTS_PER_ELEMENT, ("largest",))
    assert float(match[1]) == float(f"{table.points.arc_length[j]:.6g}")
    expected = table.stress[i, j, 0] * figures.MPA
    assert abs(float(match[2]) - expected) <= 0.5 * 10.0 ** (math.floor(math.log10(abs(expected))) - 3) * 1.001
    angle = math.degrees(math.atan2(table.bending_moment_y[i, j], -table.bending_moment[i, j])) % 360
    assert min(abs(float(match[3]) - angle), 360 - abs(float(match[3]) - angle)) <= 0.51


def test_without_webgl_the_viewer_says_so(request: pytest.FixtureRequest) -> None:
    """A browser that gives the page no WebGL gets a line pointing to the GIF, not a blank canvas."""
    opened = viewer_in_chromium(request, "--disable-3d-apis")
    driver = next(opened)
    try:
        readout = driver.find_element("id", "viewer-readout").text
        assert readout == "This browser gives the page no WebGL; figures/motion.gif beside it shows the motion."
    finally:
        opened.close()
