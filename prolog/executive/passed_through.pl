:- module(executive_passed_through,
          [ executive_load/1,           % +File
            executive_transformation_names/2, % +SelectionText, -Names
            executive_plan_check/0,
            executive_robot_state/1,    % +StateDict
            executive_percepts/3,       % +Percepts, +Time, -Expected
            executive_unseen/1,         % +Objects
            executive_connect/1,        % +Oracle
            executive_disconnect/0,
            executive_percept_period/1, % -Seconds
            executive_failure_kinds/1,  % -Kinds
            executive_basic_goals/1,    % -BasicGoals
            executive_control_structures/1, % -ControlStructures
            executive_subgoal/2,        % ?GoalName, ?SubgoalName
            executive_goal_level/2,     % ?GoalName, ?Level
            executive_basic_goal/1,     % ?Name
            executive_has_inputs/1,     % +GoalName
            executive_goal_name/2       % +GoalText, -Name
          ]).
:- use_module('../plans', [plan_check/0, plan_slot/3, subgoal_of/2, goal_level/2]).
:- use_module('../robot_interface', [basic_goal/2, basic_goal/5]).
:- use_module('../control_structures', [control_structure/3]).
:- use_module('../beliefs', [robot_state_update/1, belief_frame/3, objects_unseen/1]).
:- use_module('../geometry', [geometry_connect/1, geometry_disconnect/0]).
:- use_module('../heuristics', [robot_parameter/2]).
:- use_module('../transformations', [transformation_names/2]).
:- use_module('../user_files', [user_file_load/1]).
:- use_module('../failure_kinds', [failure_kind/1]).

/** <module> What the executive's Python side asks of the other modules

Reexported by executive.pl, so that its export list is the whole janus boundary
(python/executor/queries.py holds the queries).
*/

%!  executive_load(+File) is det.
%
%   A user's file of plans, heuristics, classes and recovery consulted into the
%   knowledge base, and every plan checked (user_file_load/1, `--load FILE.pl`).
%
%   @error as user_file_load/1.

executive_load(File) :-
    user_file_load(File).

%!  executive_transformation_names(+SelectionText, -Names) is det.
%!  executive_plan_check is det.
%!  executive_robot_state(+StateDict) is det.
%!  executive_percepts(+Percepts, +Time, -Expected) is det.
%!  executive_unseen(+Objects) is det.
%!  executive_connect(+Oracle) is det.
%!  executive_disconnect is det.
%!  executive_percept_period(-Seconds) is det.
%!  executive_failure_kinds(-Kinds:list) is det.
%!  executive_basic_goals(-BasicGoals:list(dict)) is det.
%!  executive_control_structures(-ControlStructures:list(dict)) is det.
%!  executive_subgoal(?GoalName, ?SubgoalName) is nondet.
%!  executive_goal_level(?GoalName, ?Level) is nondet.
%!  executive_basic_goal(?Name) is nondet.
%!  executive_has_inputs(+GoalName) is semidet.
%!  executive_goal_name(+GoalText, -Name) is semidet.
%
%   What the Python side asks of the other modules, through this one module:
%   transformation_names/2 (without selecting the rules), plan_check/0,
%   robot_state_update/1, belief_frame/3, objects_unseen/1, geometry_connect/1,
%   geometry_disconnect/0, the robot parameter `percept_period`, the failure kinds
%   (failure_kind/1, in the order of their table), the basic goals (basic_goal/5, each
%   _{name, params, channel, figure8}) and the control structures
%   (control_structure/3, each _{name, arity, run_by}), in the order of their tables,
%   subgoal_of/2,
%   goal_level/2, basic_goal/2, whether a goal's plan has named inputs, and the name
%   of a goal given as text.

executive_transformation_names(Text, Names) :- transformation_names(Text, Names).
executive_plan_check :- plan_check.
executive_robot_state(State) :- robot_state_update(State).
executive_percepts(Percepts, Time, Expected) :- belief_frame(Percepts, Time, Expected).
executive_unseen(Objects) :- objects_unseen(Objects).
executive_connect(Oracle) :- geometry_connect(Oracle).
executive_disconnect :- geometry_disconnect.
executive_percept_period(Seconds) :- robot_parameter(percept_period, Seconds).
executive_failure_kinds(Kinds) :- findall(K, failure_kind(K), Kinds).
executive_basic_goals(Goals) :-
    findall(_{name: N, params: Ps, channel: C, figure8: F}, basic_goal(N, Ps, C, F, _), Goals).
executive_control_structures(Structures) :-
    findall(_{name: N, arity: A, run_by: R},
            ( control_structure(T, R, _), functor(T, N, A) ),
            Structures).
executive_subgoal(Name, Sub) :- subgoal_of(Name, Sub).
executive_goal_level(Name, Level) :- goal_level(Name, Level).
executive_basic_goal(Name) :- basic_goal(Name, _).
executive_has_inputs(Name) :- plan_slot(Name, inputs, [_|_]).
executive_goal_name(Text, Name) :-
    term_string(Term, Text),
    callable(Term),
    functor(Term, Name, _).

