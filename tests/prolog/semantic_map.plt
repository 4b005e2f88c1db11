:- use_module(library(plunit)).

:- begin_tests(semantic_map, [cleanup(semantic_map_load('models/kitchen.json'))]).

test(furniture_loaded, nondet) :-
    furniture(cupboard, cupboard),
    furniture(table, table).

test(door_is_part_of_cupboard, nondet) :-
    part_of(cupboard_door, cupboard),
    door_of(cupboard_door, cupboard),
    furniture(cupboard_door, door).

test(parts_of_worktop, Parts == [drawer, drawer_2, hot_plate, sink]) :-
    setof(P, part_of(P, worktop), Parts).

test(door_articulation, true(J-R == revolute-[0.0, 1.9])) :-
    articulation(cupboard_door, J, R).

test(drawer_slides, true(J == prismatic)) :-
    articulation(drawer, J, _).

test(table_surface_height, H =:= 0.74) :-
    supporting_surface(table, H, _).

test(hot_plate_above_worktop, true(HP > HW)) :-
    supporting_surface(hot_plate, HP, _),
    supporting_surface(worktop, HW, _).

test(cupboard_shelves, Levels == [0, 1]) :-
    findall(L, container_region(cupboard, L, _, _), Levels).

test(storage, nondet) :-
    storage_place(cup, cupboard),
    storage_place(fork, drawer).

test(storage_in_several_places, Places == [cupboard, open_shelf, plate_shelf]) :-
    findall(P, storage_place(plate, P), Places).

test(seats_of_table, Seats == [seat_east, seat_north, seat_south, seat_west]) :-
    setof(S, Side^seat(table, S, Side), Seats).

test(cover_pose_on_table_edge, true(Y =:= 0.75)) :-
    seat_cover_pose(seat_south, [X, Y0, Z, _]),
    X =:= 2.5, Z =:= 0.74,
    Y is round(Y0*100)/100.

test(person_preference, nondet) :-
    person_seat(alice, seat_south),
    person_preference(alice, colour, red).

test(point_in_cupboard, Place == in(cupboard)) :-
    place_at([4.3, 3.75, 0.95], Place).

test(point_on_hot_plate_not_worktop, Place == on(hot_plate)) :-
    place_at([2.7, 3.68, 0.96], Place).

test(point_in_drawer, Place == in(drawer)) :-
    place_at([2.0, 3.63, 0.70], Place).

test(standing_in_front_of_cupboard, nondet) :-
    standing_pose(cupboard, [X, Y, Yaw]),
    abs(X - 4.3) < 0.01,
    Y < 3.5,
    abs(Yaw - pi/2) < 0.01.

test(missing_file, throws(error(existence_error(source_sink, 'no/such.json'), _))) :-
    semantic_map_load('no/such.json').

test(missing_pose_names_file_and_entry,
     throws(error(existence_error(key, pose), semantic_map_entry(_, furniture(table))))) :-
    bad_world('{"room": {"size": [5, 4]}, "furniture": [{"name": "table", "type": "table", "size": [1, 1, 1]}]}', F),
    semantic_map_load(F).

test(bad_pose_value,
     throws(error(domain_error(pose, [1, 2]), semantic_map_entry(_, furniture(table))))) :-
    bad_world('{"room": {"size": [5, 4]}, "furniture": [{"name": "table", "type": "table", "pose": [1, 2], "size": [1, 1, 1]}]}', F),
    semantic_map_load(F).

test(unknown_furniture_type,
     throws(error(domain_error(class, spaceship), semantic_map_entry(_, furniture(x))))) :-
    bad_world('{"room": {"size": [5, 4]}, "furniture": [{"name": "x", "type": "spaceship", "pose": [1, 2, 0], "size": [1, 1, 1]}]}', F),
    semantic_map_load(F).

test(failed_load_keeps_old_map, nondet) :-
    bad_world('{"room": {"size": [5, 4]}, "furniture": [{"name": "t"}]}', F),
    catch(semantic_map_load(F), _, true),
    furniture(cupboard, cupboard).

test(message_names_file_and_entry, [nondet, true(sub_atom(Msg, _, _, _, 'missing key pose'))]) :-
    bad_world('{"room": {"size": [5, 4]}, "furniture": [{"name": "table", "type": "table", "size": [1, 1, 1]}]}', F),
    catch(semantic_map_load(F), E, true),
    message_to_codes(E, Msg),
    sub_atom(Msg, _, _, _, F).

test(the_executive_loads_the_map_of_the_simulators_world, [nondet, cleanup(semantic_map_load('models/kitchen.json'))]) :-
    bad_world('{"room": {"size": [5, 4]}, "furniture": [{"name": "t", "type": "table", "pose": [1, 2, 0], "size": [1, 1, 0.7]}]}', F),
    executive:executive_world(F),
    semantic_map_file(F),
    furniture(t, table),
    \+ furniture(cupboard, _),
    executive:executive_world("models/kitchen.json"),
    furniture(cupboard, cupboard).

message_to_codes(E, Msg) :-
    message_to_codes(E, [], Codes),
    atom_codes(Msg, Codes).

message_to_codes(Term, _, Codes) :-
    phrase(prolog:message(Term), Lines),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).

bad_world(Text, File) :-
    tmp_file_stream(text, File, Out),
    write(Out, Text),
    close(Out).

% The robot's dimensions the heuristics plan with are read from its URDF, the file the
% simulator builds it from: the base's collision cylinder, the shoulders' and the
% camera's joints.
test(robot_dimensions_from_its_model, true(Ds == [0.26, 0.22, 1.45, 0.12, 2.5, [-0.4, 1.2]])) :-
    findall(D, ( member(N, [base_radius, shoulder_lateral, camera_height, camera_behind_centre,
                            camera_pan_limit, camera_tilt_range]),
                 heuristics_core:robot_parameter(N, D) ), Ds).

% A model without the camera's pan joint is refused with the file and what it lacks, and
% the dimensions stay as they were.
test(robot_model_without_a_camera, [ error(existence_error(urdf_element, camera_pan/origin), robot_model(_)),
                                     cleanup(delete_file(File)) ]) :-
    tmp_file_stream(text, File, Out),
    format(Out, '<robot name="r"><link name="base_link"><collision><geometry><cylinder radius="0.3" length="0.5"/></geometry></collision></link><joint name="left_shoulder_pan" type="revolute"><origin xyz="0 0.2 1"/></joint></robot>', []),
    close(Out),
    catch(robot_model:robot_model_load(File), E,
          ( heuristics_core:robot_parameter(base_radius, 0.26), throw(E) )).

:- end_tests(semantic_map).
