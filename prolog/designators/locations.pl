:- module(locations,
          [ location_solution/2,        % +Properties, -Location
            location_distance/3,        % +Point, +Point, -Distance
            cover_layout/3,             % ?Class, ?Lateral, ?Inward
            cover_location/3,           % +Seat, +Entity, -[X, Y, Z]
            location_contains/2,        % +Properties, +Object
            location_obstructions/3,    % +Properties, -Point, -Objects
            cover_neighbours/3,         % ?Seat, +Entity, +Other
            standing_on/2               % +CentreZ, +SurfaceZ
          ]).
:- use_module(library(error), [existence_error/2, domain_error/2]).
:- use_module(library(lists), [member/2, append/3]).
:- use_module(library(apply), [maplist/2, include/3]).
:- use_module(library(pairs), [pairs_values/2]).
:- use_module('../ontology', [subclass_of/2, class/1, class_property/3]).
:- use_module('../semantic_map', [supporting_surface/3, container_region/4,
                                  furniture_size/2, furniture_local/5,
                                  furniture_world/5, part_of/2, part_of_star/2,
                                  seat/3, seat_cover_pose/2, person_seat/2, person/1,
                                  place_at/2, standing_pose/2, furniture/2,
                                  articulation/3]).
:- use_module('../beliefs', [objects_at/2, object_pose/2, object_type/2,
                             robot_base_pose/1, object_location/2, spot_unreached_near/2]).
:- use_module('../designators', [designator_solution/2]).
:- use_module('../geometry', [geometric_property/2]).
:- use_module('../devices', [device_switch_position/2]).
:- use_module(entities, [entity_argument/2, place_argument/2, point_argument/2,
                         entity_radius/2, entity_reach_radius/2]).

/** <module> Location designators: where to put things and where to stand

Properties:

  - on(S): a free spot on the top of S (a name, a class such as table, a designator)
  - in(C): a free spot on a level of container C (cupboard shelves, drawer, ...)
  - at(preferred_seating_location(P, Table)), at(Seat): at the seat of person P at
    Table (or at Seat); alone, the middle of that seat's cover
  - matches(entity_cover_location(E)): where E belongs in the cover of that seat
    (cover_layout/3: the plate in the middle, the fork left of it, the knife right of
    it, the cup top right, ...), with a few centimetres of leeway if that spot is taken
  - for(E): the spot must have room for E (and E itself is no obstacle)
  - clear_by(D): the spot keeps D metres more from other things than for/1 asks (room
    for the open fingers beside what is put there)
  - near(X): cheapest is closest to X (a point, an entity, a designator)
  - standing_for(T): base poses `[X, Y, Yaw]` from which to work at T
  - reachable_with(H), visible: asked of the geometry oracle; false rejects a spot
  - in_a_cover: within 15 cm of where a thing goes in the cover of any seat
  - unreached: within 5 cm of a spot the arm did not reach to put a thing down
    (spot_unreached/1)
  - not(P): P does not hold for the spot

Solutions are `[X, Y, Z]` with Z the height of the surface the thing is put on; they
come cheapest first: closest to `near/1`, else to the robot's base, else to the middle
of the place.  A spot is free when no believed object lies within the sum of their
radii, and it keeps clear of parts sunk into or standing on the surface (sink, hot
plate) and of the devices' switches.  If the place has no free spot at all, the designator throws
`plan_failure(location_occupied, Context)`.

    ?- location_solution([on(table)], P).
    P = [2.5, 1.1, 0.74] .
*/

grid_step(0.08).
edge_margin(0.02).

%!  cover_layout(?Class, ?Lateral, ?Inward) is nondet.
%
%   Things of Class go Lateral metres to the right (seen by the seated person) of the
%   middle of the seat's table edge and Inward metres into the table.  Multifile: a new
%   kind of dishes may have its own place; otherwise it takes its superclass's.

:- multifile cover_layout/3.
cover_layout(plate, 0.0, 0.16).
cover_layout(bowl, 0.0, 0.16).
cover_layout(fork, -0.23, 0.16).         % beside the plate: clear of its rim by the fork's half length
cover_layout(knife, 0.23, 0.16).
cover_layout(spoon, 0.36, 0.16).
cover_layout(cup, 0.17, 0.33).
cover_layout(glass, 0.08, 0.33).

%!  location_solution(+Properties, -Location) is nondet.
%
%   Location satisfies Properties, cheapest first.
%
%   @error plan_failure(location_occupied, _{place: P, designator: Props}) if the place the
%          properties describe has no free spot.
%   @error existence_error/2 for unknown names in Properties.

location_solution(Props, Location) :-
    (   memberchk(standing_for(Target), Props)
    ->  standing_solution(Props, Target, Location)
    ;   placing_solution(Props, Location)
    ).

standing_solution(Props, Target, [X, Y, Yaw]) :-
    (   atom(Target),
        \+ object_type(Target, _),
        furniture(Target, _)
    ->  Where = Target
    ;   point_argument(Target, Where)
    ),
    standing_pose(Where, [X, Y, Yaw]),
    geometric_property(base_pose_free(X, Y), Free),
    Free \== false,
    \+ ( memberchk(reachable_with(H), Props),
         is_list(Where),
         arm_of(H, Arm),
         geometric_property(reachable_from(Arm, [X, Y, Yaw], Where, top), A),
         A == false
       ).

placing_solution(Props, Location) :-
    placed_entity(Props, Entity, Clearance0),
    (   memberchk(clear_by(D), Props) -> Clearance is Clearance0 + D ; Clearance = Clearance0 ),
    findall(Spot, candidate_spot(Props, Entity, Spot), Spots),
    (   Spots == []
    ->  domain_error(location_description, Props)
    ;   true
    ),
    include(spot_free(Props, Entity, Clearance), Spots, Free),
    (   Free == []
    ->  Spots = [spot(_, Place, _)|_],
        throw(plan_failure(location_occupied, _{place: Place, designator: Props}))
    ;   true
    ),
    cost_order(Props, Free, Ordered),
    member(spot(Location, _, _), Ordered),
    maplist(location_holds(Location), Props).

% The entity to be put there (none, or a class when only its kind is known) and the
% room it needs.
placed_entity(Props, Entity, Clearance) :-
    (   memberchk(for(E), Props)
    ->  true
    ;   memberchk(matches(entity_cover_location(E)), Props)
    ),
    !,
    (   atom(E),
        \+ object_type(E, _),
        class(E)
    ->  Entity = class(E),
        class_radius(E, Clearance)
    ;   entity_argument(E, Entity),
        entity_radius(Entity, Clearance)
    ).
placed_entity(_, none, 0.05).

class_radius(Class, Radius) :-
    (   class_property(Class, size, [SX, SY|_])
    ->  Radius is max(SX, SY) / 2
    ;   Radius = 0.05
    ).

% spot(Point, Place, Order): Order keeps generation order for equal costs.
candidate_spot(Props, Entity, spot(Point, Table, Order)) :-
    memberchk(matches(entity_cover_location(_)), Props),
    !,
    seat_of(Props, Table, Seat),
    cover_location(Seat, Entity, [X, Y, Z]),
    nudge(DX, DY, Order),
    X1 is X + DX,
    Y1 is Y + DY,
    maplist(round4, [X1, Y1, Z], Point).
candidate_spot(Props, _, spot(Point, Table, 0)) :-
    memberchk(at(_), Props),
    !,
    seat_of(Props, Table, Seat),
    seat_cover_pose(Seat, [X, Y, Z, Yaw]),
    cover_layout(plate, _, Inward),
    X1 is X + cos(Yaw)*Inward,
    Y1 is Y + sin(Yaw)*Inward,
    maplist(round4, [X1, Y1, Z], Point).
candidate_spot(Props, Entity, spot(Point, Container, Level)) :-
    memberchk(in(C), Props),             % the spot of a level nearest to near/1's point,
    memberchk(near(N), Props),           % off the grid (a pot under the tap's spout)
    place_argument(C, Container),
    point_argument(N, [NX, NY|_]),
    container_region(Container, Level, Bottom, _),
    nearest_point(Container, Entity, NX, NY, U, V),
    furniture_world(Container, U, V, X, Y),
    maplist(round4, [X, Y, Bottom], Point).
candidate_spot(Props, Entity, Spot) :-
    (   memberchk(in(C), Props)
    ->  place_argument(C, Container),
        level_spot(Container, Entity, Spot)
    ;   memberchk(on(S), Props)
    ->  place_argument(S, Surface),
        surface_spot(Surface, Entity, Spot)
    ;   supporting_surface(Surface, _, _),
        surface_spot(Surface, Entity, Spot)
    ).

seat_of(Props, Table, Seat) :-
    (   memberchk(at(preferred_seating_location(Person, Table0)), Props)
    ->  (   person(Person)
        ->  true
        ;   existence_error(person, Person)
        ),
        person_seat(Person, Seat),
        seat(Table, Seat, _),
        (   Table = Table0
        ->  true
        ;   existence_error(seat, at(Person, Table0))
        )
    ;   memberchk(at(Seat), Props)
    ->  (   seat(Table, Seat, _)
        ->  true
        ;   existence_error(seat, Seat)
        )
    ;   seat(Table, Seat, _)
    ).

nudge(0.0, 0.0, 0).
nudge(DX, DY, 1) :-
    member(DX-DY, [0.04-0.0, -0.04-0.0, 0.0-0.04, 0.0-(-0.04)]).

%!  cover_location(+Seat, +Entity, -Point) is det.
%
%   Point `[X, Y, Z]` is where Entity (an object, or `class(C)` for a kind of thing)
%   goes in the cover of Seat, by the cover_layout/3 of its class or the nearest
%   class above it.
%
%   @error existence_error(seat, Seat); domain_error(cover_entity, Entity) if no class
%          of Entity has a place in a cover.

cover_location(Seat, Entity, [X, Y, Z]) :-
    (   seat_cover_pose(Seat, [EX, EY, Z, Yaw])
    ->  true
    ;   existence_error(seat, Seat)
    ),
    (   (   Entity = class(Type)
        ->  true
        ;   object_type(Entity, Type)
        ),
        subclass_of(Type, Class),
        cover_layout(Class, Lateral, Inward)
    ->  true
    ;   domain_error(cover_entity, Entity)
    ),
    X is EX + cos(Yaw)*Inward + sin(Yaw)*Lateral,
    Y is EY + sin(Yaw)*Inward - cos(Yaw)*Lateral.
:- det(cover_location/3).

surface_spot(Surface, Entity, spot(Point, Surface, 0)) :-
    supporting_surface(Surface, Height, _),
    grid_point(Surface, Entity, U, V),
    \+ in_part_footprint(Surface, U, V),
    furniture_world(Surface, U, V, X, Y),
    maplist(round4, [X, Y, Height], Point).

level_spot(Container, Entity, spot(Point, Container, Level)) :-
    container_region(Container, Level, Bottom, _),
    grid_point(Container, Entity, U, V),
    furniture_world(Container, U, V, X, Y),
    maplist(round4, [X, Y, Bottom], Point).

grid_point(Furniture, Entity, U, V) :-
    furniture_size(Furniture, [D, W, _]),
    placed_radius(Entity, R),
    edge_margin(M),
    grid_step(Step),
    axis_values(D, R, M, Step, Us),
    axis_values(W, R, M, Step, Vs),
    member(U, Us),
    member(V, Vs).

% The point of Furniture's top or level where Entity fits (as grid_point/4 has it)
% nearest to X, Y.
nearest_point(Furniture, Entity, X, Y, U, V) :-
    furniture_size(Furniture, [D, W, _]),
    placed_radius(Entity, R),
    edge_margin(M),
    HalfU is D/2 - R - M,
    HalfV is W/2 - R - M,
    HalfU >= 0, HalfV >= 0,
    furniture_local(Furniture, X, Y, U0, V0),
    U is max(-HalfU, min(HalfU, U0)),
    V is max(-HalfV, min(HalfV, V0)).

% Values from the middle outwards, so that generation order prefers the middle.
axis_values(Length, R, M, Step, Values) :-
    Half is Length/2 - R - M,
    (   Half < 0
    ->  Values = []
    ;   N is floor(Half/Step),
        findall(A-V,
                ( between(0, N, I),
                  member(S, [1, -1]),
                  \+ ( I =:= 0, S =:= -1 ),
                  V is S*I*Step,
                  A is abs(V)
                ),
                Pairs),
        pairs_values(Pairs, Values)
    ).

% Parts standing on or sunk into Surface (the sink, the hot plate) and the ground
% around a device's switch are no place to put things on Surface.
in_part_footprint(Surface, U, V) :-
    part_of(Part, Surface),
    (   supporting_surface(Part, _, _)
    ;   container_region(Part, _, _, _),
        \+ articulation(Part, prismatic, _)
    ),
    furniture_size(Part, [D, W, _]),
    furniture_world(Surface, U, V, X, Y),
    furniture_local(Part, X, Y, PU, PV),
    abs(PU) =< D/2 + 0.05,
    abs(PV) =< W/2 + 0.05,
    !.
in_part_footprint(Surface, U, V) :-          % the hand must get at a switch from above
    part_of_star(Device, Surface),
    device_switch_position(Device, [SX, SY, _]),
    furniture_world(Surface, U, V, X, Y),
    (X - SX)**2 + (Y - SY)**2 < 0.15**2,
    !.

placed_radius(none, 0.05) :-
    !.
placed_radius(class(C), R) :-
    !,
    class_radius(C, R).
placed_radius(Entity, R) :-
    entity_radius(Entity, R).

spot_free(Props, Entity, Clearance, spot([X, Y, Z], Place, _)) :-
    \+ ( objects_at(Place, Other),
         Other \== Entity,
         object_pose(Other, [OX, OY, OZ, _]),
         standing_on(OZ, Z),
         entity_reach_radius(Other, R),
         (OX-X)**2 + (OY-Y)**2 < (Clearance + R)**2,
         \+ cover_neighbour(Props, Entity, Other)
       ).

%   cover_neighbour(+Props, +Entity, +Other): Props describe a spot of a cover, and
%   Other is Entity's neighbour in that cover (cover_neighbours/3).
cover_neighbour(Props, Entity, Other) :-
    memberchk(matches(entity_cover_location(_)), Props),
    catch(seat_of(Props, _, Seat), error(_, _), fail),
    cover_neighbours(Seat, Entity, Other).

%!  cover_neighbours(?Seat, +Entity, +Other) is semidet.
%
%   Other, of another kind than Entity (an object or class(Type)), lies at its own spot
%   of the cover at Seat, a spot apart from Entity's there (a bowl's is the plate's):
%   the cover's layout keeps the two apart, so Other neither takes the room of
%   Entity's spot nor litters it, though the circles the two are judged by overlap (a
%   knife's is as wide as it is long). Seat unbound: at any seat.

cover_neighbours(Seat, Entity, Other) :-
    object_type(Other, OtherType),
    (   Entity = class(Type) -> true ; object_type(Entity, Type) ),
    OtherType \== Type,
    object_pose(Other, [X, Y, Z|_]),
    seat(_, Seat, _),
    catch(cover_location(Seat, Other, [CX, CY, CZ]), error(_, _), fail),
    abs(Z - CZ) < 0.15,
    (X - CX)**2 + (Y - CY)**2 < 0.1**2,
    catch(cover_location(Seat, Entity, [EX, EY, _]), error(_, _), fail),
    (CX - EX)**2 + (CY - EY)**2 > 0.05**2,
    !.

%!  standing_on(+CentreZ, +SurfaceZ) is semidet.
%
%   A thing whose middle is at CentreZ stands on a surface at SurfaceZ (its middle a
%   little above it), not below it in a drawer nor high above it on a board.

standing_on(CZ, Z) :-
    CZ > Z - 0.03,
    CZ - Z < 0.3.

cost_order(Props, Spots, Ordered) :-
    (   memberchk(near(N), Props)
    ->  point_argument(N, Reference),
        Cost = near_cost(Reference)
    ;   robot_base_pose([BX, BY, _])
    ->  Cost = spot_cost([BX, BY])
    ;   Cost = spot_cost(none)
    ),
    findall(Key-Spot,
            ( member(Spot, Spots),
              call(Cost, Spot, Key)
            ),
            Pairs),
    keysort(Pairs, Sorted),
    pairs_values(Sorted, Ordered).

% Near a point asked for, the distance alone counts (a pot under the tap's spout).
near_cost([RX, RY|_], spot([X, Y, _], _, Order), Order-Cost) :-
    Cost is round(sqrt((X-RX)**2 + (Y-RY)**2) * 1000).

spot_cost(none, spot(_, _, Order), Order-0).
spot_cost([RX, RY|_], spot([X, Y, _], Place, Order), Order-Cost) :-
    depth_penalty(Place, X, Y, Penalty),
    Cost is round((sqrt((X-RX)**2 + (Y-RY)**2) + Penalty) * 1000).

% Furniture worked at from its front only (a worktop, a shelf): a spot off the middle
% of its depth costs twice its distance from there. The front row is nearest the robot,
% but a hand (or both, with a pot between them) puts things down there close to the
% body, at the edge of the arm's reach. A table is worked at from every side.
depth_penalty(Place, X, Y, Penalty) :-
    furniture(Place, _),
    \+ furniture(Place, table),
    furniture_local(Place, X, Y, U, _),
    !,
    Penalty is 2*abs(U).
depth_penalty(_, _, _, 0.0).

location_holds(Point, on(S)) :-
    !,
    place_at(Point, on(Where)),
    place_argument(S, F),
    part_of_star(Where, F),
    !.
location_holds(Point, in(C)) :-
    !,
    lifted(Point, P1),
    place_at(P1, in(Where)),
    place_argument(C, F),
    part_of_star(Where, F),
    !.
location_holds(Point, reachable_with(H)) :-
    !,
    lifted(Point, Above),
    \+ ( arm_of(H, Arm),
         geometric_property(reachable(Arm, Above, top), A),
         A == false
       ).
location_holds(Point, visible) :-
    !,
    geometric_property(visible(Point), Answer),
    Answer \== false.
location_holds(Point, near(N)) :-
    !,
    point_argument(N, [NX, NY|_]),
    Point = [X, Y|_],
    sqrt((X-NX)**2 + (Y-NY)**2) =< 1.0.
location_holds([X, Y|_], in_a_cover) :-
    !,
    seat(_, Seat, _),
    cover_layout(Class, _, _),
    catch(cover_location(Seat, class(Class), [CX, CY, _]), error(_, _), fail),
    (X - CX)**2 + (Y - CY)**2 < 0.15**2,
    !.
location_holds([X, Y|_], unreached) :-
    !,
    spot_unreached_near(X, Y).
location_holds(Point, not(P)) :-
    !,
    \+ location_holds(Point, P).
location_holds(_, _).

% A point just above a spot, where the thing put there will be.
lifted([X, Y, Z], [X, Y, Z1]) :-
    Z1 is Z + 0.05.

arm_of(H, Arm) :-
    (   atom(H),
        memberchk(H, [left, right])
    ->  Arm = H
    ;   H == both
    ->  member(Arm, [left, right])
    ;   designator_solution(H, Arm0),
        (   Arm0 == both
        ->  member(Arm, [left, right])
        ;   Arm = Arm0
        )
    ).

%!  location_obstructions(+Properties, -Point, -Objects) is semidet.
%
%   Point is the spot Properties describe first when nothing stands anywhere (the
%   middle of a cover place, say), and Objects the believed things, other than the one
%   to be put there, that stand on it.  Fails for descriptions of no placing spot.

location_obstructions(Props, Point, Objects) :-
    placed_entity(Props, Entity, Clearance),
    findall(Spot, candidate_spot(Props, Entity, Spot), Spots),
    cost_order(Props, Spots, [spot(Point, Place, _)|_]),
    Point = [X, Y, Z],
    findall(Other,
            ( objects_at(Place, Other),
              Other \== Entity,
              object_pose(Other, [OX, OY, OZ, _]),
              standing_on(OZ, Z),
              entity_reach_radius(Other, R),
              (OX-X)**2 + (OY-Y)**2 < (Clearance + R)**2,
              \+ cover_neighbour(Props, Entity, Other)
            ),
            Objects).

%!  location_contains(+Properties, +Object) is semidet.
%
%   The believed object Object lies at a location with Properties: in the cover spot
%   for it (within 10 cm) where the properties name a cover, and on or in the places
%   they name.  The other properties (near, reachable_with, ...) speak of how a spot is
%   chosen, not of whether a thing is there.

location_contains(Props, Object) :-
    object_pose(Object, [X, Y, Z|_]),
    (   memberchk(matches(entity_cover_location(_)), Props)
    ->  seat_of(Props, _, Seat),
        cover_location(Seat, Object, [CX, CY, CZ]),
        abs(Z - CZ) < 0.15,
        (X - CX)**2 + (Y - CY)**2 < 0.1**2
    ;   true
    ),
    forall(( member(P, Props), P = on(S) ),
           ( object_location(Object, on(Where)), place_argument(S, F), part_of_star(Where, F) )),
    forall(( member(P, Props), P = in(C) ),
           ( object_location(Object, in(Where)), place_argument(C, F), part_of_star(Where, F) )).

%!  location_distance(+A, +B, -Distance) is det.
%
%   Distance in the plane between two locations (`[X, Y | _]`).

location_distance([AX, AY|_], [BX, BY|_], D) :-
    D is sqrt((AX-BX)**2 + (AY-BY)**2).
:- det(location_distance/3).

round4(V0, V) :-
    V is round(V0*10000)/10000.
