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
:- use_module(semantic_map/world_file, [world_file_facts/3, world_robot_model/2]).
:- use_module(semantic_map/facts, [map_facts_replace/2]).
:- use_module(object_models, [object_models_load/1]).
:- use_module(robot_model, [robot_model_load/1]).
:- reexport(semantic_map/facts,
            [ semantic_map_file/1, room_size/1, furniture/2, furniture_pose/2,
              furniture_size/2, part_of/2, part_of_star/2, articulation/3, hinge/2,
              door_of/2, supporting_surface/3, container_region/4, storage_place/2,
              seat/3, seat_cover_pose/2, person/1, person_seat/2, person_preference/3
            ]).
:- reexport(semantic_map/places,
            [ furniture_local/5, furniture_world/5, place_at/2, standing_pose/2 ]).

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
`shelves`), the seats of the table with the pose of each seat's cover on the table edge
(yaw: the direction the person faces), and standing poses for the robot in front of
furniture.

This module loads the map and re-exports the queries of the modules that do the work:
semantic_map/world_file.pl reads and checks the world file, semantic_map/facts.pl holds
the map and answers queries over furniture, seats and persons, semantic_map/places.pl
says where a point is and where the robot can stand, and semantic_map/frames.pl turns
vectors by a yaw for them.

    ?- seat_cover_pose(seat_south, P).
    P = [2.5, 0.7, 0.74, 1.5708].
*/

%!  semantic_map_load(+File) is det.
%
%   Replace the semantic map with the one described by the world file File (JSON),
%   the object models with the catalogue beside it (`objects.json`), if there is one
%   (object_models_load/1), and the robot's dimensions with the model it names
%   (`robot.model`, robot_model_load/1).  A relative File is resolved against the project
%   directory.  A file with an error leaves the map as it was.
%
%   @error existence_error(source_sink, File) if File does not exist.
%   @error existence_error(key, Key) with context semantic_map_entry(File, Entry) if an
%          entry lacks a required key; type_error/2 or domain_error/2 with the same
%          context for a bad value.

semantic_map_load(File0) :-
    world_file_facts(File0, File, Facts),
    map_facts_replace(File, Facts),
    file_directory_name(File, Dir),
    directory_file_path(Dir, 'objects.json', Catalogue),
    (   exists_file(Catalogue)       % the object catalogue beside it, as the simulator reads it
    ->  object_models_load(Catalogue)
    ;   true
    ),
    (   world_robot_model(File, Robot),
        exists_file(Robot)
    ->  robot_model_load(Robot)
    ;   true
    ).
:- det(semantic_map_load/1).

:- initialization(semantic_map_load('models/kitchen.json')).
