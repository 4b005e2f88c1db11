:- use_module(library(plunit)).
:- use_module('../../prolog/recovery').
:- use_module('../../prolog/executive').
:- use_module('../../prolog/beliefs').

:- begin_tests(recovery, [setup(beliefs_reset), cleanup(beliefs_reset)]).

failure(Kind, _{id: 1, kind: Kind, goal: "gripper", time: 3.0, parameters: _{}}).

test(grip_failure_in_pick_up_is_retried_after_perceiving_again,
     [true(Steps =@= [tell(hands_checked), tell(object_moved(E)), achieve(arms_idle),
                      achieve(entity_perceived(E))])]) :-
    failure(grip_failure, F),
    recovery_decision(entity_picked_up(desig_1, right), F, 1, retry(seq(Steps))).

test(second_grip_failure_dries_the_grippers, [true(memberchk(achieve(grippers_dried), Steps))]) :-
    failure(grip_failure, F),
    recovery_decision(entity_picked_up(desig_1, right), F, 2, retry(seq(Steps))).

test(second_grip_failure_tries_another_that_fits_first,
     [true(memberchk(tell(entity_out_of_reach(desig_1)), Steps))]) :-
    failure(grip_failure, F),
    recovery_decision(entity_picked_up(desig_1, right), F, 2, retry(seq(Steps))).

test(budget_spent_propagates, [true(D == propagate(seq([])))]) :-
    failure(grip_failure, F),
    recovery_decision(entity_picked_up(desig_1, right), F, 4, D).

% The hand goes back out the way it went in before the arm goes idle (the planner
% found no way out of a low shelf from the grip), and fingers wedged in the shelf that
% do not open do not stop it.
test(grip_plan_withdraws_the_hand_and_propagates,
     [nondet, true(Steps-R = [_, achieve(hand_withdrawn(left, _, _, _)), achieve(arms_idle)]-[recovery(grip_failure, 1, return)])]) :-
    failure(grip_failure, F),
    recovery_decision(entity_gripped(desig_1, left), F, 1, propagate(seq(Steps))),
    plan_slot(hand_released, recovery, R).

% One hand of a two-hand grip slipped: both let go before the arms go back, so that the
% hand that did grip its handle holds nothing when the grippers are dried.
test(two_hand_grip_lets_go_with_both, [true(Steps == [tell(belief_released(both)), achieve(empty_grippers_opened),
                                                      achieve(arms_idle)])]) :-
    failure(grip_failure, F),
    plans:plan(entity_gripped(desig_1, both), Plan),
    memberchk(two_hand_grip(_, _, _, _, _, _), Plan.heuristics),      % the plan for both hands
    recovery_decision(entity_gripped(desig_1, both), Plan.recovery, F, 1, propagate(seq(Steps))).

test(carrying_plan_dries_a_wet_gripper, [true(Steps == [achieve(grippers_dried)])]) :-
    failure(grip_failure, F),
    recovery_decision(entity_transported(desig_1, desig_2), F, 1, retry(seq(Steps))).

test(only_empty_grippers_are_dried, true(Subgoals == seq([achieve(gripper_dried(left))]))) :-
    kb_reset,
    beliefs:belief_percepts([_{type: cup, pose: [2.5, 1.0, 0.79, 0.0], properties: _{}, name: none}], 1.0, [Cup]),
    beliefs:belief_holding(right, Cup),
    goal_plan(grippers_dried, with_failure_handling(seq([Subgoals]), _)).

test(unknown_kind_of_failure_propagates, [true(D == propagate(seq([])))]) :-
    failure(hand_unavailable, F),
    recovery_decision(arms_idle, F, 1, D).

test(failures_become_facts, [true(Kinds == [entity_lost])]) :-
    beliefs_reset,
    failure(entity_lost, F),
    recovery_decision(entity_lifted(desig_1, right), F, 1, _),
    findall(K, beliefs:failure(_, K, _, _, _), Kinds).

test(decision_crosses_as_a_dict, [true(A-R == retry-null)]) :-
    failure(location_occupied, F),
    executive_recovery("entity_transported(desig_1, desig_2)", none, F, 1, D),
    get_dict(action, D, A),
    get_dict(recovery, D, R).

% The recoveries of the expanded plan, with the plan's own variables bound (here the
% hand), come as text and decide.
test(expanded_recoveries_decide, [true(Steps == [achieve(arm_at_idle_pose(left))])]) :-
    failure(grip_failure, F),
    format(string(R), "~k", [[recovery(grip_failure, 2, retry(seq([achieve(arm_at_idle_pose(left))])))]]),
    executive_recovery("articulation_at_pos(cupboard_door, open)", R, F, 1, D),
    get_dict(recovery, D, Dict),
    get_dict(children, Dict, [Child]),
    get_dict(goal, Child, Goal),
    term_string(Step, Goal),
    Steps = [achieve(Step)].

% A spot found taken on arrival is chosen again (the put-down planned anew); taken
% again, the carried thing waits beside it while the hands clear it.
test(taken_spot_chosen_again_then_cleared, [true(S1-S2 =@= seq([])-seq([achieve(entity_parked(desig_1, desig_2)),
                                                                       achieve(location_cleared(desig_2, desig_1))]))]) :-
    failure(location_occupied, F),
    recovery_decision(entity_transported(desig_1, desig_2), F, 1, retry(S1)),
    recovery_decision(entity_transported(desig_1, desig_2), F, 2, retry(S2)).

% Where the arm did not reach the spot to put a plate down from where the robot stood,
% the put-down fails with the pose remembered, and the put-down planned anew stands
% elsewhere.
test(put_down_stands_elsewhere_after_an_unreachable_spot, [true(D > 0.1)]) :-
    kb_reset,
    failure(location_unreachable, F),
    recovery_decision(entity_put_down(desig_1, desig_2, right), F, 1,
                      propagate(seq([tell(standing_pose_rejected(_)), tell(spot_unreached(_)),
                                     achieve(entity_carried(desig_1, right))]))),
    standing_pose_heuristics:put_down_standing_pose([2.5, 0.91, 0.74], right, Pose1),
    format(string(Fact), "~k", [standing_pose_rejected(Pose1)]),
    executive_tell(Fact, ok),
    standing_pose_heuristics:put_down_standing_pose([2.5, 0.91, 0.74], right, Pose2),
    Pose1 = [X1, Y1|_], Pose2 = [X2, Y2|_],
    D is sqrt((X1 - X2)**2 + (Y1 - Y2)**2),
    executive:executive_reset.

% A spot any free one would do for (where a held thing waits beside a littered spot):
% after the arm did not reach it, the designator takes another; one asked for without
% not(unreached) keeps it.
test(waiting_spot_other_than_an_unreached_one, [true(D > 0.05)]) :-
    kb_reset,
    Waiting = [on(table), not(in_a_cover), not(unreached)],
    locations:location_solution(Waiting, P1),
    format(string(Fact), "~k", [spot_unreached(P1)]),
    executive_tell(Fact, ok),
    locations:location_solution(Waiting, P2),
    locations:location_solution([on(table), not(in_a_cover)], P3),
    assertion(P3 == P1),
    P1 = [X1, Y1|_], P2 = [X2, Y2|_],
    D is sqrt((X1 - X2)**2 + (Y1 - Y2)**2),
    executive:executive_reset.

test(every_recovery_names_a_known_kind, [true(Bad == [])]) :-
    findall(K, ( plans:plan_slot(_, recovery, Rs), member(recovery(K, _, _), Rs),
                 \+ beliefs:failure_kind(K) ), Bad).

% plan_check speaks of a recover slot without its recovery, and of the reverse.
test(declared_kind_without_recovery, throws(error(plan_error(_, _:_, domain_error(recovery_for_declared_kind, grip_failure)), _))) :-
    plans:check_plan_clause(g, plan{level: basic_goal, recover: [grip_failure]}, _).

test(recovery_of_an_undeclared_kind, throws(error(plan_error(_, _:_, domain_error(declared_kind_for_recovery, entity_lost)), _))) :-
    plans:check_plan_clause(g, plan{level: basic_goal, recover: [],
                                     recovery: [recovery(entity_lost, 1, retry(seq([])))]}, _).

:- end_tests(recovery).
