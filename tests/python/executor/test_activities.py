"""The paper's activities, run by the executive in the real simulator (a few minutes each)."""
from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import pytest

from executor.bridge import KnowledgeBase
from executor.executive import Executive
from executor.trace import Trace
from ground_truth import pose
from sim import FaultProfile, Sim
from sim.world import MODELS
from sim.verification import goal_verdict, held_things, open_containers

# Alice sits at seat_south: the middle of the table's south edge is (2.5, 0.75); she faces
# +y, so her right is +x. The cover layout of designators/locations.pl puts each thing
# this far right of that point and into the table.
ALICE_COVER = {"plate": (0.0, 0.16), "fork": (-0.23, 0.16), "knife": (0.23, 0.16), "cup": (0.17, 0.33)}
TABLE_TOP = 0.74
TWO = "set_the_table([alice, bob])"
RULES = ["reordered_items", "both_hands", "container_left_open"]


@pytest.fixture(scope="module")
def kb() -> KnowledgeBase:
    return KnowledgeBase()


def succeeded_achievements(trace: Trace) -> list[str]:
    """The goals of the achieve tasks that succeeded, in the order they ended."""
    labels = {e.task: str(e.data.get("label")) for e in trace.of_kind("start") if e.data.get("kind") == "achieve"}
    return [labels[e.task] for e in trace.of_kind("end")
            if e.task in labels and e.data.get("status") == "succeeded"]


def test_the_table_is_set_for_two_by_the_transformed_plan(kb):
    """Both covers complete in the simulator's ground truth, Alice's laid out as the cover
    layout says, every door and drawer closed, the hands empty, after the plan the
    default transformation rules rewrote (what `chores run` runs), with at least one
    trip that carried two things at once."""
    sim = Sim(seed=1, faults=FaultProfile.none())
    trace = Trace()
    try:
        result = Executive(sim, kb, trace).run(TWO, 1, time_limit=900, transform="default")
        assert result.transformations == RULES
        assert [e.data["name"] for e in trace.of_kind("transform")] == RULES
        assert result.success, result.failure
        sim.step(120)
        verdict = goal_verdict(sim, TWO)
        assert verdict is not None and verdict.holds, verdict
        assert open_containers(sim) == [] and held_things(sim) == []
        things = {"plate": ("plate_red", "plate_red_2"), "fork": ("fork_1", "fork_2", "fork_3", "fork_4", "fork_5"),
                  "knife": ("knife_1", "knife_2", "knife_3", "knife_4", "knife_5"), "cup": ("cup_red", "cup_red_2")}   # alice prefers red
        for kind, names in things.items():
            lateral, inward = ALICE_COVER[kind]
            target = (2.5 + lateral, 0.75 + inward)
            poses = {n: pose(sim, n) for n in names}
            placed = [n for n, (x, y, z, _, _) in poses.items()
                      if math.dist((x, y), target) < 0.07 and abs(z - TABLE_TOP) < 0.03]
            assert len(placed) == 1, (kind, {n: q[:3] for n, q in poses.items()})
            _, _, _, roll, pitch = poses[placed[0]]
            assert abs(roll) < 0.15 and abs(pitch) < 0.15, (kind, roll, pitch)
        assert sim.robot.state().idle == {"left": True, "right": True}
        # both hands carried at once: the left picked up, then the right, then the left
        # put down, as the trips of the both-hands rule say
        done = [label for label in succeeded_achievements(trace)
                if label.startswith(("entity_picked_up(", "entity_put_down("))]
        hands = [("pick" if d.startswith("entity_picked_up(") else "put") + "-" + d.rsplit(",", 1)[1].strip(" )")
                 for d in done]
        trips = sum(hands[i:i + 4] == ["pick-left", "pick-right", "put-left", "put-right"]
                    for i in range(len(hands)))
        assert trips >= 1, hands
    finally:
        sim.close()


@pytest.fixture()
def quick_kitchen(tmp_path: Path) -> Path:
    """The kitchen with a hot plate four times as strong and pasta that cooks in 90 s
    instead of 480: the same plan and physics in about a third of the simulated time
    (the heating and the stirring while the pasta cooks are most of it). `make evaluate`
    and `chores run boil_pasta` boil in the real kitchen."""
    world = json.loads((MODELS / "kitchen.json").read_text())
    for part in world["furniture"]:
        if part["type"] == "hot_plate":
            part["power_w"] *= 4
    world["processes"]["pasta_cook_s"] = 90.0
    (tmp_path / "kitchen.json").write_text(json.dumps(world))
    shutil.copy(MODELS / "objects.json", tmp_path / "objects.json")
    return tmp_path / "kitchen.json"


def test_pasta_is_boiled_and_drained_in_the_colander(kb, quick_kitchen):
    sim = Sim(quick_kitchen, seed=1, faults=FaultProfile.none())
    try:
        result = Executive(sim, kb, Trace()).run("boil_pasta", 1, time_limit=2400)
        assert result.success, result.failure
        colander, pot = sim.object_named("colander"), sim.object_named("cooking_pot")
        assert colander.content.get("cooked_pasta", 0.0) == pytest.approx(0.5, abs=0.01)
        assert "pasta" not in colander.content and sum(pot.content.values()) < 0.1   # a splash stays
        assert not sim.processes.is_on("hot_plate") and not sim.processes.is_on("tap")
        x, y, z, _, _ = pose(sim, "colander")
        assert 1.2 < x < 1.6 and 3.43 < y < 3.93           # still in the sink's basin
        for name in ("cooking_pot", "pasta_package", "wooden_spoon"):
            x, y, z, roll, pitch = pose(sim, name)
            assert 0.8 < x < 3.2 and 3.38 < y < 3.98 and z > 0.89, name   # on the worktop
            assert abs(roll) < 0.2 and abs(pitch) < 0.2, name
        assert sim.robot.state().idle == {"left": True, "right": True}
    finally:
        sim.close()

