:- module(belief_objects,
          [ believed_object/1,          % ?Object
            believed_instance/2,        % +Class, -Object
            must_be_object/1,           % +Object
            object_type/2,              % ?Object, ?Type
            object_pose/2,              % ?Object, -[X, Y, Z, Yaw]
            object_seen_at/2,           % ?Object, ?Time
            object_location/2,          % ?Object, ?Place
            object_place/2,             % ?Object, ?Place
            objects_at/2,               % +Furniture, -Object
            object_moved/1,             % +Object
            object_moved_at/2,          % ?Object, ?Time
            object_stale/1,             % +Object
            object_stored_position/2,   % ?Object, -[X, Y, Z]
            hand_holding/2,             % ?Hand, ?Object
            hand_free/1,                % ?Hand
            belief_holding/2,           % +Hand, +Object
            belief_released/1,          % +Hand
            association_distance/1,     % -Metres
            held_association_distance/1, % -Metres
            held_near/2,                % +Object, +[X, Y, Z]
            object_candidate/4,         % +Type, +X, +Y, -Object
            object_new_name/2,          % +Type, -Object
            object_add/5,               % +Object, +Type, +[X, Y, Z, Yaw], +Time, +Props
            object_update/5,            % +Object, +Type, +[X, Y, Z, Yaw], +Time, +Props
            objects_shifted/3,          % +Furniture, +DX, +DY
            object_placed/3,            % +Object, +[X, Y, Z], +Height
            objects_expected/2,         % +Seen, -Expected
            objects_unseen/1,           % +Objects
            unseen_frames/1,            % -Frames
            object_beliefs_reset/0
          ]).
:- use_module(library(error), [must_be/2, domain_error/2, existence_error/2]).
:- use_module(library(lists), [member/2]).
:- use_module(library(apply), [maplist/2]).
:- use_module('../ontology', [subclass_of/2, object_property/3]).
:- use_module('../semantic_map', [furniture/2, part_of_star/2, place_at/2,
                                   articulation/3]).
:- use_module(robot, [robot_base_pose/1, hand_position/2, hand/1]).
:- use_module(clock, [belief_now/1]).

/** <module> Object beliefs: the objects the robot believes in, and what its hands hold

Each believed object has a type, a pose, the time it was last perceived, properties
and a place (`in(cupboard)`, `on(table)`) derived from the pose and the semantic map.
Objects are indexed by every class above their type, most recently perceived first,
so "the latest cup" is the first clause of an indexed fact, whatever the number of
objects; and by the cell of a spatial hash, so that data association (percepts.pl)
looks at the neighbourhood of a percept only.  An object in a hand moves with it.

    ?- object_add(cup_1, cup, [4.3, 3.7, 0.95, 0.0], 10.0, [colour-red]),
       object_location(cup_1, Place).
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
    unseen_/2,                      % Object, Frames its place was seen empty in a row
    fallen_/1,                      % Object, once seen on the floor
    holding_/3.                     % Hand, Object, Grip

:- multifile
    ontology:individual_type/2,
    ontology:individual_property/3.
ontology:individual_type(Object, Type) :-
    belief_(Object, Type, _, _, _, _, _).
ontology:individual_property(Object, Key, Value) :-
    belief_property_(Object, Key, Value).

%!  association_distance(-Metres) is det.
%
%   A percept further than this from every believed object of its type is a new object.

association_distance(0.12).

%!  held_association_distance(-Metres) is det.
%
%   A percept this near the pose believed for a held object of its type is that object.

held_association_distance(0.25).

%!  held_near(+Object, +Point) is semidet.
%
%   Point is within the held association distance, plus half the diagonal of Object's
%   size, of a hand that holds Object: where a held thing may be seen however it has
%   turned in the hand (a pot tipped over with both wrists swings up around them, away
%   from the pose believed for it).

held_near(Object, [X, Y, Z]) :-
    held_association_distance(Held),
    (   object_property(Object, size, [SX, SY, SZ]) -> Half is sqrt(SX*SX + SY*SY + SZ*SZ)/2 ; Half = 0.1 ),
    R is Held + Half,
    holding_(Hand, Object, _),
    hand_position(Hand, [HX, HY, HZ]),
    (X - HX)**2 + (Y - HY)**2 + (Z - HZ)**2 =< R*R,
    !.

:- table ancestors/2 as incremental.
ancestors(Type, Classes) :-
    findall(C, subclass_of(Type, C), Classes).

% ---------------------------------------------------------------- the store

%!  object_candidate(+Type, +X, +Y, -Object) is nondet.
%
%   Object is a believed object of Type in the cells of the spatial hash around
%   (X, Y), or one held by a hand wherever it is.  Every object of Type within
%   association_distance/1 of (X, Y) is among them.

object_candidate(Type, X, Y, Object) :-
    cell_coords(X, Y, IX, IY),
    member(DX, [-1, 0, 1]),
    member(DY, [-1, 0, 1]),
    CX is IX + DX,
    CY is IY + DY,
    cell_key(CX, CY, Key),
    cell_(Key, Object),
    belief_(Object, Type, _, _, _, _, _).
object_candidate(Type, _, _, Object) :-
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

%!  object_new_name(+Type, -Object) is det.
%
%   Object is a fresh name `Type_N` for a new object of Type: neither a believed object
%   nor a part of the semantic map.

object_new_name(Type, Object) :-
    (   retract(name_counter_(Type, N0))
    ->  true
    ;   N0 = 0
    ),
    N is N0 + 1,
    assertz(name_counter_(Type, N)),
    format(atom(Candidate), '~w_~d', [Type, N]),
    (   ( belief_(Candidate, _, _, _, _, _, _) ; furniture(Candidate, _) )
    ->  object_new_name(Type, Object)
    ;   Object = Candidate
    ).
:- det(object_new_name/2).

%!  object_add(+Object, +Type, +Pose, +Time, +Properties) is det.
%!  object_update(+Object, +Type, +Pose, +Time, +Properties) is det.
%
%   Believe in a new Object of Type, or that the believed Object of Type is now at
%   `Pose = [X, Y, Z, Yaw]`, perceived at Time; Properties are Key-Value pairs that
%   replace the values the object had for these keys.  A held object keeps its place
%   in the hand.

object_add(Object, Type, [X, Y, Z, Yaw], Time, Props) :-
    assertz(belief_(Object, Type, X, Y, Z, Yaw, Time)),
    set_properties(Object, Props),
    ancestors(Type, Classes),
    forall(member(C, Classes), asserta(class_member_(C, Object))),
    point_cell(X, Y, Key),
    assertz(cell_(Key, Object)),
    set_place(Object, [X, Y, Z]).

object_update(Object, Type, [X, Y, Z, Yaw], Time, Props) :-
    once(retract(belief_(Object, Type, X0, Y0, _, _, _))),
    assertz(belief_(Object, Type, X, Y, Z, Yaw, Time)),
    set_properties(Object, Props),
    ancestors(Type, Classes),
    forall(member(C, Classes),
           (   once(class_member_(C, Object0)),
               Object0 == Object
           ->  true                         % the most recent of its class already
           ;   once(retract(class_member_(C, Object))),
               asserta(class_member_(C, Object))
           )),
    moved_in_index(Object, X0, Y0, [X, Y, Z]).
:- det(object_add/5).
:- det(object_update/5).

%!  objects_shifted(+Furniture, +DX, +DY) is det.
%
%   The things believed in Furniture (a drawer pulled out or pushed in) moved with it
%   by DX, DY, although nobody saw them move: their poses follow, their time of being
%   seen stays.  Those seen just now are where they were seen.

objects_shifted(Furniture, DX, DY) :-
    belief_now(Now),
    findall(O, ( at_member_(Furniture, O),
                 \+ holding_(_, O, _),
                 \+ belief_(O, _, _, _, _, _, Now) ), Objects0),
    sort(Objects0, Objects),
    forall(member(O, Objects), object_shifted(O, DX, DY)).
:- det(objects_shifted/3).

%!  unseen_frames(-Frames) is det.
%
%   A believed object whose place the camera has seen empty in this many frames in a
%   row is no longer believed (once would take a misdetection for an empty place).

unseen_frames(3).

%!  objects_expected(+Seen, -Expected) is det.
%
%   Expected holds `[Object, X, Y, Z]` for each believed object that no hand holds,
%   that is not in Seen (the objects associated with this frame's percepts) and was
%   last seen more than two seconds ago: where the camera should see it if it is there.
%   The objects in Seen are seen where believed.  A thing in a drawer is expected only
%   in a frame that also sees the drawer (Seen holds the names of the parts seen): a
%   drawer pulled or pushed behind the robot's own hand carries its contents along, and
%   only its percept says how far.

objects_expected(Seen, Expected) :-
    forall(( member(O, Seen), unseen_(O, _) ), retractall(unseen_(O, _))),
    belief_now(Now),
    unseen_grace(Grace),
    findall([O, X, Y, Z],
            ( belief_(O, _, X, Y, Z, _, T),
              Now - T > Grace,
              \+ memberchk(O, Seen),
              \+ holding_(_, O, _),
              \+ in_drawer_unseen(O, Seen) ),
            Expected).

in_drawer_unseen(Object, Seen) :-
    at_member_(Drawer, Object),
    articulation(Drawer, prismatic, _),
    \+ memberchk(Drawer, Seen).

% A thing seen (or put down) this recently is not looked for yet: one just let go may
% still be settling, or hidden behind the arm that let it go.
unseen_grace(2.0).
:- det(objects_expected/2).

%!  objects_unseen(+Objects) is det.
%
%   The camera saw the places of Objects empty in this frame (it looked at where each is
%   believed and nothing stood in the way): after unseen_frames/1 such frames in a row
%   an object is no longer believed.

objects_unseen(Objects) :-
    unseen_frames(Limit),
    forall(member(O, Objects),
           (   belief_(O, _, _, _, _, _, _)
           ->  (   retract(unseen_(O, N0)) -> true ; N0 = 0 ),
               N is N0 + 1,
               (   N >= Limit
               ->  object_forget(O)
               ;   assertz(unseen_(O, N))
               )
           ;   true
           )).
:- det(objects_unseen/1).

object_forget(Object) :-
    retractall(belief_(Object, _, _, _, _, _, _)),
    retractall(belief_property_(Object, _, _)),
    retractall(class_member_(_, Object)),
    retractall(cell_(_, Object)),
    retractall(place_(Object, _)),
    retractall(at_member_(_, Object)),
    retractall(moved_(Object, _)),
    retractall(fallen_(Object)),
    retractall(unseen_(Object, _)).

%!  object_placed(+Object, +Spot, +Height) is det.
%
%   The robot has put Object (Height tall) down on the surface point Spot = [X, Y, Z]:
%   it is believed there, as if seen now, until a percept says otherwise.

object_placed(Object, [X, Y, Z], Height) :-
    must_be_object(Object),
    belief_now(Now),
    once(retract(belief_(Object, Type, X0, Y0, _, Yaw, _))),
    CZ is Z + Height/2,
    assertz(belief_(Object, Type, X, Y, CZ, Yaw, Now)),
    moved_in_index(Object, X0, Y0, [X, Y, CZ]).
:- det(object_placed/3).

% The spatial hash and the place of Object, believed at [X, Y, Z] now and at X0, Y0
% before (a held object keeps its place in the hand).
moved_in_index(Object, X0, Y0, [X, Y, Z]) :-
    point_cell(X0, Y0, Key0),
    point_cell(X, Y, Key),
    (   Key0 == Key
    ->  true
    ;   once(retract(cell_(Key0, Object))),
        assertz(cell_(Key, Object))
    ),
    (   holding_(_, Object, _)
    ->  true
    ;   set_place(Object, [X, Y, Z])
    ).

object_shifted(Object, DX, DY) :-
    once(retract(belief_(Object, Type, X0, Y0, Z, Yaw, Seen))),
    X is X0 + DX,
    Y is Y0 + DY,
    assertz(belief_(Object, Type, X, Y, Z, Yaw, Seen)),
    moved_in_index(Object, X0, Y0, [X, Y, Z]).

% A thing once seen on the floor is dirty, however clean it looks.
set_properties(Object, Pairs) :-
    forall(( member(Key-Value, Pairs),
             \+ ( Key == status, fallen_(Object) ) ),
           (   belief_property_(Object, Key, Old),
               Old == Value
           ->  true
           ;   retractall(belief_property_(Object, Key, _)),
               assertz(belief_property_(Object, Key, Value))
           )).

set_place(Object, Point) :-
    (   place_at(Point, Place)
    ->  true
    ;   Place = unknown
    ),
    retractall(place_(Object, _)),
    assertz(place_(Object, Place)),
    (   Place == on(floor),
        \+ fallen_(Object)
    ->  assertz(fallen_(Object)),
        retractall(belief_property_(Object, status, _)),
        assertz(belief_property_(Object, status, dirty))
    ;   true
    ),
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
%   it keeps its offset to the hand, else its offset to the robot's base; both offsets
%   are in the frame of the robot's heading, so that a thing held by its rim (a plate,
%   a colander) turns with the robot instead of keeping its offset in the room.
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

held_pose(hand(Hand, U, V, DZ, DYaw), _, [X, Y, Z, Yaw]) :-
    hand_position(Hand, [HX, HY, HZ]),
    robot_base_pose([_, _, BYaw]),
    !,
    X is HX + cos(BYaw)*U - sin(BYaw)*V,
    Y is HY + sin(BYaw)*U + cos(BYaw)*V,
    Z is HZ + DZ,
    Yaw is BYaw + DYaw.
held_pose(base(U, V, DZ, DYaw, _), [_, _, Z0, _], [X, Y, Z, Yaw]) :-
    robot_base_pose([BX, BY, BYaw]),
    !,
    X is BX + cos(BYaw)*U - sin(BYaw)*V,
    Y is BY + sin(BYaw)*U + cos(BYaw)*V,
    Z is Z0 + DZ,
    Yaw is BYaw + DYaw.
held_pose(_, Pose, Pose).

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
    ;   believed_object(Object)    % each object in turn, not only the first one held
    ),
    (   holding_(Hand, Object, _)
    ->  Place = in_hand(Hand)
    ;   place_(Object, Place)
    ).

%!  object_place(?Object, ?Place) is nondet.
%
%   Place is where Object stands, as object_location/2 says it, or, while a hand holds
%   it, where it stood when it was taken (a pot lifted out of the sink must first rise
%   over the sink's rim).

object_place(Object, Place) :-
    place_(Object, Place).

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

%!  object_stored_position(?Object, -Position) is nondet.
%
%   The position [X, Y, Z] stored for Object: where it was last seen or put, also while
%   a hand holds it (object_pose/2 gives where the hand has taken it).

object_stored_position(Object, [X, Y, Z]) :-
    belief_(Object, _, X, Y, Z, _, _).

% ---------------------------------------------------------------- hands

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

grip(Hand, [X, Y, Z, Yaw], hand(Hand, U, V, DZ, DYaw)) :-
    hand_position(Hand, [HX, HY, HZ]),
    robot_base_pose([_, _, BYaw]),
    !,
    DX is X - HX,
    DY is Y - HY,
    U is cos(BYaw)*DX + sin(BYaw)*DY,
    V is -sin(BYaw)*DX + cos(BYaw)*DY,
    DZ is Z - HZ,
    DYaw is Yaw - BYaw.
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

%!  object_beliefs_reset is det.
%
%   Forget every object, every holding and every object name used.

object_beliefs_reset :-
    maplist(retractall,
            [ belief_(_, _, _, _, _, _, _), belief_property_(_, _, _),
              class_member_(_, _), cell_(_, _), place_(_, _), at_member_(_, _),
              name_counter_(_, _), moved_(_, _), unseen_(_, _), fallen_(_),
              holding_(_, _, _)
            ]).
:- det(object_beliefs_reset/0).
