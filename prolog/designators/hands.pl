:- module(hands,
          [ hand_solution/2,            % +Properties, -Hand
            hands_needed/2              % +Entity, -Hands
          ]).
:- use_module(library(lists), [member/2]).
:- use_module(library(apply), [maplist/2]).
:- use_module('../ontology', [object_property/3]).
:- use_module('../beliefs', [hand_free/1, hand_holding/2, robot_base_pose/1,
                             object_type/2]).
:- use_module(entities, [entity_argument/2, point_argument/2]).

/** <module> Hand designators: which hand (or both) to use

Properties: `hand_free` (the hand, or both hands, hold nothing), `gripable_with(E)` (a
hand that can grip entity E: `both` for things whose class needs two hands, otherwise
`left` or `right`), `holding(E)` (the hand that holds E), `not(H)` (not hand H, or not
a property).  Solutions are `left`, `right` or `both`; with `gripable_with(E)` the hand
on the side of E (seen from the robot's base) comes first.

    ?- hand_solution([hand_free, gripable_with(cooking_pot_1)], H).
    H = both.
*/

%!  hand_solution(+Properties, -Hand) is nondet.
%
%   Hand (left, right or both) satisfies Properties, best first.
%
%   @error as entity_argument/2 for the entities named.

hand_solution(Props, Hand) :-
    candidates(Props, Hands),
    member(Hand, Hands),
    maplist(hand_holds(Hand), Props).

candidates(Props, Hands) :-
    (   memberchk(gripable_with(E), Props)
    ->  entity_argument(E, Entity),
        hands_needed(Entity, Needed),
        (   Needed == both
        ->  Hands = [both]
        ;   Needed == one
        ->  side_first(Entity, Hands)
        ;   Hands = []
        )
    ;   Hands = [left, right, both]
    ).

%!  hands_needed(+Entity, -Hands) is det.
%
%   Hands is `one`, `both`, or `none` (furniture, food that is not packed) from the
%   class of Entity.

hands_needed(Entity, Hands) :-
    (   object_property(Entity, hands, H)
    ->  Hands = H
    ;   Hands = none
    ).

% The hand on the side of the entity, seen from the robot's base, first.
side_first(Entity, Hands) :-
    (   object_type(Entity, _),
        robot_base_pose([BX, BY, BYaw]),
        point_argument(Entity, [X, Y, _])
    ->  Lateral is -sin(BYaw)*(X-BX) + cos(BYaw)*(Y-BY),
        (   Lateral > 0
        ->  Hands = [left, right]
        ;   Hands = [right, left]
        )
    ;   Hands = [left, right]
    ).

hand_holds(Hand, hand_free) :-
    (   Hand == both
    ->  hand_free(left),
        hand_free(right)
    ;   hand_free(Hand)
    ).
hand_holds(_, gripable_with(_)).
hand_holds(Hand, holding(E)) :-
    entity_argument(E, Entity),
    (   Hand == both
    ->  hand_holding(left, Entity),
        hand_holding(right, Entity)
    ;   hand_holding(Hand, Entity)
    ).
hand_holds(Hand, not(P)) :-
    (   atom(P),
        memberchk(P, [left, right, both])
    ->  Hand \== P
    ;   \+ hand_holds(Hand, P)
    ).
