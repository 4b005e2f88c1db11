:- module(table_setting_heuristics,
          [ cover_items/1,              % -Types
            cover_item/3,               % +Persons, -Person, -Type
            cover_designators/4,        % +Person, +Type, -Entity, -Location
            cover_designators/5,        % +Person, +Type, -Strict, -Lenient, -Location
            cover_item_placed/2         % +Person, +Type
          ]).
:- use_module(library(lists), [member/2, append/3]).
:- use_module('../semantic_map', [person_seat/2]).
:- use_module('../beliefs', [believed_instance/2, hand_holding/2, object_pose/2]).
:- use_module('../designators/locations', [cover_location/3]).
:- use_module('../ontology', [object_property/3]).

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
    cover_designators(Person, Type, _, Entity, Location).

%!  cover_designators(+Person, +Type, -Strict, -Lenient, -Location) is det.
%
%   Two descriptions of the entity for Person's cover: Strict fits every preference of
%   Person, Lenient is a preferred one where there is one and else any; neither is
%   set at the cover of somebody else already.  Location is its place in Person's cover.

cover_designators(Person, Type, Strict, Lenient, Location) :-
    Common = [type(Type), status(clean), not(in_cover_of_other(Person))],
    append(Common, [fits_preferences_of(Person)], StrictProps),
    append(Common, [matches(preferred_entities(Person))], LenientProps),
    Strict = some(entity, StrictProps),
    Lenient = some(entity, LenientProps),
    Location = some(location, [on(table), at(preferred_seating_location(Person, table)),
                               matches(entity_cover_location(Type))]).

%!  cover_item_placed(+Person, +Type) is semidet.
%
%   A thing of Type is believed where it goes in Person's cover (and no hand holds it),
%   and it is not dirty: a dirty cup left on the cover's spot is litter to clear, not
%   the person's cup.

cover_item_placed(Person, Type) :-
    person_seat(Person, Seat),
    believed_instance(Type, Object),
    \+ hand_holding(_, Object),
    \+ object_property(Object, status, dirty),
    object_pose(Object, [X, Y, Z|_]),
    cover_location(Seat, Object, [CX, CY, CZ]),
    abs(Z - CZ) < 0.15,
    (X - CX)**2 + (Y - CY)**2 < 0.1**2,
    !.
