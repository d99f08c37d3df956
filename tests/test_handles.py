"""What ``add_*`` returns says what the item is and works wherever its name does; the model is compiled once."""

from __future__ import annotations

import flexmbd as fm
import numpy as np
import pytest
from conftest import steel
from flexmbd.model.handles import Beam, Joint, Load, RigidBody, Sensor, Spring


def _model() -> tuple[fm.Model, dict[str, object]]:
    model = fm.Model()
    beam = model.add_beam("wire", [(0.0, 0.0), (0.3, 0.0), (0.3, -0.1)], 4, fm.circular_section(1e-3), steel())
    body = model.add_rigid_body("tip", 0.01, 1e-7, (0.3, -0.1))
    handles = {
        "beam": beam,
        "body": body,
        "clamp": model.add_clamp("clamp", fm.BeamPoint(beam, 0.0)),
        "weld": model.add_weld("weld", fm.BeamPoint(beam, beam.length), fm.BodyPoint(body)),
        "load": model.add_distributed_load("wind", beam, (0.01, 0.0)),
        "spring": model.add_spring("k", fm.BodyPoint(body), fm.Ground((0.3, -0.1)), 10.0),
        "sensor": model.add_stress_sensor("root", beam, 0.0),
        "reaction": model.add_reaction_sensor("clamp_force", "clamp"),
    }
    return model, handles


def test_handles_say_what_they_are_and_work_as_names() -> None:
    model, h = _model()
    expected = {"beam": Beam, "body": RigidBody, "clamp": Joint, "weld": Joint, "load": Load, "spring": Spring}
    for key, kind in expected.items():
        assert isinstance(h[key], kind), (key, h[key])
    assert isinstance(h["sensor"], Sensor) and isinstance(h["reaction"], Sensor)
    assert repr(h["body"]) == "RigidBody('tip')" and h["body"] == "tip" and str(h["beam"]) == "wire"
    # a handle and its name are interchangeable: the model is the same, declaration for declaration
    by_name = fm.Model()
    by_name.add_beam("wire", [(0.0, 0.0), (0.3, 0.0), (0.3, -0.1)], 4, fm.circular_section(1e-3), steel())
    by_name.add_rigid_body("tip", 0.01, 1e-7, (0.3, -0.1))
    by_name.add_clamp("clamp", fm.BeamPoint("wire", 0.0))
    by_name.add_weld("weld", fm.BeamPoint("wire", 0.4), fm.BodyPoint("tip"))
    by_name.add_distributed_load("wind", "wire", (0.01, 0.0))
    by_name.add_spring("k", fm.BodyPoint("tip"), fm.Ground((0.3, -0.1)), 10.0)
    by_name.add_stress_sensor("root", "wire", 0.0)
    by_name.add_reaction_sensor("clamp_force", "clamp")
    assert model.to_spec() == by_name.to_spec()
    assert model.to_dict() == by_name.to_dict()


def test_the_model_is_compiled_once_until_the_next_declaration() -> None:
    model, _ = _model()
    system = model.assemble()
    assert model.assemble() is system
    model.solve_static()
    assert model.assemble() is system
    model.add_sensor("tip_position", "position", fm.BodyPoint("tip"))
    recompiled = model.assemble()
    assert recompiled is not system
    assert [c for c, *_ in recompiled.sensor_columns][-2:] == ["tip_position_x", "tip_position_y"]


def test_the_layout_comes_from_the_core() -> None:
    """The L-shaped wire has one corner weld (first among the joints), 4 + 1 + 1 nodes per segment, and its nodes
    numbered along the beam skip the second node of the corner."""
    model, _ = _model()
    system = model.assemble()
    assert system.joints == ["wire:corner1", "clamp", "weld"]
    assert [(round(s, 12), round(length, 12), n) for s, length, n in model.beams["wire"].segments] == [
        (0.0, 0.3, 3),
        (0.3, 0.1, 1),
    ]
    every, distinct = system.node_dofs("wire", distinct=False), system.node_dofs("wire")
    assert len(every) == 6 and len(distinct) == 5 and every[4] + 4 == every[5]
    np.testing.assert_array_equal(distinct, np.delete(every, 4))
    columns = {c: unit for c, _, _, unit in system.sensor_columns}
    assert columns == {"root": "Pa", "clamp_force_fx": "N", "clamp_force_fy": "N", "clamp_force_mz": "N·m"}
    with pytest.raises(fm.ModelError, match=r"'root2'.*arc_length.*outside beam 'wire'"):
        model.add_stress_sensor("root2", "wire", 0.41)
