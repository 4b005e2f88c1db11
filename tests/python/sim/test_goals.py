"""Every basic goal: one success and one failure, in one kitchen built for the module."""
from __future__ import annotations

import math

import pybullet as p
import pytest

from conftest import run
from sim import GoalStatus, Sim
from sim.bodies import box
from sim.controllers import held_pair
from sim.goals import GoalError

CUP_AT = (2.62, 3.6, 0.922)


@pytest.fixture(scope="module")
def sim():
    world = Sim(seed=1)
    world.add_object("cup_test", "cup", CUP_AT, -math.pi / 2, "red")
    world.step(240)
    yield world
    world.close()


def test_navigate_with_orientation(sim):
    h = run(sim, "base_navigate", {"x": 2.6, "y": 2.95, "yaw": math.pi / 2})
    assert h.status is GoalStatus.SUCCEEDED, h.failure
    x, y, yaw = sim.robot.state().base
    assert math.dist((x, y), (2.6, 2.95)) < 0.01 and abs(yaw - math.pi / 2) < 0.02


def test_navigate_into_table_is_unreachable(sim):
    h = run(sim, "base_navigate", {"x": 2.5, "y": 1.1})
    assert h.failure is not None and h.failure.kind == "location_unreachable"


def test_arm_pose_out_of_reach(sim):
    h = run(sim, "arm_pose", {"arm": "left", "position": [0.3, 0.3, 0.5], "grasp": "top"})
    assert h.failure is not None and h.failure.kind == "location_unreachable"


def test_arm_joints_limits_and_idle(sim):
    h = run(sim, "arm_joints", {"arm": "left", "angles": [9.0] * 7})
    assert h.failure.kind == "location_unreachable"
    h = run(sim, "arm_joints", {"arm": "left", "angles": "idle"})
    assert h.status is GoalStatus.SUCCEEDED, h.failure


def test_grasp_miss_reports_touch(sim):
    assert run(sim, "gripper", {"hand": "left", "position": 0.1, "velocity": 0.1}).status is GoalStatus.SUCCEEDED
    h = run(sim, "gripper", {"hand": "left", "position": 0.0, "velocity": 0.05})
    assert h.failure.kind == "grip_failure"
    assert h.failure.detail["touch"] == [False, False]


def test_cup_lifted_off_worktop_stays_in_hand(sim):
    # stand in front of the cup whichever tests ran before in this worker
    assert run(sim, "base_navigate", {"x": 2.6, "y": 2.95, "yaw": math.pi / 2}).status is GoalStatus.SUCCEEDED
    z = CUP_AT[2] + 0.05
    assert run(sim, "gripper", {"hand": "right", "position": 0.11, "velocity": 0.1}).status is GoalStatus.SUCCEEDED
    h = run(sim, "arm_pose", {"arm": "right", "position": [2.62, 3.48, z], "grasp": "side"})
    assert h.status is GoalStatus.SUCCEEDED, h.failure
    h = run(sim, "arm_pose", {"arm": "right", "position": [2.62, 3.6, z], "grasp": "side", "planned": False})
    assert h.status is GoalStatus.SUCCEEDED, h.failure
    h = run(sim, "gripper", {"hand": "right", "position": 0.0, "velocity": 0.05})
    assert h.status is GoalStatus.SUCCEEDED and h.result["touch"] == [True, True] and h.result["holding"]
    h = run(sim, "arm_pose", {"arm": "right", "position": [2.62, 3.55, z + 0.15], "grasp": "side"})
    assert h.status is GoalStatus.SUCCEEDED, h.failure
    sim.step(240)
    cup = p.getBasePositionAndOrientation(sim.object_named("cup_test").body, physicsClientId=sim.client)[0]
    assert cup[2] > CUP_AT[2] + 0.1
    assert sim.robot.state().touch["right"] == (True, True)


def test_busy_arm_is_unavailable(sim):
    wrist = sim.robot.state().joints["right"][-1]
    first = sim.robot.start("wrist_turn", {"arm": "right", "angle": wrist + 0.5})
    second = sim.robot.start("arm_joints", {"arm": "right", "angles": "idle"})
    assert second.failure.kind == "hand_unavailable"
    sim.run_until_done(first)
    assert first.status is GoalStatus.SUCCEEDED, first.failure
    assert sim.robot.state().joints["right"][-1] == pytest.approx(wrist + 0.5, abs=0.03)
    assert run(sim, "wrist_turn", {"arm": "right", "angle": wrist}).status is GoalStatus.SUCCEEDED


def test_cancelled_goal_frees_its_arm_at_once(sim):
    wrist = sim.robot.state().joints["right"][-1]
    first = sim.robot.start("wrist_turn", {"arm": "right", "angle": wrist + 0.5})
    sim.step(4)
    first.cancel()
    second = sim.robot.start("wrist_turn", {"arm": "right", "angle": wrist})
    assert first.status is GoalStatus.SUCCEEDED and first.result.get("cancelled") is True
    assert second.failure is None
    sim.run_until_done(second)
    assert second.status is GoalStatus.SUCCEEDED, second.failure
    assert sim.robot.state().joints["right"][-1] == pytest.approx(wrist, abs=0.03)


def test_wrist_turn_limits(sim):
    assert run(sim, "wrist_turn", {"arm": "right", "angle": 7.0}).failure.kind == "location_unreachable"


def test_release_drops_the_cup(sim):
    h = run(sim, "gripper", {"hand": "right", "position": 0.1, "velocity": 0.1})
    assert h.status is GoalStatus.SUCCEEDED
    sim.step(360)
    cup = p.getBasePositionAndOrientation(sim.object_named("cup_test").body, physicsClientId=sim.client)[0]
    assert cup[2] < CUP_AT[2] + 0.02
    assert sim.robot.state().touch["right"] == (False, False)


def test_base_turn_and_blocked_turn(sim):
    h = run(sim, "arm_pose", {"arm": "left", "position": [2.52, 3.55, 1.02], "grasp": "side"})
    assert h.status is GoalStatus.SUCCEEDED, h.failure
    hand = sim.robot.model.grasp_pose("left").position
    sim.builder.build((hand[0] - 0.15, hand[1] - 0.05, hand[2]), 0.0, [box((0.06, 0.3, 0.2), (0.0, 0.0, 0.0))])
    h = run(sim, "base_turn", {"angle": math.pi / 2 + 1.0, "max_vel": 1.0})
    assert h.failure.kind == "navigation_blocked"
    assert run(sim, "arm_joints", {"arm": "left", "angles": "idle"}).status is GoalStatus.SUCCEEDED
    h = run(sim, "base_navigate", {"x": 2.5, "y": 2.4})
    assert h.status is GoalStatus.SUCCEEDED, h.failure
    h = run(sim, "base_turn", {"angle": -1.0, "max_vel": 1.0})
    assert h.status is GoalStatus.SUCCEEDED and abs(sim.robot.state().base.yaw + 1.0) < 0.01


def test_navigate_end_velocity_and_waypoints(sim):
    h = sim.robot.start("base_navigate", {"x": 3.2, "y": 2.3, "waypoints": [[2.9, 2.0]], "end_vel": 0.2})
    sim.run_until_done(h)
    assert h.status is GoalStatus.SUCCEEDED
    assert sim.robot.state().base_moving
    sim.step(240)
    assert math.dist(sim.robot.state().base[:2], (3.2, 2.3)) < 0.01 and not sim.robot.state().base_moving


def test_navigate_drives_around_a_thing_to_avoid(sim):
    assert run(sim, "base_navigate", {"x": 1.2, "y": 2.5}).status is GoalStatus.SUCCEEDED
    plate = (2.0, 2.5, 0.12, 0.12)             # on the straight way to (2.8, 2.5)
    h = sim.robot.start("base_navigate", {"x": 2.8, "y": 2.5, "avoid": [list(plate)]})
    nearest = math.inf
    while h.status is GoalStatus.RUNNING:
        sim.step(6)
        x, y, _ = sim.robot.state().base
        nearest = min(nearest, math.hypot(max(abs(x - plate[0]) - plate[2], 0.0), max(abs(y - plate[1]) - plate[3], 0.0)))
    assert h.status is GoalStatus.SUCCEEDED, h.failure
    assert nearest > 0.26, nearest             # the base's radius: it never touched the plate
    # a thing the goal stands on is not driven around (the base would never get there)
    assert run(sim, "base_navigate", {"x": 2.0, "y": 2.5, "avoid": [list(plate)]}).status is GoalStatus.SUCCEEDED
    with pytest.raises(ValueError, match="avoid"):
        sim.robot.start("base_navigate", {"x": 2.0, "y": 2.5, "avoid": [[1.0, 2.0]]})


def test_a_drive_pushes_away_from_a_cup_it_touches_at_its_start(sim):
    assert run(sim, "base_navigate", {"x": 1.5, "y": 2.0, "yaw": 0.0}).status is GoalStatus.SUCCEEDED
    sim.add_object("cup_fallen", "cup", (1.5 + 0.28, 2.0, 0.0), 0.0, "red")   # pressed against the base
    sim.step(1)
    h = run(sim, "base_navigate", {"x": 1.2, "y": 2.0})
    assert h.status is GoalStatus.SUCCEEDED, h.failure
    # driving back into it is running into it
    h = run(sim, "base_navigate", {"x": 2.2, "y": 2.0})
    assert h.failure is not None and h.failure.kind == "navigation_blocked"


def test_a_drive_pushes_a_flat_thing_on_the_floor_aside(sim):
    assert run(sim, "base_navigate", {"x": 1.0, "y": 2.5, "yaw": 0.0}).status is GoalStatus.SUCCEEDED
    sim.add_object("knife_fallen", "knife", (1.45, 2.5, 0.0), math.pi / 2)   # across the way
    sim.step(60)
    h = run(sim, "base_navigate", {"x": 1.9, "y": 2.5})
    assert h.status is GoalStatus.SUCCEEDED, h.failure
    assert math.dist(sim.robot.state().base[:2], (1.9, 2.5)) < 0.01


def test_the_hand_holds_the_loose_thing_not_the_drawer_it_lies_in():
    drawer, fork = 7, 31
    assert held_pair({(drawer, 2), (fork, -1)}, furniture={drawer}) == (fork, -1)
    assert held_pair({(drawer, 2)}, furniture={drawer}) == (drawer, 2)          # a handle


def test_a_drawer_is_held_by_its_handle_only(sim):
    drawer = sim.kitchen.parts["drawer"]        # the hand is nowhere near its handle
    with pytest.raises(GoalError, match="not on its handle"):
        sim.robot.grasp("left", drawer.body, drawer.joint)
    assert "left" not in sim.robot.hands.grasps


def test_camera(sim):
    h = run(sim, "camera", {"pan": 0.5, "tilt": 0.4, "zoom": 2.0})
    assert h.status is GoalStatus.SUCCEEDED
    assert abs(sim.robot.state().camera.pan - 0.5) < 0.02 and sim.robot.state().camera.zoom == pytest.approx(2.0)
    assert run(sim, "camera", {"tilt": 3.0}).failure.kind == "location_unreachable"
    run(sim, "camera", {"pan": 0.0, "tilt": 0.0, "zoom": 1.0})


def test_unknown_goal_raises(sim):
    with pytest.raises(ValueError, match="unknown basic goal"):
        sim.robot.start("fly", {})
