:- module(belief_percepts,
          [ belief_percepts/3,          % +Percepts, +Time, -Objects
            belief_frame/3              % +Percepts, +Time, -Expected
          ]).
:- use_module(library(error), [must_be/2, domain_error/2, type_error/2]).
:- use_module(library(apply), [maplist/2, maplist/3, foldl/5, include/3]).
:- use_module('../ontology', [must_be_class/1, object_property/3]).
:- use_module(janus_values, [janus_value/2]).
:- use_module(clock, [advance_time/1]).
:- use_module(objects, [association_distance/1, held_association_distance/1, held_near/2,
                        object_candidate/4, object_pose/2, hand_holding/2,
                        object_new_name/2, object_add/5, object_update/5,
                        objects_expected/2]).
:- use_module(parts, [part_percept/2]).

/** <module> Percepts: what the camera saw, associated with what the robot believes

Percepts arrive as dicts (from Python through janus: tag `py`, `None` as `@none`,
booleans as `@true`/`@false`, tuples as `-` terms):

    _{type: cup, pose: [X, Y, Z, Yaw], properties: _{colour: red}, name: @none}

A percept without a name is an object.  Data association matches it to the nearest
believed object of the same type within association_distance/1 (a spatial hash by
cell keeps this constant time), else a new object `Type_N` is believed.  A percept
with a name (`cupboard_door`) updates the state of that part of the semantic map.

    ?- belief_percepts([_{type: cup, pose: [4.3, 3.7, 0.95, 0.0],
                          properties: _{colour: red, status: clean}, name: @none}],
                       10.0, Objects).
    Objects = [cup_1].
*/

%!  belief_percepts(+Percepts, +Time, -Objects) is det.
%
%   Update the beliefs from Percepts (a list of dicts) perceived at Time.  Objects holds,
%   for each percept in order, the believed object it was associated with (or the name of
%   the furniture part it updated).  Two percepts of one call never go to one object.
%
%   @error type_error(list, Percepts), type_error(number, Time).
%   @error type_error(dict, P) for a percept that is not a dict;
%          existence_error(key, Key, P) when it lacks `type` or `pose`;
%          domain_error(class, T) for a type the ontology does not know;
%          domain_error(pose, Pose) for a pose that is not 3 or 4 numbers;
%          existence_error(furniture, Name) for a named percept the map does not know.

belief_percepts(Percepts, Time, Objects) :-
    must_be(list, Percepts),
    must_be(number, Time),
    advance_time(Time),
    include(named_percept, Percepts, Parts),
    maplist(part_update, Parts),        % a drawer's contents move with it first
    foldl(percept_object(Time), Percepts, Objects, [], _).
:- det(belief_percepts/3).

%!  belief_frame(+Percepts, +Time, -Expected) is det.
%
%   belief_percepts/3 for one camera frame, and the believed objects it did not see
%   with where they should be (objects_expected/2), for the camera to tell whether it
%   sees their places empty (objects_unseen/1).

belief_frame(Percepts, Time, Expected) :-
    belief_percepts(Percepts, Time, Objects),
    objects_expected(Objects, Expected).
:- det(belief_frame/3).

percept_object(Time, Percept, Object, Used, [Object|Used]) :-
    (   is_dict(Percept)
    ->  true
    ;   type_error(dict, Percept)
    ),
    percept_key(Percept, type, Type),
    (   percept_name(Percept, Name)
    ->  Object = Name                   % updated by part_update/1 before the objects
    ;   must_be_class(Type),
        percept_key(Percept, pose, Pose0),
        percept_pose(Pose0, Pose),
        percept_properties(Percept, Props),
        (   associate(Type, Pose, Props, Used, Known)
        ->  Object = Known,
            object_update(Object, Type, Pose, Time, Props)
        ;   object_new_name(Type, Object),
            object_add(Object, Type, Pose, Time, Props)
        )
    ).

% A percept with a name is of a part of the semantic map (a door, a drawer, a device).
percept_name(Percept, Name) :-
    is_dict(Percept),
    get_dict(name, Percept, Name0),
    janus_value(Name0, Name),
    Name \== none, Name \== null, Name \== 'None', Name \== ''.

named_percept(Percept) :-
    percept_name(Percept, _).

part_update(Percept) :-
    percept_name(Percept, Name),
    percept_properties(Percept, Pairs),
    part_percept(Name, Pairs).

percept_key(Percept, Key, Value) :-
    (   get_dict(Key, Percept, Value0)
    ->  janus_value(Value0, Value)
    ;   throw(error(existence_error(key, Key, Percept), _))
    ).

percept_pose(Pose0, Pose) :-
    (   is_list(Pose0),
        maplist([N]>>number(N), Pose0),
        (   Pose0 = [X, Y, Z, Yaw]
        ->  true
        ;   Pose0 = [X, Y, Z],
            Yaw = 0.0
        )
    ->  maplist([N, F]>>(F is float(N)), [X, Y, Z, Yaw], Pose)
    ;   domain_error(pose, Pose0)
    ).

percept_properties(Percept, Pairs) :-
    (   get_dict(properties, Percept, Props0),
        janus_value(Props0, Props),
        is_dict(Props)
    ->  dict_pairs(Props, _, Pairs)
    ;   Pairs = []
    ).

% The nearest believed object of Type within the association distance, not yet used
% by this batch of percepts, and not believed to differ from the percept in a property
% a thing keeps (identity_property/1).  Held objects are candidates wherever they are,
% within the held association distance of the pose believed for them or near a hand
% that holds them (held_near/2): a held thing turns with the wrist and shifts in the
% fingers, which the belief of its pose does not follow.
associate(Type, [X, Y, Z, _], Props, Used, Object) :-
    association_distance(Free),
    held_association_distance(Held),
    findall(D-O,
            ( object_candidate(Type, X, Y, O),
              \+ memberchk(O, Used),
              object_pose(O, [OX, OY, OZ, _]),
              D is sqrt((OX-X)**2 + (OY-Y)**2 + (OZ-Z)**2),
              (   hand_holding(_, O) -> ( D =< Held -> true ; held_near(O, [X, Y, Z]) ) ; D =< Free ),
              \+ differs_in_identity(O, Props)
            ),
            Pairs),
    keysort(Pairs, [_-Object|_]).

%   identity_property(?Name): a property a thing keeps, whatever happens to it: a
%   percept that differs from a believed object in one is of another thing (a red plate
%   on the shelf seen beside the blue one the hand takes out past it).
identity_property(colour).

differs_in_identity(Object, Props) :-
    identity_property(Name),
    memberchk(Name-Seen, Props),
    object_property(Object, Name, Believed),
    Believed \== Seen.
