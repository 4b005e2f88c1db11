"""The ground-truth checks of a run's goal, on a world arranged by hand."""
from __future__ import annotations

import pybullet as p

from sim import FaultProfile, Sim
from sim.verification import goal_verdict, verify_goal

# Alice's cover at seat_south (the table's south edge at y 0.75), as the plans lay it.
ALICE = {"plate_red": (2.5, 0.91), "cup_red": (2.67, 1.08), "fork_1": (2.27, 0.91), "knife_1": (2.73, 0.91)}


def put(sim: Sim, name: str, x: float, y: float, z: float = 0.742) -> None:
    p.resetBasePositionAndOrientation(sim.object_named(name).body, [x, y, z], [0, 0, 0, 1],
                                      physicsClientId=sim.client)


def test_a_cover_set_by_hand_is_verified() -> None:
    with Sim(seed=0, faults=FaultProfile.none()) as sim:
        for name, (x, y) in ALICE.items():
            put(sim, name, x, y)
        sim.step(60)
        assert verify_goal(sim, "set_the_table([alice])") is True
        verdict = goal_verdict(sim, "set_the_table([alice, bob])")
        assert not verdict.holds and any(problem.startswith("bob:") for problem in verdict.problems)


def test_a_cup_on_the_floor_or_of_another_colour_is_not_a_cover() -> None:
    with Sim(seed=0, faults=FaultProfile.none()) as sim:
        for name, (x, y) in ALICE.items():
            put(sim, name, x, y)
        put(sim, "cup_red", 2.5, 0.3, 0.002)           # fell to the floor beside the table
        put(sim, "cup_blue", 2.67, 1.08)               # bob's colour in alice's cover
        sim.step(60)
        verdict = goal_verdict(sim, "set_the_table([alice])")
        assert not verdict.holds and "alice: the cup is blue, not red" in verdict.problems


def test_goals_without_a_check_are_not_verified() -> None:
    with Sim(seed=0, faults=FaultProfile.none()) as sim:
        assert verify_goal(sim, "robot_at_pose([1.0, 2.0, 0.0])") is None


def test_a_colour_whose_clean_things_fell_to_the_floor_is_not_asked_for() -> None:
    """Both red cups on the floor (dirty, for the plans): Alice's cover with a white cup
    is set; with a red cup still on a shelf it is not."""
    with Sim(seed=0, faults=FaultProfile.none()) as sim:
        for name, (x, y) in ALICE.items():
            put(sim, name, x, y)
        put(sim, "cup_red", 2.5, 0.3, 0.002)
        put(sim, "cup_white", 2.67, 1.08)
        sim.step(60)
        verdict = goal_verdict(sim, "set_the_table([alice])")
        assert "alice: the cup is white, not red" in verdict.problems      # cup_red_2 is clean
        put(sim, "cup_red_2", 3.0, 0.3, 0.002)
        sim.step(60)
        assert verify_goal(sim, "set_the_table([alice])") is True
