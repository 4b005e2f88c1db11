"""The floor plan's rectangles are worked out again exactly when a box's frame moves."""
from __future__ import annotations

import numpy as np
import pybullet as p

from sim.navigation import FloorRectangles, box_frames, box_rectangles


def _same(a, b) -> bool:
    return len(a) == len(b) and all(np.array_equal(ca, cb) and np.array_equal(xa, xb)
                                    for (ca, xa), (cb, xb) in zip(a, b))


def test_rectangles_follow_a_door(kitchen):
    client = kitchen.scene.client
    statics = set(kitchen.scene.kitchen.static_bodies())
    boxes = [b for b in kitchen.scene.builder.boxes if b.body in statics]
    door = next(part for part in kitchen.scene.kitchen.parts.values() if part.kind == "revolute")
    rectangles = FloorRectangles(client)
    closed = rectangles(boxes)
    assert _same(closed, box_rectangles(client, boxes, box_frames(client, boxes)))
    assert _same(rectangles(boxes), closed)
    angle = p.getJointState(door.body, door.joint, physicsClientId=client)[0]
    try:
        p.resetJointState(door.body, door.joint, angle + 1.2, physicsClientId=client)
        opened = rectangles(boxes)
        assert not _same(opened, closed)
        assert _same(opened, box_rectangles(client, boxes, box_frames(client, boxes)))
    finally:
        p.resetJointState(door.body, door.joint, angle, physicsClientId=client)
    assert _same(rectangles(boxes), closed)
