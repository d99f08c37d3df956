"""Results as pandas DataFrames and xarray Datasets: time as the index or coordinate ``t`` [s], every column or
variable with its SI unit (``DataFrame.attrs["units"]`` maps column → unit; an xarray variable's ``attrs["units"]``).

Column names: a sensor column keeps its name (``tip_x``; NaN at the outputs where a sensor with an
``output_interval`` of its own was not recorded); the energies are ``energy_<kind>`` [J]; a joint's
reaction is ``reaction_<joint>_Fx``, ``_Fy`` [N] and ``_Mz`` [N·m] (spatial: ``_Fx``, ``_Fy``, ``_Fz``, ``_Mx``,
``_My``, ``_Mz``); ``constraint_violation`` is max |Φ| (m for
position rows, 1 for direction rows); ``step_size`` [s], ``accepted_steps`` and ``rejected_steps`` are the step
history. Units as in the results file (``flexmbd.io.results_format.UNITS``); "–" marks a ratio, "1" a count.
pandas and xarray are imported when first used.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from flexmbd.io.results_format import STEPS, UNITS

if TYPE_CHECKING:
    import pandas as pd
    import xarray as xr

    from flexmbd.post.fatigue import BeamFatigue
    from flexmbd.post.results import SimulationResult
    from flexmbd.post.stress import SectionForceTable, SectionTable

#: the unit of a dimensionless ratio (as a strain sensor's column); "1" is that of a count
RATIO = "–"
#: the units of the section quantities
SECTION_UNITS = {
    "strain": RATIO,
    "curvature": "1/m",
    "axial_force": "N",
    "shear_force": "N",
    "bending_moment": "N·m",
    "curvature_y": "1/m",
    "shear_force_z": "N",
    "bending_moment_y": "N·m",
    "torque": "N·m",
    "stress": "Pa",
    "bending_stress": "Pa",
}


def result_columns(result: SimulationResult) -> dict[str, tuple[np.ndarray, str]]:
    """Every time series of a run: column name → (values at the output times, SI unit)."""
    columns = {c: (result.sensor_on_outputs(c), result.sensor_units[c]) for c in result.sensors}
    for kind, values in vars(result.energies).items():
        columns[f"energy_{kind}"] = (values, "J")
    for joint, values in result.reactions.items():
        for k, (component, unit) in enumerate(result.reaction_components):
            columns[f"reaction_{joint}_{component}"] = (values[:, k], unit)
    columns["constraint_violation"] = (result.constraint_violation, UNITS["constraint_violation"])
    for name, values in zip(STEPS, vars(result.steps).values(), strict=True):
        columns[name] = (values, UNITS[f"solver/{name}"])
    return columns


def result_frame(result: SimulationResult) -> pd.DataFrame:
    """A run's time series as a DataFrame indexed by ``t`` [s] (see the module's docstring)."""
    import pandas as pd

    columns = result_columns(result)
    frame = pd.DataFrame({c: values for c, (values, _) in columns.items()}, index=pd.Index(result.t, name="t"))
    frame.attrs["units"] = {"t": "s", **{c: unit for c, (_, unit) in columns.items()}}
    return frame


def result_dataset(result: SimulationResult) -> xr.Dataset:
    """A run's time series as a Dataset over the coordinate ``t`` [s], each variable with its ``units``."""
    import xarray as xr

    variables = {c: ("t", values, {"units": unit}) for c, (values, unit) in result_columns(result).items()}
    return xr.Dataset(
        variables,
        coords={"t": ("t", result.t, {"units": "s"})},
        attrs={"status": result.status},
    )


def _points(table: SectionTable | SectionForceTable) -> dict[str, tuple[str, np.ndarray, dict[str, str]]]:
    p = table.points
    return {
        "t": ("t", table.t, {"units": "s"}),
        "arc_length": ("point", p.arc_length, {"units": "m"}),
        "element": ("point", p.element, {"units": "1"}),
        "xi": ("point", p.xi, {"units": RATIO}),
    }


def section_dataset(table: SectionTable) -> xr.Dataset:
    """Section quantities over (t, point) and stresses over (t, point, fibre); the points' ``arc_length`` [m],
    ``element`` and ``xi`` and the fibres' ``fibre_y`` [m] as coordinates."""
    import xarray as xr

    names = ("strain", "curvature", "curvature_y", "axial_force", "bending_moment", "bending_moment_y", "stress")
    variables = {}
    for name in (*names, "bending_stress"):
        values = getattr(table, name)
        if values is not None:
            dims = ("t", "point", "fibre")[: values.ndim]
            variables[name] = (dims, values, {"units": SECTION_UNITS[name]})
    return xr.Dataset(variables, coords={**_points(table), **_fibres(table.fibres)})


def _fibres(fibres: np.ndarray) -> dict[str, tuple[str, np.ndarray, dict[str, str]]]:
    """The fibres' ``fibre_y`` (and on a spatial beam ``fibre_z``) [m] as coordinates."""
    columns = fibres.reshape(len(fibres), -1)
    names = ("fibre_y", "fibre_z")[: columns.shape[1]]
    return {name: ("fibre", columns[:, k], {"units": "m"}) for k, name in enumerate(names)}


def section_force_dataset(table: SectionForceTable) -> xr.Dataset:
    """Section forces N, Q [N] and M [N·m] (of a spatial beam also Q_z, M_y and the torque) over (t, point), the
    points as in ``section_dataset``."""
    import xarray as xr

    names = ("axial_force", "shear_force", "bending_moment", "shear_force_z", "bending_moment_y", "torque")
    variables = {
        name: (("t", "point"), getattr(table, name), {"units": SECTION_UNITS[name]})
        for name in names
        if getattr(table, name) is not None
    }
    return xr.Dataset(variables, coords=_points(table))


def frame_of(dataset: xr.Dataset) -> pd.DataFrame:
    """A Dataset as a long DataFrame (one row per combination of its dimensions), its units in ``attrs``."""
    frame = dataset.to_dataframe()
    frame.attrs["units"] = {name: str(v.attrs.get("units", "")) for name, v in dataset.variables.items()}
    return frame


def hot_spot_frame(fatigue: BeamFatigue) -> pd.DataFrame:
    """A beam's evaluation points, worst first: ``damage_per_repeat``, ``arc_length`` [m], ``element``, ``fibre``
    and the life there in repeats and hours (∞ for no damage)."""
    import pandas as pd

    from flexmbd import _core

    damage = np.array([h.damage for h in fatigue.hot_spots])
    frame = pd.DataFrame(
        {
            "damage_per_repeat": damage,
            "arc_length": [h.arc_length for h in fatigue.hot_spots],
            "element": [h.element for h in fatigue.hot_spots],
            "fibre": [h.fibre for h in fatigue.hot_spots],
            "life_repeats": [_core.life_repeats(d) for d in damage],
            "life_hours": [_core.life_hours(d, fatigue.history_duration) for d in damage],
        }
    )
    frame.index.name = "rank"
    frame.attrs["units"] = {
        "damage_per_repeat": RATIO,
        "arc_length": "m",
        "element": "1",
        "fibre": "",
        "life_repeats": RATIO,
        "life_hours": "h",
    }
    return frame


def fatigue_dataset(fatigue: BeamFatigue) -> xr.Dataset:
    """Damage per repeat over (point, fibre), with the points' ``arc_length`` [m] and ``element`` and the fibres'
    ``fibre_y`` (and ``fibre_z``) [m] as coordinates; the window [s] and the history's duration [s] in ``attrs``."""
    import xarray as xr

    return xr.Dataset(
        {"damage_per_repeat": (("point", "fibre"), fatigue.damage, {"units": RATIO})},
        coords={
            "arc_length": ("point", fatigue.arc_length, {"units": "m"}),
            "element": ("point", fatigue.element, {"units": "1"}),
            **_fibres(fatigue.fibres),
        },
        attrs={
            "beam": fatigue.beam,
            "window_s": list(fatigue.window),
            "history_duration_s": fatigue.history_duration,
            "stress_method": fatigue.method,
        },
    )
