:- module(standing_pose_heuristics,
          [ carry_hand/3,                   % +Entity, +Location, -Hand
            grip_standing_pose/3,           % +Entity, +Hand, -Pose
            reachable_grip_standing_pose/4, % +Entity, +Hand, -Pose, -Shift
            put_down_place/5,               % +Location, +Entity, +Hand, -Point, -Pose
            put_down_standing_pose/3,       % +Point, +Hand, -Pose
            standing_pose_for_point/3,      % +Point, +Hand, -Pose
            standing_pose_for_point/5       % +Point, +Hand, +Nearer, -Pose, -Shift
          ]).
:- use_module(library(lists), [member/2]).
:- use_module('../designators', [designator_solution/2, designator_reference/2, designator_extend/3]).
:- use_module('../designators/trajectories', [pre_grasp_point/5]).
:- use_module('../beliefs', [object_pose/2, hand_holding/2]).
:- use_module('../ontology', [object_property/3]).
:- use_module('../semantic_map', [furniture/2, door_of/2]).
:- use_module('../articulations', [clear_of_open_doors/1, clear_of_door_opened/2]).
:- use_module('../geometry', [geometric_property/2]).
:- use_module(core, [robot_parameter/2, throw_failure/2, hypot/3, entity_object/2, held_with/2,
                     entity_container/2, container_open_or_none/1, furniture_at_point/2,
                     working_side/4, base_free/2]).
:- use_module(memory, [standing_pose_rejected_near/2]).
:- use_module(grasping, [drop_reachable_from/4]).
:- use_module(navigation, [floor_free/2]).
:- use_module(locations, [location_point/3]).

/** <module> Heuristics of where the base stands: to grip, to put down, to carry

A standing pose faces the furniture that holds the point worked at, at the usual
stand-off (a step nearer where the hand does not reach), with the working hand's
shoulder in line with the point; poses that the geometry oracle reports blocked, that
stand in a door's way or from which the arm failed before are passed over for one
beside them.  The carrying plan's choice of hand weighs the poses at both ends.

    ?- standing_pose_for_point([1.2, 0.4], right, Pose).
*/

% ---------------------------------------------------------------------------------------
% Carrying

%!  carry_hand(+Entity, +Location, -Hand) is det.
%
%   The carrying plan's choice of hand, from both ends: the hand (or hands) that hold
%   the entity already; else, among the hands that can grip the entity from a standing
%   pose clear of open doors, the one whose standing poses for picking and for placing
%   lie closest together, so that the robot drives least between them. Where no spot
%   of Location is free now, a hand that reaches the entity: the carrying plan takes it
%   there, finds the spot taken, and clears it (entity_transported's recovery of
%   location_occupied), which it could not do if choosing the hand failed.
%
%   @throws plan_failure(location_unreachable, _) where no hand reaches both ends, or
%   none reaches the entity, plan_failure(hand_unavailable, _) where no free hand can
%   grip the entity.

carry_hand(Entity, _Location, Hand) :-
    atom(Entity),
    designator_reference(Entity, Object),
    held_with(Object, Hand), !.             % already held (poured from): carried on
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
        (   Costed \== []
        ->  keysort(Costed, [_-Hand|_])
        ;   catch(location_point(Location, Entity, _), plan_failure(location_occupied, _), fail)
        ->  throw_failure(location_unreachable, _{entity: Object, reason: "no hand can both pick and place it"})
        ;   member(Hand, Hands),
            catch(reachable_grip_standing_pose(Entity, Hand, _, _), plan_failure(_, _), fail)
        ->  true                                % no spot free now: the put-down finds it
        ;   throw_failure(location_unreachable, _{entity: Object, reason: "no hand reaches it"})
        )
    ).

hand_travel_cost(Entity, Location, Hand, Cost) :-
    catch(( reachable_grip_standing_pose(Entity, Hand, [X1, Y1, _], Shift),
            put_down_place(Location, Entity, Hand, _, [X2, Y2, _]) ), plan_failure(_, _), fail),
    robot_parameter(shifted_pose_cost, K),
    hypot(X1 - X2, Y1 - Y2, Travel),
    Cost is Travel + K*Shift.

% ---------------------------------------------------------------------------------------
% Standing poses

% ---------------------------------------------------------------------------------------
% Gripping

%   grip_reachable_from(+Entity, +Hand, +Pose): the geometry oracle does not say that
%   the hand cannot reach the entity's pre-grasp point or its grip point from Pose: the
%   points of the trajectory designator for a robot facing along the heading of Pose,
%   with the grasp its class prefers. True without an oracle; for both hands (the
%   oracle answers for one arm; the two-hand grip is checked when the plan takes it);
%   and while the container that holds the entity is believed closed (the oracle sees
%   its door in the way; the plan opens it first).
grip_reachable_from(_Entity, both, _Pose) :- !.
grip_reachable_from(Entity, _Hand, _Pose) :-
    closed_container(Entity, _), !.
grip_reachable_from(Entity, Hand, [BX, BY, Yaw]) :-
    entity_object(Entity, Object),
    (   object_property(Object, grasp_approaches, [Grasp|_]) -> true ; Grasp = side ),
    DX is cos(Yaw), DY is sin(Yaw),
    pre_grasp_point(Object, Grasp, [DX, DY], Approach, Grip),
    geometric_property(reachable_from(Hand, [BX, BY, Yaw], Approach, Grasp), Answer),
    Answer \== false,
    geometric_property(within_reach_from(Hand, [BX, BY, Yaw], Grip, Grasp), GripAnswer),
    GripAnswer \== false.

%   closed_container(+Entity, -Container): Entity is in Container, believed closed.
closed_container(Entity, Container) :-
    entity_container(Entity, Container),
    Container \== none,
    \+ container_open_or_none(Container).

%!  reachable_grip_standing_pose(+Entity, +Hand, -Pose, -Shift) is semidet.
%
%   The first standing pose, at the usual distance from the furniture or a step nearer
%   (for a low grip from above), that is clear of open doors and from which the hand
%   reaches the entity's grip points.
%   Shift is how far the pose lies beside the one with the shoulder in line with the
%   entity, where that one is blocked (by an obstacle, or by a door open or to be
%   opened on the hinge's side); the arm then reaches in at a slant.
%   Poses whose footprint holds a thing believed on the floor come only after all others
%   (the base can push a fallen plate aside, but not through every pose).
%
%   @throws plan_failure(object_not_found, Context) when the entity refers to nothing.

reachable_grip_standing_pose(Entity, Hand, Pose, Shift) :-
    entity_object(Entity, Object),
    object_pose(Object, [X, Y, _Z|_]),
    robot_parameter(nearer_step, Step),
    member(Floor, [clear, any]),
    member(Nearer, [0.0, Step]),
    standing_pose_for_point([X, Y], Hand, Nearer, Pose0, Shift0),
    member(Along, [0.0, 0.12, -0.12, 0.24, -0.24, 0.36, -0.36, 0.48, -0.48]),
    (   closed_container(Entity, _) -> Scene = opened ; Scene = now ),
    along_face(Pose0, Along, Scene, Floor, Pose),
    Shift is Shift0 + abs(Along),
    clear_of_open_doors(Pose),
    clear_of_closed_container_door(Entity, Pose),
    grip_reachable_from(Entity, Hand, Pose), !.

%   along_face(+Pose0, +Along, +Scene, +Floor, -Pose): Pose0 moved Along metres to its
%   left, on a free floor for the base (Pose0 itself may be one that free_standing_pose/4
%   found no free pose near); with Floor `clear` also free of things believed on the
%   floor (floor_free/2), with `any` whatever lies there. With Scene `opened` the
%   container is closed now and will be opened before the grip: the floor in front of
%   it is not asked about as it is now (the closed door's handle takes floor that the
%   opened door leaves free); clear_of_closed_container_door/2 checks the door as it
%   will stand.
along_face([X0, Y0, Yaw], Along, Scene, Floor, [X, Y, Yaw]) :-
    X is X0 - sin(Yaw)*Along,
    Y is Y0 + cos(Yaw)*Along,
    (   Floor == clear -> floor_free(X, Y) ; true ),
    (   Scene == opened
    ->  true
    ;   base_free(X, Y)
    ).

%   The door of a closed container that holds the entity will be opened before the grip.
clear_of_closed_container_door(Entity, Pose) :-
    (   closed_container(Entity, Container),
        door_of(Door, Container)
    ->  clear_of_door_opened(Pose, Door)
    ;   true
    ).

%!  grip_standing_pose(+Entity, +Hand, -Pose) is det.
%
%   Where to stand to grip the entity with Hand: in front of the furniture that holds
%   it, facing it, with the hand's shoulder in line with the entity; a step nearer when
%   the grip is out of reach from the usual distance.
%
%   @throws plan_failure(location_unreachable, Context) when no furniture holds it.

grip_standing_pose(Entity, Hand, Pose) :-
    (   reachable_grip_standing_pose(Entity, Hand, P, _)
    ->  Pose = P
    ;   entity_object(Entity, Object),
        object_pose(Object, [X, Y, _Z|_]),
        standing_pose_for_point([X, Y], Hand, Pose)
    ).

% ---------------------------------------------------------------------------------------
% Putting down

%!  put_down_place(+Location, +Entity, +Hand, -Point, -Pose) is det.
%
%   Where at Location to put down what Hand holds, and where to stand for it: the
%   location's first spot (in the designator's order) from whose standing pose the base
%   fits, the arm has not failed before and the oracle does not rule out the drop; the
%   first spot and its usual pose when no spot among the first few has such a pose (an
%   open drawer in front of the whole counter).
%
%   @throws plan_failure(location_occupied, Context) where the location has no free spot.

put_down_place(Location, Entity, Hand, Point, Pose) :-
    location_point(Location, Entity, First),
    entity_object(Entity, Object),
    designator_extend(Location, [for(Object)], Extended),
    (   (   P = First
        ;   catch(limit(8, designator_solution(Extended, P)), plan_failure(_, _), fail),
            P \== First
        ),
        put_down_standing_pose(P, Hand, Pose0, true)
    ->  Point = P, Pose = Pose0
    ;   Point = First,
        put_down_standing_pose(First, Hand, Pose)
    ).

%!  put_down_standing_pose(+Point, +Hand, -Pose) is det.
%
%   Where to stand to put down at Point what Hand holds: the usual stand-off from the
%   furniture, or a step nearer where the geometry oracle says the hand does not reach
%   the point from there (a spot deep in the sink, put down with a side grasp).
%
%   @throws plan_failure(location_unreachable, Context) when no furniture holds Point.

put_down_standing_pose(Point, Hand, Pose) :-
    put_down_standing_pose(Point, Hand, Pose, _).

%   put_down_standing_pose(+Point, +Hand, -Pose, -Free): as put_down_standing_pose/3;
%   Free is true where the pose is one the base fits in and the arm has not failed from
%   (see free_standing_pose/4), false where every pose tried was blocked or rejected.
put_down_standing_pose([X, Y, Z], Hand, Pose, Free) :-
    (   hand_holding(Hand, Object),
        Hand \== both,
        robot_parameter(nearer_step, Step),
        member(Nearer, [0.0, Step]),
        standing_pose_for_point([X, Y], Hand, Nearer, Pose0, _, true),
        drop_reachable_from(Object, Hand, [X, Y, Z], Pose0)
    ->  Pose = Pose0, Free = true
    ;   standing_pose_for_point([X, Y], Hand, 0.0, Pose, _, Free)
    ).

% ---------------------------------------------------------------------------------------
% Standing at a point

%!  standing_pose_for_point(+Point, +Hand, -Pose) is det.
%
%   Where to stand to work at Point with Hand, at the usual stand-off.
%
%   @throws plan_failure(location_unreachable, Context) when no furniture holds Point.

standing_pose_for_point(Point, Hand, Pose) :-
    standing_pose_for_point(Point, Hand, 0.0, Pose, _).

%!  standing_pose_for_point(+Point, +Hand, +Nearer, -Pose, -Shift) is det.
%
%   The furniture whose top or inside holds Point is worked at from its front (or, for
%   a table, from its nearest edge), Nearer metres closer than the usual stand-off;
%   Shift is how far Pose had to move aside from the blocked pose with the shoulder in
%   line with Point.
%
%   @throws plan_failure(location_unreachable, Context) when no furniture holds Point.

standing_pose_for_point(Point, Hand, Nearer, Pose, Shift) :-
    standing_pose_for_point(Point, Hand, Nearer, Pose, Shift, _).

%   standing_pose_for_point(+Point, +Hand, +Nearer, -Pose, -Shift, -Free): as /5, and
%   whether Pose is free (see free_standing_pose/4).
standing_pose_for_point([X, Y], Hand, Nearer, [SX, SY, SYaw], Shift, Free) :-
    (   furniture_at_point([X, Y], Furniture)
    ->  working_side(Furniture, [X, Y], Normal, FaceDistance)
    ;   throw_failure(location_unreachable, _{point: [X, Y]})
    ),
    (   furniture(Furniture, table)
    ->  robot_parameter(table_stand_off, Off)
    ;   Hand == both
    ->  robot_parameter(two_hand_stand_off, Off)
    ;   robot_parameter(stand_off, Off)
    ),
    Normal = [NX, NY],
    D is FaceDistance + Off - Nearer,
    BX is X + NX*D,
    BY is Y + NY*D,
    SYaw is atan2(-NY, -NX),
    shoulder_shift(Hand, SYaw, DX, DY),
    SX0 is BX - DX,
    SY0 is BY - DY,
    free_standing_pose([SX0, SY0, SYaw], [NX, NY], [SX, SY], Free),
    hypot(SX - SX0, SY - SY0, Shift).

%   free_standing_pose(+Pose, +Normal, -XY, -Free): Pose, or the nearest of a few poses
%   beside it along the face or a little further back, that the geometry oracle does
%   not report blocked (by an obstacle in the way) and from which the arm has not failed
%   to reach before (standing_pose_rejected_near/2), with Free true; those whose
%   footprint holds no thing believed on the floor (floor_free/2) come first. Pose
%   itself, with Free false, when all are blocked or rejected.
free_standing_pose([X, Y, _], [NX, NY], [FX, FY], Free) :-
    (   member(Floor, [clear, any]),
        member(Along-Back, [0.0-0.0, 0.15-0.0, -0.15-0.0, 0.0-0.1, 0.3-0.0, -0.3-0.0]),
        FX is X - NY*Along + NX*Back,
        FY is Y + NX*Along + NY*Back,
        \+ standing_pose_rejected_near(FX, FY),
        (   Floor == clear -> floor_free(FX, FY) ; true ),
        base_free(FX, FY)
    ->  Free = true
    ;   FX = X, FY = Y, Free = false
    ).

shoulder_shift(Hand, Yaw, DX, DY) :-
    robot_parameter(shoulder_lateral, L0),
    (   Hand == left -> L = L0
    ;   Hand == both -> robot_parameter(two_hand_lateral, L)
    ;   L is -L0
    ),
    DX is -sin(Yaw)*L,
    DY is cos(Yaw)*L.
