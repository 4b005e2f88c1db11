:- use_module(library(plunit)).

:- begin_tests(designators, [cleanup(kb_reset)]).

percept(Type, Pose, Props, _{type: Type, pose: Pose, properties: Props, name: none}).

% The kitchen as the robot would see it: two cups on the cupboard's upper shelf, two
% plates below, a dirty cup in the dishwasher, a pot on the worktop, a fork in the drawer.
kitchen :-
    kb_reset,
    percept(cup, [4.3, 3.57, 0.95, 0.0], _{colour: red, status: clean}, C1),
    percept(cup, [4.3, 3.93, 0.95, 0.0], _{colour: blue, status: clean}, C2),
    percept(plate, [4.3, 3.57, 0.52, 0.0], _{colour: white, status: clean}, P1),
    percept(plate, [4.3, 3.93, 0.52, 0.0], _{colour: green, status: clean}, P2),
    percept(cup, [0.49, 3.68, 0.55, 0.0], _{colour: red, status: dirty}, C3),
    percept(cooking_pot, [2.0, 3.43, 0.98, 0.0], _{status: clean}, Pot),
    percept(fork, [2.0, 3.53, 0.70, 0.0], _{status: clean}, F),
    belief_percepts([C1, C2, P1, P2, C3, Pot, F], 1.0, _).

% ---------------------------------------------------------------- entities

test(entity_by_type, all(C == [cup_3, cup_2, cup_1])) :-
    kitchen,
    designator_solution(some(entity, [type(cup)]), C).

test(clean_cup, all(C == [cup_2, cup_1])) :-
    kitchen,
    designator_solution(some(entity, [type(cup), status(clean)]), C).

test(by_colour, all(C == [cup_3, cup_1])) :-
    kitchen,
    designator_solution(some(entity, [type(cup), colour(red)]), C).

test(functional, all(O == [cooking_pot_1, cup_3, cup_2, cup_1])) :-
    kitchen,
    designator_solution(some(entity, [can(contain_liquid), not(type(device))]), O).

test(on_furniture, all(O == [cooking_pot_1])) :-
    kitchen,
    designator_solution(some(entity, [on(worktop)]), O).

test(in_container, all(O == [plate_2, plate_1, cup_2, cup_1])) :-
    kitchen,
    designator_solution(some(entity, [in(cupboard)]), O).

test(on_a_designated_place, all(O == [fork_1])) :-
    kitchen,
    designator_solution(some(entity, [in(some(entity, [type(drawer)]))]), O).

test(near_closest_first, all(C == [cup_2, cup_1])) :-
    kitchen,
    designator_solution(some(entity, [type(cup), near([4.3, 4.0, 0.95])]), C).

test(preferred_entities, all(C == [cup_1])) :-
    kitchen,
    designator_solution(some(entity, [type(cup), status(clean),
                                      matches(preferred_entities(alice))]), C).

test(preferred_entities_bob, all(C == [cup_2])) :-
    kitchen,
    designator_solution(some(entity, [type(cup), status(clean),
                                      matches(preferred_entities(bob))]), C).

test(figure_5_unused_plate, all(P == [plate_2, plate_1])) :-
    kitchen,                        % no red plate: any unused plate will do
    designator_solution(some(entity, [type(plate), status(unused),
                                      matches(preferred_entities(alice))]), P).

test(preferred_first_then_others, all(C == [cup_3, cup_1, cup_2])) :-
    kitchen,
    designator_solution(some(entity, [type(cup), preferred_by(alice)]), C).

test(no_match, fail) :-
    kitchen,
    designator_solution(some(entity, [type(glass)]), _).

test(flat_surface_is_furniture, nondet) :-
    kitchen,
    designator_solution(some(entity, [can(flat_surface)]), table).

test(stale_object_left_out, all(C == [cup_2])) :-
    kitchen,
    object_moved(cup_1),
    designator_solution(some(entity, [type(cup), status(clean)]), C).

test(out_of_reach_object_comes_last, all(C == [cup_1, cup_2])) :-
    kitchen,
    object_unreached(cup_2),
    designator_solution(some(entity, [type(cup), status(clean)]), C).

test(out_of_reach_until_believed_elsewhere, all(C == [cup_2, cup_1])) :-
    kitchen,
    object_unreached(cup_2),
    percept(cup, [4.3, 3.87, 0.95, 0.0], _{colour: blue, status: clean}, P),
    belief_percepts([P], 2.0, _),            % seen 6 cm along the board
    \+ object_out_of_reach(cup_2),
    designator_solution(some(entity, [type(cup), status(clean)]), C).

% The only pot, dropped by a wet gripper, is still a pot to look for where it is: the
% search looks further only for a thing no trajectory reached (a plate askew on a shelf).
test(a_thing_beyond_reach_sends_the_search_further, true(Answers == [grip-yes, reach-no])) :-
    findall(How-Answer,
            ( member(How, [grip, reach]),
              kitchen,
              object_unreached(cooking_pot_1, How),
              designator_create(some(entity, [type(cooking_pot)]), Pot),
              (   heuristics:entity_match_within_reach(Pot)
              ->  Answer = yes ; Answer = no ) ),
            Answers).

test(last_seen_before_it_moved, all(C == [cup_1])) :-
    kitchen,
    object_moved(cup_1),
    entity_last_seen([type(cup), status(clean)], C).

test(a_search_starts_where_the_thing_was_last_seen, true(Places = [table, cupboard|_])) :-
    kitchen,
    percept(cup, [2.5, 1.2, 0.79, 0.0], _{colour: green, status: clean}, C),
    belief_percepts([C], 2.0, _),
    beliefs:object_location(Cup, on(table)),
    object_moved(Cup),
    heuristics:designator_id(some(entity, [type(cup), colour(green)]), D),
    findall(P, heuristics:search_place(D, P), Places).

% ---------------------------------------------------------------- identity

test(bind_and_reference, R == cup_2) :-
    kitchen,
    designator_create(some(entity, [type(cup), status(clean)]), D),
    designator_bind(D, cup_2),
    designator_reference(D, R).

test(reference_first, Cs == [cup_1, cup_2]) :-
    kitchen,
    designator_create(some(entity, [type(cup), status(clean)]), D),
    designator_bind(D, cup_1),
    findall(C, designator_solution(D, C), Cs).

test(moved_object_invalidates_reference, fail) :-
    kitchen,
    designator_create(some(entity, [type(cup)]), D),
    designator_bind(D, cup_2),
    object_moved(cup_2),
    designator_reference(D, _).

test(reference_expires_unless_seen, fail) :-
    kitchen,
    designator_create(some(entity, [type(cup)]), D),
    designator_bind(D, cup_2),
    robot_state_update(_{time: 100.0}),
    designator_reference(D, _).

test(reference_of_a_held_thing_renewed, R == cup_2) :-
    kitchen,
    designator_create(some(entity, [type(cup)]), D),
    designator_bind(D, cup_2),
    robot_state_update(_{time: 50.0, hand_positions: _{left: [4.3, 3.9, 0.95], right: [4.3, 3.6, 0.95]}}),
    belief_holding(left, cup_2),
    robot_state_update(_{time: 100.0}),
    designator_reference(D, cup_2),          % carried for 50 s: still known, and renewed
    belief_released(left),
    robot_state_update(_{time: 110.0}),
    designator_reference(D, R).

% Told that a thing in a hand moved: it did not (it moved with the hand); the designator
% that took it keeps it, one that matched it while it was held lets go.
test(a_held_thing_stays_with_the_designator_that_took_it,
     true(Refs-Stale == [cup_2, none]-false)) :-
    kitchen,
    designator_create(some(entity, [type(cup)]), Took),
    designator_bind(Took, cup_2),
    robot_state_update(_{time: 5.0, hand_positions: _{left: [4.3, 3.9, 0.95], right: [4.3, 3.6, 0.95]}}),
    format(string(Held), "belief_holding(left, ~w)", [Took]),
    executive:executive_tell(Held, ok),
    designator_create(some(entity, [type(cup)]), Matched),
    designator_bind(Matched, cup_2),
    format(string(T1), "object_moved(~w)", [Took]),
    format(string(T2), "object_moved(~w)", [Matched]),
    executive:executive_tell(T1, ok),
    executive:executive_tell(T2, ok),
    (   beliefs:object_stale(cup_2) -> Stale = true ; Stale = false ),
    findall(R, ( member(D, [Took, Matched]),
                 ( designator_reference(D, R0) -> R = R0 ; R = none ) ), Refs).

% Alice's fork put down at a spot of Bob's cover (parked there while her spot is
% cleared) no longer fits the description "not in the cover of another", yet the robot
% knows what it put there: the thing the designator's plan picked up.
test(a_thing_put_down_where_it_no_longer_fits_is_placed_all_the_same,
     true(Placed-P == ok-[X, Y])) :-
    kitchen,                                          % fork_1 in the drawer
    designator_create(some(entity, [type(fork), not(in_cover_of_other(alice))]), Fork),
    designator_bind(Fork, fork_1),
    robot_state_update(_{time: 5.0, hand_positions: _{left: [2.0, 3.53, 0.75], right: [4.3, 3.6, 0.95]}}),
    format(string(Held), "belief_holding(left, ~w)", [Fork]),
    executive:executive_tell(Held, ok),
    locations:cover_location(seat_east, class(fork), [X, Y, Z]),
    belief_released(left),
    object_placed(fork_1, [X, Y, Z], 0.02),          % as a first telling would
    \+ designator_reference(Fork, _),               % where it lies, it fits no more
    format(string(Told), "belief_placed(~w, ~q)", [Fork, [X, Y, Z]]),
    executive:executive_tell(Told, Placed),
    object_pose(fork_1, [PX, PY|_]),
    P = [PX, PY].

test(old_reference_renewed_when_seen, R == cup_2) :-
    kitchen,
    designator_create(some(entity, [type(cup)]), D),
    designator_bind(D, cup_2),
    percept(cup, [4.3, 3.93, 0.95, 0.0], _{}, P),
    belief_percepts([P], 95.0, _),
    robot_state_update(_{time: 100.0}),
    designator_reference(D, R).

test(reference_checked_against_description, fail) :-
    kitchen,
    designator_create(some(entity, [type(cup), status(clean)]), D),
    designator_bind(D, cup_2),
    percept(cup, [4.3, 3.93, 0.95, 0.0], _{status: dirty}, P),
    belief_percepts([P], 2.0, _),
    designator_reference(D, _).

test(invalidate, fail) :-
    kitchen,
    designator_create(some(entity, [type(cup)]), D),
    designator_bind(D, cup_2),
    designator_invalidate(D),
    designator_reference(D, _).

test(extend_equates_and_newest_is_used, true(Cs-New-R == [cup_1]-New-cup_1)) :-
    kitchen,
    designator_create(some(entity, [type(cup)]), D),
    designator_bind(D, cup_1),
    designator_extend(D, [colour(red), status(clean)], New),
    designator_current(D, New),
    designator_reference(New, R),
    findall(C, designator_solution(D, C), Cs).

test(extend_drops_reference_that_no_longer_fits, fail) :-
    kitchen,
    designator_create(some(entity, [type(cup)]), D),
    designator_bind(D, cup_2),
    designator_extend(D, [colour(red)], New),
    designator_reference(New, _).

test(next_solution_without_open_query, S == cup_1) :-
    kitchen,
    designator_next_solution(some(entity, [type(cup)]), [cup_3, cup_2], S).

test(next_location_moves_on, true(D >= 0.05)) :-
    kitchen,
    L = some(location, [on(table)]),
    designator_solution(L, First), !,
    designator_next_solution(L, [First], Next),
    location_distance(First, Next, D).

% A person's colour strictly: alice (red) has no red plate among those seen.
test(fits_preferences_strictly, fail) :-
    kitchen,
    designator_solution(some(entity, [type(plate), fits_preferences_of(alice)]), _).

test(fits_preferences_a_thing_without_colour, true(F == fork_1)) :-
    kitchen,
    designator_solution(some(entity, [type(fork), fits_preferences_of(alice)]), F), !.

% A plate at bob's cover is taken for nobody else; for bob it is his.
test(in_cover_of_another, true(Others-Bobs == [plate_3]-[])) :-
    kitchen,
    cover_location(seat_east, class(plate), [X, Y, Z]),
    CZ is Z + 0.0125,
    percept(plate, [X, Y, CZ, 0.0], _{colour: white, status: clean}, P),
    belief_percepts([P], 2.0, _),
    findall(O, designator_solution(some(entity, [type(plate), in_cover_of_other(alice)]), O), Others),
    findall(O, designator_solution(some(entity, [type(plate), in_cover_of_other(bob)]), O), Bobs).

% ---------------------------------------------------------------- locations

test(cover_location_of_plate, P == [2.5, 0.91, 0.74]) :-
    kitchen,
    designator_solution(some(location, [on(table),
                                        at(preferred_seating_location(alice, table)),
                                        matches(entity_cover_location(plate_1))]), P), !.

test(cover_layout_fork_left_knife_right, true(XF < XP)) :-
    kitchen,
    percept(fork, [2.0, 3.55, 0.70, 0.0], _{}, _),
    cover_location(seat_south, class(fork), [XF, _, _]),
    cover_location(seat_south, class(plate), [XP, _, _]),
    cover_location(seat_south, class(knife), [XK, _, _]),
    XK > XP.

test(cover_for_a_class, P == [2.67, 1.08, 0.74]) :-
    kitchen,
    designator_solution(some(location, [on(table),
                                        at(preferred_seating_location(alice, table)),
                                        matches(entity_cover_location(cup))]), P), !.

test(cover_of_east_seat_faces_west, true(X < 3.2)) :-
    kitchen,
    designator_solution(some(location, [at(preferred_seating_location(bob, table)),
                                        matches(entity_cover_location(plate_1))]),
                        [X, _, _]), !.

test(occupied_cover_spot_gives_a_nearby_one, P == [2.46, 0.91, 0.74]) :-
    kitchen,
    percept(glass, [2.65, 0.91, 0.80, 0.0], _{}, G),
    belief_percepts([G], 2.0, _),
    designator_solution(some(location, [at(preferred_seating_location(alice, table)),
                                        matches(entity_cover_location(plate_1))]), P), !.

test(cover_spot_taken_throws_location_occupied,
     throws(plan_failure(location_occupied, _))) :-
    kitchen,
    percept(bowl, [2.5, 0.91, 0.78, 0.0], _{}, B),
    belief_percepts([B], 2.0, _),
    designator_solution(some(location, [at(preferred_seating_location(alice, table)),
                                        matches(entity_cover_location(plate_1))]), _).

% Alice's plate, put down 4 cm off its spot towards the fork's: the fork's spot is
% free all the same (as chosen and on arrival), and the plate is no litter of it (the circles a plate and a long
% fork are judged by overlap; the cover's layout keeps them apart).
test(a_cover_plate_beside_the_fork_spot_is_no_litter, true(Spot-Litter-Free == true-[]-true)) :-
    kitchen,
    locations:cover_location(seat_south, plate_1, [PX, PY, PZ]),
    locations:cover_location(seat_south, fork_1, [FX, FY, FZ]),
    D is sqrt((FX - PX)**2 + (FY - PY)**2),
    X is PX + 0.04*(FX - PX)/D, Y is PY + 0.04*(FY - PY)/D, Z is PZ + 0.0125,
    percept(plate, [X, Y, Z, 0.0], _{colour: red, status: clean}, P),
    belief_percepts([P], 2.0, [Plate]),
    Cover = some(location, [at(preferred_seating_location(alice, table)),
                            matches(entity_cover_location(fork_1))]),
    (   designator_solution(Cover, [SX, SY, _]),
        sqrt((SX - FX)**2 + (SY - FY)**2) < 0.05
    ->  Spot = true
    ;   Spot = false
    ), !,
    designator_create(some(entity, [type(fork)]), Fork),
    designator_bind(Fork, fork_1),
    designator_create(Cover, CoverId),
    findall(T, heuristics:location_litter(CoverId, Fork, T), Litter0),
    exclude(==(fork_1), Litter0, Litter1),
    (   memberchk(Plate, Litter1) -> Litter = Litter1 ; Litter = [] ),
    (   heuristics:location_free([FX, FY, FZ], Fork) -> Free = true ; Free = false ).

test(free_spot_on_littered_table, true(Free)) :-
    kitchen,
    designator_solution(some(location, [on(table), for(cup_1)]), [X0, Y0, _]), !,
    percept(glass, [X0, Y0, 0.80, 0.0], _{}, G),
    belief_percepts([G], 2.0, _),
    designator_solution(some(location, [on(table), for(cup_1)]), [X, Y, Z]), !,
    Free = ( Z =:= 0.74, sqrt((X-X0)**2 + (Y-Y0)**2) >= 0.075 ).

% A pot on the table: a spot for a glass beside it keeps clear of its handles, which
% stick out beyond its rim, though the pot itself may stand with them over an edge.
test(free_spot_keeps_clear_of_handles, true(D >= 0.165 + 0.04)) :-
    kitchen,
    percept(cooking_pot, [2.5, 1.2, 0.74, 0.0], _{status: clean}, Pot),
    belief_percepts([Pot], 2.0, _),
    designator_solution(some(location, [on(table), near([2.5, 1.2]), for(glass)]), [X, Y, _]), !,
    D is sqrt((X - 2.5)**2 + (Y - 1.2)**2).

test(full_table_throws_location_occupied,
     throws(plan_failure(location_occupied, _))) :-
    kitchen,
    litter_table,
    designator_solution(some(location, [on(table), for(cooking_pot_1)]), _).

test(location_near_closest_first, true(D < 0.1)) :-
    kitchen,
    designator_solution(some(location, [on(table), near([3.0, 1.4])]), P), !,
    location_distance(P, [3.0, 1.4], D).

test(location_in_container, true(Z =:= 0.5)) :-
    kitchen,
    designator_solution(some(location, [in(cupboard), for(cup_1)]), [_, _, Z]), !.

test(worktop_spot_avoids_sink_and_hot_plate, true(\+ member(P, Bad))) :-
    kitchen,
    findall(P0, designator_solution(some(location, [on(worktop)]), P0), Ps),
    member(P, Ps),
    findall(Q, ( member(Q, Ps), Q = [X, _, _], ( abs(X - 1.4) < 0.25 ; abs(X - 2.7) < 0.15 ) ), Bad),
    !.

% The worktop (0.6 m deep, its front at y 3.38) is worked at from its front: the first
% spot for a robot standing there is in the middle of its depth, not at the front edge.
test(worktop_spot_in_the_middle_of_its_depth, true(abs(Y - 3.68) < 0.01)) :-
    kitchen,
    robot_state_update(_{time: 1.0, base: [1.7, 3.0, 1.5708]}),
    designator_solution(some(location, [on(worktop)]), [_, Y, _]), !.

test(worktop_spot_keeps_clear_of_switches, true(Near == [])) :-
    kitchen,
    findall(P, designator_solution(some(location, [on(worktop)]), P), Ps),
    Ps = [_|_],
    findall(S, devices:device_switch_position(_Device, S), Switches),
    findall(P, ( member(P, Ps), P = [X, Y, _],
                 member([SX, SY, _], Switches),
                 (X - SX)**2 + (Y - SY)**2 < 0.15**2 ), Near).

test(one_location_designator_for_two_put_downs, true(D >= 0.1)) :-
    kitchen,
    designator_create(some(location, [on(worktop)]), L),
    designator_create(some(entity, [type(fork)]), Fork),
    designator_bind(Fork, fork_1),
    designator_create(some(entity, [type(cooking_pot)]), Pot),
    designator_bind(Pot, cooking_pot_1),
    location_heuristics:location_point(L, Pot, [PX, PY, PZ]),      % L extended with for(cooking_pot_1)
    PZ1 is PZ + 0.07,
    belief_objects:object_update(cooking_pot_1, cooking_pot, [PX, PY, PZ1, 0.0], 2.0, []),
    location_heuristics:location_point(L, Fork, [X, Y, _]),        % not where the pot now stands
    D is sqrt((X - PX)**2 + (Y - PY)**2).

% A plate in the right hand, its cover spot taken by a dirty cup: it waits on the same
% table, at a free spot clear of the cup, while the hands clear the spot.
test(plate_parked_beside_a_littered_cover, true(Hand-D == right-true)) :-
    kitchen,
    percept(cup, [2.5, 0.91, 0.79, 0.0], _{colour: yellow, status: dirty}, Litter),
    belief_percepts([Litter], 2.0, [Cup]),
    designator_create(some(entity, [type(plate)]), Plate),
    designator_bind(Plate, plate_1),
    belief_objects:belief_holding(right, plate_1),
    designator_create(some(location, [on(table), at(preferred_seating_location(alice, table)),
                                      matches(entity_cover_location(plate))]), Cover),
    heuristics:parking_spot(Cover, Plate, Hand, Spot0),
    heuristics:designator_id(Spot0, Spot),
    location_heuristics:location_point(Spot, Plate, [X, Y, Z]),
    object_pose(Cup, [CX, CY, _, _]),
    (   Z =:= 0.74, sqrt((X - CX)**2 + (Y - CY)**2) > 0.15,
        \+ locations:location_holds([X, Y, Z], in_a_cover)      % nobody's spot
    ->  D = true
    ;   D = false
    ).

% The parked plate is let go of and gripped again with open fingers beside its rim: the
% spot keeps half the release opening and a finger's thickness more from the litter.
test(parked_plate_keeps_room_for_the_fingers, true(Room-Far == true-true)) :-
    kitchen,
    percept(cup, [2.5, 0.91, 0.79, 0.0], _{colour: yellow, status: dirty}, Litter),
    belief_percepts([Litter], 2.0, [Cup]),
    designator_create(some(entity, [type(plate)]), Plate),
    designator_bind(Plate, plate_1),
    belief_objects:belief_holding(right, plate_1),
    designator_create(some(location, [on(table), at(preferred_seating_location(alice, table)),
                                      matches(entity_cover_location(plate))]), Cover),
    heuristics:parking_spot(Cover, Plate, _, Spot0),
    Spot0 = some(location, Props),
    (   memberchk(clear_by(D), Props), D > 0.05 -> Room = true ; Room = false ),
    heuristics:designator_id(Spot0, Spot),
    location_heuristics:location_point(Spot, Plate, [X, Y, _]),
    object_pose(Cup, [CX, CY, _, _]),
    entities:entity_radius(plate_1, RP),
    entities:entity_radius(Cup, RC),
    (   sqrt((X - CX)**2 + (Y - CY)**2) >= RP + RC + D - 1e-6 -> Far = true ; Far = false ).

test(clear_by_keeps_a_spot_further_from_litter, true(Near-Far == true-true)) :-
    kitchen,
    percept(glass, [2.5, 1.1, 0.80, 0.0], _{}, G),
    belief_percepts([G], 2.0, [Glass]),
    entities:entity_radius(cup_1, RC),
    entities:entity_radius(Glass, RG),
    designator_solution(some(location, [on(table), near([2.5, 1.1]), for(cup_1)]), [X1, Y1, _]), !,
    designator_solution(some(location, [on(table), near([2.5, 1.1]), for(cup_1), clear_by(0.1)]),
                        [X2, Y2, _]), !,
    D1 is sqrt((X1 - 2.5)**2 + (Y1 - 1.1)**2),
    D2 is sqrt((X2 - 2.5)**2 + (Y2 - 1.1)**2),
    (   D1 < RC + RG + 0.1 -> Near = true ; Near = false ),
    (   D2 >= RC + RG + 0.1 -> Far = true ; Far = false ).

test(clear_by_must_be_a_distance, throws(error(domain_error(non_negative_distance, -1), _))) :-
    kitchen,
    designator_solution(some(location, [on(table), for(cup_1), clear_by(-1)]), _).

% Where no pose in front of a spot lets the base stand (rejected here, as an open
% drawer in front of the counter blocks them), the plate goes down at a spot of the
% same surface whose pose is free.
test(put_down_spot_with_a_free_standing_pose, true(Moved-Free == true-true)) :-
    kitchen,
    designator_create(some(entity, [type(plate)]), Plate),
    designator_bind(Plate, plate_1),
    belief_objects:belief_holding(right, plate_1),
    designator_create(some(location, [on(worktop)]), Worktop),
    heuristics:put_down_place(Worktop, Plate, right, P1, [SX, SY, _]),
    forall(( between(-10, 10, I), between(-4, 4, J) ),
           ( RX is SX + I*0.04, RY is SY + J*0.04,
             heuristics_memory:standing_pose_rejected_add(RX, RY) )),
    heuristics:put_down_place(Worktop, Plate, right, P2, [X2, Y2, _]),
    (   \+ heuristics_memory:standing_pose_rejected_near(X2, Y2) -> Free = true ; Free = false ),
    heuristics_memory:heuristics_memory_reset,
    P1 = [A1, B1|_], P2 = [A2, B2|_],
    (   sqrt((A1 - A2)**2 + (B1 - B2)**2) > 0.1 -> Moved = true ; Moved = false ).

% A plate lifted off a cupboard's board is drawn straight back until it is out of the
% cupboard (its far edge past the front); where the arm cannot, the base backs off
% with it as far as the hand had to come back.
test(plate_withdrawn_until_out_of_the_cupboard, true(Out-D == true-0.2)) :-
    kitchen,
    designator_create(some(entity, [type(plate)]), Plate),
    designator_bind(Plate, plate_1),
    robot_state_update(_{time: 10.0, base: [4.3, 3.0, 1.5708],
                         hand_positions: _{right: [4.3, 3.5, 0.64]}}),
    grasping_heuristics:record_grip(plate_1, right, grasp(top, 1.5708), [4.3, 3.5, 0.64]),
    belief_objects:belief_holding(right, plate_1),
    heuristics:retract_points(Plate, right, [OX, OY, OZ], _, _),
    object_pose(plate_1, [_, PY, _, _]),
    (   PY - (3.5 - OY) + 0.12 < 3.755 - 0.45/2 -> Out = true ; Out = OY ),
    grasping_heuristics:withdraw_distance(right, [OX, OY, OZ], D0),
    D is round(1000*D0)/1000.0.

% A thing that turned in the fingers as they closed leaves no arm pose at the carry
% pose beside the robot (its rim in the torso); the pose tried next holds it 0.1 m
% further out to the hand's side, whichever way the robot faces, and the plan of the
% carry tries the usual pose first.
test(carry_pose_widened_to_the_hand_s_side, true(L-R-Tried == [4.3, 1.1, 0.95]-[4.3, 0.9, 0.95]-true)) :-
    kitchen,
    robot_state_update(_{time: 10.0, base: [4.0, 1.0, 0.0]}),
    heuristics:carry_point_wide(left, [4.3, 1.0, 0.95], L0),
    heuristics:carry_point_wide(right, [4.3, 1.0, 0.95], R0),
    maplist([V0, V]>>(V is round(1000*V0)/1000.0), L0, L),
    maplist([V0, V]>>(V is round(1000*V0)/1000.0), R0, R),
    plans:plan(hand_at_carry_pose(left, [4.3, 1.0, 0.95], grasp(top, 0.0)), Slots),
    Plan = Slots.subgoals,
    Expected = try_in_order([ achieve(hand_at_pose(left, [4.3, 1.0, 0.95], grasp(top, 0.0))),
                              achieve(hand_at_pose(left, _, grasp(top, 0.0))) ]),
    (   subsumes_term(Expected, Plan) -> Tried = true ; Tried = Plan ).

% The hand takes a door's handle with the yaw of a grasp of the closed front, up to a
% door opened as far as the plans open it (1.4 rad); opened wider, it is turned on with
% the door, so that it meets the door as at the opening angle, 12 cm before the handle.
test(handle_turned_on_with_a_door_opened_wider, true(Same-Turned-Before == true-true-true)) :-
    kitchen,
    heuristics:handle_grip(cupboard_door, right, _, _, grasp(side, Yaw0)),
    belief_percepts([_{type: door, pose: [4.0, 3.5, 0.6, 0.0], properties: _{angle: 1.4},
                       name: cupboard_door}], 1.0, _),
    heuristics:handle_grip(cupboard_door, right, _, _, grasp(side, Yaw1)),
    belief_percepts([_{type: door, pose: [4.0, 3.5, 0.6, 0.0], properties: _{angle: 1.5},
                       name: cupboard_door}], 2.0, _),
    heuristics:handle_grip(cupboard_door, right, [AX, AY, _], [HX, HY, _], grasp(side, Yaw2)),
    (   abs(Yaw1 - Yaw0) < 1.0e-9 -> Same = true ; Same = Yaw1-Yaw0 ),
    (   abs(abs(Yaw2 - Yaw0) - 0.1) < 1.0e-6 -> Turned = true ; Turned = Yaw2-Yaw0 ),
    (   abs(HX - AX - 0.12*cos(Yaw2)) < 1.0e-6, abs(HY - AY - 0.12*sin(Yaw2)) < 1.0e-6
    ->  Before = true ; Before = false ).

% A plate seen lying on the floor where the robot would stand to take a cup: it stands
% where its footprint leaves the plate out.
test(grip_pose_leaves_out_a_thing_on_the_floor, true(Clear == true)) :-
    kitchen,
    designator_create(some(entity, [type(cup), colour(red)]), Cup),
    designator_bind(Cup, cup_1),
    standing_pose_heuristics:reachable_grip_standing_pose(Cup, right, [X1, Y1, _], _),
    percept(plate, [X1, Y1, 0.01, 0.0], _{colour: white, status: clean}, P),
    belief_percepts([P], 5.0, [Fallen]),
    object_location(Fallen, on(floor)),
    standing_pose_heuristics:reachable_grip_standing_pose(Cup, right, [X2, Y2, _], _),
    (   ( abs(X2 - X1) >= 0.32 + 0.12 ; abs(Y2 - Y1) >= 0.32 + 0.12 ) -> Clear = true ; Clear = [X2, Y2] ).

% A dirty cup standing on Alice's cup spot (litter) is not her cup: the cover's cup is
% still to be placed; a clean cup there is.
test(a_dirty_cup_on_the_spot_is_not_the_covers_cup, true(Dirty-Clean == false-true)) :-
    kitchen,
    locations:cover_location(seat_south, cup_1, [X, Y, Z]),
    percept(cup, [X, Y, Z, 0.0], _{colour: yellow, status: dirty}, Litter),
    belief_percepts([Litter], 2.0, _),
    ( table_setting_heuristics:cover_item_placed(alice, cup) -> Dirty = true ; Dirty = false ),
    kitchen,
    percept(cup, [X, Y, Z, 0.0], _{colour: red, status: clean}, Cup),
    belief_percepts([Cup], 2.0, _),
    ( table_setting_heuristics:cover_item_placed(alice, cup) -> Clean = true ; Clean = false ).

% The dirty cup on a cover goes to the sink, or, where the hand cannot put it there, to
% the worktop; the plan tries them in that order.
test(litter_goes_to_the_sink_else_the_worktop, true(Ds-Kind == [[in(sink)], [on(worktop)]]-try_in_order)) :-
    kitchen,
    percept(cup, [2.5, 0.91, 0.79, 0.0], _{colour: yellow, status: dirty}, Litter),
    belief_percepts([Litter], 2.0, [Cup]),
    findall(D, heuristics:litter_destination(Cup, some(location, D)), Ds),
    goal_plan(litter_removed(Cup), with_failure_handling(seq([Body]), _)),
    functor(Body, Kind, _).

% The pot goes into the sink under the tap's spout, as near as it fits, not at the
% grid's middle 10 cm away (where the stream missed its opening).
test(pot_under_the_spout, true(D < 0.05)) :-
    kitchen,
    devices:tap_spout_position(tap, [SX, SY, SZ]),
    once(designator_solution(some(location, [in(sink), near([SX, SY, SZ]), for(cooking_pot_1)]), [X, Y, _])),
    D is sqrt((X - SX)**2 + (Y - SY)**2).

test(standing_for_table, true(L >= 3)) :-
    kitchen,
    findall(P, designator_solution(some(location, [standing_for(table)]), P), Ps),
    length(Ps, L).

% ---------------------------------------------------------------- hands

test(free_hands_for_a_cup, Hs == [left, right]) :-
    kitchen,
    findall(H, designator_solution(some(hand, [hand_free, gripable_with(cup_1)]), H), Hs).

test(hand_on_the_objects_side_first, H == right) :-
    kitchen,
    robot_state_update(_{time: 1.0, base: [4.0, 3.0, 1.5708]}),   % facing the cupboard
    designator_solution(some(hand, [hand_free, gripable_with(cup_2)]), H), !.

test(both_hands_for_the_pot, Hs == [both]) :-
    kitchen,
    findall(H, designator_solution(some(hand, [hand_free, gripable_with(cooking_pot_1)]), H), Hs).

test(busy_hand_not_free, Hs == [right]) :-
    kitchen,
    belief_holding(left, fork_1),
    findall(H, designator_solution(some(hand, [hand_free, gripable_with(cup_1)]), H), Hs).

test(not_a_hand, Hs == [right]) :-
    kitchen,
    findall(H, designator_solution(some(hand, [hand_free, gripable_with(cup_1), not(left)]), H), Hs).

test(no_free_hand_for_the_pot, fail) :-
    kitchen,
    belief_holding(left, fork_1),
    designator_solution(some(hand, [hand_free, gripable_with(cooking_pot_1)]), _).

% ---------------------------------------------------------------- trajectories

test(trajectory_unchecked_without_oracle, true(C-H-G == false-right-side)) :-
    kitchen,
    designator_solution(some(trajectory, [collision_free, gripable_at(cup_1),
                                          reachable_with(right)]), T), !,
    get_dict(checked, T, C),
    get_dict(hand, T, H),
    get_dict(grasp, T, G).

test(trajectory_points, true(Ok)) :-
    kitchen,
    designator_solution(some(trajectory, [gripable_at(cup_1), reachable_with(left),
                                          grasp(top)]), T), !,
    get_dict(grip, T, [X, Y, Z]),
    get_dict(approach, T, [_, _, AZ]),
    get_dict(lift, T, [_, _, LZ]),
    Ok = ( X =:= 4.3, Y =:= 3.57, Z > 0.95, AZ > Z, LZ > Z ).

test(two_handed_trajectory, true(H == both)) :-
    kitchen,
    designator_solution(some(trajectory, [gripable_at(cooking_pot_1)]), T), !,
    get_dict(hand, T, H),
    get_dict(left_grip, T, [LX, _, _]),
    get_dict(right_grip, T, [RX, _, _]),
    LX < RX.

test(trajectory_of_hand_designator, true(H == left)) :-
    kitchen,
    designator_solution(some(trajectory, [gripable_at(cup_1),
        reachable_with(some(hand, [hand_free, gripable_with(cup_1)]))]), T), !,
    get_dict(hand, T, H).

litter_table :-
    findall(P,
            ( between(0, 12, I), between(0, 8, J),
              X is 1.95 + I*0.1, Y is 0.75 + J*0.09,
              percept(glass, [X, Y, 0.80, 0.0], _{}, P)
            ),
            Ps),
    belief_percepts(Ps, 2.0, _).

:- end_tests(designators).
