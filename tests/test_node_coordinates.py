"""A beam that starts deformed (``add_beam(node_coordinates=…)``, ``node_coordinates`` in a ``[beam.NAME]`` table):
the coordinates of an equilibrium found before make the start that equilibrium, while the path keeps giving the
stress-free shape (SI units)."""

from __future__ import annotations

import flexmbd as fm
import numpy as np
import pytest

STEEL = fm.Material(youngs_modulus=2.1e11, density=7850.0)
SECTION = fm.rectangular_section(0.02, 0.002)


def cantilever(start: np.ndarray | None = None) -> fm.Model:
    """A 0.5 m steel strip clamped at x = 0, sagging under its weight; ``start`` its nodes' coordinates."""
    m = fm.Model()
    m.add_beam("c", [(0, 0), (0.5, 0)], 8, SECTION, STEEL, node_coordinates=start)
    m.add_clamp("root", fm.BeamPoint("c", 0.0))
    m.add_sensor("tip", "position", fm.BeamPoint("c", 0.5))
    return m


def test_a_beam_started_at_its_equilibrium_stays_there() -> None:
    """The sagged strip's equilibrium, given back as its start: a static solve moves the tip by less than 1e-12 m
    in one Newton iteration, a dynamic run leaves it at rest to 1e-9 m over 0.1 s, and the tip's stress is the
    equilibrium's (the stress-free shape is still the straight path)."""
    first = cantilever().solve_static()
    nodes = first.coordinates[np.asarray(cantilever().assemble().node_dofs("c"))[:, None] + np.arange(4)]
    model = cantilever(nodes)
    again = model.solve_static()
    assert again.sensors["tip_y"] == pytest.approx(first.sensors["tip_y"], abs=1e-12)
    assert again.newton_iterations <= 1
    run = model.simulate(0.1, fm.SolverOptions(dt=1e-3))
    assert np.ptp(run.sensors["tip_y"]) < 1e-9
    assert again.max_stress().abs_stress == pytest.approx(first.max_stress().abs_stress, rel=1e-9)


def test_start_coordinates_that_do_not_fit_the_mesh_are_named() -> None:
    """A row count other than the mesh's nodes, or a zero slope, is a ``ModelError`` naming the field."""
    with pytest.raises(fm.ModelError, match=r"node_coordinates.*8 rows given; the mesh has 9 nodes"):
        cantilever(np.tile([0.0, 0.0, 1.0, 0.0], (8, 1)))
    rows = np.column_stack([np.linspace(0, 0.5, 9), np.zeros(9), np.ones(9), np.zeros(9)])
    rows[4, 2] = 0.0
    with pytest.raises(fm.ModelError, match=r"node_coordinates\[4\].*slope"):
        cantilever(rows)
