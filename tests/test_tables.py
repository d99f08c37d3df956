"""Results, stress tables and fatigue hot spots as pandas DataFrames and xarray Datasets: the same numbers as the
arrays they come from, time as the index or coordinate, every column's SI unit in the attributes."""

from __future__ import annotations

import flexmbd as fm
import numpy as np
import pytest
from flexmbd.examples import seed_model


@pytest.fixture(scope="module")
def result() -> fm.SimulationResult:
    model = seed_model(4)
    model.add_reaction_sensor("root", "clamp")
    return model.simulate(0.1, fm.SolverOptions(dt=1e-4, output_interval=1e-3))


def test_a_run_as_a_dataframe_indexed_by_time_with_units(result: fm.SimulationResult) -> None:
    frame = result.to_pandas()
    assert frame.index.name == "t" and np.array_equal(frame.index.to_numpy(), result.t)
    units = {column: unit for column, _, _, unit in result.model.assemble().sensor_columns}
    for column, values in result.sensors.items():
        assert np.array_equal(frame[column].to_numpy(), values)
        assert frame.attrs["units"][column] == units[column]
    assert np.array_equal(frame["energy_kinetic"].to_numpy(), result.energies.kinetic)
    assert np.array_equal(frame["reaction_clamp_Mz"].to_numpy(), result.reactions["clamp"][:, 2])
    assert frame.attrs["units"]["reaction_clamp_Mz"] == "N·m" and frame.attrs["units"]["energy_balance"] == "J"
    assert frame.attrs["units"]["t"] == "s" and set(frame.attrs["units"]) == {"t", *frame.columns}
    # a pandas user's first move: the outputs of a time window
    window = frame.loc[0.02:0.05]
    assert window.index[0] == pytest.approx(0.02) and window.index[-1] == pytest.approx(0.05)


def test_a_run_as_a_dataset_over_time(result: fm.SimulationResult) -> None:
    data = result.to_xarray()
    assert data["t"].attrs["units"] == "s" and np.array_equal(data["t"].to_numpy(), result.t)
    frame = result.to_pandas()
    assert set(data.data_vars) == set(frame.columns)
    for column in frame.columns:
        assert np.array_equal(data[column].to_numpy(), frame[column].to_numpy(), equal_nan=True)
        assert data[column].attrs["units"] == frame.attrs["units"][column]
    assert data.attrs["status"] == result.status
    assert float(data["root_mz"].sel(t=0.05, method="nearest")) == result.sensors["root_mz"][50]


def test_a_stress_table_over_time_points_and_fibres(result: fm.SimulationResult) -> None:
    table = result.section("FB", np.array([0.05, 0.2]))
    data = table.to_xarray()
    assert data["stress"].dims == ("t", "point", "fibre") and data["strain"].dims == ("t", "point")
    assert np.array_equal(data["stress"].to_numpy(), table.stress)
    assert np.array_equal(data["t"].to_numpy(), result.t)
    assert np.array_equal(data["arc_length"].to_numpy(), [0.05, 0.2]) and data["arc_length"].attrs["units"] == "m"
    assert data["stress"].attrs["units"] == "Pa" and data["curvature"].attrs["units"] == "1/m"
    frame = table.to_pandas()
    assert frame.index.names == ["t", "point", "fibre"] and len(frame) == table.stress.size
    assert frame.loc[(result.t[10], 1, 0), "stress"] == table.stress[10, 1, 0]
    assert frame.attrs["units"]["bending_moment"] == "N·m"


def test_section_forces_and_the_cached_stress_along_keep_the_results_writable(result: fm.SimulationResult) -> None:
    forces = result.section_forces("FB", 0.1).to_xarray()
    assert forces["shear_force"].dims == ("t", "point") and forces["shear_force"].attrs["units"] == "N"
    assert np.array_equal(
        forces["bending_moment"].to_numpy()[:, 0], result.section_forces("FB", 0.1).bending_moment[:, 0]
    )
    along = result.stress_along("FB")
    assert not along.stress.flags.writeable and result.t.flags.writeable


def test_fatigue_hot_spots_worst_first(result: fm.SimulationResult) -> None:
    beam = fm.fatigue.assess_beam(result, "FB", fm.fatigue.SNCurve.eurocode3(71e6))
    frame = beam.to_pandas()
    assert tuple(frame.iloc[0][["damage_per_repeat", "arc_length", "element", "fibre"]]) == beam.worst
    assert frame.iloc[0]["life_hours"] == beam.life_hours and frame.attrs["units"]["life_hours"] == "h"
    assert frame["damage_per_repeat"].is_monotonic_decreasing and len(frame) == len(beam.hot_spots)
    data = beam.to_xarray()
    assert np.array_equal(data["damage_per_repeat"].to_numpy(), beam.damage)
    assert float(data["damage_per_repeat"].max()) == beam.worst.damage
    assert data.attrs["window_s"] == list(beam.window)


def test_a_model_and_a_run_show_themselves_in_a_notebook(result: fm.SimulationResult) -> None:
    model_view = result.model._repr_html_()
    assert "<td>FB</td><td>0.4</td><td>4</td>" in model_view and "1 clamp, 1 weld" in model_view
    run_view = result._repr_html_()
    assert f"{len(result.t)} outputs" in run_view and "<td>status</td><td>completed</td>" in run_view
    assert f"<td>tip_y</td><td>m</td><td>{result.sensors['tip_y'].min():.6g}</td>" in run_view
