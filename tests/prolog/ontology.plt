:- use_module(library(plunit)).

:- begin_tests(ontology).

fresh :-
    kb_reset.

percept(Type, Pose, Props, _{type: Type, pose: Pose, properties: Props, name: none}).

test(subclass_reflexive) :-
    subclass_of(cup, cup).

test(subclass_transitive, Supers == [cup, dishes, entity, object]) :-
    setof(S, subclass_of(cup, S), Supers).

test(subclasses_of_cutlery, Subs == [cutlery, fork, knife, spoon]) :-
    setof(S, subclass_of(S, cutlery), Subs).

test(not_a_subclass, fail) :-
    subclass_of(fork, dishes).

test(cup_holds_liquid, V == true) :-
    class_property(cup, contain_liquid, V).

test(plate_inherits_no_liquid, V == false) :-
    class_property(plate, contain_liquid, V).

test(colander_overrides_nothing_holds_liquid, V == false) :-
    class_property(colander, contain_liquid, V).

test(inherited_material, M == steel) :-
    class_property(fork, material, M).

test(one_value_per_key, Vs == [pinch]) :-
    findall(V, class_property(plate, grasp, V), Vs).

test(pot_needs_both_hands, H == both) :-
    class_property(cooking_pot, hands, H).

test(drawer_slides, A == slide) :-
    class_property(drawer, articulation, A).

test(liquid_containers, Cs == [bowl, cooking_pot, cup, glass, sink]) :-
    setof(C, ( class_property(C, contain_liquid, true), \+ ontology:is_a(_, C) ), Cs).

test(clean_counts_as_unused) :-
    status_satisfies(clean, unused).

test(dirty_is_not_unused, fail) :-
    status_satisfies(dirty, unused).

test(furniture_is_an_instance, nondet) :-
    instance_of(cupboard, furniture).

test(person_is_an_instance, nondet) :-
    instance_of(alice, person).

test(believed_object_is_an_instance, true(Classes == [cup, dishes, entity, object])) :-
    fresh,
    percept(cup, [2.5, 1.0, 0.78, 0.0], _{colour: red}, P),
    belief_percepts([P], 1.0, [Cup]),
    setof(C, instance_of(Cup, C), Classes).

test(object_property_perceived_over_class, [nondet, true(C-M == red-ceramic)]) :-
    fresh,
    percept(cup, [2.5, 1.0, 0.78, 0.0], _{colour: red}, P),
    belief_percepts([P], 1.0, [Cup]),
    object_property(Cup, colour, C),
    object_property(Cup, material, M).

% A new kind of thing is clauses alone: a mug is a cup, a saucepan is cookware that
% holds liquid; designators asking by function find them.
test(new_kind_found_by_function,
     [ setup(add_kinds),
       cleanup(remove_kinds),
       true(Found == [saucepan_1, mug_1])
     ]) :-
    fresh,
    percept(mug, [2.3, 1.0, 0.79, 0.0], _{status: clean}, P1),
    percept(saucepan, [2.0, 3.5, 0.98, 0.0], _{status: clean}, P2),
    percept(colander, [2.4, 3.5, 0.95, 0.0], _{status: clean}, P3),
    belief_percepts([P1, P2, P3], 2.0, _),
    findall(O, ( designator_solution(some(entity, [can(contain_liquid)]), O),
                 object_type(O, _) ), Found).

test(new_kind_inherits, [setup(add_kinds), cleanup(remove_kinds), nondet, true(V-S == true-cupboard)]) :-
    class_property(mug, contain_liquid, V),
    storage_place(mug, S).

test(new_kind_is_a_cup_for_designators,
     [setup(add_kinds), cleanup(remove_kinds), nondet, true(Mug == mug_1)]) :-
    fresh,
    percept(mug, [2.3, 1.0, 0.79, 0.0], _{status: clean}, P),
    belief_percepts([P], 1.0, _),
    designator_solution(some(entity, [type(cup), status(clean)]), Mug).

add_kinds :-
    assertz(ontology:is_a(mug, cup)),
    assertz(ontology:is_a(saucepan, cookware)),
    assertz(ontology:has(saucepan, contain_liquid, true)).

remove_kinds :-
    retractall(ontology:is_a(mug, _)),
    retractall(ontology:is_a(saucepan, _)),
    retractall(ontology:has(saucepan, _, _)),
    kb_reset.

% The size and mass of a type the simulator builds are its model's (models/objects.json):
% a cup's open cylinder of radius 0.04 and height 0.1 is a box of 0.08 by 0.08 by 0.1; a
% catalogue with a larger cup makes the class larger, without a line of Prolog changed.
test(sizes_from_the_object_models, [nondet, true(S0-M0-S1 == [0.08, 0.08, 0.1]-0.25-[0.1, 0.1, 0.12])]) :-
    class_property(cup, size, S0),
    class_property(cup, mass, M0),
    tmp_file_stream(text, File, Out),
    format(Out, '{"types": {"cup": {"shape": "open_cylinder", "size": [0.05, 0.12, 0.005], "mass": 0.3}}}', []),
    close(Out),
    setup_call_cleanup(object_models:object_models_load(File),
                       class_property(cup, size, S1),
                       ( object_models:object_models_load('models/objects.json'), delete_file(File) )).

% Where the hands grip a pot's handles is its model's: the grasp point nearest each
% handle bar, from the pot's centre (half its height below the body frame's origin); a
% catalogue with the bars further out moves the grips, without a line of Prolog changed.
test(handles_from_the_object_models, [nondet, true(H0-H1 == [[0.0, 0.145, 0.045], [0.0, -0.145, 0.045]]-
                                                       [[0.0, 0.2, 0.05], [0.0, -0.2, 0.05]])]) :-
    class_property(cooking_pot, handles, H0),
    tmp_file_stream(text, File, Out),
    format(Out, '{"types": {"cooking_pot": {"shape": "open_cylinder", "size": [0.15, 0.1, 0.006], "mass": 1,
                  "handles": [[0, 0.19, 0.1, 0.05], [0, -0.19, 0.1, 0.05]],
                  "grasps": {"a": [0, -0.2, 0.1], "b": [0, 0.2, 0.1], "c": [0, 0, 0.1]}}}}', []),
    close(Out),
    setup_call_cleanup(object_models:object_models_load(File),
                       class_property(cooking_pot, handles, H1),
                       ( object_models:object_models_load('models/objects.json'), delete_file(File) )).

% Handle bars without grasp points to grip them by are refused, the file and type named.
test(handles_without_grasps, [ error(existence_error(key, grasps), object_model(_, cooking_pot)),
                               cleanup(delete_file(File)) ]) :-
    tmp_file_stream(text, File, Out),
    format(Out, '{"types": {"cooking_pot": {"shape": "box", "size": [0.1, 0.1, 0.1], "mass": 1,
                  "handles": [[0, 0.1, 0.1, 0.05]]}}}', []),
    close(Out),
    object_models:object_models_load(File).

% A catalogue entry without a mass is refused with the file and the type named, and the
% models stay as they were.
test(catalogue_entry_without_mass, [ error(existence_error(key, mass), object_model(_, cup)),
                                     cleanup(delete_file(File)) ]) :-
    tmp_file_stream(text, File, Out),
    format(Out, '{"types": {"cup": {"shape": "box", "size": [0.1, 0.1, 0.1]}}}', []),
    close(Out),
    catch(object_models:object_models_load(File), E,
          ( class_property(cup, size, [0.08, 0.08, 0.1]), throw(E) )).

:- end_tests(ontology).
