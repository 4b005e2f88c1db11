:- module(activities, []).

/** <module> Activities: the goals a user commissions

    ?- subgoal_of(set_the_table, S).
    S = cover_placed.
*/

:- multifile plans:plan/2, plans:holds/1, plans:outcome_goal/1.
:- use_module('../heuristics', [cover_item_placed/2]).

plans:plan(set_the_table(Persons),
    plan{ level: activity,
          inputs: [persons-Persons],
          subgoals: for_each(cover_item(Persons, Person, Type),
                             achieve(cover_placed(Person, Type))),
          cleanup: [deferred_containers_closed],
          description: "Set the table: a cover for each person, at the person's seat, with the things the person prefers."
        }).

% The entity the person prefers is searched for first everywhere it may be; only when
% there is none, one that does not fit every preference is taken.
plans:plan(cover_placed(Person, Type),
    plan{ level: activity,
          inputs: [person-Person, type-Type],
          heuristics: [cover_designators(Person, Type, Strict, Lenient, Location)],
          subgoals: try_in_order([ achieve(entity_placed_at_location(Strict, Location)),
                                   achieve(entity_placed_at_location(Lenient, Location)) ]),
          description: "Put an entity of a kind at a person's cover on the table."
        }).

plans:outcome_goal(cover_placed).
plans:holds(cover_placed(Person, Type)) :-
    cover_item_placed(Person, Type).

% The paper's second activity (its Figure 7): the pot filled with tap water and put on
% the hot plate, the colander into the sink while the water heats (the paper puts it
% there first; here it would stand where the pot is filled), the water brought to the
% boil while stirring, the pasta poured in and cooked, the water and pasta poured into
% the colander.
plans:plan(boil_pasta,
    plan{ level: activity,
          heuristics: [ designator_id(some(entity, [type(cooking_pot)]), Pot),
                        designator_id(some(entity, [type(colander)]), Colander),
                        designator_id(some(entity, [type(pasta_package), status(unused)]), Pasta),
                        stirring_tool(Spoon) ],
          subgoals: seq([ achieve(container_filled(Pot)),
                          achieve(entity_placed_at_location(Pot, some(location, [on(hot_plate)]))),
                          achieve(device_switched(hot_plate, on)),
                          achieve(entity_placed_at_location(Colander, some(location, [in(sink)]))),
                          achieve(content_stirred(Pot, content_boiling(Pot))),
                          achieve(content_transfilled(Pasta, Pot)),
                          achieve(entity_placed_at_location(Pasta, some(location, [on(worktop)]))),
                          achieve(content_stirred(Pot, content_cooked(Pot))),
                          achieve(entity_placed_at_location(Spoon, some(location, [on(worktop)]))),
                          achieve(device_switched(hot_plate, off)),
                          achieve(content_transfilled(Pot, Colander)),
                          achieve(entity_placed_at_location(Pot, some(location, [on(worktop)]))) ]),
          cleanup: [deferred_containers_closed],
          description: "Boil pasta: fill the pot with water, boil it on the hot plate, cook the pasta in it, drain it in the colander."
        }).
