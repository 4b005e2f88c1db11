:- module(belief_robot,
          [ robot_state_update/1,       % +Dict
            robot_state/2,              % ?Key, ?Value
            robot_base_pose/1,          % -[X, Y, Yaw]
            hand_position/2,            % ?Hand, -[X, Y, Z]
            hand/1,                     % ?Hand
            robot_state_reset/0,
            robot_state_/2              % ?Key, ?Value
          ]).
:- use_module(library(error), [type_error/2]).
:- use_module(library(lists), [member/2]).
:- use_module(janus_values, [janus_value/2]).
:- use_module(clock, [advance_time/1]).

/** <module> Robot state: the robot's latest report of itself, and its hands

One clause per key of the robot state, replaced in place tick after tick, so that
clause counts (and SWI-Prolog's JIT indexes) stay stable.

    ?- robot_state_update(_{time: 1.0, base: _{x: 1.0, y: 2.0, yaw: 0.5}}),
       robot_base_pose(B).
    B = [1.0, 2.0, 0.5].
*/

%!  robot_state_(?Key, ?Value) is nondet.
%
%   The store behind robot_state/2: one clause per key.  Exported so that its clause
%   count can be watched (as `beliefs:robot_state_/2`); update it with
%   robot_state_update/1 only.

:- dynamic
    robot_state_/2.

%!  robot_state_update(+Dict) is det.
%
%   Record the robot state of this control tick.  Every key of Dict is kept (one
%   clause per key, replaced in place).  Keys the KB reads: `time` (s), `base`
%   (`[X, Y, Yaw]` or `_{x:, y:, yaw:}`), `hand_positions` (`_{left: [X,Y,Z], right:
%   [X,Y,Z]}`, optional); others (fingers, touch, joints, camera) are kept for plans.
%   Python values (`@true`, tuples) are turned into plain Prolog values.
%
%   @error type_error(dict, Dict).

robot_state_update(Dict) :-
    (   is_dict(Dict)
    ->  true
    ;   type_error(dict, Dict)
    ),
    janus_value(Dict, Plain),
    dict_pairs(Plain, _, Pairs),
    forall(member(Key-Value0, Pairs),
           ( state_value(Key, Value0, Value),
             (   retract(robot_state_(Key, _))
             ->  true
             ;   true
             ),
             assertz(robot_state_(Key, Value))
           )),
    (   get_dict(time, Plain, Time),
        number(Time)
    ->  advance_time(Time)
    ;   true
    ).
:- det(robot_state_update/1).

state_value(base, Base, [X, Y, Yaw]) :-
    is_dict(Base),
    !,
    get_dict(x, Base, X),
    get_dict(y, Base, Y),
    get_dict(yaw, Base, Yaw).
state_value(_, Value, Value).

%!  robot_state(?Key, ?Value) is nondet.
%
%   The latest value of Key reported by robot_state_update/1.

robot_state(Key, Value) :-
    robot_state_(Key, Value).

%!  robot_base_pose(-Pose) is semidet.
%
%   Pose `[X, Y, Yaw]` of the robot's base from the latest robot state.

robot_base_pose(Pose) :-
    robot_state_(base, Pose).

%!  hand_position(?Hand, -Position) is nondet.
%
%   Position `[X, Y, Z]` of Hand from the latest robot state (key `hand_positions`);
%   fails when the robot state does not say.

hand_position(Hand, [X, Y, Z]) :-
    robot_state_(hand_positions, Positions),
    is_dict(Positions),
    get_dict(Hand, Positions, [X, Y, Z]).

%!  hand(?Hand) is nondet.
%
%   The robot's hands.

hand(left).
hand(right).

%!  robot_state_reset is det.
%
%   Forget the robot state.

robot_state_reset :-
    retractall(robot_state_(_, _)).
:- det(robot_state_reset/0).
