"""An arm held out: the drive keeps its reach from what stands tall enough to meet it,
near its start and goal as close as they stand, and the footprint only where no path
keeps more."""
from __future__ import annotations

import numpy as np

from sim import b21_model as model
from sim.navigation import FOOTPRINT, IDLE_REACH, REACH_SLOPE, FloorGrid

ROOM = (4.0, 3.0)
# a tall shelf, 0.6 x 0.4 m, whose corner the straight line from start to goal passes close by
SHELF = (np.array([2.0, 1.6]), np.diag([0.3, 0.2]))
START, GOAL = (1.0, 0.8), (3.0, 2.4)


def _closest(path, grid: FloorGrid) -> float:
    points = np.concatenate([np.linspace(a, b, 50) for a, b in zip(path, path[1:])])
    return float(np.min(grid.exact(points)))


def test_the_reach_is_kept_from_tall_furniture_where_a_path_does():
    grid = tall = FloorGrid(ROOM, [SHELF])
    plain = grid.plan(START, GOAL)
    assert plain is not None and _closest(plain, tall) < 0.5
    wide = grid.plan(START, GOAL, tall, 0.6)
    assert wide is not None and wide[0] == START and wide[-1] == GOAL
    assert _closest(wide, tall) >= 0.6 - 1e-6


def test_near_its_start_a_drive_may_stand_as_close_as_it_stands_and_move_away():
    grid = tall = FloorGrid(ROOM, [SHELF])
    start = (2.0, 1.6 - 0.2 - FOOTPRINT - 0.02)      # just south of the shelf, the footprint's width off
    goal = (3.0, 0.7)
    path = grid.plan(start, goal, tall, 0.6)
    assert path is not None and path[0] == start
    assert tall.clearance_at(*start) < 0.6

    def kept(route) -> bool:
        points = np.concatenate([np.linspace(a, b, 20) for a, b in zip(route, route[1:])])

        def relaxed(end):
            return tall.clearance_at(*end) + REACH_SLOPE * np.linalg.norm(points - np.array(end), axis=1)
        need = np.minimum(0.6, np.minimum(relaxed(start), relaxed(goal)))
        return bool(np.all(tall.exact(points) >= need - 1e-6))
    assert kept(path)
    assert not kept(grid.plan(start, goal))    # the footprint alone hugs the shelf's face


def test_no_path_keeps_the_reach_through_a_gap_narrower_than_it():
    # two tall blocks leave a 1.0 m gap, the only way from the west half to the east half
    west = (np.array([2.0, 0.75]), np.diag([0.1, 0.75]))
    east = (np.array([2.0, 2.75]), np.diag([0.1, 0.25]))
    grid = tall = FloorGrid(ROOM, [west, east])
    assert grid.plan((1.0, 1.5), (3.0, 1.5)) is not None
    assert grid.plan((1.0, 1.5), (3.0, 1.5), tall, 0.6) is None


def test_the_robot_reaches_out_further_with_an_arm_held_out(kitchen):
    robot = kitchen.robot
    assert robot.reach().radius < IDLE_REACH
    held_out = list(model.IDLE)
    held_out[1] += 1.2            # the shoulder lifted: the forearm out in front
    try:
        robot.model.set_arm("right", held_out)
        reach = robot.reach()
        assert reach.radius > IDLE_REACH + 0.1 and 0.5 < reach.low < 1.2
    finally:
        robot.model.set_arm("right", model.IDLE)
    assert robot.reach().radius < IDLE_REACH


def test_where_no_path_keeps_the_reach_the_soft_one_keeps_as_much_as_the_floor_allows():
    # a seat in the 0.75 m passage between a low table and the south wall is the goal; a
    # tall shelf stands east. No path keeps 0.6 m from the wall into the passage; the
    # soft one gets there, and on its way keeps further from the shelf than the plain one.
    room = (6.0, 4.0)
    table = (np.array([3.0, 1.75]), np.diag([1.2, 1.0]))
    shelf = (np.array([5.6, 1.2]), np.diag([0.4, 0.5]))
    grid, tall = FloorGrid(room, [table, shelf]), FloorGrid(room, [shelf])
    start, goal = (5.0, 3.3), (3.0, 0.42)
    assert grid.plan(start, goal, tall, 0.6) is None
    plain, soft = grid.plan(start, goal), grid.plan(start, goal, tall, 0.6, soft=True)
    assert plain is not None and soft is not None and soft[0] == start and soft[-1] == goal

    def closest_away_from_goal(path) -> float:
        points = np.concatenate([np.linspace(a, b, 50) for a, b in zip(path, path[1:])])
        away = np.linalg.norm(points - np.array(goal), axis=1) > 1.5
        return float(np.min(tall.exact(points[away])))
    assert closest_away_from_goal(soft) > closest_away_from_goal(plain) + 0.05
