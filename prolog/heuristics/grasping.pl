:- module(grasping_heuristics,
          [ grip_trajectory/6,          % +Entity, +Hand, -Entry, -Approach, -Grip, -Grasp
            two_hand_grip/6,            % +Entity, -LeftApproach, -RightApproach, -LeftGrip, -RightGrip, -Grasps
            lift_position/4,            % +Entity, +Hand, -Position, -Grasp
            held_grasp/3,               % +Object, +Hand, -Grasp
            hands_shifted/5,            % +Object, +[X, Y], +DZ, -Left, -Right
            two_hand_lift/3,            % +Entity, -Path, -Grasps
            retract_points/5,           % +Entity, +Hand, -Out, -Carry, -Grasp
            carry_point/4,              % +Entity, +Hand, -Carry, -Grasp
            carry_point_wide/3,         % +Hand, +Carry, -Wide
            withdraw_distance/3,        % +Hand, +Out, -Distance
            raised_point/3,             % +Hand, +Rise, -Point
            two_hand_retreat/4,         % +Entity, -Left, -Right, -Grasps
            drop_site/2,                % +Hand, -Point
            drop_site_view/3,           % +Hand, -Point, -Back
            drop_trajectory/6,          % +Entity, +Hand, +Point, -Approach, -Put, -Grasp
            drop_reachable_from/4,      % +Object, +Hand, +Point, +Pose
            two_hand_drop/7,            % +Entity, +Point, -LeftApproach, -RightApproach, -Left, -Right, -Grasps
            retreat_positions/4,        % +Hand, +Entity, -Positions, -Grasp
            release_opening/2,          % +Entity, -Opening
            grip_opening/2              % +Entity, -Opening
          ]).
:- use_module(library(apply), [maplist/3]).
:- use_module(library(lists), [member/2]).
:- use_module('../designators', [designator_solution/2]).
:- use_module('../geometry', [geometric_property/2]).
:- use_module('../designators/entities', [entity_radius/2]).
:- use_module('../beliefs', [object_pose/2, object_location/2, object_place/2,
                              robot_base_pose/1]).
:- use_module('../ontology', [object_property/3]).
:- use_module('../semantic_map', [furniture/2, furniture_size/2, furniture_pose/2,
                                   container_region/4]).
:- use_module(core, [robot_parameter/2, throw_failure/2, entity_object/2, hand_position/2,
                     grasp_parts/3, furniture_at_point/2, local_point/3]).
:- use_module(memory, [grip_record/4, grip_record_put/4]).

/** <module> Heuristics of gripping, lifting, carrying and putting down

The grip, lift, retract and drop points of the manipulation plans, for one hand or
both. The grasp a hand holds an entity with is remembered in
heuristics_memory:grip_record/4 (relative to the robot's heading, with the grip's
height above the object's centre), so that the entity is put down at the height it was
taken from and the hand withdraws along its approach.

    ?- heuristics:designator_id(some(entity, [type(cup)]), Cup),
       grasping_heuristics:release_opening(Cup, Opening).
    Opening = 0.1.          % once a cup (8 cm across) is believed
*/

% ---------------------------------------------------------------------------------------
% Gripping

%!  grip_trajectory(+Entity, +Hand, -Entry, -Approach, -Grip, -Grasp) is det.
%
%   The pre-grasp and grip points and the grasp (top or side) from the trajectory
%   designator, and the point the planned reach ends at: for a top grasp, Entry is the
%   pre-grasp point drawn out in front of the furniture the entity is in (a shelf
%   under a board), so that the hand goes in in a straight line over what stands
%   there instead of on a planned path that may brush a thin plate off the board.
%   Entry is Approach for a side grasp (its approach is straight in already, and a
%   longer straight reach keeps the elbow low, under the board's edge) and where the
%   pre-grasp point is outside. The grip's height above the object's centre is
%   remembered, so that the entity can be put down at the same height above a surface.
%
%   @throws plan_failure(location_unreachable, Context) if no trajectory reaches it.

grip_trajectory(Entity, Hand, Entry, Approach, Grip, Grasp) :-
    entity_object(Entity, Object),
    (   designator_solution(some(trajectory, [collision_free, gripable_at(Object), reachable_with(Hand)]), T)
    ->  get_dict(approach, T, Approach),
        get_dict(grip, T, Grip),
        get_dict(grasp, T, Type),
        get_dict(yaw, T, Yaw),
        Grasp = grasp(Type, Yaw),
        entry_point(Type, Object, Approach, Entry),
        record_grip(Object, Hand, Grasp, Grip)
    ;   throw_failure(location_unreachable, _{entity: Object, hand: Hand})
    ).

%   Out of the furniture the object is in, along the robot's heading (it stands facing
%   the furniture's front): the pre-grasp point moved back to entry_margin in front of
%   the front face.
entry_point(top, Object, Approach, Entry) :-
    object_location(Object, in(F)),
    furniture_pose(F, [FX, FY, _]),
    furniture_size(F, [Depth|_]),
    robot_base_pose([_, _, Heading]),
    !,
    robot_parameter(entry_margin, Margin),
    Approach = [AX, AY, AZ],
    UX is cos(Heading), UY is sin(Heading),
    Inside is (AX - FX)*UX + (AY - FY)*UY + Depth/2,
    (   Inside > -Margin
    ->  Back is Inside + Margin,
        EX is AX - UX*Back, EY is AY - UY*Back,
        Entry = [EX, EY, AZ]
    ;   Entry = Approach
    ).
entry_point(_, _, Approach, Approach).

%!  two_hand_grip(+Entity, -LeftApproach, -RightApproach, -LeftGrip, -RightGrip,
%!                -Grasps) is det.
%
%   The pre-grasp and grip points of both hands for an entity that needs two, and their
%   grasps as Left-Right: top grasps of its handles when its class has handles, else
%   side grasps from the trajectory designator.
%
%   @throws plan_failure(location_unreachable, Context) if no trajectory reaches it.

two_hand_grip(Entity, LeftApproach, RightApproach, LeftGrip, RightGrip, Grasps) :-
    entity_object(Entity, Object),
    object_property(Object, handles, Handles), !,
    handle_grips(Object, Handles, LeftGrip, RightGrip, Grasps),
    robot_parameter(approach_height, A),
    above(LeftGrip, A, LeftApproach),
    above(RightGrip, A, RightApproach),
    record_grip(Object, both, Grasps, LeftGrip).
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

%   handle_grips(+Object, +Handles, -Left, -Right, -Grasps): top grasps of the two
%   handles (points relative to the object's centre, in its frame), the fingers closing
%   across each handle's bar; the left hand takes the handle on the robot's left.
handle_grips(Object, [H1, H2], Left, Right, grasp(top, Yaw)-grasp(top, Yaw)) :-
    object_pose(Object, [X, Y, Z, OYaw]),
    maplist(handle_point([X, Y, Z, OYaw]), [H1, H2], [P1, P2]),
    robot_base_pose([_, _, Heading]),
    LX is -sin(Heading), LY is cos(Heading),
    P1 = [X1, Y1|_], P2 = [X2, Y2|_],
    (   (X1 - X2)*LX + (Y1 - Y2)*LY > 0 -> Left = P1, Right = P2 ; Left = P2, Right = P1 ),
    Yaw0 is OYaw + pi/2,
    Yaw is atan2(sin(Yaw0 - Heading), cos(Yaw0 - Heading)) + Heading.

handle_point([X, Y, Z, Yaw], [U, V, W], [PX, PY, PZ]) :-
    PX is X + cos(Yaw)*U - sin(Yaw)*V,
    PY is Y + sin(Yaw)*U + cos(Yaw)*V,
    PZ is Z + W.

above([X, Y, Z], D, [X, Y, ZA]) :-
    ZA is Z + D.

%   The grasp is kept relative to the robot's heading, as the hand holds the entity
%   in the robot's own frame while the base turns; so is the offset of the object's
%   centre from the grip point (ahead of it for a wide thing pinched at its near rim).
record_grip(Object, Hand, Grasp, [GX, GY, GZ]) :-
    object_pose(Object, [OX, OY, OZ|_]),
    (   robot_base_pose([_, _, Heading]) -> true ; Heading = 0.0 ),
    DX is OX - GX, DY is OY - GY,
    Ahead is cos(Heading)*DX + sin(Heading)*DY,
    Left is -sin(Heading)*DX + cos(Heading)*DY,
    Above is GZ - OZ,
    relative_grasp(Grasp, Relative),
    grip_record_put(Object, Hand, Relative, offset(Ahead, Left, Above)).

%   grip_offset(+Object, -Ahead, -Left, -Above): where the held object's centre is from
%   the grip point, in the robot's frame (zero when the grip was not recorded).
grip_offset(Object, Ahead, Left, Above) :-
    (   grip_record(Object, _, _, offset(Ahead, Left, Above))
    ->  true
    ;   Ahead = 0.0, Left = 0.0, Above = 0.0
    ).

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

%!  held_grasp(+Object, +Hand, -Grasp) is det.
%
%   The grasp the hand holds Object with, as a grasp term for the robot's heading now
%   (top where the grip was not recorded).

held_grasp(Object, _Hand, Grasp) :-
    (   grip_record(Object, _, Relative, _)
    ->  absolute_grasp(Relative, Grasp)
    ;   Grasp = top
    ).

%   grip_height(+Object, +Grasp, -Height): the grip above the object's bottom.
grip_height(Object, _Grasp, Height) :-
    object_height(Object, H),
    grip_offset(Object, _, _, DZ),
    Height is H/2 + DZ.

object_height(Object, H) :-
    (   object_property(Object, size, [_, _, H0]) -> H = H0 ; H = 0.1 ).

% ---------------------------------------------------------------------------------------
% Lifting and carrying

%!  lift_position(+Entity, +Hand, -Position, -Grasp) is det.
%
%   Straight up from where the hand holds the entity: a few centimetres inside a
%   cupboard, where a board may be close above, more in the open (on a worktop or a
%   table, in the sink), and out of a drawer so far that the entity's bottom clears
%   the drawer's rim by `drawer_rim_clearance` (its front panel stands above the rim).
%
%   @throws plan_failure(hand_unavailable, Context) if the hand's position is unknown.

lift_position(Entity, Hand, [X, Y, Z], Grasp) :-
    entity_object(Entity, Object),
    hand_position(Hand, [X, Y, Z0]),
    (   furniture_at_point([X, Y], Furniture),
        furniture(Furniture, drawer)
    ->  robot_parameter(lift_height_drawer, H0),
        robot_parameter(drawer_rim_clearance, Clearance),
        once(container_region(Furniture, _, _, Rim)),
        grip_height(Object, top, Grip),
        H is max(H0, Rim + Clearance + Grip - Z0)
    ;   object_location(Object, in(Container)),
        \+ furniture(Container, sink),     % open above
        depth_inside_furniture([X, Y], Depth), Depth > 0.0
    ->  robot_parameter(lift_height_inside, H)
    ;   robot_parameter(lift_height, H)
    ),
    Z is Z0 + H,
    held_grasp(Object, Hand, Grasp).

%!  two_hand_lift(+Entity, -Path, -Grasps) is det.
%
%   Lifting the entity with both hands, in straight moves through Path, a list of
%   `Left-Right` hand positions: straight up until the entity's bottom clears the rim of
%   the container it stood in (or by 5 cm in the open); then level, drawn towards the
%   robot by `two_hand_lift_pull`, out from under what may overhang the place it stood
%   (the tap's spout over the back of the sink) and nearer the robot, where the arms
%   hold a full pot high; then up by the lift height and at least so far that the bottom
%   clears what stands on a worktop (a pot lifted out of the sink). Where the geometry
%   oracle says an arm reaches no such point: up to 10 cm lower (never under that
%   clearance), or straight up without the pull. Grasps are those the hands hold the
%   entity with.
%
%   @throws plan_failure(hand_unavailable, Context) if a hand's position is unknown.

two_hand_lift(Entity, Path, Grasps) :-
    entity_object(Entity, Object),
    held_grasp(Object, both, Grasps),
    hand_position(left, [LX, LY, LZ0]),
    hand_position(right, [RX, RY, RZ0]),
    robot_parameter(two_hand_lift_height, H0),
    robot_parameter(two_hand_carry_bottom, Bottom),
    robot_parameter(two_hand_lift_pull, MaxPull),
    object_pose(Object, [_, _, OZ|_]),
    object_height(Object, OH),
    Base is OZ - OH/2,
    Needed is Bottom - Base,
    H1 is max(H0, Needed),
    rim_rise(Object, Base, Rise0),
    Rise is min(Rise0, H1),
    Start = [LX, LY, LZ0]-[RX, RY, RZ0],
    robot_base_pose([_, _, Yaw]),
    lifted_pair(Start, Rise, 0.0, Yaw, Up),
    (   member(H, [H1, H1 - 0.05, H1 - 0.1]),
        H >= max(Rise, Needed),
        member(Pull, [MaxPull, 0.0]),
        lifted_pair(Start, H, Pull, Yaw, Lift0),
        both_within_reach(Lift0)
    ->  Lift = Lift0
    ;   Pull = MaxPull,
        lifted_pair(Start, H1, MaxPull, Yaw, Lift)
    ),
    (   Pull > 0.0
    ->  lifted_pair(Start, Rise, Pull, Yaw, Drawn),
        Path = [Up, Drawn, Lift]
    ;   Path = [Up, Lift]
    ).

lifted_pair([LX, LY, LZ0]-[RX, RY, RZ0], H, Pull, Yaw, [LX1, LY1, LZ]-[RX1, RY1, RZ]) :-
    DX is -cos(Yaw)*Pull, DY is -sin(Yaw)*Pull,
    LX1 is LX + DX, LY1 is LY + DY, LZ is LZ0 + H,
    RX1 is RX + DX, RY1 is RY + DY, RZ is RZ0 + H.

both_within_reach(L-R) :-
    \+ ( member(Arm-P, [left-L, right-R]),
         geometric_property(within_reach(Arm, P, top), Answer),
         Answer == false ).

%   rim_rise(+Object, +Bottom, -Rise): how far the object must rise straight up before it
%   may move sideways: its bottom 3 cm over the top of the container it stood in when
%   the hands took it, 5 cm at least.
rim_rise(Object, Bottom, Rise) :-
    (   object_place(Object, in(Container)),
        once(container_region(Container, _, _, Top))
    ->  Rise is max(0.05, Top + 0.03 - Bottom)
    ;   Rise = 0.05
    ).

%!  retract_points(+Entity, +Hand, -Out, -Carry, -Grasp) is det.
%
%   Withdrawing a lifted entity: straight back along the approach until the entity is
%   out of the furniture it was taken from, then to the carry pose beside the robot,
%   which keeps it upright while the base drives: the entity's centre 0.25 m to the
%   arm's side and 0.3 m in front of the base, or nearer for a wide thing, so that it
%   ends 0.34 m in front and clears what the robot stands at; the hand at 0.95 m.
%
%   @throws plan_failure(hand_unavailable, Context) if the hand's position is unknown.

retract_points(Entity, Hand, Out, Carry, Grasp) :-
    carry_point(Entity, Hand, Carry, Grasp),
    entity_object(Entity, Object),
    hand_position(Hand, [X, Y, Z]),
    (   grasp_parts(Grasp, _, Yaw), number(Yaw) -> true ; robot_base_pose([_, _, Yaw]) ),
    depth_inside_furniture([X, Y], Depth),
    grip_offset(Object, Ahead0, _, _),
    Ahead is max(0.0, Ahead0),
    Back is Depth + Ahead + 0.13,
    OX is X - Back*cos(Yaw),
    OY is Y - Back*sin(Yaw),
    Out = [OX, OY, Z].

%!  carry_point(+Entity, +Hand, -Carry, -Grasp) is det.
%
%   The carry pose of retract_points/5 for the base where it stands now: taken again
%   after the base has moved (backed off with the entity), since the one of the pose
%   before lies as far ahead of the robot as the base went back.  Where the robot stands
%   nearer the furniture than the carry pose reaches (a step nearer, for a thing at
%   the back), the entity is held as far nearer the body as its front would be inside.
%
%   @throws plan_failure(hand_unavailable, Context) if the hand's position is unknown.

carry_point(Entity, Hand, [CX, CY, CZ], Grasp) :-
    entity_object(Entity, Object),
    held_grasp(Object, Hand, Grasp),
    grip_offset(Object, Ahead0, Left, _),
    Ahead is max(0.0, Ahead0),
    robot_base_pose([BX, BY, BYaw]),
    (   Hand == left -> Side0 = 0.25 ; Side0 = -0.25 ),
    entity_radius(Object, Radius),
    Centre is min(0.3, 0.34 - Radius),
    Forward0 is max(0.1, Centre - Ahead),
    Side is Side0 - Left,
    Front is Forward0 + Ahead + Radius,
    FX is BX + Front*cos(BYaw) - Side*sin(BYaw),
    FY is BY + Front*sin(BYaw) + Side*cos(BYaw),
    depth_inside_furniture([FX, FY], Depth),
    (   Depth > 0.0
    ->  Forward is max(0.05, Forward0 - Depth - 0.03)
    ;   Forward = Forward0
    ),
    CX is BX + Forward*cos(BYaw) - Side*sin(BYaw),
    CY is BY + Forward*sin(BYaw) + Side*cos(BYaw),
    CZ = 0.95.

%!  carry_point_wide(+Hand, +Carry, -Wide) is det.
%
%   The carry pose Carry moved 0.1 m further out to the hand's side.  The carry pose
%   is worked out from where the beliefs have the held thing in the hand; a thing that
%   turned in the fingers as they closed (a plate gripped off its rim's middle) sits
%   nearer the body than that, and beside the robot its rim would reach into the
%   robot's own torso, so that the arm finds no pose there.  Held further out, it
%   clears the torso.

carry_point_wide(Hand, [X, Y, Z], [WX, WY, Z]) :-
    robot_base_pose([_, _, Yaw]),
    (   Hand == left -> Out = 0.1 ; Out = -0.1 ),
    WX is X - Out*sin(Yaw),
    WY is Y + Out*cos(Yaw).

%!  raised_point(+Hand, +Rise, -Point) is det.
%
%   The point Rise metres straight above where Hand is now: a hand stopped low over
%   the furniture is first drawn up from it.
%
%   @throws plan_failure(hand_unavailable, Context) if the hand's position is unknown.

raised_point(Hand, Rise, [X, Y, Z]) :-
    hand_position(Hand, [X, Y, Z0]),
    Z is Z0 + Rise.

%!  drop_site(+Hand, -Point) is det.
%
%   Where what Hand held has fallen, to look at: the floor straight below the hand
%   (`both`: below the middle of the two), or, where the hand is over furniture, a
%   little below the hand, on the surface the thing fell on.
%
%   @throws plan_failure(hand_unavailable, Context) if the hand's position is unknown.

drop_site(both, [X, Y, Z]) :- !,
    hand_position(left, [LX, LY, LZ]),
    hand_position(right, [RX, RY, RZ]),
    X is (LX + RX)/2, Y is (LY + RY)/2, Z0 is (LZ + RZ)/2,
    below_hand([X, Y, Z0], Z).
drop_site(Hand, [X, Y, Z]) :-
    hand_position(Hand, [X, Y, Z0]),
    below_hand([X, Y, Z0], Z).

%!  drop_site_view(+Hand, -Point, -Back) is det.
%
%   The drop site of Hand (drop_site/2) and how far the base backs off to see it: a
%   thing fallen right in front of the base is hidden by the base itself from the
%   camera on its mast, which sees the floor no steeper below it than
%   `camera_clear_view_tilt`. At most 0.6 m; 0 where the site is in view already.

drop_site_view(Hand, [X, Y, Z], Back) :-
    drop_site(Hand, [X, Y, Z]),
    robot_base_pose([RX, RY, RYaw]),
    robot_parameter(camera_height, CH),
    robot_parameter(camera_behind_centre, CB),
    robot_parameter(camera_clear_view_tilt, Tilt),
    CX is RX - CB*cos(RYaw),
    CY is RY - CB*sin(RYaw),
    D is sqrt((X - CX)**2 + (Y - CY)**2),
    Needed is (CH - Z)/tan(Tilt),
    Back0 is min(0.6, Needed - D),
    (   Back0 > 0.02 -> Back = Back0 ; Back = 0.0 ).

below_hand([X, Y, Z0], Z) :-
    (   furniture_at_point([X, Y], _)
    ->  Z is max(0.0, Z0 - 0.15)
    ;   Z = 0.0
    ).

%!  two_hand_retreat(+Entity, -Left, -Right, -Grasps) is det.
%
%   Both hands drawn straight up from the entity they hold, by
%   `two_hand_retreat_height`, with the grasps they hold it with: once they have let go
%   of a pot's handles they rise clear of them before the arms fold back, which would
%   otherwise drag the handles round with the fingers.
%
%   @throws plan_failure(hand_unavailable, Context) if a hand's position is unknown.

two_hand_retreat(Entity, Left, Right, Grasps) :-
    entity_object(Entity, Object),
    held_grasp(Object, both, Grasps),
    robot_parameter(two_hand_retreat_height, Rise),
    raised_point(left, Rise, Left),
    raised_point(right, Rise, Right).

%!  withdraw_distance(+Hand, +Out, -Distance) is det.
%
%   How far the base backs off, the arm held still, so that the entity Hand holds comes
%   out of the furniture: as far as the hand is from the point Out it was to withdraw
%   to, at least 5 cm, at most 0.4 m.
%
%   @throws plan_failure(hand_unavailable, Context) if the hand's position is unknown.

withdraw_distance(Hand, [OX, OY|_], Distance) :-
    hand_position(Hand, [X, Y|_]),
    Distance is min(0.4, max(0.05, sqrt((X - OX)**2 + (Y - OY)**2))).

depth_inside_furniture(XY, Depth) :-
    (   furniture_at_point(XY, Furniture),
        \+ furniture(Furniture, table)
    ->  local_point(Furniture, XY, [U, _]),
        furniture_size(Furniture, [D|_]),
        Depth is max(0.0, D/2 - U)
    ;   Depth = 0.0
    ).

% ---------------------------------------------------------------------------------------
% Putting down and letting go

%!  drop_trajectory(+Entity, +Hand, +Point, -Approach, -Put, -Grasp) is det.
%
%   Putting the entity down at Point (its bottom centre): the hand where the entity's
%   centre comes over Point (offset as it holds the entity), at the grip height and the
%   drop clearance above it, approached from the drop approach height above that, with
%   the held grasp.

drop_trajectory(Entity, Hand, Point, Approach, Put, Grasp) :-
    entity_object(Entity, Object),
    held_grasp(Object, Hand, Grasp),
    (   robot_base_pose([_, _, Heading]) -> true ; Heading = 0.0 ),
    drop_points(Object, Point, Heading, Approach, Put).

%   drop_points(+Object, +Point, +Heading, -Approach, -Put): the hand's points for
%   putting Object down at Point, for a robot facing along Heading.
drop_points(Object, [X, Y, Z], Heading, [HX, HY, ZA], [HX, HY, ZP]) :-
    grip_height(Object, _, GH),
    grip_offset(Object, Ahead, Left, _),
    HX is X - Ahead*cos(Heading) + Left*sin(Heading),
    HY is Y - Ahead*sin(Heading) - Left*cos(Heading),
    robot_parameter(drop_approach, AH),
    robot_parameter(drop_clearance, C),
    ZP is Z + GH + C,
    ZA is ZP + AH.

%!  drop_reachable_from(+Object, +Hand, +Point, +Pose) is semidet.
%
%   The geometry oracle does not say that Hand, holding Object, cannot reach the points
%   of putting it down at Point with the base at Pose (facing along its heading), with
%   the grasp it holds Object with. True without an oracle.

drop_reachable_from(Object, Hand, Point, [BX, BY, Heading]) :-
    held_grasp(Object, Hand, Grasp),
    grasp_parts(Grasp, Type, _),
    atom(Type),
    drop_points(Object, Point, Heading, Approach, Put),
    forall(member(P, [Approach, Put]),
           (   geometric_property(within_reach_from(Hand, [BX, BY, Heading], P, Type), Answer),
               Answer \== false
           )).

%!  two_hand_drop(+Entity, +Point, -LeftApproach, -RightApproach, -Left, -Right,
%!                -Grasps) is det.
%
%   Putting a two-handed entity down at Point (on a surface): both hands moved by the
%   offset that brings the entity's centre, which follows the hands, to half its height
%   above Point; approached from above.
%
%   @throws plan_failure(hand_unavailable, Context) if a hand's position is unknown.

two_hand_drop(Entity, [X, Y, Z], [LX, LY, LZA], [RX, RY, RZA], L, R, Grasps) :-
    entity_object(Entity, Object),
    held_grasp(Object, both, Grasps),
    object_pose(Object, [_, _, OZ|_]),
    object_height(Object, H),
    robot_parameter(approach_height, AH),
    DZ is Z + H/2 - OZ,
    hands_shifted(Object, [X, Y], DZ, L, R),
    L = [LX, LY, LZ], R = [RX, RY, RZ],
    LZA is LZ + AH, RZA is RZ + AH.

%!  hands_shifted(+Object, +[X, Y], +DZ, -Left, -Right) is det.
%
%   Both hands, holding Object between them, moved by the offset that brings its centre
%   (which follows the hands) over (X, Y), and DZ up.
%
%   @throws plan_failure(hand_unavailable, Context) if a hand's position is unknown.

hands_shifted(Object, [X, Y], DZ, [LX, LY, LZ], [RX, RY, RZ]) :-
    hand_position(left, [LX0, LY0, LZ0]),
    hand_position(right, [RX0, RY0, RZ0]),
    object_pose(Object, [OX, OY|_]),
    LX is LX0 - OX + X, LY is LY0 - OY + Y, LZ is LZ0 + DZ,
    RX is RX0 - OX + X, RY is RY0 - OY + Y, RZ is RZ0 + DZ.

%!  retreat_positions(+Hand, +Entity, -Positions, -Grasp) is det.
%
%   Where the open hand may withdraw to after letting go, the first it reaches: back
%   along the approach for a side grasp; for a top grasp up, or, where straight up
%   leaves the arm's reach (a thing let go of at the back of a worktop), up by half as
%   much and back towards the robot.
%
%   @throws plan_failure(hand_unavailable, Context) if the hand's position is unknown.

retreat_positions(Hand, Entity, Positions, Grasp) :-
    entity_object(Entity, Object),
    hand_position(Hand, [X, Y, Z]),
    held_grasp(Object, Hand, Grasp),
    robot_parameter(handle_approach, A),
    (   grasp_parts(Grasp, side, Yaw), number(Yaw)
    ->  RX is X - A*cos(Yaw), RY is Y - A*sin(Yaw),
        Positions = [[RX, RY, Z]]
    ;   robot_base_pose([_, _, Heading]),
        RZ is Z + A,
        BX is X - A*cos(Heading), BY is Y - A*sin(Heading), BZ is Z + A/2,
        Positions = [[X, Y, RZ], [BX, BY, BZ]]
    ).

%!  release_opening(+Entity, -Opening) is det.
%
%   How wide to open the fingers to let go: 2 cm wider than the entity, at most 12 cm.

release_opening(Entity, Opening) :-
    entity_object(Entity, Object),
    (   object_property(Object, size, [SX, SY|_]) -> W is min(SX, SY) ; W = 0.07 ),
    Opening is min(0.12, W + 0.02).

%!  grip_opening(+Entity, -Opening) is det.
%
%   How wide to open the fingers before they go down or in to the entity: 4 cm wider
%   than it, between 6 and 9 cm, so that the fingers of a hand gripping a fork or a knife
%   keep clear of the next one in the drawer (9 cm apart).

grip_opening(Entity, Opening) :-
    entity_object(Entity, Object),
    (   object_property(Object, size, [SX, SY|_]) -> W is min(SX, SY) ; W = 0.07 ),
    Opening is max(0.06, min(0.09, W + 0.04)).
