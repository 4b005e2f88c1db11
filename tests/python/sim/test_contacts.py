"""contacts.contact_points: PyBullet's contact tuples read as ContactPoint values, with
the fields in the places PyBullet puts them."""
from __future__ import annotations

import pybullet as p

from sim.contacts import contact_points
from sim.values import ContactPoint


def test_a_box_resting_on_the_floor_touches_it_with_its_weight():
    client = p.connect(p.DIRECT)
    try:
        p.setGravity(0, 0, -9.81, physicsClientId=client)
        floor = p.createMultiBody(0, p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client),
                                  physicsClientId=client)
        shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=[0.05, 0.05, 0.05], physicsClientId=client)
        box = p.createMultiBody(2.0, shape, basePosition=[0, 0, 0.05], physicsClientId=client)
        for _ in range(240):
            p.stepSimulation(physicsClientId=client)
        contacts = contact_points(client, box)
        assert contacts and all(isinstance(c, ContactPoint) for c in contacts)
        assert {c.body_b for c in contacts} == {floor}
        assert all(c.link_a == -1 and c.link_b == -1 and c.distance < 0.001 for c in contacts)
        assert abs(sum(c.normal_force for c in contacts) - 2.0 * 9.81) < 1.0   # it carries the box
        assert contact_points(client, box, body_b=floor) == contacts
        assert contact_points(client, box, body_b=box) == []
    finally:
        p.disconnect(client)
