/*  The knowledge base's modules call each other only through their export lists.

    Every source file under prolog/ is read term by term (read_term/3) and the goals of
    its clause bodies, its directives and its grammar rules are walked for module-
    qualified references M:Goal (and M:Name/Arity).  Where M is a module of the project
    other than the file's own, Name/Arity must be exported by M or be a multifile
    predicate of M (a hook such as plans:plan/2 or ontology:individual_type/2).
    Calls into library modules (lists:, janus's builtins:, prolog:, user:) are not
    the project's interfaces and are not checked.
*/
:- use_module(library(plunit)).
:- use_module(library(lists), [member/2, append/3]).
:- use_module(library(apply), [forall/2]).
:- use_module(library(filesex), [directory_member/3]).

:- prolog_load_context(directory, Dir),
   directory_file_path(Dir, '../../prolog', Prolog0),
   absolute_file_name(Prolog0, Prolog, [file_type(directory)]),
   nb_setval(module_interfaces_root, Prolog).

:- begin_tests(module_interfaces).

test(qualified_goals_name_exported_predicates) :-
    findall(Breach, interface_breach(Breach), Breaches),
    forall(member(File:Line-Ref, Breaches),
           format(user_error, "~w:~w: ~q is neither exported nor multifile~n", [File, Line, Ref])),
    Breaches == [].

test(the_scan_sees_qualified_goals, true(Refs == [beliefs:robot_state/2, designators:designator_solution/2])) :-
    term_references(( a :- ( beliefs:robot_state(idle, _) -> findall(S, designators:designator_solution(d, S), _) ; true ) ),
                    user, Refs0),
    msort(Refs0, Refs).

test(the_scan_reads_indicators_and_nonterminals, true(Refs == [kb_messages:m/4, plans:plan_check/0])) :-
    term_references(( :- forall(current_predicate(plans:plan_check/0), true) ), user, Refs1),
    term_references(( a --> kb_messages:m(x, y), [b] ), user, Refs2),
    append(Refs1, Refs2, Refs0),
    msort(Refs0, Refs).

:- end_tests(module_interfaces).

%   interface_breach(-Breach): Breach = File:Line-M:Name/Arity, a reference in a project
%   file to a predicate of another project module that is not part of its interface.
interface_breach(Relative:Line-Ref) :-
    nb_getval(module_interfaces_root, Root),
    project_modules(Modules),
    member(_-File, Modules),
    file_module(File, Own),
    file_term(File, Own, Term, Line),
    term_references(Term, Own, Refs),
    member(Ref, Refs),
    Ref = M:_,
    M \== Own,
    memberchk(M-_, Modules),
    \+ interface_reference(Ref),
    directory_file_path(Root, Relative, File).

%   project_modules(-Pairs): Module-File for every module file under prolog/.
project_modules(Pairs) :-
    nb_getval(module_interfaces_root, Root),
    findall(M-File,
            ( directory_member(Root, File, [recursive(true), extensions([pl])]),
              file_module(File, M)
            ),
            Pairs).

file_module(File, Module) :-
    setup_call_cleanup(open(File, read, In),
                       read_term(In, First, []),
                       close(In)),
    First = (:- module(Module, _)).

%   interface_reference(+M:Name/Arity): exported by M, or multifile in M.
interface_reference(M:Name/Arity) :-
    (   current_module(M) -> true ; module_file_loaded(M) ),
    (   module_property(M, exports(Exports)),
        memberchk(Name/Arity, Exports)
    ->  true
    ;   functor(Head, Name, Arity),
        predicate_property(M:Head, multifile)
    ).

module_file_loaded(M) :-
    project_modules(Modules),
    memberchk(M-File, Modules),
    load_files(File, [if(not_loaded), imports([])]).

%   file_term(+File, +Module, -Term, -Line): the terms of File, read with Module's
%   operators, and the line each starts on.
file_term(File, Module, Term, Line) :-
    setup_call_cleanup(open(File, read, In),
                       read_terms(In, Module, Terms),
                       close(In)),
    member(Term-Line, Terms).

read_terms(In, Module, Terms) :-
    read_term(In, Term, [term_position(Pos), module(Module)]),
    (   Term == end_of_file
    ->  Terms = []
    ;   stream_position_data(line_count, Pos, Line),
        Terms = [Term-Line|Rest],
        read_terms(In, Module, Rest)
    ).

%   term_references(+Term, +Module, -Refs): the qualified predicate references of a
%   clause, directive or grammar rule read in Module.
term_references(Term, Module, Refs) :-
    findall(Ref, term_reference(Term, Module, Ref), Refs).

term_reference((:- Directive), _, Ref) :- !,
    directive_goal(Directive, Goal),
    goal_reference(Goal, Ref).
term_reference((Head --> Body), _, Ref) :- !,
    (   head_reference(Head, Ref)
    ;   nonterminal_reference(Body, Ref)
    ).
term_reference((Head :- Body), _, Ref) :- !,
    (   head_reference(Head, Ref)
    ;   goal_reference(Body, Ref)
    ).
term_reference(Head, _, Ref) :-
    head_reference(Head, Ref).

%   Declarations name predicates without calling them; goals run as directives do.
directive_goal(Directive, _) :-
    var(Directive), !, fail.
directive_goal(initialization(Goal), Goal) :- !.
directive_goal(initialization(Goal, _), Goal) :- !.
directive_goal(Directive, _) :-
    functor(Directive, Name, _),
    memberchk(Name, [module, use_module, reexport, ensure_loaded, multifile, dynamic,
                     discontiguous, meta_predicate, det, table, set_prolog_flag, op,
                     if, elif, else, endif, license]), !,
    fail.
directive_goal(Goal, Goal).

head_reference(Head, M:Name/Arity) :-
    nonvar(Head),
    Head = M:Goal,
    atom(M),
    callable(Goal),
    functor(Goal, Name, Arity).

%   goal_reference(+Body, -Ref): each M:Goal in Body, at any depth (the goal arguments
%   of findall/3, forall/2, catch/3, clause/2 ... included), and each M:Name/Arity.
goal_reference(Term, _) :-
    \+ compound(Term), !,
    fail.
goal_reference(M:(Name/Arity), M:Name/Arity) :-
    atom(M), atom(Name), integer(Arity), !.
goal_reference(M:(Name//Arity), M:Name/Arity2) :-
    atom(M), atom(Name), integer(Arity), !,
    Arity2 is Arity + 2.
goal_reference(M:Goal, Ref) :-
    atom(M),
    callable(Goal),
    functor(Goal, Name, Arity),
    Ref = M:Name/Arity.
goal_reference(Term, Ref) :-
    compound_name_arguments(Term, _, Args),
    member(Arg, Args),
    goal_reference(Arg, Ref).

%   nonterminal_reference(+Body, -Ref): each M:NonTerminal of a grammar body, with the
%   two arguments of its list, and the qualified goals of its {}/1 parts.
nonterminal_reference(Body, _) :-
    \+ compound(Body), !,
    fail.
nonterminal_reference({Goal}, Ref) :- !,
    goal_reference(Goal, Ref).
nonterminal_reference(M:NonTerminal, M:Name/Arity) :-
    atom(M),
    callable(NonTerminal), !,
    functor(NonTerminal, Name, Arity0),
    Arity is Arity0 + 2.
nonterminal_reference(Body, Ref) :-
    Body =.. [Control|Parts],
    memberchk(Control, [',', ';', '|', '->', '\\+', call]),
    member(Part, Parts),
    nonterminal_reference(Part, Ref).
