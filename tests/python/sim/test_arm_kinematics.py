"""Arm kinematics over the FCL world: collision-free IK answers are kept while the scene stands still."""
from __future__ import annotations

import pybullet as p

from sim.arm import grasp_orientation


def test_an_ik_answer_is_kept_until_something_moves(kitchen, monkeypatch):
    robot, kin = kitchen.robot, kitchen.robot.kinematics
    x, y, z = robot.shoulder_position("right")
    target, orientation = [x + 0.35, y, z - 0.15], grasp_orientation("side", robot.base_pose().yaw)
    tries = []
    converge = kin._converge
    monkeypatch.setattr(kin, "_converge", lambda *args: tries.append(args) or converge(*args))
    first = kin.solve("right", target, orientation)
    searched = len(tries)
    assert first is not None and searched > 0
    assert kin.solve("right", target, orientation) == first and len(tries) == searched
    cup = next(iter(kitchen.objects.values())).body
    position, turn = p.getBasePositionAndOrientation(cup, physicsClientId=kitchen.client)
    p.resetBasePositionAndOrientation(cup, (position[0], position[1], position[2] + 0.001), turn,
                                      physicsClientId=kitchen.client)
    try:
        assert kin.solve("right", target, orientation) is not None and len(tries) > searched
    finally:
        p.resetBasePositionAndOrientation(cup, position, turn, physicsClientId=kitchen.client)
