:- module(executive,
          [ executive_plan/2,           % +GoalText, -PlanDict
            executive_holds/1,          % +GoalText
            executive_outcome/4,        % +GoalText, +TaskId, +Outcome, +Time
            executive_postcondition/2,  % +GoalText, -Result
            executive_recovery/5,       % +GoalText, +RecoveriesText, +Failure, +Attempt, -DecisionDict
            executive_tell/2,           % +FactText, -Result
            executive_goal_check/1,     % +GoalText
            executive_believed/1,       % +QueryText
            executive_perceive/2,       % +DesignatorText, -Object
            executive_goal/3,           % +Name, +Options, -GoalText
            executive_reset/0,
            executive_world/1,          % +WorldFile
            executive_query/3,          % +QueryText, +Limit, -Solutions
            term_text/2,                % +Term, -Text
            plan_dict/2,                % +PlanTerm, -Dict
            executive_goal_known/1,     % +GoalText
            executive_plan_slots/2,     % +GoalText, -Plans
            executive_transformations/2, % +SelectionText, -Names
            executive_plan_transformed/3 % +GoalText, +SelectionText, -Dict
          ]).
:- reexport(executive/passed_through).   % what Python asks of the other modules
:- use_module(library(error), [must_be/2, domain_error/2, existence_error/2, type_error/2]).
:- use_module(library(apply), [maplist/3, foldl/5]).
:- use_module(control_structures, [control_structure/3]).
:- use_module(plan_slots, [plan_slot_name/1]).
:- use_module(library(lists), [member/2]).
:- use_module(plans).
:- use_module(recovery).
:- use_module(goal_inputs, [goal_inputs_check/1]).
:- use_module(heuristics/memory, [heuristics_memory_reset/0]).
:- use_module(designators).
:- use_module(beliefs).
:- use_module(semantic_map, [semantic_map_file/1, semantic_map_load/1]).
:- use_module(transformations, [plan_transformed/3, plan_transformed/4, transformation_names/2,
                                transformations_select/1]).
:- use_module(executive/tells, [tellable/1, tell_fact/1, taken_for_other/2, tells_reset/0]).

/** <module> The executive's view of the knowledge base

The Python executive (python/executor) calls these through janus. Goals and
designators cross as text, because compound terms cannot cross janus; plans come back
as dicts of janus-friendly values:

    ?- executive_plan("arms_idle", P).
    P = _{op:with_failure_handling, goal:"arms_idle", body:_{op:seq, ...}}.

Node dicts: one for each control structure that the table of control_structures.pl
says the executive runs, _{op: Name, ...} with a key for each argument by its role
(control_structures:argument_role/2: children, body, goal, recovery, condition,
failure, params, designator, timeout, fact); and, as the whole plan of a goal whose
heuristics found no way, fail (failure). A condition is a dict _{f: Name, args: Args}
or an atom, with believed/1 holding its query as text.  The plan of a goal that the
selected transformations rewrote (transformations.pl) has a key transformations: a
list of _{name: Name, replaced: Text, by: Text}.
*/

goal_term(Text, Goal) :-
    must_be(text, Text),
    term_string(Goal, Text).

goal_text(Goal, Text) :-
    format(string(Text), "~q", [Goal]).

%!  executive_plan(+GoalText, -Plan:dict) is det.
%
%   The plan of the goal as a dict: the first of its plans whose heuristics find
%   values, rewritten by the selected transformations. When none does, a `fail` node
%   with the kind and context of the first plan failure a heuristic threw.
%
%   @error existence_error(plan, Goal) if no plan achieves the goal.

executive_plan(Text, Dict) :-
    goal_term(Text, Goal),
    (   \+ \+ clause(plans:plan(Goal, _), true)
    ->  true
    ;   existence_error(plan, Goal)
    ),
    First = first(none),
    (   plans:plan(Goal, Slots),
        catch(objects_believed(plan_expansion(Goal, Slots, Plan0)),
              plan_failure(Kind, Context),
              ( First = first(none) -> nb_setarg(1, First, Kind-Context), fail ; fail ))
    ->  plan_transformed(Plan0, Plan, Applied),
        plan_dict(Plan, Dict0),
        applied_dict(Applied, Dict0, Dict)
    ;   First = first(Kind-Context)
    ->  failure_dict(Kind, Goal, Context, Dict)
    ;   failure_dict(location_unreachable, Goal, _{reason: "no plan applies"}, Dict)
    ).

%   The record of the transformations that rewrote a plan, for the trace.
applied_dict([], Dict, Dict) :- !.
applied_dict(Applied, Dict0, Dict) :-
    maplist(applied_entry, Applied, Entries),
    put_dict(transformations, Dict0, Entries, Dict).

applied_entry(applied(Name, Replaced, By), _{name: Name, replaced: R, by: B}) :-
    goal_text(Replaced, R),
    goal_text(By, B).

%!  executive_transformations(+SelectionText, -Names) is det.
%
%   Selects the transformations the plans of the runs are rewritten by from now on:
%   SelectionText is `default`, `none` or names separated by commas.
%
%   @error existence_error(transformation, Name) for a name no rule has.

executive_transformations(Text, Names) :-
    transformation_names(Text, Names),
    transformations_select(Names).

%!  executive_plan_transformed(+GoalText, +SelectionText, -Dict) is det.
%
%   The plan of the goal as the executive will run it, with the transformations
%   SelectionText selects (the selection of runs is left as it was): Dict has the goal,
%   the plan pretty printed (plan), and the transformations applied (applied, as in
%   executive_plan/2).  As at the start of a run: from no beliefs and no designators
%   (executive_reset/0), in a snapshot of the database, so that the beliefs and
%   designators there are now stay as they are; the designators the rules refer to are
%   made there, as in a run.
%
%   @error existence_error(plan, Goal) if no plan achieves the goal.

executive_plan_transformed(Text, Selection, Dict) :-
    snapshot(( executive_reset,
               plan_transformed_dict(Text, Selection, Dict) )).

plan_transformed_dict(Text, Selection,
                      _{goal: G, plan: PlanText, applied: Entries, designators: Designators}) :-
    goal_term(Text, Goal),
    transformation_names(Selection, Names),
    goal_text_readable(Goal, G),
    (   goal_plan(Goal, Plan0)
    ->  plan_transformed(Names, Plan0, Plan, Applied),
        maplist(applied_entry_readable, Applied, Entries),
        plan_designators(Plan, Designators),
        with_output_to(string(PlanText),
                       ( current_output(Out),
                         print_term(Plan, [ output(Out), right_margin(88), tab_width(0),
                                            write_options([ quoted(true), portray(true),
                                                            spacing(next_argument) ]) ]) ))
    ;   existence_error(plan, Goal)
    ).

applied_entry_readable(applied(Name, Replaced, By), _{name: Name, replaced: R, by: B}) :-
    goal_text_readable(Replaced, R),
    goal_text_readable(By, B).

%   The designators a plan refers to by id, each with its description as text.
plan_designators(Plan, Designators) :-
    findall(Id, ( sub_term(Id, Plan), atom(Id), designator_description(Id, _) ), Ids0),
    sort(Ids0, Ids),
    findall(_{id: Id, description: D},
            ( member(Id, Ids), designator_description(Id, Desc), goal_text_readable(Desc, D) ),
            Designators).

failure_dict(Kind, Goal, Context, _{op: fail, failure: _{kind: Kind, goal: G, parameters: C}}) :-
    goal_text(Goal, G),
    context_dict(Context, C).

%   A failure's context as Python takes it: numbers, atoms, strings and lists of them
%   as they are, dicts value by value, any other term as its text.
context_dict(Context, Dict) :-
    is_dict(Context), !,
    dict_pairs(Context, _, Pairs0),
    findall(K-V, ( member(K-V0, Pairs0), context_value(V0, V) ), Pairs),
    dict_pairs(Dict, _, Pairs).
context_dict(Context, _{context: Text}) :- goal_text(Context, Text).

context_value(V, V) :- ( number(V) ; atom(V) ; string(V) ), !.
context_value(V, D) :- is_dict(V), !, context_dict(V, D).
context_value(V, L) :- is_list(V), !, maplist(context_value, V, L).
context_value(V, T) :- goal_text(V, T).

%!  executive_holds(+GoalText) is semidet.
%
%   The goal already holds in the robot's beliefs.

executive_holds(Text) :-
    goal_term(Text, Goal),
    goal_holds_believed(Goal).

%   goal_holds_believed(+Goal): Goal holds; not where it names a thing no longer believed.
goal_holds_believed(Goal) :-
    catch(objects_believed(goal_holds(Goal)), plan_failure(object_not_found, _), fail).

%   objects_believed(:Goal): Goal, where a thing it names is no longer believed (two
%   percepts of one cup merged into one belief, the name of the other gone) a plan
%   failure object_not_found, which the plans recover, not an error that ends the run.
objects_believed(Goal) :-
    catch(Goal, error(existence_error(object, Object), _),
          throw(plan_failure(object_not_found, _{object: Object, reason: "no longer believed"}))).


%!  executive_outcome(+GoalText, +TaskId, +Outcome, +Time) is det.
%
%   Records how the goal's task ended: succeeded, failed or skipped.

executive_outcome(Text, Id, Outcome, Time) :-
    goal_term(Text, Goal),
    goal_text(Goal, G),
    goal_outcome_report(_{id: Id, goal: G, outcome: Outcome, time: Time}).

%!  executive_postcondition(+GoalText, -Result) is det.
%
%   After a goal's plan succeeded: Result is `ok` when the goal now holds (or has no
%   holds rule), else the failure kind that its not holding means.

executive_postcondition(Text, Result) :-
    goal_term(Text, Goal),
    (   \+ clause(plans:holds(Goal), _)
    ->  Result = ok
    ;   goal_holds_believed(Goal)
    ->  Result = ok
    ;   postcondition_failure(Goal, Result)
    ).

postcondition_failure(entity_gripped(_, _), grip_failure) :- !.
postcondition_failure(entity_picked_up(_, _), entity_lost) :- !.
postcondition_failure(robot_at_pose(_), navigation_blocked) :- !.
postcondition_failure(entity_perceived(_), object_not_found) :- !.
postcondition_failure(entity_opened(_), container_stuck) :- !.
postcondition_failure(entity_closed(_), container_stuck) :- !.
postcondition_failure(articulation_at_pos(_, _), container_stuck) :- !.
postcondition_failure(_, location_unreachable).

%!  executive_recovery(+GoalText, +RecoveriesText, +Failure:dict, +Attempt, -Decision:dict) is det.
%
%   Reports the failure and returns _{action: A, recovery: PlanDict|null}, decided by
%   the recovery slot of the expanded plan (RecoveriesText, as plan_dict/2 gave it), or
%   by that of the goal's plan clause where RecoveriesText is `none`.

executive_recovery(Text, RecoveriesText, Failure, Attempt, _{action: Action, recovery: Recovery}) :-
    goal_term(Text, Goal),
    (   RecoveriesText == none
    ->  recovery_decision(Goal, Failure, Attempt, Decision)
    ;   term_string(Recoveries, RecoveriesText),
        recovery_decision(Goal, Recoveries, Failure, Attempt, Decision)
    ),
    (   Decision = retry(Plan) -> Action = retry
    ;   Decision = propagate(Plan) -> Action = propagate
    ;   Decision == return -> Action = return, Plan = seq([])
    ),
    (   Plan == seq([]) -> Recovery = null ; plan_dict(Plan, Recovery) ).

%!  executive_goal_check(+GoalText) is det.
%
%   The goal parses, a plan achieves it, and its arguments fit the plan's inputs.
%
%   @error existence_error(plan, Goal); domain_error(goal_input(...), Value).

executive_goal_check(Text) :-
    goal_term(Text, Goal),
    (   \+ \+ clause(plans:plan(Goal, _), true)
    ->  true
    ;   existence_error(plan, Goal)
    ),
    goal_inputs_check(Goal).

%!  executive_tell(+FactText, -Result) is det.
%
%   Tells the beliefs what a plan says happened.  Result is `ok`, or the dict of the
%   plan failure the update raised (an entity the designator no longer refers to).
%
%   @error domain_error(tellable, Fact) for a fact a plan may not tell.

executive_tell(Text, Result) :-
    goal_term(Text, Fact),
    (   tellable(Fact) -> true ; domain_error(tellable, Fact) ),
    catch(( objects_believed(tell_fact(Fact)), Result = ok ),
          plan_failure(Kind, Context),
          ( failure_dict(Kind, Fact, Context, Failure), get_dict(failure, Failure, Result) )).

%!  executive_believed(+QueryText) is semidet.
%
%   A believed/1 condition of a plan holds now.

executive_believed(Text) :-
    goal_term(Text, Query),
    (   believable(Query) -> true ; domain_error(believable, Query) ),
    catch(objects_believed(heuristics:Query), plan_failure(_, _), fail).

believable(location_free(_, _)).
believable(entity_match_within_reach(_)).
believable(device_state(_, _)).
believable(container_full(_)).
believable(container_empty(_)).
believable(content_boiling(_)).
believable(content_cooked(_)).

%!  executive_perceive(+DesignatorText, -Object) is semidet.
%
%   Binds the designator to the best matching believed object that no hand holds (or,
%   when the only match is in a hand, to that one, unless the hand took it for another
%   designator), after the executive has fed the current percepts to the beliefs.

executive_perceive(Text, Object) :-
    goal_term(Text, Designator),
    catch(designator_next_free(Designator, Object),
          error(existence_error(object, _), _),   % a thing named that is believed no more
          fail),
    designator_bind(Designator, Object).

designator_next_free(Designator, Object) :-
    designator_solution(Designator, Object),
    \+ hand_holding(_, Object),
    !.
designator_next_free(Designator, Object) :-   % the only match is in the robot's hand,
    designator_solution(Designator, Object),  % and not held for another designator
    hand_holding(_, Object),
    \+ taken_for_other(Object, Designator),
    !.

%!  executive_goal(+Name, +Options:dict, -GoalText) is det.
%
%   The goal named Name with the arguments given by input name in Options (values as
%   text), in the order of the plan's inputs slot.
%
%   @error existence_error(goal, Name) if no plan has that name.

executive_goal(Name0, Options, Text) :-
    atom_string(Name, Name0),
    (   plan_slot(Name, inputs, Inputs)
    ->  true
    ;   existence_error(goal, Name)
    ),
    maplist(input_value(Name, Options), Inputs, Args),
    Goal =.. [Name|Args],
    goal_text(Goal, Text).

input_value(Name, Options, Key-_, Value) :-
    (   get_dict(Key, Options, Text)
    ->  term_string(Value, Text)
    ;   existence_error(goal_input, Name/Key)
    ).

%!  executive_reset is det.
%
%   Forgets the beliefs and designators of an earlier run in this process.

executive_reset :-
    beliefs_reset,
    designators_reset,
    heuristics_memory_reset,
    tells_reset.

%!  executive_world(+File) is det.
%
%   The semantic map is the one of the world file File (the one the simulator was built
%   from): loaded, unless File is the absolute name of the map already held.  A
%   relative File is resolved against the project directory (semantic_map_load/1).
%
%   @error as semantic_map_load/1.

executive_world(File0) :-
    atom_string(File, File0),
    (   is_absolute_file_name(File),
        semantic_map_file(File)
    ->  true
    ;   semantic_map_load(File)
    ).

%!  plan_dict(+Plan, -Dict) is det.
%
%   A plan term as a janus-friendly dict.
%
%   @error domain_error(control_structure, Node) for a term that is none.

plan_dict(Node, _) :-
    var(Node), !,
    domain_error(control_structure, Node).
plan_dict(Node, Dict) :-
    compound(Node),
    functor(Node, Op, Arity),
    functor(Template, Op, Arity),
    control_structure(Template, executive, _),
    !,
    Node =.. [Op|Args],
    Template =.. [Op|Roles],
    foldl(argument_pairs, Roles, Args, Pairs, []),
    dict_pairs(Dict, _, [op-Op|Pairs]).
plan_dict(Node, _) :-
    domain_error(control_structure, Node).

%   argument_pairs(+Role, +Argument, -Pairs0, +Pairs): the keys and values of the node
%   dict that stand for an argument of the role (control_structures:argument_role/2).
argument_pairs(plans, L, [children-Ds|Ps], Ps) :-
    must_be(list, L),
    maplist(plan_dict, L, Ds).
argument_pairs(plan, B, [body-D|Ps], Ps) :-
    plan_dict(B, D).
argument_pairs(handling, recovering(G, R), [goal-T, recovery-RT|Ps], Ps) :- !,
    goal_text(G, T),
    format(string(RT), "~k", [R]).
argument_pairs(handling, G, [goal-T|Ps], Ps) :-
    goal_text(G, T).
argument_pairs(condition, C, [condition-CD|Ps], Ps) :-
    condition_dict(C, CD).
argument_pairs(failure, K, [failure-K|Ps], Ps).
argument_pairs(goal, G, [goal-T|Ps], Ps) :-
    goal_text(G, T).
argument_pairs(basic_goal, Name, [goal-Name|Ps], Ps) :-
    must_be(atom, Name).
argument_pairs(params, Params, [params-Params|Ps], Ps) :-
    (   is_dict(Params) -> true ; type_error(dict, Params) ).
argument_pairs(designator, D, [designator-T|Ps], Ps) :-
    goal_text(D, T).
argument_pairs(timeout, Seconds, [timeout-Seconds|Ps], Ps).
argument_pairs(fact, F, [fact-T|Ps], Ps) :-
    goal_text(F, T).

condition_dict(believed(Q), _{f: believed, args: [T]}) :- !,
    goal_text(Q, T).
condition_dict(C, C) :-
    atomic(C), !.
condition_dict(L, Ds) :-
    is_list(L), !,
    maplist(condition_dict, L, Ds).
condition_dict(C, _{f: Name, args: Ds}) :-
    compound(C), !,
    C =.. [Name|Args],
    maplist(condition_dict, Args, Ds).
condition_dict(C, _) :-
    domain_error(condition, C).

%!  executive_query(+QueryText, +Limit, -Solutions:list(dict)) is det.
%
%   Up to Limit solutions of a query typed by a user, each a dict of its named
%   variables with janus-friendly values (compound terms as text).
%
%   @error syntax_error(_) if QueryText does not parse.

executive_query(Text, Limit, Solutions) :-
    must_be(text, Text),
    must_be(positive_integer, Limit),
    term_string(Query, Text, [variable_names(Bindings)]),
    findall(Dict,
            limit(Limit, ( call(user:Query), bindings_dict(Bindings, Dict) )),
            Solutions).

bindings_dict(Bindings, Dict) :-
    findall(Name-Value,
            ( member(Name=Value0, Bindings),
              \+ sub_atom(Name, 0, _, _, '_'),
              json_value(Value0, Value) ),
            Pairs),
    dict_pairs(Dict, _, Pairs).

json_value(V, V) :- atomic(V), !.
json_value(L, Vs) :- is_list(L), !, maplist(json_value, L, Vs).
json_value(D, D) :- is_dict(D), !.
json_value(T, S) :- term_text(T, S).

%!  term_text(+Term, -Text) is det.
%
%   Term written as quoted text, so that it reads back.

term_text(Term, Text) :-
    goal_text(Term, Text).


                 /*******************************
                 *      PLANS FOR READING       *
                 *******************************/

:- use_module(library(lists), [nth1/3]).
:- use_module(library(pairs), [pairs_keys_values/3]).
:- use_module(library(pprint), [print_term/2]).

%!  executive_goal_known(+GoalText) is semidet.
%
%   GoalText reads as a goal that a plan of the library achieves.
%
%   @error syntax_error(_) if GoalText does not parse.

executive_goal_known(Text) :-
    goal_term(Text, Goal),
    callable(Goal),
    \+ \+ clause(plans:plan(Goal, _), true).

%!  executive_plan_slots(+GoalText, -Plans:list(dict)) is det.
%
%   The plans for a goal given by name (every plan of goals of that name) or as a term
%   (the plans whose head unifies with it), in the library's order, each a dict of the
%   slots of the paper's Figure 3 as readable text: goal, level, inputs, heuristics,
%   prepare, subgoals (pretty printed over several lines), cleanup, monitor, recover and
%   description. Variables read by the names of the inputs they stand for.
%
%       ?- executive_plan_slots("cover_placed", [P]), get_dict(goal, P, G).
%       G = "cover_placed(Person, Type)".
%
%   @error syntax_error(_) if GoalText does not parse.

executive_plan_slots(Text, Plans) :-
    goal_term(Text, Goal0),
    must_be(callable, Goal0),
    (   atom(Goal0) -> Name = Goal0 ; functor(Goal0, Name, _) ),
    findall(Index-(Goal-Slots),
            ( nth_plan_clause(Name, Index, Goal, Slots),
              ( atom(Goal0) -> true ; Goal = Goal0 ) ),
            Clauses),
    maplist(plan_slot_texts(Name), Clauses, Plans).

nth_plan_clause(Name, Index, Goal, Slots) :-
    findall(G-S, ( clause(plans:plan(G, S), true), functor(G, Name, _) ), Clauses),
    nth1(Index, Clauses, Goal-Slots).

plan_slot_texts(Name, Index-(Goal-Slots), Dict) :-
    % every slot but recovery, whose actions, written in the plan's variables, are not
    % shown (the variables of the others read the same as in the clause)
    findall(Key, ( plan_slot_name(Key), Key \== recovery ), Keys),
    maplist(plan_slot_value(Name, Index, Slots), Keys, Values),
    pairs_keys_values(Pairs0, Keys, Values),
    name_inputs(Pairs0),
    numbervars(Goal-Pairs0, 0, _, [singletons(true)]),
    goal_text_readable(Goal, GoalText),
    maplist(slot_text, Pairs0, Pairs),
    dict_pairs(Dict, _, [goal-GoalText|Pairs]).

%   A slot of the Index-th plan of Name: from the clause itself where it is written
%   (sharing the goal's variables), else as plan_slot/3 gives it (defaults, and the
%   monitor and recover slots, which it derives).
plan_slot_value(Name, Index, Slots, Key, Value) :-
    (   \+ memberchk(Key, [monitor, recover]),
        get_dict(Key, Slots, Value0)
    ->  Value = Value0
    ;   findall(V, plan_slot(Name, Key, V), Values),
        nth1(Index, Values, Value)
    ).

name_inputs(Pairs) :-
    memberchk(inputs-Inputs, Pairs),
    (   is_list(Inputs) -> maplist(name_input, Inputs) ; true ).

name_input(Input-Var) :-
    var(Var),
    atom(Input),
    !,
    atom_codes(Input, [C0|Cs]),
    code_type(U, to_upper(C0)),
    atom_codes(Name, [U|Cs]),
    Var = '$VAR'(Name).
name_input(_).

slot_text(subgoals-Body, subgoals-Text) :- !,
    with_output_to(string(Text),
                   ( current_output(Out),
                     print_term(Body, [ output(Out), right_margin(88), tab_width(0),
                                        write_options([ quoted(true), numbervars(true),
                                                        portray(true),
                                                        spacing(next_argument) ])
                                      ]) )).
slot_text(description-D, description-D) :- !.
slot_text(Key-Value, Key-Text) :-
    goal_text_readable(Value, Text).

goal_text_readable(Term, Text) :-
    format(string(Text), "~W",
           [Term, [quoted(true), numbervars(true), spacing(next_argument)]]).
