:- module(beliefs,
          [ belief_percepts/3,          % +Percepts, +Time, -Objects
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
            object_stale/1,             % +Object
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
            failure_kind/1,             % ?Kind
            failure_report/1,           % +Dict
            failure/5,                  % ?Id, ?Kind, ?Goal, ?Time, ?Context
            goal_outcome_report/1,      % +Dict
            goal_outcome/4,             % ?Id, ?Goal, ?Outcome, ?Time
            beliefs_reset/0,
            janus_value/2               % +Value, -Plain
          ]).
:- use_module(library(error), [must_be/2, domain_error/2, existence_error/2,
                               type_error/2]).
:- use_module(library(lists), [member/2, max_member/2]).
:- use_module(library(apply), [maplist/3, foldl/4, exclude/3]).
:- use_module(library(pairs), [pairs_keys_values/3]).
:- use_module(ontology, [subclass_of/2, must_be_class/1]).
:- use_module(semantic_map, [furniture/2, part_of_star/2, place_at/2, articulation/3,
                             door_of/2, container_region/4]).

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

    ?- belief_percepts([_{type: cup, pose: [4.3, 3.7, 0.95, 0.0],
                          properties: _{colour: red, status: clean}, name: @none}],
                       10.0, Objects),
       object_location(cup_1, Place).
    Objects = [cup_1],
    Place = in(cupboard).
*/

:- dynamic
    belief_/7,                      % Object, Type, X, Y, Z, Yaw, Time
    belief_property_/3,             % Object, Key, Value
    class_member_/2,                % Class, Object (most recent first)
    cell_/2,                        % CellKey, Object
    place_/2,                       % Object, Place
    at_member_/2,                   % Furniture, Object (most recent first)
    name_counter_/2,                % Type, N
    moved_/2,                       % Object, Time
    part_state_/3,                  % Part, Key, Value
    robot_state_/2,                 % Key, Value
    holding_/3,                     % Hand, Object, Grip
    now_/1,                         % Time
    failure_/5,
    goal_outcome_/4.

:- multifile
    ontology:individual_type/2,
    ontology:individual_property/3.
ontology:individual_type(Object, Type) :-
    belief_(Object, Type, _, _, _, _, _).
ontology:individual_property(Object, Key, Value) :-
    belief_property_(Object, Key, Value).
ontology:individual_property(Part, Key, Value) :-
    furniture(Part, _),
    part_state(Part, Key, Value).

%!  association_distance(-Metres) is det.
%
%   A percept further than this from every believed object of its type is a new object.

association_distance(0.12).

% Thresholds above which an articulated part counts as open.
open_threshold(revolute, 0.15).
open_threshold(prismatic, 0.03).

:- table ancestors/2 as incremental.
ancestors(Type, Classes) :-
    findall(C, subclass_of(Type, C), Classes).

% ---------------------------------------------------------------- percepts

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
    foldl(percept_object(Time), Percepts, Objects, [], _).
:- det(belief_percepts/3).

percept_object(Time, Percept, Object, Used, [Object|Used]) :-
    (   is_dict(Percept)
    ->  true
    ;   type_error(dict, Percept)
    ),
    percept_key(Percept, type, Type),
    (   get_dict(name, Percept, Name0),
        janus_value(Name0, Name),
        Name \== none, Name \== null, Name \== 'None', Name \== ''
    ->  part_percept(Percept, Name, Object)
    ;   must_be_class(Type),
        percept_key(Percept, pose, Pose0),
        percept_pose(Pose0, Pose),
        percept_properties(Percept, Props),
        (   associate(Type, Pose, Used, Known)
        ->  Object = Known,
            update_object(Object, Type, Pose, Time, Props)
        ;   new_object_name(Type, Object),
            add_object(Object, Type, Pose, Time, Props)
        )
    ).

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

part_percept(Percept, Name, Name) :-
    (   furniture(Name, _)
    ->  true
    ;   existence_error(furniture, Name)
    ),
    percept_properties(Percept, Pairs),
    forall(member(Key-Value, Pairs), set_part_state(Name, Key, Value)),
    (   articulation(Name, Joint, _),
        joint_value(Pairs, Joint, Value)
    ->  open_threshold(Joint, Threshold),
        (   abs(Value) > Threshold
        ->  set_part_state(Name, state, open)
        ;   set_part_state(Name, state, closed)
        )
    ;   true
    ).

joint_value(Pairs, revolute, Value) :-
    memberchk(angle-Value, Pairs),
    number(Value).
joint_value(Pairs, prismatic, Value) :-
    member(Key, [position, extension, opening]),
    memberchk(Key-Value, Pairs),
    number(Value),
    !.

set_part_state(Part, Key, Value) :-
    retractall(part_state_(Part, Key, _)),
    assertz(part_state_(Part, Key, Value)).

% The nearest believed object of Type within the association distance, not yet used
% by this batch of percepts.  Held objects are candidates wherever they are.
associate(Type, [X, Y, Z, _], Used, Object) :-
    association_distance(Max),
    findall(D-O,
            ( candidate(Type, X, Y, O),
              \+ memberchk(O, Used),
              object_pose(O, [OX, OY, OZ, _]),
              D is sqrt((OX-X)**2 + (OY-Y)**2 + (OZ-Z)**2),
              D =< Max
            ),
            Pairs),
    keysort(Pairs, [_-Object|_]).

candidate(Type, X, Y, Object) :-
    cell_coords(X, Y, IX, IY),
    member(DX, [-1, 0, 1]),
    member(DY, [-1, 0, 1]),
    CX is IX + DX,
    CY is IY + DY,
    cell_key(CX, CY, Key),
    cell_(Key, Object),
    belief_(Object, Type, _, _, _, _, _).
candidate(Type, _, _, Object) :-
    holding_(_, Object, _),
    belief_(Object, Type, _, _, _, _, _).

cell_coords(X, Y, IX, IY) :-
    association_distance(C),
    IX is floor(X / C),
    IY is floor(Y / C).

cell_key(IX, IY, Key) :-
    Key is IX * 1000003 + IY.

point_cell(X, Y, Key) :-
    cell_coords(X, Y, IX, IY),
    cell_key(IX, IY, Key).

new_object_name(Type, Object) :-
    (   retract(name_counter_(Type, N0))
    ->  true
    ;   N0 = 0
    ),
    N is N0 + 1,
    assertz(name_counter_(Type, N)),
    format(atom(Candidate), '~w_~d', [Type, N]),
    (   ( belief_(Candidate, _, _, _, _, _, _) ; furniture(Candidate, _) )
    ->  new_object_name(Type, Object)
    ;   Object = Candidate
    ).

add_object(Object, Type, [X, Y, Z, Yaw], Time, Props) :-
    assertz(belief_(Object, Type, X, Y, Z, Yaw, Time)),
    set_properties(Object, Props),
    ancestors(Type, Classes),
    forall(member(C, Classes), asserta(class_member_(C, Object))),
    point_cell(X, Y, Key),
    assertz(cell_(Key, Object)),
    set_place(Object, [X, Y, Z]).

update_object(Object, Type, [X, Y, Z, Yaw], Time, Props) :-
    retract(belief_(Object, Type, X0, Y0, _, _, _)),
    assertz(belief_(Object, Type, X, Y, Z, Yaw, Time)),
    set_properties(Object, Props),
    ancestors(Type, Classes),
    forall(member(C, Classes),
           ( retract(class_member_(C, Object)),
             asserta(class_member_(C, Object))
           )),
    point_cell(X0, Y0, Key0),
    point_cell(X, Y, Key),
    (   Key0 == Key
    ->  true
    ;   retract(cell_(Key0, Object)),
        assertz(cell_(Key, Object))
    ),
    (   holding_(_, Object, _)
    ->  true
    ;   set_place(Object, [X, Y, Z])
    ).

set_properties(Object, Pairs) :-
    forall(member(Key-Value, Pairs),
           ( retractall(belief_property_(Object, Key, _)),
             assertz(belief_property_(Object, Key, Value))
           )).

set_place(Object, Point) :-
    (   place_at(Point, Place)
    ->  true
    ;   Place = unknown
    ),
    retractall(place_(Object, _)),
    assertz(place_(Object, Place)),
    retractall(at_member_(_, Object)),
    (   Place =.. [_, Where],
        Where \== floor
    ->  forall(part_of_star(Where, Whole), asserta(at_member_(Whole, Object)))
    ;   true
    ).

% ---------------------------------------------------------------- object queries

%!  believed_object(?Object) is nondet.
%
%   Object is believed to exist, most recently perceived first.

believed_object(Object) :-
    (   nonvar(Object)
    ->  belief_(Object, _, _, _, _, _, _)
    ;   class_member_(entity, Object)
    ).

%!  believed_instance(+Class, -Object) is nondet.
%
%   Object is a believed object whose type is Class or below it, most recently
%   perceived first.  Indexed on Class: the first answer costs the same for any number
%   of believed objects.

believed_instance(Class, Object) :-
    class_member_(Class, Object).

%!  must_be_object(+Object) is det.
%
%   @error instantiation_error if Object is unbound.
%   @error existence_error(object, Object) if Object is not a believed object.

must_be_object(Object) :-
    must_be(atom, Object),
    (   belief_(Object, _, _, _, _, _, _)
    ->  true
    ;   existence_error(object, Object)
    ).
:- det(must_be_object/1).

%!  object_type(?Object, ?Type) is nondet.
%
%   Object was perceived as a Type (a leaf class, as percepts name it).

object_type(Object, Type) :-
    belief_(Object, Type, _, _, _, _, _).

%!  object_pose(?Object, -Pose) is nondet.
%
%   Pose `[X, Y, Z, Yaw]` where Object is believed to be.  An object in a hand moves
%   with the hand: with the hand's position in the robot state (key `hand_positions`)
%   it keeps its offset to the hand, else its offset to the robot's base.
%
%   @error existence_error(object, Object) if Object is bound but not believed.

object_pose(Object, Pose) :-
    (   nonvar(Object)
    ->  must_be_object(Object)
    ;   true
    ),
    belief_(Object, _, X, Y, Z, Yaw, _),
    (   holding_(_, Object, Grip)
    ->  held_pose(Grip, [X, Y, Z, Yaw], Pose)
    ;   Pose = [X, Y, Z, Yaw]
    ).

held_pose(hand(Hand, DX, DY, DZ), [_, _, _, Yaw], [X, Y, Z, Yaw]) :-
    hand_position(Hand, [HX, HY, HZ]),
    !,
    X is HX + DX,
    Y is HY + DY,
    Z is HZ + DZ.
held_pose(base(U, V, DZ, DYaw, _), [_, _, Z0, _], [X, Y, Z, Yaw]) :-
    robot_base_pose([BX, BY, BYaw]),
    !,
    X is BX + cos(BYaw)*U - sin(BYaw)*V,
    Y is BY + sin(BYaw)*U + cos(BYaw)*V,
    Z is Z0 + DZ,
    Yaw is BYaw + DYaw.
held_pose(_, Pose, Pose).

hand_position(Hand, [X, Y, Z]) :-
    robot_state_(hand_positions, Positions),
    is_dict(Positions),
    get_dict(Hand, Positions, [X, Y, Z]).

%!  object_seen_at(?Object, ?Time) is nondet.
%
%   Object was last perceived at Time.

object_seen_at(Object, Time) :-
    belief_(Object, _, _, _, _, _, Time).

%!  object_location(?Object, ?Place) is nondet.
%
%   Place is `in(Container)`, `on(Surface)`, `on(floor)`, `in_hand(Hand)` or
%   `unknown`, derived from the believed pose and the semantic map.

object_location(Object, Place) :-
    (   nonvar(Object)
    ->  must_be_object(Object)
    ;   true
    ),
    (   holding_(Hand, Object, _)
    ->  Place = in_hand(Hand)
    ;   place_(Object, Place)
    ).

%!  objects_at(+Furniture, -Object) is nondet.
%
%   Object is on or in Furniture or a part of it (the hot plate is part of the worktop),
%   most recently perceived first.

objects_at(Furniture, Object) :-
    at_member_(Furniture, Object),
    \+ holding_(_, Object, _).

%!  object_moved(+Object) is det.
%
%   A failure says Object is not where it was believed: references to it made before
%   now are invalid, and it is stale until perceived again.
%
%   @error existence_error(object, Object) if Object is not believed.

object_moved(Object) :-
    must_be_object(Object),
    belief_now(Now),
    retractall(moved_(Object, _)),
    assertz(moved_(Object, Now)).
:- det(object_moved/1).

%!  object_moved_at(?Object, ?Time) is nondet.
%
%   object_moved/1 was last said of Object at Time.

object_moved_at(Object, Time) :-
    moved_(Object, Time).

%!  object_stale(+Object) is semidet.
%
%   Object was said to have moved and has not been perceived since.

object_stale(Object) :-
    moved_(Object, Moved),
    belief_(Object, _, _, _, _, _, Seen),
    Seen =< Moved.

%!  part_state(?Part, ?Key, ?Value) is nondet.
%
%   The believed state of a part of the semantic map: what its percepts said (e.g.
%   `angle`), and `state` (open or closed) for articulated parts, closed until a
%   percept says otherwise.

part_state(Part, Key, Value) :-
    part_state_(Part, Key, Value).
part_state(Part, state, closed) :-
    articulation(Part, _, _),
    \+ part_state_(Part, state, _).

%!  container_open(?Container) is nondet.
%
%   Container can be reached into: its door (or itself, for a drawer) is believed open,
%   or it has nothing to open (the sink).

container_open(Container) :-
    distinct(Container, container_region(Container, _, _, _)),
    (   door_of(Door, Container)
    ->  part_state(Door, state, open)
    ;   articulation(Container, _, _)
    ->  part_state(Container, state, open)
    ;   true
    ).

% ---------------------------------------------------------------- robot state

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

%!  hand(?Hand) is nondet.
%
%   The robot's hands.

hand(left).
hand(right).

%!  hand_holding(?Hand, ?Object) is nondet.
%
%   Hand is believed to hold Object.

hand_holding(Hand, Object) :-
    holding_(Hand, Object, _).

%!  hand_free(?Hand) is nondet.
%
%   Hand holds nothing.

hand_free(Hand) :-
    hand(Hand),
    \+ holding_(Hand, _, _).

%!  belief_holding(+Hand, +Object) is det.
%
%   Hand (left, right or both) now holds Object, which from now on moves with it.
%
%   @error domain_error(hand, Hand); existence_error(object, Object).

belief_holding(Hand, Object) :-
    must_be_hand_or_both(Hand, Hands),
    must_be_object(Object),
    object_pose(Object, [X, Y, Z, Yaw]),
    retractall(holding_(_, Object, _)),
    forall(member(H, Hands),
           ( retractall(holding_(H, _, _)),
             grip(H, [X, Y, Z, Yaw], Grip),
             assertz(holding_(H, Object, Grip))
           )).
:- det(belief_holding/2).

grip(Hand, [X, Y, Z, _], hand(Hand, DX, DY, DZ)) :-
    hand_position(Hand, [HX, HY, HZ]),
    !,
    DX is X - HX,
    DY is Y - HY,
    DZ is Z - HZ.
grip(_, [X, Y, Z, Yaw], base(U, V, 0.0, DYaw, Z)) :-
    robot_base_pose([BX, BY, BYaw]),
    !,
    DX is X - BX,
    DY is Y - BY,
    U is cos(BYaw)*DX + sin(BYaw)*DY,
    V is -sin(BYaw)*DX + cos(BYaw)*DY,
    DYaw is Yaw - BYaw.
grip(_, _, none).

%!  belief_released(+Hand) is det.
%
%   Hand (left, right or both) let go: what it held stays where the hand had it.
%
%   @error domain_error(hand, Hand).

belief_released(Hand) :-
    must_be_hand_or_both(Hand, Hands),
    forall(( member(H, Hands),
             holding_(H, Object, _)
           ),
           release(H, Object)).
:- det(belief_released/1).

release(Hand, Object) :-
    object_pose(Object, [X, Y, Z, Yaw]),
    retractall(holding_(Hand, Object, _)),
    (   holding_(_, Object, _)
    ->  true
    ;   retract(belief_(Object, Type, X0, Y0, _, _, Seen)),
        assertz(belief_(Object, Type, X, Y, Z, Yaw, Seen)),
        point_cell(X0, Y0, Key0),
        point_cell(X, Y, Key),
        retract(cell_(Key0, Object)),
        assertz(cell_(Key, Object)),
        set_place(Object, [X, Y, Z])
    ).

must_be_hand_or_both(Hand, Hands) :-
    must_be(atom, Hand),
    (   Hand == both
    ->  Hands = [left, right]
    ;   hand(Hand)
    ->  Hands = [Hand]
    ;   domain_error(hand, Hand)
    ).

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

advance_time(Time) :-
    (   now_(T0)
    ->  (   Time > T0
        ->  retract(now_(T0)),
            assertz(now_(Time))
        ;   true
        )
    ;   assertz(now_(Time))
    ).

% ---------------------------------------------------------------- reports

%!  failure_kind(?Kind) is nondet.
%
%   The failures the executive monitors (after the paper's eight).

:- multifile failure_kind/1.
failure_kind(entity_lost).
failure_kind(grip_failure).
failure_kind(object_not_found).
failure_kind(location_unreachable).
failure_kind(navigation_blocked).
failure_kind(container_stuck).
failure_kind(location_occupied).
failure_kind(hand_unavailable).

%!  failure_report(+Dict) is det.
%
%   Record a failure: keys `id`, `kind` (a failure_kind/1), `goal`, `time` and
%   optionally `context` (a dict).  Queried with failure/5.
%
%   @error type_error(dict, Dict); existence_error(key, Key, Dict);
%          domain_error(failure_kind, Kind).

failure_report(Dict) :-
    report_values(Dict, [id, kind, goal, time], [Id, Kind0, Goal, Time], Context),
    downcase_atom(Kind0, Kind),
    (   failure_kind(Kind)
    ->  true
    ;   domain_error(failure_kind, Kind0)
    ),
    must_be(number, Time),
    advance_time(Time),
    assertz(failure_(Id, Kind, Goal, Time, Context)).
:- det(failure_report/1).

%!  failure(?Id, ?Kind, ?Goal, ?Time, ?Context) is nondet.
%
%   A failure reported with failure_report/1, oldest first.

failure(Id, Kind, Goal, Time, Context) :-
    failure_(Id, Kind, Goal, Time, Context).

%!  goal_outcome_report(+Dict) is det.
%
%   Record how a goal ended: keys `id`, `goal`, `outcome` (succeeded, failed, skipped
%   or cancelled, in any case) and `time`.  Queried with goal_outcome/4.
%
%   @error type_error(dict, Dict); existence_error(key, Key, Dict);
%          domain_error(goal_outcome, Outcome).

goal_outcome_report(Dict) :-
    report_values(Dict, [id, goal, outcome, time], [Id, Goal, Outcome0, Time], _),
    downcase_atom(Outcome0, Outcome),
    (   memberchk(Outcome, [succeeded, failed, skipped, cancelled])
    ->  true
    ;   domain_error(goal_outcome, Outcome0)
    ),
    must_be(number, Time),
    advance_time(Time),
    assertz(goal_outcome_(Id, Goal, Outcome, Time)).
:- det(goal_outcome_report/1).

%!  goal_outcome(?Id, ?Goal, ?Outcome, ?Time) is nondet.
%
%   A goal outcome reported with goal_outcome_report/1, oldest first.

goal_outcome(Id, Goal, Outcome, Time) :-
    goal_outcome_(Id, Goal, Outcome, Time).

report_values(Dict0, Keys, Values, Context) :-
    (   is_dict(Dict0)
    ->  true
    ;   type_error(dict, Dict0)
    ),
    janus_value(Dict0, Dict),
    maplist(report_key(Dict), Keys, Values),
    (   get_dict(context, Dict, Context)
    ->  true
    ;   Context = _{}
    ).

report_key(Dict, Key, Value) :-
    (   get_dict(Key, Dict, Value)
    ->  true
    ;   throw(error(existence_error(key, Key, Dict), _))
    ).

%!  beliefs_reset is det.
%
%   Forget every belief: objects, part states, robot state, holdings, reports.  The
%   semantic map stays.  The erased clauses are collected at once, so that a run after
%   a large one does not walk their remains.

beliefs_reset :-
    maplist(retractall,
            [ belief_(_, _, _, _, _, _, _), belief_property_(_, _, _),
              class_member_(_, _), cell_(_, _), place_(_, _), at_member_(_, _),
              name_counter_(_, _), moved_(_, _), part_state_(_, _, _),
              robot_state_(_, _), holding_(_, _, _), now_(_), failure_(_, _, _, _, _),
              goal_outcome_(_, _, _, _)
            ]),
    garbage_collect_clauses.            % drop the erased clauses from the indexes now
:- det(beliefs_reset/0).

%!  janus_value(+Value, -Plain) is det.
%
%   Plain is Value with what Python hands over turned into plain Prolog: `@true`,
%   `@false`, `@none` become `true`, `false`, `none`; tuples (`A-B`, `-(A,B,C)`)
%   become lists; dict values are converted too.  Strings become atoms.

janus_value(Value, Plain) :-
    (   var(Value)
    ->  Plain = Value
    ;   Value = @(Constant)
    ->  Plain = Constant
    ;   string(Value)
    ->  atom_string(Plain, Value)
    ;   is_dict(Value)
    ->  dict_pairs(Value, Tag, Pairs0),
        pairs_keys_values(Pairs0, Keys, Values0),
        maplist(janus_value, Values0, Values),
        pairs_keys_values(Pairs, Keys, Values),
        dict_pairs(Plain, Tag, Pairs)
    ;   is_list(Value)
    ->  maplist(janus_value, Value, Plain)
    ;   compound(Value),
        compound_name_arity(Value, -, _)
    ->  Value =.. [_|Args0],
        maplist(janus_value, Args0, Plain)
    ;   Plain = Value
    ).
:- det(janus_value/2).
