:- module(transformation_container_left_open, []).
:- use_module(library(lists), [append/3, member/2]).
:- use_module(transport, [step_places/2, closing_step/1]).

/** <module> Container left open: one opening serves every item taken from it in a row

A part of a sequence that ends by closing the containers left open (a trip of the
both-hands rule), followed by a step that takes things from the same places, leaves
them open: the step after it finds the cupboard or drawer open, and the last part of
the row closes it, so that the stable end state of the paper still holds at the end.

    ?- plan_transformation(container_left_open,
           seq([ try_in_order([seq([S1, S2, achieve(deferred_containers_closed)]), seq([S1, S2])]),
                 try_in_order([seq([S3, S4, achieve(deferred_containers_closed)]), seq([S3, S4])]) ]), P)
    % with S1 ... S4 the steps of the covers of alice and bob, plates and cups:
    P = seq([ try_in_order([seq([S1, S2]), seq([S1, S2])]),
              try_in_order([seq([S3, S4, achieve(deferred_containers_closed)]), seq([S3, S4])]) ]).
*/

:- multifile transformations:plan_transformation/3,
             transformations:transformation/2,
             transformations:default_transformation/1,
             transformations:transformation_example/2.

transformations:transformation(container_left_open,
    "One opening of a cupboard or drawer serves the items taken from it in a row; closed once after the last.").
transformations:default_transformation(container_left_open).

transformations:plan_transformation(container_left_open, seq(Steps0), seq(Steps)) :-
    left_open(Steps0, Steps),
    Steps \== Steps0.

transformations:transformation_example(container_left_open,
    seq([ try_in_order([ seq([ achieve(cover_placed(alice, plate)),
                               achieve(deferred_containers_closed) ]),
                         seq([achieve(cover_placed(alice, plate))]) ]),
          achieve(cover_placed(bob, plate)) ])).

left_open([Part0, Next|Rest], [Part|Steps]) :-
    closing_at_end(Part0, Part),
    step_places(Part0, Places0),
    step_places(Next, Places),
    member(P, Places0),
    memberchk(P, Places),
    !,
    left_open([Next|Rest], Steps).
left_open([S|Rest], [S|Steps]) :- !,
    left_open(Rest, Steps).
left_open([], []).

%   closing_at_end(+Part0, -Part): Part0 is a try_in_order/1 whose first alternative
%   closes the containers last; Part the same without that closing.
closing_at_end(try_in_order([seq(Steps0)|Alternatives]), try_in_order([seq(Steps)|Alternatives])) :-
    append(Steps, [Closing], Steps0),
    closing_step(Closing).
