"""Every query the Python side sends to the knowledge base, in one place.

Each calls a predicate that ``prolog/executive.pl`` exports (a test checks this), so the
boundary between the two languages is that module's export list. Values travel in the
inputs dict of ``KnowledgeBase.once``/``holds``/``solutions``, never in the query text.
"""
from __future__ import annotations

# loading and checking
LOAD = "executive:executive_load(F)"
PLAN_CHECK = "executive:executive_plan_check"
RESET = "executive:executive_reset"
WORLD = "executive:executive_world(F)"
CONNECT = "executive:executive_connect(O)"
DISCONNECT = "executive:executive_disconnect"
PERCEPT_PERIOD = "executive:executive_percept_period(P)"
FAILURE_KINDS = "executive:executive_failure_kinds(K)"
BASIC_GOALS = "executive:executive_basic_goals(B)"
CONTROL_STRUCTURES = "executive:executive_control_structures(C)"

# goals and plans
GOAL = "executive:executive_goal(N, I, G)"
GOAL_KNOWN = "executive:executive_goal_known(G)"
GOAL_CHECK = "executive:executive_goal_check(G)"
HAS_INPUTS = "executive:executive_has_inputs(N)"
GOAL_NAME = "executive:executive_goal_name(G, N)"
PLAN = "executive:executive_plan(G, P)"
PLAN_SLOTS = "executive:executive_plan_slots(G, P)"
SUBGOALS = "executive:executive_subgoal(N, S)"
LEVEL = "executive:executive_goal_level(N, L)"
BASIC = "executive:executive_basic_goal(N)"
HOLDS = "executive:executive_holds(G)"
OUTCOME = "executive:executive_outcome(G, I, O, T)"
POSTCONDITION = "executive:executive_postcondition(G, R)"
RECOVERY = "executive:executive_recovery(G, R, F, N, D)"

# transformations
TRANSFORMATION_NAMES = "executive:executive_transformation_names(T, N)"
TRANSFORM = "executive:executive_transformations(T, N)"
PLAN_TRANSFORMED = "executive:executive_plan_transformed(G, T, D)"

# beliefs
ROBOT_STATE = "executive:executive_robot_state(S)"
PERCEPTS = "executive:executive_percepts(P, T, E)"
UNSEEN = "executive:executive_unseen(O)"
BELIEVED = "executive:executive_believed(Q)"
TELL = "executive:executive_tell(F, R)"
PERCEIVE = "executive:executive_perceive(D, O)"

# the command line's query command
QUERY = "executive:executive_query(Q, L, S)"
