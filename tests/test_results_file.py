"""Results files: HDF5 round trip bit for bit, a model that re-runs, chunked writing, failures leave valid files."""

from __future__ import annotations

import flexmbd as fm
import h5py
import numpy as np
import pytest
from conftest import run_killed
from flexmbd.examples import seed_model


def _seed_with_stress(elements: int = 4) -> fm.Model:
    model = seed_model(elements)
    model.add_stress_sensor("sigma_e1_mid_top", "FB", 0.5 * 0.4 / elements, "top")
    model.add_reaction_sensor("clamp_reaction", "clamp")
    return model


def test_round_trip_is_bit_for_bit_and_the_model_reruns(tmp_path) -> None:
    path = tmp_path / "run.h5"
    model = _seed_with_stress()
    options = fm.SolverOptions(dt=1e-4, output_interval=1e-3)
    result = model.simulate(0.05, options, results_file=path)
    read_model, read = fm.read_results(path)
    assert read.status == "completed"
    np.testing.assert_array_equal(read.t, result.t)
    np.testing.assert_array_equal(read.q, result.q)
    np.testing.assert_array_equal(read.lam, result.lam)
    for column, values in result.sensors.items():
        np.testing.assert_array_equal(read.sensors[column], values)
    for joint, values in result.reactions.items():
        np.testing.assert_array_equal(read.reactions[joint], values)
    np.testing.assert_array_equal(read.energies.balance, result.energies.balance)
    assert read.stats == result.stats
    # the stored model is the same model: re-running it reproduces the run exactly (deterministic solver)
    rerun = read_model.simulate(0.05, options)
    np.testing.assert_array_equal(rerun.q, result.q)
    # stresses recomputed from the file's state equal the recorded sensor
    np.testing.assert_array_equal(read.fibre_stress("FB", 0.05, "top"), result.sensors["sigma_e1_mid_top"])
    with h5py.File(path) as f:
        assert f.attrs["units"] == "SI" and f.attrs["format"] == "flexmbd-results"
        units = {}
        f.visititems(lambda name, node: units.update({name: node.attrs.get("unit")}) if "shape" in dir(node) else None)
    # every dataset says its unit; a sensor's is its column's
    assert None not in units.values() and len(units) > 20
    assert (units["t"], units["sensors/sigma_e1_mid_top"], units["sensors/tip_y"]) == ("s", "Pa", "m")
    assert units["reactions/clamp"] == "N, N, N·m" and units["energies/kinetic"] == "J"


def test_a_file_written_before_the_balance_was_stored_still_reads(tmp_path) -> None:
    """Files of the same format version written before ``energies/balance`` existed hold only the six series; the
    balance is recomputed on reading, equal to what the core records (T + U + V_g + V_s − W + D, same operations)."""
    path = tmp_path / "old.h5"
    result = _seed_with_stress().simulate(0.02, fm.SolverOptions(dt=1e-4, output_interval=1e-3), results_file=path)
    with h5py.File(path, "r+") as f:
        del f["energies/balance"]
    _, read = fm.read_results(path)
    np.testing.assert_array_equal(read.energies.balance, result.energies.balance)
    np.testing.assert_array_equal(read.energies.kinetic, result.energies.kinetic)


def test_a_version_1_file_reads_its_status_and_statistics_from_attributes(tmp_path) -> None:
    """Version 1 kept how the run ended in attributes (status, message, solver/stats_json)."""
    path = tmp_path / "v1.h5"
    result = seed_model(4).simulate(0.01, fm.SolverOptions(dt=1e-4), results_file=path)
    with h5py.File(path, "r+") as f:
        f.attrs.update({"version": 1, "status": "completed", "message": ""})
        f["solver"].attrs["stats_json"] = f["solver/stats_json"][:].tobytes().decode()
        for name in ("status", "message", "solver/stats_json"):
            del f[name]
    _, read = fm.read_results(path)
    assert read.status == "completed" and read.stats == result.stats


def test_a_run_killed_as_its_results_file_closes_leaves_a_readable_file_with_its_end(tmp_path) -> None:
    """The end of a run (status, message, statistics) used to be written by reopening the closed file read-write, as
    attributes cannot change in SWMR mode; a kill then left a file HDF5 marks as open for writing without SWMR, which
    no reader opens. It is now written in SWMR mode before the file is closed: killed as it closes, the file reads
    with the run's status and statistics."""
    path = tmp_path / "results.h5"
    script = (
        "import os, signal, h5py, flexmbd as fm\n"
        "from flexmbd.examples import seed_model\n"
        "close = h5py.File.close\n"
        "def kill_on_close(self):\n"
        "    if 'results.h5' in self.filename:\n"
        "        os.kill(os.getpid(), signal.SIGKILL)\n"
        "    close(self)\n"
        "h5py.File.close = kill_on_close\n"
        f"seed_model(4).simulate(0.02, fm.SolverOptions(dt=1e-4), results_file={str(path)!r})\n"
    )
    run_killed(script)
    _, read = fm.read_results(path)
    expected = seed_model(4).simulate(0.02, fm.SolverOptions(dt=1e-4))
    assert read.status == "completed" and read.stats["steps"] == expected.stats["steps"] == 200
    np.testing.assert_array_equal(read.sensors["tip_y"], expected.sensors["tip_y"])


def test_outputs_are_written_while_the_run_goes_on(tmp_path) -> None:
    """A progress callback that opens the file during the run sees outputs already written (the core hands them
    over about every 0.2 s)."""
    path = tmp_path / "live.h5"
    seen: list[int] = []

    def look(_: float) -> None:
        with h5py.File(path, "r", swmr=True, locking=False) as f:
            seen.append(f["t"].shape[0])

    model = _seed_with_stress(256)  # a run of about a second, several hand-overs
    model.simulate(
        1.0, fm.SolverOptions(dt=1e-4, output_interval=1e-3, record_state=False), progress=look, results_file=path
    )
    assert len(seen) >= 2 and seen[-1] > 0 and seen == sorted(seen)


def test_an_interrupted_run_leaves_a_valid_file(tmp_path) -> None:
    path = tmp_path / "stopped.h5"
    calls = []

    def stop(t: float) -> None:
        calls.append(t)
        if len(calls) == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt) as info:
        _seed_with_stress(64).simulate(
            100.0, fm.SolverOptions(dt=1e-4, output_interval=1e-3), progress=stop, results_file=path
        )
    partial = info.value.results
    _, read = fm.read_results(path)
    assert read.status == "interrupted"
    assert 0 < read.t[-1] < 100.0
    np.testing.assert_array_equal(read.t, partial.t)
    np.testing.assert_array_equal(read.sensors["tip_y"], partial.sensors["tip_y"])
    with h5py.File(path) as f:  # the file says why (it used to hold an empty message)
        assert f["message"][:].tobytes().decode() == "interrupted by the user (Ctrl-C)"


def test_an_interrupt_inside_a_chunk_write_loses_no_output(tmp_path, monkeypatch) -> None:
    """Ctrl-C (or SIGTERM) arriving while a chunk was being written left that chunk in some datasets only, and the
    final write skipped it; now the final write completes it and every dataset has every output."""
    from flexmbd.io.results_writer import ResultsWriter

    path = tmp_path / "cut.h5"
    put, calls = ResultsWriter._put, []

    def put_then_interrupt(self, name, values, written):
        calls.append(name)
        if len(calls) == 40:  # part-way through the second chunk: some datasets written, t not
            raise KeyboardInterrupt
        put(self, name, values, written)

    monkeypatch.setattr(ResultsWriter, "_put", put_then_interrupt)
    with pytest.raises(KeyboardInterrupt) as info:
        _seed_with_stress(64).simulate(
            100.0, fm.SolverOptions(dt=1e-4, output_interval=1e-3), progress=lambda t: None, results_file=path
        )
    partial = info.value.results
    _, read = fm.read_results(path)
    assert read.status == "interrupted" and len(calls) > 40
    np.testing.assert_array_equal(read.t, partial.t)
    np.testing.assert_array_equal(read.q, partial.q)
    np.testing.assert_array_equal(read.reactions["clamp"], partial.reactions["clamp"])
    np.testing.assert_array_equal(read.energies.kinetic, partial.energies.kinetic)


def test_a_file_being_written_is_read_up_to_its_last_chunk(tmp_path) -> None:
    """While the run goes on, read_results gives the outputs written so far, with status "running" and a warning."""
    path = tmp_path / "live.h5"
    reads: list[fm.SimulationResult] = []

    def look(_: float) -> None:
        with pytest.warns(fm.UnfinishedRunWarning, match="did not finish"):
            reads.append(fm.read_results(path)[1])

    result = _seed_with_stress(256).simulate(
        1.0, fm.SolverOptions(dt=1e-4, output_interval=1e-3), progress=look, results_file=path
    )
    live = [r for r in reads if 0 < len(r.t) < len(result.t)]
    assert live and all(r.status == "running" for r in reads)
    for read in live:
        np.testing.assert_array_equal(read.q, result.q[: len(read.t)])


def test_sensors_csv_has_t_and_every_sensor_column(tmp_path) -> None:
    result = _seed_with_stress().simulate(0.01, fm.SolverOptions(dt=1e-4, output_interval=1e-3))
    path = tmp_path / "sensors.csv"
    result.to_csv(path)
    header, units = (row.split(",") for row in path.read_text(encoding="utf-8").splitlines()[:2])
    assert header[0] == "t" and set(header[1:]) == set(result.sensors)
    assert units[0] == "s" and units[header.index("tip_y")] == "m" and units[header.index("clamp_reaction_mz")] == "N·m"
    table = np.loadtxt(path, delimiter=",", skiprows=2)
    np.testing.assert_array_equal(table[:, 0], result.t)
    np.testing.assert_array_equal(table[:, header.index("tip_y")], result.sensors["tip_y"])


def test_a_failed_run_leaves_a_valid_file_with_the_message(tmp_path) -> None:
    """A crank driven beyond its reach (the constraints lose their solution at t = 0.4 s)."""
    model = fm.Model(gravity=(0.0, 0.0))
    model.add_rigid_body("crank", 1.0, 0.01, (0.3, 0.4))
    model.add_pin_to_ground("pivot", fm.BodyPoint("crank", (-0.3, -0.4)))
    model.add_prescribed_motion(
        "drive", "crank", x=fm.Ramp(start_time=0.0, end_time=1.0, start_value=0.3, end_value=0.8)
    )
    path = tmp_path / "failed.h5"
    with pytest.raises(fm.SolverError) as info:
        model.simulate(1.0, fm.SolverOptions(dt=1e-3, min_step=1e-5), results_file=path)
    _, read = fm.read_results(path)
    assert read.status == "failed"
    with h5py.File(path) as f:
        assert "t = " in f["message"][:].tobytes().decode()
    np.testing.assert_array_equal(read.t, info.value.results.t)
    assert 0.39 < read.t[-1] < 0.41


def test_a_model_declared_with_keywords_reads_back(tmp_path) -> None:
    """The README's model passes the material as a keyword: its declaration kept only the material's name, so the
    file could not be read back; now the model in the file is the model run."""
    model = fm.Model()
    steel = fm.Material(youngs_modulus=2.07e11, density=7957.7)
    model.add_beam("wire", [(0.0, 0.0), (0.4, 0.0)], elements=4, section=fm.circular_section(1e-3), material=steel)
    model.add_clamp("root", fm.BeamPoint("wire", 0.0))
    options = fm.SolverOptions(dt=1e-3)
    result = model.simulate(0.02, options, results_file=tmp_path / "run.h5")
    again, read = fm.read_results(tmp_path / "run.h5")
    assert again.to_spec() == model.to_spec()
    np.testing.assert_array_equal(again.simulate(0.02, options).q, result.q)
    np.testing.assert_array_equal(read.q, result.q)


def test_the_file_reads_with_h5py_alone_as_documented(tmp_path) -> None:
    """docs/api/results-file.md: t, a sensor column, the state_recorded flags and the kept states, read with h5py
    alone, are the run's."""
    model = _seed_with_stress()  # the seed has the sensor "tip" (columns tip_x, tip_y)
    options = fm.SolverOptions(dt=1e-4, output_interval=1e-3, state_interval=5e-3)
    result = model.simulate(0.05, options, results_file=tmp_path / "results.h5")
    with h5py.File(tmp_path / "results.h5", "r", swmr=True) as f:
        t = f["t"][:]
        tip_y = f["sensors/tip_y"][:]
        kept = f["state_recorded"][:] != 0
        q = f["state/q"][:]
        assert f["sensors/tip_y"].attrs["unit"] == "m" and f["status"][0].decode() == "completed"
    np.testing.assert_array_equal(t, result.t)
    np.testing.assert_array_equal(tip_y, result.sensors["tip_y"])
    np.testing.assert_array_equal(t[kept], result.state_t)
    np.testing.assert_array_equal(q, result.q)
