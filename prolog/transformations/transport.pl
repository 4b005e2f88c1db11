:- module(transformation_transport,
          [ transport_step/2,           % +Step, -Transport
            transport_places/2,         % +Transport, -Places
            transport_type/2,           % +Transport, -Type
            step_places/2,              % +Step, -Places
            closing_step/1              % ?Step
          ]).
:- use_module(library(lists), [member/2, last/2]).
:- use_module('../plans', [plan_expansion/3, goal_holds/1]).
:- use_module('../semantic_map', [storage_place/2]).
:- use_module('../beliefs', [object_location/2, object_type/2]).
:- use_module('../designators', [designator_reference/2, designator_description/2]).

/** <module> What the transformation rules know of a step: the entity it carries, and where from

A transport step carries one entity to a location: `achieve(entity_placed_at_location(E, L))`,
or the achievement of a goal whose plan does just that, such as `cover_placed(Person,
Type)`, whose plan tries one description of the entity and then another: the first is
the one the rules plan with.  Recognising a goal of the second kind runs its plan's
heuristics, so only goals whose plan clause has that shape are expanded.

    ?- transport_step(achieve(cover_placed(alice, cup)), transport(G, E, L, Type)),
       transport_places(transport(G, E, L, Type), Places).
    G = cover_placed(alice, cup),
    E = some(entity, [type(cup), status(clean), not(in_cover_of_other(alice)),
                      fits_preferences_of(alice)]),
    ...,
    Type = cup,
    Places = [cupboard, open_shelf].
*/

%!  transport_step(+Step, -Transport) is semidet.
%
%   Step is a transport step, and Transport = transport(Goal, Entity, Location, Type):
%   the goal Step achieves, the entity it carries (a designator), where to (a location
%   designator) and the entity's class.  A step whose goal holds already is none.

transport_step(achieve(Goal), Transport) :-
    nonvar(Goal),
    goal_transport(Goal, Goal, Transport),
    \+ goal_holds(Goal).

goal_transport(Top, entity_placed_at_location(Entity, Location), Transport) :- !,
    entity_type(Entity, Type),
    Transport = transport(Top, Entity, Location, Type).
goal_transport(Top, Goal, Transport) :-
    callable(Goal),
    clause(plans:plan(Goal, Slots), true),
    get_dict(subgoals, Slots, Body0),
    transport_shaped(Body0),
    \+ get_dict(prepare, Slots, [_|_]),
    \+ get_dict(cleanup, Slots, [_|_]),
    !,
    catch(plan_expansion(Goal, Slots, with_failure_handling(seq([Body]), _)),
          plan_failure(_, _), fail),
    first_transport_goal(Body, Sub),
    goal_transport(Top, Sub, Transport).

transport_shaped(Body) :-
    nonvar(Body),
    (   Body = achieve(G)
    ->  nonvar(G), G = entity_placed_at_location(_, _)
    ;   Body = try_in_order([First|_])
    ->  transport_shaped(First)
    ).

first_transport_goal(achieve(G), G).
first_transport_goal(try_in_order([First|_]), G) :-
    first_transport_goal(First, G).

entity_type(some(entity, Props), Type) :- !,
    is_list(Props),
    memberchk(type(Type), Props),
    atom(Type).
entity_type(Id, Type) :-
    atom(Id),
    (   designator_reference(Id, Object)
    ->  object_type(Object, Type)
    ;   designator_description(Id, Description),
        entity_type(Description, Type)
    ).

%!  transport_type(+Transport, -Type) is det.
%
%   The class of the entity carried.

transport_type(transport(_, _, _, Type), Type).

%!  transport_places(+Transport, -Places) is det.
%
%   Where the entity is believed to be, where it refers to a believed object; else the
%   places where things of its class are usually kept, in the semantic map's order.

transport_places(transport(_, Entity, _, Type), Places) :-
    (   atom(Entity),
        designator_reference(Entity, Object),
        object_location(Object, Where),
        Where =.. [_, Place]
    ->  Places = [Place]
    ;   findall(P, storage_place(Type, P), Places)
    ).

%!  step_places(+Step, -Places) is semidet.
%
%   The places the entities a step carries come from: those of a transport step, or
%   those of the steps a rewritten part falls back to (try_in_order/1 whose last
%   alternative is a sequence of transport steps).

step_places(Step, Places) :-
    transport_step(Step, T), !,
    transport_places(T, Places).
step_places(try_in_order(Alternatives), Places) :-
    last(Alternatives, seq(Steps)),
    findall(P, ( member(S, Steps), transport_step(S, T), transport_places(T, Ps), member(P, Ps) ),
            Places0),
    Places0 \== [],
    sort(Places0, Places).

%!  closing_step(?Step) is semidet.
%
%   Step closes the containers left open (the paper's stable end state).

closing_step(achieve(deferred_containers_closed)).
