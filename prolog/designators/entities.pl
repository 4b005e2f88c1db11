:- module(entities,
          [ entity_solution/2,          % +Properties, -Entity
            entity_satisfies/2,         % +Entity, +Properties
            entity_last_seen/2,         % +Properties, -Entity
            entity_argument/2,          % +Argument, -Entity
            place_argument/2,           % +Argument, -Furniture
            point_argument/2,           % +Argument, -[X, Y, Z]
            entity_radius/2,            % +Entity, -Radius
            entity_reach_radius/2,      % +Entity, -Radius
            near_radius/1               % -Metres
          ]).
:- use_module(library(error), [existence_error/2, instantiation_error/1]).
:- use_module(library(lists), [member/2, append/3, select/3]).
:- use_module(library(apply), [maplist/2, partition/4, include/3, foldl/4]).
:- use_module(library(pairs), [pairs_values/2]).
:- use_module('../ontology', [instance_of/2, object_property/3, status_satisfies/2,
                              class/1, subclass_of/2]).
:- use_module('../semantic_map', [furniture/2, furniture_pose/2, furniture_size/2,
                                  part_of_star/2, person/1, person_preference/3,
                                  supporting_surface/3, seat/3, person_seat/2]).
:- use_module('../beliefs', [believed_instance/2, believed_object/1, object_type/2,
                             object_pose/2, object_location/2, objects_at/2,
                             object_stale/1, object_out_of_reach/1, hand_holding/2,
                             object_seen_at/2]).
:- use_module('../designators', [designator_solution/2, designator_description/2]).
:- use_module(locations, [cover_location/3]).

/** <module> Entity designators: which objects and pieces of furniture fit a description

Properties (an entity satisfies all of them):

  - type(Class): of Class or a subclass (through the ontology)
  - status(S): perceived status S, or one that counts as S (clean counts as unused)
  - colour(C), material(M), property(Key, Value): object properties
  - can(Aspect): a functional aspect of its class, e.g. can(contain_liquid)
  - on(F), in(C): placed on or in F (or a part of F); F a name, a class, a designator
  - in_hand(H): held by hand H
  - near(X): within near_radius/1 of X (a point, an entity, a designator); closest first
  - name(O): the entity named O
  - matches(preferred_entities(P)): the entities person P prefers: those with no
    property that contradicts a preference of P (alice prefers red: a red cup, a
    fork); when no entity fitting the other properties is preferred, any of them
    (alice has no red plate, so any plate will do)
  - preferred_by(P): P's preferred entities first, the others after them
  - fits_preferences_of(P): no property contradicts a preference of P (strictly: no
    fallback to the others)
  - in_cover_of_other(P): lies where a thing of its kind goes in the cover of a seat
    other than P's (set for somebody else already)
  - not(Prop): Prop does not hold

Candidates come from an index chosen by the properties (type, place, hand, name), most
recently perceived first; believed objects that were said to have moved and were not
perceived since are left out, and those the hands failed to get where they are
(object_out_of_reach/1) come after all others.  Furniture and devices of the semantic map are entities
too, after the believed objects.

    ?- entity_solution([type(table)], T).
    T = table.
*/

%!  near_radius(-Metres) is det.
%
%   How close `near(X)` means for entities.

near_radius(1.0).

%!  entity_solution(+Properties, -Entity) is nondet.
%
%   Entity satisfies Properties, best first.
%
%   @error existence_error/2 for unknown names in Properties.

entity_solution(Props, Entity) :-
    (   object_out_of_reach(_)
    ->  findall(E, entity_solution_(Props, E), All),
        partition(object_out_of_reach, All, Far, Near),
        append(Near, Far, Ordered),
        member(Entity, Ordered)
    ;   entity_solution_(Props, Entity)
    ).

entity_solution_(Props, Entity) :-
    (   select(matches(preferred_entities(Person)), Props, Rest)
    ->  must_be_person(Person),
        findall(E, ordered_solution(Rest, E), All),
        include(preferred(Person), All, Preferred),
        (   Preferred == []
        ->  member(Entity, All)
        ;   member(Entity, Preferred)
        )
    ;   ordered_solution(Props, Entity)
    ).

ordered_solution(Props, Entity) :-
    (   memberchk(near(X), Props)
    ->  point_argument(X, Point),
        findall(D-E,
                ( candidate(Props, E),
                  entity_satisfies(E, Props),
                  entity_distance(E, Point, D)
                ),
                Pairs),
        keysort(Pairs, Sorted),
        pairs_values(Sorted, Entities),
        ordered_member(Props, Entities, Entity)
    ;   memberchk(preferred_by(_), Props)
    ->  findall(E, ( candidate(Props, E), entity_satisfies(E, Props) ), Entities),
        ordered_member(Props, Entities, Entity)
    ;   candidate(Props, Entity, Rest),
        \+ object_stale(Entity),
        satisfies_all(Rest, Entity)
    ).

ordered_member(Props, Entities, Entity) :-
    (   memberchk(preferred_by(Person), Props)
    ->  must_be_person(Person),
        partition(preferred(Person), Entities, Preferred, Others),
        append(Preferred, Others, Ordered)
    ;   Ordered = Entities
    ),
    member(Entity, Ordered).

% Candidates from the most selective index the properties allow; Rest are the
% properties a candidate still has to be checked for.
candidate(Props, Entity) :-
    candidate(Props, Entity, _).

candidate(Props, Entity, Rest) :-
    (   memberchk(name(Name), Props)
    ->  entity_argument(Name, Entity),
        Rest = Props
    ;   select(type(Class), Props, Rest0),
        atom(Class)
    ->  Rest = Rest0,
        (   believed_instance(Class, Entity)
        ;   map_individual(Class, Entity)
        )
    ;   memberchk(in_hand(Hand), Props)
    ->  hand_holding(Hand, Entity),
        Rest = Props
    ;   (   memberchk(on(Place), Props)
        ;   memberchk(in(Place), Props)
        )
    ->  distinct(Entity, ( place_argument(Place, F), objects_at(F, Entity) )),
        Rest = Props
    ;   (   believed_object(Entity)
        ;   map_individual(entity, Entity)
        ),
        Rest = Props
    ).

map_individual(Class, Entity) :-
    subclass_of(Type, Class),
    (   furniture(Entity, Type)
    ;   Type == person,
        person(Entity)
    ).

%!  entity_satisfies(+Entity, +Properties) is semidet.
%
%   Entity has every property in Properties and is not stale (for
%   matches(preferred_entities(P)), see the module comment).

entity_satisfies(Entity, Props) :-
    \+ object_stale(Entity),
    (   select(matches(preferred_entities(Person)), Props, Rest)
    ->  satisfies_all(Rest, Entity),
        (   preferred(Person, Entity)
        ->  true
        ;   \+ ( ordered_solution(Rest, Other),
                 preferred(Person, Other)
               )
        )
    ;   satisfies_all(Props, Entity)
    ).

%!  entity_last_seen(+Properties, -Entity) is nondet.
%
%   Entity fitted Properties when it was last perceived, is said to have moved since
%   (it is stale) and is not out of reach: where it was seen is the first place to look
%   for it again.  Most recently seen first.

entity_last_seen(Props, Entity) :-
    (   select(matches(preferred_entities(Person)), Props, Props1)
    ->  true
    ;   Props1 = Props
    ),
    findall(Seen-E,
            ( candidate(Props1, E, Rest),
              object_stale(E),
              \+ object_out_of_reach(E),
              satisfies_all(Rest, E),
              (   var(Person) -> true ; preferred(Person, E) ),
              object_seen_at(E, Seen0),
              Seen is -Seen0 ),
            Pairs),
    keysort(Pairs, Sorted),
    pairs_values(Sorted, Entities),
    member(Entity, Entities).

satisfies_all([], _).
satisfies_all([P|Ps], Entity) :-
    holds(P, Entity),
    satisfies_all(Ps, Entity).

holds(type(Class), E) :-
    instance_of(E, Class),
    !.
holds(status(S), E) :-
    object_property(E, status, S0),
    status_satisfies(S0, S),
    !.
holds(colour(C), E) :-
    object_property(E, colour, C),
    !.
holds(material(M), E) :-
    object_property(E, material, M),
    !.
holds(property(K, V), E) :-
    object_property(E, K, V),
    !.
holds(can(Aspect), E) :-
    object_property(E, Aspect, true),
    !.
holds(on(Place), E) :-
    object_type(E, _),
    object_location(E, on(Where)),
    place_argument(Place, F),
    part_of_star(Where, F),
    !.
holds(in(Place), E) :-
    object_type(E, _),
    object_location(E, in(Where)),
    place_argument(Place, F),
    part_of_star(Where, F),
    !.
holds(in_hand(H), E) :-
    hand_holding(H, E),
    !.
holds(near(X), E) :-
    point_argument(X, Point),
    entity_distance(E, Point, D),
    near_radius(R),
    D =< R.
holds(name(Name), E) :-
    entity_argument(Name, E0),
    E == E0.
holds(matches(preferred_entities(Person)), E) :-
    must_be_person(Person),
    preferred(Person, E).
holds(preferred_by(_), _).
holds(fits_preferences_of(Person), E) :-
    must_be_person(Person),
    preferred(Person, E).
holds(in_cover_of_other(Person), E) :-
    must_be_person(Person),
    object_type(E, _),
    \+ hand_holding(_, E),
    object_pose(E, [X, Y, Z|_]),
    seat(_, Seat, _),
    \+ person_seat(Person, Seat),
    catch(cover_location(Seat, E, [CX, CY, CZ]), error(_, _), fail),
    abs(Z - CZ) < 0.15,
    (X - CX)**2 + (Y - CY)**2 < 0.1**2,
    !.
holds(not(P), E) :-
    \+ holds(P, E).

% No property of E contradicts a preference of Person; a property E does not have
% (a fork has no colour) contradicts nothing.
preferred(Person, E) :-
    forall(person_preference(Person, Key, Value),
           (   object_property(E, Key, Actual)
           ->  Actual == Value
           ;   true
           )).

must_be_person(Person) :-
    (   var(Person)
    ->  instantiation_error(Person)
    ;   person(Person)
    ->  true
    ;   existence_error(person, Person)
    ).

%!  entity_argument(+Argument, -Entity) is det.
%
%   Entity is what Argument names: a believed object, a piece of furniture, a person,
%   or the best solution of a designator (an id or `some(entity, _)`).
%
%   @error instantiation_error if Argument is unbound.
%   @error existence_error(object, Argument) for an unknown name.
%   @error existence_error(entity, Argument) for a designator without solutions.

entity_argument(Arg, Entity) :-
    (   var(Arg)
    ->  instantiation_error(Arg)
    ;   atom(Arg),
        ( object_type(Arg, _) ; furniture(Arg, _) ; person(Arg) )
    ->  Entity = Arg
    ;   designator_argument(Arg)
    ->  (   designator_solution(Arg, Entity0)
        ->  Entity = Entity0
        ;   existence_error(entity, Arg)
        )
    ;   existence_error(object, Arg)
    ).

designator_argument(Arg) :-
    (   Arg = some(_, _)
    ->  true
    ;   atom(Arg),
        designator_description(Arg, _)
    ).

%!  place_argument(+Argument, -Furniture) is nondet.
%
%   Furniture is named by Argument: a furniture name, a class (every piece of furniture
%   of the class), or a designator (its solutions that are furniture).
%
%   @error existence_error(furniture, Argument) for an unknown name.

place_argument(Arg, F) :-
    (   var(Arg)
    ->  instantiation_error(Arg)
    ;   atom(Arg),
        furniture(Arg, _)
    ->  F = Arg
    ;   atom(Arg),
        class(Arg)
    ->  map_individual(Arg, F),
        furniture(F, _)
    ;   designator_argument(Arg)
    ->  designator_solution(Arg, F),
        furniture(F, _)
    ;   existence_error(furniture, Arg)
    ).

%!  point_argument(+Argument, -Point) is det.
%
%   Point `[X, Y, Z]` of Argument: a list of 2 to 4 numbers (x, y, z, yaw), an entity
%   (its believed pose; a piece of furniture: the centre of its top), or a designator.
%
%   @error as entity_argument/2.

point_argument(Arg, Point) :-
    (   is_list(Arg)
    ->  (   Arg = [X, Y]
        ->  Point = [X, Y, 0.0]
        ;   Arg = [X, Y, Z|_],
            Point = [X, Y, Z]
        )
    ;   entity_argument(Arg, Entity),
        entity_point(Entity, Point)
    ).

entity_point(Entity, [X, Y, Z]) :-
    (   object_type(Entity, _)
    ->  object_pose(Entity, [X, Y, Z, _])
    ;   furniture_pose(Entity, [X, Y, _])
    ->  (   supporting_surface(Entity, Z, _)
        ->  true
        ;   furniture_size(Entity, [_, _, Z])
        )
    ;   existence_error(located_entity, Entity)
    ).

entity_distance(Entity, [X, Y, Z], D) :-
    entity_point(Entity, [EX, EY, EZ]),
    D is sqrt((EX-X)**2 + (EY-Y)**2 + (EZ-Z)**2).

%!  entity_radius(+Entity, -Radius) is det.
%
%   Radius of the circle Entity covers on a surface, from its class size (0.05 m when
%   the class gives none).

entity_radius(Entity, Radius) :-
    (   object_property(Entity, size, [SX, SY|_])
    ->  Radius is max(SX, SY) / 2
    ;   Radius = 0.05
    ).

%!  entity_reach_radius(+Entity, -Radius) is det.
%
%   Radius of the circle Entity takes from what stands beside it: its entity_radius/2,
%   widened to its handles (the grip points its class gives, 2 cm past them), which
%   stick out beyond a pot's rim. A hand that sets a thing down beside a pot keeps
%   clear of the handles; the handles may hang over the edge of what the pot stands on.

entity_reach_radius(Entity, Radius) :-
    entity_radius(Entity, Radius0),
    (   object_property(Entity, handles, Handles)
    ->  foldl(handle_reach, Handles, Radius0, Radius)
    ;   Radius = Radius0
    ).

handle_reach([HX, HY|_], R0, R) :-
    R is max(R0, sqrt(HX**2 + HY**2) + 0.02).
