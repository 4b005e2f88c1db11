:- module(heuristics,
          [ robot_parameter/2           % ?Name, ?Value
          ]).
:- use_module(library(lists), [member/2, append/3, sum_list/2]).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module(library(apply), [maplist/3, foldl/4, include/3]).
:- use_module(library(pairs), [pairs_values/2]).
:- use_module(designators).
:- use_module(designators/entities, [entity_radius/2]).
:- use_module(beliefs).
:- use_module(semantic_map).
:- use_module(ontology).
:- use_module(articulations).
:- use_module(geometry, [geometric_property/2]).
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
robot_parameter(stand_off, 0.43).            % base centre to a furniture front, m
robot_parameter(table_stand_off, 0.33).      % base centre to a table edge, m
robot_parameter(handle_approach, 0.12).
robot_parameter(drop_approach, 0.05).
robot_parameter(percept_period, 0.5).        % the executive's perception cycle, s
robot_parameter(view_distance, 0.98).        % base centre to the face of a place it looks at, m
robot_parameter(table_view_distance, 0.5).
robot_parameter(camera_height, 1.45).
robot_parameter(camera_behind_centre, 0.12).
robot_parameter(finger_velocity, 0.05).      % m/s
robot_parameter(lift_height, 0.12).
robot_parameter(lift_height_inside, 0.03).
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

%   empty_hand(?Hand): a hand that holds nothing.
empty_hand(Hand) :-
    member(Hand, [left, right]),
    \+ hand_holding(Hand, _),
    \+ hand_holding(both, _).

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
%   the entity from a standing pose clear of open doors, the one whose standing poses
%   for picking and for placing lie closest together, so that the robot drives least
%   between them.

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
        ->  throw_failure(location_unreachable, _{entity: Object, reason: "no hand can both pick and place it"})
        ;   keysort(Costed, [_-Hand|_])
        )
    ).

hand_travel_cost(Entity, Location, Hand, Cost) :-
    catch(( grip_standing_pose(Entity, Hand, [X1, Y1, Yaw1]),
            clear_of_open_doors([X1, Y1, Yaw1]),
            approach_reachable_from(Entity, Hand, [X1, Y1, Yaw1]),
            location_point(Location, Entity, Point),
            put_down_standing_pose(Point, Hand, [X2, Y2, _]) ), plan_failure(_, _), fail),
    hypot(X1 - X2, Y1 - Y2, Cost).

% ---------------------------------------------------------------------------------------
% Standing poses

%   approach_reachable_from(+Entity, +Hand, +Pose): the geometry oracle does not say
%   that the hand cannot reach the point in front of the entity from Pose (a side
%   approach along the heading of Pose; unknown without an oracle).
approach_reachable_from(Entity, Hand, [BX, BY, Yaw]) :-
    entity_object(Entity, Object),
    object_pose(Object, [X, Y, Z|_]),
    robot_parameter(handle_approach, A),
    AX is X - A*cos(Yaw),
    AY is Y - A*sin(Yaw),
    geometric_property(reachable_from(Hand, [BX, BY, Yaw], [AX, AY, Z], side), Answer),
    Answer \== false.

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
    (   furniture(Furniture, table)
    ->  robot_parameter(table_stand_off, Off)
    ;   robot_parameter(stand_off, Off)
    ),
    Normal = [NX, NY],
    D is FaceDistance + Off,
    BX is X + NX*D,
    BY is Y + NY*D,
    SYaw is atan2(-NY, -NX),
    shoulder_shift(Hand, SYaw, DX, DY),
    SX0 is BX - DX,
    SY0 is BY - DY,
    free_standing_pose([SX0, SY0, SYaw], [NX, NY], [SX, SY]).

%   free_standing_pose(+Pose, +Normal, -XY): Pose, or the nearest of a few poses beside
%   it along the face or a little further back, whose footprint the geometry oracle
%   does not report blocked (by an obstacle in the way); Pose itself when all are.
free_standing_pose([X, Y, _], [NX, NY], [FX, FY]) :-
    (   member(Along-Back, [0.0-0.0, 0.15-0.0, -0.15-0.0, 0.0-0.1, 0.3-0.0, -0.3-0.0]),
        FX is X - NY*Along + NX*Back,
        FY is Y + NX*Along + NY*Back,
        geometric_property(base_pose_free(FX, FY), Answer),
        Answer \== false
    ->  true
    ;   FX = X, FY = Y
    ).

shoulder_shift(both, _, 0.0, 0.0) :- !.
shoulder_shift(Hand, Yaw, DX, DY) :-
    robot_parameter(shoulder_lateral, L0),
    (   Hand == left -> L = L0 ; L is -L0 ),
    DX is -sin(Yaw)*L,
    DY is cos(Yaw)*L.

%   furniture_at_point(+XY, -Furniture): the furniture whose footprint contains XY.
%   A drawer counts first, where it is believed to be pulled out to.
furniture_at_point([X, Y], Drawer) :-
    furniture(Drawer, drawer),
    local_point(Drawer, [X, Y], [U, V]),
    furniture_size(Drawer, [D, W|_]),
    articulation_opening(Drawer, Opening),
    abs(U - Opening) =< D/2 + 0.02,
    abs(V) =< W/2 + 0.02, !.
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
working_side(Drawer, [X, Y], [NX, NY], Distance) :-
    furniture(Drawer, drawer), !,
    local_point(Drawer, [X, Y], [U, _]),
    furniture_size(Drawer, [D|_]),
    furniture_pose(Drawer, [_, _, Yaw]),
    articulation_opening(Drawer, Opening),
    Distance is max(0.0, D/2 + 0.023 + Opening - U),
    NX is cos(Yaw), NY is sin(Yaw).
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

%   The grasp is kept relative to the robot's heading, as the hand holds the entity
%   in the robot's own frame while the base turns.
record_grip(Object, Hand, Grasp, [_, _, GZ]) :-
    object_pose(Object, [_, _, OZ|_]),
    DZ is GZ - OZ,
    relative_grasp(Grasp, Relative),
    retractall(grip_record(Object, _, _, _)),
    assertz(grip_record(Object, Hand, Relative, DZ)).

relative_grasp(L-R, RL-RR) :- !,
    relative_grasp(L, RL),
    relative_grasp(R, RR).
relative_grasp(grasp(Type, Yaw), grasp(Type, Relative)) :-
    number(Yaw),
    robot_base_pose([_, _, Heading]), !,
    Relative is Yaw - Heading.
relative_grasp(Grasp, Grasp).

absolute_grasp(L-R, AL-AR) :- !,
    absolute_grasp(L, AL),
    absolute_grasp(R, AR).
absolute_grasp(grasp(Type, Relative), grasp(Type, Yaw)) :-
    number(Relative),
    robot_base_pose([_, _, Heading]), !,
    Yaw0 is Relative + Heading,
    Yaw is atan2(sin(Yaw0), cos(Yaw0)).
absolute_grasp(Grasp, Grasp).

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

%   lift_position(+Entity, +Hand, -Position, -Grasp): straight up from where the hand
%   holds the entity: a few centimetres inside a cupboard or drawer, where a board may
%   be close above, more in the open.
lift_position(Entity, Hand, [X, Y, Z], Grasp) :-
    entity_object(Entity, Object),
    hand_position(Hand, [X, Y, Z0]),
    (   depth_inside_furniture([X, Y], Depth), Depth > 0.0
    ->  robot_parameter(lift_height_inside, H)
    ;   robot_parameter(lift_height, H)
    ),
    Z is Z0 + H,
    held_grasp(Object, Hand, Grasp).

two_hand_lift(Entity, [LX, LY, LZ], [RX, RY, RZ], Grasps) :-
    entity_object(Entity, Object),
    held_grasp(Object, both, Grasps),
    hand_position(left, [LX, LY, LZ0]),
    hand_position(right, [RX, RY, RZ0]),
    robot_parameter(lift_height, H),
    LZ is LZ0 + H, RZ is RZ0 + H.

%   held_grasp(+Object, +Hand, -Grasp): the grasp the hand holds Object with, as a
%   grasp term for the robot's heading now.
held_grasp(Object, _Hand, Grasp) :-
    (   grip_record(Object, _, Relative, _)
    ->  absolute_grasp(Relative, Grasp)
    ;   Grasp = top
    ).

drop_trajectory(Entity, Hand, [X, Y, Z], [X, Y, ZA], [X, Y, ZP], Grasp) :-
    entity_object(Entity, Object),
    held_grasp(Object, Hand, Grasp),
    grip_height(Object, Grasp, GH),
    robot_parameter(drop_approach, AH),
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

%!  retreat_position(+Hand, +Entity, -Position, -Grasp) is det.
%
%   Where the open hand withdraws to after letting go: back along the approach for a
%   side grasp, up for a top grasp.

retreat_position(Hand, Entity, Position, Grasp) :-
    entity_object(Entity, Object),
    hand_position(Hand, [X, Y, Z]),
    held_grasp(Object, Hand, Grasp),
    robot_parameter(handle_approach, A),
    (   grasp_parts(Grasp, side, Yaw), number(Yaw)
    ->  RX is X - A*cos(Yaw), RY is Y - A*sin(Yaw),
        Position = [RX, RY, Z]
    ;   RZ is Z + A,
        Position = [X, Y, RZ]
    ).

%!  release_opening(+Entity, -Opening) is det.
%
%   How wide to open the fingers to let go: 2 cm wider than the entity.

release_opening(Entity, Opening) :-
    entity_object(Entity, Object),
    (   object_property(Object, size, [SX, SY|_]) -> W is min(SX, SY) ; W = 0.07 ),
    Opening is min(0.12, W + 0.02).

%!  retract_points(+Entity, +Hand, -Out, -Carry, -Grasp) is det.
%
%   Withdrawing a lifted entity: straight back along the approach until the hand is out
%   of the furniture it reached into, then to the carry pose beside the robot (0.3 m in
%   front of the base, 0.25 m to the arm's side, at 0.95 m), which keeps it upright
%   while the base drives.

retract_points(Entity, Hand, Out, [CX, CY, CZ], Grasp) :-
    entity_object(Entity, Object),
    held_grasp(Object, Hand, Grasp),
    hand_position(Hand, [X, Y, Z]),
    (   grasp_parts(Grasp, _, Yaw), number(Yaw) -> true ; robot_base_pose([_, _, Yaw]) ),
    depth_inside_furniture([X, Y], Depth),
    Back is Depth + 0.13,
    OX is X - Back*cos(Yaw),
    OY is Y - Back*sin(Yaw),
    Out = [OX, OY, Z],
    robot_base_pose([BX, BY, BYaw]),
    (   Hand == left -> Side = 0.25 ; Side = -0.25 ),
    CX is BX + 0.3*cos(BYaw) - Side*sin(BYaw),
    CY is BY + 0.3*sin(BYaw) + Side*cos(BYaw),
    CZ = 0.95.

depth_inside_furniture(XY, Depth) :-
    (   furniture_at_point(XY, Furniture),
        \+ furniture(Furniture, table)
    ->  local_point(Furniture, XY, [U, _]),
        furniture_size(Furniture, [D|_]),
        Depth is max(0.0, D/2 - U)
    ;   Depth = 0.0
    ).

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
%   arm on the hinge's side; drawers are pulled with the right hand. The hand must be
%   empty.
articulation_hand(Part, Hand) :-
    (   hinge(Part, left) -> Hand = left ; Hand = right ),
    (   empty_hand(Hand)
    ->  true
    ;   throw_failure(hand_unavailable, _{part: Part, hand: Hand})
    ).

%   expected_opening(+Part, +Expected, -Opening): believed, or the opening of a target.
expected_opening(Part, believed, Opening) :- !,
    articulation_opening(Part, Opening).
expected_opening(Part, Target, Opening) :-
    articulation_target(Part, Target, Opening).

%   perception_deadline(-Time): a moment by which the camera has delivered fresh percepts.
perception_deadline(Time) :-
    belief_now(Now),
    robot_parameter(percept_period, P),
    Time is Now + 1.2*P.

%   closing_hand_free(+Part): a hand that can close Part is free: the door's hand, or
%   either hand for pushing a drawer shut.
closing_hand_free(Part) :-
    (   drawer(Part)
    ->  once(empty_hand(_))
    ;   catch(articulation_hand(Part, _), plan_failure(hand_unavailable, _), fail)
    ).

%   closing_deferred(?Container): a container left open for a plan above to close.
:- dynamic closing_deferred/1.

door(Part) :-
    articulation(Part, revolute, _).

drawer(Part) :-
    furniture(Part, drawer).

%   handle_grip(+Part, +Hand, -Approach, -Handle, -Grasp): the handle where the part is
%   believed to be now, and a point 12 cm in front of it along the closed front's
%   normal; the hand keeps the yaw of a grasp of the closed front.
handle_grip(Part, _Hand, [AX, AY, HZ], [HX, HY, HZ], grasp(side, Yaw)) :-
    articulation_opening(Part, Opening),
    handle_position(Part, Opening, [HX, HY, HZ]),
    handle_normal(Part, 0.0, [NX, NY]),
    robot_parameter(handle_approach, A),
    AX is HX + NX*A,
    AY is HY + NY*A,
    Yaw is atan2(-NY, -NX).

%   handle_pregrasp_opening(+Part, -Opening): how wide the fingers open to take the
%   handle: with a door open, the closing axis is nearly the door's normal, and a finger
%   opened wide would sit in the door.
handle_pregrasp_opening(Part, Opening) :-
    articulation_opening(Part, Now),
    (   door(Part), Now >= 0.3 -> Opening = 0.05 ; Opening = 0.1 ).

%   handle_retreat(+Part, +Point, -Retreat): back from Point along the closed front's
%   normal, to let go of a handle.
handle_retreat(Part, [X, Y, Z|_], [RX, RY, Z]) :-
    handle_normal(Part, 0.0, [NX, NY]),
    robot_parameter(handle_approach, A),
    RX is X + NX*A,
    RY is Y + NY*A.

%   articulation_path(+Part, +Target, -Via, -End): End is the last waypoint's position;
%   Via the waypoints before it.
articulation_path(Part, Target, Via, [X, Y, Z]) :-
    articulation_waypoints(Part, Target, Points),
    append(Via, [[X, Y, Z, _]], Points), !.

%   drawer_pull_pose(+Drawer, +Hand, -Pose): the base stepped back by the rest of the
%   drawer's travel, from where it stands.
drawer_pull_pose(Drawer, _Hand, [X, Y, Yaw]) :-
    robot_base_pose([BX, BY, Yaw]),
    articulation_opening(Drawer, Opening),
    articulation_target(Drawer, open, Open),
    handle_normal(Drawer, 0.0, [NX, NY]),
    D is Open - Opening,
    X is BX + NX*D,
    Y is BY + NY*D.

pulled(Drawer, [X, Y, Z], [PX, PY, Z]) :-
    articulation_opening(Drawer, Opening),
    articulation_target(Drawer, open, Open),
    handle_normal(Drawer, 0.0, [NX, NY]),
    D is Open - Opening,
    PX is X + NX*D,
    PY is Y + NY*D.

%   drawer_push(+Drawer, -Hand, -Pose, -Start, -End, -Grasp): push the drawer's front
%   shut with the closed fingers of an empty hand, beside its handle, standing in front
%   of its middle.
drawer_push(Drawer, Hand, [BX, BY, Yaw], [SX, SY, Z], [EX, EY, Z], grasp(side, Yaw)) :-
    (   empty_hand(left) -> Hand = left
    ;   empty_hand(right) -> Hand = right
    ;   throw_failure(hand_unavailable, _{part: Drawer})
    ),
    (   Hand == left -> Side = -0.22 ; Side = 0.22 ),
    furniture_size(Drawer, [D|_]),
    furniture_pose(Drawer, [_, _, FYaw]),
    articulation_opening(Drawer, Opening),
    drawer_front_height(Drawer, Z),
    Face is D/2 + 0.023,
    articulation_working_pose(Drawer, closed, [BX, BY, _]),
    SU is Face + Opening + 0.085,
    EU is Face + 0.02,
    furniture_world(Drawer, SU, Side, SX, SY),
    furniture_world(Drawer, EU, Side, EX, EY),
    Yaw is FYaw + pi.

drawer_front_height(Drawer, Z) :-
    handle_position(Drawer, 0.0, [_, _, Z]).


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
    view_distance(Place, Dist),
    X is TX + cos(A)*Dist,
    Y is TY + sin(A)*Dist,
    Yaw is A + pi,
    robot_parameter(camera_height, CH),
    robot_parameter(camera_behind_centre, CB),
    Tilt is atan2(CH - TZ, Dist + CB).

%   The base stands view_distance from the face it looks at.
view_distance(Place, Dist) :-
    robot_parameter(view_distance, D0),
    (   furniture(Place, table)
    ->  robot_parameter(table_view_distance, DT),
        furniture_size(Place, [_, W|_]), Dist is DT + W/2
    ;   furniture_size(Place, [D|_]), Dist is D0 + D/2
    ).

%   What to look at: the middle of the levels of a container (the drawer pulled out),
%   else the top of the furniture.
view_target(Place, [X, Y, Z]) :-
    furniture(Place, drawer), !,
    articulation_target(Place, open, Open),
    world_point(Place, [Open, 0.0], [X, Y]),
    (   container_region(Place, _, Z, _) -> true ; Z = 0.7 ).
view_target(Place, [X, Y, Z]) :-
    world_point(Place, [0.0, 0.0], [X, Y]),
    furniture_size(Place, [_, _, H|_]),
    (   aggregate_all(bag(B), container_region(Place, _, B, _), Bottoms),
        Bottoms = [_|_]
    ->  sum_list(Bottoms, Sum), length(Bottoms, N),
        Z is Sum/N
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
