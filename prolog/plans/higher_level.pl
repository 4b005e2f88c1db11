:- module(higher_level, []).

/** <module> Plans of the higher-level manipulation layer

General, restartable plans with no preconditions: they analyse the situation first
(perceive the entity, open what encloses it) and then choose their subgoals. Auxiliary
goals prepare the world (open the cupboard) and stabilise it afterwards (close it).

    ?- plan_slot(entity_picked_up, prepare, P).
    P = [enclosing_entity_opened(_E, _C)].
*/

:- multifile plans:plan/2, plans:holds/1, plans:outcome_goal/1.
:- use_module('../heuristics', [closing_deferred/1, container_closed_or_none/1, container_open_or_none/1,
                                designator_has_reference/1, entity_at_location/2, entity_in_hand/2,
                                location_litter/3]).

% The paper's perceive goal: use the designator's reference if it is still valid, else
% look from here, then at the places where such things are usually kept.
plans:plan(entity_perceived(Entity0),
    plan{ level: higher_level,
          inputs: [entity-Entity0],
          heuristics: [designator_id(Entity0, Entity)],
          % one that no trajectory reached where it is (a plate fallen askew on a
          % shelf) is taken only once the places where such things are kept have been
          % searched for another; one the fingers failed to hold (a wet gripper) is
          % taken again at once
          subgoals: try_in_order([ seq([ wait_for(believed(entity_match_within_reach(Entity)),
                                                  0.0, object_not_found),
                                         perceive(Entity) ]),
                                   try_each(search_place(Entity, Place),
                                            seq([ achieve(place_inspected(Place)),
                                                  wait_for(believed(entity_match_within_reach(Entity)),
                                                           0.0, object_not_found),
                                                  perceive(Entity) ])),
                                   perceive(Entity) ]),
          description: "Find an object that matches the designator: check the reference it has, else search the places where such things are kept; one out of reach only when no other is found."
        }).

plans:plan(place_inspected(Place),
    plan{ level: higher_level,
          inputs: [place-Place],
          heuristics: [ view_pose(Place, Pose, Tilt),
                        view_pans(Place, Pose, Pans) ],
          subgoals: seq([ achieve(arms_idle),
                          achieve(entity_opened(Place)),
                          tell(closing_deferred(Place)),
                          achieve(robot_at_pose(Pose)),
                          achieve(camera_swept(Pans, Tilt)) ]),
          description: "Stand in front of a place, open it if it is closed, and look it over, from one end to the other where it is wider than the camera sees; what it opened is closed by the plan above when its hands are free again."
        }).

plans:plan(camera_swept([Pan|Pans], Tilt),
    plan{ level: higher_level,
          inputs: [pans-[Pan|Pans], tilt-Tilt],
          subgoals: seq([ achieve(camera_pointed(Pan, Tilt, 1.0)),
                          achieve(camera_swept(Pans, Tilt)) ]),
          description: "Point the camera at each pan angle in turn (what it sees at each reaches the beliefs)."
        }).

plans:holds(camera_swept([], _)).

% Figure 4 of the paper.
plans:plan(entity_picked_up(Entity0, Requested),
    plan{ level: higher_level,
          inputs: [entity-Entity0, hand-Requested],
          heuristics: [ designator_id(Entity0, Entity),
                        entity_container(Entity, Container),
                        chosen_hand(Entity, Requested, Hand) ],
          prepare: [enclosing_entity_opened(Entity, Container)],
          subgoals: seq([ achieve(robot_at_grip_pose(Entity, Hand)),
                          perceive(Entity),
                          achieve(entity_gripped(Entity, Hand)),
                          achieve(entity_lifted(Entity, Hand)),
                          achieve(entity_retracted(Entity, Hand)) ]),
          cleanup: [container_tidied(Container)],
          recover: [grip_failure, entity_lost, navigation_blocked, location_unreachable],
          recovery: [ % look again where the entity is, and grip it there
                      recovery(grip_failure, 1,
                               retry(seq([ tell(hands_checked), tell(object_moved(Entity)),
                                           achieve(arms_idle), achieve(entity_perceived(Entity)) ]))),
                      % gripping failed again where the entity was seen anew: a wet,
                      % slippery gripper is the likely cause (the paper's example); and
                      % another thing that fits as well is tried before this one again
                      % (a plate knocked askew stays hard to grip)
                      recovery(grip_failure, 3,
                               retry(seq([ achieve(arms_idle), achieve(grippers_dried),
                                           tell(entity_out_of_reach(Entity)),
                                           tell(object_moved(Entity)),
                                           achieve(entity_perceived(Entity)) ]))),
                      recovery(entity_lost, 2,
                               retry(seq([ tell(entity_released(Entity)),
                                           achieve(empty_grippers_opened),
                                           achieve(drop_site_observed(Hand)),
                                           tell(object_moved(Entity)), achieve(arms_idle),
                                           achieve(entity_perceived(Entity)) ]))),
                      recovery(navigation_blocked, 2,
                               retry(seq([achieve(arms_idle), achieve(robot_backed_off(0.15))]))),
                      % no trajectory reaches the entity where it is believed, or the
                      % gripped entity cannot be lifted out: let go of it, take the arm
                      % back, look again, and take another thing that fits the
                      % designator, if there is one, before this one again
                      recovery(location_unreachable, 2,
                               retry(seq([ tell(entity_beyond_reach(Entity)),
                                           tell(hands_checked), tell(entity_released(Entity)),
                                           achieve(empty_grippers_opened),
                                           tell(object_moved(Entity)), achieve(arms_idle),
                                           achieve(entity_perceived(Entity)) ]))),
                      % out of tries: the entity is let go of all the same, so that the
                      % plan above does not take a thing still down in the furniture for
                      % one picked up
                      recovery(location_unreachable, 3,
                               propagate(seq([ tell(hands_checked),
                                               tell(entity_released(Entity)),
                                               achieve(empty_grippers_opened),
                                               tell(object_moved(Entity)),
                                               achieve(arms_idle) ]))) ],
          description: "Search the entity described by the designator. If it is already gripped do nothing; otherwise grip and lift it at a suitable location."
        }).

% The standing pose is chosen once the container is open: a drawer pulled out moves
% the place to stand.
plans:plan(robot_at_grip_pose(Entity, Hand),
    plan{ level: higher_level,
          inputs: [entity-Entity, hand-Hand],
          heuristics: [grip_standing_pose(Entity, Hand, Pose)],
          subgoals: achieve(robot_at_pose_with_end_vel(Pose, 0.0)),
          description: "Stand where the hand reaches the entity, arriving at rest."
        }).

% Stabilising the world after taking something out: close the container when a hand
% that can close it is free; else leave the closing to the plan above, which knows when
% the hands are free again (paper, Sequential Composition).
plans:plan(container_tidied(Container),
    plan{ level: higher_level,
          inputs: [container-Container],
          heuristics: [container_part(Container, Part), closing_hand_free(Part)],
          subgoals: achieve(entity_closed(Container)),
          description: "Close the container the entity was taken from."
        }).

plans:plan(container_tidied(Container),
    plan{ level: higher_level,
          inputs: [container-Container],
          subgoals: tell(closing_deferred(Container)),
          description: "No hand is free to close the container: leave it to the plan above."
        }).

plans:plan(deferred_containers_closed,
    plan{ level: higher_level,
          subgoals: for_each(closing_deferred(Container),
                             seq([ achieve(entity_closed(Container)),
                                   tell(closing_done(Container)) ])),
          description: "Close the containers that were left open while the hands were full."
        }).

plans:plan(entity_put_down(Entity, Location, Hand),
    plan{ level: higher_level,
          inputs: [entity-Entity, location-Location, hand-Hand],
          heuristics: [ put_down_place(Location, Entity, Hand, Point, Pose),
                        carry_speed(Hand, Speed) ],
          subgoals: seq([ monitor(not(touching(Hand)), entity_lost,
                                  seq([ achieve(robot_at_pose_slowly(Pose, Speed)),
                                        achieve(point_observed(Point)),
                                        wait_for(believed(location_free(Point, Entity)), 0.0,
                                                 location_occupied),
                                        achieve(entity_dropped(Entity, Hand, Point)) ])),
                          achieve(entity_unhanded(Entity, Hand)),
                          tell(belief_placed(Entity, Point)) ]),
          cleanup: [arms_idle],
          recover: [navigation_blocked, location_unreachable],
          recovery: [ recovery(navigation_blocked, 2, retry(seq([achieve(robot_backed_off(0.15))]))),
                      % the arm does not reach the spot from where the robot stands: the
                      % plan that carries the entity chooses again, and not this pose; a
                      % spot that any free one would do for (where a held thing waits)
                      % not this spot either
                      recovery(location_unreachable, 1,
                               propagate(seq([ tell(standing_pose_rejected(Pose)),
                                               tell(spot_unreached(Point)),
                                               achieve(entity_carried(Entity, Hand)) ]))) ],
          description: "Put the held entity down at a free spot of the location."
        }).

% A put-down that stopped half way leaves the arm stretched out over the furniture,
% or down in the sink: it is drawn straight up, then goes back to the carry pose
% before the base drives again.
plans:plan(entity_carried(Entity, Hand),
    plan{ level: higher_level,
          inputs: [entity-Entity, hand-Hand],
          heuristics: [ one_hand(Hand), retract_points(Entity, Hand, _Out, Carry, Grasp),
                        raised_point(Hand, 0.15, Up) ],
          subgoals: monitor(not(touching(Hand)), entity_lost,
                            seq([ achieve(hand_at_pose_via(Hand, Up, Grasp, [])),
                                  achieve(hand_at_carry_pose(Hand, Carry, Grasp)) ])),
          recover: [location_unreachable],
          recovery: [ recovery(location_unreachable, 1, return) ],
          description: "Draw the held entity straight up, then take it to the carry pose beside the robot on a planned path."
        }).

plans:plan(entity_carried(_Entity, both),
    plan{ level: higher_level,
          inputs: [entity-_, hand-both],
          subgoals: seq([]),
          description: "An entity held with both hands stays where the hands hold it."
        }).

% The carrying plan knows both ends, so it chooses the hand from the start and the
% target location (paper, Combining Plan Steps).
plans:plan(entity_transported(Entity, Location),
    plan{ level: higher_level,
          inputs: [entity-Entity, location-Location],
          heuristics: [carry_hand(Entity, Location, Hand)],
          subgoals: seq([ achieve(entity_picked_up(Entity, Hand)),
                          achieve(entity_put_down(Entity, Location, Hand)) ]),
          cleanup: [deferred_containers_closed],
          recover: [grip_failure, location_unreachable, entity_lost, location_occupied],
          recovery: [ recovery(grip_failure, 1, retry(seq([achieve(grippers_dried)]))),
                      recovery(location_unreachable, 2,
                               retry(seq([ tell(hands_checked), achieve(arms_idle),
                                           tell(object_moved(Entity)),
                                           achieve(entity_perceived(Entity)) ]))),
                      % a hand lost it on the way: the robot looks where it fell, and a
                      % hand that still holds it (one of the two that carry a pot) lets
                      % go too, before the arms move
                      recovery(entity_lost, 2,
                               retry(seq([ tell(entity_released(Entity)),
                                           achieve(empty_grippers_opened),
                                           achieve(drop_site_observed(Hand)),
                                           achieve(arms_idle),
                                           tell(object_moved(Entity)),
                                           achieve(entity_perceived(Entity)) ]))),
                      % the spot was found taken on arrival: choose the spot again (the
                      % put-down is planned anew), another free one of the same place
                      % if there is one; still taken by something seen there now: put
                      % the entity down beside it, take the litter away with a free
                      % hand, then carry the entity on from where it waits
                      recovery(location_occupied, 1, retry(seq([]))),
                      recovery(location_occupied, 3,
                               retry(seq([ achieve(entity_parked(Entity, Location)),
                                           achieve(location_cleared(Location, Entity)) ]))) ],
          description: "Carry a perceived entity to a location with the hand that suits both ends."
        }).

% Waiting beside a littered spot: the held entity goes down at a free spot of the same
% surface, so that the arm holding it is not in the way of the one that clears.
plans:plan(entity_parked(Entity, Location),
    plan{ level: higher_level,
          inputs: [entity-Entity, location-Location],
          heuristics: [ parking_spot(Location, Entity, Hand, Spot0),
                        designator_id(Spot0, Spot) ],
          subgoals: seq([achieve(entity_put_down(Entity, Spot, Hand))]),
          description: "Put a held entity down beside the location it is meant for, on the same surface, to have both hands free."
        }).

% Clearing a spot: what stands where the entity is to go is taken away first, with a
% free hand.
plans:plan(location_cleared(Location, Entity),
    plan{ level: higher_level,
          inputs: [location-Location, entity-Entity],
          subgoals: for_each(location_litter(Location, Entity, Thing),
                             achieve(litter_removed(Thing))),
          description: "Take away what stands where an entity is to be put: a dirty thing to the sink, a clean one to its place."
        }).

% The hand that took the litter away does not stay holding it where the place it goes
% to is out of reach: the next place is tried, the worktop last.
plans:plan(litter_removed(Thing),
    plan{ level: higher_level,
          inputs: [thing-Thing],
          subgoals: try_each(litter_destination(Thing, Destination),
                             achieve(entity_placed_at_location(some(entity, [name(Thing)]), Destination))),
          description: "Take a thing away from a spot it litters: a dirty one to the sink, a clean one to its place, or else to the worktop."
        }).

plans:plan(entity_placed_at_location(Entity0, Location0),
    plan{ level: higher_level,
          inputs: [entity-Entity0, location-Location0],
          heuristics: [ designator_id(Entity0, Entity),
                        designator_id(Location0, Location) ],
          subgoals: seq([ achieve(entity_perceived(Entity)),
                          achieve(entity_transported(Entity, Location)) ]),
          recover: [entity_lost],
          % lost again after the carrying plan's own retries: let go of it, and find it
          % (or another that fits) where it fell
          recovery: [ recovery(entity_lost, 2,
                               retry(seq([ tell(entity_released(Entity)),
                                           achieve(empty_grippers_opened), achieve(arms_idle),
                                           tell(object_moved(Entity)) ]))) ],
          description: "Put an entity described by a designator at a location described by a designator."
        }).

plans:plan(enclosing_entity_opened(_Entity, Container),
    plan{ level: higher_level,
          inputs: [container-Container],
          subgoals: achieve(entity_opened(Container)),
          description: "Open what encloses the entity, if anything does."
        }).

plans:plan(entity_opened(Container),
    plan{ level: higher_level,
          inputs: [container-Container],
          heuristics: [container_part(Container, Part)],
          prepare: [arms_idle],
          subgoals: seq([ achieve(robot_outside_door_range(Part, open)),
                          achieve(part_observed(Part, believed)),
                          achieve(articulation_at_pos(Part, open)) ]),
          recover: [container_stuck, grip_failure],
          recovery: [ recovery(container_stuck, 1, retry(seq([]))),
                      recovery(grip_failure, 1, retry(seq([achieve(grippers_dried)]))) ],
          description: "Open a cupboard, dishwasher or drawer by its door or front."
        }).

plans:plan(entity_closed(Container),
    plan{ level: higher_level,
          inputs: [container-Container],
          heuristics: [container_part(Container, Part)],
          prepare: [arms_idle],
          subgoals: seq([ achieve(part_observed(Part, believed)),
                          achieve(robot_outside_door_range(Part, closed)),
                          achieve(part_observed(Part, believed)),
                          achieve(articulation_at_pos(Part, closed)) ]),
          recover: [container_stuck, grip_failure],
          recovery: [ recovery(container_stuck, 1, retry(seq([]))),
                      recovery(grip_failure, 1, retry(seq([achieve(grippers_dried)]))) ],
          description: "Close a cupboard, dishwasher or drawer again."
        }).

plans:holds(entity_perceived(Entity)) :-
    designator_has_reference(Entity).
plans:outcome_goal(location_cleared).
plans:outcome_goal(entity_transported).
plans:outcome_goal(entity_placed_at_location).
plans:outcome_goal(entity_opened).
plans:outcome_goal(entity_closed).
plans:outcome_goal(deferred_containers_closed).

plans:holds(entity_parked(Entity, _)) :-
    \+ entity_in_hand(Entity, any).
plans:holds(location_cleared(Location, Entity)) :-
    \+ location_litter(Location, Entity, _).
plans:holds(entity_transported(Entity, Location)) :-
    entity_at_location(Entity, Location).
plans:holds(entity_placed_at_location(Entity, Location)) :-
    entity_at_location(Entity, Location).
plans:holds(entity_picked_up(Entity, Hand)) :-
    entity_in_hand(Entity, Hand).
plans:holds(enclosing_entity_opened(_, Container)) :-
    container_open_or_none(Container).
plans:holds(entity_opened(Container)) :-
    container_open_or_none(Container).
plans:holds(entity_closed(Container)) :-
    container_closed_or_none(Container).
plans:holds(container_tidied(Container)) :-
    (   container_closed_or_none(Container)
    ->  true
    ;   closing_deferred(Container)
    ).
plans:holds(deferred_containers_closed) :-
    \+ closing_deferred(_).
