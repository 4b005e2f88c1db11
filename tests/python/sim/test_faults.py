"""Each injected fault, forced with probability 1, does what it says and is logged."""
from __future__ import annotations

import math

import pybullet as p

from conftest import run
from sim import FaultProfile, GoalStatus, Sim

CUP_AT = (2.62, 3.6, 0.922)


def _grasp_cup(sim: Sim) -> None:
    z = CUP_AT[2] + 0.05
    assert run(sim, "base_navigate", {"x": 2.6, "y": 2.95, "yaw": math.pi / 2}).failure is None
    run(sim, "gripper", {"hand": "right", "position": 0.11, "velocity": 0.1})
    assert run(sim, "arm_pose", {"arm": "right", "position": [2.62, 3.48, z], "grasp": "side"}).failure is None
    assert run(sim, "arm_pose", {"arm": "right", "position": [2.62, 3.6, z], "grasp": "side",
                                 "planned": False}).failure is None


def _profile(**overrides) -> FaultProfile:
    return FaultProfile.none().with_overrides(**overrides)


def test_slip_while_lifting_loses_the_cup():
    sim = Sim(seed=3, faults=_profile(slip={"probability": 1.0, "delay_s": [0.2, 0.3]}))
    try:
        cup = sim.add_object("cup_test", "cup", CUP_AT, -math.pi / 2, "red")
        _grasp_cup(sim)
        assert run(sim, "gripper", {"hand": "right", "position": 0.0, "velocity": 0.05}).result["holding"]
        lift = run(sim, "arm_pose", {"arm": "right", "position": [2.62, 3.5, 1.2], "grasp": "side",
                                     "planned": False, "max_vel": 0.3})
        assert lift.failure is not None and lift.failure.kind == "entity_lost"
        assert [f.kind for f in sim.injected_faults()] == ["slip"]
        sim.step(240)
        assert p.getBasePositionAndOrientation(cup.body, physicsClientId=sim.client)[0][2] < 1.0
    finally:
        sim.close()


def test_wet_gripper_fails_until_dried():
    sim = Sim(seed=3, faults=_profile(wet_gripper={"probability": 1.0, "dry_s": 1.0}))
    try:
        sim.add_object("cup_test", "cup", CUP_AT, -math.pi / 2, "red")
        assert {f.detail["hand"] for f in sim.injected_faults() if f.kind == "wet_gripper"} == {"left", "right"}
        _grasp_cup(sim)
        h = run(sim, "gripper", {"hand": "right", "position": 0.0, "velocity": 0.05})
        assert h.failure.kind == "grip_failure" and h.failure.detail["wet"]
        run(sim, "gripper", {"hand": "right", "position": 0.11, "velocity": 0.1})
        start = sim.time
        assert run(sim, "gripper_dry", {"hand": "right"}).status is GoalStatus.SUCCEEDED
        assert sim.time - start >= 1.0 and not sim.robot.state().wet["right"]
        h = run(sim, "gripper", {"hand": "right", "position": 0.0, "velocity": 0.05})
        assert h.status is GoalStatus.SUCCEEDED and h.result["holding"]
    finally:
        sim.close()


def test_sticky_door_litter_blocked_passage_misdetection():
    profile = _profile(sticky_door={"probability": 1.0, "doors": ["cupboard_door"]},
                       littered_spot={"probability": 1.0},
                       blocked_passage={"probability": 1.0, "positions": [[3.5, 2.1]]},
                       perception={"misdetection": 1.0})
    sim = Sim(seed=4, faults=profile)
    try:
        kinds = [f.kind for f in sim.injected_faults()]
        assert kinds == ["sticky_door", "littered_spot", "blocked_passage"]
        litter = sim.injected_faults()[1].detail
        assert sim.object_named(litter["object"]).status == "dirty"
        assert not sim.geometry().base_pose_free(3.5, 2.1)
        part = sim.kitchen.parts["cupboard_door"]
        for _ in range(120):
            p.applyExternalForce(part.body, part.joint, [0, -40.0, 0], sim.handle_position("cupboard_door"),
                                 p.WORLD_FRAME, physicsClientId=sim.client)
            sim.step()
        assert abs(sim.part_position("cupboard_door")) < 0.02
        assert sim.perceive() == []
        assert "misdetection" in [f.kind for f in sim.injected_faults()]
    finally:
        sim.close()


def test_door_moves_without_the_fault(kitchen):
    part = kitchen.kitchen.parts["cupboard_door"]
    for _ in range(120):
        p.applyExternalForce(part.body, part.joint, [0, -40.0, 0], kitchen.handle_position("cupboard_door"),
                             p.WORLD_FRAME, physicsClientId=kitchen.client)
        kitchen.step()
    assert kitchen.part_position("cupboard_door") > 0.2
    assert kitchen.injected_faults() == []
