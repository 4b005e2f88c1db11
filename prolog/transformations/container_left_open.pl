:- module(transformation_container_left_open, []).
:- use_module(library(lists), [append/3, member/2]).
:- use_module(library(apply), [maplist/3]).
:- use_module(transport, [step_places/2, closing_step/1]).
:- use_module('../heuristics', [container_part/2]).

/** <module> Container left open: one opening serves every item taken from it in a row

Two ways, both over the parts of a sequence that take several things from where they
are kept and end by closing the containers left open (the trips of the both-hands
rule):

    * within such a part, the closing of the cupboards and drawers the things come
      from is left to its end from the start (`tell(closing_deferred(C))`), so that
      taking the first thing does not close what the second is taken from, even with
      a hand free to close it;
    * such a part followed by a step that takes things from the same places leaves
      them open: the step after it finds the cupboard or drawer open, and the last
      part of the row closes it.

So the stable end state of the paper still holds at the end.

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
    maplist(opened_once, Steps0, Steps1),
    left_open(Steps1, Steps),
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

%   opened_once(+Part0, -Part): a part that takes things from containers and closes
%   them at its end defers their closing from its start.
opened_once(Part0, Part) :-
    Part0 = try_in_order([seq(Steps0)|Alternatives]),
    closing_at_end(Part0, _),
    step_places(Part0, Places),
    findall(tell(closing_deferred(C)),
            ( member(C, Places), container_part(C, _),
              \+ memberchk(tell(closing_deferred(C)), Steps0) ),
            Tells),
    Tells \== [],
    !,
    append(Tells, Steps0, Steps),
    Part = try_in_order([seq(Steps)|Alternatives]).
opened_once(Part, Part).

%   closing_at_end(+Part0, -Part): Part0 is a try_in_order/1 whose first alternative
%   closes the containers last; Part the same without that closing.
closing_at_end(try_in_order([seq(Steps0)|Alternatives]), try_in_order([seq(Steps)|Alternatives])) :-
    append(Steps, [Closing], Steps0),
    closing_step(Closing).
