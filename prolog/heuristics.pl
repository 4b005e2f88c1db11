:- module(heuristics,
          [ robot_parameter/2           % ?Name, ?Value
          ]).
:- use_module(library(lists), [member/2, append/3]).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module(library(apply), [maplist/3, foldl/4, include/3]).
:- use_module(library(pairs), [pairs_values/2]).
:- use_module(designators).
:- use_module(designators/entities, [entity_radius/2]).
:- use_module(beliefs).
:- use_module(semantic_map).
:- use_module(ontology).
:- use_module(articulations).
:- use_module(heuristics/cooking).

/** <module> Heuristics: the parameters that plans abstract from

The heuristic slot of a plan names goals of this module; they bind the plan's free
parameters (hand, standing pose, grip pose, trajectory, closing velocity, ...) from
the robot's beliefs, the semantic map and the designators, when the plan is expanded.
A heuristic that cannot supply a value throws the plan failure that says why, for
instance plan_failure(hand_unavailable, Context).

    ?- heuristics:view_pose(cupboard, Pose, Tilt).
*/

%!  robot_parameter(?Name, ?Value) is nondet.
%
%   Dimensions of the robot that the heuristics plan with (python/sim/b21_model.py).

robot_parameter(base_radius, 0.26).
robot_parameter(shoulder_lateral, 0.22).
robot_parameter(stand_off, 0.42).            % base centre to a furniture front, m
robot_parameter(view_distance, 1.0).         % base centre to a place being looked at, m
robot_parameter(camera_height, 1.45).
robot_parameter(camera_behind_centre, 0.12).
robot_parameter(finger_velocity, 0.05).      % m/s
robot_parameter(lift_height, 0.12).
robot_parameter(approach_height, 0.10).
robot_parameter(pose_tolerance, 0.05).
robot_parameter(yaw_tolerance, 0.1).

throw_failure(Kind, Context) :-
    throw(plan_failure(Kind, Context)).

% ---------------------------------------------------------------------------------------
% The robot's own state

robot_near_pose([X, Y, Yaw]) :-
    robot_base_pose([RX, RY, RYaw]),
    robot_parameter(pose_tolerance, Tol),
    robot_parameter(yaw_tolerance, YTol),
    hypot(X - RX, Y - RY, D),
    D =< Tol,
    (   var(Yaw) -> true
    ;   Yaw == null -> true
    ;   abs(atan2(sin(Yaw - RYaw), cos(Yaw - RYaw))) =< YTol
    ).

arm_idle(Hand) :-
    robot_state(idle, Idle),
    get_dict(Hand, Idle, true).

%   hand_position(+Hand, -Position): where the robot's state says the hand is.
hand_position(Hand, Position) :-
    (   robot_state(hand_positions, Hands),
        get_dict(Hand, Hands, Position)
    ->  true
    ;   throw_failure(hand_unavailable, _{hand: Hand, reason: "hand position unknown"})
    ).

hypot(DX, DY, D) :-
    D is sqrt(DX*DX + DY*DY).

opening_velocity(_Hand, V) :-
    robot_parameter(finger_velocity, V).

closing_velocity(_Entity, V) :-
    robot_parameter(finger_velocity, V).

gripping_end_velocity(_Entity, 0.0).

one_hand(Hand) :-
    Hand \== both.

%!  grasp_parts(+Grasp, -Type, -Yaw) is det.
%
%   A grasp term (top, side or grasp(Type, Yaw)) as the robot interface's grasp type
%   and yaw (null: the interface's default, the base's heading).

grasp_parts(grasp(Type, Yaw), Type, Yaw) :- !.
grasp_parts(Type, Type, null).

two_grasps(Left-Right, Left, Right) :- !.
two_grasps(Grasp, Grasp, Grasp).

% ---------------------------------------------------------------------------------------
% Designators and entities

%!  designator_id(+DesignatorOrId, -Id) is det.
%
%   The designator id of a description, made once per description in a run, so that
%   retries of a plan keep using (and excluding) the same designator.

:- dynamic designator_memo/2.

designator_id(Id, Id) :-
    atom(Id), !.
designator_id(Description, Id) :-
    (   designator_memo(Key, Id0), Key =@= Description
    ->  Id = Id0
    ;   designator_create(Description, Id),
        assertz(designator_memo(Description, Id))
    ).

designator_has_reference(Entity) :-
    designator_reference(Entity, _).

entity_object(Entity, Object) :-
    (   designator_reference(Entity, Object)
    ->  true
    ;   throw_failure(object_not_found, _{designator: Entity})
    ).

entity_in_hand(Entity, Hand) :-
    designator_reference(Entity, Object),
    (   Hand == any -> hand_holding(_, Object) ; hand_holding(Hand, Object) ).

entity_container(Entity, Container) :-
    entity_object(Entity, Object),
    (   object_location(Object, in(C)), container_part(C, _)
    ->  Container = C
    ;   Container = none
    ).

%   A place with no door or drawer, such as a table, counts as open and as closed.
container_open_or_none(Container) :-
    (   container_part(Container, Part)
    ->  articulation_believed_at(Part, open)
    ;   true
    ).

container_closed_or_none(Container) :-
    (   container_part(Container, Part)
    ->  articulation_believed_at(Part, closed)
    ;   true
    ).

%   container_part(?Container, ?Part): the articulated part that opens Container: the
%   door of a cupboard or dishwasher, or the drawer itself.
container_part(Container, Door) :-
    door_of(Door, Container), !.
container_part(Drawer, Drawer) :-
    furniture(Drawer, drawer).

articulation_believed_at(Part, Position) :-
    part_state(Part, state, State),
    State == Position.

% ---------------------------------------------------------------------------------------
% Hands

%!  gripping_hand(+Entity, ?Hand) is semidet.
%
%   A free hand that can grip the entity, or `both` for entities that need two.
%   A hand chosen by a higher-level plan is kept when it is free.

gripping_hand(Entity, Hand) :-
    entity_object(Entity, Object),
    (   nonvar(Hand), Hand \== any
    ->  (   hand_can_grip(Hand, Object) -> true
        ;   throw_failure(hand_unavailable, _{entity: Object, hand: Hand})
        )
    ;   designator_solution(some(hand, [hand_free, gripable_with(Object)]), H)
    ->  Hand = H
    ;   throw_failure(hand_unavailable, _{entity: Object})
    ).

hand_can_grip(Hand, Object) :-
    designator_solution(some(hand, [hand_free, gripable_with(Object)]), Hand), !.

%!  carry_hand(+Entity, +Location, -Hand) is det.
%
%   The carrying plan's choice of hand, from both ends: among the hands that can grip
%   the entity, the one whose standing poses for picking and for placing lie closest
%   together, so that the robot drives least between them.

carry_hand(Entity, Location, Hand) :-
    entity_object(Entity, Object),
    findall(H, designator_solution(some(hand, [hand_free, gripable_with(Object)]), H), Hands0),
    sort(Hands0, Hands),
    (   Hands == []
    ->  throw_failure(hand_unavailable, _{entity: Object})
    ;   Hands = [both]
    ->  Hand = both
    ;   findall(Cost-H,
                ( member(H, Hands),
                  hand_travel_cost(Entity, Location, H, Cost) ),
                Costed),
        (   Costed == []
        ->  Hands = [Hand|_]
        ;   keysort(Costed, [_-Hand|_])
        )
    ).

hand_travel_cost(Entity, Location, Hand, Cost) :-
    catch(( grip_standing_pose(Entity, Hand, [X1, Y1, _]),
            location_point(Location, Entity, Point),
            put_down_standing_pose(Point, Hand, [X2, Y2, _]) ), plan_failure(_, _), fail),
    hypot(X1 - X2, Y1 - Y2, Cost).

% ---------------------------------------------------------------------------------------
% Standing poses

%!  grip_standing_pose(+Entity, +Hand, -Pose) is det.
%
%   Where to stand to grip the entity with Hand: in front of the furniture that holds
%   it, facing it, with the hand's shoulder in line with the entity.

grip_standing_pose(Entity, Hand, Pose) :-
    entity_object(Entity, Object),
    object_pose(Object, [X, Y, _Z|_]),
    standing_pose_for_point([X, Y], Hand, Pose).

put_down_standing_pose([X, Y, _Z], Hand, Pose) :-
    standing_pose_for_point([X, Y], Hand, Pose).

%   standing_pose_for_point(+Point, +Hand, -Pose): the furniture whose top or inside
%   holds Point is worked at from its front (or, for a table, from its nearest edge).
standing_pose_for_point([X, Y], Hand, [SX, SY, SYaw]) :-
    (   furniture_at_point([X, Y], Furniture)
    ->  working_side(Furniture, [X, Y], Normal, FaceDistance)
    ;   throw_failure(location_unreachable, _{point: [X, Y]})
    ),
    robot_parameter(stand_off, Off),
    Normal = [NX, NY],
    D is FaceDistance + Off,
    BX is X + NX*D,
    BY is Y + NY*D,
    SYaw is atan2(-NY, -NX),
    shoulder_shift(Hand, SYaw, DX, DY),
    SX is BX - DX,
    SY is BY - DY.

shoulder_shift(both, _, 0.0, 0.0) :- !.
shoulder_shift(Hand, Yaw, DX, DY) :-
    robot_parameter(shoulder_lateral, L0),
    (   Hand == left -> L = L0 ; L is -L0 ),
    DX is -sin(Yaw)*L,
    DY is cos(Yaw)*L.

%   furniture_at_point(+XY, -Furniture): the furniture whose footprint contains XY.
furniture_at_point([X, Y], Furniture) :-
    furniture(Furniture, Type),
    \+ memberchk(Type, [sink, hot_plate]),
    \+ part_of(Furniture, _),
    local_point(Furniture, [X, Y], [U, V]),
    furniture_size(Furniture, [D, W|_]),
    abs(U) =< D/2 + 0.02,
    abs(V) =< W/2 + 0.02, !.

%   working_side(+Furniture, +XY, -Normal, -Distance): the outward normal of the face
%   the robot works from and the distance of XY from that face.
working_side(Furniture, [X, Y], Normal, Distance) :-
    furniture(Furniture, table), !,
    local_point(Furniture, [X, Y], [U, V]),
    furniture_size(Furniture, [D, W|_]),
    furniture_pose(Furniture, [_, _, Yaw]),
    Sides = [ (D/2 - U)-0.0, (D/2 + U)-pi, (W/2 - V)-(pi/2), (W/2 + V)-(-pi/2) ],
    findall(Dist-A, (member(E-A0, Sides), Dist is E, A is A0), Options),
    keysort(Options, [Distance-Angle|_]),
    NA is Yaw + Angle,
    Normal = [NXv, NYv], NXv is cos(NA), NYv is sin(NA).
working_side(Furniture, [X, Y], [NX, NY], Distance) :-
    local_point(Furniture, [X, Y], [U, _]),
    furniture_size(Furniture, [D|_]),
    furniture_pose(Furniture, [_, _, Yaw]),
    Distance is max(0.0, D/2 - U),
    NX is cos(Yaw), NY is sin(Yaw).

local_point(Furniture, [X, Y], [U, V]) :-
    furniture_pose(Furniture, [FX, FY, Yaw]),
    DX is X - FX, DY is Y - FY,
    U is cos(Yaw)*DX + sin(Yaw)*DY,
    V is -sin(Yaw)*DX + cos(Yaw)*DY.

world_point(Furniture, [U, V], [X, Y]) :-
    furniture_pose(Furniture, [FX, FY, Yaw]),
    X is FX + cos(Yaw)*U - sin(Yaw)*V,
    Y is FY + sin(Yaw)*U + cos(Yaw)*V.

% ---------------------------------------------------------------------------------------
% Grip, lift, drop

%!  grip_trajectory(+Entity, +Hand, -Approach, -Grip, -Grasp) is det.
%
%   The pre-grasp and grip points and the grasp (top or side) from the trajectory
%   designator. The grip's height above the object's centre is remembered, so that the
%   entity can be put down at the same height above a surface.

:- dynamic grip_record/4.            % Object, Hand, Grasp, HeightAboveCentre

grip_trajectory(Entity, Hand, Approach, Grip, Grasp) :-
    entity_object(Entity, Object),
    (   designator_solution(some(trajectory, [collision_free, gripable_at(Object), reachable_with(Hand)]), T)
    ->  get_dict(approach, T, Approach),
        get_dict(grip, T, Grip),
        get_dict(grasp, T, Type),
        get_dict(yaw, T, Yaw),
        Grasp = grasp(Type, Yaw),
        record_grip(Object, Hand, Grasp, Grip)
    ;   throw_failure(location_unreachable, _{entity: Object, hand: Hand})
    ).

record_grip(Object, Hand, Grasp, [_, _, GZ]) :-
    object_pose(Object, [_, _, OZ|_]),
    DZ is GZ - OZ,
    retractall(grip_record(Object, _, _, _)),
    assertz(grip_record(Object, Hand, Grasp, DZ)).

%   grip_height(+Object, +Grasp, -Height): the grip above the object's bottom.
grip_height(Object, _Grasp, Height) :-
    object_height(Object, H),
    (   grip_record(Object, _, _, DZ) -> true ; DZ = 0.0 ),
    Height is H/2 + DZ.

object_height(Object, H) :-
    (   object_property(Object, size, [_, _, H0]) -> H = H0 ; H = 0.1 ).

two_hand_grip(Entity, LeftApproach, RightApproach, LeftGrip, RightGrip, Grasps) :-
    entity_object(Entity, Object),
    (   designator_solution(some(trajectory, [collision_free, gripable_at(Object), reachable_with(both)]), T)
    ->  get_dict(left_approach, T, LeftApproach),
        get_dict(right_approach, T, RightApproach),
        get_dict(left_grip, T, LeftGrip),
        get_dict(right_grip, T, RightGrip),
        get_dict(left_yaw, T, LeftYaw),
        get_dict(right_yaw, T, RightYaw),
        Grasps = grasp(side, LeftYaw)-grasp(side, RightYaw),
        record_grip(Object, both, Grasps, LeftGrip)
    ;   throw_failure(location_unreachable, _{entity: Object, hand: both})
    ).

lift_position(Entity, Hand, [X, Y, Z], Grasp) :-
    entity_object(Entity, Object),
    hand_position(Hand, [X, Y, Z0]),
    robot_parameter(lift_height, H),
    Z is Z0 + H,
    held_grasp(Object, Hand, Grasp).

two_hand_lift(Entity, [LX, LY, LZ], [RX, RY, RZ], Grasps) :-
    entity_object(Entity, Object),
    held_grasp(Object, both, Grasps),
    hand_position(left, [LX, LY, LZ0]),
    hand_position(right, [RX, RY, RZ0]),
    robot_parameter(lift_height, H),
    LZ is LZ0 + H, RZ is RZ0 + H.

held_grasp(Object, _Hand, Grasp) :-
    (   grip_record(Object, _, Grasp0, _) -> Grasp = Grasp0 ; Grasp = top ).

drop_trajectory(Entity, Hand, [X, Y, Z], [X, Y, ZA], [X, Y, ZP], Grasp) :-
    entity_object(Entity, Object),
    held_grasp(Object, Hand, Grasp),
    grip_height(Object, Grasp, GH),
    robot_parameter(approach_height, AH),
    ZP is Z + GH + 0.005,
    ZA is ZP + AH.

two_hand_drop(Entity, [X, Y, Z], LA, RA, L, R, Grasps) :-
    entity_object(Entity, Object),
    held_grasp(Object, both, Grasps),
    hand_position(left, [LX0, LY0, LZ0]),
    hand_position(right, [RX0, RY0, RZ0]),
    object_pose(Object, [OX, OY, OZ|_]),
    grip_height(Object, side, GH),
    robot_parameter(approach_height, AH),
    DZ is Z + GH - (OZ + GH),
    LX is LX0 - OX + X, LY is LY0 - OY + Y, LZ is LZ0 + DZ,
    RX is RX0 - OX + X, RY is RY0 - OY + Y, RZ is RZ0 + DZ,
    LZA is LZ + AH, RZA is RZ + AH,
    L = [LX, LY, LZ], R = [RX, RY, RZ], LA = [LX, LY, LZA], RA = [RX, RY, RZA].

retreat_position(Hand, Entity, [X, Y, Z], Grasp) :-
    entity_object(Entity, Object),
    hand_position(Hand, [X, Y, Z0]),
    robot_parameter(approach_height, AH),
    Z is Z0 + AH,
    held_grasp(Object, Hand, Grasp).

% ---------------------------------------------------------------------------------------
% Locations

location_point(Location, Entity, Point) :-
    entity_object(Entity, Object),
    (   designator_solution_for(Location, Object, P)
    ->  Point = P
    ;   throw_failure(location_occupied, _{location: Location, entity: Object})
    ).

designator_solution_for(Location, Object, Point) :-
    designator_extend(Location, [for(Object)], Extended),
    designator_solution(Extended, Point), !.

%!  location_free(+Point, +Entity) is semidet.
%
%   No other believed object stands where Entity is to be put (a littered table).

location_free([X, Y, Z], Entity) :-
    entity_object(Entity, Object),
    entity_radius(Object, R),
    \+ ( believed_object(Other),
         Other \== Object,
         \+ hand_holding(_, Other),
         object_pose(Other, [OX, OY, OZ|_]),
         abs(OZ - Z) < 0.25,
         entity_radius(Other, RO),
         hypot(OX - X, OY - Y, D),
         D < R + RO
       ).

% ---------------------------------------------------------------------------------------
% Doors and drawers (geometry in articulations.pl)

%   The robot stands beyond the free edge of a door, so the handle lies towards the
%   arm on the hinge's side; drawers are pulled with the right hand.
articulation_hand(Part, Hand) :-
    (   hinge(Part, left) -> Hand = left ; Hand = right ).

handle_grip(Part, _Hand, [AX, AY, HZ], [HX, HY, HZ], grasp(side, Yaw)) :-
    articulation_opening(Part, Opening),
    handle_position(Part, Opening, [HX, HY, HZ]),
    handle_normal(Part, Opening, [NX, NY]),
    robot_parameter(approach_height, A),
    AX is HX + NX*A,
    AY is HY + NY*A,
    Yaw is atan2(-NY, -NX).

%   articulation_path(+Part, +Target, -Via, -End): End is the last waypoint's position;
%   Via the waypoints before it, and End's yaw is the grasp the hand ends in.
articulation_path(Part, Target, Via, [X, Y, Z]) :-
    articulation_waypoints(Part, Target, Points),
    append(Via, [[X, Y, Z, _]], Points), !.

articulation_end_yaw(Part, Target, Yaw) :-
    articulation_target(Part, Target, Opening),
    handle_normal(Part, Opening, [NX, NY]),
    Yaw is atan2(-NY, -NX).

door_working_pose(Part, Pose) :-
    articulation_working_pose(Part, any, Pose).

% ---------------------------------------------------------------------------------------
% Searching

%!  search_place(+Entity, -Place) is nondet.
%
%   The perceive strategy of the paper, after looking from where the robot is: the
%   places where things of the designator's type are usually kept, then the others.

search_place(Entity, Place) :-
    designator_description(Entity, some(entity, Props)),
    (   memberchk(type(Type), Props) -> true ; Type = thing ),
    findall(P, storage_place(Type, P), Kept),
    findall(P, ( member(P, [table, worktop, cupboard, drawer, dishwasher]),
                 furniture(P, _),
                 \+ memberchk(P, Kept) ), Others),
    append(Kept, Others, Places),
    member(Place, Places).

%!  camera_angles_towards(+Point, -Pan, -Tilt) is det.
%
%   Pan and tilt (positive looks down) that point the camera at Point from the robot's
%   believed base pose.

camera_angles_towards([X, Y, Z], Pan, Tilt) :-
    robot_base_pose([RX, RY, RYaw]),
    robot_parameter(camera_height, CH),
    robot_parameter(camera_behind_centre, CB),
    CX is RX - CB*cos(RYaw),
    CY is RY - CB*sin(RYaw),
    Bearing is atan2(Y - CY, X - CX),
    Pan is atan2(sin(Bearing - RYaw), cos(Bearing - RYaw)),
    hypot(X - CX, Y - CY, D),
    Tilt is atan2(CH - Z, D).

%!  view_pose(+Place, -Pose, -Tilt) is det.
%
%   Where to stand to look at a place, and the camera tilt (positive looks down):
%   in front of furniture, or at the side of the table nearest the robot.

view_pose(Place, [X, Y, Yaw], Tilt) :-
    view_target(Place, [TX, TY, TZ]),
    view_direction(Place, [TX, TY], A),
    robot_parameter(view_distance, Dist),
    X is TX + cos(A)*Dist,
    Y is TY + sin(A)*Dist,
    Yaw is A + pi,
    robot_parameter(camera_height, CH),
    robot_parameter(camera_behind_centre, CB),
    Tilt is atan2(CH - TZ, Dist + CB).

view_target(Place, [X, Y, Z]) :-
    furniture(Place, drawer), !,
    furniture_size(Place, [D|_]),
    articulation_target(Place, open, Open),
    U is Open + D*0.1,
    world_point(Place, [U, 0.0], [X, Y]),
    (   semantic_map:container_region(Place, _, Z, _) -> true ; Z = 0.7 ).
view_target(Place, [X, Y, Z]) :-
    world_point(Place, [0.0, 0.0], [X, Y]),
    furniture_size(Place, [_, _, H|_]),
    (   semantic_map:container_region(Place, _, _, _)
    ->  aggregate_all(max(B), semantic_map:container_region(Place, _, B, _), Z)
    ;   Z = H
    ).

view_direction(Place, [TX, TY], A) :-
    furniture(Place, table), !,
    (   robot_base_pose([RX, RY, _]) -> true ; RX = TX, RY is TY - 1.0 ),
    working_side(Place, [RX, RY], [NX, NY], _),
    A is atan2(NY, NX).
view_direction(Place, _, Yaw) :-
    furniture_pose(Place, [_, _, Yaw]).

% ---------------------------------------------------------------------------------------
% Table setting

cover_items([plate, cup, fork, knife]).

cover_item(Persons, Person, Type) :-
    cover_items(Items),
    member(Person, Persons),
    member(Type, Items).

cover_designators(Person, Type, Entity, Location) :-
    Entity = some(entity, [type(Type), status(clean), matches(preferred_entities(Person))]),
    Location = some(location, [on(table), at(preferred_seating_location(Person, table)),
                               matches(entity_cover_location(Type))]).
