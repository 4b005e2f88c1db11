:- module(location_heuristics,
          [ location_point/3,           % +Location, +Entity, -Point
            entity_at_location/2,       % +Entity, +Location
            location_litter/3,          % +Location, +Entity, -Thing
            parking_spot/4,             % +Location, +Entity, -Hand, -Spot
            litter_destination/2,       % +Thing, -Destination
            location_free/2             % +Point, +Entity
          ]).
:- use_module(library(lists), [member/2]).
:- use_module('../designators', [designator_solution/2, designator_reference/2, designator_extend/3,
                                 designator_description/2]).
:- use_module('../designators/entities', [entity_radius/2]).
:- use_module('../designators/locations', [location_contains/2, location_obstructions/3, standing_on/2,
                                           cover_neighbours/3, cover_location/3]).
:- use_module('../beliefs', [hand_holding/2, object_stale/1, believed_object/1, object_pose/2,
                             object_type/2]).
:- use_module('../ontology', [object_property/3]).
:- use_module('../semantic_map', [storage_place/2]).
:- use_module(core, [throw_failure/2, hypot/3, designator_id/2, entity_object/2, held_with/2,
                      robot_parameter/2]).
:- use_module(grasping, [release_opening/2]).

/** <module> Heuristics of locations: the spot for a thing, and what is in its way

Where at a location designator an entity goes, whether it is there, what litters its
spot and where that goes instead, and where a held thing waits while the hands clear
the spot.

    ?- designator_id(some(location, [on(table)]), Table),
       designator_id(some(entity, [type(cup)]), Cup),
       location_point(Table, Cup, Point).
*/

%!  location_point(+Location, +Entity, -Point) is det.
%
%   The first spot of Location for the entity.
%
%   @throws plan_failure(location_occupied, Context) where Location has no free spot.

location_point(Location, Entity, Point) :-
    entity_object(Entity, Object),
    (   designator_solution_for(Location, Object, P)
    ->  Point = P
    ;   throw_failure(location_occupied, _{location: Location, entity: Object})
    ).

designator_solution_for(Location, Object, Point) :-
    designator_extend(Location, [for(Object)], Extended),
    designator_solution(Extended, Point), !.

%!  entity_at_location(+Entity, +Location) is semidet.
%
%   The entity the designator refers to lies at the location (and no hand holds it),
%   as believed.

entity_at_location(Entity0, Location) :-
    designator_id(Entity0, Entity),
    designator_reference(Entity, Object),
    \+ hand_holding(_, Object),
    \+ object_stale(Object),
    location_properties(Location, Props),
    location_contains(Props, Object).

%   location_properties(+Location, -Props): the properties of a location designator,
%   given as its description or its id.
location_properties(some(location, Props), Props) :- !.
location_properties(Location, Props) :-
    designator_description(Location, some(location, Props)).

%!  location_litter(+Location, +Entity, -Thing) is nondet.
%
%   Each believed Thing that stands where Entity is to be put at Location.
%
%   @throws plan_failure(object_not_found, Context) when the entity refers to nothing.

location_litter(Location, Entity, Thing) :-
    entity_object(Entity, Object),
    designator_extend(Location, [for(Object)], Extended),
    designator_description(Extended, some(location, Props)),
    location_obstructions(Props, _, Things),
    member(Thing, Things).

%!  parking_spot(+Location, +Entity, -Hand, -Spot) is semidet.
%
%   The entity is held with Hand, and Spot (a location designator) is a free spot for
%   it on the surface Location is on, nearest the robot and away from every cover's
%   spots (there it would be another person's, and litter another spot) and from the
%   spots the arm did not reach before (spot_unreached/1): where it waits while both
%   hands clear Location.  The spot keeps room for the fingers that open beside the
%   entity to let go of it and close on it again (clear_by/1: half the release opening
%   and a finger's thickness), where the surface has such a spot.  Fails when the
%   entity is not in a hand or Location names no surface.

parking_spot(Location, Entity, Hand, some(location, Props)) :-
    atom(Entity),
    designator_reference(Entity, Object),
    held_with(Object, Hand),
    location_properties(Location, LocationProps),
    memberchk(on(Surface), LocationProps),
    Props0 = [on(Surface), for(Object), not(in_a_cover), not(unreached)],
    release_opening(Entity, Opening),
    robot_parameter(finger_thickness, Finger),
    Room is Opening/2 + Finger,
    (   catch(designator_solution(some(location, [clear_by(Room)|Props0]), _),
              plan_failure(_, _), fail)
    ->  Props = [clear_by(Room)|Props0]
    ;   Props = Props0
    ).

%!  litter_destination(+Thing, -Destination) is multi.
%
%   Where a thing taken off a spot goes, best first: a dirty thing to the sink, a clean
%   one to where things of its kind are kept; else, where the hand cannot put it there,
%   on the worktop.

litter_destination(Thing, some(location, [in(Place)])) :-
    (   object_property(Thing, status, dirty)
    ->  Place = sink
    ;   object_type(Thing, Type),
        storage_place(Type, Place0)
    ->  Place = Place0
    ;   Place = sink
    ).
litter_destination(_Thing, some(location, [on(worktop)])).

%!  location_free(+Point, +Entity) is semidet.
%
%   No other believed object stands where Entity is to be put (a littered table); at
%   Entity's spot of a cover, the cover's other things at their own spots do not count
%   (cover_neighbours/3).
%
%   @throws plan_failure(object_not_found, Context) when the entity refers to nothing.

location_free([X, Y, Z], Entity) :-
    entity_object(Entity, Object),
    entity_radius(Object, R),
    \+ ( believed_object(Other),
         Other \== Object,
         \+ hand_holding(_, Other),
         object_pose(Other, [OX, OY, OZ|_]),
         standing_on(OZ, Z),
         entity_radius(Other, RO),
         hypot(OX - X, OY - Y, D),
         D < R + RO,
         \+ ( cover_neighbours(Seat, Object, Other),
              catch(cover_location(Seat, Object, [SX, SY, _]), error(_, _), fail),
              hypot(SX - X, SY - Y, DS),
              DS < 0.1 )
       ).
