:- use_module(library(plunit)).

:- begin_tests(errors, [cleanup(kb_reset)]).

test(unknown_kind, throws(error(domain_error(designator_kind, robot), _))) :-
    designator_solution(some(robot, []), _).

test(unknown_property, throws(error(domain_error(designator_property, size_of(3)), _))) :-
    designator_solution(some(entity, [size_of(3)]), _).

test(wrong_arity, throws(error(domain_error(designator_property, colour(a, b)), _))) :-
    designator_solution(some(entity, [colour(a, b)]), _).

test(property_of_another_kind, throws(error(domain_error(designator_property, hand_free), _))) :-
    designator_solution(some(entity, [hand_free]), _).

test(not_a_list, throws(error(type_error(list, foo), _))) :-
    designator_solution(some(entity, foo), _).

test(unbound_designator, throws(error(instantiation_error, _))) :-
    designator_solution(_, _).

test(unbound_property, throws(error(instantiation_error, _))) :-
    designator_solution(some(entity, [type(cup), _]), _).

test(unknown_class, throws(error(domain_error(class, spaceship), _))) :-
    designator_solution(some(entity, [type(spaceship)]), _).

test(unknown_aspect, throws(error(domain_error(functional_aspect, fly), _))) :-
    designator_solution(some(entity, [can(fly)]), _).

test(unknown_status, throws(error(domain_error(object_status, shiny), _))) :-
    designator_solution(some(entity, [status(shiny)]), _).

test(unknown_object_in_hand_designator, throws(error(existence_error(object, cup_99), _))) :-
    kb_reset,
    designator_solution(some(hand, [hand_free, gripable_with(cup_99)]), _).

test(unknown_object_in_trajectory, throws(error(existence_error(object, cup_99), _))) :-
    kb_reset,
    designator_solution(some(trajectory, [gripable_at(cup_99)]), _).

test(unknown_object_pose, throws(error(existence_error(object, cup_99), _))) :-
    kb_reset,
    object_pose(cup_99, _).

test(unknown_person, throws(error(existence_error(person, zoe), _))) :-
    kb_reset,
    designator_solution(some(entity, [matches(preferred_entities(zoe))]), _).

test(unknown_furniture, throws(error(existence_error(furniture, garage), _))) :-
    kb_reset,
    designator_solution(some(entity, [on(garage)]), _).

test(unknown_designator_id, throws(error(existence_error(designator, desig_999), _))) :-
    designator_solution(desig_999, _).

test(bad_negation, throws(error(domain_error(designator_property, wings), _))) :-
    designator_solution(some(entity, [not(wings)]), _).

test(malformed_designator_at_create, throws(error(domain_error(designator_kind, robot), _))) :-
    designator_create(some(robot, []), _).

test(extend_with_bad_property, throws(error(domain_error(designator_property, bad), _))) :-
    designator_create(some(entity, [type(cup)]), D),
    designator_extend(D, [bad], _).

test(bad_percept_not_a_dict, throws(error(type_error(dict, cup), _))) :-
    belief_percepts([cup], 1.0, _).

test(bad_percept_missing_pose, throws(error(existence_error(key, pose, _), _))) :-
    belief_percepts([_{type: cup, name: none}], 1.0, _).

test(bad_percept_unknown_type, throws(error(domain_error(class, spaceship), _))) :-
    belief_percepts([_{type: spaceship, pose: [1, 1, 1], name: none}], 1.0, _).

test(bad_percept_pose, throws(error(domain_error(pose, [1, 2]), _))) :-
    belief_percepts([_{type: cup, pose: [1, 2], name: none}], 1.0, _).

test(unknown_named_part, throws(error(existence_error(furniture, garage_door), _))) :-
    belief_percepts([_{type: door, pose: [1, 1, 1], name: garage_door}], 1.0, _).

test(bad_hand, throws(error(domain_error(hand, third), _))) :-
    belief_released(third).

test(bad_failure_kind, throws(error(domain_error(failure_kind, boredom), _))) :-
    failure_report(_{id: x, kind: boredom, goal: g, time: 1.0}).

test(failure_report_missing_key, throws(error(existence_error(key, time, _), _))) :-
    failure_report(_{id: x, kind: grip_failure, goal: g}).

test(syntax_error_in_text, throws(error(syntax_error(_), _))) :-
    kb_query_designator("some(entity, [type(cup)]", _).

test(message_for_kind, [nondet, true(sub_atom(M, _, _, _, robot))]) :-
    catch(designator_solution(some(robot, []), _), E, true),
    message_text(E, M).

test(message_for_unknown_object, [nondet, true(sub_atom(M, _, _, _, 'No believed object named cup_99'))]) :-
    kb_reset,
    catch(designator_solution(some(hand, [gripable_with(cup_99)]), _), E, true),
    message_text(E, M).

message_text(E, Text) :-
    message_to_codes(E, Codes),
    atom_codes(Text, Codes).

message_to_codes(Term, Codes) :-
    phrase(prolog:message(Term), Lines),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).

:- end_tests(errors).
