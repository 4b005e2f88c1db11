:- use_module(library(plunit)).
:- use_module(library(lists), [nth1/3, last/2]).
:- use_module('../../prolog/transformations').
:- use_module('../../prolog/plans').
:- use_module('../../prolog/executive').

:- begin_tests(transformations, [cleanup(( kb_reset, transformations_select([]) ))]).

covers(Persons, seq(Steps)) :-
    findall(achieve(cover_placed(P, T)),
            ( member(P, Persons), member(T, [plate, cup, fork, knife]) ),
            Steps).

cover(P, T, achieve(cover_placed(P, T))).

fresh :-
    kb_reset,
    heuristics_memory:heuristics_memory_reset.

% --- the vocabulary and its selection

test(names_in_the_order_they_apply, Names == [reordered_items, both_hands, container_left_open]) :-
    findall(N, transformation(N, _), Names).

test(default_selection, Names == [reordered_items, both_hands, container_left_open]) :-
    transformation_names("default", Names).

test(none_selects_nothing, Names == []) :-
    transformation_names("none", Names).

test(given_names_apply_in_rule_order, Names == [reordered_items, both_hands]) :-
    transformation_names("both_hands, reordered_items", Names).

test(unknown_name_lists_the_known,
     throws(error(existence_error(transformation, two_arms),
                  known([reordered_items, both_hands, container_left_open])))) :-
    transformation_names("both_hands,two_arms", _).

test(unknown_name_message,
     true(sub_string(Text, _, _, _, "two_arms: use reordered_items, both_hands"))) :-
    catch(transformation_names("two_arms", _), E, true),
    once(phrase(prolog:message(E), Lines)),
    with_output_to(string(Text), print_message_lines(current_output, '', Lines)).

% --- reordered items

% Plates are kept in one more place than cups (the plate shelf), so the plates of both
% covers make one group, the cups another.
test(reordered_matches_two_covers, Order == [alice-plate, bob-plate, alice-cup, bob-cup,
                                             alice-fork, bob-fork, alice-knife, bob-knife]) :-
    fresh,
    covers([alice, bob], Seq),
    plan_transformation(reordered_items, Seq, seq(Steps)),
    findall(P-T, member(achieve(cover_placed(P, T)), Steps), Order).

test(reordered_keeps_every_step, Sorted0 == Sorted) :-
    fresh,
    covers([alice, bob, carol], seq(Steps0)),
    plan_transformation(reordered_items, seq(Steps0), seq(Steps)),
    msort(Steps0, Sorted0),
    msort(Steps, Sorted).

test(reordered_not_matched_for_one_cover, fail) :-
    fresh,
    covers([alice], Seq),
    plan_transformation(reordered_items, Seq, _).

test(reordered_not_across_other_steps, fail) :-
    fresh,
    cover(alice, fork, F), cover(bob, plate, P),
    plan_transformation(reordered_items, seq([F, achieve(arms_idle), P]), _).

% --- both hands

test(both_hands_matches_two_things) :-
    fresh,
    cover(alice, plate, A), cover(alice, cup, B),
    plan_transformation(both_hands, seq([A, B]), seq([try_in_order([seq(Trip), seq(Fallback)])])),
    assertion(Fallback == [A, B]),
    Trip = [ achieve(entity_perceived(E1)), with_failure_handling(achieve(entity_picked_up(E1b, left)), R1),
             monitor(not(touching(left)), entity_lost,
                     seq([ achieve(entity_perceived(E2)),
                           with_failure_handling(achieve(entity_picked_up(E2b, right)), _) ])),
             achieve(entity_put_down(E1c, L1, left)), achieve(entity_put_down(E2c, L2, right)),
             A1, B1, Closing ],
    assertion(E1 == E1b), assertion(E1 == E1c),
    assertion(E2 == E2b), assertion(E2 == E2c),
    assertion([A1, B1] == [A, B]),
    assertion(Closing == achieve(deferred_containers_closed)),
    % a thing gone from where the trip found it is looked for again, once
    assertion(R1 = recovering(entity_picked_up(E1, left),
                              [recovery(object_not_found, 1, retry(seq([tell(object_moved(E1)), _])))])),
    % the designators are those the cover plans use
    table_setting_heuristics:cover_designators(alice, plate, Plate, _, PlateAt),
    assertion(heuristics:designator_id(Plate, E1)),
    assertion(heuristics:designator_id(PlateAt, L1)),
    table_setting_heuristics:cover_designators(alice, cup, Cup, _, CupAt),
    assertion(heuristics:designator_id(Cup, E2)),
    assertion(heuristics:designator_id(CupAt, L2)).

test(both_hands_pairs_and_leaves_the_odd_one, Shape == [trip, trip, step]) :-
    fresh,
    cover(alice, plate, A), cover(alice, cup, B), cover(bob, plate, C),
    cover(bob, cup, D), cover(carol, fork, E),
    plan_transformation(both_hands, seq([A, B, C, D, E]), seq(Steps)),
    findall(S, ( member(X, Steps), ( X = try_in_order(_) -> S = trip ; S = step ) ), Shape).

test(both_hands_rewrite_is_a_plan) :-
    fresh,
    covers([alice], Seq),
    plan_transformation(both_hands, Seq, Plan),
    plans:check_node(Plan).

test(both_hands_not_matched_for_one_step, fail) :-
    fresh,
    cover(alice, plate, A),
    plan_transformation(both_hands, seq([A]), _).

test(both_hands_not_for_a_thing_that_needs_two_hands, fail) :-
    fresh,
    Pot = achieve(entity_placed_at_location(some(entity, [type(cooking_pot)]),
                                            some(location, [on(hot_plate)]))),
    cover(alice, cup, Cup),
    plan_transformation(both_hands, seq([Pot, Cup]), _).

test(both_hands_not_for_steps_that_hold, fail) :-
    fresh,
    plan_transformation(both_hands, seq([achieve(arms_idle), achieve(arms_idle)]), _).

% --- container left open

trips(Persons, Trips) :-
    covers(Persons, Seq0),
    (   plan_transformation(reordered_items, Seq0, Seq1) -> true ; Seq1 = Seq0 ),
    plan_transformation(both_hands, Seq1, seq(Trips)).

deferred(try_in_order([seq(Steps)|_]), Cs) :-
    findall(C, member(tell(closing_deferred(C)), Steps), Cs).

closes(try_in_order([seq(Steps)|_])) :-
    last(Steps, achieve(deferred_containers_closed)).

test(left_open_between_trips_from_the_same_places, Closing == [false, true, true, true]) :-
    fresh,
    trips([alice, bob], Trips),      % plates and cups, plates and cups, forks, knives
    plan_transformation(container_left_open, seq(Trips), seq(Steps)),
    findall(C, ( member(T, Steps), ( closes(T) -> C = true ; C = false ) ), Closing).

test(left_open_keeps_the_fallback, Fallbacks0 == Fallbacks) :-
    fresh,
    trips([alice, bob], Trips),
    plan_transformation(container_left_open, seq(Trips), seq(Steps)),
    findall(F, member(try_in_order([_, F]), Trips), Fallbacks0),
    findall(F, member(try_in_order([_, F]), Steps), Fallbacks).

test(left_open_within_a_trip, Deferred == [[cupboard], [cupboard], [drawer], [drawer_2]]) :-
    fresh,
    trips([alice, bob], Trips),
    plan_transformation(container_left_open, seq(Trips), seq(Steps)),
    maplist(deferred, Steps, Deferred).

test(left_open_not_across_places, Closing-Deferred == [true, true]-[[cupboard], [drawer, drawer_2]]) :-
    fresh,
    trips([alice], Trips),           % plate and cup, then fork and knife
    plan_transformation(container_left_open, seq(Trips), seq(Steps)),
    findall(C, ( member(T, Steps), ( closes(T) -> C = true ; C = false ) ), Closing),
    maplist(deferred, Steps, Deferred).

test(left_open_not_matched_where_nothing_opens, fail) :-
    fresh,
    Spoon = achieve(entity_placed_at_location(some(entity, [type(wooden_spoon)]),
                                              some(location, [on(table)]))),
    Colander = achieve(entity_placed_at_location(some(entity, [type(colander)]),
                                                 some(location, [on(table)]))),
    plan_transformation(both_hands, seq([Spoon, Colander]), Trips),
    plan_transformation(container_left_open, Trips, _).

test(left_open_not_matched_without_a_trip, fail) :-
    fresh,
    covers([alice, bob], Seq),
    plan_transformation(container_left_open, Seq, _).

% --- the rules over whole plans, as the executive applies them

test(set_the_table_for_two_rewritten, Names == [reordered_items, both_hands, container_left_open]) :-
    fresh,
    goal_plan(set_the_table([alice, bob]), Plan0),
    plan_transformed([reordered_items, both_hands, container_left_open], Plan0, Plan, Applied),
    findall(N, member(applied(N, _, _), Applied), Names),
    plans:check_node(Plan).

test(set_the_table_for_four_in_eight_trips,
     Closing == [false, false, false, true, false, true, false, true]) :-
    fresh,
    goal_plan(set_the_table([alice, bob, carol, dave]), Plan0),
    plan_transformed([reordered_items, both_hands, container_left_open], Plan0, Plan, _),
    Plan = with_failure_handling(seq([seq(Trips)|_]), _),
    findall(C, ( member(T, Trips), ( closes(T) -> C = true ; C = false ) ), Closing).

test(no_rule_no_change, Plan == Plan0) :-
    fresh,
    goal_plan(set_the_table([alice, bob]), Plan0),
    plan_transformed([], Plan0, Plan, []).

test(a_plan_no_rule_matches_is_left, [Plan-Applied == Plan0-[]]) :-
    fresh,
    goal_plan(entity_opened(cupboard), Plan0),
    plan_transformed([reordered_items, both_hands, container_left_open], Plan0, Plan, Applied).

test(applied_records_the_replaced_part) :-
    fresh,
    goal_plan(set_the_table([alice]), Plan0),
    plan_transformed([both_hands], Plan0, _, [applied(both_hands, Replaced, By)]),
    covers([alice], seq(Steps)),
    assertion(Replaced == Steps),
    assertion(By = [try_in_order(_), try_in_order(_)]).

test(executive_plan_lists_the_transformations, Names == [both_hands]) :-
    fresh,
    transformations_select([both_hands]),
    executive_plan("set_the_table([alice])", Dict),
    transformations_select([]),
    findall(N, ( member(E, Dict.transformations), get_dict(name, E, N) ), Names).

test(executive_plan_untransformed_by_default, Keys == none) :-
    fresh,
    transformations_select([]),
    executive_plan("set_the_table([alice])", Dict),
    (   get_dict(transformations, Dict, Keys0) -> Keys = Keys0 ; Keys = none ).

test(a_users_plan_is_transformed, [setup(load_fixture(transformation_user_plan)),
                                   cleanup(unload_fixture(transformation_user_plan)),
                                   Names == [both_hands, container_left_open]]) :-
    fresh,
    goal_plan(breakfast_laid, Plan0),
    plan_transformed([reordered_items, both_hands, container_left_open], Plan0, _, Applied),
    findall(N, member(applied(N, _, _), Applied), Names).

% --- a malformed rewrite is caught with the rule's file and line

test(plan_check_reports_the_rule_place,
     [ setup(load_fixture(transformation_malformed)),
       cleanup(unload_fixture(transformation_malformed)),
       error(plan_error(plan_transformation(malformed), File:Line,
                        domain_error(control_structure, no_such_control(structure))))
     ]) :-
    fixture_file(transformation_malformed, Path),
    fixture_line(Path, 'transformations:plan_transformation(malformed', Line0),
    catch(plan_check, E, ( E = error(plan_error(_, File:Line, _), _),
                           assertion(File:Line == Path:Line0),
                           throw(E) )).

test(plan_check_passes_the_rules) :-
    plan_check.

fixture_file(Name, Path) :-
    source_file(fixture_file(_, _), Here),
    file_directory_name(Here, Dir),
    atomic_list_concat([Dir, '/fixtures/', Name, '.pl'], Path0),
    absolute_file_name(Path0, Path).

fixture_line(Path, Prefix, Line) :-
    read_file_to_string(Path, Text, []),
    split_string(Text, "\n", "", Lines),
    nth1(Line, Lines, L),
    sub_string(L, 0, _, _, Prefix),
    !.

load_fixture(Name) :-
    fixture_file(Name, Path),
    load_files(Path, [if(true)]).

unload_fixture(Name) :-
    fixture_file(Name, Path),
    unload_file(Path).

% The plan as it will run is the one of a run's start: a hand believed full now (both
% hands' trips would not apply) changes neither it nor the beliefs.
test(plan_as_it_will_run_from_a_fresh_start, [true(Held-Trips == cup_1-2)]) :-
    fresh,
    beliefs:belief_percepts([_{type: cup, pose: [4.3, 3.7, 0.95, 0.0],
                               properties: _{colour: red}, name: none}], 1.0, [Cup]),
    beliefs:belief_holding(right, Cup),
    executive_plan_transformed("set_the_table([alice])", "default", Dict),
    beliefs:hand_holding(right, Held),
    get_dict(plan, Dict, Plan),
    aggregate_all(count, sub_string(Plan, _, _, _, "try_in_order("), Trips),
    fresh.

:- end_tests(transformations).
