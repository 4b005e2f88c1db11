:- module(heuristics,
          [ robot_parameter/2           % ?Name, ?Value
          ]).
:- use_module(library(lists), [member/2]).
:- use_module(designators).
:- use_module(designators/entities, [entity_radius/2]).
:- use_module(designators/locations, [location_contains/2, location_obstructions/3, standing_on/2,
                                      cover_neighbours/3, cover_location/3]).
:- use_module(designators/trajectories, [pre_grasp_point/5]).
:- use_module(beliefs).
:- use_module(semantic_map).
:- use_module(ontology).
:- use_module(articulations).
:- use_module(geometry, [geometric_property/2]).
:- use_module(heuristics/grasping).
:- use_module(heuristics/articulated).
:- use_module(heuristics/searching).
:- use_module(heuristics/table_setting).
:- use_module(heuristics/cooking).
:- use_module(heuristics/navigation).

/** <module> Heuristics: the parameters that plans abstract from

The heuristic slot of a plan names goals of this module; they bind the plan's free
parameters (hand, standing pose, grip pose, trajectory, closing velocity, ...) from
the robot's beliefs, the semantic map and the designators, when the plan is expanded.
A heuristic that cannot supply a value throws the plan failure that says why, for
instance plan_failure(hand_unavailable, Context).

This file holds the core that the others build on: the robot's parameters and state,
designator ids, entities and containers, the choice of hand, standing poses, furniture
geometry and locations. The heuristics of one kind of plan are in a module of their
own under heuristics/, imported here so that plans call them all as heuristics:Goal:

    * heuristics/grasping.pl: gripping, lifting, retracting, putting down, letting go
    * heuristics/articulated.pl: opening and closing doors and drawers
    * heuristics/searching.pl: where to look and from where
    * heuristics/table_setting.pl: the items of a cover
    * heuristics/cooking.pl: switches, water, stirring, pouring
    * heuristics/navigation.pl: the loose things the base drives around

Those modules call the core helpers here module-qualified (heuristics:entity_object/2).
The run's memory is kept here as dynamic predicates, which executive.pl resets:
designator_memo/2, grip_record/4, closing_deferred/1 and standing_pose_rejected/2.

    ?- heuristics:view_pose(cupboard, Pose, Tilt).
*/

%!  robot_parameter(?Name, ?Value) is nondet.
%
%   Dimensions of the robot that the heuristics plan with (python/sim/b21_model.py).

robot_parameter(base_radius, 0.26).
robot_parameter(floor_clearance, 0.32).      % base centre to a thing on the floor: the base planner's footprint, m
robot_parameter(shoulder_lateral, 0.22).
robot_parameter(stand_off, 0.43).            % base centre to a furniture front, m
robot_parameter(table_stand_off, 0.33).      % base centre to a table edge, m
robot_parameter(nearer_step, 0.1).           % how much nearer to stand for a grip out of reach, m
robot_parameter(shifted_pose_cost, 3.0).     % carrying: a metre of standing beside the entity costs as 3 m driven
robot_parameter(handle_approach, 0.12).
robot_parameter(drop_approach, 0.05).
robot_parameter(drop_clearance, 0.012).     % a held thing let go this far above its support, m
robot_parameter(percept_period, 0.5).        % the executive's perception cycle, s
robot_parameter(view_distance, 0.98).        % base centre to the face of a place it looks at, m
robot_parameter(table_view_distance, 0.5).
robot_parameter(view_half_angle, 0.45).      % half the camera's 60 degree view, less a margin, rad
robot_parameter(pour_turn, 2.2).              % a wrist turn that tips a held container past pouring, rad
robot_parameter(pour_opening_offset, 0.4).    % its opening comes down this many heights beside the hand
robot_parameter(pour_above, 0.25).            % the hand above the bottom of the container poured into, m
robot_parameter(pour_approach_back, 0.3).     % the held container rises this far short of the pour, m
robot_parameter(pour_two_hand_short, 0.09).   % a two-hand pour: the middle held this far short of the target's, m
robot_parameter(pour_two_hand_tilt, -1.95).   % both wrists pitched forward by this, rad
robot_parameter(stir_aside, 0.25).            % the stirring hand drawn aside to let the camera look in, m
robot_parameter(stir_aside_back, 0.2).        % ... and drawn back towards the robot (the arm's reach), m
robot_parameter(camera_height, 1.45).
robot_parameter(camera_behind_centre, 0.12).
robot_parameter(camera_pan_limit, 2.5).            % rad either way (python/sim/README.md)
robot_parameter(camera_tilt_range, [-0.4, 1.2]).  % rad, positive looks down
robot_parameter(camera_clear_view_tilt, 1.0).  % rad: the floor nearer than this is hidden by the base
robot_parameter(finger_velocity, 0.05).      % m/s
robot_parameter(lift_height, 0.12).
robot_parameter(lift_height_inside, 0.03).   % under a cupboard's board
robot_parameter(lift_height_drawer, 0.15).   % out of a drawer, at least
robot_parameter(drawer_rim_clearance, 0.08). % a held thing's bottom over a drawer's rim (its front is 4.5 cm above)
robot_parameter(two_hand_lift_height, 0.25). % a pot over what stands beside it
robot_parameter(two_hand_carry_bottom, 1.05). % and its bottom over a colander on the worktop, m
robot_parameter(two_hand_stand_off, 0.34).
robot_parameter(two_hand_lift_pull, 0.08). % towards the robot, where straight up is out of reach, m
robot_parameter(two_hand_retreat_height, 0.08). % up from the handles let go of, m
robot_parameter(two_hand_lateral, -0.05).     % the base a little to the left of the middle
robot_parameter(carry_speed, 0.5).           % m/s, with one hand or none
robot_parameter(two_hand_carry_speed, 0.2).
robot_parameter(approach_height, 0.10).
robot_parameter(entry_margin, 0.08).           % a reach into furniture ends this far in front of it, m
robot_parameter(push_reach, 0.70).            % a drawer front is pushed at most this far ahead of the base, m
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

%   carry_speed(+Hand, -Speed): how fast the base may drive with what Hand holds.
carry_speed(both, V) :- !,
    robot_parameter(two_hand_carry_speed, V).
carry_speed(_, V) :-
    robot_parameter(carry_speed, V).

%   backed_off_pose(+Distance, -Pose): Distance straight back from the robot's pose.
backed_off_pose(Distance, [X, Y, Yaw]) :-
    robot_base_pose([X0, Y0, Yaw]),
    X is X0 - Distance*cos(Yaw),
    Y is Y0 - Distance*sin(Yaw).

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

%!  arm_targets(+Left, +Right, +Grasps, +Planned, -LeftTarget, -RightTarget) is det.
%
%   The arms_pose parameters of each arm: position, grasp type and yaw, and whether the
%   path is planned (true) or straight (false). Grasps is one grasp or Left-Right.

arm_targets(Left, Right, Grasps, Planned, LeftTarget, RightTarget) :-
    (   Grasps = LeftGrasp-RightGrasp -> true ; LeftGrasp = Grasps, RightGrasp = Grasps ),
    arm_target(Left, LeftGrasp, Planned, LeftTarget),
    arm_target(Right, RightGrasp, Planned, RightTarget).

arm_target(Position, Grasp, Planned, _{position: Position, grasp: Type, yaw: Yaw, planned: @(Planned)}) :-
    grasp_parts(Grasp, Type, Yaw).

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

designator_has_reference(Entity0) :-
    designator_id(Entity0, Entity),
    designator_reference(Entity, _).

entity_object(Entity, Object) :-
    (   designator_reference(Entity, Object)
    ->  true
    ;   throw_failure(object_not_found, _{designator: Entity})
    ).

%   entity_in_hand(+Entity, ?Hand): Hand (any, both, left or right) holds the entity.
entity_in_hand(Entity, Hand) :-
    atom(Entity),                   % a description refers to nothing yet
    designator_reference(Entity, Object),
    (   Hand == any -> once(hand_holding(_, Object))
    ;   Hand == both -> hand_holding(left, Object), hand_holding(right, Object)
    ;   hand_holding(Hand, Object)
    ).

%   held_with(+Object, -Hand): the hand that holds Object, `both` when both do.
held_with(Object, Hand) :-
    hand_holding(H, Object), !,
    (   hand_holding(left, Object), hand_holding(right, Object) -> Hand = both ; Hand = H ).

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

%   grip_record(?Object, ?Hand, ?Grasp, ?Offset): how a hand holds Object, the grasp
%   relative to the robot's heading and Offset = offset(Ahead, Left, Above), where the
%   object's centre is from the grip point, in the robot's frame (heuristics/grasping.pl).
:- dynamic grip_record/4.

%   closing_deferred(?Container): a container left open for a plan above to close
%   (told by the executive, read by the plans through heuristics/articulated.pl).
:- dynamic closing_deferred/1.

% ---------------------------------------------------------------------------------------
% Hands

%!  gripping_hand(+Entity, ?Hand) is det.
%
%   A free hand that can grip the entity, or `both` for entities that need two.
%   A hand chosen by a higher-level plan is kept when it is free.
%
%   @throws plan_failure(hand_unavailable, Context) when no such hand is free.

gripping_hand(Entity, Hand) :-
    entity_object(Entity, Object),
    (   nonvar(Hand)
    ->  (   hand_can_grip(Hand, Object) -> true
        ;   throw_failure(hand_unavailable, _{entity: Object, hand: Hand})
        )
    ;   designator_solution(some(hand, [hand_free, gripable_with(Object)]), H)
    ->  Hand = H
    ;   throw_failure(hand_unavailable, _{entity: Object})
    ).

%!  chosen_hand(+Entity, +Requested, -Hand) is det.
%
%   The hand to grip Entity with: Requested, or a free hand that can grip it when
%   Requested is `any`.

chosen_hand(Entity, Requested, Hand) :-
    (   Requested == any -> true ; Hand = Requested ),
    gripping_hand(Entity, Hand).

hand_can_grip(Hand, Object) :-
    designator_solution(some(hand, [hand_free, gripable_with(Object)]), Hand), !.

%!  carry_hand(+Entity, +Location, -Hand) is det.
%
%   The carrying plan's choice of hand, from both ends: the hand (or hands) that hold
%   the entity already; else, among the hands that can grip the entity from a standing
%   pose clear of open doors, the one whose standing poses for picking and for placing
%   lie closest together, so that the robot drives least between them.
%
%   @throws plan_failure(location_occupied, _) where no spot of Location is free,
%   plan_failure(location_unreachable, _) where no hand reaches both ends,
%   plan_failure(hand_unavailable, _) where no free hand can grip the entity.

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
        (   Costed == []
        ->  location_point(Location, Entity, _),  % no free spot left: location_occupied
            throw_failure(location_unreachable, _{entity: Object, reason: "no hand can both pick and place it"})
        ;   keysort(Costed, [_-Hand|_])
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

%   reachable_grip_standing_pose(+Entity, +Hand, -Pose, -Shift): the first standing pose, at the
%   usual distance from the furniture or a step nearer (for a low grip from above), that
%   is clear of open doors and from which the hand reaches the entity's grip points.
%   Shift is how far the pose lies beside the one with the shoulder in line with the
%   entity, where that one is blocked (by an obstacle, or by a door open or to be
%   opened on the hinge's side); the arm then reaches in at a slant.
%   Poses whose footprint holds a thing believed on the floor come only after all others
%   (the base can push a fallen plate aside, but not through every pose).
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
    ;   geometric_property(base_pose_free(X, Y), Free),
        Free \== false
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

grip_standing_pose(Entity, Hand, Pose) :-
    (   reachable_grip_standing_pose(Entity, Hand, P, _)
    ->  Pose = P
    ;   entity_object(Entity, Object),
        object_pose(Object, [X, Y, _Z|_]),
        standing_pose_for_point([X, Y], Hand, Pose)
    ).

%   put_down_place(+Location, +Entity, +Hand, -Point, -Pose): where at Location to put
%   down what Hand holds, and where to stand for it: the location's first spot (in the
%   designator's order) from whose standing pose the base fits, the arm has not failed
%   before and the oracle does not rule out the drop; the first spot and its usual pose
%   when no spot among the first few has such a pose (an open drawer in front of the
%   whole counter).  Throws location_occupied where the location has no free spot.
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

%   put_down_standing_pose(+Point, +Hand, -Pose): where to stand to put down at Point
%   what Hand holds: the usual stand-off from the furniture, or a step nearer where the
%   geometry oracle says the hand does not reach the point from there (a spot deep in
%   the sink, put down with a side grasp).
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

%   standing_pose_for_point(+Point, +Hand, +Nearer, -Pose, -Shift): the furniture whose
%   top or inside holds Point is worked at from its front (or, for a table, from its
%   nearest edge), Nearer metres closer than the usual stand-off; Shift is how far Pose
%   had to move aside from the blocked pose with the shoulder in line with Point.
standing_pose_for_point(Point, Hand, Pose) :-
    standing_pose_for_point(Point, Hand, 0.0, Pose, _).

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
%   to reach before (standing_pose_rejected/2), with Free true; those whose footprint
%   holds no thing believed on the floor (floor_free/2) come first. Pose itself, with
%   Free false, when all are blocked or rejected.
free_standing_pose([X, Y, _], [NX, NY], [FX, FY], Free) :-
    (   member(Floor, [clear, any]),
        member(Along-Back, [0.0-0.0, 0.15-0.0, -0.15-0.0, 0.0-0.1, 0.3-0.0, -0.3-0.0]),
        FX is X - NY*Along + NX*Back,
        FY is Y + NX*Along + NY*Back,
        \+ rejected_near(FX, FY),
        (   Floor == clear -> floor_free(FX, FY) ; true ),
        geometric_property(base_pose_free(FX, FY), Answer),
        Answer \== false
    ->  Free = true
    ;   FX = X, FY = Y, Free = false
    ).

%   standing_pose_rejected(?X, ?Y): the arm failed to reach what it was to put down
%   from a base standing at X, Y in this run (told by a plan's recovery).
:- dynamic standing_pose_rejected/2.

rejected_near(X, Y) :-
    standing_pose_rejected(RX, RY),
    (X - RX)**2 + (Y - RY)**2 < 0.05**2,
    !.

shoulder_shift(Hand, Yaw, DX, DY) :-
    robot_parameter(shoulder_lateral, L0),
    (   Hand == left -> L = L0
    ;   Hand == both -> robot_parameter(two_hand_lateral, L)
    ;   L is -L0
    ),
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

%   entity_at_location(+Entity, +Location): the entity the designator refers to lies at
%   the location (and no hand holds it), as believed.
entity_at_location(Entity0, Location) :-
    designator_id(Entity0, Entity),
    designator_reference(Entity, Object),
    \+ hand_holding(_, Object),
    \+ object_stale(Object),
    location_properties(Location, Props),
    location_contains(Props, Object).

%   location_properties(+Location, -Props): the properties of a location designator,
%   given as its description or its id.
location_properties(some(location, Props), Props) :- !.
location_properties(Location, Props) :-
    designator_description(Location, some(location, Props)).

%   location_litter(+Location, +Entity, -Thing): each believed Thing that stands where
%   Entity is to be put at Location.
location_litter(Location, Entity, Thing) :-
    entity_object(Entity, Object),
    designator_extend(Location, [for(Object)], Extended),
    designator_description(Extended, some(location, Props)),
    location_obstructions(Props, _, Things),
    member(Thing, Things).

%   parking_spot(+Location, +Entity, -Hand, -Spot): the entity is held with Hand, and
%   Spot (a location designator) is a free spot for it on the surface Location is on,
%   nearest the robot and away from every cover's spots (there it would be another
%   person's, and litter another spot): where it waits while both hands clear
%   Location.  Fails when the entity is not in a hand or Location names no surface.
parking_spot(Location, Entity, Hand, some(location, [on(Surface), for(Object), not(in_a_cover)])) :-
    atom(Entity),
    designator_reference(Entity, Object),
    held_with(Object, Hand),
    location_properties(Location, Props),
    memberchk(on(Surface), Props).

%   litter_destination(+Thing, -Destination): where a thing taken off a spot goes, best
%   first: a dirty thing to the sink, a clean one to where things of its kind are kept;
%   else, where the hand cannot put it there, on the worktop.
litter_destination(Thing, some(location, [in(Place)])) :-
    (   object_property(Thing, status, dirty)
    ->  Place = sink
    ;   object_type(Thing, Type),
        storage_place(Type, Place0)
    ->  Place = Place0
    ;   Place = sink
    ).
litter_destination(_Thing, some(location, [on(worktop)])).

%!  location_free(+Point, +Entity) is semidet.
%
%   No other believed object stands where Entity is to be put (a littered table); at
%   Entity's spot of a cover, the cover's other things at their own spots do not count
%   (cover_neighbours/3).

location_free([X, Y, Z], Entity) :-
    entity_object(Entity, Object),
    entity_radius(Object, R),
    \+ ( believed_object(Other),
         Other \== Object,
         \+ hand_holding(_, Other),
         object_pose(Other, [OX, OY, OZ|_]),
         standing_on(OZ, Z),
         entity_radius(Other, RO),
         hypot(OX - X, OY - Y, D),
         D < R + RO,
         \+ ( cover_neighbours(Seat, Object, Other),
              catch(cover_location(Seat, Object, [SX, SY, _]), error(_, _), fail),
              hypot(SX - X, SY - Y, DS),
              DS < 0.1 )
       ).
