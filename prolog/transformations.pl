:- module(transformations,
          [ plan_transformation/3,        % ?Name, +Seq0, -Plan
            transformation/2,             % ?Name, ?Description
            default_transformation/1,     % ?Name
            transformation_names/2,       % +Text, -Names
            transformations_select/1,     % +Names
            transformations_active/1,     % -Names
            plan_transformed/3,           % +Plan0, -Plan, -Applied
            plan_transformed/4,           % +Names, +Plan0, -Plan, -Applied
            transformation_check/0,       % every rule's examples rewrite to well-formed plans
            designator_for_rewrite/2      % +Description, -Id
          ]).
:- use_module(library(error), [must_be/2]).
:- use_module(library(lists), [member/2, reverse/2]).
:- use_module(library(apply), [maplist/3, foldl/4, foldl/5, include/3]).
:- use_module(library(yall)).
:- use_module(plans, [check_node/1]).
:- use_module(heuristics, [designator_id/2]).

/** <module> Plan transformations: rewrite rules over plan terms (the paper's last section)

A transformation rule is a clause group of plan_transformation(Name, Seq0, Plan): it
matches a sequence of steps `seq(Steps0)` of an expanded plan, checks a condition
against the knowledge base and the beliefs, and gives the plan that replaces the
sequence; where it does not match, it fails and the sequence stays as it was.  The
rewrite is an ordinary plan term: the executive runs it as any other, its monitors and
recovery included.  Each rule is a file under transformations/ that declares its name
with transformation/2; the rules apply in the order they are loaded here.

The executive applies the selected rules (transformations_select/1) to the plan of
every goal when it expands it (executive:executive_plan/2), so a new plan added as a
clause is transformed by the same rules where they match, and records each rewrite:

    ?- plan_transformation(reordered_items,
           seq([ achieve(cover_placed(alice, plate)), achieve(cover_placed(alice, fork)),
                 achieve(cover_placed(bob, plate)), achieve(cover_placed(bob, fork)) ]), P).
    P = seq([ achieve(cover_placed(alice, plate)), achieve(cover_placed(bob, plate)),
              achieve(cover_placed(alice, fork)), achieve(cover_placed(bob, fork)) ]).
*/

:- multifile plan_transformation/3, transformation/2, default_transformation/1,
             transformation_example/2.
:- dynamic selected/1.

%!  plan_transformation(?Name, +Seq0, -Plan) is semidet.
%
%   The rule Name rewrites the sequence Seq0 (a `seq(Steps)` node of an expanded plan)
%   to Plan; fails where the rule does not match (multifile: one clause group per rule
%   file under transformations/).

%!  transformation(?Name, ?Description) is nondet.
%
%   The transformation rules, in the order they apply (multifile, one per rule file).

%!  default_transformation(?Name) is nondet.
%
%   The rules that `chores run` applies unless told otherwise (multifile).

%!  transformation_example(?Name, ?Seq0) is nondet.
%
%   A sequence the rule Name is meant to rewrite: transformation_check/0 (run by
%   plan_check/0) rewrites it and checks that the rewrite is a well-formed plan
%   (multifile, beside the rule).

:- use_module(transformations/transport).
:- use_module(transformations/reordered_items).
:- use_module(transformations/both_hands).
:- use_module(transformations/container_left_open).

%!  transformation_names(+Text, -Names) is det.
%
%   The rules that Text selects: `default`, `none`, or names separated by commas, put
%   in the order the rules apply.
%
%   @error existence_error(transformation, Name) for a name no rule has; its context
%          known(Names) lists the rules there are.

transformation_names(Text, Names) :-
    must_be(text, Text),
    split_string(Text, ",", " ", Parts0),
    exclude_empty(Parts0, Parts),
    (   Parts == ["default"]
    ->  findall(N, ( transformation(N, _), default_transformation(N) ), Names)
    ;   Parts == ["none"]
    ->  Names = []
    ;   maplist(known_name, Parts, Given),
        findall(N, ( transformation(N, _), memberchk(N, Given) ), Names)
    ).

exclude_empty(Parts0, Parts) :-
    include([P]>>(P \== ""), Parts0, Parts).

known_name(Part, Name) :-
    atom_string(Name, Part),
    (   transformation(Name, _)
    ->  true
    ;   findall(N, transformation(N, _), Known),
        throw(error(existence_error(transformation, Name), known(Known)))
    ).

%!  transformations_select(+Names) is det.
%
%   The rules the executive applies from now on when it expands a plan (none until
%   told; executive_reset/0 does not change the selection).
%
%   @error existence_error(transformation, Name) for a name no rule has.

transformations_select(Names) :-
    must_be(list(atom), Names),
    forall(member(N, Names), known_name(N, _)),
    retractall(selected(_)),
    assertz(selected(Names)).

%!  transformations_active(-Names) is det.
%
%   The rules selected for the executive (`[]` when none was selected).

transformations_active(Names) :-
    (   selected(Names0) -> Names = Names0 ; Names = [] ).

%!  plan_transformed(+Plan0, -Plan, -Applied) is det.
%!  plan_transformed(+Names, +Plan0, -Plan, -Applied) is det.
%
%   Plan is Plan0 rewritten by the rules Names (by default, the selected ones), each
%   rule in turn over the whole plan: it is tried on every sequence, outermost first,
%   but not inside the alternatives of a try_in_order/1 nor inside a part a rule has
%   rewritten.  Applied lists applied(Name, Replaced, By) for each rewrite: the steps
%   it replaced and those that replace them (the steps both sequences share at their
%   ends left out).
%
%   @error plan_error(plan_transformation(Name), File:Line, Formal) when the rewrite of
%          the rule clause at File:Line is not a well-formed plan.

plan_transformed(Plan0, Plan, Applied) :-
    transformations_active(Names),
    plan_transformed(Names, Plan0, Plan, Applied).

plan_transformed(Names, Plan0, Plan, Applied) :-
    foldl(apply_rule, Names, Plan0-[], Plan-Applied0),
    reverse(Applied0, Applied).

apply_rule(Name, Plan0-A0, Plan-A) :-
    rewrite_node(Name, Plan0, Plan, A0, A).

rewrite_node(_, Node, Node, A, A) :-
    var(Node), !.
rewrite_node(Name, seq(Steps0), Plan, A0, A) :-
    is_list(Steps0),
    rule_rewrite(Name, seq(Steps0), Plan1),
    !,
    changed_part(seq(Steps0), Plan1, Replaced, By),
    A = [applied(Name, Replaced, By)|A0],
    Plan = Plan1.
rewrite_node(Name, seq(Steps0), seq(Steps), A0, A) :- !,
    (   is_list(Steps0)
    ->  foldl(rewrite_child(Name), Steps0, Steps, A0, A)
    ;   Steps = Steps0, A = A0
    ).
rewrite_node(Name, par(Steps0), par(Steps), A0, A) :-
    is_list(Steps0), !,
    foldl(rewrite_child(Name), Steps0, Steps, A0, A).
rewrite_node(Name, with_failure_handling(B0, H), with_failure_handling(B, H), A0, A) :- !,
    rewrite_node(Name, B0, B, A0, A).
rewrite_node(Name, monitor(C, K, B0), monitor(C, K, B), A0, A) :- !,
    rewrite_node(Name, B0, B, A0, A).
rewrite_node(_, Node, Node, A, A).

rewrite_child(Name, Step0, Step, A0, A) :-
    rewrite_node(Name, Step0, Step, A0, A).

%   rule_rewrite(+Name, +Seq0, -Plan): the first clause of the rule that matches, its
%   rewrite checked for well-formedness, a bad one reported with the clause's place.
rule_rewrite(Name, Seq0, Plan) :-
    clause(plan_transformation(Name, Seq0, Plan), Body, Ref),
    call(Body),
    !,
    rewrite_checked(Name, Ref, Plan).

rewrite_checked(Name, Ref, Plan) :-
    catch(check_node(Plan), error(Formal, _),
          ( clause_place(Ref, Place),
            throw(error(plan_error(plan_transformation(Name), Place, Formal), _)) )).

clause_place(Ref, File:Line) :-
    (   clause_property(Ref, file(File)) -> true ; File = unknown ),
    (   clause_property(Ref, line_count(Line)) -> true ; Line = 0 ).

%   changed_part(+Seq0, +Plan, -Replaced, -By): the steps of Seq0 that Plan changed
%   (the common first and last steps of both left out), and what replaced them.
changed_part(seq(Steps0), seq(Steps), Replaced, By) :-
    is_list(Steps), !,
    common_prefix(Steps0, Steps, Rest0, Rest),
    reverse(Rest0, R0), reverse(Rest, R),
    common_prefix(R0, R, S0, S),
    reverse(S0, Replaced), reverse(S, By).
changed_part(seq(Steps0), Plan, Steps0, [Plan]).

common_prefix([X|Xs], [Y|Ys], Rest0, Rest) :-
    X == Y, !,
    common_prefix(Xs, Ys, Rest0, Rest).
common_prefix(Xs, Ys, Xs, Ys).

%!  transformation_check is det.
%
%   Each rule rewrites each of its examples (transformation_example/2) to a well-formed
%   plan, or does not match it.  Run by plan_check/0.
%
%   @error plan_error(plan_transformation(Name), File:Line, Formal) for a rule clause
%          whose rewrite is malformed.

transformation_check :-
    setup_call_cleanup(
        nb_setval('$transformation_check', true),
        forall(( transformation(Name, _),
                 transformation_example(Name, Seq0) ),
               \+ \+ ignore(rule_rewrite(Name, Seq0, _))),
        nb_setval('$transformation_check', false)).

:- multifile prolog:message//1.

prolog:message(error(existence_error(transformation, Name), known(Known))) -->
    { atomic_list_concat(Known, ', ', Names) },
    [ 'Unknown transformation ~q: use ~w, or default, or none'-[Name, Names] ].

%!  designator_for_rewrite(+Description, -Id) is det.
%
%   The designator a rewrite refers to, the same id the plans of the description will
%   use (designator_id/2); while transformation_check/0 runs, the description itself,
%   so that checking the rules creates no designator of the run.

designator_for_rewrite(Description, Id) :-
    (   nb_current('$transformation_check', true)
    ->  Id = Description
    ;   designator_id(Description, Id)
    ).
