:- module(belief_reach_marks,
          [ object_unreached/1,         % +Object
            object_unreached/2,         % +Object, +How
            object_out_of_reach/1,      % ?Object
            object_beyond_reach/1,      % ?Object
            reach_marks_reset/0
          ]).
:- use_module(library(error), [domain_error/2]).
:- use_module(objects, [must_be_object/1, object_stored_position/2]).

/** <module> Reach marks: the things the hands failed to get where they are believed

A failure to grip a thing, or to reach it at all, marks it where it is believed then;
it counts as out of reach while it is believed there (within out_of_reach_radius/1),
so that a designator takes another thing first.  Forgotten when a run starts
(beliefs_reset/0).

    ?- object_add(cup_1, cup, [4.3, 3.7, 0.95, 0.0], 10.0, []),
       object_unreached(cup_1, reach), object_beyond_reach(cup_1).
    true.
*/

:- dynamic unreached_/5.                % Object, X, Y, Z where the hands failed to get it, how

%!  object_unreached(+Object) is det.
%
%   A failure says the hands could not get Object where it is believed now (no grip
%   trajectory, no standing pose, the arm stopped short): it is out of reach until it
%   is believed elsewhere.
%
%   @error existence_error(object, Object) if Object is not believed.

object_unreached(Object) :-
    object_unreached(Object, grip).
:- det(object_unreached/1).

%!  object_unreached(+Object, +How) is det.
%
%   As object_unreached/1, saying how the hands failed: `grip` (the fingers did not
%   hold it: a wet gripper, a blocked finger) or `reach` (no trajectory, no standing
%   pose reached it where it is believed; see object_beyond_reach/1).
%
%   @error existence_error(object, Object) if Object is not believed;
%          domain_error(unreached_how, How) unless How is grip or reach.

object_unreached(Object, How) :-
    must_be_object(Object),
    (   memberchk(How, [grip, reach]) -> true ; domain_error(unreached_how, How) ),
    once(object_stored_position(Object, [X, Y, Z])),
    retractall(unreached_(Object, _, _, _, _)),
    assertz(unreached_(Object, X, Y, Z, How)).
:- det(object_unreached/2).

%!  object_out_of_reach(?Object) is nondet.
%
%   The hands failed to get Object (object_unreached/1), and it is believed within
%   out_of_reach_radius/1 of where it was then.

object_out_of_reach(Object) :-
    unreached_(Object, X0, Y0, Z0, _),
    object_stored_position(Object, [X, Y, Z]),
    out_of_reach_radius(R),
    (X - X0)**2 + (Y - Y0)**2 + (Z - Z0)**2 =< R*R.

%!  object_beyond_reach(?Object) is nondet.
%
%   Object is out of reach (object_out_of_reach/1) because no trajectory reached it
%   where it is believed, not because the fingers failed to hold it.

object_beyond_reach(Object) :-
    unreached_(Object, _, _, _, reach),
    object_out_of_reach(Object).

%!  out_of_reach_radius(-Metres) is det.
%
%   A thing that failed to be got and is believed no further than this from where it
%   was is still out of reach.

out_of_reach_radius(0.03).

%!  reach_marks_reset is det.

reach_marks_reset :-
    retractall(unreached_(_, _, _, _, _)).
