:- module(articulated_heuristics,
          [ door/1,                     % ?Part
            drawer/1,                   % ?Part
            articulation_hand/2,        % +Part, -Hand
            closing_hand_free/1,        % +Part
            expected_opening/3,         % +Part, +Expected, -Opening
            perception_deadline/1,      % -Time
            handle_grip/5,              % +Part, +Hand, -Approach, -Handle, -Grasp
            handle_pregrasp_opening/2,  % +Part, -Opening
            handle_retreat/3,           % +Part, +Point, -Retreat
            articulation_path/4,        % +Part, +Target, -Via, -End
            drawer_pull_pose/3,         % +Drawer, +Hand, -Pose
            free_working_pose/3,        % +Part, +Target, -Pose
            pulled/3,                   % +Drawer, +Point, -Pulled
            drawer_push/6               % +Drawer, -Hand, -Pose, -Start, -End, -Grasp
          ]).
:- use_module(library(lists), [append/3, member/2]).
:- use_module('../articulations', [handle_position/3, handle_normal/3,
                                   articulation_waypoints/3, articulation_working_pose/3,
                                   articulation_target/3, articulation_opening/2,
                                   clear_of_open_doors/1, clear_of_door_opened/2]).
:- use_module('../geometry', [geometric_property/2]).
:- use_module('../semantic_map', [furniture/2, furniture_pose/2, furniture_size/2,
                                  hinge/2, articulation/3, furniture_world/5,
                                  furniture_local/5]).
:- use_module('../beliefs', [belief_now/1, robot_base_pose/1]).
:- use_module(navigation, [floor_free/2]).
:- use_module(core, [robot_parameter/2, throw_failure/2, empty_hand/1, base_free/2]).

/** <module> Heuristics of opening and closing doors and drawers

Which hand opens or closes a part, where its handle is taken and let go, the path the
hand follows and, for drawers, where the base steps back to while pulling and how the
front is pushed shut. The geometry is in articulations.pl. Containers left open for a
plan above to close are in heuristics_memory:closing_deferred/1.

    ?- articulated_heuristics:handle_grip(cupboard_door, right, Approach, Handle, Grasp).
*/

%!  door(?Part) is nondet.
%
%   Part is a door: it turns about a hinge.

door(Part) :-
    articulation(Part, revolute, _).

%!  drawer(?Part) is nondet.
%
%   Part is a drawer.

drawer(Part) :-
    furniture(Part, drawer).

%!  articulation_hand(+Part, -Hand) is det.
%
%   The hand that opens or closes Part. The robot stands beyond the free edge of a
%   door, so the handle lies towards the arm on the hinge's side; drawers are pulled
%   with the right hand, or with the left while the right holds something.
%
%   @throws plan_failure(hand_unavailable, Context) if that hand (for a drawer:
%   either hand) is not empty.

articulation_hand(Part, Hand) :-
    drawer(Part),
    !,
    (   empty_hand(right) -> Hand = right
    ;   empty_hand(left) -> Hand = left
    ;   throw_failure(hand_unavailable, _{part: Part})
    ).
articulation_hand(Part, Hand) :-
    (   hinge(Part, left) -> Hand = left ; Hand = right ),
    (   empty_hand(Hand)
    ->  true
    ;   throw_failure(hand_unavailable, _{part: Part, hand: Hand})
    ).

%!  closing_hand_free(+Part) is semidet.
%
%   A hand that can close Part is free: the door's hand, or either hand for pushing a
%   drawer shut.

closing_hand_free(Part) :-
    (   drawer(Part)
    ->  once(empty_hand(_))
    ;   catch(articulation_hand(Part, _), plan_failure(hand_unavailable, _), fail)
    ).

%!  expected_opening(+Part, +Expected, -Opening) is det.
%
%   The believed opening of Part when Expected is `believed`, else the opening of the
%   target Expected (open or closed).

expected_opening(Part, believed, Opening) :- !,
    articulation_opening(Part, Opening).
expected_opening(Part, Target, Opening) :-
    articulation_target(Part, Target, Opening).

%!  perception_deadline(-Time) is det.
%
%   A moment by which the camera has delivered fresh percepts.

perception_deadline(Time) :-
    belief_now(Now),
    robot_parameter(percept_period, P),
    Time is Now + 1.2*P.

%!  handle_grip(+Part, +Hand, -Approach, -Handle, -Grasp) is det.
%
%   The handle where the part is believed to be now, and a point 12 cm before it along
%   the hand's approach (handle_yaw/3).

handle_grip(Part, _Hand, [AX, AY, HZ], [HX, HY, HZ], grasp(side, Yaw)) :-
    articulation_opening(Part, Opening),
    handle_position(Part, Opening, [HX, HY, HZ]),
    handle_yaw(Part, Opening, Yaw),
    robot_parameter(handle_approach, A),
    AX is HX - cos(Yaw)*A,
    AY is HY - sin(Yaw)*A.

%!  handle_yaw(+Part, +Opening, -Yaw) is det.
%
%   The yaw of the hand that takes the handle: that of a grasp of the closed front, up
%   to a door opened as far as the plans open it (articulation_target/3), where the hand
%   comes nearly along the door's face and closes across it, one finger between the bar
%   and the door; for a door opened wider, turned on with the door by as much, so that
%   the hand meets the door as it does at the opening angle.  (Kept at the closed
%   front's yaw up to a right angle, a door 1 to 4 degrees past its opening angle
%   blocked the fingers in all 18 of 18 grips to close it, over 50 table settings.)

handle_yaw(Part, Opening, Yaw) :-
    handle_normal(Part, 0.0, [NX, NY]),
    Yaw0 is atan2(-NY, -NX),
    (   door(Part),
        articulation_target(Part, open, Usual),
        Opening > Usual + 0.005
    ->  handle_normal(Part, Opening, [MX, MY]),
        Turn0 is atan2(-MY, -MX) - Yaw0,
        Turn is atan2(sin(Turn0), cos(Turn0)),
        Yaw is Yaw0 + sign(Turn)*(abs(Turn) - Usual)
    ;   Yaw = Yaw0
    ).

%!  handle_pregrasp_opening(+Part, -Opening) is det.
%
%   How wide the fingers open to take the handle: with a door open, the closing axis
%   is nearly the door's normal, and a finger opened wide would sit in the door.

handle_pregrasp_opening(Part, Opening) :-
    articulation_opening(Part, Now),
    (   door(Part), Now >= 0.3 -> Opening = 0.05 ; Opening = 0.1 ).

%!  handle_retreat(+Part, +Point, -Retreat) is det.
%
%   Back from Point along the closed front's normal, to let go of a handle.

handle_retreat(Part, [X, Y, Z|_], [RX, RY, Z]) :-
    handle_normal(Part, 0.0, [NX, NY]),
    robot_parameter(handle_approach, A),
    RX is X + NX*A,
    RY is Y + NY*A.

%!  articulation_path(+Part, +Target, -Via, -End) is semidet.
%
%   The handle's path to Target: End is the last waypoint's position; Via the
%   waypoints before it.

articulation_path(Part, Target, Via, [X, Y, Z]) :-
    articulation_waypoints(Part, Target, Points),
    append(Via, [[X, Y, Z, _]], Points), !.

%!  free_working_pose(+Part, +Target, -Pose) is det.
%
%   Where to stand to move Part to Target: its articulation_working_pose/3 where the
%   base's footprint there is free, both of furniture and obstacles (the geometry
%   oracle) and of things believed to lie on the floor (floor_free/2); else the nearest
%   of a few poses beside it along the front or a little further back that is free,
%   keeps clear of the doors, and from which the handle is within reach; for a drawer
%   to be pulled open, the pose the base steps back to must be free too. Poses clear of
%   the fallen things come first; where none is, one the oracle finds free (the base
%   pushes a fallen thing aside); the working pose itself when none is.
%
%       ?- articulated_heuristics:free_working_pose(drawer, open, Pose).

free_working_pose(Part, Target, Pose) :-
    articulation_working_pose(Part, Target, Pose0),
    (   member(Floor, [clear, any]),
        working_pose_candidate(Part, Target, Floor, Pose0, Pose1)
    ->  Pose = Pose1
    ;   Pose = Pose0
    ).

working_pose_candidate(Part, Target, Floor, Pose0, Pose0) :-
    floor_free_for(Part, Target, Floor, Pose0).
working_pose_candidate(Part, Target, Floor, [X0, Y0, Yaw], Pose1) :-
    working_pose_offset(Along, Back),
    X is X0 - sin(Yaw)*Along - cos(Yaw)*Back,
    Y is Y0 + cos(Yaw)*Along - sin(Yaw)*Back,
    Pose1 = [X, Y, Yaw],
    floor_free_for(Part, Target, Floor, Pose1),
    clear_of_open_doors(Pose1),
    (   door(Part), Target == open -> clear_of_door_opened(Pose1, Part) ; true ),
    handle_within_reach(Part, Pose1).

%   working_pose_offset(-Along, -Back): the offsets tried from a working pose, nearest
%   first: along the front up to 0.32 m either way (a thing fallen in front of a drawer
%   takes the base's footprint for a good way), and up to 0.16 m back.
working_pose_offset(Along, Back) :-
    findall(D-(A-B),
            ( member(A, [0.0, 0.08, -0.08, 0.16, -0.16, 0.24, -0.24, 0.32, -0.32]),
              member(B, [0.0, 0.08, 0.16]),
              A-B \== 0.0-0.0,
              D is A*A + B*B ),
            Offsets),
    keysort(Offsets, Sorted),
    member(_-(Along-Back), Sorted).

floor_free_for(Part, Target, Floor, [X, Y|_]) :-
    base_free(Floor, X, Y),
    (   drawer(Part), Target == open
    ->  pulled(Part, [X, Y, 0.0], [PX, PY, _]),
        base_free(Floor, PX, PY)
    ;   true
    ).

base_free(clear, X, Y) :-
    floor_free(X, Y),
    base_free(X, Y).
base_free(any, X, Y) :-
    base_free(X, Y).

handle_within_reach(Part, Pose) :-
    (   hinge(Part, left) -> Hand = left ; Hand = right ),
    articulation_opening(Part, Opening),
    handle_position(Part, Opening, Handle),
    geometric_property(within_reach_from(Hand, Pose, Handle, side), Answer),
    Answer \== false.

%!  drawer_pull_pose(+Drawer, +Hand, -Pose) is det.
%
%   The base stepped back by the rest of the drawer's travel, from where it stands.

drawer_pull_pose(Drawer, _Hand, [X, Y, Yaw]) :-
    robot_base_pose([BX, BY, Yaw]),
    pulled(Drawer, [BX, BY, 0.0], [X, Y, _]).

%!  pulled(+Drawer, +Point, -Pulled) is det.
%
%   Point moved out by the rest of the drawer's travel.

pulled(Drawer, [X, Y, Z], [PX, PY, Z]) :-
    articulation_opening(Drawer, Opening),
    articulation_target(Drawer, open, Open),
    handle_normal(Drawer, 0.0, [NX, NY]),
    D is Open - Opening,
    PX is X + NX*D,
    PY is Y + NY*D.

%!  drawer_push(+Drawer, -Hand, -Pose, -Start, -End, -Grasp) is det.
%
%   Push the drawer's front shut with the closed fingers of an empty hand, beside its
%   handle on the hand's side, standing in front of the drawer where the floor is free
%   (free_working_pose/3), clear of the front as it stands. Where the base stands off
%   the drawer's middle (a thing fallen in front of it), the hand for which the push
%   lies outwards of its shoulder comes first: reaching across towards the body, an arm
%   folds too tight to find a pose. A drawer pulled out further than the hand reaches
%   from there is pushed as far as it reaches; it is seen not closed, and the next
%   stroke starts nearer (entity_closed retries).
%
%   @throws plan_failure(hand_unavailable, Context) if neither hand is empty.

drawer_push(Drawer, Hand, [BX, BY, Yaw], [SX, SY, Z], [EX, EY, Z], grasp(side, Yaw)) :-
    furniture_size(Drawer, [D|_]),
    furniture_pose(Drawer, [_, _, FYaw]),
    articulation_opening(Drawer, Opening),
    drawer_front_height(Drawer, Z),
    Face is D/2 + 0.023,
    free_working_pose(Drawer, closed, [BX, BY, _]),
    furniture_local(Drawer, BX, BY, BU, BV),
    (   BV < -0.01 -> Order = [right, left] ; Order = [left, right] ),
    (   member(Hand, Order),
        empty_hand(Hand)
    ->  true
    ;   throw_failure(hand_unavailable, _{part: Drawer})
    ),
    (   Hand == left -> Side = -0.22 ; Side = 0.22 ),
    robot_parameter(push_reach, Reach),
    SU is Face + Opening + 0.085,
    EU is max(Face + 0.02, BU - Reach),         % a drawer pulled far out: pushed part way
    furniture_world(Drawer, SU, Side, SX, SY),
    furniture_world(Drawer, EU, Side, EX, EY),
    Yaw is FYaw + pi.

drawer_front_height(Drawer, Z) :-
    handle_position(Drawer, 0.0, [_, _, Z]).
