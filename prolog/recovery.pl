:- module(recovery,
          [ recovery_decision/4,        % +Goal, +Failure, +Attempt, -Decision
            recovery_rule/4             % ?GoalName, ?Kind, ?Budget, ?Recovery
          ]).
:- use_module(library(error), [must_be/2]).
:- use_module(library(apply), [maplist/3]).

/** <module> Failure recovery: what the recover slot of a plan does with a failure

A failure that reaches a plan is reported as a fact (beliefs:failure_report/1) and
answered by the first rule of recovery_rule/4 for the plan's goal and the failure's
kind whose budget the attempt has not used up: retry (after a recovery plan), return,
or propagate (after a recovery plan). Without a rule, or with its budget spent, the
failure propagates to the parent plan, which may know better: the carrying plan dries
a wet gripper when picking up failed to grip twice.

    ?- recovery_rule(entity_picked_up, entity_lost, Budget, Recovery).
*/

%!  recovery_rule(?GoalName, ?Kind, ?Budget, ?Recovery) is nondet.
%
%   Recovery is retry(Plan), return or propagate(Plan), allowed for Budget attempts.
%   Plan may mention the goal's arguments through goal_arg(N).

% A planned arm motion that found no path is planned again: the planner samples, and a
% second search from the same start often succeeds.
recovery_rule(hand_at_pose, location_unreachable, 2, retry(seq([]))).
recovery_rule(arm_at_idle_pose, location_unreachable, 2, retry(seq([]))).
recovery_rule(entity_gripped, grip_failure, 1,
              propagate(seq([tell(belief_released(goal_arg(2))),
                             achieve(arms_idle)]))).
recovery_rule(entity_picked_up, grip_failure, 1,
              retry(seq([tell(hands_checked),
                         tell(object_moved(goal_arg(1))),
                         achieve(arms_idle),
                         achieve(entity_perceived(goal_arg(1)))]))).
% Gripping failed again where the entity was seen anew: a wet, slippery gripper is the
% likely cause (the paper's example); dry the grippers and try again.
recovery_rule(entity_picked_up, grip_failure, 3,
              retry(seq([achieve(arms_idle),
                         achieve(grippers_dried),
                         tell(object_moved(goal_arg(1))),
                         achieve(entity_perceived(goal_arg(1)))]))).
recovery_rule(entity_retracted, location_unreachable, 1,
              retry(seq([achieve(entity_withdrawn_planned(goal_arg(1), goal_arg(2)))]))).
recovery_rule(entity_picked_up, entity_lost, 2,
              retry(seq([tell(entity_released(goal_arg(1))),
                         achieve(empty_grippers_opened),
                         tell(object_moved(goal_arg(1))),
                         achieve(arms_idle),
                         achieve(entity_perceived(goal_arg(1)))]))).
recovery_rule(entity_picked_up, navigation_blocked, 2,
              retry(seq([achieve(arms_idle), achieve(robot_backed_off(0.15))]))).
% No trajectory reaches the entity where it is believed to be: look again, closer.
recovery_rule(entity_picked_up, location_unreachable, 2,
              retry(seq([tell(hands_checked),
                         tell(object_moved(goal_arg(1))),
                         achieve(arms_idle),
                         achieve(entity_perceived(goal_arg(1)))]))).
% The base ran into something its floor plan did not show (an arm in the way of a door,
% an obstacle put down): back off a little and plan the drive again from there.
recovery_rule(robot_at_pose, navigation_blocked, 1,
              retry(seq([achieve(robot_backed_off(0.15))]))).
recovery_rule(entity_put_down, location_occupied, 1, retry(seq([]))).
% The spot is still taken (by something the robot sees there now): take that away
% first, with the free hand, then put the entity down.
recovery_rule(entity_transported, location_occupied, 2,
              retry(seq([achieve(location_cleared(goal_arg(2), goal_arg(1)))]))).
recovery_rule(entity_unhanded, grip_failure, 2, retry(seq([]))).
recovery_rule(entity_put_down, navigation_blocked, 2,
              retry(seq([achieve(robot_backed_off(0.15))]))).
recovery_rule(entity_transported, grip_failure, 1,
              retry(seq([achieve(grippers_dried)]))).
recovery_rule(entity_transported, location_unreachable, 1,
              retry(seq([tell(hands_checked),
                         achieve(arms_idle),
                         tell(object_moved(goal_arg(1))),
                         achieve(entity_perceived(goal_arg(1)))]))).
recovery_rule(entity_transported, entity_lost, 1,
              retry(seq([tell(entity_released(goal_arg(1))),
                         achieve(arms_idle),
                         tell(object_moved(goal_arg(1))),
                         achieve(entity_perceived(goal_arg(1)))]))).
recovery_rule(entity_placed_at_location, entity_lost, 1,
              retry(seq([tell(entity_released(goal_arg(1))), achieve(arms_idle)]))).
recovery_rule(articulation_at_pos, container_stuck, 2,
              retry(seq([achieve(hand_not_gripping_with_end_vel(right, 0.05)),
                         achieve(arm_at_idle_pose(right))]))).
recovery_rule(articulation_at_pos, grip_failure, 2,
              retry(seq([achieve(arm_at_idle_pose(right))]))).
recovery_rule(entity_opened, container_stuck, 1, retry(seq([]))).
recovery_rule(entity_closed, container_stuck, 1, retry(seq([]))).
recovery_rule(entity_opened, grip_failure, 1,
              retry(seq([achieve(grippers_dried)]))).
recovery_rule(entity_closed, grip_failure, 1,
              retry(seq([achieve(grippers_dried)]))).

%!  recovery_decision(+Goal, +Failure:dict, +Attempt:integer, -Decision) is det.
%
%   Reports Failure as a fact and decides: Decision is retry(Plan), return or
%   propagate(Plan) with Plan a control structure (seq([]) for none).  A goal that
%   holds in the beliefs all the same returns: there is nothing left to recover.

recovery_decision(Goal, Failure, Attempt, Decision) :-
    must_be(callable, Goal),
    must_be(positive_integer, Attempt),
    get_dict(kind, Failure, Kind0),
    atom_string(Kind, Kind0),
    format(string(GoalText), "~q", [Goal]),
    failure_context(Failure, Attempt, Context),
    beliefs:failure_report(Failure.put(_{goal: GoalText, context: Context})),
    functor(Goal, Name, _),
    (   catch(plans:goal_holds(Goal), _, fail)
    ->  Decision = return                 % achieved all the same: nothing to recover
    ;   recovery_rule(Name, Kind, Budget, Recovery0),
        Attempt =< Budget
    ->  bind_goal_args(Recovery0, Goal, Decision)
    ;   Decision = propagate(seq([]))
    ).

failure_context(Failure, Attempt, Context) :-
    (   get_dict(parameters, Failure, P), is_dict(P) -> true ; P = _{} ),
    (   get_dict(goal, Failure, Origin) -> true ; Origin = "" ),
    Context = P.put(_{attempt: Attempt, origin: Origin}).

bind_goal_args(goal_arg(N), Goal, Arg) :- !,
    arg(N, Goal, Arg).
bind_goal_args(Term, Goal, Bound) :-
    compound(Term), !,
    Term =.. [F|Args],
    maplist(bound_arg(Goal), Args, BoundArgs),
    Bound =.. [F|BoundArgs].
bind_goal_args(Term, _, Term).

bound_arg(Goal, Arg, Bound) :-
    bind_goal_args(Arg, Goal, Bound).
