:- module(object_models,
          [ object_models_load/1,       % +File
            model_size/2,               % ?Type, ?[X, Y, Z]
            model_mass/2                % ?Type, ?Mass
          ]).
:- use_module(library(error), [must_be/2, domain_error/2, existence_error/2]).
:- use_module(library(http/json), [json_read_dict/3]).
:- use_module(library(lists), [member/2]).

/** <module> Object models: the sizes and masses of the things the simulator builds

The object catalogue (`models/objects.json`, beside the world file) describes each
object type the simulator builds: its shape and mass. The knowledge base takes the
size (the bounding box `[X, Y, Z]`, m, in the object's frame) and the mass of those
types from it, so that they are written once; ontology.pl states them for the classes
that have no model. A shape's box: `box [X, Y, Z]` is itself, a `cylinder`,
`open_cylinder` or `plate` `[Radius, Height|_]` is `[2 Radius, 2 Radius, Height]`.

    ?- model_size(cup, Size), model_mass(cup, Mass).
    Size = [0.08, 0.08, 0.1],
    Mass = 0.25.
*/

:- dynamic([model_/3], [incremental(true)]).   % Type, Size, Mass: ontology's tables depend on it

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
    findall(model_(Type, Size, Mass),
            ( get_dict(Type, Types, Entry), model_entry(File, Type, Entry, Size, Mass) ),
            Models),
    retractall(model_(_, _, _)),
    forall(member(M, Models), assertz(M)).
:- det(object_models_load/1).

model_entry(File, Type, Entry, Size, Mass) :-
    catch(( must_be(dict, Entry),
            entry_value(Entry, shape, Shape),
            entry_value(Entry, size, Dimensions),
            must_be(list(number), Dimensions),
            bounding_box(Shape, Dimensions, Size),
            entry_value(Entry, mass, Mass),
            must_be(number, Mass),
            (   Mass > 0 -> true ; domain_error(positive_mass, Mass) ) ),
          error(Formal, _),
          throw(error(Formal, object_model(File, Type)))).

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
