"""Shared model builders and independent reference computations for the truth tests.

Every reference used by the tests comes from closed-form mechanics (elastica, circular arc, elliptic integral,
Euler–Bernoulli characteristic equation, Newton–Euler balance) or from published benchmark values; nothing here is
taken from flexmbd's own output.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import signal
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import flexmbd as fm
import numpy as np
import pytest
import reliability
from flexmbd.examples import SEED_AREA, SEED_SECOND_MOMENT
from flexmbd.report.gallery import example_figures
from hypothesis import HealthCheck, settings
from scipy.optimize import brentq

# Property-based tests: fixed seed (derandomized), no example database, bounded example counts set per test.
settings.register_profile(
    "flexmbd",
    derandomize=True,
    database=None,
    deadline=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
settings.load_profile("flexmbd")


def run_killed(script: str) -> None:
    """Runs the Python ``script`` in a process of its own, which must end killed by SIGKILL (as it arranges)."""
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, timeout=120)
    assert done.returncode == -signal.SIGKILL, done.stderr


def keep_for_gallery(result: fm.SimulationResult, name: str) -> None:
    """With ``FLEXMBD_GALLERY`` set (by ``.ci/run``), the documentation gallery's figures of the model-file example
    ``name`` from this test's run of it as the file is written, so that the site does not run it again."""
    if os.environ.get("FLEXMBD_GALLERY"):
        kept = Path(os.environ["FLEXMBD_GALLERY"])
        kept.mkdir(parents=True, exist_ok=True)
        example_figures(result, kept, name)


CHROMIUM, CHROMEDRIVER = "/usr/bin/chromium", "/usr/bin/chromedriver"


def report_of_run(directory: Path, result: fm.SimulationResult, title: str, **report: Any) -> Path:
    """The report of a completed run written to ``directory`` (its results file there): a ``run.json`` as the job
    runner writes it, with the ``report`` settings given (the others their defaults), then ``write_report``."""
    from flexmbd.report.report import write_report

    run = {"format": "flexmbd-run", "version": 1, "title": title, "status": "completed", "message": ""}
    run |= {"wall_time": 1.0, "t_end": float(result.t[-1]), "report": report}
    (directory / "run.json").write_text(json.dumps(run))
    return write_report(directory)


def viewer_in_chromium(request: pytest.FixtureRequest, *arguments: str) -> Iterator[Any]:
    """Headless Chromium (with the extra command-line ``arguments``) with the page of the test module's ``run``
    fixture loaded and its motion viewer in sight, the browser's console log kept; Chromium is checked for before
    the run is made, and the test skipped without it."""
    missing = [program for program in (CHROMIUM, CHROMEDRIVER) if shutil.which(program) is None]
    if missing:
        pytest.skip(f"{' and '.join(missing)} missing (install the Debian packages chromium and chromium-driver)")
    page, _ = request.getfixturevalue("run")
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for argument in ("--headless=new", "--no-sandbox", "--window-size=1200,900", *arguments):
        options.add_argument(argument)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    try:
        driver.get(page.resolve().as_uri())
        driver.execute_script("document.getElementById('motion-viewer').scrollIntoView({block: 'start'})")
        yield driver
    finally:
        driver.quit()


def readout_at(driver: Any, x: float, y: float) -> str:
    """The viewer's hover readout with the pointer at the page's (x, y) [CSS px]."""
    from selenium.webdriver.common.actions.action_builder import ActionBuilder

    actions = ActionBuilder(driver)
    actions.pointer_action.move_to_location(round(x), round(y))
    actions.perform()
    return str(driver.find_element("id", "viewer-readout").text)


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption(
        "--reliability-ledger",
        metavar="PATH",
        help="after a full, passing run, write the reliability ledger (docs/reliability.md) to PATH",
    )


def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    """After a full, passing run asked for with ``--reliability-ledger PATH``, the ledger of what the reliability
    tests tallied is written there (the published one: ``pytest --reliability-ledger docs/reliability.md``)."""
    config = session.config
    ledger = config.getoption("--reliability-ledger")
    whole_suite = [Path(a).resolve() for a in config.args] == [Path(__file__).resolve().parent]
    full = whole_suite and not config.option.keyword and not config.option.markexpr
    if ledger and exitstatus == 0 and reliability.LEDGER and full:
        reliability.write_document(Path(ledger))


G = 9.81  # m/s²

# Seed case (SPEC §4): wire clamped at x = 0 with a rigid body welded at its free end.
SEED_LENGTH = 0.4  # m
SEED_E = 2.07e11  # Pa
SEED_BEAM_MASS = 0.0025  # kg
SEED_TIP_MASS = 0.02  # kg
SEED_TIP_INERTIA = 1.58e-6  # kg·m²

# Newton settings tight enough that the iteration error is far below any discretisation error being measured.
TIGHT_NEWTON = fm.NewtonSettings(relative_tolerance=1e-12, absolute_tolerance=1e-14, constraint_tolerance=1e-13)
TIGHT_FULL_NEWTON = fm.NewtonSettings(
    relative_tolerance=1e-12, absolute_tolerance=1e-14, constraint_tolerance=1e-13, modified=False
)


def report(name: str, **values: float | np.ndarray) -> None:
    """Prints measured quantities, numbers or arrays (visible with ``pytest -s``)."""
    text = ", ".join(
        f"{k} = {v:.6g}" if np.ndim(v) == 0 else f"{k} = {np.array2string(np.asarray(v), precision=4)}"
        for k, v in values.items()
    )
    print(f"\n[{name}] {text}")


def energy_drift(result: fm.SimulationResult) -> float:
    """Signed largest drift E − E(0) of the energy balance over the largest energy exchanged, recomputed from the
    recorded energies (0 within round-off)."""
    e = result.energies
    exchanged = np.concatenate(
        [
            e.kinetic,
            np.abs(e.strain),
            np.abs(e.spring),
            np.abs(e.gravity - e.gravity[0]),
            np.abs(e.external_work),
            e.dissipated,
        ]
    )
    scale = float(exchanged.max())
    drift = e.balance - e.balance[0]
    worst = float(drift[np.argmax(np.abs(drift))])
    floor = 1e-9 * float(np.max(np.abs(e.kinetic) + np.abs(e.strain) + np.abs(e.gravity) + np.abs(e.spring))) + 1e-12
    return 0.0 if abs(worst) <= floor or scale == 0.0 else worst / scale


def accepted_energy_drift(drift: float, rho_inf: float) -> bool:
    """The documented rule (docs/engine.md): a gain, or a loss without numerical damping, up to 1 % of the energy
    exchanged; a loss up to 2 % with numerical damping (ρ∞ < 1)."""
    return -drift <= (0.02 if rho_inf < 1.0 else 0.01) and drift <= 0.01


# --- builders -------------------------------------------------------------------------------------------------
def steel(density: float = 7850.0, youngs_modulus: float = 2.07e11) -> fm.Material:
    return fm.Material(youngs_modulus=youngs_modulus, density=density, name="steel")


def cantilever(
    length: float,
    elements: int,
    section: fm.Section,
    material: fm.Material,
    *,
    gravity: tuple[float, float] = (0.0, 0.0),
    damping_beta: float = 0.0,
    axial_points: int = 3,
) -> fm.Model:
    """Straight beam 'beam' along +x from the origin, clamped at s = 0 (joint 'clamp')."""
    model = fm.Model(gravity=gravity)
    model.add_beam(
        "beam",
        [(0.0, 0.0), (length, 0.0)],
        elements,
        section,
        material,
        damping_beta=damping_beta,
        axial_points=axial_points,
    )
    model.add_clamp("clamp", fm.BeamPoint("beam", 0.0))
    return model


def seed_section() -> fm.Section:
    return fm.Section(SEED_AREA, SEED_SECOND_MOMENT, 0.5e-3, -0.5e-3)


def seed_like(
    elements: int,
    *,
    tip_body: bool = True,
    mass_scale: float = 1.0,
    damping_beta: float = 0.0,
    gravity: float = G,
) -> fm.Model:
    """The seed cantilever built by hand so that it can be varied: without the tip body, with damping, or with all
    masses divided by ``mass_scale`` (then pass gravity·mass_scale to keep the weights, hence the statics, equal)."""
    model = fm.Model(gravity=(0.0, -gravity))
    density = SEED_BEAM_MASS / (SEED_AREA * SEED_LENGTH) / mass_scale
    model.add_beam(
        "FB",
        [(0.0, 0.0), (SEED_LENGTH, 0.0)],
        elements,
        seed_section(),
        steel(density, SEED_E),
        damping_beta=damping_beta,
    )
    model.add_clamp("clamp", fm.BeamPoint("FB", 0.0))
    if tip_body:
        model.add_rigid_body("RB", SEED_TIP_MASS / mass_scale, SEED_TIP_INERTIA / mass_scale, (SEED_LENGTH, 0.0))
        model.add_weld("weld", fm.BeamPoint("FB", SEED_LENGTH), fm.BodyPoint("RB"))
    return model


# Rigid pendulum: bob of mass m, inertia J about its centre of mass, pivot at distance a from the centre of mass.
PENDULUM_MASS = 2.0  # kg
PENDULUM_INERTIA = 0.05  # kg·m²
PENDULUM_ARM = 0.5  # m
PENDULUM_PIVOT_INERTIA = PENDULUM_INERTIA + PENDULUM_MASS * PENDULUM_ARM**2


def rigid_pendulum(theta0: float, *, gravity: float = G) -> fm.Model:
    """Bob 'bob' pinned (joint 'pin', bob first) to the ground at the origin, at rest at angle θ0 from the downward
    vertical (θ counter-clockwise, equal to the body angle)."""
    a = PENDULUM_ARM
    model = fm.Model(gravity=(0.0, -gravity))
    model.add_rigid_body(
        "bob", PENDULUM_MASS, PENDULUM_INERTIA, (a * math.sin(theta0), -a * math.cos(theta0)), angle=theta0
    )
    model.add_revolute("pin", fm.BodyPoint("bob", (0.0, a)), fm.Ground((0.0, 0.0)))
    return model


def pendulum_reaction(theta: np.ndarray, theta0: float, gravity: float = G) -> np.ndarray:
    """Exact force (Fx, Fy) of the pivot on the bob of the rigid pendulum released at rest at θ0, as a function of
    the current angle: R = m a_c − m g, with ω² from energy conservation and α from the equation of motion."""
    m, a, ip = PENDULUM_MASS, PENDULUM_ARM, PENDULUM_PIVOT_INERTIA
    omega2 = 2.0 * m * gravity * a * (np.cos(theta) - math.cos(theta0)) / ip
    alpha = -m * gravity * a * np.sin(theta) / ip
    # centre of mass at a (sin θ, −cos θ)
    ax = a * alpha * np.cos(theta) - a * omega2 * np.sin(theta)
    ay = a * alpha * np.sin(theta) + a * omega2 * np.cos(theta)
    return np.column_stack([m * ax, m * ay + m * gravity])


# --- beam kinematics (cubic Hermite element of SPEC §2.1) -------------------------------------------------------
def hermite_integrals(length: float, points: int = 4) -> tuple[np.ndarray, np.ndarray]:
    """For one element of length l: ∫ S_i dx (4,) and ∫ S_i S_j dx (4, 4) for the scalar shape functions
    S1..S4, by Gauss–Legendre quadrature (4 points are exact for the degree-6 products)."""
    xg, wg = np.polynomial.legendre.leggauss(points)
    xi = 0.5 * (xg + 1.0)
    w = 0.5 * wg * length
    s = np.array(
        [
            1 - 3 * xi**2 + 2 * xi**3,
            length * (xi - 2 * xi**2 + xi**3),
            3 * xi**2 - 2 * xi**3,
            length * (-(xi**2) + xi**3),
        ]
    )
    return s @ w, (s * w) @ s.T


def element_blocks(nodes: np.ndarray) -> np.ndarray:
    """(..., n_nodes, 4) nodal arrays → (..., n_elements, 4, 2): per element [r_A, r'_A, r_B, r'_B]."""
    a = nodes[..., :-1, :]
    b = nodes[..., 1:, :]
    return np.stack([a[..., 0:2], a[..., 2:4], b[..., 0:2], b[..., 2:4]], axis=-2)


def segment_nodes(model: fm.Model, coordinates: np.ndarray, beam: str, segment: int) -> np.ndarray:
    """Nodes (n, 4) of segment ``segment`` of a beam (its own nodes: a corner's node belongs to both segments)."""
    dofs = model.assemble().node_dofs(beam, distinct=False)
    first = sum(n + 1 for _, _, n in model.beams[beam].segments[:segment])
    elements = model.beams[beam].segments[segment][2]
    return np.asarray(coordinates)[..., dofs[first : first + elements + 1, None] + np.arange(4)]


# --- linear vibration of a clamped–free Euler–Bernoulli beam with a tip body --------------------------------------
def clamped_free_frequencies(
    n_modes: int,
    *,
    length: float,
    bending_stiffness: float,
    mass_per_length: float,
    tip_mass: float = 0.0,
    tip_inertia: float = 0.0,
) -> list[float]:
    """Natural frequencies [Hz] from the characteristic equation. With w = c1 (cosh − cos)(kx) + c2 (sinh − sin)(kx)
    (clamped at x = 0) the tip conditions EI w'' = J ω² w' and EI w''' = −M ω² w, with ω² = EI k⁴/(ρA), become
    f'' − j β³ f' = 0 and f''' + μ β f = 0 (μ = M/(ρA L), j = J/(ρA L³), β = kL); their 2×2 determinant vanishes."""
    mu = tip_mass / (mass_per_length * length)
    j = tip_inertia / (mass_per_length * length**3)

    def det(b: float) -> float:
        ch, sh, c, s = math.cosh(b), math.sinh(b), math.cos(b), math.sin(b)
        f0, f1, f2, f3 = (ch - c, sh - s), (sh + s, ch - c), (ch + c, sh + s), (sh - s, ch + c)
        r1 = [f2[i] - j * b**3 * f1[i] for i in range(2)]
        r2 = [f3[i] + mu * b * f0[i] for i in range(2)]
        return (r1[0] * r2[1] - r1[1] * r2[0]) / ch**2

    roots: list[float] = []
    grid = np.linspace(0.05, 4.0 * n_modes + 4.0, 4000 * n_modes)
    values = [det(b) for b in grid]
    for b0, b1, v0, v1 in zip(grid[:-1], grid[1:], values[:-1], values[1:], strict=True):
        if v0 * v1 < 0.0:
            roots.append(brentq(det, b0, b1, xtol=1e-15, rtol=1e-15))
            if len(roots) == n_modes:
                break
    return [b**2 / length**2 * math.sqrt(bending_stiffness / mass_per_length) / (2.0 * math.pi) for b in roots]


@pytest.fixture(scope="session")
def seed_run() -> tuple[fm.Model, fm.SimulationResult]:
    """The seed example over 0.3 s with the default solver options, output at every step."""
    from flexmbd.examples import seed_model

    model = seed_model(8)
    return model, model.simulate(0.3, fm.SolverOptions())
