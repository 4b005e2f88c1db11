:- module(navigation_heuristics,
          [ floor_obstacles/1,          % -Rectangles
            floor_obstacles/2,          % +[X, Y], -Rectangles
            floor_free/2                % +X, +Y
          ]).
:- use_module(library(apply), [maplist/3, exclude/3]).
:- use_module(library(lists), [member/2]).
:- use_module('../beliefs', [object_location/2, object_pose/2, hand_holding/2]).
:- use_module('../designators/entities', [entity_radius/2]).
:- use_module(core, [robot_parameter/2]).

/** <module> Heuristics of driving: what the base's floor plan must show besides furniture

The base's planner (python/sim, base_navigate) knows the furniture and the doors as
they stand; loose things on the floor are known only to the robot's beliefs: a plate
seen where it fell is driven around, not into.

    ?- navigation_heuristics:floor_obstacles(Rectangles).
    ?- navigation_heuristics:floor_free(2.0, 2.4).
*/

%!  floor_obstacles(-Rectangles:list) is det.
%
%   The footprints of the things believed to lie on the floor and held by no hand,
%   each `[X, Y, HalfX, HalfY]` (m, axis-aligned, the circle the thing's class covers),
%   for the `avoid` parameter of base_navigate. Empty when nothing lies there.

floor_obstacles(Rectangles) :-
    findall(Object,
            ( object_location(Object, on(floor)),
              \+ hand_holding(_, Object) ),
            Objects0),
    sort(Objects0, Objects),
    maplist(footprint, Objects, Rectangles).

footprint(Object, [X, Y, R, R]) :-
    object_pose(Object, [X, Y|_]),
    entity_radius(Object, R).

%!  floor_obstacles(+Goal:list, -Rectangles:list) is det.
%
%   floor_obstacles/1 for a drive to Goal (`[X, Y]`), less the things that lie where
%   the base is to stand at Goal: a standing pose on a fallen thing is chosen only where
%   no free one serves (reachable_grip_standing_pose/4), and the base pushes it aside.

floor_obstacles([X, Y|_], Rectangles) :-
    floor_obstacles(All),
    robot_parameter(floor_clearance, C),
    exclude(under_base(X, Y, C), All, Rectangles).

under_base(X, Y, C, [RX, RY, HX, HY]) :-
    abs(X - RX) < HX + C,
    abs(Y - RY) < HY + C.

%!  floor_free(+X, +Y) is semidet.
%
%   No thing believed to lie on the floor is within the base's footprint standing at
%   X, Y (the base planner's footprint, robot parameter `floor_clearance`, around the
%   thing's own circle): a standing pose there is one the base can reach.

floor_free(X, Y) :-
    floor_obstacles(Rectangles),
    robot_parameter(floor_clearance, C),
    \+ ( member(R, Rectangles), under_base(X, Y, C, R) ).
