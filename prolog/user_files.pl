:- module(user_files,
          [ user_file_load/1            % +File
          ]).
:- use_module(library(error), [existence_error/2]).
:- use_module(plans, [plan_check/0]).

/** <module> A user's own files of plans, heuristics, classes and recovery

A user extends the library without editing it: a file of clauses for the open
predicates of the knowledge base (plans with their recovery, `plans:plan/2`;
`plans:holds/1`; classes and their properties, `ontology:is_a/2` and `ontology:has/3`;
heuristics in a module of the file's own, named module-qualified in a plan's heuristics
slot), loaded after the project's files, as `swipl prolog/kb.pl FILE.pl` does
interactively.  `chores run`, `trials`, `plan` and `query` take it with `--load FILE.pl`.

    ?- user_file_load('my_plans.pl').

A clause for a multifile predicate of the knowledge base must say so in its file, as
the project's own plan files do:

    :- multifile plans:plan/2.
    plans:plan(cup_cleared(Cup), plan{ level: higher_level, ... }).
*/

%!  user_file_load(+File) is det.
%
%   Consults File into the knowledge base, then checks every plan (plan_check/0), the
%   user's with their file and line.
%
%   @error existence_error(source_sink, File) if there is no such file.
%   @error user_file_error(File:Line, Message) for the first error the loading printed
%          (a syntax error, a clause for a static predicate of the knowledge base).
%   @error plan_error(Goal, File:Line, Problem) from plan_check/0.

user_file_load(File) :-
    (   absolute_file_name(File, Path, [access(read), file_type(prolog), file_errors(fail)])
    ->  true
    ;   existence_error(source_sink, File)
    ),
    nb_setval(user_file_errors, []),
    setup_call_cleanup(
        asserta((user:message_hook(Term, error, Lines) :- user_files:noted(Term, Lines)), Ref),
        load_files(user:Path, [if(not_loaded)]),
        erase(Ref)),
    nb_getval(user_file_errors, Errors),
    (   reverse(Errors, [Place-Message|_])
    ->  throw(error(user_file_error(Place, Message), _))
    ;   true
    ),
    plan_check.

%   noted(+Term, +Lines): an error message while a user's file loads, kept with the
%   file and line it names instead of printed (user_file_load/1 throws the first).
noted(Term, Lines) :-
    message_place(Term, Place),
    message_text(Lines, Message),
    nb_getval(user_file_errors, Errors),
    nb_setval(user_file_errors, [Place-Message|Errors]).

message_place(error(_, file(File, Line, _, _)), File:Line) :- !.
message_place(_, Place) :-
    (   source_location(File, Line) -> Place = File:Line ; Place = unknown:0 ).

message_text(Lines, Text) :-
    catch(with_output_to(string(Text0), print_message_lines(current_output, '', Lines)), _, fail), !,
    split_string(Text0, "", " \n", [Text]).
message_text(_, "an error").

:- multifile prolog:error_message//1.

prolog:error_message(user_file_error(File:Line, Message)) -->
    (   { sub_string(Message, 0, _, _, File) }      % the message names the place itself
    ->  [ '~s'-[Message] ]
    ;   [ '~w:~w: ~s'-[File, Line, Message] ]
    ).
