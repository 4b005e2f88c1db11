:- module(ontology,
          [ subclass_of/2,              % ?Class, ?Super
            class/1,                    % ?Class
            class_property/3,           % ?Class, ?Key, ?Value
            instance_of/2,              % ?Individual, ?Class
            object_property/3,          % ?Individual, ?Key, ?Value
            functional_aspect/1,        % ?Aspect
            property_key/1,             % ?Key
            status_value/1,             % ?Status
            status_satisfies/2,         % ?Status, ?Wanted
            must_be_class/1             % +Class
          ]).
:- use_module(library(error), [must_be/2, domain_error/2]).
:- use_module(library(apply), [maplist/3]).
:- use_module(object_models, [model_size/2, model_mass/2, model_handle_grasps/2]).

/** <module> Ontology: the kinds of things in the kitchen and what they afford

Classes form a hierarchy declared by is_a/2 facts; class properties are declared by
has/3 facts and inherited: a class takes the value of the nearest class above it (itself
included) that declares the key, so a subclass can override (a colander is cookware but
cannot contain liquid).  Functional aspects are boolean keys (`contain_liquid`,
`flat_surface`); structural ones are `size` ([X,Y,Z] bounding box, m), `colour`,
`material`, `mass` (kg); manipulation ones are `hands` (one|both), `grasp` (pinch|wrap),
`grasp_approaches` (list of top|side, preferred first), `needs_tool` (a class or none);
furniture has `articulation` (hinge|slide|none).  The size and the mass of a type the
simulator builds are read from its model (`models/objects.json`, object_models.pl),
not written here.

A new kind of thing is a few clauses, nothing else:

    ontology:is_a(mug, cup).
    ontology:has(saucepan, contain_liquid, true).

Individuals (believed objects, the semantic map's furniture, persons) come from the
multifile hooks individual_type/2 and individual_property/3, which beliefs.pl and
semantic_map.pl extend; instance_of/2 and object_property/3 combine them with the classes.

    ?- class_property(cup, contain_liquid, V).
    V = true.

    ?- subclass_of(cup, S).
    S = cup ;
    S = dishes ;
    S = object ;
    S = entity.
*/

:- multifile
    is_a/2,
    has/3,
    individual_type/2,
    individual_property/3.
:- dynamic([is_a/2, has/3], [incremental(true)]).

:- table subclass_of/2 as incremental.
:- table class_property/3 as incremental.

% Hierarchy.  Top: entity.
is_a(object, entity).
is_a(furniture, entity).
is_a(device, entity).
is_a(person, entity).

is_a(dishes, object).
is_a(plate, dishes).
is_a(cup, dishes).
is_a(bowl, dishes).
is_a(glass, dishes).

is_a(cutlery, object).
is_a(fork, cutlery).
is_a(knife, cutlery).
is_a(spoon, cutlery).

is_a(cookware, object).
is_a(cooking_pot, cookware).
is_a(colander, cookware).
is_a(wooden_spoon, cookware).

is_a(food, object).
is_a(pasta, food).
is_a(pasta_package, food).

% Something in the way, such as a box left on the floor: seen, avoided, never handled.
is_a(obstacle, object).

is_a(table, furniture).
is_a(worktop, furniture).
is_a(cupboard, furniture).
is_a(drawer, furniture).
is_a(shelf, furniture).
is_a(dishwasher, furniture).
is_a(door, furniture).

is_a(hot_plate, device).
is_a(sink, device).
is_a(tap, device).

% Defaults high in the hierarchy, overridden below.
has(entity, contain_liquid, false).
has(entity, flat_surface, false).
has(entity, needs_tool, none).
has(object, hands, one).
has(object, grasp, wrap).
has(object, grasp_approaches, [side, top]).
has(furniture, articulation, none).
has(furniture, hands, none).
has(device, hands, none).
has(person, hands, none).

% The size and the mass of each type the simulator builds, and where the hands grip its
% handles, come from its model (models/objects.json, read by object_models.pl:
% stated/3); classes without one state them here.

% Dishes.
has(dishes, material, ceramic).
has(plate, grasp, pinch).
has(plate, grasp_approaches, [top]).
has(cup, contain_liquid, true).
has(bowl, size, [0.15, 0.15, 0.07]).
has(bowl, mass, 0.3).
has(bowl, contain_liquid, true).
has(bowl, grasp_approaches, [top, side]).
has(glass, size, [0.07, 0.07, 0.12]).
has(glass, mass, 0.2).
has(glass, material, glass).
has(glass, contain_liquid, true).
has(glass, grasp_approaches, [side]).

% Cutlery: thin, picked from above with the finger tips.
has(cutlery, material, steel).
has(cutlery, grasp, pinch).
has(cutlery, grasp_approaches, [top]).

% Cookware.
has(cooking_pot, material, steel).
has(cooking_pot, contain_liquid, true).
has(cooking_pot, hands, both).
has(cooking_pot, grasp_approaches, [side]).
has(colander, material, plastic).
has(colander, grasp_approaches, [top]).
has(colander, grasp, pinch).                 % its rim, from above: too wide to wrap
has(wooden_spoon, material, wood).
has(wooden_spoon, grasp, pinch).
has(wooden_spoon, grasp_approaches, [top]).

% Food.
has(pasta, needs_tool, wooden_spoon).
has(pasta, hands, none).
has(obstacle, hands, both).
has(pasta_package, material, cardboard).
has(pasta_package, grasp_approaches, [side, top]).

% Furniture and devices.
has(furniture, material, wood).
has(table, flat_surface, true).
has(worktop, flat_surface, true).
has(shelf, flat_surface, true).
has(cupboard, flat_surface, true).
has(cupboard, articulation, hinge).
has(dishwasher, flat_surface, true).
has(dishwasher, articulation, hinge).
has(door, articulation, hinge).
has(drawer, articulation, slide).
has(hot_plate, flat_surface, true).
has(sink, contain_liquid, true).
has(device, material, steel).

%!  subclass_of(?Class, ?Super) is nondet.
%
%   Super is Class or a class above it (reflexive, transitive closure of is_a/2).
%   Tabled (incrementally, so asserting is_a/2 clauses updates the answers).

subclass_of(Class, Class) :-
    class(Class).
subclass_of(Class, Super) :-
    is_a(Class, Direct),
    subclass_of(Direct, Super).

%!  class(?Class) is nondet.
%
%   Class is a class of the ontology: it appears in an is_a/2 fact.

class(Class) :-
    (   nonvar(Class)
    ->  once(( is_a(Class, _) ; is_a(_, Class) ))
    ;   distinct(Class, ( is_a(Class, _) ; is_a(_, Class) ))
    ).

%!  class_property(?Class, ?Key, ?Value) is nondet.
%
%   Class has Value for Key, declared on Class or inherited from the nearest class
%   above it that declares Key.

class_property(Class, Key, Value) :-
    stated(Class, Key, Value).
class_property(Class, Key, Value) :-
    is_a(Class, Super),
    class_property(Super, Key, Value),
    \+ stated(Class, Key, _).

%   stated(?Class, ?Key, ?Value): declared for Class itself, by a has/3 fact or, for
%   the size and the mass of a type the simulator builds, by its model.
stated(Class, Key, Value) :-
    has(Class, Key, Value).
stated(Class, size, Size) :-
    model_size(Class, Size).
stated(Class, mass, Mass) :-
    model_mass(Class, Mass).
stated(Class, handles, Handles) :-      % points relative to the object's centre
    model_handle_grasps(Class, Points),
    model_size(Class, [_, _, Height]),
    maplist(from_centre(Height), Points, Handles).

%   from_centre(+Height, +[X, Y, Z], -Point): a point of the body frame (the centre of
%   the bottom face) from the centre of a thing Height high, to the micrometre.
from_centre(Height, [X, Y, Z], [CX, CY, CZ]) :-
    CX is round(X*1.0e6)/1.0e6,
    CY is round(Y*1.0e6)/1.0e6,
    CZ is round((Z - Height/2)*1.0e6)/1.0e6.

%!  instance_of(?Individual, ?Class) is nondet.
%
%   Individual (a believed object, a piece of furniture or a device of the semantic map,
%   a person) is of a type that is Class or a subclass of it.

instance_of(Individual, Class) :-
    (   nonvar(Individual)
    ->  individual_type(Individual, Type),
        subclass_of(Type, Class)
    ;   nonvar(Class)
    ->  subclass_of(Type, Class),
        individual_type(Individual, Type)
    ;   individual_type(Individual, Type),
        subclass_of(Type, Class)
    ).

%!  object_property(?Individual, ?Key, ?Value) is nondet.
%
%   Value of Key for Individual: what was perceived or recorded about it
%   (individual_property/3, e.g. colour, status) and otherwise what its class says.

object_property(Individual, Key, Value) :-
    individual_type(Individual, Type),
    (   nonvar(Key)
    ->  (   individual_property(Individual, Key, _)
        ->  individual_property(Individual, Key, Value)
        ;   class_property(Type, Key, Value)
        )
    ;   (   individual_property(Individual, Key, Value)
        ;   class_property(Type, Key, Value),
            \+ individual_property(Individual, Key, _)
        )
    ).

%!  functional_aspect(?Aspect) is nondet.
%
%   Aspect is a boolean class property describing what a thing affords; it is asked
%   for in designators as `can(Aspect)`.

functional_aspect(contain_liquid).
functional_aspect(flat_surface).

%!  property_key(?Key) is nondet.
%
%   Key is a class property declared somewhere in the ontology.

property_key(Key) :-
    (   nonvar(Key)
    ->  once(stated(_, Key, _))
    ;   distinct(Key, stated(_, Key, _))
    ).

%!  status_value(?Status) is nondet.
%
%   The statuses an object can be perceived with.

status_value(clean).
status_value(dirty).
status_value(used).
status_value(unused).

%!  status_satisfies(?Status, ?Wanted) is nondet.
%
%   An object with Status counts as Wanted: a clean thing is unused, a dirty one used.

status_satisfies(Status, Status) :-
    status_value(Status).
status_satisfies(clean, unused).
status_satisfies(dirty, used).

%!  must_be_class(+Class) is det.
%
%   @error instantiation_error if Class is unbound.
%   @error domain_error(class, Class) if Class is not a class of the ontology.

must_be_class(Class) :-
    must_be(atom, Class),
    (   class(Class)
    ->  true
    ;   domain_error(class, Class)
    ).
:- det(must_be_class/1).
