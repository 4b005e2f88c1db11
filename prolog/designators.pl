:- module(designators,
          [ designator_solution/2,      % +Designator, -Solution
            designator_next_solution/3, % +Designator, +Tried, -Solution
            designator_solutions/3,     % +Designator, +Max, -Solutions
            designator_check/1,         % +Designator
            designator_create/2,        % +Description, -Id
            designator_description/2,   % ?Id, ?Description
            designator_current/2,       % +Id, -Newest
            designator_bind/2,          % +Id, +Object
            designator_extend/3,        % +Id, +MoreProperties, -NewId
            designator_reference/2,     % +Id, -Object
            designator_invalidate/1,    % +Id
            designator_validity/1,      % -Seconds
            designator_set_validity/1,  % +Seconds
            designators_reset/0,
            kb_query_designator/2,      % +Text, -Solutions
            kb_query_designator/3,      % +Text, +Max, -Solutions
            kb_designator_create/2      % +Text, -Id
          ]).
:- use_module(library(error), [must_be/2, domain_error/2, existence_error/2,
                               instantiation_error/1]).
:- use_module(library(lists), [member/2, append/3]).
:- use_module(library(apply), [maplist/2, maplist/3, exclude/3]).
:- use_module(library(solution_sequences), [limit/2]).
:- use_module(ontology, [class/1, functional_aspect/1, property_key/1, status_value/1]).
:- use_module(beliefs, [belief_now/1, object_seen_at/2, object_moved_at/2,
                        must_be_object/1, hand/1, hand_holding/2]).
:- use_module(designators/entities, [entity_solution/2, entity_satisfies/2]).
:- reexport(designators/entities, [entity_last_seen/2]).
:- use_module(designators/locations, [location_solution/2]).
:- reexport(designators/locations, [location_distance/3, cover_layout/3, cover_location/3]).
:- use_module(designators/hands, [hand_solution/2]).
:- use_module(designators/trajectories, [trajectory_solution/2]).

/** <module> Designators: functional descriptions of objects, places, hands, trajectories

A designator is `some(Kind, Properties)` (Kind: entity, location, hand, trajectory), or
the id of one made by designator_create/2.  designator_solution/2 turns it into values,
best first: entities into object (or furniture) names, most recently perceived first
(closest first with `near/1`); locations into `[X, Y, Z]` points on a surface, cheapest
first (`standing_for/1` gives base poses `[X, Y, Yaw]`); hands into `left`, `right` or
`both`; trajectories into dicts.  Arguments that name entities may themselves be
designators.  The properties of each kind are described in the modules under
designators/ and in docs/kb.md.

A designator keeps its identity: designator_bind/2 records what it refers to,
designator_extend/3 makes a more specific designator equated with it (the newest is
used from then on), designator_reference/2 gives a reference only while it is valid.

    ?- designator_solution(some(entity, [type(cup), status(clean)]), Cup).
    Cup = cup_2 ;
    Cup = cup_1.

    ?- designator_solution(some(hand, [hand_free, gripable_with(cup_2)]), H).
    H = right ;
    H = left.
*/

:- dynamic
    desig_/2,                       % Id, Description
    successor_/2,                   % Old, New
    ref_/3,                         % Id, Object, Time
    validity_/1.

validity_default(30.0).

%!  designator_solution(+Designator, -Solution) is nondet.
%
%   Solution is a value described by Designator, best first.  For a designator id, its
%   newest equated designator is used, and a valid reference (designator_reference/2)
%   comes first.  Entity solutions are atoms, location solutions `[X, Y, Z]` lists
%   (base poses `[X, Y, Yaw]` for `standing_for/1`), hand solutions
%   `left | right | both`, trajectory solutions dicts.
%
%   @error instantiation_error if Designator or a property is unbound.
%   @error domain_error(designator_kind, K) for an unknown kind.
%   @error type_error(list, P) if the properties are not a list.
%   @error domain_error(designator_property, P) for a property unknown to the kind or
%          of the wrong arity; domain_error(class, C), domain_error(functional_aspect,
%          A), domain_error(object_status, S) for unknown values.
%   @error existence_error(designator, Id), existence_error(object, O),
%          existence_error(furniture, F), existence_error(person, P) for unknown names.
%   @error plan_failure(location_occupied, Context) when a location designator finds
%          its place with no free spot left.

designator_solution(Designator, Solution) :-
    designator_check(Designator),
    (   atom(Designator)
    ->  designator_current(Designator, Id),
        desig_(Id, Description),
        (   Description = some(entity, _),
            designator_reference(Id, Ref)
        ->  (   Solution = Ref
            ;   description_solution(Description, Solution),
                Solution \== Ref
            )
        ;   description_solution(Description, Solution)
        )
    ;   description_solution(Designator, Solution)
    ).

description_solution(some(entity, Props), S) :-
    entity_solution(Props, S).
description_solution(some(location, Props), S) :-
    location_solution(Props, S).
description_solution(some(hand, Props), S) :-
    hand_solution(Props, S).
description_solution(some(trajectory, Props), S) :-
    trajectory_solution(Props, S).

%!  designator_next_solution(+Designator, +Tried, -Solution) is semidet.
%
%   Solution is the best solution of Designator not in Tried.  A location counts as
%   tried when it is within 5 cm of a tried one, so that the next location really is
%   somewhere else.  Needs no open query: ask again with the solutions tried so far.
%
%   @error as designator_solution/2; type_error(list, Tried).

designator_next_solution(Designator, Tried, Solution) :-
    must_be(list, Tried),
    designator_solution(Designator, Solution),
    \+ ( member(T, Tried),
         same_solution(T, Solution)
       ),
    !.

same_solution(A, B) :-
    (   A == B
    ->  true
    ;   is_list(A),
        is_list(B),
        location_distance(A, B, D),
        D < 0.05
    ).

%!  designator_solutions(+Designator, +Max, -Solutions) is det.
%
%   Solutions are the first Max solutions of Designator, best first.
%
%   @error as designator_solution/2; type_error(nonneg, Max).

designator_solutions(Designator, Max, Solutions) :-
    must_be(nonneg, Max),
    findall(S, limit(Max, designator_solution(Designator, S)), Solutions).
:- det(designator_solutions/3).

% ---------------------------------------------------------------- checking

%!  designator_check(+Designator) is det.
%
%   Designator is well formed: a known designator id, or `some(Kind, Properties)` with
%   every property known to Kind, with its arity, and with known values.
%
%   @error as designator_solution/2.

designator_check(Designator) :-
    (   var(Designator)
    ->  instantiation_error(Designator)
    ;   atom(Designator)
    ->  (   desig_(Designator, _)
        ->  true
        ;   existence_error(designator, Designator)
        )
    ;   Designator = some(Kind, Props)
    ->  must_be(atom, Kind),
        (   kind(Kind)
        ->  true
        ;   domain_error(designator_kind, Kind)
        ),
        must_be(list, Props),
        maplist(check_property(Kind), Props)
    ;   domain_error(designator, Designator)
    ).
:- det(designator_check/1).

kind(entity).
kind(location).
kind(hand).
kind(trajectory).

:- discontiguous property/3, property_spec/5.
% property(Kind, Template, ArgumentChecks), also compiled into property_spec/5 facts
% indexed on the property's name, so that checking a designator costs one indexed
% lookup per property.
term_expansion(property(Kind, Template, Checks),
               [ property(Kind, Template, Checks),
                 property_spec(Name, Arity, Kind, Template, Checks)
               ]) :-
    functor(Template, Name, Arity).

property(entity, type(C), [class(C)]).
property(entity, status(S), [status(S)]).
property(entity, colour(_), []).
property(entity, material(_), []).
property(entity, property(K, _), [key(K)]).
property(entity, can(A), [aspect(A)]).
property(entity, on(F), [place(F)]).
property(entity, in(C), [place(C)]).
property(entity, in_hand(H), [hand(H)]).
property(entity, near(P), [point(P)]).
property(entity, name(O), [atom(O)]).
property(entity, matches(preferred_entities(P)), [atom(P)]).
property(entity, preferred_by(P), [atom(P)]).
property(entity, fits_preferences_of(P), [atom(P)]).
property(entity, in_cover_of_other(P), [atom(P)]).
property(entity, not(P), [negated(entity, P)]).
property(location, on(S), [place(S)]).
property(location, in(C), [place(C)]).
property(location, at(preferred_seating_location(P, T)), [atom(P), atom(T)]).
property(location, at(Seat), [atom(Seat)]).
property(location, matches(entity_cover_location(E)), [entity(E)]).   % or a class
property(location, for(E), [entity(E)]).
property(location, clear_by(D), [distance(D)]).
property(location, near(P), [point(P)]).
property(location, standing_for(T), [point(T)]).
property(location, reachable_with(H), [hand_arg(H)]).
property(location, visible, []).
property(location, in_a_cover, []).
property(location, unreached, []).
property(location, not(P), [negated(location, P)]).
property(hand, hand_free, []).
property(hand, gripable_with(E), [entity(E)]).
property(hand, holding(E), [entity(E)]).
property(hand, not(P), [negated(hand, P)]).
property(trajectory, gripable_at(E), [entity(E)]).
property(trajectory, reachable_with(H), [hand_arg(H)]).
property(trajectory, collision_free, []).
property(trajectory, grasp(G), [grasp(G)]).

check_property(Kind, Prop) :-
    (   var(Prop)
    ->  instantiation_error(Prop)
    ;   true
    ),
    functor(Prop, Name, Arity),
    (   property_spec(Name, Arity, Kind, Template, Checks),
        subsumes_term(Template, Prop)
    ->  Template = Prop,
        maplist(check_argument(Prop), Checks)
    ;   domain_error(designator_property, Prop)
    ).

check_argument(Prop, negated(Kind, Negated)) :-
    !,
    check_value(negated(Kind, Negated), Prop).
check_argument(Prop, Check) :-
    arg(1, Check, Value),
    (   var(Value)
    ->  true                            % bound when the designator is resolved
    ;   check_value(Check, Prop)
    ).

check_value(class(C), _) :-
    must_be(atom, C),
    (   class(C) -> true ; domain_error(class, C) ).
check_value(status(S), _) :-
    (   status_value(S) -> true ; domain_error(object_status, S) ).
check_value(key(K), _) :-
    (   property_key(K) -> true ; domain_error(property_key, K) ).
check_value(aspect(A), _) :-
    (   functional_aspect(A) -> true ; domain_error(functional_aspect, A) ).
check_value(place(P), Prop) :-
    check_nested(P, Prop).
check_value(point(P), Prop) :-
    (   is_list(P)
    ->  (   maplist(number, P), length(P, N), N >= 2, N =< 4
        ->  true
        ;   domain_error(point, P)
        )
    ;   check_nested(P, Prop)
    ).
check_value(entity(E), Prop) :-
    check_nested(E, Prop).
check_value(atom(A), _) :-
    must_be(atom, A).
check_value(distance(D), _) :-
    (   number(D), D >= 0 -> true ; domain_error(non_negative_distance, D) ).
check_value(hand(H), _) :-
    (   hand(H) -> true ; domain_error(hand, H) ).
check_value(hand_arg(H), Prop) :-
    (   atom(H), memberchk(H, [left, right, both])
    ->  true
    ;   compound(H)
    ->  check_nested(H, Prop)
    ;   atom(H), desig_(H, _)
    ->  true
    ;   domain_error(hand, H)
    ).
check_value(grasp(G), _) :-
    (   memberchk(G, [top, side]) -> true ; domain_error(grasp, G) ).
check_value(negated(Kind, P), _) :-
    (   Kind == hand, atom(P), memberchk(P, [left, right, both])
    ->  true
    ;   check_property(Kind, P)
    ).

% An argument that is a designator is checked as one; names are checked when the
% designator is resolved (an object may be perceived after the designator was made).
check_nested(Arg, _) :-
    (   compound(Arg), Arg = some(_, _)
    ->  designator_check(Arg)
    ;   atom(Arg)
    ->  true
    ;   domain_error(designator_argument, Arg)
    ).

% ---------------------------------------------------------------- identity

%!  designator_create(+Description, -Id) is det.
%
%   Id (an atom `desig_N`) names a new designator for Description.
%
%   @error as designator_check/1.

designator_create(Description, Id) :-
    (   atom(Description)
    ->  domain_error(designator_description, Description)
    ;   designator_check(Description)
    ),
    new_id(Id),
    assertz(desig_(Id, Description)).
:- det(designator_create/2).

new_id(Id) :-
    flag(designator_id, N, N + 1),
    N1 is N + 1,
    atom_concat(desig_, N1, Id).

%!  designator_description(?Id, ?Description) is nondet.
%
%   Id was made for Description (by designator_create/2 or designator_extend/3).

designator_description(Id, Description) :-
    desig_(Id, Description).

%!  designator_current(+Id, -Newest) is det.
%
%   Newest is the most recent designator equated with Id by designator_extend/3
%   (Id itself if it was never extended).
%
%   @error existence_error(designator, Id).

designator_current(Id, Newest) :-
    must_be_designator(Id),
    newest(Id, Newest).
:- det(designator_current/2).

newest(Id, Newest) :-
    (   successor_(Id, Next)
    ->  newest(Next, Newest)
    ;   Newest = Id
    ).

must_be_designator(Id) :-
    must_be(atom, Id),
    (   desig_(Id, _)
    ->  true
    ;   existence_error(designator, Id)
    ).

%!  designator_bind(+Id, +Object) is det.
%
%   Record that the entity designator Id (its newest version) refers to Object, as of
%   now (belief_now/1).
%
%   @error existence_error(designator, Id); existence_error(object, Object);
%          domain_error(entity_designator, Id) if Id is not an entity designator.

designator_bind(Id0, Object) :-
    designator_current(Id0, Id),
    (   desig_(Id, some(entity, _))
    ->  true
    ;   domain_error(entity_designator, Id0)
    ),
    must_be_object(Object),
    belief_now(Now),
    retractall(ref_(Id, _, _)),
    assertz(ref_(Id, Object, Now)).
:- det(designator_bind/2).

%!  designator_extend(+Id, +MoreProperties, -NewId) is det.
%
%   NewId is a new designator with Id's properties and MoreProperties, equated with Id:
%   from now on Id resolves through NewId.  A reference of Id is kept if its object
%   satisfies the new properties.  When Id (as it resolves now) has every one of
%   MoreProperties already, NewId is that designator and nothing is made.  A property
%   that can hold once only (a location `for/1` one thing) replaces Id's own: one
%   location designator serves one put-down after another.
%
%   @error existence_error(designator, Id); type_error(list, MoreProperties);
%          as designator_check/1 for the new properties.

designator_extend(Id0, More, NewId) :-
    designator_current(Id0, Id),
    must_be(list, More),
    desig_(Id, some(Kind, Props)),
    findall(P, ( member(P, More), \+ memberchk(P, Props) ), Added),
    (   Added == []
    ->  NewId = Id
    ;   exclude(replaced_by(Added), Props, Kept),
        extended(Id, Kind, Kept, Added, NewId)
    ).
:- det(designator_extend/3).

% Single-valued properties: a new value replaces the old one.
single_valued(for(_)).

replaced_by(Added, P) :-
    single_valued(P),
    functor(P, Name, Arity),
    functor(Q, Name, Arity),
    memberchk(Q, Added).

extended(Id, Kind, Props, More, NewId) :-
    append(Props, More, NewProps),
    designator_create(some(Kind, NewProps), NewId),
    assertz(successor_(Id, NewId)),
    (   ref_(Id, Object, Time),
        Kind == entity,
        entity_satisfies(Object, NewProps)
    ->  assertz(ref_(NewId, Object, Time))
    ;   true
    ).

%!  designator_reference(+Id, -Object) is semidet.
%
%   Object is what entity designator Id (or a designator it was extended from) was
%   bound to, if the reference is still valid: the object was not said to have moved
%   (object_moved/1) since the binding, and either a hand holds it (then the binding
%   is renewed: a thing carried for longer than the window is still known where the
%   hand lets go of it), or the binding is younger than the validity window, or,
%   checked again, the object was perceived within the window and still satisfies the
%   description (then the binding is renewed).  An invalid reference is dropped.
%
%   @error existence_error(designator, Id).

designator_reference(Id0, Object) :-
    designator_current(Id0, Id),
    chain_reference(Id, Holder, Object, Bound),
    (   valid_reference(Id, Object, Bound)
    ->  true
    ;   retractall(ref_(Holder, Object, Bound)),
        fail
    ).

chain_reference(Id, Id, Object, Bound) :-
    ref_(Id, Object, Bound),
    !.
chain_reference(Id, Holder, Object, Bound) :-
    successor_(Older, Id),
    chain_reference(Older, Holder, Object, Bound).

valid_reference(Id, Object, Bound) :-
    catch(must_be_object(Object), error(existence_error(object, _), _), fail),
    \+ ( object_moved_at(Object, Moved), Moved >= Bound ),
    belief_now(Now),
    designator_validity(Window),
    desig_(Id, some(entity, Props)),
    (   hand_holding(_, Object)      % the robot knows where, now: renewed, so that it
    ->  entity_satisfies(Object, Props),  % holds for a while after the hand lets go
        renewed(Id, Object, Bound, Now)
    ;   Now - Bound =< Window
    ->  entity_satisfies(Object, Props)
    ;   object_seen_at(Object, Seen),
        Now - Seen =< Window,
        entity_satisfies(Object, Props),
        renewed(Id, Object, Bound, Now)
    ).

% The binding of Id to Object, made at Bound, is made again Now.
renewed(_, _, Bound, Now) :-
    Now =< Bound,
    !.
renewed(Id, Object, Bound, Now) :-
    retractall(ref_(_, Object, Bound)),
    assertz(ref_(Id, Object, Now)).

%!  designator_invalidate(+Id) is det.
%
%   Drop every reference of Id and of the designators equated with it.
%
%   @error existence_error(designator, Id).

designator_invalidate(Id0) :-
    designator_current(Id0, Id),
    forall(chain_member(Id, Member), retractall(ref_(Member, _, _))).
:- det(designator_invalidate/1).

chain_member(Id, Id).
chain_member(Id, Member) :-
    successor_(Older, Id),
    chain_member(Older, Member).

%!  designator_validity(-Seconds) is det.
%!  designator_set_validity(+Seconds) is det.
%
%   How long a reference is trusted without being checked again (default 30 s).
%
%   @error type_error(number, Seconds).

designator_validity(Seconds) :-
    (   validity_(S)
    ->  Seconds = S
    ;   validity_default(Seconds)
    ).
:- det(designator_validity/1).

designator_set_validity(Seconds) :-
    must_be(number, Seconds),
    retractall(validity_(_)),
    assertz(validity_(Seconds)).
:- det(designator_set_validity/1).

%!  designators_reset is det.
%
%   Forget every designator, equation and reference.

designators_reset :-
    retractall(desig_(_, _)),
    retractall(successor_(_, _)),
    retractall(ref_(_, _, _)),
    retractall(validity_(_)),
    flag(designator_id, _, 0).
:- det(designators_reset/0).

% ---------------------------------------------------------------- janus entry points

%!  kb_query_designator(+Text, -Solutions) is det.
%!  kb_query_designator(+Text, +Max, -Solutions) is det.
%
%   Solutions are the first Max (default 10) solutions of the designator written in
%   Text (a string or atom, e.g. `"some(entity, [type(cup)])"`, or a designator id),
%   as values janus hands to Python: atoms, numbers, lists, and dicts whose booleans
%   are `@true`/`@false`.
%
%   @error syntax_error(_) if Text does not parse; as designator_solution/2.

kb_query_designator(Text, Solutions) :-
    kb_query_designator(Text, 10, Solutions).
:- det(kb_query_designator/2).

kb_query_designator(Text, Max, Solutions) :-
    text_designator(Text, Designator),
    designator_solutions(Designator, Max, Solutions0),
    maplist(python_value, Solutions0, Solutions).
:- det(kb_query_designator/3).

%!  kb_designator_create(+Text, -Id) is det.
%
%   Id names a new designator for the description written in Text.
%
%   @error syntax_error(_) if Text does not parse; as designator_create/2.

kb_designator_create(Text, Id) :-
    text_designator(Text, Description),
    designator_create(Description, Id).
:- det(kb_designator_create/2).

text_designator(Text, Designator) :-
    must_be(text, Text),
    term_string(Designator, Text).

python_value(Value, Python) :-
    (   is_dict(Value)
    ->  dict_pairs(Value, Tag, Pairs0),
        maplist([K-V0, K-V]>>python_value(V0, V), Pairs0, Pairs),
        dict_pairs(Python, Tag, Pairs)
    ;   Value == true
    ->  Python = @(true)
    ;   Value == false
    ->  Python = @(false)
    ;   is_list(Value)
    ->  maplist(python_value, Value, Python)
    ;   Python = Value
    ).
