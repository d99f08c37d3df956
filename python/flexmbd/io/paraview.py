"""ParaView output: the beam centre lines over time as a VTK time series, one ``.vtu`` file per output time (written
with meshio) and a ``.pvd`` collection listing the files with their times t [s], which ParaView opens as one data
set with a time axis.

Points: ``points_per_element`` equally spaced points per element of every beam, both element ends included (the
grid of ``stress_along``: element ends appear twice, so the stress jumps at nodes show), on the centre line r(ξ)
of the cubic element [m]: in the x–y plane with z = 0 for a planar model, at its true x, y, z for a spatial one.
Cells: a line between neighbouring points of one element. Point data, SI units, of every beam: ``arc_length``
s [m], the element's ``axial_strain`` ε [–], ``axial_force`` N [N] and ``displacement`` r(t) − r(0) [m] (three
components, z = 0 in a plane); the stresses are by the stress method (``flexmbd.post.stress``: from equilibrium by
default) and the mesh-error indicators the stress from equilibrium minus the curvature stress [Pa].

A planar beam's: ``curvature`` κ [1/m], ``bending_moment`` M [N·m], ``stress_top`` and ``stress_bottom`` σ [Pa]
at the section's outer fibres, ``mesh_error_top`` and ``mesh_error_bottom`` [Pa].

A spatial beam's, in the section's frame (t, y, z) (docs/stress.md): ``curvature_y``, ``curvature_z`` κ [1/m],
``bending_moment_y``, ``bending_moment_z`` M [N·m], ``shear_force_y``, ``shear_force_z`` Q [N] and ``torque``
M_t [N·m] from equilibrium (``section_forces``), ``stress_largest`` and ``stress_smallest`` σ [Pa] around the round
section (N/A ± |M|r/I, ``flexmbd.post.extremes``), ``largest_stress_angle`` φ [rad] of the largest, from the
section's y axis towards z, and ``mesh_error_largest``, ``mesh_error_smallest`` [Pa].
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path
from typing import TYPE_CHECKING

import meshio
import numpy as np

from flexmbd.post.extremes import AROUND_EXTREMES, extreme_fibres
from flexmbd.post.stress import OUTER_FIBRES, largest_stress_angle

if TYPE_CHECKING:
    from flexmbd.post.results import SimulationResult
    from flexmbd.post.stress import Method

SERIES = "beams"


def _planar_fields(result: SimulationResult, beam: str, ppe: int, method: Method, rows: slice) -> dict[str, np.ndarray]:
    """A planar beam's bending and outer-fibre point data at the outputs ``rows``."""
    table = result.stress_along(beam, ppe, OUTER_FIBRES, method=method)
    error = (
        result.stress_along(beam, ppe, OUTER_FIBRES, method="equilibrium").stress[rows]
        - result.stress_along(beam, ppe, OUTER_FIBRES, method="curvature").stress[rows]
    )
    return {
        "axial_strain": table.strain[rows],
        "curvature": table.curvature[rows],
        "axial_force": table.axial_force[rows],
        "bending_moment": table.bending_moment[rows],
        "stress_top": table.stress[rows, :, 0],
        "stress_bottom": table.stress[rows, :, 1],
        "mesh_error_top": error[..., 0],
        "mesh_error_bottom": error[..., 1],
    }


def _spatial_fields(
    result: SimulationResult, beam: str, ppe: int, method: Method, rows: slice
) -> dict[str, np.ndarray]:
    """A spatial beam's bending, section forces and stresses around the section at the outputs ``rows``."""
    table = result.stress_along(beam, ppe, AROUND_EXTREMES, method=method)
    assert table.curvature_y is not None and table.bending_moment_y is not None  # a spatial beam's table has them
    extremes = extreme_fibres(result, beam, ppe, method).stress[rows]
    error = (
        extreme_fibres(result, beam, ppe, "equilibrium").stress[rows]
        - extreme_fibres(result, beam, ppe, "curvature").stress[rows]
    )
    forces = result.section_forces(beam, table.points.arc_length)
    return {
        "axial_strain": table.strain[rows],
        "curvature_y": table.curvature_y[rows],
        "curvature_z": table.curvature[rows],
        "axial_force": table.axial_force[rows],
        "bending_moment_y": table.bending_moment_y[rows],
        "bending_moment_z": table.bending_moment[rows],
        "shear_force_y": forces.shear_force[rows],
        "shear_force_z": np.asarray(forces.shear_force_z)[rows],
        "torque": np.asarray(forces.torque)[rows],
        "stress_largest": extremes[..., 0],
        "stress_smallest": extremes[..., 1],
        "largest_stress_angle": largest_stress_angle(table)[rows],
        "mesh_error_largest": error[..., 0],
        "mesh_error_smallest": error[..., 1],
    }


def _beam_series(
    result: SimulationResult, points_per_element: int, method: Method, rows: slice
) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Positions (n_written, n_points, 3) [m] and point data (n_written, n_points[, 3]) of all beams, one after
    another, at the outputs ``rows`` (only those: the whole run's would take gigabytes for a long line)."""
    positions, data = [], []
    fields = _spatial_fields if result.model.dimension == 3 else _planar_fields
    for beam in result.model.beams:
        points, r = result.centre_line(beam, points_per_element)
        xyz = np.concatenate([r, np.zeros((*r.shape[:-1], 3 - r.shape[-1]))], axis=-1)  # z = 0 in a plane
        positions.append(xyz[rows])
        data.append(
            {
                "arc_length": np.broadcast_to(points.arc_length, xyz[rows].shape[:-1]),
                **fields(result, beam, points_per_element, method, rows),
                "displacement": xyz[rows] - xyz[0],
            }
        )
    joined = {key: np.concatenate([d[key] for d in data], axis=1) for key in data[0]}
    return np.concatenate(positions, axis=1), joined


def write_vtk_series(
    result: SimulationResult,
    directory: str | Path,
    *,
    points_per_element: int = 4,
    stride: int = 1,
    method: Method = "equilibrium",
) -> Path:
    """Writes every ``stride``-th output as ``directory/beams_NNNNNN.vtu`` (NNNNNN the output's index) and
    ``directory/beams.pvd`` listing them with their times t [s]; returns the ``.pvd`` path (open it in ParaView).
    Needs the full state."""
    if stride < 1:
        raise ValueError(f"stride = {stride} must be an integer ≥ 1")
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    rows = slice(0, len(result.state_t), stride)
    positions, fields = _beam_series(result, points_per_element, method, rows)
    n_points = positions.shape[1]
    starts = np.arange(0, n_points, points_per_element)[:, None] + np.arange(points_per_element - 1)
    cells = [("line", np.stack([starts.ravel(), starts.ravel() + 1], axis=1))]
    root = ET.Element("VTKFile", type="Collection", version="0.1", byte_order="LittleEndian")
    collection = ET.SubElement(root, "Collection")
    for k, i in enumerate(range(0, len(result.state_t), stride)):
        name = f"{SERIES}_{i:06d}.vtu"
        mesh = meshio.Mesh(positions[k], cells, point_data={key: values[k] for key, values in fields.items()})
        mesh.write(directory / name)
        ET.SubElement(collection, "DataSet", timestep=repr(float(result.state_t[i])), group="", part="0", file=name)
    ET.indent(root)
    pvd = directory / f"{SERIES}.pvd"
    ET.ElementTree(root).write(pvd, encoding="utf-8", xml_declaration=True)
    return pvd
