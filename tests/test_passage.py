"""A pantograph's passage along a catenary (``fm.passage``): the contact wire's stress at the droppers' clamps
against a tensioned beam's point-force moment, the passage's numbers against the sensors and states they come from,
two pantographs at a spacing, and the errors a user meets (SI units)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.cli import app
from flexmbd.post.fatigue import count_cycles, miner_damage
from flexmbd.post.passage import pantographs
from test_catenary import reference_line
from test_pantograph import PANTOGRAPH
from typer.testing import CliRunner

SPEED = 250 / 3.6
T, EI, LINE_MASS, C, SECOND_MOMENT = 20e3, 195.0, 1.35, 6.6e-3, 1.625e-9  # the reference contact wire


def test_the_static_stress_at_a_dropper_clamp_is_a_tensioned_beams_point_force_moment() -> None:
    """A dropper pulling F on the contact wire (EI w'''' − T w'' = F δ − ρAg) bends it at the clamp by
    M = F/(2λ) − EI ρAg/T, λ = √(T/EI) (the droppers 5–6.5 m apart, e^(−λ·5 m) ≈ 1e-22 apart): with 8 elements
    between droppers, 5 cm beside each clamp, the line's clamp sensors give Mc/I within 1 % at every clamp of the
    section, and N/A = T/A within 1e-4. (With 4 equal elements they give 1.9–2.2 times it, with 8 equal ones
    1.24–1.36 times: the bending decays over 1/λ = 0.1 m.)"""
    model = fm.Model()
    reference_line(model, spans=3)
    design = model.assemble().catenaries[0]
    static = model.solve_static()
    forces = {d["name"].removeprefix("line.dropper."): d["force"] for d in design["droppers"]}
    lam = math.sqrt(T / EI)
    clamps = [c for c in design["evaluation_clamps"] if c["name"].startswith("dropper")]
    assert len(clamps) == 18
    for clamp in clamps:
        top, bottom = (static.sensors[f"{clamp['sensor']}.{f}"] for f in ("top", "bottom"))
        moment = forces[clamp["name"].removeprefix("dropper ")] / (2 * lam) - EI * LINE_MASS * 9.81 / T
        assert (top - bottom) / 2 == pytest.approx(moment * C / SECOND_MOMENT, rel=0.01), clamp["name"]
        assert (top + bottom) / 2 == pytest.approx(T / 1.5e-4, rel=1e-4), clamp["name"]


@pytest.fixture(scope="module")
def two_pantographs() -> fm.SimulationResult:
    """Two reference pantographs 30 m apart at 250 km/h along four spans, the leading one from 40 m to 200 m."""
    model = fm.Model()
    reference_line(model, spans=4)
    model.add_pantograph("leading", "line.contact_wire", start=40.0, speed=SPEED, **PANTOGRAPH)
    model.add_pantograph("trailing", "line.contact_wire", start=10.0, speed=SPEED, **PANTOGRAPH)
    static = model.solve_static()
    return model.simulate(160.0 / SPEED, fm.SolverOptions(dt=5e-4, output_interval=1e-3), initial=static)


def test_two_pantographs_at_a_spacing_each_press_with_their_static_force_on_average(
    two_pantographs: fm.SimulationResult,
) -> None:
    """Over the two central spans each pantograph's mean contact force is the static force of one standing there,
    within 2 % (its springs and dampers carry no mean force), the force never pulls, and the trailing one, running
    in the leading one's waves, sees another σ. Crossing 160 m of wire, some 500 element boundaries and 27 clamps
    each, with losses of contact, Newton never failed a step (the rejections are counted)."""
    standing = fm.Model()
    reference_line(standing, spans=4)
    standing.add_pantograph("panto", "line.contact_wire", start=120.0, speed=0.0, **PANTOGRAPH)
    static_force = standing.solve_static().sensors["panto.contact_normal_force"]
    leading, trailing = (fm.passage(two_pantographs, name) for name in ("leading", "trailing"))
    for p in (leading, trailing):
        assert p.statistics.mean == pytest.approx(static_force, rel=0.02), p.pantograph
        assert p.force.min() >= 0.0
    assert abs(trailing.statistics.std / leading.statistics.std - 1) > 0.05
    assert trailing.statistics.loss_of_contact > 0
    assert two_pantographs.stats["newton_rejections"] == 0 and two_pantographs.stats["steps"] == round(
        160.0 / SPEED / 5e-4
    )


def test_a_passage_is_what_its_sensors_and_states_say(two_pantographs: fm.SimulationResult) -> None:
    """The passage's statistics are those of its contact sensor's columns over the evaluation section (spans 2–3,
    60–180 m), its clamp stresses those the states give at the clamps, in order along the wire (9 droppers a span
    and the steady arms at supports 2, 3 and 4… of the section), its uplift 0 at t = 0 and positive where the
    pantographs passed, and its fatigue Palmgren–Miner of each clamp's history counted as a repeat."""
    result = two_pantographs
    p = fm.passage(result, "leading")
    assert p.section == pytest.approx((60.0, 180.0), abs=2e-3)
    force, s = result.sensors["leading.contact_normal_force"], result.sensors["leading.contact_arc_length"]
    expected = fm.contact_force_statistics(result.t, force, s, p.section)
    assert p.statistics == expected
    assert [c.name for c in p.clamps][:2] == ["steady arm 1", "dropper 2.1"]
    assert len(p.clamps) == 2 * 9 + 3
    assert np.all(np.diff([c.arc_length for c in p.clamps]) > 0)
    for k in (0, 7, 20):
        clamp = p.clamps[k]
        from_states = result.fibre_stress("line.contact_wire", clamp.arc_length, "bottom")
        np.testing.assert_allclose(p.stress[:, k, 1], from_states, rtol=1e-9, atol=1e-3)
    assert np.all(p.uplift[0] == 0.0)
    assert np.all(p.max_uplift > 0.02)
    curve = fm.fatigue.SNCurve.basquin(400e6, -0.1)
    fatigue = p.fatigue(curve)
    clamp, fibre, damage = fatigue.worst
    k = p.clamps.index(clamp)
    history = p.stress[:, k, ("top", "bottom").index(fibre)]
    assert damage == pytest.approx(miner_damage(count_cycles(history, residue="repeat"), curve).total, rel=1e-12)
    assert fatigue.life[k].min() == pytest.approx(1 / damage)


def test_a_passage_names_what_it_lacks(two_pantographs: fm.SimulationResult) -> None:
    """Two pantographs need a name; a pantograph that is not the model's, or one on a beam that is no catenary's
    contact wire, is named with what there is; a head that has not reached the evaluation section has no
    statistics."""
    with pytest.raises(fm.ModelError, match="name the pantograph"):
        fm.passage(two_pantographs)
    with pytest.raises(fm.ModelError, match="no pantograph named 'head'"):
        fm.passage(two_pantographs, "head")
    model = fm.Model()
    reference_line(model, spans=1)
    model.add_pantograph("panto", "line.messenger", start=10.0, speed=SPEED, **PANTOGRAPH)
    run = model.simulate(0.01, fm.SolverOptions(dt=1e-3))
    with pytest.raises(fm.ModelError, match="not on a catenary's contact wire"):
        fm.passage(run)
    assert pantographs(run) == []  # the report and the studies show no passage of it
    model = fm.Model()
    reference_line(model, spans=2, evaluation_spans=[2, 2])
    model.add_pantograph("panto", "line.contact_wire", start=10.0, speed=SPEED, **PANTOGRAPH)
    early = fm.passage(model.simulate(0.05, fm.SolverOptions(dt=1e-3)))
    assert early.statistics is None and early.section == pytest.approx((60.0, 120.0), abs=1e-3)


@pytest.mark.slow
def test_the_report_of_a_pantograph_run_shows_its_passage(tmp_path: Path) -> None:
    """``flexmbd run`` of the catenary example on three spans: the report has the passage's section (statistics,
    uplift, clamps) and its four figures, and summary.json its numbers, equal to ``fm.passage`` of the results."""
    example = Path(__file__).parents[1] / "examples" / "catenary" / "catenary.toml"
    out = tmp_path / "run"
    overrides = ["catenary.line.spans=3", "catenary.line.elements_per_interval=4", "solver.t_end=1.73"]
    result = CliRunner().invoke(app, ["run", str(example), "--out", str(out), *(f"--set={o}" for o in overrides)])
    assert result.exit_code == 0, result.output
    page = (out / "report.html").read_text()
    assert "Passage of panto along line" in page and "dropper 2.9" in page
    for figure in ("contact_force", "uplift", "wave_pattern", "stress_along"):
        assert (out / "figures" / f"panto_{figure}.png").stat().st_size > 10_000
    (summary,) = json.loads((out / "summary.json").read_text())["passages"]
    _, results = fm.read_results(out / "results.h5")
    assert summary["statistics"] == vars(fm.passage(results).statistics)
