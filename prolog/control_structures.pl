:- module(control_structures,
          [ control_structure/3,        % ?Template, ?RunBy, ?Description
            control_structure/1,        % ?Template
            argument_role/2             % ?Role, ?Description
          ]).

/** <module> The control structures of plans: the one table of how a plan body is built

The subgoals slot of a plan is a control structure.  Each is declared here by a
template, the structure with the role of each argument in its place (argument_role/2),
the part of the system that runs it, and what it does.  RunBy is `executive` for a
structure the Python executive interprets (python/executor/interpreter.py has a class
for each, and refuses to start when one lacks it), or `expansion` for one that
plan_expansion/3 rewrites into others before the plan reaches the executive.

What the knowledge base does with a structure follows from the roles of its arguments:
plan_check/0 checks each argument by its role, the plan library finds the children of a
structure where its `plans` and `plan` arguments are, and executive_plan/2 sends it to
Python as a dict _{op: Name, ...} with one key an argument (argument_role/2).

    ?- control_structure(monitor(C, K, B), RunBy, _).
    C = condition, K = failure, B = plan,
    RunBy = executive.
*/

%!  control_structure(?Template, ?RunBy, ?Description) is nondet.
%
%   Template is a control structure whose arguments are the roles of argument_role/2;
%   RunBy is `executive` or `expansion`; Description says what it does, as text.

control_structure(seq(plans), executive,
                  "Each plan in turn; fails with the first that fails.").
control_structure(par(plans), executive,
                  "All plans at once; succeeds when all do, fails when one does.").
control_structure(pursue(plans), executive,
                  "All plans at once; ends when the first ends, the others stopped.").
control_structure(try_in_order(plans), executive,
                  "The plans one after the other until one succeeds.").
control_structure(with_failure_handling(plan, handling), executive,
                  "The plan, its failures handled by the recovery slot of the goal it achieves.").
control_structure(monitor(condition, failure, plan), executive,
                  "The plan while the condition is false; when it becomes true, fails with the failure kind.").
control_structure(whenever(condition, plan), executive,
                  "The plan each time the condition becomes true.").
control_structure(loop(plan), executive,
                  "The plan again and again (inside a pursue/1, which ends it).").
control_structure(achieve(goal), executive,
                  "The goal: skipped when it holds, else its plan, and its holding checked after.").
control_structure(perform(basic_goal, params), executive,
                  "A basic goal of the robot interface with its parameter dict (robot_interface.pl).").
control_structure(perceive(designator), executive,
                  "Look now and bind the designator to the best matching believed thing.").
control_structure(wait_for(condition), executive,
                  "Wait until the condition holds.").
control_structure(wait_for(condition, timeout, failure), executive,
                  "Wait until the condition holds; fail with the failure kind after timeout seconds.").
control_structure(tell(fact), executive,
                  "Tell the beliefs what the plan says happened (executive_tell/2).").
control_structure(for_each(generator, plan), expansion,
                  "A seq/1 of the plan for each solution of the heuristic generator.").
control_structure(try_each(generator, plan), expansion,
                  "A try_in_order/1 of the plan for each solution of the heuristic generator.").

%!  control_structure(?Template) is nondet.
%
%   Template is in the table of control_structure/3.

control_structure(Template) :-
    control_structure(Template, _, _).

%!  argument_role(?Role, ?Description) is nondet.
%
%   Role is what an argument of a control structure is; Description says how it is
%   checked and how it reaches Python (the key of the node dict, its value).

argument_role(plans,      "A list of plans (children: their dicts); a heuristic may fill it in at expansion.").
argument_role(plan,       "A plan (body: its dict).").
argument_role(handling,   "recovering(Goal, Recoveries) or a goal (goal: text; recovery: the recoveries as text).").
argument_role(condition,  "A condition on fluents (condition: _{f: Name, args: Args} or an atom).").
argument_role(failure,    "A failure kind of failure_kinds.pl (failure: the kind).").
argument_role(goal,       "A goal that a plan achieves (goal: text).").
argument_role(basic_goal, "A basic goal of robot_interface.pl (goal: its name).").
argument_role(params,     "The parameter dict of a basic goal (params: the dict).").
argument_role(designator, "A designator (designator: text).").
argument_role(timeout,    "Seconds (timeout: the number).").
argument_role(fact,       "A fact that executive_tell/2 accepts (fact: text).").
argument_role(generator,  "A heuristic whose solutions make the steps (never reaches Python).").
