:- module(transformation_both_hands, []).
:- use_module(library(lists), [append/3]).
:- use_module('../ontology', [class_property/3]).
:- use_module('../beliefs', [hand_free/1]).
:- use_module(transport, [transport_step/2]).
:- use_module('../transformations', [designator_for_rewrite/2]).

/** <module> Both hands: two things carried in one trip, one in each hand

Two transport steps next to each other in a sequence, each of a thing that one hand
can grip, while both hands are free, become one trip: find and pick up the first with
the left hand, the second with the right, put down the first and then the second.
While the right hand fetches the second thing, the left hand's grip is watched: a first
thing that slips meanwhile ends the trip at once (entity_lost), and the steps' own plans
take over.
A thing the trip found at its start may have been seen only before its drawer was
pulled out: where picking it up finds it gone (object_not_found), the trip looks again,
once.  The
goals of the two steps follow, so that what the trip left undone (a thing not where it
should be) is done their own way; the closing of the containers left open ends the
trip (the paper's stable end state).  Where the trip fails after the recovery of its
own goals (the second hand cannot grip), the two steps run as they were, for what is
left: what they find in a hand already they carry on with.

    ?- plan_transformation(both_hands,
           seq([achieve(cover_placed(alice, plate)), achieve(cover_placed(alice, cup))]), P).
    P = seq([ try_in_order([ seq([ achieve(entity_perceived(D1)),
                                   with_failure_handling(achieve(entity_picked_up(D1, left)),
                                                         recovering(...)),
                                   monitor(not(touching(left)), entity_lost,
                                       seq([ achieve(entity_perceived(D2)),
                                             with_failure_handling(
                                                 achieve(entity_picked_up(D2, right)),
                                                 recovering(...)) ])),
                                   achieve(entity_put_down(D1, L1, left)),
                                   achieve(entity_put_down(D2, L2, right)),
                                   achieve(cover_placed(alice, plate)),
                                   achieve(cover_placed(alice, cup)),
                                   achieve(deferred_containers_closed) ]),
                             seq([ achieve(cover_placed(alice, plate)),
                                   achieve(cover_placed(alice, cup)) ]) ]) ]).
*/

:- multifile transformations:plan_transformation/3,
             transformations:transformation/2,
             transformations:default_transformation/1,
             transformations:transformation_example/2.

transformations:transformation(both_hands,
    "Two things carried in one trip, one in each hand, where each needs one hand only.").
transformations:default_transformation(both_hands).

transformations:plan_transformation(both_hands, seq(Steps0), seq(Steps)) :-
    hand_free(left),
    hand_free(right),
    paired(Steps0, Steps),
    Steps \== Steps0.

transformations:transformation_example(both_hands,
    seq([achieve(cover_placed(alice, plate)), achieve(cover_placed(alice, cup))])).

paired([A, B|Rest], [Trip|Steps]) :-
    one_hand_transport(A, TA),
    one_hand_transport(B, TB),
    TA = transport(_, EA, _, _),
    TB = transport(_, EB, _, _),
    EA \=@= EB,
    !,
    trip(A-TA, B-TB, Trip),
    paired(Rest, Steps).
paired([S|Rest], [S|Steps]) :- !,
    paired(Rest, Steps).
paired([], []).

one_hand_transport(Step, T) :-
    transport_step(Step, T),
    T = transport(_, _, _, Type),
    class_property(Type, hands, one).

trip(A-transport(_, EA0, LA0, _), B-transport(_, EB0, LB0, _), Trip) :-
    maplist_ids([EA0, LA0, EB0, LB0], [EA, LA, EB, LB]),
    picked(EA, left, PickA),
    picked(EB, right, PickB),
    append([ achieve(entity_perceived(EA)),
             PickA,
             monitor(not(touching(left)), entity_lost,
                     seq([achieve(entity_perceived(EB)), PickB])),
             achieve(entity_put_down(EA, LA, left)),
             achieve(entity_put_down(EB, LB, right)) ],
           [A, B, achieve(deferred_containers_closed)],
           OneTrip),
    Trip = try_in_order([seq(OneTrip), seq([A, B])]).

%   picked(+Entity, +Hand, -Step): pick up the entity with the hand; where the entity
%   the trip found at its start (perhaps only in the beliefs, before its drawer was
%   pulled out) is no longer where it was believed, look again, once.
picked(Entity, Hand,
       with_failure_handling(achieve(entity_picked_up(Entity, Hand)),
                             recovering(entity_picked_up(Entity, Hand),
                                        [ recovery(object_not_found, 1,
                                                   retry(seq([ tell(object_moved(Entity)),
                                                               achieve(entity_perceived(Entity)) ]))) ]))).

maplist_ids([], []).
maplist_ids([D|Ds], [I|Is]) :-
    designator_for_rewrite(D, I),
    maplist_ids(Ds, Is).
