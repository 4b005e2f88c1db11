:- module(kb_messages, []).

/** <module> Messages: how the knowledge base's errors and failures read

Renders the project's errors (unknown designator kinds and properties, unknown objects,
bad world files, bad percepts) and plan failures through prolog:message//1, so they
read well at the `swipl` prompt and in the Python exceptions janus raises.

    ?- catch(designator_solution(some(robot, []), _), E, (print_message(error, E))).
    ERROR: Unknown designator kind robot: use entity, location, hand or trajectory
*/

:- multifile prolog:message//1.

prolog:message(error(domain_error(designator_kind, Kind), _)) -->
    [ 'Unknown designator kind ~q: use entity, location, hand or trajectory'-[Kind] ].
prolog:message(error(domain_error(designator_property, Prop), _)) -->
    [ 'Unknown designator property ~q (no such property for this kind of designator, \c
       or the wrong number of arguments)'-[Prop] ].
prolog:message(error(domain_error(designator, Term), _)) -->
    [ 'Not a designator: ~q (expected some(Kind, Properties) or a designator id)'-[Term] ].
prolog:message(error(domain_error(functional_aspect, Aspect), _)) -->
    [ 'Unknown functional aspect ~q in can/1'-[Aspect] ].
prolog:message(error(domain_error(class, Class), _)) -->
    [ 'Unknown class ~q: the ontology has no such kind of thing'-[Class] ].
prolog:message(error(existence_error(object, Object), _)) -->
    [ 'No believed object named ~q'-[Object] ].
prolog:message(error(existence_error(designator, Id), _)) -->
    [ 'No designator ~q'-[Id] ].
prolog:message(error(existence_error(furniture, Name), _)) -->
    [ 'No furniture, device or part named ~q in the semantic map'-[Name] ].
prolog:message(error(existence_error(person, Name), _)) -->
    [ 'No person named ~q in the semantic map'-[Name] ].
prolog:message(error(existence_error(seat, Seat), _)) -->
    [ 'No seat ~q in the semantic map'-[Seat] ].
prolog:message(error(existence_error(entity, Designator), _)) -->
    [ 'The designator ~q describes nothing the robot believes in'-[Designator] ].
prolog:message(error(existence_error(key, Key, Dict), _)) -->
    [ 'Missing key ~q in ~p'-[Key, Dict] ].
prolog:message(error(Formal, Context)) -->
    { nonvar(Context),
      Context = semantic_map_entry(File, Entry)
    },
    [ '~w: ~q: '-[File, Entry] ],
    map_formal(Formal).
prolog:message(plan_failure(Kind, Context)) -->
    [ 'Plan failure ~q: ~p'-[Kind, Context] ].

map_formal(existence_error(key, Key)) -->
    !,
    [ 'missing key ~q'-[Key] ].
map_formal(type_error(Type, Value)) -->
    !,
    [ '~p is not of type ~q'-[Value, Type] ].
map_formal(domain_error(Domain, Value)) -->
    !,
    [ '~p is not a valid ~q'-[Value, Domain] ].
map_formal(Formal) -->
    [ '~p'-[Formal] ].
