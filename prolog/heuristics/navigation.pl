:- module(navigation_heuristics,
          [ floor_obstacles/1,          % -Rectangles
            floor_free/2                % +X, +Y
          ]).
:- use_module(library(apply), [maplist/3]).
:- use_module(library(lists), [member/2]).
:- use_module('../beliefs', [object_location/2, object_pose/2, hand_holding/2]).
:- use_module('../designators/entities', [entity_radius/2]).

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

%!  floor_free(+X, +Y) is semidet.
%
%   No thing believed to lie on the floor is within the base's footprint standing at
%   X, Y (the base planner's footprint, robot parameter `floor_clearance`, around the
%   thing's own circle): a standing pose there is one the base can reach.

floor_free(X, Y) :-
    floor_obstacles(Rectangles),
    heuristics:robot_parameter(floor_clearance, C),
    \+ ( member([RX, RY, HX, HY], Rectangles),
          abs(X - RX) < HX + C,
          abs(Y - RY) < HY + C ).
