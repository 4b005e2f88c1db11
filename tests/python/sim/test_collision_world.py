"""The planner's FCL world agrees with PyBullet's own contact queries on the same bodies."""
from __future__ import annotations

import numpy as np
import pybullet as p
import pytest

from sim.arm import TOLERANCES
from sim.bodies import BodyBuilder, LinkSpec, box, cylinder, open_cylinder
from sim.collision_world import ArmSolids, Query, Scene, compose
from sim.robot_model import RobotModel
from sim.values import LinkPose
from sim.world import MODELS


@pytest.fixture
def client():
    client = p.connect(p.DIRECT)
    yield client
    p.disconnect(physicsClientId=client)


def _furniture(builder: BodyBuilder) -> list[int]:
    """A yawed cabinet of boxes with a hinged door, a cylinder post and a cup, round the robot."""
    door = LinkSpec("door", [box((0.02, 0.4, 0.6), (0.01, -0.2, 0.3))], 2.0, p.JOINT_REVOLUTE,
                    (0.3, 0.2, 0.7), (0.0, 0.0, 1.0))
    cabinet = builder.build((0.75, 0.2, 0.0), 0.4, [box((0.6, 0.4, 0.04), (0.0, 0.0, 0.7)),
                                                     box((0.6, 0.4, 0.04), (0.0, 0.0, 1.3)),
                                                     box((0.6, 0.02, 0.6), (0.0, 0.2, 1.0))], links=[door])
    post = builder.build((0.3, -0.6, 0.0), 0.0, [cylinder(0.05, 1.6, (0.0, 0.0, 0.8))])
    cup = builder.build((0.55, -0.25, 0.9), 0.3, open_cylinder(0.04, 0.1, 0.005), mass=0.25)
    return [cabinet, post, cup]


def test_arm_checks_agree_with_pybullet_distances(client):
    """Random arm configurations: FCL finds a collision wherever PyBullet's closest points
    come within the margin of the furniture and the floor or sink past the touch depth into
    the loose cup, and elsewhere only where a grown box's corner reaches further (up to the
    margin times the square root of three)."""
    builder = BodyBuilder(client)
    floor = p.createMultiBody(0, p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client), physicsClientId=client)
    cabinet, post, cup = _furniture(builder)
    robot = RobotModel(client, str(MODELS / "b21.urdf"), (0.0, 0.0, 0.0))
    arm = robot.arms["right"]
    solids = ArmSolids(client, robot.body, robot.path, robot.link_index, arm.links, arm.fingers, TOLERANCES)
    scene = Scene(client, robot.body)
    scene.sync(frozenset({cabinet, post}))
    query = Query(scene, None, frozenset(), TOLERANCES)
    rng = np.random.default_rng(3)
    margin = TOLERANCES.margin

    def nearest(bodies: tuple[int, ...]) -> float:
        return min((c[8] for body in bodies for c in p.getClosestPoints(robot.body, body, 0.05, physicsClientId=client)
                    if c[3] in arm.links), default=1.0)
    hits = 0
    for _ in range(300):
        robot.set_arm("right", rng.uniform(arm.lower, arm.upper))
        solids.place()
        found = query.arm_colliding(solids)
        fixed, loose = nearest((cabinet, post, floor)), nearest((cup,))
        depth = -TOLERANCES.touch_depth
        hits += fixed < margin or loose < depth
        if fixed < margin - 0.001 or loose < depth - 0.001:
            assert found, (fixed, loose)
        elif fixed > margin * 3 ** 0.5 + 0.001 and loose > depth + 0.001:
            assert not found, (fixed, loose)
    assert hits > 20


def test_sync_counts_moves_and_new_bodies_only(client):
    builder = BodyBuilder(client)
    robot = RobotModel(client, str(MODELS / "b21.urdf"), (0.0, 0.0, 0.0))
    bodies = _furniture(builder)
    scene = Scene(client, robot.body)
    scene.sync(frozenset(bodies[:2]))
    version = scene.version
    scene.sync(frozenset(bodies[:2]))
    assert scene.version == version
    p.resetJointState(bodies[0], 0, 0.5, physicsClientId=client)
    scene.sync(frozenset(bodies[:2]))
    assert scene.version == version + 1
    builder.build((2.0, 2.0, 0.0), 0.0, [box((0.1, 0.1, 0.1), (0.0, 0.0, 0.05))])
    scene.sync(frozenset(bodies[:2]))
    assert scene.version == version + 2 and len(scene.bodies) == 4


def test_a_held_body_sinking_into_a_board_collides_unless_pressed_down(client):
    builder = BodyBuilder(client)
    robot = RobotModel(client, str(MODELS / "b21.urdf"), (0.0, 0.0, 0.0))
    board = builder.build((2.0, 0.0, 0.0), 0.0, [box((0.4, 0.4, 0.04), (0.0, 0.0, 0.5))])
    held = builder.build((3.0, 0.0, 0.0), 0.0, [box((0.1, 0.1, 0.1), (0.0, 0.0, 0.05))], mass=0.3)
    scene = Scene(client, robot.body)
    scene.sync(frozenset({board}))
    query = Query(scene, held, frozenset(), TOLERANCES)

    def at(z: float) -> LinkPose:
        return LinkPose((2.0, 0.0, z), (0.0, 0.0, 0.0, 1.0))
    assert not query.held_colliding(at(0.519))       # 1 mm into the board's top
    assert query.held_colliding(at(0.515))           # 5 mm: sunk into it from above
    assert not query.held_colliding(at(0.385))       # 5 mm into its bottom: the board presses it down
    assert not query.held_colliding(at(0.7))


class FingerBlock:
    """The left arm of a robot alone in the world, and 2 cm blocks put beside its first
    finger along the closing axis, `gap` metres from the finger's side (negative: into it)."""

    def __init__(self, client: int) -> None:
        self.client = client
        self.robot = RobotModel(client, str(MODELS / "b21.urdf"), (0.0, 0.0, 0.0))
        arm = self.robot.arms["left"]
        self.robot.set_arm("left", (0.0, 0.0, 0.0, 1.2, 0.0, 0.0, 0.0))
        self.solids = ArmSolids(client, self.robot.body, self.robot.path, self.robot.link_index, arm.links,
                                arm.fingers, TOLERANCES)
        [self.shape] = p.getCollisionShapeData(self.robot.body, arm.fingers[0], physicsClientId=client)
        self.state = p.getLinkState(self.robot.body, arm.fingers[0], computeForwardKinematics=True,
                                    physicsClientId=client)
        self.centre = compose(LinkPose(self.state[0], self.state[1]), LinkPose(self.shape[5], self.shape[6]))
        self.side = np.array(p.getMatrixFromQuaternion(self.centre.orientation)).reshape(3, 3)[:, 1]
        self.builder = BodyBuilder(client)

    def block(self, gap: float, mass: float = 0.0) -> int:
        """A block beside the finger (fixed without mass, loose with), and the scene synced."""
        position = np.array(self.centre.position) + self.side * (self.shape[3][1] / 2 + 0.01 + gap)
        block = self.builder.build(tuple(position), 0.0, [box((0.02, 0.02, 0.02), (0.0, 0.0, 0.0))], mass=mass)
        # The block turned as the finger is (its shape has no rotation of its own in the link).
        p.resetBasePositionAndOrientation(block, position, self.state[1], physicsClientId=self.client)
        self.scene = Scene(self.client, self.robot.body)
        self.scene.sync(frozenset())
        self.solids.place()
        return block


def test_fingers_may_press_into_what_they_touched_but_only_so_deep(client):
    finger = FingerBlock(client)

    def pressed(depth: float, touched: bool) -> bool:
        block = finger.block(-depth)
        found = Query(finger.scene, None, frozenset({block}) if touched else frozenset(),
                      TOLERANCES).arm_colliding(finger.solids)
        p.removeBody(block, physicsClientId=client)
        return found

    assert pressed(0.003, touched=True) is False
    assert pressed(0.008, touched=True) is True
    assert pressed(0.001, touched=False) is True     # any touch of a fixed thing not touched before
    assert pressed(-0.002, touched=False) is False


def test_a_planned_motion_first_keeps_the_arm_clearance_from_loose_things(client):
    """The stricter test of a planned motion: a loose thing a centimetre from a finger is
    no collision, but it is not clear; three centimetres away it is."""
    finger = FingerBlock(client)

    def checks(gap: float) -> tuple[bool, bool]:
        block = finger.block(gap, mass=0.2)
        query = Query(finger.scene, None, frozenset(), TOLERANCES)
        out = query.arm_colliding(finger.solids), query.clear_of_loose(finger.solids, None)
        p.removeBody(block, physicsClientId=client)
        return out

    assert TOLERANCES.arm_clearance >= 0.015
    assert checks(0.01) == (False, False)
    assert checks(TOLERANCES.arm_clearance + 0.01) == (False, True)
    assert checks(-0.008)[0] is True                 # 8 mm into it: deeper than a brush
