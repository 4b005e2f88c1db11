:- module(map_facts,
          [ map_facts_replace/2,        % +File, +Facts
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
            person_preference/3         % ?Person, ?Key, ?Value
          ]).
:- use_module(library(error), [must_be/2, domain_error/2]).
:- use_module(library(lists), [member/2]).
:- use_module(library(apply), [maplist/2]).
:- use_module('../ontology', [subclass_of/2]).
:- use_module(frames, [rotate/5]).

/** <module> Map facts: the furniture, parts, seats and persons of the semantic map

Holds the facts world_file_facts/3 read from the world file, and answers the queries
over them: furniture and its parts, articulations, supporting surfaces (heights of
parts standing on others resolved), container regions, storage places, the table's
seats with the pose of each seat's cover, and the persons of the household.

    ?- supporting_surface(hot_plate, H, _).
    H = 0.92.
*/

% Incremental, so that the tables derived from the map (map_places) follow a reload.
:- dynamic([ map_file/1,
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
             person_preference_/3
           ], [incremental(true)]).

:- multifile ontology:individual_type/2.
ontology:individual_type(Name, Type) :-
    furniture_(Name, Type).
ontology:individual_type(Person, person) :-
    person_(Person).

% The kinds of fact the map holds, most general, as world_file_facts/3 produces them.
map_fact(room_size_(_)).
map_fact(furniture_(_, _)).
map_fact(furniture_pose_(_, _)).
map_fact(furniture_size_(_, _)).
map_fact(part_of_(_, _)).
map_fact(articulation_(_, _, _)).
map_fact(hinge_(_, _)).
map_fact(surface_(_, _, _)).
map_fact(region_(_, _, _, _)).
map_fact(storage_(_, _)).
map_fact(seat_(_, _, _)).
map_fact(person_(_)).
map_fact(person_seat_(_, _)).
map_fact(person_preference_(_, _, _)).

%!  map_facts_replace(+File, +Facts) is det.
%
%   Forget the map and hold Facts instead, read from the world file File.
%
%   @error domain_error(map_fact, Fact) for a Fact that is not one of the kinds of
%          fact the map holds; the map is then unchanged.

map_facts_replace(File, Facts) :-
    must_be(list, Facts),
    maplist(must_be_map_fact, Facts),
    retractall(map_file(_)),
    forall(map_fact(Template), retractall(Template)),
    forall(member(Fact, Facts), assertz(Fact)),
    assertz(map_file(File)).
:- det(map_facts_replace/2).

must_be_map_fact(Fact) :-
    (   \+ \+ map_fact(Fact)
    ->  true
    ;   domain_error(map_fact, Fact)
    ).

%!  semantic_map_file(-File) is semidet.
%
%   File is the world file the current map was loaded from.

semantic_map_file(File) :-
    map_file(File).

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
