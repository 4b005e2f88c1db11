:- module(object_models,
          [ object_models_load/1,       % +File
            model_size/2,               % ?Type, ?[X, Y, Z]
            model_mass/2,               % ?Type, ?Mass
            model_handle_grasps/2       % ?Type, ?Points
          ]).
:- use_module(library(error), [must_be/2, domain_error/2, existence_error/2]).
:- use_module(library(http/json), [json_read_dict/3]).
:- use_module(library(lists), [member/2]).
:- use_module(library(apply), [maplist/3]).
:- use_module(library(pairs), [pairs_values/2]).
:- use_module(library(aggregate), [aggregate_all/3]).

/** <module> Object models: the sizes and masses of the things the simulator builds

The object catalogue (`models/objects.json`, beside the world file) describes each
object type the simulator builds: its shape and mass, the handle bars fixed to it, and
its grasp points. The knowledge base takes the size (the bounding box `[X, Y, Z]`, m, in
the object's frame), the mass, and where the hands grip the handles of those types from
it, so that they are written once; ontology.pl states them for the classes that have no
model. A shape's box: `box [X, Y, Z]` is itself, a `cylinder`, `open_cylinder` or
`plate` `[Radius, Height|_]` is `[2 Radius, 2 Radius, Height]`.

    ?- model_size(cup, Size), model_mass(cup, Mass).
    Size = [0.08, 0.08, 0.1],
    Mass = 0.25.

    ?- model_handle_grasps(cooking_pot, Points).
    Points = [[0.0, 0.145, 0.115], [0.0, -0.145, 0.115]].
*/

:- dynamic([model_/3, model_handles_/2], [incremental(true)]).  % ontology's tables depend on them

%!  model_size(?Type, ?Size:list) is nondet.
%
%   Size is the bounding box `[X, Y, Z]` (m) of the model of Type.

model_size(Type, Size) :-
    model_(Type, Size, _).

%!  model_mass(?Type, ?Mass:number) is nondet.
%
%   Mass (kg) of the model of Type.

model_mass(Type, Mass) :-
    model_(Type, _, Mass).

%!  model_handle_grasps(?Type, ?Points:list) is nondet.
%
%   Points are where the hands grip the handles of Type, one per handle bar in the
%   catalogue's order: of the model's grasp points, the one nearest the bar (`[X, Y, Z]`,
%   m, in the body frame: the centre of the bottom face). Types without handle bars
%   have none.

model_handle_grasps(Type, Points) :-
    model_handles_(Type, Points).

%!  object_models_load(+File) is det.
%
%   Replace the models with those of the object catalogue File (JSON); a relative File
%   is resolved against the project directory. A file with an error leaves the models
%   as they were.
%
%   @error existence_error(source_sink, File) if File does not exist.
%   @error existence_error(key, Key), type_error/2 or domain_error/2 with context
%          object_model(File, Type) for an entry without a shape, size or mass, or
%          with a bad one.

object_models_load(File0) :-
    must_be(atomic, File0),
    resolve_file(File0, File),
    setup_call_cleanup(open(File, read, In, [encoding(utf8)]),
                       json_read_dict(In, Catalogue, [value_string_as(atom)]),
                       close(In)),
    (   is_dict(Catalogue), get_dict(types, Catalogue, Types), is_dict(Types)
    ->  true
    ;   throw(error(existence_error(key, types), object_model(File, catalogue)))
    ),
    findall(model_(Type, Size, Mass)-model_handles_(Type, Handles),
            ( get_dict(Type, Types, Entry), model_entry(File, Type, Entry, Size, Mass, Handles) ),
            Models),
    retractall(model_(_, _, _)),
    retractall(model_handles_(_, _)),
    forall(member(M-_, Models), assertz(M)),
    forall(( member(_-H, Models), H \= model_handles_(_, []) ), assertz(H)).
:- det(object_models_load/1).

model_entry(File, Type, Entry, Size, Mass, Handles) :-
    catch(( must_be(dict, Entry),
            entry_value(Entry, shape, Shape),
            entry_value(Entry, size, Dimensions),
            must_be(list(number), Dimensions),
            bounding_box(Shape, Dimensions, Size),
            entry_value(Entry, mass, Mass),
            must_be(number, Mass),
            (   Mass > 0 -> true ; domain_error(positive_mass, Mass) ),
            handle_grasps(Entry, Handles) ),
          error(Formal, _),
          throw(error(Formal, object_model(File, Type)))).

%   handle_grasps(+Entry, -Points): per handle bar [X, Y, Z, Length] of the entry, the
%   grasp point [X, Y, Z] nearest the bar's centre.
handle_grasps(Entry, Points) :-
    (   get_dict(handles, Entry, Bars)
    ->  must_be(list(list(number)), Bars)
    ;   Bars = []
    ),
    (   Bars == []
    ->  Points = []
    ;   entry_value(Entry, grasps, Grasps),
        must_be(dict, Grasps),
        dict_pairs(Grasps, _, Named),
        pairs_values(Named, Candidates),
        must_be(list(list(number)), Candidates),
        maplist(nearest_grasp(Candidates), Bars, Points)
    ).

nearest_grasp(Candidates, [X, Y, Z|_], Point) :-
    !,
    (   aggregate_all(min(D, P), ( member(P, Candidates), P = [PX, PY, PZ],
                                   D is (PX - X)**2 + (PY - Y)**2 + (PZ - Z)**2 ), min(_, Point))
    ->  true
    ;   domain_error(grasp_points, Candidates)      % none of three coordinates
    ).
nearest_grasp(_, Bar, _) :-
    domain_error(handle_bar, Bar).

entry_value(Entry, Key, Value) :-
    (   get_dict(Key, Entry, Value)
    ->  true
    ;   existence_error(key, Key)
    ).

bounding_box(box, [X, Y, Z], [X, Y, Z]) :- !.
bounding_box(Round, [R, H|_], [D, D, H]) :-
    memberchk(Round, [cylinder, open_cylinder, plate]), !,
    D is 2*R.
bounding_box(Shape, Dimensions, _) :-
    domain_error(shape_dimensions, Shape-Dimensions).

% Relative names are relative to the project directory, one above this file.
resolve_file(File0, File) :-
    (   is_absolute_file_name(File0)
    ->  File = File0
    ;   module_property(object_models, file(Here)),
        file_directory_name(Here, PrologDir),
        directory_file_path(PrologDir, '..', Root),
        directory_file_path(Root, File0, File1),
        absolute_file_name(File1, File)
    ),
    (   exists_file(File)
    ->  true
    ;   existence_error(source_sink, File0)
    ).

:- initialization(object_models_load('models/objects.json')).
