/*  Run every plunit suite under tests/prolog and print one machine-readable line:

        plunit: P passed, F failed

    An error while loading a suite (a syntax error, a clause that does not compile)
    counts as a failed test: the tests it would have held did not run.

    Usage: swipl tests/prolog/run_all.pl
*/
:- initialization(main, main).
:- multifile user:message_hook/3.
:- dynamic user:message_hook/3, load_error/0.

% counts an error printed while the suites load, and lets it be printed
note_load_error :-
    assertz(load_error).

main :-
    source_file(main, Here),
    file_directory_name(Here, Dir),
    directory_file_path(Dir, '../../prolog/kb.pl', KB),
    load_files(KB, [if(not_loaded)]),
    directory_file_path(Dir, '*.plt', Pattern),
    expand_file_name(Pattern, Suites),
    asserta((user:message_hook(_, error, _) :- note_load_error, fail), Hook),
    maplist([F]>>load_files(F, [if(not_loaded)]), Suites),
    erase(Hook),
    aggregate_all(count, load_error, LoadErrors),
    catch(run_tests(all, [summary(S)]), E, (print_message(error, E), fail)),
    !,
    Failed is S.failed + S.timeout + LoadErrors,
    format("plunit: ~d passed, ~d failed~n", [S.passed, Failed]),
    (   Failed =:= 0 -> halt(0) ; halt(1) ).
main :-
    format("plunit: 0 passed, 1 failed~n"),
    halt(1).
