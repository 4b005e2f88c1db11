:- module(recovery,
          [ recovery_decision/4,        % +Goal, +Failure, +Attempt, -Decision
            recovery_decision/5,        % +Goal, +Recoveries, +Failure, +Attempt, -Decision
            recovery_action/1           % ?Action
          ]).
:- use_module(library(error), [must_be/2]).
:- use_module(library(lists), [member/2]).
:- use_module(beliefs, [failure_report/1]).
:- use_module(plans, [goal_holds/1]).

/** <module> Failure recovery: what a plan does with a failure that reaches it

A plan declares the failure kinds it expects in its `recover` slot and, in its
`recovery` slot, what it does with each, with its own variables in scope (the hand its
heuristic chose, the designator it made):

    recovery(Kind, Budget, Action)     % Action: retry(Plan), propagate(Plan) or return

A failure that reaches the plan is reported as a fact (beliefs:failure_report/1) and
answered by the first recovery of its kind whose budget the attempt (the failures of
that kind so far, in this invocation of the plan) has not used up: retry the plan after
Plan, return (swallow the failure), or propagate it after Plan.  Without one, the
failure propagates to the parent plan, which may know better: the carrying plan dries
a wet gripper when picking up failed to grip twice.  A goal whose holds/1 states its
whole outcome (plans:outcome_goal/1) and that holds all the same needs no recovery and
returns.

    ?- recovery_decision(entity_opened(cupboard), _{kind: "container_stuck"}, 1, D).
    D = retry(seq([])).
*/

%!  recovery_action(?Action) is nondet.
%
%   The shapes of a recovery's action (the control structure in it is checked with the
%   plan, by plan_check/0).

recovery_action(retry(_)).
recovery_action(propagate(_)).
recovery_action(return).

%!  recovery_decision(+Goal, +Failure:dict, +Attempt:integer, -Decision) is det.
%
%   recovery_decision/5 with the recoveries of the first plan clause for Goal, as the
%   clause states them (variables its heuristics bind stay unbound).

recovery_decision(Goal, Failure, Attempt, Decision) :-
    must_be(callable, Goal),
    (   clause(plans:plan(Goal, Slots), true),
        get_dict(recovery, Slots, Recoveries)
    ->  true
    ;   Recoveries = []
    ),
    recovery_decision(Goal, Recoveries, Failure, Attempt, Decision).

%!  recovery_decision(+Goal, +Recoveries, +Failure:dict, +Attempt:integer, -Decision) is det.
%
%   Reports Failure as a fact and decides from Recoveries (the recovery slot of the
%   plan as it was expanded): Decision is retry(Plan), return or propagate(Plan) with
%   Plan a control structure (seq([]) for none).

recovery_decision(Goal, Recoveries, Failure, Attempt, Decision) :-
    must_be(callable, Goal),
    must_be(list, Recoveries),
    must_be(positive_integer, Attempt),
    get_dict(kind, Failure, Kind0),
    atom_string(Kind, Kind0),
    format(string(GoalText), "~q", [Goal]),
    failure_context(Failure, Attempt, Context),
    failure_report(Failure.put(_{goal: GoalText, context: Context})),
    (   functor(Goal, Name, _),
        plans:outcome_goal(Name),
        catch(goal_holds(Goal), _, fail)
    ->  Decision = return                 % achieved all the same: nothing to recover
    ;   member(recovery(Kind, Budget, Action), Recoveries),
        Attempt =< Budget
    ->  Decision = Action
    ;   Decision = propagate(seq([]))
    ).

failure_context(Failure, Attempt, Context) :-
    (   get_dict(parameters, Failure, P), is_dict(P) -> true ; P = _{} ),
    (   get_dict(goal, Failure, Origin) -> true ; Origin = "" ),
    Context = P.put(_{attempt: Attempt, origin: Origin}).
