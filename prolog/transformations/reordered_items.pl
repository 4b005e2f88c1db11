:- module(transformation_reordered_items, []).
:- use_module(library(lists), [nth1/3, member/2]).
:- use_module(library(pairs), [pairs_values/2]).
:- use_module(transport, [transport_step/2, transport_places/2]).

/** <module> Reordered items: the things of several covers grouped by where they are kept

A run of transport steps in a sequence is put in the order of where their entities are
kept (the first place of each group as the run first names it), and within a group of
where they go, so that the trips that follow from one place to one destination stand
next to each other and the rules after this one can combine them.  The order of a
run carries no meaning when no step's destination is an entity that another step
carries.

    ?- plan_transformation(reordered_items,
           seq([ achieve(cover_placed(alice, plate)), achieve(cover_placed(alice, fork)),
                 achieve(cover_placed(bob, plate)), achieve(cover_placed(bob, fork)) ]), P).
    P = seq([ achieve(cover_placed(alice, plate)), achieve(cover_placed(bob, plate)),
              achieve(cover_placed(alice, fork)), achieve(cover_placed(bob, fork)) ]).
*/

:- multifile transformations:plan_transformation/3,
             transformations:transformation/2,
             transformations:default_transformation/1,
             transformations:transformation_example/2.

transformations:transformation(reordered_items,
    "The items of several covers grouped by where they are kept and where they go.").
transformations:default_transformation(reordered_items).

transformations:plan_transformation(reordered_items, seq(Steps0), seq(Steps)) :-
    runs_reordered(Steps0, Steps),
    Steps \== Steps0.

transformations:transformation_example(reordered_items,
    seq([ achieve(cover_placed(alice, plate)), achieve(cover_placed(alice, fork)),
          achieve(cover_placed(bob, plate)), achieve(cover_placed(bob, fork)) ])).

%   runs_reordered(+Steps0, -Steps): each maximal run of transport steps reordered.
runs_reordered([], []).
runs_reordered([S|Ss], Steps) :-
    transport_run([S|Ss], Run, Rest),
    Run = [_, _|_],
    !,
    run_reordered(Run, Reordered),
    runs_reordered(Rest, Steps1),
    append_steps(Reordered, Steps1, Steps).
runs_reordered([S|Ss], [S|Steps]) :-
    runs_reordered(Ss, Steps).

append_steps([], L, L).
append_steps([X|Xs], L, [X|Ys]) :- append_steps(Xs, L, Ys).

transport_run([S|Ss], [S-T|Run], Rest) :-
    transport_step(S, T), !,
    transport_run(Ss, Run, Rest).
transport_run(Rest, [], Rest).

%   run_reordered(+StepTransports, -Steps): the steps by the rank of their places and
%   then of their destination, each in the order the run first names it; keysort is
%   stable, so steps alike keep their order.
run_reordered(Run, Steps) :-
    independent(Run),
    findall(Places-Dest,
            ( member(_-T, Run), transport_places(T, Places0), sort(Places0, Places),
              T = transport(_, _, Dest, _) ),
            Keys),
    findall(Rank-Step,
            ( nth1(I, Run, Step-_),
              nth1(I, Keys, Places-Dest),
              place_rank(Keys, Places, PI),
              destination_rank(Keys, Places, Dest, DI),
              Rank = PI-DI-I ),
            Ranked),
    keysort(Ranked, Sorted),
    pairs_values(Sorted, Steps).

place_rank(Keys, Places, Rank) :-
    once(( nth1(Rank, Keys, P-_), P =@= Places )).

destination_rank(Keys, Places, Dest, Rank) :-
    once(( nth1(Rank, Keys, P-D), P =@= Places, D =@= Dest )).

%   No step puts its entity on or in an entity another step carries.
independent(Run) :-
    \+ ( member(_-transport(_, _, Dest, _), Run),
         member(_-transport(_, Entity, _, _), Run),
         sub_term(Sub, Dest), Sub == Entity ).
