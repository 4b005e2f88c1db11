"""The floor: a slab under the room (not an unbounded plane), its top at z = 0, that what
falls comes to rest on."""
from __future__ import annotations

import pybullet as p

from sim import FaultProfile, Sim
from sim.scene import FLOOR_BEYOND


def test_floor_is_a_slab_under_the_room_and_beyond_its_walls():
    with Sim(seed=0, faults=FaultProfile.none()) as sim:
        shapes = p.getCollisionShapeData(sim.scene.floor, -1, physicsClientId=sim.client)
        assert [shape[2] for shape in shapes] == [p.GEOM_BOX]
        lo, hi = p.getAABB(sim.scene.floor, physicsClientId=sim.client)
        width, depth = sim.world.room_size
        assert lo[0] <= -FLOOR_BEYOND + 0.05 and lo[1] <= -FLOOR_BEYOND + 0.05
        assert hi[0] >= width + FLOOR_BEYOND - 0.05 and hi[1] >= depth + FLOOR_BEYOND - 0.05
        assert abs(hi[2]) < 0.05 and lo[2] < -0.1


def test_a_dropped_cup_comes_to_rest_on_the_floor():
    with Sim(seed=0, faults=FaultProfile.none()) as sim:
        width, depth = sim.world.room_size
        # a spot 30 cm above the floor with nothing over or under it (a column free of
        # furniture, the robot and objects), found by rays down a grid over the room
        grid = [(0.5 + 0.25 * i, 0.5 + 0.25 * j) for i in range(int((width - 1) / 0.25) + 1)
                for j in range(int((depth - 1) / 0.25) + 1)]
        free = [xy for xy in grid
                if all(p.rayTest((xy[0] + dx, xy[1] + dy, 1.5), (xy[0] + dx, xy[1] + dy, 0.01),
                                 physicsClientId=sim.client)[0][0] == -1
                       for dx in (-0.1, 0.1) for dy in (-0.1, 0.1))]
        assert free, "no free spot on the floor"
        spot = (*free[len(free) // 2], 0.3)
        cup = sim.add_object("falling_cup", "cup", spot)
        sim.step(480)
        lo, _ = p.getAABB(cup.body, physicsClientId=sim.client)
        assert abs(lo[2]) < 0.02, f"the cup's lowest point is at z = {lo[2]:.3f}, not on the floor"
        speed, _ = p.getBaseVelocity(cup.body, physicsClientId=sim.client)
        assert max(abs(v) for v in speed) < 0.05
