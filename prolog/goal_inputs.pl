:- module(goal_inputs,
          [ goal_inputs_check/1,        % +Goal
            input_kind/2                % ?InputName, ?Kind
          ]).
:- use_module(library(error), [must_be/2]).
:- use_module(library(lists), [member/2]).
:- use_module(library(apply), [maplist/2]).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module(ontology, [class/1]).
:- use_module(semantic_map, [person/1, seat/3]).

/** <module> The inputs a goal is commissioned with, checked before anything runs

A plan names its inputs (`inputs: [persons-Persons]`); an input's name says what kind of
value it takes (input_kind/2).  A goal whose arguments do not fit is refused with an
error that names the goal, the input and what was expected, so that no goal "succeeds"
by doing nothing with a malformed argument.

    ?- catch(goal_inputs_check(set_the_table(alice)), E, true).
    E = error(domain_error(goal_input(set_the_table, persons, 'a list of persons'), alice), _).
*/

%!  input_kind(?InputName, ?Kind) is nondet.
%
%   The kind of value an input of that name takes (multifile: a new plan may name new
%   inputs).  Inputs of other names are not checked.

:- multifile input_kind/2.
input_kind(persons, persons).
input_kind(person, person).
input_kind(entity, designator(entity)).
input_kind(location, designator(location)).
input_kind(type, class).

%!  goal_inputs_check(+Goal) is det.
%
%   Goal's arguments fit the inputs of a plan for it.
%
%   @error domain_error(goal_input(Name, Input, Expected), Value) for an argument that
%          does not fit.

goal_inputs_check(Goal) :-
    must_be(callable, Goal),
    functor(Goal, Name, _),
    (   clause(plans:plan(Goal, Slots), true),
        get_dict(inputs, Slots, Inputs)
    ->  maplist(input_fits(Name), Inputs)
    ;   true
    ).

input_fits(Name, Input-Value) :-
    (   input_kind(Input, Kind),
        \+ kind_fits(Kind, Value)
    ->  kind_text(Kind, Text),
        throw(error(domain_error(goal_input(Name, Input, Text), Value), _))
    ;   true
    ).

kind_fits(_, Value) :-
    var(Value),                      % left open: the plan binds it
    !.
kind_fits(persons, Value) :-
    is_list(Value),
    Value \== [],
    maplist(person, Value),
    sort(Value, Unique),
    length(Unique, N),
    length(Value, N),
    aggregate_all(count, seat(_, _, _), Seats),
    N =< Seats.
kind_fits(person, Value) :-
    atom(Value),
    person(Value).
kind_fits(designator(Kind), Value) :-
    (   atom(Value)
    ->  true
    ;   compound(Value),
        Value = some(Kind, Props),
        is_list(Props)
    ).
kind_fits(class, Value) :-
    atom(Value),
    class(Value).

kind_text(persons, 'a list of known persons, each once, no more than the seats') :- !.
kind_text(person, 'a known person') :- !.
kind_text(designator(Kind), Text) :- !,
    format(atom(Text), 'a designator some(~w, [...]) or a name', [Kind]).
kind_text(class, 'a class of the ontology') :- !.
kind_text(Kind, Kind).

:- multifile prolog:error_message//1.
prolog:error_message(domain_error(goal_input(Goal, Input, Expected), Value)) -->
    [ 'goal ~w: input ~w must be ~w, got ~q'-[Goal, Input, Expected, Value] ].
