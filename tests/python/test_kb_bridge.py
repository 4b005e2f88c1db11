"""The knowledge base queried from Python through janus_swi, as the executive does.

Constant query strings, values through the inputs dict; designators cross as text.
"""
from __future__ import annotations

from pathlib import Path

import janus_swi as janus
import pytest

KB = Path(__file__).resolve().parents[2] / "prolog" / "kb.pl"


class Oracle:
    """A geometry oracle: the right arm reaches x < 3.0, the left arm nothing."""

    def __init__(self) -> None:
        self.calls: list[tuple] = []

    def reachable(self, arm: str, x: float, y: float, z: float, grasp: str) -> bool:
        self.calls.append(("reachable", arm, x, y, z, grasp))
        return arm == "right" and x < 3.0

    def within_reach(self, arm: str, x: float, y: float, z: float, grasp: str) -> bool:
        self.calls.append(("within_reach", arm, x, y, z, grasp))
        return arm == "right" and x < 3.0

    def base_pose_free(self, x: float, y: float) -> bool:
        return True


def percept(kind: str, pose: list[float], **properties: str) -> dict:
    return {"type": kind, "pose": pose, "properties": properties, "name": None}


@pytest.fixture(autouse=True)
def kb() -> None:
    janus.query_once("ensure_loaded(F)", {"F": str(KB)})
    janus.query_once("kb_reset")
    janus.query_once("geometry:geometry_disconnect")
    yield
    janus.query_once("geometry:geometry_disconnect")
    janus.query_once("kb_reset")


def perceive(percepts: list[dict], time: float) -> list[str]:
    return janus.query_once("beliefs:belief_percepts(P, T, Os)", {"P": percepts, "T": time})["Os"]


def test_percept_dict_as_janus_hands_it_over() -> None:
    seen = janus.query_once("P = [D], D = py{name: N, pose: Pose, properties: Props, type: T}, "
                            "( N == @(none) -> Kind = none ; Kind = other ), "
                            "( atom(T) -> TT = atom ; TT = other ), "
                            "( is_dict(Props, Tag) -> true ; Tag = nodict )",
                            {"P": [percept("cup", [1.0, 2, 0.5, 0.0], colour="red")]})
    assert seen["Kind"] == "none" and seen["TT"] == "atom" and seen["Tag"] == "py"
    assert seen["Pose"] == [1.0, 2, 0.5, 0.0]


def test_percepts_become_objects_with_places() -> None:
    objects = perceive([percept("cup", [4.3, 3.57, 0.95, 0.0], colour="red", status="clean"),
                        percept("cup", [4.3, 3.93, 0.95, 0.0], colour="blue", status="clean")], 1.0)
    assert objects == ["cup_1", "cup_2"]
    place = janus.query_once("beliefs:object_location(O, _P), term_string(_P, S)", {"O": "cup_1"})["S"]
    assert place == "in(cupboard)"
    again = perceive([percept("cup", [4.31, 3.58, 0.95, 0.0])], 2.0)
    assert again == ["cup_1"]


def test_designator_text_query_best_first() -> None:
    perceive([percept("cup", [4.3, 3.57, 0.95, 0.0], colour="red", status="clean"),
              percept("cup", [4.3, 3.93, 0.95, 0.0], colour="blue", status="clean")], 1.0)
    q = "designators:kb_query_designator(D, S)"
    assert janus.query_once(q, {"D": "some(entity, [type(cup), status(clean)])"})["S"] == ["cup_2", "cup_1"]
    assert janus.query_once(q, {"D": "some(entity, [type(cup), matches(preferred_entities(alice))])"})["S"] == ["cup_1"]
    loc = janus.query_once(q, {"D": "some(location, [on(table), at(preferred_seating_location(alice, table)), "
                                    "matches(entity_cover_location(cup_1))])"})["S"]
    assert loc[0] == [2.67, 1.08, 0.74]


def test_designator_ids_cross_as_atoms() -> None:
    perceive([percept("cup", [4.3, 3.57, 0.95, 0.0], colour="red", status="clean")], 1.0)
    desig = janus.query_once("designators:kb_designator_create(T, D)", {"T": "some(entity, [type(cup)])"})["D"]
    assert desig.startswith("desig_")
    janus.query_once("designators:designator_bind(D, O)", {"D": desig, "O": "cup_1"})
    assert janus.query_once("designators:designator_reference(D, O)", {"D": desig})["O"] == "cup_1"
    tried = janus.query_once("designators:designator_next_solution(D, Tried, S)", {"D": desig, "Tried": ["cup_1"]})
    assert tried["truth"] is False


def test_robot_state_dict_and_tuples() -> None:
    janus.query_once("beliefs:robot_state_update(S)",
                     {"S": {"time": 1.0, "base": {"x": 1.0, "y": 2.0, "yaw": 0.5},
                            "touch": {"left": (False, True)}, "base_moving": False}})
    assert janus.query_once("beliefs:robot_base_pose(P)")["P"] == [1.0, 2.0, 0.5]
    # Python booleans and tuples are stored as plain Prolog: atoms true/false, lists.
    assert janus.query_once("beliefs:robot_state(touch, T)")["T"] == {"left": ["false", "true"]}


def test_geometry_oracle_through_py_call() -> None:
    perceive([percept("cup", [2.5, 1.0, 0.78, 0.0])], 1.0)
    oracle = Oracle()
    janus.query_once("geometry:geometry_connect(O)", {"O": oracle})
    q = "designators:kb_query_designator(D, S)"
    trajectories = janus.query_once(q, {"D": "some(trajectory, [gripable_at(cup_1)])"})["S"]
    assert {t["hand"] for t in trajectories} == {"right"}
    assert all(t["checked"] is True for t in trajectories)
    assert any(call[1] == "left" for call in oracle.calls)
    answer = janus.query_once("geometry:geometric_property(visible([1.0, 1.0, 1.0]), A)")["A"]
    assert answer == "unknown"


def test_unchecked_without_oracle() -> None:
    perceive([percept("cup", [2.5, 1.0, 0.78, 0.0])], 1.0)
    t = janus.query_once("designators:kb_query_designator(D, S)",
                         {"D": "some(trajectory, [gripable_at(cup_1), reachable_with(right)])"})["S"][0]
    assert t["checked"] is False and t["hand"] == "right"


def test_errors_reach_python_with_their_message() -> None:
    q = "designators:kb_query_designator(D, S)"
    with pytest.raises(janus.PrologError, match="designator kind robot"):
        janus.query_once(q, {"D": "some(robot, [])"})
    with pytest.raises(janus.PrologError, match="cup_99"):
        janus.query_once(q, {"D": "some(hand, [hand_free, gripable_with(cup_99)])"})
    with pytest.raises(janus.PrologError, match="[Ss]yntax"):
        janus.query_once(q, {"D": "some(entity, [type(cup)]"})
