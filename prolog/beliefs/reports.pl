:- module(belief_reports,
          [ failure_report/1,           % +Dict
            failure/5,                  % ?Id, ?Kind, ?Goal, ?Time, ?Context
            goal_outcome_report/1,      % +Dict
            goal_outcome/4,             % ?Id, ?Goal, ?Outcome, ?Time
            reports_reset/0
          ]).
:- use_module(library(error), [must_be/2, domain_error/2, type_error/2]).
:- use_module(library(apply), [maplist/3]).
:- use_module(janus_values, [janus_value/2]).
:- use_module(clock, [advance_time/1]).
:- use_module('../failure_kinds', [failure_kind/1]).

/** <module> Reports: the failures and the goal outcomes the executive reported

    ?- failure_report(_{id: f1, kind: object_not_found, goal: pick_up, time: 3.0}),
       failure(f1, Kind, _, _, Context).
    Kind = object_not_found,
    Context = _{}.
*/

:- dynamic
    failure_/5,                     % Id, Kind, Goal, Time, Context
    goal_outcome_/4.                % Id, Goal, Outcome, Time

%!  failure_report(+Dict) is det.
%
%   Record a failure: keys `id`, `kind` (a failure_kinds:failure_kind/1), `goal`, `time` and
%   optionally `context` (a dict).  Queried with failure/5.
%
%   @error type_error(dict, Dict); existence_error(key, Key, Dict);
%          domain_error(failure_kind, Kind).

failure_report(Dict) :-
    report_values(Dict, [id, kind, goal, time], [Id, Kind0, Goal, Time], Context),
    downcase_atom(Kind0, Kind),
    (   failure_kind(Kind)
    ->  true
    ;   domain_error(failure_kind, Kind0)
    ),
    must_be(number, Time),
    advance_time(Time),
    assertz(failure_(Id, Kind, Goal, Time, Context)).
:- det(failure_report/1).

%!  failure(?Id, ?Kind, ?Goal, ?Time, ?Context) is nondet.
%
%   A failure reported with failure_report/1, oldest first.

failure(Id, Kind, Goal, Time, Context) :-
    failure_(Id, Kind, Goal, Time, Context).

%!  goal_outcome_report(+Dict) is det.
%
%   Record how a goal ended: keys `id`, `goal`, `outcome` (succeeded, failed, skipped
%   or cancelled, in any case) and `time`.  Queried with goal_outcome/4.
%
%   @error type_error(dict, Dict); existence_error(key, Key, Dict);
%          domain_error(goal_outcome, Outcome).

goal_outcome_report(Dict) :-
    report_values(Dict, [id, goal, outcome, time], [Id, Goal, Outcome0, Time], _),
    downcase_atom(Outcome0, Outcome),
    (   memberchk(Outcome, [succeeded, failed, skipped, cancelled])
    ->  true
    ;   domain_error(goal_outcome, Outcome0)
    ),
    must_be(number, Time),
    advance_time(Time),
    assertz(goal_outcome_(Id, Goal, Outcome, Time)).
:- det(goal_outcome_report/1).

%!  goal_outcome(?Id, ?Goal, ?Outcome, ?Time) is nondet.
%
%   A goal outcome reported with goal_outcome_report/1, oldest first.

goal_outcome(Id, Goal, Outcome, Time) :-
    goal_outcome_(Id, Goal, Outcome, Time).

report_values(Dict0, Keys, Values, Context) :-
    (   is_dict(Dict0)
    ->  true
    ;   type_error(dict, Dict0)
    ),
    janus_value(Dict0, Dict),
    maplist(report_key(Dict), Keys, Values),
    (   get_dict(context, Dict, Context)
    ->  true
    ;   Context = _{}
    ).

report_key(Dict, Key, Value) :-
    (   get_dict(Key, Dict, Value)
    ->  true
    ;   throw(error(existence_error(key, Key, Dict), _))
    ).


%!  reports_reset is det.
%
%   Forget every failure and every goal outcome reported.

reports_reset :-
    retractall(failure_(_, _, _, _, _)),
    retractall(goal_outcome_(_, _, _, _)).
:- det(reports_reset/0).
