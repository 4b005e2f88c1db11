:- module(belief_parts,
          [ part_state/3,               % ?Part, ?Key, ?Value
            container_open/1,           % ?Container
            part_percept/2,             % +Part, +Properties
            part_states_reset/0
          ]).
:- use_module(library(error), [existence_error/2]).
:- use_module(library(lists), [member/2]).
:- use_module(objects, [objects_shifted/3]).
:- use_module('../semantic_map', [furniture/2, articulation/3, door_of/2, furniture_pose/2,
                                  container_region/4]).

/** <module> Part states: doors and drawers of the semantic map, open or closed

A percept naming a part of the semantic map (`cupboard_door`) says its state: angle or
position, and with it open or closed.  Articulated parts are closed until a percept
says otherwise.

    ?- part_percept(cupboard_door, [angle-1.2]),
       container_open(cupboard).
    true.
*/

:- dynamic
    part_state_/3.                  % Part, Key, Value

:- multifile
    ontology:individual_property/3.
ontology:individual_property(Part, Key, Value) :-
    furniture(Part, _),
    part_state(Part, Key, Value).

% Thresholds above which an articulated part counts as open. A door's is below the
% 0.1 rad of the ground-truth check of a trial (python/sim/verification.py), so that a
% door the robot believes closed is closed there too (one left ajar at 0.12 rad after a
% slipped grip on its handle counted as closed).
open_threshold(revolute, 0.09).
open_threshold(prismatic, 0.03).

%!  part_percept(+Part, +Properties) is det.
%
%   Part of the semantic map was perceived with Properties, Key-Value pairs that
%   replace what was believed of it.  For an articulated part, its `angle` (revolute)
%   or `position`, `extension` or `opening` (prismatic) also says whether it is open.
%
%   @error existence_error(furniture, Part) if the map has no Part.

part_percept(Part, Pairs) :-
    (   furniture(Part, _)
    ->  true
    ;   existence_error(furniture, Part)
    ),
    opening_now(Part, Before),
    forall(member(Key-Value, Pairs), set_part_state(Part, Key, Value)),
    contents_follow(Part, Before),
    (   articulation(Part, Joint, _),
        joint_value(Pairs, Joint, Value)
    ->  open_threshold(Joint, Threshold),
        (   abs(Value) > Threshold
        ->  set_part_state(Part, state, open)
        ;   set_part_state(Part, state, closed)
        )
    ;   true
    ).
:- det(part_percept/2).

% How far a drawer is believed pulled out, 0.0 for other parts or before any percept.
opening_now(Part, Opening) :-
    (   articulation(Part, prismatic, _),
        member(Key, [opening, position, extension]),
        part_state_(Part, Key, V),
        number(V)
    ->  Opening = V
    ;   Opening = 0.0
    ).

% What lies in a drawer moves out and in with it.
contents_follow(Part, Before) :-
    opening_now(Part, After),
    Delta is After - Before,
    (   abs(Delta) > 0.005,
        furniture_pose(Part, [_, _, Yaw])
    ->  DX is Delta*cos(Yaw),
        DY is Delta*sin(Yaw),
        objects_shifted(Part, DX, DY)
    ;   true
    ).

joint_value(Pairs, revolute, Value) :-
    memberchk(angle-Value, Pairs),
    number(Value).
joint_value(Pairs, prismatic, Value) :-
    member(Key, [position, extension, opening]),
    memberchk(Key-Value, Pairs),
    number(Value),
    !.

set_part_state(Part, Key, Value) :-
    retractall(part_state_(Part, Key, _)),
    assertz(part_state_(Part, Key, Value)).

%!  part_state(?Part, ?Key, ?Value) is nondet.
%
%   The believed state of a part of the semantic map: what its percepts said (e.g.
%   `angle`), and `state` (open or closed) for articulated parts, closed until a
%   percept says otherwise.

part_state(Part, Key, Value) :-
    part_state_(Part, Key, Value).
part_state(Part, state, closed) :-
    articulation(Part, _, _),
    \+ part_state_(Part, state, _).

%!  container_open(?Container) is nondet.
%
%   Container can be reached into: its door (or itself, for a drawer) is believed open,
%   or it has nothing to open (the sink).

container_open(Container) :-
    distinct(Container, container_region(Container, _, _, _)),
    (   door_of(Door, Container)
    ->  part_state(Door, state, open)
    ;   articulation(Container, _, _)
    ->  part_state(Container, state, open)
    ;   true
    ).


%!  part_states_reset is det.
%
%   Forget every part state: articulated parts are closed again.

part_states_reset :-
    retractall(part_state_(_, _, _)).
:- det(part_states_reset/0).
