:- module(trajectories,
          [ trajectory_solution/2,      % +Properties, -Trajectory
            approach_direction/2,       % +Object, -[DX, DY]
            pre_grasp_point/5           % +Object, +Grasp, +[DX, DY], -Approach, -Grip
          ]).
:- use_module(library(error), [domain_error/2]).
:- use_module(library(lists), [member/2, append/3]).
:- use_module(library(apply), [maplist/3]).
:- use_module('../ontology', [object_property/3]).
:- use_module('../semantic_map', [furniture_pose/2, container_region/4]).
:- use_module('../beliefs', [object_pose/2, object_location/2, robot_base_pose/1,
                             must_be_object/1]).
:- use_module('../designators', [designator_solution/2]).
:- use_module('../geometry', [geometric_property/2]).
:- use_module(entities, [entity_argument/2]).
:- use_module(hands, [hand_solution/2, hands_needed/2]).

/** <module> Trajectory designators: how to move a hand to grip an object

Properties: `gripable_at(E)` (required: the object to grip), `reachable_with(H)` (a hand
name, or a hand designator; by default the free hands that can grip E), `grasp(G)` (top
or side; by default the class's grasp_approaches, preferred first), `collision_free`
(ask the geometry oracle about the hand's path).

A solution is a dict computed from the object's believed pose and its class size:

    _{object: cup_1, hand: right, grasp: side,
      via: [[X,Y,Z]], approach: [X,Y,Z], grip: [X,Y,Z], lift: [X,Y,Z],
      checked: true}

`via` are the points before the pre-grasp point `approach` (10 cm from the grip point,
along the approach), `grip` where the hand closes, `lift` 10 cm above it.  For a
two-handed object `hand` is `both`, the same keys prefixed `left_` and `right_` give
each arm's points (gripping opposite sides), and the unprefixed ones the object's
centre.  Every point of every arm is checked for reachability (and each arm's path for
collisions when asked) through the geometry oracle: a `false` rejects the solution, an
`unknown` keeps it with `checked: false`.  Side grasps approach along the line from the
robot's base to the object (or, with no base pose, into the front of the furniture the
object is in or on).

    ?- trajectory_solution([gripable_at(cup_1)], T), T.grasp == side.
*/

approach_far(0.20).
approach_near(0.12).
lift_height(0.10).
top_grip_clearance(0.015).      % the grasp frame above the top of a thing gripped from above
top_grip_reach(0.035).          % and above its bottom, so that the finger tips stop short
                                % of what it stands on
hand_above_grasp(0.18).         % the wrist and forearm above the grasp frame of a top grasp

%!  trajectory_solution(+Properties, -Trajectory) is nondet.
%
%   Trajectory (a dict, see the module comment) grips the object of `gripable_at/1`.
%
%   @error domain_error(trajectory_designator, Properties) without gripable_at/1.
%   @error as entity_argument/2 for the entities named.

trajectory_solution(Props, Trajectory) :-
    (   memberchk(gripable_at(E), Props)
    ->  entity_argument(E, Object),
        must_be_object(Object)
    ;   domain_error(trajectory_designator, Props)
    ),
    hands(Props, Object, Hands),
    grasps(Props, Object, Grasps),
    member(Hand, Hands),
    member(Grasp, Grasps),
    trajectory(Object, Hand, Grasp, Trajectory0, Arms),
    checked(Props, Grasp, Arms, Checked),
    put_dict(checked, Trajectory0, Checked, Trajectory).

hands(Props, Object, Hands) :-
    hands_needed(Object, Needed),
    (   memberchk(reachable_with(H), Props)
    ->  (   atom(H),
            memberchk(H, [left, right, both])
        ->  Hands0 = [H]
        ;   findall(S, designator_solution(H, S), Hands0)
        )
    ;   findall(S, hand_solution([hand_free, gripable_with(Object)], S), Hands0)
    ),
    (   Needed == both
    ->  include_eq(Hands0, both, Hands)
    ;   Needed == one
    ->  exclude_eq(Hands0, both, Hands)
    ;   Hands = []
    ).

include_eq(List, X, Result) :-
    (   memberchk(X, List) -> Result = [X] ; Result = [] ).
exclude_eq(List, X, Result) :-
    findall(Y, ( member(Y, List), Y \== X ), Result).

grasps(Props, Object, Grasps) :-
    (   memberchk(grasp(G), Props)
    ->  Grasps = [G]
    ;   object_property(Object, grasp_approaches, Grasps)
    ->  true
    ;   Grasps = [side, top]
    ).

trajectory(Object, Hand, Grasp, Trajectory, Arms) :-
    approach_direction(Object, [DX, DY]),
    trajectory_points(Object, Hand, Grasp, [DX, DY], Trajectory0, Arms),
    object_pose(Object, [_, _, _, ObjectYaw]),
    (   object_property(Object, size, [SX, SY, _]) -> true ; SX = 0.08, SY = 0.08 ),
    grasp_yaw(Grasp, ObjectYaw, [DX, DY], SX, SY, Yaw),
    (   Hand == both
    ->  LeftYaw is atan2(-DX, DY),           % each hand moves inwards from its side
        RightYaw is atan2(DX, -DY),
        Trajectory = Trajectory0.put(_{yaw: Yaw, left_yaw: LeftYaw, right_yaw: RightYaw})
    ;   Trajectory = Trajectory0.put(yaw, Yaw)
    ).

%   grasp_yaw(+Grasp, +ObjectYaw, +Approach, +SX, +SY, -Yaw): the `yaw` of the robot
%   interface's arm_pose, across which the fingers close. A side grasp faces along the
%   approach; a top grasp of a long thing closes across its long axis, turned the way
%   that is nearest the approach, so that the wrist does not twist further than needed.
grasp_yaw(side, _, [DX, DY], _, _, Yaw) :- !,
    Yaw is atan2(DY, DX).
grasp_yaw(top, ObjectYaw, [DX, DY], SX, SY, Yaw) :-
    Approach is atan2(DY, DX),
    (   abs(SX - SY) < 0.02
    ->  Yaw = Approach
    ;   SX > SY
    ->  nearest_half_turn(ObjectYaw, Approach, Yaw)
    ;   Long is ObjectYaw + pi/2,
        nearest_half_turn(Long, Approach, Yaw)
    ).

nearest_half_turn(Angle, Reference, Nearest) :-
    D is atan2(sin(Angle - Reference), cos(Angle - Reference)),
    (   abs(D) =< pi/2
    ->  Nearest is Reference + D
    ;   D > 0
    ->  Nearest is Reference + D - pi
    ;   Nearest is Reference + D + pi
    ).

%!  pre_grasp_point(+Object, +Grasp, +Direction, -Approach, -Grip) is det.
%
%   The pre-grasp and grip points of one hand gripping Object with Grasp (top or side)
%   when the hand moves in along Direction: the `approach` and `grip` of the trajectory
%   a robot facing along Direction would get (a wide thing pinched from above is
%   gripped at its near rim).

pre_grasp_point(Object, Grasp, Direction, Approach, Grip) :-
    trajectory_points(Object, one, Grasp, Direction, Points, _),
    get_dict(approach, Points, Approach),
    get_dict(grip, Points, Grip).

trajectory_points(Object, Hand, Grasp, [DX, DY], Trajectory, Arms) :-
    object_pose(Object, [X, Y, Z, _]),
    (   object_property(Object, size, [SX, SY, SZ])
    ->  true
    ;   SX = 0.08, SY = 0.08, SZ = 0.1
    ),
    Radius is max(SX, SY) / 2,
    ceiling(Object, Z, SZ, Ceiling),
    (   Hand == both
    ->  LX is -DY, LY is DX,                 % left of the approach direction
        arm_points(side_of([X, Y, Z], [LX, LY], Radius), Grasp, SZ-Ceiling, Left),
        NLX is -LX, NLY is -LY,
        arm_points(side_of([X, Y, Z], [NLX, NLY], Radius), Grasp, SZ-Ceiling, Right),
        Arms = [left-Left, right-Right],
        arm_points(centre([X, Y, Z], [DX, DY], Radius), Grasp, SZ-Ceiling, Top0),
        prefixed(left, Left, LeftKeys),
        prefixed(right, Right, RightKeys),
        Top = Top0.put(LeftKeys).put(RightKeys)
    ;   object_property(Object, grasp, GraspType),
        (   abs(SX - SY) < 0.02 -> Round = true ; Round = false ),
        arm_points(one([X, Y, Z], [DX, DY], Radius, GraspType, Round), Grasp, SZ-Ceiling, Top),
        Arms = [Hand-Top]
    ),
    Trajectory = Top.put(_{object: Object, hand: Hand, grasp: Grasp}).

prefixed(Prefix, Points, Dict) :-
    dict_pairs(Points, _, Pairs0),
    findall(K-V,
            ( member(K0-V, Pairs0),
              atomic_list_concat([Prefix, K0], '_', K)
            ),
            Pairs),
    dict_pairs(Dict, _, Pairs).

%   ceiling(+Object, +Z, +Height, -Ceiling): the height of the board above an object
%   believed inside a container's level (a shelf's next board), else none.
ceiling(Object, Z, Height, Ceiling) :-
    (   object_location(Object, in(Container)),
        Bottom is Z - Height/2,
        container_region(Container, _, B, T),
        Bottom >= B - 0.03, Bottom < T
    ->  Ceiling = T
    ;   Ceiling = none
    ).

% arm_points(+Where, +Grasp, +Height-Ceiling, -Points)
arm_points(one(C, D, Radius, GraspType, Round), top, Height, Points) :-
    (   GraspType == pinch,
        Radius > 0.05,
        Round == true
    ->  Rim is Radius - 0.02,                % pinch a wide round thing at its near rim
        along(C, D, -Rim, C1)
    ;   C1 = C
    ),
    top_points(C1, Height, Points).
arm_points(one(C, D, _, _, _), side, _, Points) :-
    side_points(C, D, Points).
arm_points(centre(C, _, _), top, Height, Points) :-
    top_points(C, Height, Points).
arm_points(centre(C, D, _), side, _, Points) :-
    side_points(C, D, Points).
arm_points(side_of(C, L, Radius), top, Height, Points) :-
    along(C, L, Radius, G),
    top_points(G, Height, Points).
arm_points(side_of(C, [LX, LY], Radius), side, _, Points) :-
    along(C, [LX, LY], Radius, G),
    NLX is -LX, NLY is -LY,                  % approach from outside, moving inwards
    side_points(G, [NLX, NLY], Points).

%   Under a board, the hand comes down from no higher than the board leaves room for.
top_points([X, Y, Z], Height-Ceiling, _{via: [Far], approach: Near, grip: Grip, lift: Lift}) :-
    approach_far(F),
    approach_near(N),
    lift_height(L),
    top_grip_clearance(Clearance),
    top_grip_reach(Reach),
    GZ is max(Z + Height/2 + Clearance, Z - Height/2 + Reach),
    point([X, Y, GZ], Grip),
    NZ is GZ + N, point([X, Y, NZ], Near),
    (   number(Ceiling)
    ->  hand_above_grasp(A),
        FZ is max(NZ, min(GZ + F, Ceiling - A))
    ;   FZ is GZ + F
    ),
    point([X, Y, FZ], Far),
    LZ is GZ + L, point([X, Y, LZ], Lift).

side_points(C, D, _{via: [Far], approach: Near, grip: Grip, lift: Lift}) :-
    approach_far(F),
    approach_near(N),
    lift_height(L),
    point(C, Grip),
    MF is -F, along(C, D, MF, Far0), point(Far0, Far),
    MN is -N, along(C, D, MN, Near0), point(Near0, Near),
    C = [X, Y, Z],
    LZ is Z + L,
    point([X, Y, LZ], Lift).

along([X, Y, Z], [DX, DY], Distance, [X1, Y1, Z]) :-
    X1 is X + DX*Distance,
    Y1 is Y + DY*Distance.

point(P0, P) :-
    maplist([V0, V]>>(V is round(V0*10000)/10000), P0, P).

%!  approach_direction(+Object, -Direction) is det.
%
%   Direction `[DX, DY]` (a unit vector) in which a hand moves towards Object: the
%   robot's heading (it stands facing the furniture that holds the object, so the hand
%   goes straight in past door frames and boards), else into the front of the furniture
%   the object is on or in, else +x.

approach_direction(Object, [DX, DY]) :-
    (   robot_base_pose([_, _, Heading])
    ->  DX is cos(Heading),
        DY is sin(Heading)
    ;   object_location(Object, Place),
        Place =.. [_, F],
        furniture_pose(F, [_, _, Yaw])
    ->  DX is -cos(Yaw),
        DY is -sin(Yaw)
    ;   DX = 1.0,
        DY = 0.0
    ).
:- det(approach_direction/2).

% Ask the oracle about every arm's points (and path, with collision_free): a false
% rejects the trajectory, an unknown leaves it unchecked.
checked(Props, Grasp, Arms, Checked) :-
    findall(Answer,
            ( member(Arm-Points, Arms),
              arm_answer(Props, Arm, Grasp, Points, Answer)
            ),
            Answers),
    \+ memberchk(false, Answers),
    (   memberchk(unknown, Answers)
    ->  Checked = false
    ;   Checked = true
    ).

% The hand must reach the via and approach points without touching anything; at the
% grip and lift points it touches what it grips.
arm_answer(Props, Arm, Grasp, Points, Answer) :-
    append(Points.via, [Points.approach, Points.grip, Points.lift], Path),
    (   member(P, [Points.approach|Points.via]),
        geometric_property(reachable(Arm, P, Grasp), Answer)
    ;   member(P, [Points.grip, Points.lift]),
        geometric_property(within_reach(Arm, P, Grasp), Answer)
    ;   memberchk(collision_free, Props),
        geometric_property(collision_free(Arm, Path), Answer)
    ).
