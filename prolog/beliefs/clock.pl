:- module(belief_clock,
          [ belief_now/1,               % -Time
            advance_time/1,             % +Time
            belief_clock_reset/0
          ]).

/** <module> Belief clock: the latest time the knowledge base has heard of

Percepts, robot states and reports carry time stamps; the clock keeps the latest, so
that facts said "now" (an object moved) are stamped with the time of the newest news.

    ?- advance_time(2.0), advance_time(1.0), belief_now(T).
    T = 2.0.
*/

:- dynamic
    now_/1.                         % Time

%!  belief_now(-Time) is det.
%
%   The latest time stamp the KB has heard of (percepts, robot state, reports); 0.0
%   before any.

belief_now(Time) :-
    (   now_(T)
    ->  Time = T
    ;   Time = 0.0
    ).
:- det(belief_now/1).

%!  advance_time(+Time) is det.
%
%   Time has been heard of: the clock moves on to it unless it is behind the clock.

advance_time(Time) :-
    (   now_(T0)
    ->  (   Time > T0
        ->  retract(now_(T0)),
            assertz(now_(Time))
        ;   true
        )
    ;   assertz(now_(Time))
    ).
:- det(advance_time/1).

%!  belief_clock_reset is det.
%
%   Forget every time stamp: belief_now/1 is 0.0 again.

belief_clock_reset :-
    retractall(now_(_)).
:- det(belief_clock_reset/0).
