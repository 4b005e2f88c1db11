:- module(navigation_heuristics,
          [ floor_obstacles/1           % -Rectangles
          ]).
:- use_module(library(apply), [maplist/3]).
:- use_module('../beliefs', [object_location/2, object_pose/2, hand_holding/2]).
:- use_module('../designators/entities', [entity_radius/2]).

/** <module> Heuristics of driving: what the base's floor plan must show besides furniture

The base's planner (python/sim, base_navigate) knows the furniture and the doors as
they stand; loose things on the floor are known only to the robot's beliefs: a plate
seen where it fell is driven around, not into.

    ?- navigation_heuristics:floor_obstacles(Rectangles).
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
