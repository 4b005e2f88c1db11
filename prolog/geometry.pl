:- module(geometry,
          [ geometry_connect/1,         % +Oracle
            geometry_disconnect/0,
            geometry_connected/0,
            geometric_property/2        % +Query, -Answer
          ]).
:- use_module(library(error), [must_be/2, domain_error/2]).
:- use_module(library(janus), [py_call/2, py_is_object/1]).

/** <module> Geometry: questions the knowledge base cannot decide alone

Reachability, free base poses, visibility and collisions depend on the robot's
kinematics and the world's geometry, which the simulator knows.  Python passes a
GeometryOracle object in with geometry_connect/1; geometric_property/2 asks it through
py_call/2 and answers `true`, `false`, or `unknown` when no oracle is connected or the
oracle lacks the method.  Nothing is guessed.

Oracle methods (all return bool): `reachable(arm, x, y, z, grasp)`,
`within_reach(arm, x, y, z, grasp)`,
`reachable_from(arm, base_x, base_y, base_yaw, x, y, z, grasp)`,
`within_reach_from(arm, base_x, base_y, base_yaw, x, y, z, grasp)`,
`base_pose_free(x, y)`, `visible(x, y, z)` and, optionally,
`collision_free(arm, points)` with points a list of [x, y, z].

    ?- geometric_property(reachable(left, [2.5, 1.0, 0.8], top), A).
    A = unknown.
*/

:- dynamic oracle_/1.

%!  geometry_connect(+Oracle) is det.
%
%   Use the Python object Oracle for geometric questions from now on.
%
%   @error type_error(py_object, Oracle) if Oracle is not a Python object reference.

geometry_connect(Oracle) :-
    (   py_is_object(Oracle)
    ->  retractall(oracle_(_)),
        assertz(oracle_(Oracle))
    ;   throw(error(type_error(py_object, Oracle), _))
    ).
:- det(geometry_connect/1).

%!  geometry_disconnect is det.
%
%   Forget the oracle; geometric questions answer `unknown` again.

geometry_disconnect :-
    retractall(oracle_(_)).
:- det(geometry_disconnect/0).

%!  geometry_connected is semidet.
%
%   True when an oracle is connected.

geometry_connected :-
    oracle_(_).

%!  geometric_property(+Query, -Answer) is det.
%
%   Answer (`true`, `false` or `unknown`) to Query, one of
%
%     - reachable(+Arm, +[X,Y,Z], +Grasp): from the robot's current base pose
%     - within_reach(+Arm, +[X,Y,Z], +Grasp): the same, where the hand may touch
%       what it is about to grip (a grip point)
%     - reachable_from(+Arm, +[BX,BY,BYaw], +[X,Y,Z], +Grasp): from another base pose
%     - within_reach_from(+Arm, +[BX,BY,BYaw], +[X,Y,Z], +Grasp): a grip point from
%       another base pose
%     - base_pose_free(+X, +Y)
%     - visible(+[X,Y,Z])
%     - collision_free(+Arm, +Points): a list of [X,Y,Z] the hand passes through
%
%   Errors raised by the oracle propagate as Python exceptions.
%
%   @error domain_error(geometric_query, Query) for another query.

geometric_property(Query, Answer) :-
    must_be(nonvar, Query),
    answer(Query, Answer0),
    Answer = Answer0.
:- det(geometric_property/2).

answer(Query, Answer) :-
    (   query_call(Query, Method, Call)
    ->  true
    ;   domain_error(geometric_query, Query)
    ),
    (   oracle_(Oracle),
        py_call(builtins:hasattr(Oracle, Method), @(true))
    ->  py_call(Oracle:Call, Result),
        truth(Result, Answer)
    ;   Answer = unknown
    ).

query_call(reachable(Arm, [X, Y, Z], Grasp), reachable,
           reachable(Arm, X, Y, Z, Grasp)).
query_call(within_reach(Arm, [X, Y, Z], Grasp), within_reach,
           within_reach(Arm, X, Y, Z, Grasp)).
query_call(reachable_from(Arm, [BX, BY, BYaw], [X, Y, Z], Grasp), reachable_from,
           reachable_from(Arm, BX, BY, BYaw, X, Y, Z, Grasp)).
query_call(within_reach_from(Arm, [BX, BY, BYaw], [X, Y, Z], Grasp), within_reach_from,
           within_reach_from(Arm, BX, BY, BYaw, X, Y, Z, Grasp)).
query_call(base_pose_free(X, Y), base_pose_free,
           base_pose_free(X, Y)).
query_call(visible([X, Y, Z]), visible,
           visible(X, Y, Z)).
query_call(collision_free(Arm, Points), collision_free,
           collision_free(Arm, Points)).

truth(@(true), true) :- !.
truth(@(false), false) :- !.
truth(true, true) :- !.
truth(false, false) :- !.
truth(Other, _) :-
    throw(error(type_error(bool, Other), context(geometric_property/2, _))).
