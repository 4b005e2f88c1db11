:- module(heuristics_core,
          [ robot_parameter/2,          % ?Name, ?Value
            throw_failure/2,            % +Kind, +Context
            robot_near_pose/1,          % +Pose
            empty_hand/1,               % ?Hand
            arm_idle/1,                 % +Hand
            hand_position/2,            % +Hand, -Position
            carry_speed/2,              % +Hand, -Speed
            backed_off_pose/2,          % +Distance, -Pose
            base_free/2,                % +X, +Y
            hypot/3,                    % +DX, +DY, -D
            opening_velocity/2,         % +Hand, -Velocity
            closing_velocity/2,         % +Entity, -Velocity
            gripping_end_velocity/2,    % +Entity, -Velocity
            one_hand/1,                 % +Hand
            grasp_parts/3,              % +Grasp, -Type, -Yaw
            arm_targets/6,              % +Left, +Right, +Grasps, +Planned, -LeftTarget, -RightTarget
            designator_id/2,            % +DesignatorOrId, -Id
            designator_has_reference/1, % +Entity
            entity_match_within_reach/1, % +Entity
            entity_object/2,            % +Entity, -Object
            entity_in_hand/2,           % +Entity, ?Hand
            held_with/2,                % +Object, -Hand
            entity_container/2,         % +Entity, -Container
            container_open_or_none/1,   % +Container
            container_closed_or_none/1, % +Container
            container_part/2,           % ?Container, ?Part
            articulation_believed_at/2, % +Part, +Position
            gripping_hand/2,            % +Entity, ?Hand
            chosen_hand/3,              % +Entity, +Requested, -Hand
            furniture_at_point/2,       % +XY, -Furniture
            working_side/4,             % +Furniture, +XY, -Normal, -Distance
            local_point/3,              % +Furniture, +XY, -UV
            world_point/3               % +Furniture, +UV, -XY
          ]).
:- use_module(library(lists), [member/2]).
:- use_module('../designators', [designator_create/2, designator_reference/2, designator_solution/2]).
:- use_module('../beliefs', [robot_base_pose/1, robot_state/2, hand_holding/2, object_location/2,
                             part_state/3, object_beyond_reach/1]).
:- use_module('../semantic_map', [furniture/2, furniture_pose/2, furniture_size/2, door_of/2,
                                  part_of/2]).
:- use_module('../articulations', [articulation_opening/2]).
:- use_module(memory, [designator_memo/2, designator_memo_add/2]).
:- use_module('../geometry', [geometric_property/2]).
:- use_module('../robot_model', [robot_dimension/2]).

/** <module> The core the heuristics build on

The robot's parameters and state, designator ids, entities and the containers that
hold them, the choice of hand, and the geometry of furniture: the helpers that the
heuristics of each kind of plan (grasping.pl, articulated.pl, ...) share, and that
plans name directly (heuristics.pl reexports those).

    ?- robot_parameter(stand_off, D).
    D = 0.43.
*/

%!  robot_parameter(?Name, ?Value) is nondet.
%
%   Dimensions of the robot that the heuristics plan with, and the settings of its
%   plans. Those of its body that its model states (the base's radius, the shoulders',
%   the camera's place and limits) are read from the model (robot_model.pl).

robot_parameter(base_radius, R) :- robot_dimension(base_radius, R).
robot_parameter(floor_clearance, 0.32).      % base centre to a thing on the floor: the base planner's footprint, m
robot_parameter(shoulder_lateral, D) :- robot_dimension(shoulder_lateral, D).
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
robot_parameter(camera_height, H) :- robot_dimension(camera_height, H).
robot_parameter(camera_behind_centre, D) :- robot_dimension(camera_behind_centre, D).
robot_parameter(camera_pan_limit, L) :- robot_dimension(camera_pan_limit, L).  % rad either way
robot_parameter(camera_tilt_range, R) :- robot_dimension(camera_tilt_range, R).  % rad, positive looks down
robot_parameter(finger_thickness, T) :- robot_dimension(finger_thickness, T).
robot_parameter(camera_clear_view_tilt, 1.0).  % rad: the floor nearer than this is hidden by the base
robot_parameter(finger_velocity, 0.05).      % m/s
robot_parameter(lift_height, 0.12).
robot_parameter(lift_height_inside, 0.03).   % under a cupboard's board
robot_parameter(lift_height_drawer, 0.15).   % out of a drawer, at least
robot_parameter(drawer_rim_clearance, 0.08). % a held thing's bottom over a drawer's rim (its front is 4.5 cm above)
robot_parameter(two_hand_lift_height, 0.25). % a pot over what stands beside it
robot_parameter(two_hand_carry_bottom, 1.05). % and its bottom over a colander on the worktop, m
robot_parameter(two_hand_stand_off, 0.34).
robot_parameter(two_hand_lift_pull, 0.14). % level towards the robot, out from under a tap's spout, m
robot_parameter(two_hand_retreat_height, 0.08). % up from the handles let go of, m
robot_parameter(two_hand_lateral, -0.05).     % the base a little to the left of the middle
robot_parameter(carry_speed, 0.5).           % m/s, with one hand or none
robot_parameter(two_hand_carry_speed, 0.2).
robot_parameter(approach_height, 0.10).
robot_parameter(entry_margin, 0.08).           % a reach into furniture ends this far in front of it, m
robot_parameter(push_reach, 0.70).            % a drawer front is pushed at most this far ahead of the base, m
robot_parameter(pose_tolerance, 0.05).
robot_parameter(yaw_tolerance, 0.1).

%!  throw_failure(+Kind, +Context) is det.
%
%   Throws the plan failure of Kind with Context, a dict of what was sought.
%
%   @throws plan_failure(Kind, Context) always.

throw_failure(Kind, Context) :-
    throw(plan_failure(Kind, Context)).

% ---------------------------------------------------------------------------------------
% The robot's own state

%!  robot_near_pose(+Pose) is semidet.
%
%   The robot's base stands at Pose = [X, Y, Yaw], within the pose tolerances (any
%   heading where Yaw is unbound or null).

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

%!  empty_hand(?Hand) is nondet.
%
%   Hand (left or right) holds nothing.

empty_hand(Hand) :-
    member(Hand, [left, right]),
    \+ hand_holding(Hand, _),
    \+ hand_holding(both, _).

%!  arm_idle(+Hand) is semidet.
%
%   The robot's state says the arm of Hand is at its idle pose.

arm_idle(Hand) :-
    robot_state(idle, Idle),
    get_dict(Hand, Idle, true).

%!  hand_position(+Hand, -Position) is det.
%
%   Where the robot's state says the hand is.
%
%   @throws plan_failure(hand_unavailable, Context) when the state does not say.

hand_position(Hand, Position) :-
    (   robot_state(hand_positions, Hands),
        get_dict(Hand, Hands, Position)
    ->  true
    ;   throw_failure(hand_unavailable, _{hand: Hand, reason: "hand position unknown"})
    ).

%!  carry_speed(+Hand, -Speed) is det.
%
%   How fast the base may drive with what Hand holds (both: slower).

carry_speed(both, V) :- !,
    robot_parameter(two_hand_carry_speed, V).
carry_speed(_, V) :-
    robot_parameter(carry_speed, V).

%!  backed_off_pose(+Distance, -Pose) is det.
%
%   The pose Distance straight back from the robot's pose, facing the same way; where
%   the geometry oracle says the base does not fit there (it backs towards a door open
%   beside it), the first that fits of the poses a little to either side of it.

backed_off_pose(Distance, [X, Y, Yaw]) :-
    robot_base_pose([X0, Y0, Yaw]),
    BX is X0 - Distance*cos(Yaw),
    BY is Y0 - Distance*sin(Yaw),
    (   member(Side, [0.0, 0.05, -0.05, 0.1, -0.1]),
        X is BX - Side*sin(Yaw),
        Y is BY + Side*cos(Yaw),
        base_free(X, Y)
    ->  true
    ;   X = BX,
        Y = BY
    ).

%!  base_free(+X, +Y) is semidet.
%
%   The base may stand at X, Y: the geometry oracle does not find its footprint in
%   furniture or an obstacle there (no oracle: it may).

base_free(X, Y) :-
    geometric_property(base_pose_free(X, Y), Answer),
    Answer \== false.

%!  hypot(+DX, +DY, -D) is det.
%
%   D is the length of the vector DX, DY (expressions).

hypot(DX, DY, D) :-
    D is sqrt(DX*DX + DY*DY).

%!  opening_velocity(+Hand, -Velocity) is det.
%
%   How fast the fingers of Hand open.

opening_velocity(_Hand, V) :-
    robot_parameter(finger_velocity, V).

%!  closing_velocity(+Entity, -Velocity) is det.
%
%   How fast the fingers close on Entity.

closing_velocity(_Entity, V) :-
    robot_parameter(finger_velocity, V).

%!  gripping_end_velocity(+Entity, -Velocity) is det.
%
%   The finger velocity at which a grip of Entity counts as closed.

gripping_end_velocity(_Entity, 0.0).

%!  one_hand(+Hand) is semidet.
%
%   Hand is one hand (left or right), not both.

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
%   retries of a plan keep using (and excluding) the same designator
%   (heuristics_memory:designator_memo/2).

designator_id(Id, Id) :-
    atom(Id), !.
designator_id(Description, Id) :-
    (   designator_memo(Key, Id0), Key =@= Description
    ->  Id = Id0
    ;   designator_create(Description, Id),
        designator_memo_add(Description, Id)
    ).

%!  designator_has_reference(+Entity) is semidet.
%
%   The entity designator (a description or an id) refers to a believed object.

designator_has_reference(Entity0) :-
    designator_id(Entity0, Entity),
    designator_reference(Entity, _).

%!  entity_match_within_reach(+Entity) is semidet.
%
%   The entity designator (a description or an id) matches a believed object that is
%   not beyond reach (object_beyond_reach/1: no trajectory reached it where it is now):
%   else the search for the entity looks further before it settles for one out of
%   reach.

entity_match_within_reach(Entity0) :-
    designator_id(Entity0, Entity),
    designator_solution(Entity, Object),
    atom(Object),
    \+ object_beyond_reach(Object),
    !.

%!  entity_object(+Entity, -Object) is det.
%
%   The object the entity designator refers to.
%
%   @throws plan_failure(object_not_found, Context) when it refers to none.

entity_object(Entity, Object) :-
    (   designator_reference(Entity, Object)
    ->  true
    ;   throw_failure(object_not_found, _{designator: Entity})
    ).

%!  entity_in_hand(+Entity, ?Hand) is semidet.
%
%   Hand (any, both, left or right) holds the entity.

entity_in_hand(Entity, Hand) :-
    atom(Entity),                   % a description refers to nothing yet
    designator_reference(Entity, Object),
    (   Hand == any -> once(hand_holding(_, Object))
    ;   Hand == both -> hand_holding(left, Object), hand_holding(right, Object)
    ;   hand_holding(Hand, Object)
    ).

%!  held_with(+Object, -Hand) is semidet.
%
%   The hand that holds Object, `both` when both do.

held_with(Object, Hand) :-
    hand_holding(H, Object), !,
    (   hand_holding(left, Object), hand_holding(right, Object) -> Hand = both ; Hand = H ).

%!  entity_container(+Entity, -Container) is det.
%
%   The container with a door or drawer that holds the entity, or none.
%
%   @throws plan_failure(object_not_found, Context) when the entity refers to nothing.

entity_container(Entity, Container) :-
    entity_object(Entity, Object),
    (   object_location(Object, in(C)), container_part(C, _)
    ->  Container = C
    ;   Container = none
    ).

%!  container_open_or_none(+Container) is semidet.
%
%   Container is believed open. A place with no door or drawer, such as a table,
%   counts as open and as closed.

container_open_or_none(Container) :-
    (   container_part(Container, Part)
    ->  articulation_believed_at(Part, open)
    ;   true
    ).

%!  container_closed_or_none(+Container) is semidet.
%
%   Container is believed closed, or has no door or drawer.

container_closed_or_none(Container) :-
    (   container_part(Container, Part)
    ->  articulation_believed_at(Part, closed)
    ;   true
    ).

%!  container_part(?Container, ?Part) is nondet.
%
%   The articulated part that opens Container: the door of a cupboard or dishwasher,
%   or the drawer itself.

container_part(Container, Door) :-
    door_of(Door, Container), !.
container_part(Drawer, Drawer) :-
    furniture(Drawer, drawer).

%!  articulation_believed_at(+Part, +Position) is semidet.
%
%   The door or drawer Part is believed at Position (open or closed).

articulation_believed_at(Part, Position) :-
    part_state(Part, state, State),
    State == Position.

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
%
%   @throws plan_failure(hand_unavailable, Context) when that hand is not free.

chosen_hand(Entity, Requested, Hand) :-
    (   Requested == any -> true ; Hand = Requested ),
    gripping_hand(Entity, Hand).

hand_can_grip(Hand, Object) :-
    designator_solution(some(hand, [hand_free, gripable_with(Object)]), Hand), !.

% ---------------------------------------------------------------------------------------
% Furniture geometry

%!  furniture_at_point(+XY, -Furniture) is semidet.
%
%   The furniture whose footprint contains XY. A drawer counts first, where it is
%   believed to be pulled out to.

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

%!  working_side(+Furniture, +XY, -Normal, -Distance) is det.
%
%   The outward normal of the face of Furniture the robot works from and the distance
%   of XY from that face.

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

%!  local_point(+Furniture, +XY, -UV) is det.
%
%   The point XY of the world in the frame of Furniture.

local_point(Furniture, [X, Y], [U, V]) :-
    furniture_pose(Furniture, [FX, FY, Yaw]),
    DX is X - FX, DY is Y - FY,
    U is cos(Yaw)*DX + sin(Yaw)*DY,
    V is -sin(Yaw)*DX + cos(Yaw)*DY.

%!  world_point(+Furniture, +UV, -XY) is det.
%
%   The point UV in the frame of Furniture in the world's frame.

world_point(Furniture, [U, V], [X, Y]) :-
    furniture_pose(Furniture, [FX, FY, Yaw]),
    X is FX + cos(Yaw)*U - sin(Yaw)*V,
    Y is FY + sin(Yaw)*U + cos(Yaw)*V.
