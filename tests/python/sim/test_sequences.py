"""Manipulation sequences the plan library drives, run with real physics through basic goals only.

Each test builds a fresh kitchen without faults and runs one sequence the way a plan would:
standing poses and hand targets come from the a-priori world description (kitchen.json,
objects.json) and the formulas below, never from ground truth; the tests read ground truth
only to check the outcome. python/sim/README.md ("Manipulation recipes") explains the numbers.
"""
from __future__ import annotations

import math

import pybullet as p
import pytest

from conftest import run
from sim import FaultProfile, GoalStatus, Sim

FACING = math.pi / 2          # every pose below faces +y (the worktop and cupboard fronts face -y)
SHOULDER = 0.22               # lateral offset of each shoulder; facing +y the right one is at +x
# Cupboard (pose (4.3, 3.755), 0.45 deep, 0.6 wide, hinge right): hinge and handle geometry.
HINGE = (4.6, 3.53)           # front face y = 3.755 - 0.45/2; hinge x = 4.3 + 0.6/2
HANDLE_RADIUS = 0.54          # door width - 0.06, measured from the hinge along the door
HANDLE_OUT = 0.07             # door thickness 0.02 + handle standoff 0.05
HANDLE_Z = 1.0
DOOR_STAND = (3.75, 2.8)      # base for opening/closing: hinge + (-0.85, -0.73), right arm
# Left arm on the same door: face +x from hinge + (-0.65, -0.83), 1.05 m from the hinge (the swept
# quarter disc is 0.6 + base 0.26); a cup carried in the right hand stays south, out of the swing.
LEFT_DOOR_STAND = (HINGE[0] - 0.65, HINGE[1] - 0.83, 0.0)
LEFT_DOOR_TURN = (HINGE[0] - 0.8, HINGE[1] - 0.78)   # turn to yaw 0 here first, clear of the door
OPENED = 1.4
DRAWER_HANDLE = (2.0, 3.307, 0.72)
TABLE_TOP = 0.74
SEAT_SOUTH_Y = 0.37


def door_handle(angle: float, back: float = 0.0) -> list[float]:
    """The handle at a door angle, `back` metres behind it along the hand's approach (+y)."""
    x = HINGE[0] - HANDLE_RADIUS * math.cos(angle) + HANDLE_OUT * math.sin(angle)
    y = HINGE[1] - HANDLE_RADIUS * math.sin(angle) - HANDLE_OUT * math.cos(angle)
    return [x, y - back, HANDLE_Z]


def ok(handle) -> dict:
    assert handle.status is GoalStatus.SUCCEEDED, (handle.name, handle.failure)
    return handle.result


def side(arm: str, position, **extra) -> dict:
    return {"arm": arm, "position": list(position), "grasp": "side", "yaw": FACING, **extra}


def top(arm: str, position, **extra) -> dict:
    return {"arm": arm, "position": list(position), "grasp": "top", "yaw": FACING, **extra}


def gripper(sim: Sim, hand: str, opening: float, velocity: float = 0.1) -> dict:
    return ok(run(sim, "gripper", {"hand": hand, "position": opening, "velocity": velocity}))


def idle(sim: Sim, arm: str) -> None:
    ok(run(sim, "arm_joints", {"arm": arm, "angles": "idle", "planned": True}))


def pull_door(sim: Sim, start: float, end: float, arm: str = "right") -> None:
    """Grip the handle at `start`, carry it along the hinge arc to `end`, let go, arm idle.

    The fingers open to 0.1 before the grasp only at a door near closed. With the door open the
    closing axis (x) is nearly the door's normal, and a finger 0.05 out from the bar (0.05 off the
    face, fingers 0.015 thick) would sit in the door: there they open to 0.05."""
    gripper(sim, arm, 0.1 if start < 0.3 else 0.05)
    ok(run(sim, "arm_pose", side(arm, door_handle(start, 0.12))))
    ok(run(sim, "arm_pose", side(arm, door_handle(start), planned=False)))
    assert gripper(sim, arm, 0.0, 0.05)["holding"]
    via = [door_handle(start + (end - start) * k / 8) for k in range(1, 8)]
    ok(run(sim, "arm_pose", side(arm, door_handle(end), via=via, planned=False, max_vel=0.5)))
    assert not gripper(sim, arm, 0.1)["holding"]
    ok(run(sim, "arm_pose", side(arm, door_handle(end, 0.12), planned=False)))
    idle(sim, arm)


def door_angle(sim: Sim, pan: float, tilt: float) -> float:
    ok(run(sim, "camera", {"pan": pan, "tilt": tilt}))
    return next(x for x in sim.perceive() if x.name == "cupboard_door").properties["angle"]


def open_door(sim: Sim) -> None:
    ok(run(sim, "base_navigate", {"x": DOOR_STAND[0], "y": DOOR_STAND[1], "yaw": FACING}))
    pull_door(sim, 0.0, OPENED)


def place(sim: Sim, arm: str, grasp, point, above: float, back: float, opening: float) -> None:
    """Put a held object down with its grasp point at `point`: planned to `above`, straight down, let go,
    open to `opening` (clear of the object), straight back (`back` along -y for a side grasp, up for
    a top grasp), arm idle."""
    make = side if grasp is side else top
    x, y, z = point
    ok(run(sim, "arm_pose", make(arm, [x, y, z + above])))
    ok(run(sim, "arm_pose", make(arm, point, planned=False)))
    assert not gripper(sim, arm, opening)["holding"]
    away = [x, y - back, z] if grasp is side else [x, y, z + back]
    ok(run(sim, "arm_pose", make(arm, away, planned=False)))
    idle(sim, arm)


def pose_of(sim: Sim, name: str):
    return p.getBasePositionAndOrientation(sim.object_named(name).body, physicsClientId=sim.client)


def upright(orientation) -> bool:
    roll, pitch, _ = p.getEulerFromQuaternion(orientation)
    return abs(roll) < 0.05 and abs(pitch) < 0.05


@pytest.fixture
def sim():
    world = Sim(seed=0, faults=FaultProfile.none())
    world.step(120)
    yield world
    world.close()


def test_open_cupboard_door_by_handle(sim):
    open_door(sim)
    sim.step(120)
    assert sim.part_position("cupboard_door") > 1.3
    assert sim.robot.state().idle["right"]


def test_close_cupboard_door_by_handle(sim):
    open_door(sim)
    ok(run(sim, "camera", {"pan": -1.2, "tilt": 0.5}))
    angle = next(x for x in sim.perceive() if x.name == "cupboard_door").properties["angle"]
    pull_door(sim, angle, 0.0)
    sim.step(120)
    assert abs(sim.part_position("cupboard_door")) < 0.1


def take_cup_from_shelf(sim: Sim) -> None:
    """cup_red from the open cupboard into the right hand's carry pose."""
    # cup_red: cupboard offset (0, -0.195) on the board at 0.9 -> (4.105, 3.755); side grasp at z 0.9 + 0.05
    cup = (4.105, 3.755, 0.95)
    ok(run(sim, "base_navigate", {"x": cup[0] - SHOULDER, "y": 3.53 - 0.43, "yaw": FACING}))
    gripper(sim, "right", 0.1)
    ok(run(sim, "arm_pose", side("right", [cup[0], cup[1] - 0.12, cup[2]])))
    ok(run(sim, "arm_pose", side("right", cup, planned=False)))
    assert gripper(sim, "right", 0.0, 0.05)["holding"]
    ok(run(sim, "arm_pose", side("right", [cup[0], cup[1], cup[2] + 0.03], planned=False)))
    ok(run(sim, "arm_pose", side("right", [cup[0], 3.40, cup[2] + 0.03], planned=False)))
    base = sim.robot.state().base
    ok(run(sim, "arm_pose", side("right", [base.x + 0.25, base.y + 0.3, 0.95])))


def cup_to_table(sim: Sim) -> None:
    target = (2.67, 1.03, TABLE_TOP + 0.05 + 0.01)
    ok(run(sim, "base_navigate", {"x": target[0] - SHOULDER, "y": SEAT_SOUTH_Y, "yaw": FACING}))
    place(sim, "right", side, target, above=0.05, back=0.12, opening=0.1)
    sim.step(240)
    position, orientation = pose_of(sim, "cup_red")
    assert math.dist(position[:2], target[:2]) < 0.03 and abs(position[2] - TABLE_TOP) < 0.01
    assert upright(orientation)


def test_cup_from_cupboard_shelf_to_table(sim):
    open_door(sim)
    ok(run(sim, "base_navigate", {"x": 4.3, "y": 2.55, "yaw": FACING}))
    ok(run(sim, "camera", {"pan": 0.0, "tilt": 0.55}))
    # the cupboard spans x 4.0-4.6; the open shelf beside it (x 3.36-3.96) is in view too
    seen = [x for x in sim.perceive() if x.type in ("cup", "plate") and 4.0 < x.pose[0] < 4.6]
    assert sorted(x.type for x in seen) == ["cup", "cup", "cup", "cup", "plate", "plate"]
    take_cup_from_shelf(sim)
    cup_to_table(sim)


def test_fork_from_drawer_to_table(sim):
    hx, hy, hz = DRAWER_HANDLE
    ok(run(sim, "base_navigate", {"x": hx - SHOULDER, "y": 2.75, "yaw": FACING}))
    gripper(sim, "right", 0.1)
    ok(run(sim, "arm_pose", side("right", [hx, hy - 0.12, hz])))
    ok(run(sim, "arm_pose", side("right", [hx, hy, hz], planned=False)))
    assert gripper(sim, "right", 0.0, 0.05)["holding"]
    ok(run(sim, "base_navigate", {"x": hx - SHOULDER, "y": 2.75 - 0.3, "yaw": FACING, "max_vel": 0.1}))
    assert sim.part_position("drawer") > 0.28
    gripper(sim, "right", 0.1)
    ok(run(sim, "arm_pose", side("right", [hx, hy - 0.3 - 0.1, hz], planned=False)))
    idle(sim, "right")
    # fork_1: drawer offset (0.1, -0.18) -> (1.82, 3.53) closed, 0.3 nearer when open; top grasp 0.035 up
    fork = (1.82, 3.53 - 0.3, 0.67 + 0.035)
    ok(run(sim, "base_navigate", {"x": fork[0] - SHOULDER, "y": 2.65, "yaw": FACING}))
    gripper(sim, "right", 0.08)
    ok(run(sim, "arm_pose", top("right", [fork[0], fork[1], fork[2] + 0.12])))
    ok(run(sim, "arm_pose", top("right", fork, planned=False)))
    assert gripper(sim, "right", 0.0, 0.05)["holding"]
    assert sim.robot.hands.held_body("right") == sim.object_named("fork_1").body    # not the drawer
    ok(run(sim, "arm_pose", top("right", [fork[0], fork[1], fork[2] + 0.15], planned=False)))
    # push the drawer shut with the left fingertips (closed to 1 cm) on the front panel at x 1.78
    push_x, front = 1.78, 3.357
    ok(run(sim, "base_navigate", {"x": push_x + SHOULDER, "y": 2.65, "yaw": FACING}))
    gripper(sim, "left", 0.01)
    ok(run(sim, "arm_pose", side("left", [push_x, front - 0.3 - 0.085, hz])))
    ok(run(sim, "arm_pose", side("left", [push_x, front - 0.02, hz], planned=False, max_vel=0.5)))
    ok(run(sim, "arm_pose", side("left", [push_x, front - 0.12, hz], planned=False)))
    idle(sim, "left")
    assert abs(sim.part_position("drawer")) < 0.01
    base = sim.robot.state().base
    ok(run(sim, "arm_pose", top("right", [base.x + 0.25, base.y + 0.3, 0.95])))
    target = (2.52, 1.03, TABLE_TOP + 0.035 + 0.01)
    ok(run(sim, "base_navigate", {"x": target[0] - SHOULDER, "y": SEAT_SOUTH_Y, "yaw": FACING}))
    place(sim, "right", top, target, above=0.1, back=0.1, opening=0.08)
    sim.step(120)
    position, _ = pose_of(sim, "fork_1")
    assert math.dist(position[:2], target[:2]) < 0.03 and abs(position[2] - TABLE_TOP) < 0.01


def test_pot_with_both_hands_onto_hot_plate(sim):
    # cooking_pot: worktop offset (0, -0.2) -> (1.8, 3.68); handle grasps at +-0.145 along x, 0.115 up
    pot, lift, plate_top = (1.8, 3.68, 0.9 + 0.115), 0.25, 0.92

    def both(x: float, z: float, planned: bool) -> None:
        ok(run(sim, "arms_pose", {
            "left": {"position": [x - 0.145, pot[1], z], "grasp": "top", "yaw": 0.0, "planned": planned},
            "right": {"position": [x + 0.145, pot[1], z], "grasp": "top", "yaw": 0.0, "planned": planned}}))

    def hands(opening: float, velocity: float) -> list[dict]:
        goals = [sim.robot.start("gripper", {"hand": h, "position": opening, "velocity": velocity})
                 for h in ("left", "right")]
        sim.run_until_done(goals)
        return [ok(g) for g in goals]

    ok(run(sim, "base_navigate", {"x": pot[0] - 0.05, "y": 3.02, "yaw": FACING}))
    hands(0.08, 0.1)
    both(pot[0], pot[2] + 0.1, True)
    both(pot[0], pot[2], False)
    assert all(r["holding"] for r in hands(0.0, 0.05))
    both(pot[0], pot[2] + lift, False)
    ok(run(sim, "base_navigate", {"x": 2.7 - 0.05, "y": 3.02, "yaw": FACING, "max_vel": 0.2}))
    both(2.7, plate_top + 0.115 + 0.005, False)
    assert not any(r["holding"] for r in hands(0.08, 0.1))
    both(2.7, plate_top + 0.115 + 0.1, False)
    idle(sim, "left")
    idle(sim, "right")
    sim.step(120)
    position, orientation = pose_of(sim, "cooking_pot")
    assert math.dist(position[:2], (2.7, 3.68)) < 0.03 and abs(position[2] - plate_top) < 0.01
    assert upright(orientation)


def to_left_door_stand(sim: Sim) -> None:
    ok(run(sim, "base_navigate", {"x": LEFT_DOOR_TURN[0], "y": LEFT_DOOR_TURN[1], "yaw": LEFT_DOOR_STAND[2]}))
    ok(run(sim, "base_navigate", dict(zip(("x", "y", "yaw"), LEFT_DOOR_STAND))))


def test_close_cupboard_door_with_left_arm_while_holding_cup(sim):
    open_door(sim)
    take_cup_from_shelf(sim)
    to_left_door_stand(sim)
    pull_door(sim, door_angle(sim, 0.4, 0.5), 0.0, arm="left")
    sim.step(120)
    assert abs(sim.part_position("cupboard_door")) < 0.1
    assert sim.robot.hands.held_body("right") == sim.object_named("cup_red").body
    assert upright(pose_of(sim, "cup_red")[1])
    cup_to_table(sim)


@pytest.mark.xfail(strict=True, reason="letting go at 1.4 fails: during the pull the fingers slide along the "
                   "closing axis (one at 0, inside the bar, one at its 0.06 limit), and opening is blocked")
def test_open_cupboard_door_with_left_arm(sim):
    to_left_door_stand(sim)
    pull_door(sim, 0.0, OPENED, arm="left")
    sim.step(120)
    assert sim.part_position("cupboard_door") > 1.3
    assert sim.robot.state().idle["left"]
