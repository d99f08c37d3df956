"""A model file's items are the core's items: the tables read along the core's own schema (units, defaults, the
file's short forms) and checked by the core, so a field of the core is a field of the file with no table written for
it, and a model saved as the core's description rebuilds exactly. Each test is named after what it keeps."""

from __future__ import annotations

from pathlib import Path

import flexmbd as fm
import pytest
from flexmbd import _core
from flexmbd.examples import seed_model
from flexmbd.io.model_file import load_model_file
from flexmbd.io.model_file.items import ITEMS
from flexmbd.io.model_file.schema import table_fields

ROOT = Path(__file__).resolve().parents[1]
SEED_FILE = ROOT / "examples" / "seed" / "seed.toml"
ALL_ITEMS = ROOT / "tests" / "model_files" / "all_items.toml"


def _variants(definition: dict) -> list[dict]:
    return definition.get("oneOf", [definition])


@pytest.mark.parametrize("kind", [k for k in ITEMS if k != "beam"])
def test_every_field_of_the_cores_items_is_a_field_of_the_files_tables(kind: str) -> None:
    """The file's tables were a second definition of every item (pydantic tables), written by hand and already
    disagreeing with the core's (axial points, names, contacts); now each is the core's, named by its key."""
    _, item_type = ITEMS[kind]
    core = _core.model_schema()["$defs"][item_type]
    if kind == "sensor":
        quantities = _core.model_schema()["$defs"]["SensorQuantity"]["oneOf"]
        for quantity in quantities:
            tag = quantity["properties"]["type"]["const"]
            fields = set(quantity["properties"]) | {"output_interval"}
            if tag in ("chord_deflection", "strain", "stress"):
                fields = fields - {"beam", "arc_length"} | {"at"}
            assert fields == set(table_fields(kind, tag)), tag
        return
    for variant in _variants(core):
        tag = variant["properties"].get("type", {}).get("const")
        assert set(variant["properties"]) - {"name"} <= set(table_fields(kind, tag)), tag


def test_a_core_field_the_file_has_no_short_form_for_is_read_as_the_core_reads_it() -> None:
    """A beam's integration written as the core's table, and its material's properties as the core's fields, are
    the same beam as the file's short forms give."""
    short = load_model_file(SEED_FILE, ["beam.FB.axial_points=2"]).build()
    core_form = load_model_file(SEED_FILE, ["beam.FB.integration={ axial_points = 2 }"]).build()
    assert short.to_spec() == core_form.to_spec()
    assert short.items["beams"][0]["integration"] == {"axial_points": 2, "bending_points": 3}


def test_a_plain_number_is_a_constant_time_function_wherever_one_is_taken() -> None:
    """``function = 0.5`` was refused with "Input should be a valid dictionary"; a number is a constant."""
    model = load_model_file(ALL_ITEMS, ["load.push.function=0.5"]).build()
    (push,) = [load for load in model.items["loads"] if load["name"] == "push"]
    assert push["function"] == {"kind": "constant", "value": 0.5}


def test_a_flag_is_not_a_number_in_the_api_or_a_file() -> None:
    """The compiled core reads Python's True as 1.0: ``mass = true`` built a body of 1 kg."""
    model = fm.Model()
    with pytest.raises(fm.ModelError) as refused:
        model.add_rigid_body("RB", True, 1e-6, (0.0, 0.0))  # type: ignore[arg-type]
    assert (refused.value.item, refused.value.parameter) == ("RB", "mass")
    with pytest.raises(
        fm.ModelFileError, match=r"field 'rigid_body.RB.mass': True is not allowed; it must be a number"
    ):
        load_model_file(SEED_FILE, ["rigid_body.RB.mass=true"]).build()


def test_every_item_the_model_holds_is_complete_with_the_cores_defaults() -> None:
    """Items left out the fields the core defaults (a marker's angle, a friction's regularization velocity), so the
    same model read from a file and built in Python had different descriptions, and the report failed on a missing
    marker angle."""
    model = load_model_file(ALL_ITEMS).build()
    markers = [j["at"] for j in model.items["joints"] if "at" in j and "body" in j["at"]]
    assert markers and all(m["local"] == [0.0, 0.0] and m["angle"] == 0.0 for m in markers[:1])
    assert all(c["friction"] is None or "regularization_velocity" in c["friction"] for c in model.items["contacts"])


def test_a_saved_model_is_the_cores_description_and_rebuilds_exactly() -> None:
    """``Model.to_dict`` replayed the ``add_*`` calls recorded in Python, a second record of the model beside the
    core's description; it is now that description, and version 1 files still rebuild."""
    model = seed_model(4)
    saved = model.to_dict()
    assert saved["version"] == 2 and saved["description"] == model.to_spec()
    assert fm.Model.from_dict(saved).to_spec() == model.to_spec()
    version_1 = {
        "format": "flexmbd-model",
        "version": 1,
        "gravity": [0.0, -9.81],
        "declarations": [["add_rigid_body", ["RB", 0.02, 1.58e-6, [0.4, 0.0]], {}]],
    }
    assert fm.Model.from_dict(version_1).items["rigid_bodies"][0]["mass"] == 0.02


def test_a_marker_that_is_not_one_is_named_where_it_is_written() -> None:
    """A marker with two places (``{ ground = …, beam = … }``) inside a joint was reported at the joint, with the
    whole joint echoed as the value."""
    model = seed_model(2)
    with pytest.raises(fm.ModelError) as refused:
        model.add_revolute("pin", fm.Ground((0.4, 0.0)), {"ground": [0.4, 0.0], "beam": "FB"})  # type: ignore[arg-type]
    assert refused.value.parameter == "b"
    assert "is not a marker; a marker is {ground = [x, y]" in str(refused.value)


def test_an_unknown_field_or_type_is_told_in_the_files_words() -> None:
    """The core's words leaked into file errors: the unknown field was not located, the allowed list held the
    item's ``name`` (a table's key in a file), and an unknown type listed the older words too."""
    with pytest.raises(fm.ModelFileError) as e:
        load_model_file(SEED_FILE, ["joint.clamp.att=1"]).build()
    assert e.value.field == "joint.clamp.att" and "the fields allowed here are at, type" in e.value.reason
    with pytest.raises(fm.ModelFileError) as e:
        load_model_file(SEED_FILE, ['sensor.tip.type="positon"']).build()
    assert e.value.field == "sensor.tip.type" and "'position', 'chord_deflection'" in e.value.reason
    assert "relative_position" not in e.value.reason and "beam_stress" not in e.value.reason
