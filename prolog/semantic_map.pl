:- module(semantic_map,
          [ semantic_map_load/1,        % +File
            semantic_map_file/1,        % -File
            room_size/1,                % -[Width, Depth]
            furniture/2,                % ?Name, ?Type
            furniture_pose/2,           % ?Name, ?[X, Y, Yaw]
            furniture_size/2,           % ?Name, ?[Depth, Width, Height]
            part_of/2,                  % ?Part, ?Whole
            part_of_star/2,             % ?Part, ?Whole
            articulation/3,             % ?Part, ?Joint, ?[Min, Max]
            hinge/2,                    % ?Door, ?Side
            door_of/2,                  % ?Door, ?Container
            supporting_surface/3,       % ?Name, ?Height, ?[XMin, YMin, XMax, YMax]
            container_region/4,         % ?Container, ?Level, ?ZBottom, ?ZTop
            storage_place/2,            % ?Class, ?Place
            seat/3,                     % ?Table, ?Seat, ?Side
            seat_cover_pose/2,          % ?Seat, ?[X, Y, Z, Yaw]
            person/1,                   % ?Person
            person_seat/2,              % ?Person, ?Seat
            person_preference/3,        % ?Person, ?Key, ?Value
            furniture_local/5,          % +Name, +X, +Y, -U, -V
            furniture_world/5,          % +Name, +U, +V, -X, -Y
            place_at/2,                 % +[X, Y, Z], -Place
            standing_pose/2             % +Target, -[X, Y, Yaw]
          ]).
:- use_module(library(error), [must_be/2, existence_error/2, type_error/2,
                               domain_error/2]).
:- use_module(library(http/json), [json_read_dict/3]).
:- use_module(library(lists), [member/2, nth0/3, last/2]).
:- use_module(library(apply), [maplist/2, maplist/3, foldl/4]).
:- use_module(library(pairs), [pairs_values/2]).
:- use_module(ontology, [subclass_of/2, must_be_class/1]).

/** <module> Semantic map: the a-priori kitchen read from the world description

Reads the `room`, `furniture`, `persons` and `storage` parts of a world file (by default
`models/kitchen.json`, relative to the project) and never its `objects`: objects are
known only through percepts.  Poses are `[X, Y, Yaw]` on the floor; a piece of
furniture has its own frame (U, V): the world frame turned by the furniture's yaw about
the centre of its footprint, so +U points out of its front.

Derived facts: door parts (`cupboard_door` part of `cupboard`), parts on or in others
(sink on the worktop, drawer in the worktop), supporting surfaces (tops of furniture and
devices, with height and axis-aligned extent), container regions (inside cupboard,
drawer, dishwasher and sink, one per shelf level, numbered as the world file's
`shelves`), the seats of
the table with the pose of each seat's cover on the table edge (yaw: the direction the
person faces), and standing poses for the robot in front of furniture.

    ?- seat_cover_pose(seat_south, P).
    P = [2.5, 0.7, 0.74, 1.5708].
*/

:- dynamic
    map_file/1,
    room_size_/1,
    furniture_/2,
    furniture_pose_/2,
    furniture_size_/2,
    part_of_/2,
    articulation_/3,
    hinge_/2,
    surface_/3,
    region_/4,
    storage_/2,
    seat_/3,
    person_/1,
    person_seat_/2,
    person_preference_/3.

% Height of a container's floor when the file lists no shelves.
default_floor(0.05).
% Distance from a furniture edge to the robot's base centre when standing there.
standing_distance(0.35).
% Clearance the robot's base needs from walls and furniture (its radius and a margin).
base_clearance(0.28).

:- multifile ontology:individual_type/2.
ontology:individual_type(Name, Type) :-
    furniture_(Name, Type).
ontology:individual_type(Person, person) :-
    person_(Person).

%!  semantic_map_load(+File) is det.
%
%   Replace the semantic map with the one described by the world file File (JSON).
%   A relative File is resolved against the project directory.
%
%   @error existence_error(source_sink, File) if File does not exist.
%   @error existence_error(key, Key) with context semantic_map_entry(File, Entry) if an
%          entry lacks a required key; type_error/2 or domain_error/2 with the same
%          context for a bad value.

semantic_map_load(File0) :-
    must_be(atomic, File0),
    resolve_file(File0, File),
    setup_call_cleanup(open(File, read, In, [encoding(utf8)]),
                       json_read_dict(In, World, [value_string_as(atom)]),
                       close(In)),
    must_be_entry(File, world, dict, World),
    phrase(world_facts(File, World), Facts),
    clear_map,
    maplist(assert_fact, Facts),
    assertz(map_file(File)).
:- det(semantic_map_load/1).

resolve_file(File0, File) :-
    (   is_absolute_file_name(File0)
    ->  File = File0
    ;   module_property(semantic_map, file(Here)),
        file_directory_name(Here, PrologDir),
        directory_file_path(PrologDir, '..', Root),
        directory_file_path(Root, File0, File1),
        absolute_file_name(File1, File)
    ),
    (   exists_file(File)
    ->  true
    ;   existence_error(source_sink, File0)
    ).

clear_map :-
    maplist(retractall,
            [ map_file(_), room_size_(_), furniture_(_, _), furniture_pose_(_, _),
              furniture_size_(_, _), part_of_(_, _), articulation_(_, _, _),
              hinge_(_, _), surface_(_, _, _), region_(_, _, _, _), storage_(_, _),
              seat_(_, _, _), person_(_), person_seat_(_, _),
              person_preference_(_, _, _)
            ]).

assert_fact(Fact) :-
    assertz(Fact).

%!  semantic_map_file(-File) is semidet.
%
%   File is the world file the current map was loaded from.

semantic_map_file(File) :-
    map_file(File).

% ---------------------------------------------------------------- reading the file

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

shelves(File, Entry, F, Shelves) :-
    (   get_dict(shelves, F, Shelves)
    ->  must_be_entry(File, Entry, list(number), Shelves)
    ;   Shelves = []
    ).

floor_height(File, Entry, F, Floor) :-
    (   get_dict(floor, F, Floor)
    ->  must_be_entry(File, Entry, number, Floor)
    ;   default_floor(Floor)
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
          findall(storage_(Class, Place), member(Class-Place, Pairs), Facts)
        },
        Facts
    ;   []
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

% ---------------------------------------------------------------- queries

%!  room_size(-Size) is semidet.
%
%   Size is `[Width, Depth]` of the room (x and y extent from the origin).

room_size(Size) :-
    room_size_(Size).

%!  furniture(?Name, ?Type) is nondet.
%
%   Name is a piece of furniture, a device or a part of one (door, tap) of class Type.

furniture(Name, Type) :-
    furniture_(Name, Type).

%!  furniture_pose(?Name, ?Pose) is nondet.
%
%   Pose `[X, Y, Yaw]` of the centre of Name's footprint; for doors the middle of the
%   front face of their container.

furniture_pose(Name, Pose) :-
    furniture_pose_(Name, Pose).

%!  furniture_size(?Name, ?Size) is nondet.
%
%   Size `[Depth, Width, Height]` of Name in its own frame.

furniture_size(Name, Size) :-
    furniture_size_(Name, Size).

%!  part_of(?Part, ?Whole) is nondet.
%
%   Part is a direct part of Whole: a door of its cupboard, the drawer in the worktop,
%   the sink and the hot plate on it, the tap of the sink.

part_of(Part, Whole) :-
    part_of_(Part, Whole).

%!  part_of_star(?Part, ?Whole) is nondet.
%
%   Part is Whole or a part of a part of ... Whole.

part_of_star(Part, Part).
part_of_star(Part, Whole) :-
    part_of_(Part, Middle),
    part_of_star(Middle, Whole).

%!  articulation(?Part, ?Joint, ?Range) is nondet.
%
%   Part moves on a Joint (revolute: a hinge, Range in radians; prismatic: a slide,
%   Range in metres), `Range = [Min, Max]`, Min being closed.

articulation(Part, Joint, Range) :-
    articulation_(Part, Joint, Range).

%!  hinge(?Door, ?Side) is nondet.
%
%   Door turns on a hinge at Side (left, right, bottom, top) of its front.

hinge(Door, Side) :-
    hinge_(Door, Side).

%!  door_of(?Door, ?Container) is nondet.
%
%   Door closes Container.

door_of(Door, Container) :-
    furniture_(Door, door),
    part_of_(Door, Container).

%!  supporting_surface(?Name, ?Height, ?Extent) is nondet.
%
%   Name has a flat top at Height (m above the floor) covering the axis-aligned box
%   `Extent = [XMin, YMin, XMax, YMax]`.

supporting_surface(Name, Height, Extent) :-
    surface_(Name, Top, Extent),
    resolve_height(Name, Top, Height).

resolve_height(_, Height, Height) :-
    number(Height),
    !.
resolve_height(Name, on_top_of(H), Height) :-
    part_of_(Name, Whole),
    once(supporting_surface(Whole, Base, _)),
    Height is Base + H.

%!  container_region(?Container, ?Level, ?ZBottom, ?ZTop) is nondet.
%
%   The inside of Container, within its footprint, has a level Level from height
%   ZBottom (the board things stand on: `shelves` of the world file, indexed from 0,
%   as an object's `shelf` is) up to ZTop (the next board or the top).

container_region(Container, Level, Bottom, Top) :-
    region_(Container, Level, Bottom0, Top0),
    region_height(Container, Bottom0, Bottom),
    region_height(Container, Top0, Top).

region_height(_, H, H) :-
    number(H),
    !.
region_height(Name, on_top_of(H), Height) :-
    resolve_height(Name, on_top_of(H), Height).
region_height(Name, sunk(Depth), Height) :-
    resolve_height(Name, on_top_of(0.0), Top),
    Height is Top - Depth.

%!  storage_place(?Class, ?Place) is nondet.
%
%   Things of Class are usually kept in or on Place.  A class without an entry of its
%   own inherits the entry of the nearest class above it (a mug is kept where cups are).

storage_place(Class, Place) :-
    (   nonvar(Class)
    ->  once(( subclass_of(Class, Super), storage_(Super, _) )),
        storage_(Super, Place)
    ;   storage_(Class, Place)
    ).

%!  seat(?Table, ?Seat, ?Side) is nondet.
%
%   Seat is at Side (`'-x'`, `'+x'`, `'-y'`, `'+y'` in Table's frame) of Table.

seat(Table, Seat, Side) :-
    seat_(Table, Seat, Side).

%!  seat_cover_pose(?Seat, ?Pose) is nondet.
%
%   Pose `[X, Y, Z, Yaw]` of the middle of Seat's table edge at the table's height;
%   Yaw is the direction the seated person faces (into the table).

seat_cover_pose(Seat, [X, Y, Z, Yaw]) :-
    seat_(Table, Seat, Side),
    furniture_pose_(Table, [TX, TY, TYaw]),
    furniture_size_(Table, [D, W, Z]),
    side_offset(Side, D, W, U, V, Facing),
    rotate(U, V, TYaw, DX, DY),
    X is TX + DX,
    Y is TY + DY,
    Yaw is TYaw + Facing.

side_offset('-y', _, W, 0.0, V, 1.5708) :- V is -W/2.
side_offset('+y', _, W, 0.0, V, -1.5708) :- V is W/2.
side_offset('-x', D, _, U, 0.0, 0.0) :- U is -D/2.
side_offset('+x', D, _, U, 0.0, 3.1416) :- U is D/2.

%!  person(?Person) is nondet.
%!  person_seat(?Person, ?Seat) is nondet.
%!  person_preference(?Person, ?Key, ?Value) is nondet.
%
%   The persons of the household, where each sits and what each prefers (Key is an
%   object property such as `colour`).

person(Person) :-
    person_(Person).

person_seat(Person, Seat) :-
    person_seat_(Person, Seat).

person_preference(Person, Key, Value) :-
    person_preference_(Person, Key, Value).

%!  furniture_local(+Name, +X, +Y, -U, -V) is det.
%!  furniture_world(+Name, +U, +V, -X, -Y) is det.
%
%   Convert between the world frame and Name's own frame (origin at the centre of its
%   footprint, +U out of its front).
%
%   @error existence_error(furniture, Name) if Name is not in the map.

furniture_local(Name, X, Y, U, V) :-
    must_be_furniture(Name, [FX, FY, Yaw]),
    NYaw is -Yaw,
    DX is X - FX,
    DY is Y - FY,
    rotate(DX, DY, NYaw, U, V).
:- det(furniture_local/5).

furniture_world(Name, U, V, X, Y) :-
    must_be_furniture(Name, [FX, FY, Yaw]),
    rotate(U, V, Yaw, DX, DY),
    X is FX + DX,
    Y is FY + DY.
:- det(furniture_world/5).

must_be_furniture(Name, Pose) :-
    must_be(atom, Name),
    (   furniture_pose_(Name, Pose)
    ->  true
    ;   existence_error(furniture, Name)
    ).

rotate(U, V, Yaw, X, Y) :-
    C is cos(Yaw),
    S is sin(Yaw),
    X is C*U - S*V,
    Y is S*U + C*V.

footprint_extent([X, Y, Yaw], [D, W, _], [XMin, YMin, XMax, YMax]) :-
    HD is D/2,
    HW is W/2,
    findall(CX-CY,
            ( member(U, [HD, -HD]),
              member(V, [HW, -HW]),
              rotate(U, V, Yaw, DX, DY),
              CX is X + DX,
              CY is Y + DY
            ),
            Corners),
    pairs_keys_values_(Corners, Xs, Ys),
    min_list(Xs, XMin), max_list(Xs, XMax),
    min_list(Ys, YMin), max_list(Ys, YMax).

pairs_keys_values_([], [], []).
pairs_keys_values_([X-Y|T], [X|Xs], [Y|Ys]) :-
    pairs_keys_values_(T, Xs, Ys).

%!  place_at(+Point, -Place) is semidet.
%
%   Place is where a thing at `Point = [X, Y, Z]` is: `in(Container)` (inside a
%   cupboard, drawer, dishwasher or the sink, open drawers included) or `on(Surface)`
%   (the most specific surface: the hot plate rather than the worktop), or
%   `on(floor)`.  Fails for a point in the air away from every surface.

place_at([X, Y, Z], Place) :-
    (   inside_container(X, Y, Z, Container)
    ->  Place = in(Container)
    ;   on_surface(X, Y, Z, Surface)
    ->  Place = on(Surface)
    ;   Z < 0.15
    ->  Place = on(floor)
    ).

inside_container(X, Y, Z, Container) :-
    container_order(Container),
    container_region(Container, _, Bottom, Top),
    Z >= Bottom - 0.03,
    Z < Top,
    furniture_local(Container, X, Y, U, V),
    furniture_size_(Container, [D, W, _]),
    extension(Container, Ext),
    U >= -D/2, U =< D/2 + Ext,
    abs(V) =< W/2,
    !.

% Parts before the furniture they belong to, so the drawer wins over the worktop.
container_order(Container) :-
    distinct(Container, region_(Container, _, _, _)),
    part_of_(Container, _).
container_order(Container) :-
    distinct(Container, region_(Container, _, _, _)),
    \+ part_of_(Container, _).

extension(Container, Ext) :-
    (   articulation_(Container, prismatic, [_, Ext])
    ->  true
    ;   Ext = 0.0
    ).

on_surface(X, Y, Z, Surface) :-
    findall(H-S, supporting_surface(S, H, _), Pairs),
    sort(1, @>=, Pairs, ByHeight),
    pairs_values(ByHeight, Surfaces),
    member(Surface, Surfaces),
    supporting_surface(Surface, H, _),
    Z >= H - 0.03,
    Z =< H + 0.35,
    furniture_local(Surface, X, Y, U, V),
    furniture_size_(Surface, [D, W, _]),
    abs(U) =< D/2,
    abs(V) =< W/2,
    !.

%!  standing_pose(+Target, -Pose) is nondet.
%
%   Pose `[X, Y, Yaw]` is a place for the robot's base from which to work at Target,
%   closest first.  Target is a piece of furniture (stand in front of it, facing it) or
%   a point `[X, Y, Z]` (stand in front of the furniture the point is on or in, level
%   with the point).  Tables can be worked at from every side, other furniture only
%   from its front.  Poses outside the room or inside other furniture are left out.
%
%   @error existence_error(furniture, Target) for an unknown furniture name.

standing_pose(Target, Pose) :-
    must_be(nonvar, Target),
    (   is_list(Target)
    ->  Target = [X, Y|_],
        (   Target = [_, _, Z]
        ->  true
        ;   Z = 0.0
        ),
        (   place_at([X, Y, Z], Place),
            arg(1, Place, Name),
            Name \== floor
        ->  whole(Name, Furniture)
        ;   nearest_furniture(X, Y, Furniture)
        ),
        furniture_local(Furniture, X, Y, U, V)
    ;   must_be_furniture(Target, _),
        whole(Target, Furniture),
        U = 0.0,
        V = 0.0
    ),
    findall(Cost-P, standing_candidate(Furniture, U, V, Cost, P), Pairs),
    keysort(Pairs, Sorted),
    member(_-Pose, Sorted).

whole(Part, Whole) :-
    (   part_of_(Part, Middle)
    ->  whole(Middle, Whole)
    ;   Whole = Part
    ).

nearest_furniture(X, Y, Furniture) :-
    findall(D-F,
            ( furniture_pose_(F, [FX, FY, _]),
              \+ part_of_(F, _),
              D is (FX-X)**2 + (FY-Y)**2
            ),
            Pairs),
    keysort(Pairs, [_-Furniture|_]).

standing_candidate(Furniture, U, V, Cost, [X, Y, Yaw]) :-
    furniture_(Furniture, Type),
    furniture_size_(Furniture, [D, W, _]),
    furniture_pose_(Furniture, [_, _, FYaw]),
    standing_distance(Dist),
    (   subclass_of(Type, table)
    ->  member(Side, ['+x', '-x', '+y', '-y'])
    ;   Side = '+x'
    ),
    side_stand(Side, D, W, U, V, Dist, SU, SV, Facing),
    furniture_world(Furniture, SU, SV, X, Y),
    Yaw0 is FYaw + Facing,
    Yaw is atan2(sin(Yaw0), cos(Yaw0)),
    base_inside_room(X, Y),
    \+ base_in_furniture(X, Y),
    Cost is sqrt((SU-U)**2 + (SV-V)**2).

side_stand('+x', D, W, _, V, Dist, SU, SV, 3.141592653589793) :-
    SU is D/2 + Dist, clamp(V, W, SV).
side_stand('-x', D, W, _, V, Dist, SU, SV, 0.0) :-
    SU is -D/2 - Dist, clamp(V, W, SV).
side_stand('+y', D, W, U, _, Dist, SU, SV, -1.5707963267948966) :-
    SV is W/2 + Dist, clamp(U, D, SU).
side_stand('-y', D, W, U, _, Dist, SU, SV, 1.5707963267948966) :-
    SV is -W/2 - Dist, clamp(U, D, SU).

clamp(V, Length, C) :-
    Half is Length/2 - 0.1,
    C is max(-Half, min(Half, V)).

base_inside_room(X, Y) :-
    room_size_([RX, RY]),
    base_clearance(C),
    X >= C, X =< RX - C,
    Y >= C, Y =< RY - C.

base_in_furniture(X, Y) :-
    furniture_(F, _),
    \+ part_of_(F, _),
    furniture_local(F, X, Y, U, V),
    furniture_size_(F, [D, W, _]),
    base_clearance(C),
    abs(U) < D/2 + C,
    abs(V) < W/2 + C,
    !.

:- initialization(semantic_map_load('models/kitchen.json')).
