:- module(searching_heuristics,
          [ search_place/2,             % +Entity, -Place
            view_pose/3,                % +Place, -Pose, -Tilt
            view_pans/2,                % +Place, -Pans
            view_pans/3,                % +Place, +Pose, -Pans
            camera_angles_towards/3     % +Point, -Pan, -Tilt
          ]).
:- use_module(library(lists), [member/2, append/2, append/3, sum_list/2, max_list/2,
                                list_to_set/2]).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module('../designators', [designator_description/2, entity_last_seen/2]).
:- use_module('../semantic_map', [furniture/2, furniture_pose/2, furniture_size/2, door_of/2,
                                  storage_place/2, container_region/4, supporting_surface/3]).
:- use_module('../articulations', [articulation_target/3, articulation_working_pose/3]).
:- use_module('../beliefs', [robot_base_pose/1, object_location/2, hand_holding/2]).
:- use_module('../ontology', [subclass_of/2]).
:- use_module(library(apply), [partition/4]).
:- use_module(core, [robot_parameter/2, hypot/3, working_side/4, world_point/3, base_free/2,
                      container_part/2, articulation_believed_at/2]).

/** <module> Heuristics of searching: where to look, from where, and how to aim the camera

    ?- searching_heuristics:view_pose(cupboard, Pose, Tilt).
*/

%!  search_place(+Entity, -Place) is nondet.
%
%   The perceive strategy of the paper, after looking from where the robot is: the
%   places where things that fit the designator were last seen before they were said
%   to have moved (entity_last_seen/2), the places where things of the designator's
%   type are usually kept, then the other places of the semantic map where things stand
%   (surfaces, containers, drawers), leaving out those behind a door the robot cannot
%   open.  While a hand holds something (a trip that carries two things, looking for
%   the second), of the places where such things are kept, and of the other places,
%   those believed open come before those believed closed: a look at an open shelf
%   costs a glance, a closed cupboard an opening of its door with one hand full.

search_place(Entity, Place) :-
    designator_description(Entity, some(entity, Props)),
    (   memberchk(type(Type), Props) -> true ; Type = thing ),
    findall(P, ( entity_last_seen(Props, O), object_location(O, L), place_furniture(L, P) ),
            Seen0),
    findall(P, storage_place(Type, P), Kept0),
    findall(P, ( furniture(P, FType),
                 \+ subclass_of(FType, device),
                 once(( supporting_surface(P, _, _) ; container_region(P, _, _, _) )),
                 \+ memberchk(P, Kept0) ), Others0),
    (   hand_holding(_, _)
    ->  open_first(Kept0, Kept),
        open_first(Others0, Others)
    ;   Kept = Kept0,
        Others = Others0
    ),
    append([Seen0, Kept, Others], Places0),
    list_to_set(Places0, Places),
    member(Place, Places),
    furniture(Place, _),
    openable(Place).

place_furniture(in(P), P).
place_furniture(on(P), P).

%   open_first(+Places, -Ordered): the places not believed closed, then those believed
%   closed, each in the order given.
open_first(Places, Ordered) :-
    partition(closed_place, Places, Closed, Open),
    append(Open, Closed, Ordered).

%   closed_place(+Place): Place is behind a door or is a drawer, believed closed.
closed_place(Place) :-
    container_part(Place, Part),
    articulation_believed_at(Part, closed).

% A place behind a door is searched only where the robot knows how to open the door
% (it has no way to pull a door down on a bottom hinge, the dishwasher's).
openable(Place) :-
    forall(door_of(Door, Place), articulation_working_pose(Door, open, _)).

%!  camera_angles_towards(+Point, -Pan, -Tilt) is det.
%
%   Pan and tilt (positive looks down) that point the camera at Point from the robot's
%   believed base pose, or as near it as the camera's limits allow (the floor right in
%   front of the base is steeper below the camera than it tilts: it looks as far down
%   as it can, and the point is still in its field of view).

camera_angles_towards([X, Y, Z], Pan, Tilt) :-
    robot_base_pose([RX, RY, RYaw]),
    robot_parameter(camera_height, CH),
    robot_parameter(camera_behind_centre, CB),
    robot_parameter(camera_pan_limit, PanLimit),
    robot_parameter(camera_tilt_range, [TiltLow, TiltHigh]),
    CX is RX - CB*cos(RYaw),
    CY is RY - CB*sin(RYaw),
    Bearing is atan2(Y - CY, X - CX),
    Pan0 is atan2(sin(Bearing - RYaw), cos(Bearing - RYaw)),
    Pan is max(-PanLimit, min(PanLimit, Pan0)),
    hypot(X - CX, Y - CY, D),
    Tilt0 is atan2(CH - Z, D),
    Tilt is max(TiltLow, min(TiltHigh, Tilt0)).

%!  view_pose(+Place, -Pose, -Tilt) is det.
%
%   Where to stand to look at a place, and the camera tilt (positive looks down):
%   in front of furniture, or at the side of the table nearest the robot.  Where the
%   geometry oracle finds the base does not fit there (an obstacle on the floor, a door
%   open in front of it), the first that fits of the poses beside it along the face and
%   a step further back; the usual one where none does.

view_pose(Place, Pose, Tilt) :-
    view_target(Place, [TX, TY, TZ]),
    view_direction(Place, [TX, TY], A),
    view_distance(Place, A, Dist),
    (   view_shift(Along, Back),
        view_pose_at([TX, TY], A, Dist, Along, Back, Pose0),
        Pose0 = [X0, Y0, _],
        base_free(X0, Y0)
    ->  Pose = Pose0
    ;   Along = 0.0, Back = 0.0,
        view_pose_at([TX, TY], A, Dist, Along, Back, Pose)
    ),
    robot_parameter(camera_height, CH),
    robot_parameter(camera_behind_centre, CB),
    hypot(Dist + Back, Along, D),
    Tilt is atan2(CH - TZ, D + CB).

% Sideways along the face (m, to the left of the view), and further back from it.
view_shift(Along, Back) :-
    member(Back, [0.0, 0.2]),
    member(Along, [0.0, 0.15, -0.15, 0.3, -0.3]).

view_pose_at([TX, TY], A, Dist, Along, Back, [X, Y, Yaw]) :-
    X is TX + cos(A)*(Dist + Back) + sin(A)*Along,
    Y is TY + sin(A)*(Dist + Back) - cos(A)*Along,
    Yaw is A + pi.

%!  view_pans(+Place, -Pans) is det.
%!  view_pans(+Place, +Pose, -Pans) is det.
%
%   The camera's pan angles (positive to the left of the base's heading) that together
%   see all of Place from its view pose (view_pose/3), or from Pose `[X, Y, Yaw]`:
%   straight ahead when the footprint fits in the camera's view, else evenly spread, so
%   that the outer views reach its ends.

view_pans(Place, Pans) :-
    view_pose(Place, Pose, _),
    view_pans(Place, Pose, Pans).

view_pans(Place, [X, Y, Yaw], Pans) :-
    furniture_size(Place, [D, W|_]),
    HD is D/2, HW is W/2, ND is -HD, NW is -HW,
    findall(B,
            ( member(U-V, [HD-HW, HD-NW, ND-HW, ND-NW]),
              world_point(Place, [U, V], [CX, CY]),
              B0 is atan2(CY - Y, CX - X) - Yaw,
              B is abs(atan2(sin(B0), cos(B0))) ),
            Bearings),
    max_list(Bearings, Half),
    robot_parameter(view_half_angle, View),
    (   Half =< View
    ->  Pans = [0.0]
    ;   N is max(2, ceiling(Half / View)),
        Outer is Half - View,
        Step is 2*Outer/(N - 1),
        Last is N - 1,
        findall(P, ( between(0, Last, I), P is Outer - I*Step ), Pans)
    ).

%   The base stands a view distance from the face it looks at, in direction A from the
%   middle of the place: a table's half length or half width, as A points.
view_distance(Place, A, Dist) :-
    robot_parameter(view_distance, D0),
    furniture_size(Place, [D, W|_]),
    (   furniture(Place, table)
    ->  robot_parameter(table_view_distance, DT),
        furniture_pose(Place, [_, _, Yaw]),
        (   abs(cos(A - Yaw)) > 0.5 -> Half is D/2 ; Half is W/2 ),
        Dist is DT + Half
    ;   Dist is D0 + D/2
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
