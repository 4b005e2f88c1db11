/*  chores knowledge base: load everything, with the default kitchen's semantic map.

    swipl prolog/kb.pl

    ?- designator_solution(some(entity, [can(flat_surface)]), S).
    S = table ;
    S = worktop ;
    ...

    Worked queries: docs/kb.md.
*/

:- use_module(ontology).
:- use_module(semantic_map).
:- use_module(beliefs).
:- use_module(geometry).
:- use_module(designators).
:- use_module(kb_messages).
:- use_module(plans).
:- use_module(devices).
:- use_module(executive).
:- use_module(goal_inputs).
:- use_module(heuristics/memory, [heuristics_memory_reset/0]).

%!  kb_reset is det.
%
%   Forget the beliefs and the designators of an earlier run, and what the heuristics
%   remember of it (the designators made for descriptions among it); the semantic map
%   and the geometry oracle stay.

kb_reset :-
    beliefs_reset,
    designators_reset,
    heuristics_memory_reset.
