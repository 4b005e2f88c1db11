/*  Run every plunit suite under tests/prolog and print one machine-readable line:

        plunit: P passed, F failed

    Usage: swipl tests/prolog/run_all.pl
*/
:- initialization(main, main).

main :-
    source_file(main, Here),
    file_directory_name(Here, Dir),
    directory_file_path(Dir, '../../prolog/kb.pl', KB),
    load_files(KB, [if(not_loaded)]),
    directory_file_path(Dir, '*.plt', Pattern),
    expand_file_name(Pattern, Suites),
    maplist([F]>>load_files(F, [if(not_loaded)]), Suites),
    catch(run_tests(all, [summary(S)]), E, (print_message(error, E), fail)),
    !,
    Failed is S.failed + S.timeout,
    format("plunit: ~d passed, ~d failed~n", [S.passed, Failed]),
    (   Failed =:= 0 -> halt(0) ; halt(1) ).
main :-
    format("plunit: 0 passed, 1 failed~n"),
    halt(1).
