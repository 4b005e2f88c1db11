:- module(world_file,
          [ world_file_facts/3,         % +File, -Path, -Facts
            world_robot_model/2         % +Path, -ModelPath
          ]).
:- use_module(library(error), [must_be/2, existence_error/2]).
:- use_module(library(http/json), [json_read_dict/3]).
:- use_module(library(lists), [member/2, nth0/3, append/3]).
:- use_module(library(apply), [maplist/3]).
:- use_module('../ontology', [subclass_of/2, must_be_class/1]).
:- use_module(frames, [rotate/5, footprint_extent/3]).

/** <module> World file: reading and checking the semantic map's part of a world file

Turns the `room`, `furniture`, `persons` and `storage` parts of a world file (JSON) into
the facts of the semantic map, and never its `objects`.  Besides the entries themselves
it derives door and tap parts, supporting surfaces and container regions.  Every bad
entry raises an ISO error whose context `semantic_map_entry(File, Entry)` names the
file and the entry.  Nothing is asserted here: semantic_map_load/1 replaces the map
with the facts only once the whole file has been read.

    ?- world_file_facts('models/kitchen.json', _, Facts),
       memberchk(furniture_(cupboard, Type), Facts).
    Type = cupboard.
*/

% Height of a container's floor when the file lists no shelves.
default_floor(0.05).

%!  world_file_facts(+File, -Path, -Facts) is det.
%
%   Facts are the facts of the semantic map described by the world file File, read
%   from Path, its absolute name (a relative File is resolved against the project
%   directory).  Facts are the terms map_facts_replace/2 takes: `room_size_/1`,
%   `furniture_/2`, `furniture_pose_/2`, `furniture_size_/2`, `part_of_/2`,
%   `articulation_/3`, `hinge_/2`, `surface_/3`, `region_/4`, `storage_/2`, `seat_/3`,
%   `person_/1`, `person_seat_/2` and `person_preference_/3`.
%
%   @error existence_error(source_sink, File) if File does not exist.
%   @error existence_error(key, Key) with context semantic_map_entry(File, Entry) if an
%          entry lacks a required key; type_error/2 or domain_error/2 with the same
%          context for a bad value.

world_file_facts(File0, File, Facts) :-
    must_be(atomic, File0),
    resolve_file(File0, File),
    setup_call_cleanup(open(File, read, In, [encoding(utf8)]),
                       json_read_dict(In, World, [value_string_as(atom)]),
                       close(In)),
    must_be_entry(File, world, dict, World),
    phrase(world_facts(File, World), Facts).
:- det(world_file_facts/3).

%!  world_robot_model(+Path, -ModelPath) is semidet.
%
%   ModelPath is the absolute name of the robot model (URDF) that the world file at
%   Path names (`robot.model`, relative to the world file's directory); fails where it
%   names none.

world_robot_model(Path, ModelPath) :-
    setup_call_cleanup(open(Path, read, In, [encoding(utf8)]),
                       json_read_dict(In, World, [value_string_as(atom)]),
                       close(In)),
    is_dict(World),
    get_dict(robot, World, Robot),
    is_dict(Robot),
    get_dict(model, Robot, Model),
    atom(Model),
    file_directory_name(Path, Dir),
    directory_file_path(Dir, Model, ModelPath).

% Relative names are relative to the project directory, two above this file.
resolve_file(File0, File) :-
    (   is_absolute_file_name(File0)
    ->  File = File0
    ;   module_property(world_file, file(Here)),
        file_directory_name(Here, MapDir),
        file_directory_name(MapDir, PrologDir),
        directory_file_path(PrologDir, '..', Root),
        directory_file_path(Root, File0, File1),
        absolute_file_name(File1, File)
    ),
    (   exists_file(File)
    ->  true
    ;   existence_error(source_sink, File0)
    ).

world_facts(File, World) -->
    { entry_key(File, room, World, room, Room),
      entry_key(File, room, Room, size, Size),
      must_be_entry(File, room, list(number), Size),
      entry_key(File, world, World, furniture, Furniture),
      must_be_entry(File, world, list(dict), Furniture)
    },
    [ room_size_(Size) ],
    furniture_entries(Furniture, File),
    persons(File, World),
    storage(File, World).

furniture_entries([], _) --> [].
furniture_entries([F|Fs], File) -->
    furniture_entry(File, F),
    furniture_entries(Fs, File).

furniture_entry(File, F) -->
    { (   get_dict(name, F, Name)
      ->  must_be_entry(File, furniture(Name), atom, Name)
      ;   existence_error_in(File, furniture(F), name)
      ),
      Entry = furniture(Name),
      entry_key(File, Entry, F, type, Type),
      must_be_entry(File, Entry, atom, Type),
      (   catch(must_be_class(Type), error(E, _), entry_error(File, Entry, E))
      ->  true
      ;   true
      ),
      entry_key(File, Entry, F, pose, Pose0),
      must_be_pose(File, Entry, Pose0, Pose),
      entry_key(File, Entry, F, size, Size0),
      must_be_size(File, Entry, Size0, Size),
      Size = [_, _, Height]
    },
    [ furniture_(Name, Type), furniture_pose_(Name, Pose), furniture_size_(Name, Size) ],
    support_relation(File, Entry, F, Name),
    articulation_facts(File, Entry, F, Name),
    door_facts(File, Entry, F, Name, Pose, Size),
    tap_facts(File, Entry, F, Name, Pose, Size),
    surface_facts(Type, F, Name, Pose, Size, Height),
    region_facts(File, Entry, Type, F, Name, Size),
    seat_facts(File, Entry, F, Name, Pose, Size).

support_relation(File, Entry, F, Name) -->
    (   { get_dict(on, F, Whole) ; get_dict(in, F, Whole) }
    ->  { must_be_entry(File, Entry, atom, Whole) },
        [ part_of_(Name, Whole) ]
    ;   []
    ).

articulation_facts(File, Entry, F, Name) -->
    (   { get_dict(articulation, F, A) }
    ->  { articulation_values(File, Entry, A, Joint, Range) },
        [ articulation_(Name, Joint, Range) ]
    ;   []
    ).

articulation_values(File, Entry, A, Joint, Range) :-
    must_be_entry(File, Entry, dict, A),
    entry_key(File, Entry, A, joint, Joint),
    must_be_entry(File, Entry, oneof([revolute, prismatic]), Joint),
    entry_key(File, Entry, A, range, Range),
    must_be_entry(File, Entry, list(number), Range),
    (   Range = [_, _]
    ->  true
    ;   entry_error(File, Entry, domain_error(articulation_range, Range))
    ).

door_facts(File, Entry, F, Name, [X, Y, Yaw], [D, W, H]) -->
    (   { get_dict(door, F, Door) }
    ->  { must_be_entry(File, Entry, dict, Door),
          entry_key(File, Entry, Door, name, DoorName),
          must_be_entry(File, Entry, atom, DoorName),
          entry_key(File, Entry, Door, hinge, Hinge),
          must_be_entry(File, Entry, oneof([left, right, bottom, top]), Hinge),
          entry_key(File, Entry, Door, articulation, A),
          articulation_values(File, Entry, A, Joint, Range),
          U is D/2,
          rotate(U, 0.0, Yaw, DX, DY),
          DoorX is X + DX,
          DoorY is Y + DY
        },
        [ furniture_(DoorName, door),
          furniture_pose_(DoorName, [DoorX, DoorY, Yaw]),
          furniture_size_(DoorName, [0.02, W, H]),
          part_of_(DoorName, Name),
          hinge_(DoorName, Hinge),
          articulation_(DoorName, Joint, Range)
        ]
    ;   []
    ).

tap_facts(File, Entry, F, Name, [X, Y, Yaw], [D, _, _]) -->
    (   { get_dict(tap, F, Tap) }
    ->  { must_be_entry(File, Entry, dict, Tap),
          entry_key(File, Entry, Tap, name, TapName),
          must_be_entry(File, Entry, atom, TapName),
          U is -D/2,
          rotate(U, 0.0, Yaw, DX, DY),
          TapX is X + DX,
          TapY is Y + DY
        },
        [ furniture_(TapName, tap),
          furniture_pose_(TapName, [TapX, TapY, Yaw]),
          furniture_size_(TapName, [0.05, 0.05, 0.3]),
          part_of_(TapName, Name)
        ]
    ;   []
    ).

surface_facts(Type, F, Name, Pose, Size, Height) -->
    (   { subclass_of(Type, Class),
          memberchk(Class, [table, worktop, cupboard, dishwasher, hot_plate, shelf])
        }
    ->  { (   get_dict(on, F, _)
          ->  Top = on_top_of(Height)
          ;   Top = Height
          ),
          footprint_extent(Pose, Size, Extent)
        },
        [ surface_(Name, Top, Extent) ]
    ;   []
    ).

region_facts(File, Entry, Type, F, Name, [_, _, H]) -->
    (   { memberchk(Type, [cupboard, dishwasher]) }
    ->  { boards(File, Entry, F, Boards),
          append(Boards, [H], Levels),
          findall(region_(Name, I, Bottom, Top),
                  ( nth0(I, Levels, Bottom),
                    I1 is I + 1,
                    nth0(I1, Levels, Top)
                  ),
                  Regions)
        },
        Regions
    ;   { Type == drawer }
    ->  { entry_key(File, Entry, F, height, Centre),
          must_be_entry(File, Entry, number, Centre),
          Bottom is Centre - H/2,
          Top is Centre + H/2
        },
        [ region_(Name, 0, Bottom, Top) ]
    ;   { Type == sink }
    ->  [ region_(Name, 0, sunk(H), on_top_of(0.0)) ]
    ;   []
    ).

% The heights of the boards things stand on inside a container, lowest first; without
% a `shelves` key, the container's floor only.
boards(File, Entry, F, Boards) :-
    (   get_dict(shelves, F, Boards)
    ->  must_be_entry(File, Entry, list(number), Boards)
    ;   default_floor(Floor),
        Boards = [Floor]
    ).

seat_facts(File, Entry, F, Table, Pose, Size) -->
    (   { get_dict(seats, F, Seats) }
    ->  { must_be_entry(File, Entry, list(dict), Seats) },
        seats(Seats, File, Entry, Table, Pose, Size)
    ;   []
    ).

seats([], _, _, _, _, _) --> [].
seats([S|Ss], File, Entry, Table, Pose, Size) -->
    { entry_key(File, Entry, S, name, Seat),
      must_be_entry(File, Entry, atom, Seat),
      entry_key(File, Entry, S, side, Side),
      must_be_entry(File, Entry, oneof(['-x', '+x', '-y', '+y']), Side)
    },
    [ seat_(Table, Seat, Side) ],
    seats(Ss, File, Entry, Table, Pose, Size).

persons(File, World) -->
    (   { get_dict(persons, World, Persons) }
    ->  { must_be_entry(File, world, list(dict), Persons) },
        person_entries(Persons, File)
    ;   []
    ).

person_entries([], _) --> [].
person_entries([P|Ps], File) -->
    { entry_key(File, person(P), P, name, Name),
      must_be_entry(File, person(Name), atom, Name),
      Entry = person(Name),
      entry_key(File, Entry, P, seat, Seat),
      must_be_entry(File, Entry, atom, Seat),
      (   get_dict(prefers, P, Prefs)
      ->  must_be_entry(File, Entry, dict, Prefs),
          dict_pairs(Prefs, _, Pairs)
      ;   Pairs = []
      ),
      findall(person_preference_(Name, K, V), member(K-V, Pairs), PrefFacts)
    },
    [ person_(Name), person_seat_(Name, Seat) ],
    PrefFacts,
    person_entries(Ps, File).

storage(File, World) -->
    (   { get_dict(storage, World, Storage) }
    ->  { must_be_entry(File, storage, dict, Storage),
          dict_pairs(Storage, _, Pairs),
          findall(storage_(Class, Place),
                  ( member(Class-Places, Pairs),
                    storage_place_names(Places, Names),
                    member(Place, Names) ),
                  Facts)
        },
        Facts
    ;   []
    ).

% A class is kept in one place or in several (a list, the first searched first).
storage_place_names(Places, Names) :-
    (   is_list(Places)
    ->  maplist([P, N]>>atom_string(N, P), Places, Names)
    ;   atom_string(Name, Places),
        Names = [Name]
    ).

entry_key(File, Entry, Dict, Key, Value) :-
    (   get_dict(Key, Dict, Value)
    ->  true
    ;   existence_error_in(File, Entry, Key)
    ).

existence_error_in(File, Entry, Key) :-
    throw(error(existence_error(key, Key), semantic_map_entry(File, Entry))).

must_be_entry(File, Entry, Type, Value) :-
    catch(must_be(Type, Value), error(E, _), entry_error(File, Entry, E)).

entry_error(File, Entry, Formal) :-
    throw(error(Formal, semantic_map_entry(File, Entry))).

must_be_pose(File, Entry, Pose0, Pose) :-
    must_be_entry(File, Entry, list(number), Pose0),
    (   Pose0 = [_, _, _]
    ->  maplist([N, F]>>(F is float(N)), Pose0, Pose)
    ;   entry_error(File, Entry, domain_error(pose, Pose0))
    ).

must_be_size(File, Entry, Size0, Size) :-
    must_be_entry(File, Entry, list(number), Size0),
    (   Size0 = [_, _, _]
    ->  maplist([N, F]>>(F is float(N)), Size0, Size)
    ;   entry_error(File, Entry, domain_error(size, Size0))
    ).
