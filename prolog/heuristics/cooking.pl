:- module(cooking_heuristics,
          [ switch_hand/2,              % +Device, -Hand
            switch_press/5,             % +Device, +Hand, -Pose, -Above, -Pressed
            device_state/2,             % +Device, ?State
            under_tap_location/2,       % +Container, -Location
            fill_timeout/2,             % +Container, -Seconds
            container_full/1,           % +Container
            container_empty/1,          % +Container
            content_boiling/1,          % +Container
            content_cooked/1,           % +Container
            stirring_tool/1,            % -Designator
            stirring_circle/7,          % +Container, +Hand, -Pose, -Look, -Above, -Circle, -Asides
            holding_hand/2,             % +Entity, -Hand
            pouring_pose/6,             % +From, +To, +Hand, -Pose, -Above, -Turn
            pouring_approach/3,         % +Pose, +Above, -Near
            two_hand_pouring_pose/3,    % +From, +To, -Pose
            two_hand_pouring_hands/7    % +From, +To, -Left, -Right, -Grasps, -Look, -Tilt
          ]).
:- use_module(library(lists), [member/2, numlist/3]).
:- use_module(library(apply), [maplist/3]).
:- use_module('../devices').
:- use_module('../designators').
:- use_module('../beliefs').
:- use_module('../ontology', [object_property/3]).
:- use_module(grasping, [held_grasp/3, hands_shifted/5]).
:- use_module(core, [robot_parameter/2, throw_failure/2, designator_id/2, held_with/2]).
:- use_module(standing_poses, [standing_pose_for_point/3, standing_pose_for_point/5]).

/** <module> Heuristics of the cooking plans: switches, water, stirring, pouring

    ?- cooking_heuristics:switch_press(hot_plate, right, Pose, Above, Pressed).
*/

full_fraction(0.6).
press_depth(0.015).

%!  switch_hand(+Device, -Hand) is det.
%
%   The right hand, or the left when the right one holds something (the spoon, while
%   the pasta cooks).

switch_hand(_Device, Hand) :-
    (   member(Hand, [right, left]),
        hand_free(Hand)
    ->  true
    ;   Hand = right
    ).

%!  switch_press(+Device, +Hand, -Pose, -Above, -Pressed) is det.
%
%   Where to stand to press the device's switch with Hand, the hand's position above
%   the switch, and the position that presses it.

switch_press(Device, Hand, Pose, [X, Y, ZA], [X, Y, ZP]) :-
    device_switch_position(Device, [X, Y, Z]),
    standing_pose_for_point([X, Y], Hand, Pose),
    press_depth(D),
    ZP is Z + 0.035 - D,
    ZA is Z + 0.12.

%!  device_state(+Device, ?State) is semidet.
%
%   The robot believes Device is switched State (on or off).

device_state(Device, on) :-
    device_believed_on(Device), !.
device_state(Device, off) :-
    \+ device_believed_on(Device).

%!  under_tap_location(+Container, -Location) is det.
%
%   The location designator of a spot in the sink under the tap's spout.

under_tap_location(_Container, some(location, [in(sink), near(Spout)])) :-
    tap_spout_position(tap, Spout).

%!  fill_timeout(+Container, -Seconds) is det.
%
%   How long filling Container under the tap may take.

fill_timeout(_Container, 90.0).

%   entity_object_now(+Entity, -Object): the object the designator (an id or a
%   description) refers to, or, when its reference has lapsed (the entity was moved),
%   the best match among the beliefs.
entity_object_now(Entity, Object) :-
    (   atom(Entity), designator_reference(Entity, O) -> Object = O
    ;   designator_solution(Entity, O) -> Object = O
    ;   atom(Entity), Object = Entity
    ).

%!  container_full(+Container) is semidet.
%
%   The container (a designator or an object) is believed filled to the full fraction.

container_full(Container) :-
    entity_object_now(Container, Object),
    object_property(Object, fill_level, Level),
    number(Level),
    full_fraction(F),
    Level >= F.

%!  container_empty(+Container) is semidet.
%
%   The container is believed (nearly) empty.

container_empty(Container) :-
    entity_object_now(Container, Object),
    object_property(Object, fill_level, Level),
    number(Level),
    Level < 0.05.

%!  content_boiling(+Container) is semidet.
%
%   What the container holds is believed boiling.

content_boiling(Container) :-
    entity_object_now(Container, Object),
    object_property(Object, boiling, true).

%!  content_cooked(+Container) is semidet.
%
%   The container is believed to hold cooked pasta.

content_cooked(Container) :-
    entity_object_now(Container, Object),
    object_property(Object, content, Content),
    is_list(Content),
    memberchk(cooked_pasta, Content).

%!  stirring_tool(-Designator) is det.
%
%   The designator of a clean wooden spoon, the same one for the whole run.

stirring_tool(Tool) :-
    designator_id(some(entity, [type(wooden_spoon), status(clean)]), Tool).

%!  stirring_circle(+Container, +Hand, -Pose, -Look, -Above, -Circle, -Asides) is det.
%
%   Where to stand to stir the content of the container with Hand (a step nearer than
%   usual: the hand works high above the worktop), the point the camera watches (the
%   container's opening), a circle of points for the hand that holds the wooden spoon,
%   the point above the container to start from, and points beside it (to the hand's
%   side and drawn back towards the robot, where the arm reaches them, the farthest
%   first) where the arm is out of the camera's view of the container: the arm goes to
%   the first it reaches. The spoon is held flat from above,
%   so the circle is as low as keeps it clear of the container's rim.

stirring_circle(Container, Hand, Pose, [X, Y, ZT], [X, Y, ZA], Circle, Asides) :-
    entity_object_now(Container, Object),
    object_pose(Object, [X, Y, Z|_]),
    (   object_property(Object, size, [_, _, H]) -> true ; H = 0.14 ),
    robot_parameter(nearer_step, Nearer),
    standing_pose_for_point([X, Y], Hand, Nearer, Pose, _),
    ZT is Z + H/2,
    ZA is ZT + 0.14,
    ZS is ZT + 0.08,
    numlist(0, 7, Is),
    maplist(circle_point(X, Y, ZS, 0.04), Is, Circle),
    Pose = [_, _, Yaw],
    robot_parameter(stir_aside, D),
    robot_parameter(stir_aside_back, B),
    (   Hand == left -> Sign = 1 ; Sign = -1 ),
    findall([AX, AY, AZ],
            ( member(F-DZ-FB, [1.0-0.0-1.0, 0.75-0.0-1.0, 1.0-0.1-1.25, 0.5-0.0-0.75]),
              Side is Sign*D*F,
              Back is B*FB,
              AX is X - sin(Yaw)*Side - cos(Yaw)*Back,
              AY is Y + cos(Yaw)*Side - sin(Yaw)*Back,
              AZ is ZA + DZ ),
            Asides).

circle_point(X, Y, Z, R, I, [PX, PY, Z]) :-
    A is I*pi/4,
    PX is X + R*cos(A),
    PY is Y + R*sin(A).

%!  holding_hand(+Entity, -Hand) is det.
%
%   The hand that holds the entity (`both` when both hands do).
%
%   @throws plan_failure(entity_lost, _) if no hand holds it.

holding_hand(Entity, Hand) :-
    (   entity_object_now(Entity, Object),
        held_with(Object, H)
    ->  Hand = H
    ;   throw_failure(entity_lost, _{entity: Entity})
    ).

%!  pouring_pose(+From, +To, +Hand, -Pose, -Above, -Turn) is det.
%
%   Where to stand and where to hold From, and how far to turn the wrist, so that From
%   empties into To; From must be held in one hand.  The wrist turns towards the middle
%   of its range (from the wrist angle the robot last reported); a turn to the right
%   (negative) tips the opening of From, held from the side, down to the robot's left
%   of the hand, about pour_opening_offset times its height, so the hand is held that
%   far to the other side of To's middle.

pouring_pose(From, To, Hand, [SX, SY, SYaw], [X, Y, Z], Turn) :-
    entity_object_now(To, Target),
    object_pose(Target, [X0, Y0, Z0|_]),
    standing_pose_for_point([X0, Y0], Hand, [SX, SY, SYaw]),
    pour_turn(Hand, Turn),
    entity_object_now(From, Held),
    (   object_property(Held, size, [_, _, H]) -> true ; H = 0.2 ),
    robot_parameter(pour_opening_offset, K),
    robot_parameter(pour_above, Above),
    Side is sign(Turn)*K*H,
    X is X0 - sin(SYaw)*Side,
    Y is Y0 + cos(SYaw)*Side,
    Z is Z0 + Above.

%!  pouring_approach(+Pose, +Above, -Near) is det.
%
%   The point the hand rises to, in a straight line from where it carries a container,
%   before it goes straight out over the other one: at the height of Above, nearer the
%   base by pour_approach_back.

pouring_approach([_, _, Yaw], [X, Y, Z], [NX, NY, Z]) :-
    robot_parameter(pour_approach_back, Back),
    NX is X - cos(Yaw)*Back,
    NY is Y - sin(Yaw)*Back.

pour_turn(Hand, Turn) :-
    robot_parameter(pour_turn, T),
    (   robot_state(wrist, Wrists),
        is_dict(Wrists),
        get_dict(Hand, Wrists, Angle),
        Angle < 0
    ->  Turn = T
    ;   Turn is -T
    ).

%!  two_hand_pouring_pose(+From, +To, -Pose) is det.
%
%   Where to stand to pour into To from From, held in both hands: facing To as for a
%   two-hand put-down, placed so that From, where the hands hold it now relative to
%   the base, comes to pour_two_hand_short short of To's middle (the arms then hardly
%   move before they tip it); never nearer To than the standing pose for its middle
%   (the base would touch the furniture): from there the arms reach forward.

two_hand_pouring_pose(From, To, [FX, FY, Yaw]) :-
    entity_object_now(To, Target),
    object_pose(Target, [X0, Y0|_]),
    standing_pose_for_point([X0, Y0], both, [PX, PY, Yaw]),
    entity_object_now(From, Held),
    object_pose(Held, [OX, OY|_]),
    robot_base_pose([BX, BY, BYaw]),
    DX is cos(BYaw)*(OX - BX) + sin(BYaw)*(OY - BY),     % From in the base's frame
    DY is -sin(BYaw)*(OX - BX) + cos(BYaw)*(OY - BY),
    robot_parameter(pour_two_hand_short, Short),
    CX is X0 - cos(Yaw)*Short,
    CY is Y0 - sin(Yaw)*Short,
    SX is CX - (cos(Yaw)*DX - sin(Yaw)*DY),
    SY is CY - (sin(Yaw)*DX + cos(Yaw)*DY),
    Nearer is max(0.0, (SX - PX)*cos(Yaw) + (SY - PY)*sin(Yaw)),
    FX is SX - Nearer*cos(Yaw),
    FY is SY - Nearer*sin(Yaw).

%!  two_hand_pouring_hands(+From, +To, -Left, -Right, -Grasps, -Look, -Tilt) is det.
%
%   Pouring from a container held in both hands, from where the robot stands: where
%   the hands hold From (at their height, with its middle pour_two_hand_short short of
%   To's middle: pitching both wrists forward by Tilt swings it forward and tips its
%   far rim down over To's middle), the grasps they hold it with, the point the camera
%   watches (From's middle) and the pitch.
%
%   @throws plan_failure(hand_unavailable, Context) if a hand's position is unknown.

two_hand_pouring_hands(From, To, Left, Right, Grasps, [CX, CY, LZ], Tilt) :-
    entity_object_now(To, Target),
    object_pose(Target, [X0, Y0, _|_]),
    robot_base_pose([_, _, Yaw]),
    entity_object_now(From, Held),
    held_grasp(Held, both, Grasps),
    robot_parameter(pour_two_hand_short, Short),
    robot_parameter(pour_two_hand_tilt, Tilt),
    CX is X0 - cos(Yaw)*Short,
    CY is Y0 - sin(Yaw)*Short,
    hands_shifted(Held, [CX, CY], 0.0, Left, Right),
    Left = [_, _, LZ].
