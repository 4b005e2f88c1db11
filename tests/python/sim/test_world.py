"""World description and fault profile validation, and the generated robot model."""
from __future__ import annotations

import pytest

from sim import FaultProfile, FaultProfileError, WorldError
from sim.b21_model import b21_urdf
from sim.world import MODELS, load_world


def test_default_world_loads():
    world = load_world(MODELS / "kitchen.json")
    assert {f.name for f in world.furniture} >= {"table", "worktop", "cupboard", "drawer", "sink", "hot_plate"}
    assert world.types["cooking_pot"].handles


def test_missing_key_names_file_and_entry(world_copy):
    path = world_copy(lambda d: d["furniture"][2].pop("pose"))
    with pytest.raises(WorldError, match=r"kitchen.json: furniture\[2\] 'sink': missing key 'pose'"):
        load_world(path)


def test_unknown_object_type(world_copy):
    path = world_copy(lambda d: d["objects"][0].update(type="teapot"))
    with pytest.raises(WorldError, match=r"objects\[0\] 'cup_red': unknown object type 'teapot'"):
        load_world(path)


def test_json_syntax_error_names_line(tmp_path):
    bad = tmp_path / "kitchen.json"
    bad.write_text('{\n  "room": {"size": [5, 4],}\n}\n')
    with pytest.raises(WorldError, match=r"kitchen.json:2:\d+: JSON syntax error"):
        load_world(bad)


def test_fault_profile_errors(tmp_path):
    path = tmp_path / "faults.json"
    path.write_text('{"slip": {"probability": 1.5}}')
    with pytest.raises(FaultProfileError, match=r"faults.json: slip: 'probability' must be within 0..1"):
        FaultProfile.load(path)
    path.write_text('{"gremlins": {}}')
    with pytest.raises(FaultProfileError, match="unknown fault 'gremlins'"):
        FaultProfile.load(path)
    path.write_text('{"slip": {"probability": 0.1,\n "delay": 1}}')
    with pytest.raises(FaultProfileError, match="slip: unknown key 'delay'"):
        FaultProfile.load(path)
    path.write_text('{"slip": \n\n {"probability" 0.1}}')
    with pytest.raises(FaultProfileError, match=r"faults.json:3:\d+: JSON syntax error"):
        FaultProfile.load(path)


def test_default_profile_loads():
    profile = FaultProfile.default()
    assert 0 < profile.settings["slip"]["probability"] < 1
    assert FaultProfile.none().settings["perception"]["misdetection"] == 0.0


def test_urdf_matches_generator():
    assert (MODELS / "b21.urdf").read_text() == b21_urdf()
