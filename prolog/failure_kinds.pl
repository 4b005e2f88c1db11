:- module(failure_kinds,
          [ failure_kind/1,             % ?Kind
            failure_kind/2              % ?Kind, ?Description
          ]).

/** <module> The failure kinds: the one table of what can go wrong

The kinds of failure that the basic goals raise, the monitors watch for and the plans'
recover slots handle (after the paper's eight).  plan_check/0 refuses a plan that names
another kind, failure_report/1 a report of one, and the Python executive reads the table
through the bridge when it starts (`executive_failure_kinds/1`) and refuses a failure of
a kind not in it.

A user's file adds a kind with a clause of the multifile failure_kind/2, before it names
the kind in a plan:

    failure_kinds:failure_kind(dish_broken, "A dish broke.").

    ?- failure_kind(K, _), K == location_occupied.
    K = location_occupied.
*/

:- multifile failure_kind/2.

%!  failure_kind(?Kind, ?Description) is nondet.
%
%   Kind is a failure kind; Description says what it means, as text.

failure_kind(entity_lost,
             "A held thing left the hand: it slipped, or was knocked out of it.").
failure_kind(grip_failure,
             "The fingers closed on nothing, or could not close on the thing (a wet gripper, a thing not where it was believed).").
failure_kind(object_not_found,
             "No object that fits the designator is seen where it was looked for.").
failure_kind(location_unreachable,
             "No standing pose, arm trajectory or drive reaches the place or the thing.").
failure_kind(navigation_blocked,
             "The base ran into something on its way.").
failure_kind(container_stuck,
             "A door or drawer does not follow the hand that pulls or pushes it.").
failure_kind(location_occupied,
             "The spot a thing is to be put on is taken by another.").
failure_kind(hand_unavailable,
             "No hand is free, or fit, to do what the plan asks.").

%!  failure_kind(?Kind) is nondet.
%
%   Kind is in the table of failure_kind/2.

failure_kind(Kind) :-
    failure_kind(Kind, _).
