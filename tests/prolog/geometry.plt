:- use_module(library(plunit)).

:- begin_tests(geometry, [cleanup((geometry_disconnect, kb_reset))]).

percept(Type, Pose, Props, _{type: Type, pose: Pose, properties: Props, name: none}).

% A Python oracle built here through janus: reachable only for x < 3.0, and the left
% arm never; no collision_free method, so that question stays unknown.
connect_oracle :-
    py_call(builtins:eval("lambda arm, x, y, z, grasp: arm == 'right' and x < 3.0", py{}), R),
    py_call(builtins:eval("lambda x, y: y > 0.3", py{}), F),
    py_call(types:'SimpleNamespace'(reachable=R, within_reach=R, base_pose_free=F), O),
    geometry_connect(O).

test(unknown_without_oracle, A == unknown) :-
    geometry_disconnect,
    geometric_property(reachable(left, [1.0, 1.0, 1.0], top), A).

test(oracle_answers, As == [true, false, false]) :-
    connect_oracle,
    geometric_property(reachable(right, [2.0, 1.0, 1.0], top), A1),
    geometric_property(reachable(right, [3.5, 1.0, 1.0], top), A2),
    geometric_property(reachable(left, [2.0, 1.0, 1.0], top), A3),
    geometry_disconnect,
    As = [A1, A2, A3].

test(missing_method_is_unknown, A == unknown) :-
    connect_oracle,
    geometric_property(visible([1.0, 1.0, 1.0]), A),
    geometry_disconnect.

test(bad_query, [throws(error(domain_error(geometric_query, fly), _))]) :-
    geometric_property(fly, _).

test(unreachable_trajectory_rejected, Hands == [right]) :-
    kb_reset,
    percept(cup, [2.5, 1.0, 0.78, 0.0], _{}, P),
    belief_percepts([P], 1.0, _),
    connect_oracle,
    findall(H, ( designator_solution(some(trajectory, [gripable_at(cup_1)]), T),
                 get_dict(hand, T, H) ), Hands0),
    sort(Hands0, Hands),
    geometry_disconnect.

test(checked_true_when_oracle_says_so, C == true) :-
    kb_reset,
    percept(cup, [2.5, 1.0, 0.78, 0.0], _{}, P),
    belief_percepts([P], 1.0, _),
    connect_oracle,
    designator_solution(some(trajectory, [gripable_at(cup_1), reachable_with(right)]), T), !,
    get_dict(checked, T, C),
    geometry_disconnect.

test(collision_question_unknown_marks_unchecked, C == false) :-
    kb_reset,
    percept(cup, [2.5, 1.0, 0.78, 0.0], _{}, P),
    belief_percepts([P], 1.0, _),
    connect_oracle,
    designator_solution(some(trajectory, [collision_free, gripable_at(cup_1),
                                          reachable_with(right)]), T), !,
    get_dict(checked, T, C),
    geometry_disconnect.

test(out_of_reach_cup_has_no_trajectory, fail) :-
    kb_reset,
    percept(cup, [3.05, 1.0, 0.78, 0.0], _{}, P),
    belief_percepts([P], 1.0, _),
    connect_oracle,
    call_cleanup(designator_solution(some(trajectory, [gripable_at(cup_1)]), _),
                 geometry_disconnect).

test(location_rejected_when_unreachable, true(X < 3.0)) :-
    kb_reset,
    connect_oracle,
    call_cleanup(( designator_solution(some(location, [on(table), near([3.1, 1.1]),
                                                      reachable_with(right)]), [X, _, _]),
                   !
                 ),
                 geometry_disconnect).

% A drawer pulled 0.3 m out is pushed shut in one stroke; one pulled 0.44 m out is pushed
% as far as the hand reaches from a base clear of its front (0.7 m), shut by a second.
drawer_seen_open(Opening) :-
    kb_reset,
    belief_percepts([_{type: drawer, pose: [2.95, 3.0, 0.72], properties: _{opening: Opening},
                       name: drawer_2}], 1.0, _).

test(drawer_push_in_one_stroke, true(abs(EY - 3.337) < 0.001)) :-
    drawer_seen_open(0.3),
    articulated_heuristics:drawer_push(drawer_2, _, _, _, [_, EY, _], _).

test(drawer_push_part_way_when_far_out) :-
    drawer_seen_open(0.44),
    articulated_heuristics:drawer_push(drawer_2, _, [_, BY, _], _, [_, EY, _], _),
    Reach is EY - BY,
    assertion(abs(Reach - 0.70) < 0.001),
    assertion(EY < 3.3).

% To close a cupboard door seen open wider than the opening plan turns it, the robot
% stands as far from the handle as it does at the usual angle, clear of the door.
test(door_closed_from_where_its_handle_is, true(abs(D1 - D0) < 1.0e-6)) :-
    kb_reset,
    articulations:door_open_angle(Usual),
    belief_percepts([_{type: door, pose: [4.5, 3.0, 1.0], properties: _{angle: Usual},
                       name: cupboard_door}], 1.0, _),
    articulations:articulation_working_pose(cupboard_door, closed, [X0, Y0, _]),
    articulations:handle_position(cupboard_door, Usual, [HX0, HY0, _]),
    belief_percepts([_{type: door, pose: [4.5, 3.0, 1.0], properties: _{angle: 1.9},
                       name: cupboard_door}], 2.0, _),
    articulations:articulation_working_pose(cupboard_door, closed, [X1, Y1, _]),
    articulations:handle_position(cupboard_door, 1.9, [HX1, HY1, _]),
    assertion(X1 > X0 + 0.1),
    D0 is sqrt((HX0 - X0)**2 + (HY0 - Y0)**2),
    D1 is sqrt((HX1 - X1)**2 + (HY1 - Y1)**2),
    kb_reset.

:- end_tests(geometry).
