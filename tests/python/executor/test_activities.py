"""The paper's activities, run by the executive in the real simulator (one and three minutes)."""
from __future__ import annotations

import math

import pytest

from executor.bridge import KnowledgeBase
from executor.executive import Executive
from executor.trace import Trace
from ground_truth import pose
from sim import FaultProfile, Sim
from sim.verification import goal_verdict

# Alice sits at seat_south: the middle of the table's south edge is (2.5, 0.75); she faces
# +y, so her right is +x. The cover layout of designators/locations.pl puts each thing
# this far right of that point and into the table.
ALICE_COVER = {"plate": (0.0, 0.16), "fork": (-0.23, 0.16), "knife": (0.23, 0.16), "cup": (0.17, 0.33)}
TABLE_TOP = 0.74


@pytest.fixture(scope="module")
def kb() -> KnowledgeBase:
    return KnowledgeBase()


def test_the_table_is_set_for_alice(kb):
    sim = Sim(seed=1, faults=FaultProfile.none())
    try:
        result = Executive(sim, kb, Trace()).run("set_the_table([alice])", 1, time_limit=600)
        assert result.success, result.failure
        sim.step(120)
        verdict = goal_verdict(sim, "set_the_table([alice])")
        assert verdict is not None and verdict.holds, verdict
        things = {"plate": ("plate_red",), "fork": ("fork_1", "fork_2", "fork_3", "fork_4"),
                  "knife": ("knife_1", "knife_2", "knife_3", "knife_4"), "cup": ("cup_red",)}   # alice prefers red
        for kind, names in things.items():
            lateral, inward = ALICE_COVER[kind]
            target = (2.5 + lateral, 0.75 + inward)
            poses = {n: pose(sim, n) for n in names}
            placed = [n for n, (x, y, z, _, _) in poses.items()
                      if math.dist((x, y), target) < 0.07 and abs(z - TABLE_TOP) < 0.03]
            assert len(placed) == 1, (kind, {n: q[:3] for n, q in poses.items()})
            _, _, _, roll, pitch = poses[placed[0]]
            assert abs(roll) < 0.15 and abs(pitch) < 0.15, (kind, roll, pitch)
        for part in ("cupboard_door",):
            assert sim.part_position(part) < 0.1, part
        for drawer in ("drawer", "drawer_2"):
            assert sim.part_position(drawer) < 0.02, drawer
        assert sim.robot.state().idle == {"left": True, "right": True}
        assert sum(1 for f in result.failures if not f["recovered"]) == 0
    finally:
        sim.close()


def test_pasta_is_boiled_and_drained_in_the_colander(kb):
    sim = Sim(seed=1, faults=FaultProfile.none())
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

