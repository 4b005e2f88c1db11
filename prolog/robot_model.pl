:- module(robot_model,
          [ robot_model_load/1,         % +File
            robot_dimension/2           % ?Name, ?Value
          ]).
:- use_module(library(error), [must_be/2, existence_error/2]).
:- use_module(library(sgml), [load_xml/3]).
:- use_module(library(xpath)).          % xpath/3 and its operators

/** <module> Robot model: the robot's dimensions the heuristics plan with, from its URDF

The simulator builds the robot from its URDF (`models/b21.urdf`, named by the world
file's `robot.model`); the knowledge base reads from the same file the few dimensions
its heuristics plan with, instead of copies of them:

  - `base_radius`: the radius of the base's first collision cylinder (m);
  - `shoulder_lateral`: how far the left shoulder stands beside the base's centre (m);
  - `camera_height`, `camera_behind_centre`: where the camera's pan joint stands above
    and behind the base's centre (m);
  - `camera_pan_limit`: the pan joint's upper limit, the same either way (rad);
  - `camera_tilt_range`: the tilt joint's `[Lower, Upper]` limits (rad);
  - `finger_thickness`: how far a finger's pad reaches out beyond its grip face (m).

    ?- robot_dimension(camera_height, H).
    H = 1.45.
*/

:- dynamic([dimension_/2], [incremental(true)]).

%!  robot_dimension(?Name, ?Value) is nondet.
%
%   Value is the robot's dimension Name, read from its model.

robot_dimension(Name, Value) :-
    dimension_(Name, Value).

%!  robot_model_load(+File) is det.
%
%   Replace the dimensions with those of the robot's URDF File; a relative File is
%   resolved against the project directory. A file without one of them leaves the
%   dimensions as they were.
%
%   @error existence_error(source_sink, File) if File does not exist.
%   @error existence_error(urdf_element, What) with context robot_model(File) if the
%          file lacks a link, joint or shape the dimensions are read from.

robot_model_load(File0) :-
    must_be(atomic, File0),
    resolve_file(File0, File),
    load_xml(File, DOM, [space(remove)]),
    catch(dimensions(DOM, Dimensions),
          error(Formal, _),
          throw(error(Formal, robot_model(File)))),
    retractall(dimension_(_, _)),
    forall(member(Name-Value, Dimensions), assertz(dimension_(Name, Value))).
:- det(robot_model_load/1).

dimensions(DOM, [ base_radius-Radius,
                  shoulder_lateral-Lateral,
                  camera_height-CameraZ,
                  camera_behind_centre-Behind,
                  camera_pan_limit-PanLimit,
                  camera_tilt_range-[TiltLower, TiltUpper],
                  finger_thickness-Finger ]) :-
    found(xpath(DOM, //link(@name=base_link)/collision/geometry/cylinder(@radius(number)), Radius),
          base_link/collision/cylinder),
    joint_origin(DOM, left_shoulder_pan, [_, Lateral, _]),
    joint_origin(DOM, camera_pan, [CameraX, _, CameraZ]),
    Behind is -CameraX,
    joint_limits(DOM, camera_pan, _, PanLimit),
    joint_limits(DOM, camera_tilt, TiltLower, TiltUpper),
    found(xpath(DOM, //link(@name=left_finger_l)/collision/geometry/box(@size), Box),
          left_finger_l/collision/box),
    split_string(Box, " ", " ", [_, Thickness|_]),
    number_string(Finger, Thickness).

joint_origin(DOM, Joint, XYZ) :-
    found(xpath(DOM, //joint(@name=Joint)/origin(@xyz), Text), Joint/origin),
    split_string(Text, " ", " ", Parts),
    maplist([S, N]>>number_string(N, S), Parts, XYZ).

joint_limits(DOM, Joint, Lower, Upper) :-
    found(xpath(DOM, //joint(@name=Joint)/limit(@lower(number)), Lower), Joint/limit),
    found(xpath(DOM, //joint(@name=Joint)/limit(@upper(number)), Upper), Joint/limit).

found(Goal, What) :-
    (   once(Goal)
    ->  true
    ;   existence_error(urdf_element, What)
    ).

% Relative names are relative to the project directory, one above this file.
resolve_file(File0, File) :-
    (   is_absolute_file_name(File0)
    ->  File = File0
    ;   module_property(robot_model, file(Here)),
        file_directory_name(Here, PrologDir),
        directory_file_path(PrologDir, '..', Root),
        directory_file_path(Root, File0, File1),
        absolute_file_name(File1, File)
    ),
    (   exists_file(File)
    ->  true
    ;   existence_error(source_sink, File0)
    ).

:- initialization(robot_model_load('models/b21.urdf')).
