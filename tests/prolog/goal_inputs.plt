:- use_module(library(plunit)).

:- begin_tests(goal_inputs).

test(persons_as_a_list) :-
    goal_inputs_check(set_the_table([alice, bob, carol, dave])).

test(a_single_person_where_a_list_is_expected,
     throws(error(domain_error(goal_input(set_the_table, persons, _), alice), _))) :-
    goal_inputs_check(set_the_table(alice)).

test(an_unknown_person,
     throws(error(domain_error(goal_input(set_the_table, persons, _), [alice, zed]), _))) :-
    goal_inputs_check(set_the_table([alice, zed])).

test(a_person_twice, throws(error(domain_error(goal_input(set_the_table, persons, _), _), _))) :-
    goal_inputs_check(set_the_table([alice, alice])).

test(no_persons, throws(error(domain_error(goal_input(set_the_table, persons, _), []), _))) :-
    goal_inputs_check(set_the_table([])).

test(a_number_where_a_designator_is_expected,
     throws(error(domain_error(goal_input(entity_placed_at_location, entity, _), 3), _))) :-
    goal_inputs_check(entity_placed_at_location(3, some(location, [on(table)]))).

test(designators_fit) :-
    goal_inputs_check(entity_placed_at_location(some(entity, [type(cup)]), some(location, [on(table)]))).

test(an_unknown_class, throws(error(domain_error(goal_input(cover_placed, type, _), teapot), _))) :-
    goal_inputs_check(cover_placed(alice, teapot)).

:- end_tests(goal_inputs).
