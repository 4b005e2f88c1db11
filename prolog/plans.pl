:- module(plans,
          [ goal_plan/2,              % +Goal, -Plan
            plan_expansion/3,         % +Goal, +Slots, -Plan
            plan_slot/3,              % ?GoalName, ?Slot, ?Value
            subgoal_of/2,             % ?GoalName, ?SubgoalName
            goal_holds/1,             % +Goal
            goal_level/2,             % ?GoalName, ?Level
            plan_check/0,             % all plan clauses are well formed
            check_node/1              % +ControlStructure
          ]).
:- reexport(robot_interface, [basic_goal/2]).
:- use_module(library(error), [must_be/2, existence_error/2, domain_error/2, type_error/2]).
:- use_module(library(lists), [append/2, append/3, member/2]).
:- use_module(library(apply), [maplist/2, maplist/3, foldl/5, foldl/6]).
:- use_module(failure_kinds, [failure_kind/1]).
:- use_module(control_structures, [control_structure/1]).
:- use_module(plan_slots, [plan_slot_name/1, plan_slot_name/3, plan_slot_default/2]).

/** <module> The plan library: plans in the structure of the paper's Figure 3

A plan is a clause of plan/2: the goal it achieves and its slots

    plan(Goal, plan{ level: Level, subgoals: Body, ... }).

The slots, what each holds and its default, are the table of plan_slots.pl; the control
structures Body is built of, the table of control_structures.pl; the basic goals that
perform/2 names, the table of robot_interface.pl.  A new plan is a new clause of
plan/2: the executive interprets it as data.

    ?- subgoal_of(entity_picked_up, S).
    S = enclosing_entity_opened ;
    ...
*/

:- multifile plan/2, holds/1, outcome_goal/1.
:- discontiguous plan/2, holds/1, outcome_goal/1.


%!  outcome_goal(?GoalName) is nondet.
%
%   holds/1 of goals named GoalName states the goal's whole outcome (a thing where it
%   should be, a door closed), not a part of it (an entity in the hand, not yet out of
%   the cupboard): such a goal that holds after a failure needs no recovery
%   (multifile, declared beside the holds/1 clauses).

%!  plan(?Goal, ?Slots) is nondet.
%
%   The plans of the library (multifile: defined in prolog/plans/*.pl).

%!  holds(+Goal) is semidet.
%
%   Goal is already achieved according to the robot's beliefs (multifile).

:- use_module(plans/basic_goals).
:- use_module(plans/basic_manipulation).
:- use_module(plans/higher_level).
:- use_module(plans/cooking).
:- use_module(plans/activities).

%!  goal_plan(+Goal, -Plan) is nondet.
%
%   Plan is the plan term of Goal, its heuristics run against the current beliefs:
%   with_failure_handling(seq(Steps), recovering(Goal, Recoveries)) where Steps are the
%   prepare goals, the subgoals and the clean-up goals, and Recoveries the plan's
%   recovery slot with its variables bound. Alternative plans on backtracking.
%
%   @error existence_error(plan, Goal) if no plan achieves Goal.

goal_plan(Goal, Plan) :-
    must_be(callable, Goal),
    (   \+ \+ clause(plan(Goal, _), true)
    ->  true
    ;   existence_error(plan, Goal)
    ),
    plan(Goal, Slots),
    plan_expansion(Goal, Slots, Plan).

%!  plan_expansion(+Goal, +Slots, -Plan) is semidet.
%
%   The plan term of one plan clause of Goal: its heuristics run, its generators
%   expanded, its prepare, subgoals and clean-up in sequence.
%
%   @throws plan_failure(Kind, Context) from a heuristic that found no value.

plan_expansion(Goal, Slots, Plan) :-
    slot(Slots, heuristics, Heuristics),
    maplist(call_heuristic, Heuristics),
    slot(Slots, prepare, Prepare),
    slot(Slots, subgoals, Body0),
    expand_generators(Body0, Body),
    slot(Slots, cleanup, Cleanup),
    maplist(wrap_achieve, Prepare, PrepareSteps),
    maplist(wrap_achieve, Cleanup, CleanupSteps),
    append([PrepareSteps, [Body], CleanupSteps], Steps),
    slot(Slots, recovery, Recoveries),
    Plan = with_failure_handling(seq(Steps), recovering(Goal, Recoveries)).

%   expand_generators(+Body0, -Body): for_each(Generator, Step) becomes a seq/1 and
%   try_each(Generator, Step) a try_in_order/1 of Step for each solution of Generator
%   (a heuristic), so that a plan states its structure for any number of steps.
expand_generators(Body, Body) :-
    var(Body), !.
expand_generators(for_each(Generator, Step), seq(Steps)) :- !,
    findall(Step, call_heuristic(Generator), Steps0),
    maplist(expand_generators, Steps0, Steps).
expand_generators(try_each(Generator, Step), try_in_order(Steps)) :- !,
    findall(Step, call_heuristic(Generator), Steps0),
    maplist(expand_generators, Steps0, Steps).
expand_generators(Body0, Body) :-
    compound(Body0),
    control_children(Body0, Children0), !,
    maplist(expand_generators, Children0, Children),
    control_rebuild(Body0, Children, Body).
expand_generators(Body, Body).

%   control_rebuild(+Node0, +Children, -Node): Node0 with its children (control_children/2)
%   replaced by Children.
control_rebuild(Node0, Children, Node) :-
    control_template(Node0, Template),
    Node0 =.. [Name|Args0],
    Template =.. [Name|Roles],
    foldl(rebuild_argument, Roles, Args0, Args, Children, []),
    Node =.. [Name|Args].

rebuild_argument(plans, Plans0, Plans, Children0, Children) :- !,
    length(Plans0, N),
    length(Plans, N),
    append(Plans, Children, Children0).
rebuild_argument(plan, _, Plan, [Plan|Children], Children) :- !.
rebuild_argument(_, Arg, Arg, Children, Children).

call_heuristic(Heuristic) :-
    call(heuristics:Heuristic).

wrap_achieve(Goal, achieve(Goal)).

slot(Slots, Key, Value) :-
    (   get_dict(Key, Slots, Value0)
    ->  Value = Value0
    ;   plan_slot_default(Key, Value)
    ).

%!  goal_holds(+Goal) is semidet.
%
%   Goal holds in the robot's beliefs, so achieving it can be skipped.

goal_holds(Goal) :-
    must_be(callable, Goal),
    catch(holds(Goal), Error, not_holding(Error)),
    !.

% A goal about a thing believed no more, or whose test finds no value (a designator
% without a reference), does not hold; other errors are errors.
not_holding(error(existence_error(object, _), _)) :- !, fail.
not_holding(plan_failure(_, _)) :- !, fail.
not_holding(Error) :-
    throw(Error).

%!  plan_slot(?GoalName, ?Slot, ?Value) is nondet.
%
%   Value is the Slot of a plan for goals named GoalName. The slots are those of the
%   table of plan_slots.pl; the derived one, `monitor`, is computed from the monitor/3
%   structures in the subgoals, as a list of FailureKind-Condition pairs.
%
%   @error domain_error(plan_slot, Slot) for a slot not in the table.

plan_slot(Name, Slot, Value) :-
    clause(plan(Goal, Slots), true),
    functor(Goal, Name, _),
    (   var(Slot)
    ->  (   plan_slot_name(Slot, Kind, _),
            Kind \== derived
        ;   plan_slot_name(Slot, derived, _)
        ),
        slot_value(Slots, Slot, Value)
    ;   plan_slot_name(Slot)
    ->  slot_value(Slots, Slot, Value)
    ;   domain_error(plan_slot, Slot)
    ).

slot_value(Slots, monitor, Value) :- !,
    plan_monitors(Slots, Value).
slot_value(Slots, Slot, Value) :-
    slot(Slots, Slot, Value).

plan_monitors(Slots, Monitors) :-
    slot(Slots, subgoals, Body),
    findall(Kind-Condition, sub_structure(monitor(Condition, Kind, _), Body), Monitors).

%!  goal_level(?GoalName, ?Level) is nondet.
%
%   Level of abstraction of the plans for GoalName.

goal_level(Name, Level) :-
    plan_slot(Name, level, Level).

%!  subgoal_of(?GoalName, ?SubgoalName) is nondet.
%
%   A plan for GoalName achieves goals named SubgoalName (prepare, subgoals, clean-up)
%   or performs the basic goal SubgoalName. The hierarchy of the paper's Figure 6.

subgoal_of(Name, Sub) :-
    clause(plan(Goal, Slots), true),
    functor(Goal, Name, _),
    slot(Slots, prepare, Prepare),
    slot(Slots, subgoals, Body),
    slot(Slots, cleanup, Cleanup),
    findall(S, plan_subgoal_name([Prepare, Body, Cleanup], S), Subs0),
    sort(Subs0, Subs),
    member(Sub, Subs).

plan_subgoal_name([Prepare, _, _], Name) :-
    member(G, Prepare), nonvar(G), functor(G, Name, _).
plan_subgoal_name([_, Body, _], Name) :-
    sub_structure(achieve(G), Body), nonvar(G), functor(G, Name, _).
plan_subgoal_name([_, Body, _], Name) :-
    sub_structure(perform(Name, _), Body), atom(Name).
plan_subgoal_name([_, Body, _], perceive) :-
    sub_structure(perceive(_), Body).
plan_subgoal_name([_, _, Cleanup], Name) :-
    member(G, Cleanup), nonvar(G), functor(G, Name, _).

%   sub_structure(?Pattern, +Body): Pattern occurs as a control structure in Body.
sub_structure(_, Body) :-
    var(Body), !, fail.
sub_structure(Pattern, Body) :-
    subsumes_term(Pattern, Body),
    Pattern = Body.
sub_structure(Pattern, Body) :-
    compound(Body),
    control_children(Body, Children),
    member(Child, Children),
    sub_structure(Pattern, Child).

%   control_children(+Node, -Children): the plans a control structure holds, its `plans`
%   and `plan` arguments (control_structures.pl), in order; fails for a leaf, or for a
%   list of children not yet filled in.
control_children(Node, Children) :-
    control_template(Node, Template),
    Template =.. [_|Roles],
    (   memberchk(plans, Roles) -> true ; memberchk(plan, Roles) ),
    Node =.. [_|Args],
    foldl(child_arguments, Roles, Args, Children, []).

child_arguments(plans, Plans, Children0, Children) :- !,
    is_list(Plans),
    append(Plans, Children, Children0).
child_arguments(plan, Plan, [Plan|Children], Children) :- !.
child_arguments(_, _, Children, Children).

%   control_template(+Node, -Template): the table's template of the control structure Node.
control_template(Node, Template) :-
    compound(Node),
    functor(Node, Name, Arity),
    functor(Template, Name, Arity),
    control_structure(Template),
    !.

%!  plan_check is det.
%
%   Checks every plan clause: its slots are known, its control structures well formed,
%   every achieved goal has a plan, every performed goal is a basic goal and every
%   heuristic it names is exported by the heuristics facade (check_heuristic/1); and,
%   where the transformation rules are loaded, that each rewrites its examples to a
%   well-formed plan (transformations:transformation_check/0).
%
%   @error plan_error(Clause, File:Line, Problem) for the first bad clause.

plan_check :-
    forall(clause(plan(Goal, Slots), true, Ref),
           check_plan_clause(Goal, Slots, Ref)),
    (   current_predicate(transformations:transformation_check/0)
    ->  transformations:transformation_check
    ;   true
    ).

check_plan_clause(Goal, Slots, Ref) :-
    (   nonvar(Ref), clause_property(Ref, file(File)) -> true ; File = unknown ),
    (   nonvar(Ref), clause_property(Ref, line_count(Line)) -> true ; Line = 0 ),
    catch(check_slots(Slots), error(Formal, _),
          throw(error(plan_error(Goal, File:Line, Formal), _))).

check_slots(Slots) :-
    (   is_dict(Slots, plan) -> true ; type_error(plan_dict, Slots) ),
    forall(get_dict(Key, Slots, _),
           (   plan_slot_name(Key, Kind, _), Kind \== derived
           ->  true
           ;   domain_error(plan_slot, Key)
           )),
    forall(plan_slot_name(Key, required, _),
           (   get_dict(Key, Slots, _)
           ->  true
           ;   existence_error(plan_slot, Key)
           )),
    get_dict(level, Slots, Level),
    must_be(oneof([basic_goal, basic_manipulation, higher_level, activity]), Level),
    slot(Slots, heuristics, Heuristics),
    must_be(list, Heuristics),
    maplist(check_heuristic, Heuristics),
    slot(Slots, prepare, Prepare),
    slot(Slots, cleanup, Cleanup),
    must_be(list, Prepare),
    must_be(list, Cleanup),
    maplist(check_goal, Prepare),
    maplist(check_goal, Cleanup),
    slot(Slots, subgoals, Body),
    check_node(Body),
    forall(( sub_structure(for_each(Generator, _), Body)
           ; sub_structure(try_each(Generator, _), Body)
           ),
           check_heuristic(Generator)),
    slot(Slots, recover, Kinds),
    must_be(list, Kinds),
    maplist(check_failure_kind, Kinds),
    slot(Slots, recovery, Recoveries),
    must_be(list, Recoveries),
    maplist(check_recovery(Kinds), Recoveries),
    forall(member(Kind, Kinds),
           (   memberchk(recovery(Kind, _, _), Recoveries)
           ->  true
           ;   domain_error(recovery_for_declared_kind, Kind)
           )).

% A recovery of a kind the recover slot declares: a budget and an action whose plan is
% a well-formed control structure.
check_recovery(Kinds, Recovery) :-
    (   Recovery = recovery(Kind, Budget, Action)
    ->  true
    ;   domain_error(recovery, Recovery)
    ),
    (   memberchk(Kind, Kinds)
    ->  true
    ;   domain_error(declared_kind_for_recovery, Kind)
    ),
    must_be(positive_integer, Budget),
    (   recovery:recovery_action(Action)
    ->  true
    ;   domain_error(recovery_action, Action)
    ),
    (   compound(Action), arg(1, Action, Plan) -> check_node(Plan) ; true ).


check_goal(Goal) :-
    (   var(Goal)
    ->  true
    ;   \+ \+ clause(plan(Goal, _), true)
    ->  true
    ;   existence_error(plan, Goal)
    ).

%   check_heuristic(+Goal): a goal a plan runs as a heuristic (in its heuristics slot,
%   or as the generator of a for_each/2 or try_each/2) is exported by the heuristics
%   facade, or is a built-in or library predicate (is/2, member/2); Module:Goal, a
%   user's heuristic, is exported or defined by Module.
check_heuristic(Goal) :-
    var(Goal), !.
check_heuristic(Module:Goal) :- !,
    must_be(atom, Module),
    must_be(callable, Goal),
    functor(Goal, Name, Arity),
    (   (   module_property(Module, exports(Exports)),
            memberchk(Name/Arity, Exports)
        ;   current_predicate(Module:Name/Arity)
        )
    ->  true
    ;   existence_error(heuristic, Module:Name/Arity)
    ).
check_heuristic(Goal) :-
    must_be(callable, Goal),
    functor(Goal, Name, Arity),
    (   module_property(heuristics, exports(Exports)),
        memberchk(Name/Arity, Exports)
    ->  true
    ;   predicate_property(system:Goal, built_in)
    ->  true
    ;   predicate_property(heuristics:Goal, imported_from(Library)),
        module_property(Library, class(library))
    ->  true
    ;   existence_error(heuristic, Name/Arity)
    ).

check_failure_kind(Kind) :-
    (   failure_kind(Kind) -> true ; domain_error(failure_kind, Kind) ).

%!  check_node(+ControlStructure) is det.
%
%   ControlStructure is a well-formed control structure: its achieved goals have plans,
%   its performed goals are basic goals, its failure kinds are known.
%
%   @error domain_error(control_structure, Node) for a malformed part.

check_node(Node) :-
    var(Node), !.
check_node(Node) :-
    control_template(Node, Template),
    !,
    Node =.. [_|Args],
    Template =.. [_|Roles],
    foldl(checked_argument, Roles, Args, Children0, []),
    maplist(check_node, Children0).
check_node(Node) :-
    domain_error(control_structure, Node).

%   checked_argument(+Role, +Argument, -Children0, +Children): Argument checked for its
%   role; the plans it holds, to be checked in turn.
checked_argument(plans, L, Children0, Children) :- !,
    node_list(L, Plans),
    append(Plans, Children, Children0).
checked_argument(plan, B, [B|Children], Children) :- !.
checked_argument(failure, Kind, Children, Children) :- !,
    check_failure_kind(Kind).
checked_argument(goal, G, Children, Children) :- !,
    check_goal(G).
checked_argument(basic_goal, Name, Children, Children) :- !,
    (   var(Name) -> true
    ;   basic_goal(Name, _) -> true
    ;   existence_error(basic_goal, Name)
    ).
checked_argument(_, _, Children, Children).

%   A list of children that a heuristic fills in at expansion is checked then.
node_list(L, []) :- var(L), !.
node_list(L, L) :- must_be(list, L).

:- multifile prolog:error_message//1.

prolog:error_message(plan_error(Goal, File:Line, Formal)) -->
    [ '~w:~w: in the plan for ~q: '-[File, Line, Goal] ],
    plan_problem(Formal).

plan_problem(existence_error(plan, G)) --> !,
    [ 'no plan achieves ~q'-[G] ].
plan_problem(existence_error(basic_goal, G)) --> !,
    [ '~q is not a basic goal of the robot interface'-[G] ].
plan_problem(domain_error(control_structure, N)) --> !,
    [ 'malformed control structure ~q'-[N] ].
plan_problem(domain_error(recovery_for_declared_kind, K)) --> !,
    [ 'the recover slot declares ~q, but the recovery slot says nothing about it'-[K] ].
plan_problem(domain_error(declared_kind_for_recovery, K)) --> !,
    [ 'a recovery for ~q, a kind the recover slot does not declare'-[K] ].
plan_problem(existence_error(heuristic, H)) --> !,
    [ 'the heuristic ~q is not exported by heuristics.pl (nor a built-in or library predicate)'-[H] ].
plan_problem(existence_error(plan_slot, level)) --> !,
    [ 'the plan has no level slot (one of basic_goal, basic_manipulation, higher_level, activity)' ].
plan_problem(Formal) -->
    [ '~q'-[Formal] ].
