:- module(table_setting_heuristics,
          [ cover_items/1,              % -Types
            cover_item/3,               % +Persons, -Person, -Type
            cover_designators/4         % +Person, +Type, -Entity, -Location
          ]).
:- use_module(library(lists), [member/2]).

/** <module> Heuristics of setting a table: the items of a cover and where they go

    ?- table_setting_heuristics:cover_item([anna], Person, Type).
    Person = anna, Type = plate ;
    Person = anna, Type = cup ;
    ...
*/

%!  cover_items(-Types) is det.
%
%   The types of the items of one person's cover.

cover_items([plate, cup, fork, knife]).

%!  cover_item(+Persons, -Person, -Type) is nondet.
%
%   Each item of each person's cover.

cover_item(Persons, Person, Type) :-
    cover_items(Items),
    member(Person, Persons),
    member(Type, Items).

%!  cover_designators(+Person, +Type, -Entity, -Location) is det.
%
%   The entity of Type that Person prefers, clean, and its place in Person's cover
%   at Person's seat at the table.

cover_designators(Person, Type, Entity, Location) :-
    Entity = some(entity, [type(Type), status(clean), matches(preferred_entities(Person))]),
    Location = some(location, [on(table), at(preferred_seating_location(Person, table)),
                               matches(entity_cover_location(Type))]).
