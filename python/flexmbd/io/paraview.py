"""ParaView output: the beam centre lines over time as a VTK time series, one ``.vtu`` file per output time (written
with meshio) and a ``.pvd`` collection listing the files with their times t [s], which ParaView opens as one data
set with a time axis.

Points: ``points_per_element`` equally spaced points per element of every beam, both element ends included (the
grid of ``stress_along``: element ends appear twice, so the stress jumps at nodes show), on the centre line r(ξ)
of the cubic element, in the x–y plane with z = 0 [m]. Cells: a line between neighbouring points of one element.
Point data, SI units: ``arc_length`` s [m], the element's ``axial_strain`` ε [–] and ``curvature`` κ [1/m],
``axial_force`` N [N], ``bending_moment`` M [N·m], ``stress_top`` and ``stress_bottom`` σ [Pa] at the section's
outer fibres by the stress method (``flexmbd.post.stress``: from equilibrium by default), ``mesh_error_top`` and
``mesh_error_bottom`` [Pa], the stress from equilibrium minus the curvature stress (the mesh-error indicator), and
``displacement`` r(t) − r(0) [m] (three components, z = 0).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path
from typing import TYPE_CHECKING

import meshio
import numpy as np

from flexmbd.post.stress import OUTER_FIBRES

if TYPE_CHECKING:
    from flexmbd.post.results import SimulationResult
    from flexmbd.post.stress import Method

SERIES = "beams"


def _beam_series(
    result: SimulationResult, points_per_element: int, method: Method, rows: slice
) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Positions (n_written, n_points, 3) [m] and point data (n_written, n_points[, 3]) of all beams, one after
    another, at the outputs ``rows`` (only those: the whole run's would take gigabytes for a long line)."""
    positions, data = [], []
    fibres = OUTER_FIBRES
    for beam in result.model.beams:
        points, xy = result.centre_line(beam, points_per_element)
        table = result.stress_along(beam, points_per_element, fibres, method=method)
        error = (
            result.stress_along(beam, points_per_element, fibres, method="equilibrium").stress[rows]
            - result.stress_along(beam, points_per_element, fibres, method="curvature").stress[rows]
        )
        xyz = np.concatenate([xy, np.zeros((*xy.shape[:-1], 1))], axis=-1)
        positions.append(xyz[rows])
        data.append(
            {
                "arc_length": np.broadcast_to(points.arc_length, table.strain[rows].shape),
                "axial_strain": table.strain[rows],
                "curvature": table.curvature[rows],
                "axial_force": table.axial_force[rows],
                "bending_moment": table.bending_moment[rows],
                "stress_top": table.stress[rows, :, 0],
                "stress_bottom": table.stress[rows, :, 1],
                "mesh_error_top": error[..., 0],
                "mesh_error_bottom": error[..., 1],
                "displacement": xyz[rows] - xyz[0],
            }
        )
    fields = {key: np.concatenate([d[key] for d in data], axis=1) for key in data[0]}
    return np.concatenate(positions, axis=1), fields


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
