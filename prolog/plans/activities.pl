:- module(activities, []).

/** <module> Activities: the goals a user commissions

    ?- subgoal_of(set_the_table, S).
    S = cover_placed.
*/

:- multifile plans:plan/2, plans:holds/1.

plans:plan(set_the_table(Persons),
    plan{ level: activity,
          inputs: [persons-Persons],
          subgoals: for_each(cover_item(Persons, Person, Type),
                             achieve(cover_placed(Person, Type))),
          description: "Set the table: a cover for each person, at the person's seat, with the things the person prefers."
        }).

plans:plan(cover_placed(Person, Type),
    plan{ level: activity,
          inputs: [person-Person, type-Type],
          heuristics: [cover_designators(Person, Type, Entity, Location)],
          subgoals: achieve(entity_placed_at_location(Entity, Location)),
          recover: [object_not_found, location_occupied],
          description: "Put an entity of a kind at a person's cover on the table."
        }).
