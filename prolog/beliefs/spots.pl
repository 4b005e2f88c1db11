:- module(belief_spots,
          [ spot_unreached/1,           % +[X, Y, Z]
            spot_unreached_near/2,      % +X, +Y
            spot_beliefs_reset/0
          ]).
:- use_module(library(error), [must_be/2]).

/** <module> Spots the arm failed to put a thing down at

A put-down whose arm found no motion to its spot tells it here (its recovery); a
location designator asked for `not(unreached)` (where a held thing waits while the
hands clear a littered spot) then takes another free spot.  Forgotten when a run
starts (beliefs_reset/0).

    ?- spot_unreached([2.42, 0.94, 0.74]), spot_unreached_near(2.45, 0.95).
    true.
*/

:- dynamic spot_unreached_/2.           % X, Y

%!  spot_unreached(+Point) is det.
%
%   The arm did not reach Point ([X, Y, Z]) to put a thing down there.
%
%   @error type_error(list, Point) unless Point is a list of numbers, X and Y first.

spot_unreached(Point) :-
    must_be(list(number), Point),
    Point = [X, Y|_],
    assertz(spot_unreached_(X, Y)).
:- det(spot_unreached/1).

%!  spot_unreached_near(+X, +Y) is semidet.
%
%   A spot the arm did not reach lies within spot_radius/1 of X, Y.

spot_unreached_near(X, Y) :-
    spot_radius(R),
    spot_unreached_(SX, SY),
    (X - SX)**2 + (Y - SY)**2 < R**2,
    !.

spot_radius(0.05).

%!  spot_beliefs_reset is det.

spot_beliefs_reset :-
    retractall(spot_unreached_(_, _)).
