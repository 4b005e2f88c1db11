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

%!  kb_reset is det.
%
%   Forget an earlier run as the executive does when a run starts (executive_reset/0):
%   the beliefs, the designators, what the heuristics remember (the designators made for
%   descriptions among it) and what plans told; the semantic map and the geometry
%   oracle stay.

kb_reset :-
    executive_reset.
