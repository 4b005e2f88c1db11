:- module(heuristics_memory,
          [ designator_memo/2,              % ?Description, ?Id
            designator_memo_add/2,          % +Description, +Id
            grip_record/4,                  % ?Object, ?Hand, ?Grasp, ?Offset
            grip_record_put/4,              % +Object, +Hand, +Grasp, +Offset
            closing_deferred/1,             % ?Container
            closing_deferred_add/1,         % +Container
            closing_deferred_remove/1,      % +Container
            standing_pose_rejected_add/2,   % +X, +Y
            standing_pose_rejected_near/2,  % +X, +Y
            heuristics_memory_reset/0
          ]).

/** <module> What the heuristics remember during a run

The designators made for the descriptions plans name, how each hand holds what it
holds, the containers left open for a plan above to close, and the standing poses from
which the arm failed to reach.  The executive tells the last two (tell/1 in a plan) and
forgets all of it when a run starts (heuristics_memory_reset/0).

    ?- closing_deferred_add(cupboard), closing_deferred(C).
    C = cupboard.
*/

:- dynamic designator_memo/2.
:- dynamic grip_record/4.
:- dynamic closing_deferred/1.
:- dynamic standing_pose_rejected/2.

%!  designator_memo(?Description, ?Id) is nondet.
%
%   Id is the designator made in this run for Description (heuristics_core:designator_id/2).

%!  designator_memo_add(+Description, +Id) is det.
%
%   Remembers that Id is the designator of Description.

designator_memo_add(Description, Id) :-
    assertz(designator_memo(Description, Id)).

%!  grip_record(?Object, ?Hand, ?Grasp, ?Offset) is nondet.
%
%   How Hand holds Object: the grasp relative to the robot's heading and
%   Offset = offset(Ahead, Left, Above), where the object's centre is from the grip
%   point, in the robot's frame (heuristics/grasping.pl).

%!  grip_record_put(+Object, +Hand, +Grasp, +Offset) is det.
%
%   Records how Hand holds Object, in place of an earlier record of Object.

grip_record_put(Object, Hand, Grasp, Offset) :-
    retractall(grip_record(Object, _, _, _)),
    assertz(grip_record(Object, Hand, Grasp, Offset)).

%!  closing_deferred(?Container) is nondet.
%
%   Container was left open for a plan above to close (told by the executive, read by
%   the plans).

%!  closing_deferred_add(+Container) is det.
%
%   Container is to be closed by a plan above.

closing_deferred_add(Container) :-
    assertz(closing_deferred(Container)).

%!  closing_deferred_remove(+Container) is det.
%
%   Container has been closed: no plan above need close it.

closing_deferred_remove(Container) :-
    retractall(closing_deferred(Container)).

%!  standing_pose_rejected_add(+X, +Y) is det.
%
%   The arm failed to reach what it was to put down from a base standing at X, Y
%   (told by a plan's recovery).

standing_pose_rejected_add(X, Y) :-
    assertz(standing_pose_rejected(X, Y)).

%!  standing_pose_rejected_near(+X, +Y) is semidet.
%
%   A base standing at X, Y stands within 5 cm of a pose rejected in this run.

standing_pose_rejected_near(X, Y) :-
    standing_pose_rejected(RX, RY),
    (X - RX)**2 + (Y - RY)**2 < 0.05**2,
    !.

%!  heuristics_memory_reset is det.
%
%   Forgets everything remembered in an earlier run.

heuristics_memory_reset :-
    retractall(designator_memo(_, _)),
    retractall(grip_record(_, _, _, _)),
    retractall(closing_deferred(_)),
    retractall(standing_pose_rejected(_, _)).
