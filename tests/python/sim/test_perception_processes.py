"""Perception (doors hide, occlusion, out of view), processes, and determinism."""
from __future__ import annotations

import math

import pybullet as p
import pytest

from conftest import run
from sim import FaultProfile, Sim
from sim.bodies import box


def _types(percepts):
    return sorted(x.type for x in percepts)


@pytest.fixture(scope="module")
def sim():
    world = Sim(seed=2)
    world.step(120)
    yield world
    world.close()


def _face_cupboard(sim):
    sim.robot.set_base(4.3, 2.9, math.pi / 2, (0.0, 0.0, 0.0))
    run(sim, "camera", {"pan": 0.0, "tilt": 0.45})


def test_closed_door_hides_cups(sim):
    _face_cupboard(sim)
    seen = sim.perceive()
    in_cupboard = [x for x in seen if x.type == "cup" and x.pose.x > 4.0]   # the open shelf is beside it
    assert in_cupboard == []
    door = [x for x in seen if x.name == "cupboard_door"]
    assert door and door[0].properties["angle"] == pytest.approx(0.0, abs=0.01)
    part = sim.kitchen.parts["cupboard_door"]
    p.resetJointState(part.body, part.joint, 1.8, physicsClientId=sim.client)
    seen = sim.perceive()
    cups = [x for x in seen if x.type == "cup" and x.pose.x > 4.0]
    assert sorted(c.properties["colour"] for c in cups) == ["blue", "green", "red", "white"]
    assert all(c.name is None for c in cups)
    assert all(math.dist(c.pose[:2], (4.3, 3.755)) < 0.25 for c in cups)


def test_an_empty_place_is_seen_empty(sim):
    """views_clear: where nothing stands the camera sees through to the point; a closed
    door and a thing standing there are in the way (what tells a phantom belief)."""
    _face_cupboard(sim)
    part = sim.kitchen.parts["cupboard_door"]
    p.resetJointState(part.body, part.joint, 0.0, physicsClientId=sim.client)
    cup = sim.object_named("cup_red")
    (cx, cy, cz), _ = p.getBasePositionAndOrientation(cup.body, physicsClientId=sim.client)
    empty_in_view = (4.3, 3.3, 1.0)                   # before the cupboard, nothing there
    behind_door = on_cup = (cx, cy, cz + 0.05)
    assert sim.camera.views_clear([empty_in_view, behind_door]) == [True, False]
    p.resetJointState(part.body, part.joint, 1.8, physicsClientId=sim.client)
    assert sim.camera.views_clear([on_cup]) == [False]            # the cup itself is in the way


def test_out_of_view_and_occlusion(sim):
    _face_cupboard(sim)
    run(sim, "camera", {"pan": 2.4, "tilt": 0.0})
    assert "cup" not in _types(sim.perceive())
    run(sim, "camera", {"pan": 0.0, "tilt": 0.45})
    blocker = sim.builder.build((4.3, 3.2, 0.9), 0.0, [box((1.2, 0.05, 1.4), (0.0, 0.0, 0.0))])
    assert "cup" not in _types(sim.perceive())
    p.removeBody(blocker, physicsClientId=sim.client)
    assert "cup" in _types(sim.perceive())
    assert sim.geometry().visible(4.3, 3.755, 0.95)


def test_drawer_percept_and_oracle(sim):
    sim.robot.set_base(2.0, 2.7, math.pi / 2, (0.0, 0.0, 0.0))
    run(sim, "camera", {"pan": 0.0, "tilt": 0.6})
    drawer = [x for x in sim.perceive() if x.name == "drawer"]
    assert drawer and drawer[0].properties["opening"] == pytest.approx(0.0, abs=0.01)
    oracle = sim.geometry()
    assert oracle.base_pose_free(2.0, 2.7) and not oracle.base_pose_free(2.5, 1.1)
    assert oracle.reachable("right", 2.0, 3.25, 1.0, "top") and not oracle.reachable("right", 0.5, 0.5, 0.5, "top")
    assert oracle.reachable_from("right", 2.6, 2.95, math.pi / 2, 2.62, 3.6, 0.97, "side")
    assert sim.robot.state().base == (2.0, 2.7, pytest.approx(math.pi / 2))


def test_tap_fills_hot_plate_boils_pasta_cooks(world_copy):
    def fast(data):
        data["processes"]["pasta_cook_s"] = 2.0
        for f in data["furniture"]:
            if f["name"] == "hot_plate":
                f["power_w"] = 200000
            if f["name"] == "sink":
                f["tap"]["flow_l_per_s"] = 1.0
    sim = Sim(world_copy(fast), seed=0)
    try:
        pot = sim.object_named("cooking_pot")
        spout = sim.kitchen.devices["tap"].position
        p.resetBasePositionAndOrientation(pot.body, (spout[0], spout[1], 0.761), (0, 0, 0, 1), physicsClientId=sim.client)
        sim.processes.on["tap"] = True
        sim.step(240)
        assert 0.8 < pot.content["water"] < 1.2
        sim.processes.on["tap"] = False
        plate = sim.kitchen.devices["hot_plate"].position
        p.resetBasePositionAndOrientation(pot.body, (plate[0], plate[1], plate[2] + 0.002), (0, 0, 0, 1),
                                          physicsClientId=sim.client)
        pot.content["pasta"] = 0.25
        sim.processes.on["hot_plate"] = True
        sim.step(240)
        assert pot.temperature > 30
        sim.step(240 * 8)
        assert sim.processes.boiling(pot)
        assert "cooked_pasta" in pot.content and "pasta" not in pot.content
    finally:
        sim.close()


def test_switch_press_toggles_and_pouring(kitchen):
    switch = kitchen.kitchen.devices["hot_plate"].switch
    sx, sy, sz = p.getBasePositionAndOrientation(switch, physicsClientId=kitchen.client)[0]
    assert not kitchen.processes.is_on("hot_plate")
    assert run(kitchen, "base_navigate", {"x": sx, "y": 2.95, "yaw": math.pi / 2}).failure is None
    run(kitchen, "gripper", {"hand": "right", "position": 0.0, "velocity": 0.1})
    above = run(kitchen, "arm_pose", {"arm": "right", "position": [sx, sy, sz + 0.1], "grasp": "top"})
    assert above.failure is None, above.failure
    run(kitchen, "arm_pose", {"arm": "right", "position": [sx, sy, sz + 0.045], "grasp": "top",
                               "planned": False})
    assert kitchen.processes.is_on("hot_plate")
    run(kitchen, "arm_pose", {"arm": "right", "position": [sx, sy, sz + 0.12], "grasp": "top", "planned": False})
    assert kitchen.processes.is_on("hot_plate")
    assert [x.properties["on"] for x in kitchen.perceive() if x.name == "hot_plate"] in ([True], [])
    cup, colander = kitchen.object_named("cup_red"), kitchen.object_named("colander")
    cpos, _ = p.getBasePositionAndOrientation(colander.body, physicsClientId=kitchen.client)
    cup.content.update(water=0.2, pasta=0.1)
    tilted = p.getQuaternionFromEuler([2.2, 0.0, 0.0])
    p.changeDynamics(cup.body, -1, mass=0.0, physicsClientId=kitchen.client)
    p.resetBasePositionAndOrientation(cup.body, (cpos[0], cpos[1] - 0.02, cpos[2] + 0.3), tilted,
                                      physicsClientId=kitchen.client)
    kitchen.step(240 * 2)
    assert colander.content.get("pasta", 0.0) == pytest.approx(0.1, abs=1e-6)
    assert "water" not in colander.content and not cup.content


def _trace(seed: int) -> list:
    sim = Sim(seed=seed, faults=FaultProfile.default().with_overrides(perception={"pose_noise_m": 0.01}))
    try:
        sim.robot.set_base(2.0, 2.7, math.pi / 2, (0.0, 0.0, 0.0))
        h = sim.robot.start("camera", {"tilt": 0.6})
        sim.run_until_done(h)
        out = [tuple(round(v, 6) for v in x.pose) for x in sim.perceive()]
        sim.step(60)
        out.append(tuple(round(v, 6) for v in sim.robot.state().joints["left"]))
        out.append(tuple((f.kind, round(f.time, 4)) for f in sim.injected_faults()))
        return out
    finally:
        sim.close()


def test_same_seed_same_trace_different_seed_differs():
    assert _trace(5) == _trace(5)
    assert _trace(5) != _trace(6)


def test_every_shape_of_the_worktop_is_built_and_a_closed_drawer_hides_its_forks():
    """The worktop has more boxes than one PyBullet compound keeps (16, the rest dropped
    silently): the builder puts the rest in a second body, so that the carcass above each
    drawer's cavity exists and no line of sight reaches into a closed drawer."""
    sim = Sim(seed=0, faults=FaultProfile.none())
    try:
        worktop = [sim.kitchen.bodies["worktop"], *sim.kitchen.extra.get("worktop", [])]
        built = sum(len(p.getCollisionShapeData(b, -1, physicsClientId=sim.client)) for b in worktop)
        recorded = sum(1 for r in sim.builder.boxes if r.body in worktop)
        assert built == recorded > 16
        assert {sim.body_name(b) for b in worktop} == {"worktop"}
        for x, y in ((1.78, 2.75), (2.3, 2.9)):
            h = sim.robot.start("base_navigate", {"x": x, "y": y, "yaw": math.pi / 2})
            sim.run_until_done(h, 30)
            for tilt in (0.37, 0.55, 0.8):
                h = sim.robot.start("camera", {"pan": 0.0, "tilt": tilt})
                sim.run_until_done(h, 10)
                assert not [x for x in sim.perceive() if x.type in ("fork", "knife")], (x, y, tilt)
    finally:
        sim.close()


def test_a_fork_standing_up_is_seen_by_its_end():
    """A fork stood on end behind a low wall that hides its middle is seen by its upper
    end (a fork caught standing up behind a drawer's front)."""
    sim = Sim(seed=2)
    try:
        sim.robot.set_base(1.0, 2.2, 0.0, (0.0, 0.0, 0.0))
        run(sim, "camera", {"pan": 0.0, "tilt": 0.75})
        fork = sim.object_named("fork_1")
        half = fork.type.size[0] / 2
        upright = p.getQuaternionFromEuler((0.0, -math.pi / 2, 0.0))
        p.resetBasePositionAndOrientation(fork.body, (2.2, 2.2, half), upright, physicsClientId=sim.client)
        p.changeDynamics(fork.body, -1, mass=0.0, physicsClientId=sim.client)   # stays put
        wall = sim.builder.build((2.16, 2.2, (half + 0.05) / 2), 0.0,
                                 [box((0.02, 0.4, half + 0.05), (0.0, 0.0, 0.0))])
        try:
            forks = [x for x in sim.perceive() if x.type == "fork" and math.dist(x.pose[:2], (2.2, 2.2)) < 0.1]
            assert len(forks) == 1
        finally:
            p.removeBody(wall, physicsClientId=sim.client)
    finally:
        sim.close()
