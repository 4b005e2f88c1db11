:- module(beliefs,
          [ belief_percepts/3,          % +Percepts, +Time, -Objects
            belief_frame/3,             % +Percepts, +Time, -Expected
            believed_object/1,          % ?Object
            believed_instance/2,        % +Class, -Object
            must_be_object/1,           % +Object
            object_type/2,              % ?Object, ?Type
            object_pose/2,              % ?Object, -[X, Y, Z, Yaw]
            object_seen_at/2,           % ?Object, ?Time
            object_location/2,          % ?Object, ?Place
            objects_at/2,               % +Furniture, -Object
            object_moved/1,             % +Object
            object_moved_at/2,          % ?Object, ?Time
            object_placed/3,            % +Object, +[X, Y, Z], +Height
            objects_expected/2,         % +Seen, -Expected
            objects_unseen/1,           % +Objects
            object_stale/1,             % +Object
            object_unreached/1,         % +Object
            object_unreached/2,         % +Object, +How
            object_beyond_reach/1,      % ?Object
            object_out_of_reach/1,      % ?Object
            spot_unreached/1,           % +[X, Y, Z]
            spot_unreached_near/2,      % +X, +Y
            part_state/3,               % ?Part, ?Key, ?Value
            container_open/1,           % ?Container
            robot_state_update/1,       % +Dict
            robot_state/2,              % ?Key, ?Value
            robot_base_pose/1,          % -[X, Y, Yaw]
            hand/1,                     % ?Hand
            hand_holding/2,             % ?Hand, ?Object
            hand_free/1,                % ?Hand
            belief_holding/2,           % +Hand, +Object
            belief_released/1,          % +Hand
            belief_now/1,               % -Time
            failure_report/1,           % +Dict
            failure/5,                  % ?Id, ?Kind, ?Goal, ?Time, ?Context
            goal_outcome_report/1,      % +Dict
            goal_outcome/4,             % ?Id, ?Goal, ?Outcome, ?Time
            beliefs_reset/0,
            janus_value/2               % +Value, -Plain
          ]).
:- reexport(failure_kinds, [failure_kind/1]).
:- use_module(beliefs/clock, [belief_clock_reset/0]).
:- use_module(beliefs/robot, [robot_state_reset/0, robot_state_/2]).
:- use_module(beliefs/objects, [object_beliefs_reset/0]).
:- use_module(beliefs/parts, [part_states_reset/0]).
:- use_module(beliefs/reports, [reports_reset/0]).
:- use_module(beliefs/spots, [spot_beliefs_reset/0]).
:- use_module(beliefs/reach_marks, [reach_marks_reset/0]).
:- reexport(beliefs/janus_values, [janus_value/2]).
:- reexport(beliefs/clock, [belief_now/1]).
:- reexport(beliefs/robot,
            [ robot_state_update/1, robot_state/2, robot_base_pose/1, hand/1 ]).
:- reexport(beliefs/objects,
            [ believed_object/1, believed_instance/2, must_be_object/1, object_type/2,
              object_pose/2, object_seen_at/2, object_location/2, object_place/2,
              objects_at/2,
              object_moved/1, object_moved_at/2, object_stale/1, hand_holding/2,
              hand_free/1, belief_holding/2, belief_released/1, object_placed/3,
              objects_expected/2, objects_unseen/1
            ]).
:- reexport(beliefs/parts, [part_state/3, container_open/1]).
:- reexport(beliefs/reach_marks,
            [ object_unreached/1, object_unreached/2, object_beyond_reach/1,
              object_out_of_reach/1 ]).
:- reexport(beliefs/spots, [spot_unreached/1, spot_unreached_near/2]).
:- reexport(beliefs/percepts, [belief_percepts/3, belief_frame/3]).
:- reexport(beliefs/reports,
            [ failure_report/1, failure/5, goal_outcome_report/1, goal_outcome/4 ]).

/** <module> Beliefs: what the robot believes now, from percepts and reports

Percepts arrive as dicts (from Python through janus: tag `py`, `None` as `@none`,
booleans as `@true`/`@false`, tuples as `-` terms):

    _{type: cup, pose: [X, Y, Z, Yaw], properties: _{colour: red}, name: @none}

A percept without a name is an object.  Data association matches it to the nearest
believed object of the same type within association_distance/1 (a spatial hash by
cell keeps this constant time), else a new object `Type_N` is believed.  Its place
(`in(cupboard)`, `on(table)`) is derived from the pose and the semantic map.  A percept
with a name (`cupboard_door`) updates the state of that part of the semantic map
(angle or position, and with it open/closed).

Believed objects are indexed by every class above their type, most recently perceived
first, so "the latest cup" is the first clause of an indexed fact, whatever the number
of objects.  Robot state facts are updated in place: one clause per key, retracted and
asserted, so clause counts (and SWI-Prolog's JIT indexes) stay stable tick after tick.

This module re-exports the predicates of the modules that do the work:
beliefs/percepts.pl (data association), beliefs/objects.pl (objects and what the hands
hold), beliefs/parts.pl (doors and drawers), beliefs/robot.pl (robot state),
beliefs/reach_marks.pl (things the hands failed to get), beliefs/spots.pl (spots the
arm did not reach), beliefs/reports.pl (failures and goal outcomes), beliefs/clock.pl
(the latest time)
and beliefs/janus_values.pl (Python values).  It imports robot_state_/2, the store of
the robot state, so that its clause count can be watched as `beliefs:robot_state_/2`.

    ?- belief_percepts([_{type: cup, pose: [4.3, 3.7, 0.95, 0.0],
                          properties: _{colour: red, status: clean}, name: @none}],
                       10.0, Objects),
       object_location(cup_1, Place).
    Objects = [cup_1],
    Place = in(cupboard).
*/

%!  beliefs_reset is det.
%
%   Forget every belief: objects, part states, robot state, holdings, reports.  The
%   semantic map stays.  The erased clauses are collected at once, so that a run after
%   a large one does not walk their remains.

beliefs_reset :-
    object_beliefs_reset,
    part_states_reset,
    robot_state_reset,
    belief_clock_reset,
    reports_reset,
    spot_beliefs_reset,
    reach_marks_reset,
    garbage_collect_clauses.            % drop the erased clauses from the indexes now
:- det(beliefs_reset/0).
