"""Parameter studies on a local Dask cluster of two workers: a small study with one case made invalid, its table
checked against quantities recomputed from each case's own results file, a resume that runs nothing again, and the
sampling plans (full factorial, Latin hypercube) checked against their definitions."""

from __future__ import annotations

import json
from pathlib import Path

import flexmbd as fm
import numpy as np
import pandas as pd
import pytest
from flexmbd.cli import app
from flexmbd.io.model_file import ModelFileError
from flexmbd.io.results_file import read_results
from flexmbd.post.fatigue import SNCurve, assess_beam
from flexmbd.study.study import load_study
from flexmbd.study.sweep import run_study
from typer.testing import CliRunner

pytestmark = pytest.mark.slow  # processes, fuzz cases, studies or examples: the full tier

SEED_FILE = Path(__file__).resolve().parents[1] / "examples" / "seed" / "seed.toml"
MASSES = ["10 g", "20 g", "-1 g"]  # the last one is not a valid mass: that case must fail alone


def _study(tmp_path: Path, masses: list[str], body: str = "") -> Path:
    path = tmp_path / "study.toml"
    values = ", ".join(f'"{m}"' for m in masses)
    path.write_text(
        f'[study]\nmodel = "{SEED_FILE}"\n\n[parameters]\n"rigid_body.RB.mass" = [{values}]\n"solver.t_end" = [0.25]\n'
        '"report.times" = [[0.1]]\n\n'
        '[collect]\ndeflection = ["tip"]\nsensors = [{ column = "tip_y", statistics = ["min", "final"] }]\n'
        'fatigue = { beam = "FB", sn = "eurocode3:160e6" }\n' + body
    )
    return path


@pytest.fixture(scope="module")
def swept(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("study")
    study = load_study(_study(tmp, MASSES))
    out = tmp / "out"
    return study, out, run_study(study, out, workers=2)


def test_every_case_has_a_row_and_the_invalid_one_fails_alone(swept):
    study, out, outcome = swept
    table = pd.read_parquet(out / "results.parquet")
    assert list(table["case"]) == [c.name for c in study.cases] and outcome.ran == 3
    assert list(table["status"]) == ["completed", "completed", "invalid"]
    assert "rigid_body.RB.mass" in table["error"].iloc[2] and "it must be a finite number > 0" in table["error"].iloc[2]
    assert table["rigid_body.RB.mass"].tolist() == pytest.approx([0.01, 0.02, -0.001])  # SI
    text, numbers = pd.read_csv(out / "results.csv", keep_default_na=False), pd.read_csv(out / "results.csv")
    assert list(text.columns) == list(table.columns)
    for column in ("case", "status", "error"):
        assert text[column].tolist() == table[column].fillna("").tolist(), column
    for column in ("rigid_body.RB.mass", "max_stress", "damage_per_repeat"):
        np.testing.assert_array_equal(numbers[column], table[column].astype(float))
    for case in study.cases:  # a row file is written last, for an ended case, with the case's overrides digest
        assert json.loads((out / "cases" / case.name / "row.json").read_text())["key"] == case.key


def test_collected_values_equal_those_recomputed_from_each_case_file(swept):
    _, out, outcome = swept
    for _, row in outcome.table[outcome.table["status"] == "completed"].iterrows():
        _, result = read_results(out / "cases" / row["case"] / "results.h5")
        peak = result.max_stress()
        assert peak is not None and row["max_stress"] == peak.abs_stress and row["max_stress_time"] == peak.time
        x, y = result.sensors["tip_x"], result.sensors["tip_y"]
        assert row["tip_max_deflection"] == pytest.approx(np.max(np.hypot(x - x[0], y - y[0])), rel=1e-15)
        assert row["tip_y_min"] == y.min() and row["tip_y_final"] == y[-1]
        fatigue = assess_beam(result, "FB", SNCurve.eurocode3(160e6))  # the hot spots, ranked
        for k, (damage, s, _, fibre) in enumerate(fatigue.hot_spots[:3], 1):
            spot = (row[f"hot_spot_{k}_damage"], row[f"hot_spot_{k}_arc_length"], row[f"hot_spot_{k}_fibre"])
            assert spot == (damage, s, fibre)
        assert row["damage_per_repeat"] == row["hot_spot_1_damage"] == fatigue.worst.damage > row["hot_spot_3_damage"]
        assert result.t[-1] == pytest.approx(0.25)
    heavy, light = outcome.table["max_stress"].iloc[1], outcome.table["max_stress"].iloc[0]
    assert heavy > light  # a heavier tip body bends the wire more


def test_figures_for_the_study(swept):
    _, out, _ = swept
    assert (out / "figures" / "response_max_stress.png").stat().st_size > 5000
    assert (out / "figures" / "sensitivity.png").stat().st_size > 5000
    rho = pd.read_csv(out / "figures" / "sensitivity.csv", index_col=0)
    # two completed cases ordered the same way by mass and by stress: rank correlation exactly 1
    assert rho.loc["rigid_body.RB.mass", "max_stress"] == pytest.approx(1.0)


def test_running_again_resumes_and_skips_ended_cases(swept, tmp_path):
    study, out, _ = swept
    stamps = {p: p.stat().st_mtime_ns for p in (out / "cases").glob("*/row.json")}
    again = run_study(study, out, workers=2)
    assert (again.ran, again.reused) == (0, 3)
    assert {p: p.stat().st_mtime_ns for p in (out / "cases").glob("*/row.json")} == stamps
    # a study with one more value runs just the new case (the others keep their overrides and their rows)
    bigger = load_study(_study(out.parent, [*MASSES[:2], "30 g", MASSES[2]]))
    grown = run_study(bigger, out, workers=2)
    assert grown.ran == 2  # the new value, and the invalid case, whose name now belongs to other overrides
    assert list(grown.table["status"]) == ["completed", "completed", "completed", "invalid"]


def test_the_command_exits_1_when_a_case_failed_and_2_for_a_bad_study(tmp_path):
    runner = CliRunner()
    study = _study(tmp_path, ["-1 g"])
    result = runner.invoke(app, ["sweep", str(study), "--out", str(tmp_path / "o"), "--workers", "1"])
    assert result.exit_code == 1 and "case_0" in result.stderr
    bad = tmp_path / "bad.toml"
    bad.write_text('[study]\nmodel = "missing.toml"\n[parameters]\n"beam.elements" = [2]\n')
    result = runner.invoke(app, ["sweep", str(bad), "--out", str(tmp_path / "o2")])
    assert result.exit_code == 2 and "missing.toml" in result.stderr


def test_grid_is_the_full_factorial(tmp_path):
    path = tmp_path / "grid.toml"
    path.write_text(
        f'[study]\nmodel = "{SEED_FILE}"\n[parameters]\n"beam.elements" = {{ from = 2, to = 8, count = 4 }}\n'
        '"rigid_body.RB.mass" = { from = "10 g", to = "30 g", count = 3 }\n'
    )
    cases = load_study(path).cases
    assert len(cases) == 12
    assert sorted({c.values["beam.elements"] for c in cases}) == [2, 4, 6, 8]
    assert sorted({c.values["rigid_body.RB.mass"] for c in cases}) == pytest.approx([0.01, 0.02, 0.03])
    assert len({c.overrides for c in cases}) == 12


def test_latin_hypercube_puts_one_sample_in_every_stratum(tmp_path):
    path = tmp_path / "lhs.toml"
    n = 20
    path.write_text(
        f'[study]\nmodel = "{SEED_FILE}"\nsampling = "latin_hypercube"\nsamples = {n}\nseed = 7\n[parameters]\n'
        '"rigid_body.RB.mass" = { from = "10 g", to = "30 g" }\n"rigid_body.RB.inertia" = { from = 1e-6, to = 3e-6 }\n'
    )
    cases = load_study(path).cases
    assert len(cases) == n and cases == load_study(path).cases  # reproducible with the seed
    for key, lo, hi in (("rigid_body.RB.mass", 0.01, 0.03), ("rigid_body.RB.inertia", 1e-6, 3e-6)):
        strata = np.floor((np.array([c.values[key] for c in cases]) - lo) / (hi - lo) * n).astype(int)
        assert sorted(strata) == list(range(n)), key


def test_an_existing_cluster_is_used_by_its_address(tmp_path):
    """``scheduler=ADDRESS`` submits to a cluster that already runs (here a local one started by the test)."""
    from dask.distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        study = load_study(_study(tmp_path, ["20 g"]))
        outcome = run_study(study, tmp_path / "out", scheduler=cluster.scheduler_address)
        assert outcome.ran == 1 and list(outcome.table["status"]) == ["completed"]
        assert any("run_case" in str(name) for name in cluster.scheduler.task_prefixes)  # it ran on this cluster


def test_an_interrupted_study_keeps_the_table_of_ended_cases(tmp_path):
    """Ctrl-C (here raised from the progress callback after the first case ends) leaves a table of the ended cases,
    including any that ended while the cluster closed (its row file is there); the same call then resumes."""
    study = load_study(_study(tmp_path, ["10 g", "20 g", "30 g"]))

    def interrupt(_ended: int, _total: int, row: dict | None) -> None:
        if row is not None:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_study(study, tmp_path / "out", workers=1, progress=interrupt)
    table = pd.read_parquet(tmp_path / "out" / "results.parquet")
    ended = sorted(p.parent.name for p in (tmp_path / "out" / "cases").glob("*/row.json"))
    assert list(table["case"]) == ended and 1 <= len(ended) < 3 and set(table["status"]) == {"completed"}
    resumed = run_study(study, tmp_path / "out", workers=1)
    assert resumed.reused >= 1 and resumed.ran + resumed.reused == 3
    assert list(resumed.table["status"]) == ["completed"] * 3


def test_a_case_running_elsewhere_is_waited_for_not_run_twice(tmp_path):
    """Two runs of one case (a sweep started again while a killed one's task still ran on a cluster) wrote the same
    results file at once; now the second waits for the first's lock and takes the row it wrote."""
    import fcntl
    import threading

    from flexmbd.study.sweep import LOCK_FILE, ROW_FILE, run_case

    study = load_study(_study(tmp_path, ["20 g"]))
    (case,) = study.cases
    directory = tmp_path / "out" / "cases" / case.name
    directory.mkdir(parents=True)
    rows: list[dict] = []
    with open(directory / LOCK_FILE, "w") as held:
        fcntl.flock(held, fcntl.LOCK_EX)  # the other run holds the case
        waiting = threading.Thread(
            target=lambda: rows.append(run_case(str(study.model_path), case, str(directory), study.tables.collect))
        )
        waiting.start()
        waiting.join(1.0)
        assert waiting.is_alive() and not (directory / "results.h5").exists()
        other = {"case": case.name, "key": case.key, "status": "completed", "error": "", "wall_time": 1.0}
        (directory / ROW_FILE).write_text(json.dumps(other))  # the other run ends
    waiting.join(60)
    assert rows == [other] and not (directory / "results.h5").exists()


def test_a_study_file_with_a_number_too_long_for_python_is_a_clear_error(tmp_path):
    """A 5000-digit integer in a study file escaped as a ValueError ("internal error") from flexmbd sweep."""
    study = tmp_path / "study.toml"
    study.write_text(f"[study]\nmodel = 'x.toml'\n\n[parameters]\n'beam.elements' = [{'9' * 5000}]\n")
    result = CliRunner().invoke(app, ["sweep", str(study), "--out", str(tmp_path / "out")])
    assert result.exit_code == 2, result.output
    assert "study.toml" in result.output and "more than 4300 digits" in result.output and "line 5" in result.output


def test_a_list_study_takes_each_parameters_kth_value_in_case_k(tmp_path):
    """``sampling = "list"`` pairs the parameters' values (a speed with the end time that goes with it); lists of
    different lengths, or a range, are named."""
    path = tmp_path / "list.toml"
    path.write_text(
        f'[study]\nmodel = "{SEED_FILE}"\nsampling = "list"\n[parameters]\n'
        '"rigid_body.RB.mass" = ["10 g", "20 g", "30 g"]\n"solver.t_end" = [0.1, 0.2, 0.3]\n'
    )
    cases = load_study(path).cases
    assert [c.values["rigid_body.RB.mass"] for c in cases] == pytest.approx([0.01, 0.02, 0.03])
    assert [c.values["solver.t_end"] for c in cases] == [0.1, 0.2, 0.3]
    path.write_text(path.read_text().replace("[0.1, 0.2, 0.3]", "[0.1, 0.2]"))
    with pytest.raises(ModelFileError, match="all of one length") as e:
        load_study(path)
    assert e.value.field == "parameters.solver.t_end"


CATENARY_FILE = Path(__file__).resolve().parents[1] / "examples" / "catenary" / "catenary.toml"


def test_a_speed_study_collects_each_pantographs_statistics(tmp_path):
    """The catenary example on three spans at 200 and 300 km/h, the head from 30 m to 130 m: each row's
    statistics and uplift are those of ``fm.passage`` on the case's own results file, and one figure draws them
    against the speed."""
    path = tmp_path / "speeds.toml"
    path.write_text(
        f'[study]\nmodel = "{CATENARY_FILE}"\nsampling = "list"\n[parameters]\n'
        '"pantograph.panto.speed" = ["200 km/h", "300 km/h"]\n"solver.t_end" = ["1.8 s", "1.2 s"]\n'
        '"catenary.line.spans" = [3, 3]\n[collect]\nmax_stress = false\npassages = true\n'
    )
    table = run_study(load_study(path), tmp_path / "out", workers=2).table
    assert list(table["status"]) == ["completed", "completed"]
    for _, row in table.iterrows():
        _, result = read_results(tmp_path / "out" / "cases" / row["case"] / "results.h5")
        passage = fm.passage(result)
        assert passage.statistics is not None
        for key, value in vars(passage.statistics).items():
            assert row[f"panto_{key}"] == pytest.approx(value, rel=1e-12), key
        assert row["panto_max_uplift"] == pytest.approx(passage.max_uplift.max(), rel=1e-12)
    assert (tmp_path / "out" / "figures" / "passage_panto.png").is_file()
