:- module(janus_values,
          [ janus_value/2               % +Value, -Plain
          ]).
:- use_module(library(apply), [maplist/3]).
:- use_module(library(pairs), [pairs_keys_values/3]).

/** <module> Janus values: what Python hands over, as plain Prolog

Percepts, robot states and reports arrive from Python through janus, with `None` as
`@none`, booleans as `@true`/`@false`, tuples as `-` terms and strings as strings.

    ?- janus_value(_{left: @(false)-(@(true)), name: "cup"}, Plain).
    Plain = _{left:[false, true], name:cup}.
*/

%!  janus_value(+Value, -Plain) is det.
%
%   Plain is Value with what Python hands over turned into plain Prolog: `@true`,
%   `@false`, `@none` become `true`, `false`, `none`; tuples (`A-B`, `-(A,B,C)`)
%   become lists; dict values are converted too.  Strings become atoms.

janus_value(Value, Plain) :-
    (   var(Value)
    ->  Plain = Value
    ;   Value = @(Constant)
    ->  Plain = Constant
    ;   string(Value)
    ->  atom_string(Plain, Value)
    ;   is_dict(Value)
    ->  dict_pairs(Value, Tag, Pairs0),
        pairs_keys_values(Pairs0, Keys, Values0),
        maplist(janus_value, Values0, Values),
        pairs_keys_values(Pairs, Keys, Values),
        dict_pairs(Plain, Tag, Pairs)
    ;   is_list(Value)
    ->  maplist(janus_value, Value, Plain)
    ;   compound(Value),
        compound_name_arity(Value, -, _)
    ->  Value =.. [_|Args0],
        maplist(janus_value, Args0, Plain)
    ;   Plain = Value
    ).
:- det(janus_value/2).
