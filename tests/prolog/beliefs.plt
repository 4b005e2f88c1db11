:- use_module(library(plunit)).

:- begin_tests(beliefs, [cleanup(kb_reset)]).

fresh :-
    kb_reset.

percept(Type, Pose, Props, _{type: Type, pose: Pose, properties: Props, name: none}).

cups(Os) :-
    fresh,
    percept(cup, [4.3, 3.60, 0.95, 0.0], _{colour: red, status: clean}, P1),
    percept(cup, [4.3, 3.90, 0.95, 0.0], _{colour: blue, status: clean}, P2),
    belief_percepts([P1, P2], 1.0, Os).

test(new_objects_named_by_type, Os == [cup_1, cup_2]) :-
    cups(Os).

test(pose_and_time, true(Pose-T == [4.3, 3.6, 0.95, 0.0]-1.0)) :-
    cups(_),
    object_pose(cup_1, Pose),
    object_seen_at(cup_1, T).

test(place_derived_from_pose, Place == in(cupboard)) :-
    cups(_),
    object_location(cup_1, Place).

test(associated_when_seen_again, true(Os-Pose == [cup_1]-[4.33, 3.62, 0.95, 0.1])) :-
    cups(_),
    percept(cup, [4.33, 3.62, 0.95, 0.1], _{status: clean}, P),
    belief_percepts([P], 2.0, Os),
    object_pose(cup_1, Pose).

test(time_updated_when_seen_again, T == 2.0) :-
    cups(_),
    percept(cup, [4.31, 3.61, 0.95, 0.0], _{}, P),
    belief_percepts([P], 2.0, _),
    object_seen_at(cup_1, T).

test(far_percept_is_a_new_object, Os == [cup_3]) :-
    cups(_),
    percept(cup, [2.5, 1.0, 0.78, 0.0], _{}, P),
    belief_percepts([P], 2.0, Os).

test(other_type_is_a_new_object, Os == [plate_1]) :-
    cups(_),
    percept(plate, [4.3, 3.60, 0.95, 0.0], _{}, P),
    belief_percepts([P], 2.0, Os).

test(two_percepts_never_one_object, Os == [cup_1, cup_3]) :-
    cups(_),
    percept(cup, [4.3, 3.60, 0.95, 0.0], _{}, P1),
    percept(cup, [4.32, 3.62, 0.95, 0.0], _{}, P2),
    belief_percepts([P1, P2], 2.0, Os).

test(properties_updated, [nondet, true(S == dirty)]) :-
    cups(_),
    percept(cup, [4.3, 3.60, 0.95, 0.0], _{colour: red, status: dirty}, P),
    belief_percepts([P], 2.0, _),
    object_property(cup_1, status, S).

% A thing keeps its colour: a green cup where a red one is believed is another cup.
test(other_colour_is_a_new_object, Os == [cup_3]) :-
    cups(_),
    percept(cup, [4.3, 3.60, 0.95, 0.0], _{colour: green}, P),
    belief_percepts([P], 2.0, Os).

% Nor is a held cup of one colour seen as a cup of another beside the hand.
test(held_object_keeps_its_colour, Os == [cup_3]) :-
    cups(_),
    belief_holding(right, cup_1),
    object_pose(cup_1, [X, Y, Z, _]),
    X1 is X + 0.05,
    percept(cup, [X1, Y, Z, 0.0], _{colour: green}, P),
    belief_percepts([P], 2.0, Os).

test(most_recent_first, Cups == [cup_1, cup_2]) :-
    cups(_),
    percept(cup, [4.3, 3.60, 0.95, 0.0], _{}, P),
    belief_percepts([P], 2.0, _),
    findall(C, believed_instance(cup, C), Cups).

test(janus_style_percept, Os == [cup_1]) :-
    fresh,
    belief_percepts([py{type: cup, pose: [2.5, 1, 0.78], properties: py{colour: red},
                        name: @(none)}], 1, Os).

test(door_starts_closed, S == closed) :-
    fresh,
    part_state(cupboard_door, state, S).

test(door_percept_opens, [nondet, true(S-A == open-1.2)]) :-
    fresh,
    belief_percepts([_{type: door, pose: [4.0, 3.5, 0.6, 0.0], properties: _{angle: 1.2},
                       name: cupboard_door}], 1.0, [cupboard_door]),
    part_state(cupboard_door, state, S),
    part_state(cupboard_door, angle, A),
    container_open(cupboard).

test(door_percept_closes, [nondet, true(S == closed)]) :-
    fresh,
    belief_percepts([_{type: door, pose: [4.0, 3.5, 0.6, 0.0], properties: _{angle: 1.2},
                       name: cupboard_door}], 1.0, _),
    belief_percepts([_{type: door, pose: [4.0, 3.5, 0.6, 0.0], properties: _{angle: 0.0},
                       name: cupboard_door}], 2.0, _),
    part_state(cupboard_door, state, S).

test(closed_cupboard_not_open, fail) :-
    fresh,
    container_open(cupboard).

test(robot_state, true(B == [1.0, 2.0, 0.5])) :-
    fresh,
    robot_state_update(_{time: 1.0, base: _{x: 1.0, y: 2.0, yaw: 0.5}}),
    robot_base_pose(B).

test(robot_state_clause_count_constant, Counts == [3, 3, 3, 3]) :-
    fresh,
    findall(N,
            ( between(1, 4, I),
              T is I * 0.1,
              robot_state_update(_{time: T, base: [T, 0.0, 0.0],
                                   touch: _{left: @(false)-(@(true))}}),
              predicate_property(beliefs:robot_state_(_, _), number_of_clauses(N))
            ),
            Counts).

test(robot_state_tuple_and_bools, V == [false, true]) :-
    fresh,
    robot_state_update(_{touch: _{left: @(false)-(@(true))}}),
    robot_state(touch, Touch),
    get_dict(left, Touch, V).

test(holding_moves_with_the_base, true(abs(X - 3.0) < 1.0e-9)) :-
    cups(_),
    robot_state_update(_{time: 1.0, base: [4.3, 3.0, 0.0]}),
    belief_holding(left, cup_1),
    hand_holding(left, cup_1),
    object_location(cup_1, in_hand(left)),
    robot_state_update(_{time: 2.0, base: [3.0, 0.4, 0.0]}),
    object_pose(cup_1, [X, Y, _, _]),
    abs(Y - 1.0) < 1.0e-9.

test(released_object_stays_on_table, Place == on(table)) :-
    cups(_),
    robot_state_update(_{time: 1.0, base: [4.3, 3.0, 0.0]}),
    belief_holding(right, cup_1),
    robot_state_update(_{time: 2.0, base: [2.5, 0.4, 0.0],
                         hand_positions: _{right: [2.5, 1.0, 0.79]}}),
    belief_released(right),
    \+ hand_holding(right, _),
    hand_free(right),
    object_location(cup_1, Place).

% Asked for every object at once, object_location/2 answers for each, not only for the
% one a hand holds (the floor's obstacles were none while the robot held a spoon).
test(locations_of_all_while_one_is_held, Places == [cup_1-in_hand(right), cup_2-in(cupboard)]) :-
    cups(_),
    robot_state_update(_{time: 1.0, base: [4.3, 3.0, 0.0]}),
    belief_holding(right, cup_1),
    findall(O-P, object_location(O, P), Places0),
    msort(Places0, Places).

% A plate gripped by its rim, 0.1 m ahead of the hand, is 0.1 m ahead of it still after
% the robot turned a quarter: its offset turns with the robot, not kept in the room.
test(held_by_the_rim_turns_with_the_robot) :-
    fresh,
    percept(plate, [4.3, 3.68, 0.52, 0.0], _{colour: blue, status: clean}, P),
    belief_percepts([P], 1.0, [Plate]),
    robot_state_update(_{time: 1.0, base: [4.3, 3.0, 1.5708],
                         hand_positions: _{right: [4.3, 3.58, 0.54]}}),
    belief_holding(right, Plate),
    robot_state_update(_{time: 2.0, base: [3.5, 1.2, 3.1416],
                         hand_positions: _{right: [3.14, 1.2, 0.84]}}),
    object_pose(Plate, [X, Y, _, Yaw]),
    assertion(abs(X - 3.04) < 1.0e-3),
    assertion(abs(Y - 1.2) < 1.0e-3),
    assertion(abs(Yaw - 1.5708) < 1.0e-3).

test(both_hands_hold) :-
    cups(_),
    belief_holding(both, cup_1),
    hand_holding(left, cup_1),
    hand_holding(right, cup_1),
    \+ hand_free(_).

test(held_object_seen_turned_in_the_hand, Os == [cup_1]) :-
    cups(_),
    robot_state_update(_{time: 1.0, base: [4.3, 3.0, 0.0]}),
    belief_holding(left, cup_1),
    object_pose(cup_1, [X, Y, Z, _]),
    X1 is X + 0.15, Z1 is Z + 0.1,          % 18 cm off: further than a free object's
    percept(cup, [X1, Y, Z1, 0.0], _{}, P),
    belief_percepts([P], 2.0, Os).

% A pot held in both hands and tipped over with both wrists swings up around them: seen
% 35 cm from the pose believed for it, but beside the hands, it is still the held pot
% (its emptiness is seen on it, not on a new pot).
test(pot_tipped_in_both_hands_is_the_held_pot, Os == [Pot]) :-
    kb_reset,
    robot_state_update(_{time: 1.0, base: [1.3, 3.04, 1.5708],
                         hand_positions: _{left: [1.34, 3.6, 1.29], right: [1.63, 3.63, 1.29]}}),
    percept(cooking_pot, [1.49, 3.61, 1.175, 0.0], _{status: clean}, P0),
    belief_percepts([P0], 1.0, [Pot]),
    belief_holding(both, Pot),
    percept(cooking_pot, [1.55, 3.85, 1.48, 0.0], _{status: clean}, P),
    belief_percepts([P], 2.0, Os).

test(free_object_seen_as_far_off_is_another, Os == [cup_3]) :-
    cups(_),
    object_pose(cup_1, [X, Y, Z, _]),
    X1 is X - 0.15, Z1 is Z + 0.1,
    percept(cup, [X1, Y, Z1, 0.0], _{}, P),
    belief_percepts([P], 2.0, Os).

test(object_moved_is_stale_until_seen) :-
    cups(_),
    object_moved(cup_1),
    object_stale(cup_1),
    percept(cup, [4.3, 3.60, 0.95, 0.0], _{}, P),
    belief_percepts([P], 5.0, _),
    \+ object_stale(cup_1).

test(failure_report, true(K-G-C == grip_failure-entity_gripped-ctx{hand: left})) :-
    fresh,
    failure_report(_{id: f1, kind: "grip_failure", goal: entity_gripped, time: 3.0,
                     context: ctx{hand: left}}),
    failure(f1, K, G, 3.0, C).

test(goal_outcome_report, O == succeeded) :-
    fresh,
    goal_outcome_report(_{id: g1, goal: "entity_picked_up(cup)", outcome: "SUCCEEDED",
                          time: 4.0}),
    goal_outcome(g1, _, O, 4.0).

test(reset_forgets, fail) :-
    cups(_),
    kb_reset,
    believed_object(_).

% A fork in the drawer goes out with the drawer, though the camera did not see it move.
test(drawer_contents_follow_the_drawer, true(Y =:= 3.23)) :-
    fresh,
    percept(fork, [2.0, 3.53, 0.70, 0.0], _{status: clean}, F),
    belief_percepts([F], 1.0, [Fork]),
    belief_percepts([_{type: drawer, pose: [2.0, 3.0, 0.72], properties: _{opening: 0.3}, name: drawer}],
                    2.0, _),
    object_pose(Fork, [_, Y0, _, _]),
    Y is round(Y0*100)/100.

% What the robot put down is believed where it put it, seen now.
test(placed_where_put, true(P-T == [2.5, 0.91, 0.7625, 0.0]-3.0)) :-
    fresh,
    percept(plate, [4.3, 3.6, 0.52, 0.0], _{status: clean}, P0),
    belief_percepts([P0], 1.0, [Plate]),
    belief_percepts([], 3.0, _),
    object_placed(Plate, [2.5, 0.91, 0.75], 0.025),
    object_pose(Plate, P),
    object_seen_at(Plate, T).

% A cup believed on the table whose place the camera sees empty, three frames in a
% row, is no longer believed; one frame that sees it again starts the count anew.
test(phantom_forgotten, true(Left-Gone == [cup_1]-[])) :-
    fresh,
    percept(cup, [2.5, 1.0, 0.79, 0.0], _{status: clean}, P),
    belief_frame([P], 1.0, []),
    belief_frame([], 1.5, []),                   % seen just now: not looked for yet
    belief_frame([], 3.5, [[cup_1|_]]),
    objects_unseen([cup_1]),
    objects_unseen([cup_1]),
    belief_frame([P], 4.0, []),
    objects_unseen([cup_1]),
    objects_unseen([cup_1]),
    findall(O, believed_object(O), Left),
    objects_unseen([cup_1]),
    findall(O, believed_object(O), Gone).

% A fork in the drawer is not looked for in a frame that does not see the drawer: the
% robot's hand hides the handle while it pulls, and the fork has moved out with it.
% Once the drawer is seen again, the fork is looked for where the drawer took it.
test(drawer_contents_expected_with_the_drawer, true(E1-E2 == []-[fork_1])) :-
    fresh,
    Drawer = _{type: drawer, pose: [2.0, 3.0, 0.72], properties: _{opening: 0.0}, name: drawer},
    percept(fork, [2.0, 3.53, 0.70, 0.0], _{status: clean}, F),
    belief_frame([F, Drawer], 1.0, _),
    belief_frame([], 4.0, E1),
    belief_frame([Drawer.put(properties, _{opening: 0.3})], 5.0, E),
    findall(O, member([O|_], E), E2).

% A fork seen on the floor is dirty from then on, even where it looks clean.
test(fallen_is_dirty, [nondet, true(S-S2 == dirty-dirty)]) :-
    fresh,
    percept(fork, [2.5, 0.4, 0.01, 0.0], _{status: clean}, F),
    belief_percepts([F], 1.0, [Fork]),
    object_property(Fork, status, S),
    object_placed(Fork, [2.5, 1.0, 0.74], 0.02),
    percept(fork, [2.5, 1.0, 0.75, 0.0], _{status: clean}, F2),
    belief_percepts([F2], 2.0, [Fork]),
    object_property(Fork, status, S2).

% In one frame with the drawer pulled out and the fork in it, the fork is the one
% believed inside (the drawer's percept moves it first), not a second fork.
test(drawer_and_contents_in_one_frame, true(Os == [fork_1])) :-
    fresh,
    percept(fork, [2.0, 3.53, 0.70, 0.0], _{status: clean}, F),
    belief_percepts([F], 1.0, [fork_1]),
    percept(fork, [2.0, 3.23, 0.70, 0.0], _{status: clean}, F2),
    belief_percepts([F2, _{type: drawer, pose: [2.0, 3.0, 0.72], properties: _{opening: 0.3}, name: drawer}],
                    2.0, _),
    findall(O, believed_object(O), Os).

:- end_tests(beliefs).
