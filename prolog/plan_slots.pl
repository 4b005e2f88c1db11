:- module(plan_slots,
          [ plan_slot_name/3,           % ?Slot, ?Value, ?Description
            plan_slot_name/1,           % ?Slot
            plan_slot_default/2         % ?Slot, ?Default
          ]).

/** <module> The slots of a plan: the one table of what a plan clause holds

The slots of the paper's Figure 3, plus level.  A plan clause is
`plans:plan(Goal, plan{Slot: Value, ...})`; plan_check/0 refuses a slot not in this
table, or a `derived` one written in a clause.

    ?- plan_slot_default(recover, D).
    D = [].
*/

%!  plan_slot_name(?Slot, ?Value, ?Description) is nondet.
%
%   Slot is a slot of a plan; Value is `required` (every plan clause writes it),
%   `default(Default)` (the value of a clause that leaves it out) or `derived` (computed
%   from the others, never written); Description says what it holds, as text.

plan_slot_name(level, required,
               "The level of abstraction: basic_goal, basic_manipulation, higher_level or activity.").
plan_slot_name(inputs, default([]),
               "The goal's arguments, named: a list of Name-Variable.").
plan_slot_name(heuristics, default([]),
               "Goals of the heuristics modules that bind the plan's parameters, run at expansion.").
plan_slot_name(prepare, default([]),
               "Auxiliary goals achieved first.").
plan_slot_name(subgoals, default(seq([])),
               "The body: a control structure (control_structures.pl).").
plan_slot_name(cleanup, default([]),
               "Auxiliary goals achieved last.").
plan_slot_name(monitor, derived,
               "The FailureKind-Condition pairs of the monitor/3 structures in the subgoals.").
plan_slot_name(recover, default([]),
               "The failure kinds the plan expects (failure_kinds.pl).").
plan_slot_name(recovery, default([]),
               "What it does with each: a list of recovery(Kind, Budget, Action), Action retry(Plan), propagate(Plan) or return (recovery.pl), in the plan's variables.").
plan_slot_name(description, default(""),
               "What the plan does, as text.").

%!  plan_slot_name(?Slot) is nondet.
%
%   Slot is in the table of plan_slot_name/3.

plan_slot_name(Slot) :-
    plan_slot_name(Slot, _, _).

%!  plan_slot_default(?Slot, ?Default) is nondet.
%
%   Default is the value of Slot in a plan clause that leaves it out.

plan_slot_default(Slot, Default) :-
    plan_slot_name(Slot, Value, _),     % indexed on the slot, however it was first called
    Value = default(Default).
