:- module(executive_tells,
          [ tellable/1,                 % ?Fact
            tell_fact/1,                % +Fact
            taken_for_other/2,          % +Object, +Designator
            tells_reset/0
          ]).
:- use_module(library(lists), [member/2]).
:- use_module('../heuristics', [designator_id/2, entity_object/2, container_part/2, closing_deferred/1]).
:- use_module('../heuristics/memory', [closing_deferred_add/1, closing_deferred_remove/1,
                                     standing_pose_rejected_add/2]).
:- use_module('../ontology', [object_property/3]).
:- use_module('../designators').
:- use_module('../beliefs').

/** <module> What a plan tells the beliefs

The facts a plan's `tell/1` step may state (tellable/1) and what each does to the
beliefs, the designators and the heuristics' memory (tell_fact/1); executive_tell/2 in
executive.pl parses the fact Python sends and calls these. The designator whose plan
picked a thing up is remembered here (taken_by_/2) until tells_reset/0, so that a
put-down still names what it let go of after the designator's description stopped
fitting it.
*/

%!  tellable(?Fact) is nondet.
%
%   Fact is one a plan may tell (its arguments unbound).

tellable(belief_holding(_, _)).
tellable(belief_released(_)).
tellable(belief_placed(_, _)).
tellable(object_moved(_)).
tellable(entity_released(_)).
tellable(closing_deferred(_)).
tellable(hands_checked).
tellable(closing_done(_)).
tellable(standing_pose_rejected(_)).
tellable(entity_out_of_reach(_)).
tellable(entity_beyond_reach(_)).
tellable(spot_unreached(_)).

:- dynamic taken_by_/2.        % Object, the designator whose plan picked it up

%!  tell_fact(+Fact) is det.
%
%   Fact, told by a plan, changes the beliefs accordingly.
%
%   @throws plan_failure(object_not_found, _) where the entity names no believed thing.

tell_fact(belief_holding(Hand, Entity)) :-
    entity_object(Entity, Object),
    belief_holding(Hand, Object),
    designator_id(Entity, Id),
    designator_current(Id, Taker),
    retractall(taken_by_(Object, _)),
    assertz(taken_by_(Object, Taker)).
tell_fact(belief_released(Hand)) :-
    belief_released(Hand).
tell_fact(belief_placed(Entity, Spot)) :-
    placed_object(Entity, Object),
    (   object_property(Object, size, [_, _, Height]) -> true ; Height = 0.0 ),
    object_placed(Object, Spot, Height).
tell_fact(hands_checked) :-
    forall(( hand_holding(Hand, _),
             memberchk(Hand, [left, right]),
             robot_state(touch, Touch),
             get_dict(Hand, Touch, Fingers),
             Fingers \== [true, true] ),
           belief_released(Hand)).
tell_fact(closing_deferred(Container)) :-
    (   closing_deferred(Container) -> true
    ;   \+ container_part(Container, _) -> true     % nothing to close
    ;   closing_deferred_add(Container)
    ).
tell_fact(closing_done(Container)) :-
    closing_deferred_remove(Container).
tell_fact(standing_pose_rejected([X, Y|_])) :-
    standing_pose_rejected_add(X, Y).
tell_fact(entity_released(Entity0)) :-      % every hand that holds it (both for a pot)
    designator_id(Entity0, Entity),
    (   designator_reference(Entity, Object)
    ->  forall(hand_holding(Hand, Object), belief_released(Hand))
    ;   true
    ).
tell_fact(entity_out_of_reach(Entity0)) :-
    designator_id(Entity0, Entity),
    (   designator_reference(Entity, Object)
    ->  object_unreached(Object, grip)
    ;   true
    ).
tell_fact(spot_unreached(Point)) :-
    spot_unreached(Point).
tell_fact(entity_beyond_reach(Entity0)) :-
    designator_id(Entity0, Entity),
    (   designator_reference(Entity, Object)
    ->  object_unreached(Object, reach)
    ;   true
    ).
% A thing still in a hand moved with the hand: it is where it is believed, and stays the
% reference of the designator that took it (one that matched it while it was held lets
% go).
tell_fact(object_moved(Entity0)) :-
    designator_id(Entity0, Entity),
    (   designator_reference(Entity, Object)
    ->  (   hand_holding(_, Object)
        ->  (   \+ taken_by(Object, Entity)
            ->  designator_invalidate(Entity)
            ;   true
            )
        ;   object_moved(Object),
            designator_invalidate(Entity)
        )
    ;   designator_invalidate(Entity)
    ).

% The thing a put-down let go of: the designator's reference, or, where the spot it was
% put at no longer fits the designator's description (a spot of another's cover), what
% the designator's plan picked up.
placed_object(Entity, Object) :-
    designator_id(Entity, Id),
    (   designator_reference(Id, Object0)
    ->  Object = Object0
    ;   taken_by(Object0, Id),
        believed_object(Object0)
    ->  Object = Object0
    ;   entity_object(Id, Object)      % throws object_not_found
    ).

%   taken_by(?Object, +Designator): the designator (or a version of it) is the one
%   whose plan picked Object up.
taken_by(Object, Designator) :-
    designator_current(Designator, Current),
    taken_by_(Object, Taker),
    designator_current(Taker, Current0),
    Current0 == Current.

%!  taken_for_other(+Object, +Designator) is semidet.
%
%   Object was picked up by the plan of a designator other than Designator (and the
%   designators equated with it): a thing one hand holds for one cover is not the
%   thing another designator of the same description is to fetch.

taken_for_other(Object, Designator) :-
    atom(Designator),
    taken_by_(Object, _),
    \+ taken_by(Object, Designator).

%!  tells_reset is det.
%
%   Forgets which designator took which thing (a new run).

tells_reset :-
    retractall(taken_by_(_, _)).
