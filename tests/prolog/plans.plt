:- use_module(library(plunit)).
:- use_module('../../prolog/plans').
:- use_module('../../prolog/executive').

:- begin_tests(plans).

test(plan_library_is_well_formed) :-
    plan_check.

test(picked_up_has_figure_4_slots, [nondet, true(Prepare == [enclosing_entity_opened])]) :-
    plan_slot(entity_picked_up, prepare, P),
    findall(N, (member(G, P), functor(G, N, _)), Prepare).

test(picked_up_recovers_its_failures, [nondet, true(Kinds == [entity_lost, grip_failure, location_unreachable,
                                                                navigation_blocked])]) :-
    plan_slot(entity_picked_up, recover, Kinds0),
    msort(Kinds0, Kinds).

test(each_declared_kind_has_its_recovery, [nondet, true(Missing == [])]) :-
    plan_slot(entity_picked_up, recover, Kinds),
    plan_slot(entity_picked_up, recovery, Recoveries),
    findall(K, ( member(K, Kinds), \+ memberchk(recovery(K, _, _), Recoveries) ), Missing).

test(no_such_slot, throws(error(domain_error(plan_slot, no_such_slot), _))) :-
    plan_slot(entity_picked_up, no_such_slot, _).

test(lift_monitors_entity_lost, [nondet, true(Kind == entity_lost)]) :-
    plan_slot(entity_lifted, monitor, [Kind-_|_]).

test(subgoals_of_pick_up, true(Subs == [container_tidied, enclosing_entity_opened, entity_gripped,
                                        entity_lifted, entity_retracted, perceive,
                                        robot_at_grip_pose])) :-
    findall(S, subgoal_of(entity_picked_up, S), Subs).

test(set_the_table_hierarchy_is_deep, true(Depth >= 7)) :-
    hierarchy_depth(set_the_table, [], Depth).

test(levels_of_abstraction, true(Levels == [activity, basic_goal, basic_manipulation, higher_level])) :-
    setof(L, N^goal_level(N, L), Levels).

test(a_wide_place_is_looked_over_in_views, true(Pans-Narrow == [Left, Right]-[0.0])) :-
    heuristics:view_pans(worktop, [Left, Right]),     % the 2.4 m worktop
    Left > 0.2, Right =:= -Left,
    heuristics:view_pans(cupboard, Narrow),
    Pans = [Left, Right].

% The view pose of a place where the base does not fit (an obstacle on the floor there):
% one beside it along the face, looking the same way; the usual one where none fits.
test(a_place_is_looked_at_from_beside_an_obstacle,
     [ cleanup(geometry_disconnect),
       true(Checks == [usual_where_free, beside, same_heading, usual_where_none_fits]) ]) :-
    heuristics:view_pose(open_shelf, [X0, Y0, Yaw0], _),
    geometry_disconnect,
    heuristics:view_pose(open_shelf, Unknown, _),
    ( Unknown == [X0, Y0, Yaw0] -> C0 = usual_where_free ; C0 = moved ),
    format(atom(Blocked), "lambda x, y: (x - ~w)**2 + (y - ~w)**2 > 0.25**2", [X0, Y0]),
    py_call(builtins:eval(Blocked, py{}), Free),
    py_call(types:'SimpleNamespace'(base_pose_free=Free), Oracle),
    geometry_connect(Oracle),
    heuristics:view_pose(open_shelf, [X1, Y1, Yaw1], _),
    (   (X1 - X0)**2 + (Y1 - Y0)**2 > 0.25**2, abs((X1 - X0)*cos(Yaw0) + (Y1 - Y0)*sin(Yaw0)) < 1e-6
    ->  C1 = beside ; C1 = not_beside ),
    ( abs(Yaw1 - Yaw0) < 1e-9 -> C2 = same_heading ; C2 = turned ),
    py_call(builtins:eval("lambda x, y: False", py{}), None),
    py_call(types:'SimpleNamespace'(base_pose_free=None), Nowhere),
    geometry_connect(Nowhere),
    heuristics:view_pose(open_shelf, P3, _),
    ( P3 == [X0, Y0, Yaw0] -> C3 = usual_where_none_fits ; C3 = moved ),
    Checks = [C0, C1, C2, C3].

test(no_search_behind_a_door_the_robot_cannot_open,
     true(Places == [cupboard, open_shelf, table, worktop, drawer, drawer_2, plate_shelf])) :-
    heuristics:designator_id(some(entity, [type(cup)]), D),
    findall(P, heuristics:search_place(D, P), Places).      % not the dishwasher

% Cups are kept in the cupboard and on the open shelf. With a plate in a hand and the
% cupboard's door closed, the open shelf is looked at first (the closed drawers come
% last of the other places); with the door open, or the hands empty, the cupboard
% keeps its place first.
test(open_places_are_searched_first_while_a_hand_holds_something,
     true(Orders == [empty-[cupboard, open_shelf], closed-[open_shelf, cupboard],
                     open-[cupboard, open_shelf]])) :-
    kb_reset,
    heuristics:designator_id(some(entity, [type(cup)]), D),
    findall(P, heuristics:search_place(D, P), [E1, E2|_]),
    belief_percepts([_{type: plate, pose: [2.5, 1.2, 0.76, 0.0], properties: _{colour: white},
                       name: @(none)}], 1.0, [Plate]),
    belief_objects:belief_holding(left, Plate),
    findall(P, heuristics:search_place(D, P), [C1, C2|Rest]),
    append(_, [drawer, drawer_2], Rest),
    belief_percepts([_{type: door, pose: [4.0, 3.5, 0.6, 0.0], properties: _{angle: 1.2},
                       name: cupboard_door}], 2.0, _),
    findall(P, heuristics:search_place(D, P), [O1, O2|_]),
    Orders = [empty-[E1, E2], closed-[C1, C2], open-[O1, O2]],
    kb_reset.

test(sweeping_the_camera_points_it_at_each_pan, true(Subs == [camera_pointed, camera_swept])) :-
    findall(S, subgoal_of(camera_swept, S), Subs).

test(basic_goal_plan, true(X =:= 1.0)) :-
    goal_plan(robot_turned(0.5), with_failure_handling(seq([perform(base_turn, _)]), _)),
    goal_plan(robot_at_pose([1.0, 2.0, 0.0]), with_failure_handling(seq([perform(base_navigate, Params)]), _)),
    get_dict(x, Params, X).

% A plate seen on the floor is driven around: its footprint goes to the drive as a
% rectangle to avoid; a plate in a hand is not in the way.
test(a_thing_on_the_floor_is_avoided_by_the_drive, [ cleanup(kb_reset),
     true(Avoid-Held == [[2.5, 1.9, 0.12, 0.12]]-[]) ]) :-
    kb_reset,
    belief_percepts([_{type: plate, pose: [2.5, 1.9, 0.01, 0.0], properties: _{colour: red}, name: none}],
                    1.0, [Plate]),
    goal_plan(robot_at_pose([1.0, 2.0, 0.0]), with_failure_handling(seq([perform(base_navigate, Params)]), _)),
    get_dict(avoid, Params, Avoid),
    belief_holding(left, Plate),
    goal_plan(robot_at_pose([1.0, 2.0, 0.0]), with_failure_handling(seq([perform(base_navigate, P2)]), _)),
    get_dict(avoid, P2, Held).

% A standing pose on the fallen plate (chosen only where no free one serves): the base
% drives there and pushes it aside, so the plate is not avoided on that drive.
test(a_thing_where_the_base_is_to_stand_is_not_avoided, [ cleanup(kb_reset),
     true(Avoid == []) ]) :-
    kb_reset,
    belief_percepts([_{type: plate, pose: [2.5, 1.9, 0.01, 0.0], properties: _{colour: red}, name: none}],
                    1.0, _),
    goal_plan(robot_at_pose([2.3, 1.8, 0.0]), with_failure_handling(seq([perform(base_navigate, Params)]), _)),
    get_dict(avoid, Params, Avoid).

% The drawer is pulled with the right hand, or with the left while the right holds a cup.
test(a_drawer_is_pulled_with_the_free_hand, [ cleanup(kb_reset), true(Hands == [right, left]) ]) :-
    kb_reset,
    heuristics:articulation_hand(drawer, H1),
    robot_state_update(_{time: 1.0, hand_positions: _{left: [1.0, 1.0, 1.0], right: [1.2, 1.0, 1.0]}}),
    belief_percepts([_{type: cup, pose: [1.2, 1.0, 1.0, 0.0], properties: _{colour: red}, name: none}],
                    1.0, [Cup]),
    belief_holding(right, Cup),
    heuristics:articulation_hand(drawer, H2),
    Hands = [H1, H2].

% A fork fallen on the floor in front of the open drawer: the robot stands beside the
% fork to push the drawer shut, and pushes beside the handle with the hand for which
% the push lies outwards of its shoulder (not at the handle itself).
test(a_drawer_is_pushed_from_beside_a_fallen_thing,
     [ cleanup(kb_reset), true(Checks == [clear, beside_handle, outwards]) ]) :-
    kb_reset,
    belief_percepts([ _{type: drawer, pose: [2.0, 3.007, 0.72, 0.0], properties: _{opening: 0.3}, name: drawer},
                      _{type: fork, pose: [2.2, 2.72, 0.01, 0.0], properties: _{status: clean}, name: none} ],
                    1.0, _),
    heuristics:drawer_push(drawer, Hand, [BX, BY, _], [SX, _, _], _, _),
    (   navigation_heuristics:floor_free(BX, BY) -> C1 = clear ; C1 = on_the_fork ),
    (   abs(SX - 2.0) >= 0.2 -> C2 = beside_handle ; C2 = at_handle ),
    (   Hand == left -> Shoulder is BX - 0.22 ; Shoulder is BX + 0.22 ),
    (   (Hand == left -> SX =< Shoulder + 0.01 ; SX >= Shoulder - 0.01) -> C3 = outwards ; C3 = across ),
    Checks = [C1, C2, C3].

% Alice's plate spot is littered and nowhere else at her seat is a plate's place: the
% carrying plan still chooses a hand (one that reaches the plate), so that it runs and
% its put-down finds the spot taken, which the carrying plan's recovery clears; failing
% the choice of hand would fail the plan before its recovery could run.
test(a_littered_spot_leaves_the_choice_of_hand_to_the_grip,
     [ cleanup(kb_reset), true(Kind == location_occupied) ]) :-
    kb_reset,
    belief_percepts([ _{type: plate, pose: [4.3, 3.57, 0.52, 0.0], properties: _{colour: red, status: clean}, name: none},
                      _{type: cup, pose: [2.5, 0.91, 0.79, 0.0], properties: _{colour: yellow, status: dirty}, name: none} ],
                    1.0, [Plate, _]),
    table_setting_heuristics:cover_designators(alice, plate, _, _, At),
    heuristics:designator_id(At, Location),
    designator_create(some(entity, [type(plate)]), Entity),
    designator_bind(Entity, Plate),
    heuristics:carry_hand(Entity, Location, Hand),
    memberchk(Hand, [left, right]),
    catch(( heuristics:put_down_place(Location, Entity, Hand, _, _), Kind = none ),
          plan_failure(Kind, _), true).

% A thing no longer believed (two percepts of one cup merged, the other name gone) that
% a plan names: the plan fails with object_not_found, which the plans recover; it is
% not an error that ends the run.
test(a_thing_no_longer_believed_fails_the_plan_as_not_found,
     [ cleanup(kb_reset), true(Kind-Holds == object_not_found-false) ]) :-
    kb_reset,
    executive:executive_plan("entity_perceived(some(entity, [name(cup_99)]))", Plan),
    Kind = Plan.failure.kind,
    (   executive:executive_holds("entity_at_location(some(entity, [name(cup_99)]), some(location, [on(table)]))")
    ->  Holds = true
    ;   Holds = false
    ).

test(unknown_goal, throws(error(existence_error(plan, fly_to_the_moon), _))) :-
    goal_plan(fly_to_the_moon, _).

test(plan_dict_of_a_plan, true(Op == with_failure_handling)) :-
    goal_plan(arms_idle, P),
    plan_dict(P, D),
    get_dict(op, D, Op).

% A full pot at the back of the sink, under the tap's spout: both hands lift it straight
% up until its bottom clears the sink's rim, draw it level towards the robot (out from
% under the spout, which a rise from there would hit), and only then lift it higher.
test(a_pot_is_drawn_out_from_under_the_tap_before_it_rises,
     [ cleanup(kb_reset), true(Checks == [over_the_rim, level_towards_the_robot, then_up]) ]) :-
    kb_reset,
    robot_state_update(_{time: 1.0, base: [1.4, 3.04, 1.5708],
                         hand_positions: _{left: [1.255, 3.75, 0.865], right: [1.545, 3.75, 0.865]}}),
    belief_percepts([_{type: cooking_pot, pose: [1.4, 3.75, 0.82, 0.0], properties: _{status: clean}, name: none}],
                    1.0, [Pot]),
    designator_create(some(entity, [type(cooking_pot)]), Entity),
    designator_bind(Entity, Pot),
    belief_holding(both, Pot),
    heuristics:two_hand_lift(Entity, [[UX, UY, UZ]-_, [DX, DY, DZ]-_, [LX, LY, LZ]-_], _),
    (   UZ - 0.865 >= 0.9 + 0.03 - 0.75 - 1e-6, abs(UX - 1.255) < 1e-6, abs(UY - 3.75) < 1e-6
    ->  C1 = over_the_rim ; C1 = not_over_the_rim ),
    (   abs(DZ - UZ) < 1e-6, UY - DY >= 0.12, abs(DX - UX) < 1e-3
    ->  C2 = level_towards_the_robot ; C2 = not_level ),
    (   LZ > DZ + 0.05, abs(LY - DY) < 1e-6, abs(LX - DX) < 1e-6
    ->  C3 = then_up ; C3 = not_up ),
    Checks = [C1, C2, C3].

% A spoon let go of from above: the hand withdraws straight up, or, where that is out of
% reach, up by half as much and back towards the robot.
test(a_hand_withdraws_up_or_back_towards_the_robot,
     [ cleanup(kb_reset), true(Checks == [up, back_and_up]) ]) :-
    kb_reset,
    robot_state_update(_{time: 1.0, base: [2.0, 2.93, 1.5708],
                         hand_positions: _{left: [1.8, 3.2, 0.95], right: [2.24, 3.68, 0.95]}}),
    belief_percepts([_{type: wooden_spoon, pose: [2.24, 3.68, 0.91, 0.0], properties: _{status: clean}, name: none}],
                    1.0, [Spoon]),
    designator_create(some(entity, [type(wooden_spoon)]), Entity),
    designator_bind(Entity, Spoon),
    heuristics:retreat_positions(right, Entity, [[X1, Y1, Z1], [X2, Y2, Z2]], _),
    (   abs(X1 - 2.24) + abs(Y1 - 3.68) < 1e-6, Z1 > 0.95 -> C1 = up ; C1 = not_up ),
    (   abs(X2 - 2.24) < 1e-6, Y2 < 3.68 - 0.05, Z2 > 0.95, Z2 < Z1
    ->  C2 = back_and_up ; C2 = not_back ),
    Checks = [C1, C2].

% A pot held close in front of the robot, to be poured into the colander on the worktop:
% the robot does not stand nearer the colander than it stands to reach it (its base
% would touch the worktop); the arms reach forward instead.
test(a_two_hand_pour_stands_no_nearer_than_the_standing_pose, [ cleanup(kb_reset), true(Nearer =< 1.0e-9) ]) :-
    kb_reset,
    robot_state_update(_{time: 1.0, base: [2.7, 2.95, 1.5708],
                         hand_positions: _{left: [2.555, 3.3, 1.29], right: [2.845, 3.3, 1.29]}}),
    belief_percepts([ _{type: cooking_pot, pose: [2.7, 3.3, 1.25, 0.0], properties: _{status: clean}, name: none},
                      _{type: colander, pose: [1.4, 3.68, 0.95, 0.0], properties: _{status: clean}, name: none} ],
                    1.0, [Pot, Colander]),
    designator_create(some(entity, [type(cooking_pot)]), From), designator_bind(From, Pot),
    designator_create(some(entity, [type(colander)]), To), designator_bind(To, Colander),
    belief_holding(both, Pot),
    heuristics:two_hand_pouring_pose(From, To, [X, Y, _]),
    standing_pose_heuristics:standing_pose_for_point([1.4, 3.68], both, [PX, PY, Yaw]),
    Nearer is (X - PX)*cos(Yaw) + (Y - PY)*sin(Yaw).

test(malformed_control_structure, throws(error(domain_error(control_structure, dance(x)), _))) :-
    plan_dict(seq([dance(x)]), _).

test(bad_plan_clause_names_file_and_line, [ setup(load_bad_plan(File)),
                                            cleanup(unload_file(File)),
                                            throws(error(plan_error(juggle(_), File:3, _), _)) ]) :-
    plan_check.

test(plan_clause_without_level_names_file_and_line,
     [ setup(load_plan_text("plans:plan(juggle, plan{subgoals: seq([])}).", File)),
       cleanup(unload_file(File)),
       throws(error(plan_error(juggle, File:3, existence_error(plan_slot, level)), _)) ]) :-
    plan_check.

test(plan_naming_a_missing_heuristic_names_file_and_line,
     [ setup(load_plan_text("plans:plan(juggle(X), plan{level: basic_manipulation, inputs: [ball-X], heuristics: [ball_weight(X, _)], subgoals: seq([])}).", File)),
       cleanup(unload_file(File)),
       throws(error(plan_error(juggle(_), File:3, existence_error(heuristic, ball_weight/2)), _)) ]) :-
    plan_check.

% hand_position/2 exists in heuristics/core.pl, but plans may name only what the facade
% exports.
test(plan_naming_an_unexported_heuristic_names_file_and_line,
     [ setup(load_plan_text("plans:plan(juggle(X), plan{level: basic_manipulation, inputs: [ball-X], subgoals: for_each(hand_position(X, _), seq([]))}).", File)),
       cleanup(unload_file(File)),
       throws(error(plan_error(juggle(_), File:3, existence_error(heuristic, hand_position/2)), _)) ]) :-
    plan_check.

test(plan_naming_a_library_or_module_qualified_heuristic_passes,
     [ setup(load_plan_text("plans:plan(juggle(X), plan{level: basic_manipulation, inputs: [ball-X], heuristics: [member(X, [a]), Y is 1 + 1, lists:last([Y], _)], subgoals: seq([])}).", File)),
       cleanup(unload_file(File)) ]) :-
    plan_check.

:- end_tests(plans).

hierarchy_depth(Goal, Path, Depth) :-
    (   memberchk(Goal, Path)
    ->  Depth = 0
    ;   aggregate_all(max(D), ( subgoal_of(Goal, Sub), hierarchy_depth(Sub, [Goal|Path], D) ), Max)
    ->  Depth is Max + 1
    ;   Depth = 1
    ).

load_bad_plan(File) :-
    tmp_file_stream(text, File, Out),
    format(Out, ":- multifile plans:plan/2.~n~n", []),
    format(Out, "plans:plan(juggle(X), plan{level: basic_manipulation, inputs: [ball-X], subgoals: seq([spin(X)])}).~n", []),
    close(Out),
    load_files(File, [module(user)]).

load_plan_text(Clause, File) :-
    tmp_file_stream(text, File, Out),
    format(Out, ":- multifile plans:plan/2.~n~n~w~n", [Clause]),
    close(Out),
    load_files(File, [module(user)]).
