:- module(basic_manipulation, []).

/** <module> Plans of the basic manipulation layer

Robust macro actions built from basic goals: open and close the gripper, turn the
wrist, arm to its idle pose, drive to a position safe from a door's swing, grip, lift,
drop and unhand an entity with one hand or both, move a door or a drawer to a position,
dry the gripper. They depend on their preconditions (the entity is known, the robot
stands where it can reach it) and supply the free parameters through heuristics; they
have few means to recover failures and leave most to the plans above them.

    ?- plan_slot(entity_gripped, heuristics, H).
*/

:- multifile plans:plan/2, plans:holds/1.
:- use_module('../heuristics', [arm_idle/1, articulation_believed_at/2, empty_hand/1, entity_in_hand/2]).

plans:plan(gripper_opened(Hand),
    plan{ level: basic_manipulation,
          inputs: [hand-Hand],
          heuristics: [opening_velocity(Hand, V)],
          subgoals: achieve(hand_not_gripping_with_end_vel(Hand, V)),
          description: "Open the gripper of a hand that holds nothing."
        }).

plans:plan(gripper_closed(Hand),
    plan{ level: basic_manipulation,
          inputs: [hand-Hand],
          heuristics: [opening_velocity(Hand, V)],
          subgoals: perform(gripper, _{hand: Hand, position: 0.01, velocity: V}),
          description: "Close an empty gripper, for pressing a switch or pushing with the finger tips."
        }).

plans:plan(wrist_turned(Hand, Angle),
    plan{ level: basic_manipulation,
          inputs: [hand-Hand, angle-Angle],
          subgoals: achieve(arm_wrist_turned(Hand, Angle)),
          description: "Turn the wrist, with what the hand holds."
        }).

plans:plan(wrist_turned_by(Hand, Joint, Turn),
    plan{ level: basic_manipulation,
          inputs: [hand-Hand, joint-Joint, turn-Turn],
          subgoals: achieve(arm_wrist_turned_by(Hand, Joint, Turn)),
          description: "Turn the wrist by an angle with what the hand holds: its roll tips a thing held from the side over, its pitch (both wrists, for a thing held in both hands) tips it forward."
        }).

plans:plan(empty_grippers_opened,
    plan{ level: basic_manipulation,
          heuristics: [opening_velocity(left, V)],
          subgoals: for_each(empty_hand(Hand), achieve(hand_opened_to(Hand, 0.1, V))),
          description: "Open the grippers of the hands that hold nothing, so that nothing stays wedged between their fingers."
        }).

plans:plan(arms_idle,
    plan{ level: basic_manipulation,
          subgoals: for_each(empty_hand(Hand), achieve(arm_at_idle_pose(Hand))),
          description: "The arms that hold nothing in their idle pose, safe for driving; an arm that holds something stays in its carry pose."
        }).

plans:plan(robot_outside_door_range(Door, Target),
    plan{ level: basic_manipulation,
          inputs: [door-Door, target-Target],
          heuristics: [free_working_pose(Door, Target, Pose)],
          subgoals: achieve(robot_at_pose(Pose)),
          description: "Stand where the door can swing open without hitting the robot, with its handle in reach."
        }).

% entity_gripped, with one hand: the grip plan of the paper (Basic Manipulation).
plans:plan(entity_gripped(Entity, Hand),
    plan{ level: basic_manipulation,
          inputs: [entity-Entity, hand-Hand],
          heuristics: [ gripping_hand(Entity, Hand),
                        one_hand(Hand),
                        grip_trajectory(Entity, Hand, Entry, Approach, Grip, Grasp),
                        grip_opening(Entity, Opening),
                        opening_velocity(Hand, OpeningVelocity),
                        closing_velocity(Entity, Velocity),
                        gripping_end_velocity(Entity, EndVelocity) ],
          subgoals: seq([ achieve(hand_opened_to(Hand, Opening, OpeningVelocity)),
                          achieve(hand_at_pose(Hand, Entry, Grasp)),
                          achieve(hand_at_pose_via(Hand, Grip, Grasp, [Approach])),
                          achieve(hand_gripping_with_end_vel(Hand, Velocity, EndVelocity)),
                          tell(belief_holding(Hand, Entity)) ]),
          recover: [grip_failure],
          % the fingers closed on nothing, or on the wrong thing, deep in a shelf: open
          % them and go back out the way the hand came in, where the arm's planner
          % finds its way to the idle pose again
          recovery: [ recovery(grip_failure, 1,
                               propagate(seq([ tell(belief_released(Hand)),
                                               achieve(hand_withdrawn(Hand, Approach, Entry, Grasp)),
                                               achieve(arms_idle) ]))) ],
          description: "Grip the entity with one hand: reach in front of it on a collision-free trajectory, go in and to it in straight lines, and close the fingers on it."
        }).

plans:plan(hand_withdrawn(Hand, Approach, Entry, Grasp),
    plan{ level: basic_manipulation,
          inputs: [hand-Hand, approach-Approach, entry-Entry, grasp-Grasp],
          subgoals: seq([ achieve(hand_released(Hand)),
                          achieve(hand_at_pose_via(Hand, Entry, Grasp, [Approach])) ]),
          recover: [location_unreachable],
          % the straight way back is blocked: leave the way out to the arm's planner
          recovery: [ recovery(location_unreachable, 1, return) ],
          description: "Take an empty hand back out of the furniture in straight lines, through the approach point to the point in front of the entity it reached first."
        }).

plans:plan(hand_released(Hand),
    plan{ level: basic_manipulation,
          inputs: [hand-Hand],
          subgoals: achieve(gripper_opened(Hand)),
          recover: [grip_failure],
          % fingers that cannot open wider, wedged against what they touch, are left as
          % they are: the hand is taken back all the same
          recovery: [ recovery(grip_failure, 1, return) ],
          description: "Open the fingers of a hand that failed to grip, as far as they open."
        }).

% entity_gripped, with both hands, for entities too large or heavy for one.
plans:plan(entity_gripped(Entity, both),
    plan{ level: basic_manipulation,
          inputs: [entity-Entity, hand-both],
          heuristics: [ gripping_hand(Entity, both),
                        two_hand_grip(Entity, LeftApproach, RightApproach, LeftGrip, RightGrip, Grasps),
                        closing_velocity(Entity, Velocity),
                        gripping_end_velocity(Entity, EndVelocity) ],
          subgoals: seq([ par([ achieve(hand_opened_to(left, 0.08, Velocity)),
                                achieve(hand_opened_to(right, 0.08, Velocity)) ]),
                          achieve(hands_at_pose(LeftApproach, RightApproach, Grasps)),
                          achieve(hands_at_pose_straight(LeftGrip, RightGrip, Grasps)),
                          par([ achieve(hand_gripping_with_end_vel(left, Velocity, EndVelocity)),
                                achieve(hand_gripping_with_end_vel(right, Velocity, EndVelocity)) ]),
                          tell(belief_holding(both, Entity)) ]),
          recover: [grip_failure],
          % one hand slipped (a wet gripper), the other may hold its handle: let go with
          % both before the arms go back, so that the gripper can be dried
          recovery: [ recovery(grip_failure, 1,
                               propagate(seq([ tell(belief_released(both)),
                                               achieve(empty_grippers_opened),
                                               achieve(arms_idle) ]))) ],
          description: "Grip the entity with both hands at its two handles."
        }).

plans:plan(entity_lifted(Entity, Hand),
    plan{ level: basic_manipulation,
          inputs: [entity-Entity, hand-Hand],
          heuristics: [one_hand(Hand), lift_position(Entity, Hand, Lift, Grasp)],
          subgoals: monitor(not(touching(Hand)), entity_lost,
                            achieve(hand_at_pose_via(Hand, Lift, Grasp, []))),
          description: "Lift the gripped entity, watching the touch sensors for a slip."
        }).

plans:plan(entity_lifted(Entity, both),
    plan{ level: basic_manipulation,
          inputs: [entity-Entity, hand-both],
          heuristics: [two_hand_lift(Entity, Path, Grasps)],
          subgoals: monitor(not(touching(both)), entity_lost,
                            for_each(member(Left-Right, Path),
                                     achieve(hands_at_pose_straight(Left, Right, Grasps)))),
          description: "Lift the entity with both hands: straight up out of what it stands in, level towards the robot (out from under a tap), then up, as far as the arms reach."
        }).

% Each way of withdrawing is planned when it is tried, from where the hand is then.
plans:plan(entity_retracted(Entity, Hand),
    plan{ level: basic_manipulation,
          inputs: [entity-Entity, hand-Hand],
          heuristics: [one_hand(Hand)],
          subgoals: monitor(not(touching(Hand)), entity_lost,
                            try_in_order([ achieve(entity_withdrawn_straight(Entity, Hand)),
                                           achieve(entity_withdrawn_planned(Entity, Hand)),
                                           achieve(entity_withdrawn_by_base(Entity, Hand)) ])),
          description: "Withdraw the lifted entity out of the furniture and hold it in the carry pose: straight back, else on a planned path, else with the base backing off."
        }).

plans:plan(entity_withdrawn_straight(Entity, Hand),
    plan{ level: basic_manipulation,
          inputs: [entity-Entity, hand-Hand],
          heuristics: [one_hand(Hand), retract_points(Entity, Hand, Out, Carry, Grasp)],
          subgoals: seq([ achieve(hand_at_pose_via(Hand, Out, Grasp, [])),
                          achieve(hand_at_carry_pose(Hand, Carry, Grasp)) ]),
          description: "Draw the held entity straight back until it is out of the furniture, then take it to the carry pose on a planned path."
        }).

plans:plan(entity_withdrawn_planned(Entity, Hand),
    plan{ level: basic_manipulation,
          inputs: [entity-Entity, hand-Hand],
          heuristics: [one_hand(Hand), retract_points(Entity, Hand, Out, Carry, Grasp)],
          subgoals: seq([ achieve(hand_at_pose(Hand, Out, Grasp)),
                          achieve(hand_at_carry_pose(Hand, Carry, Grasp)) ]),
          description: "Withdraw the held entity out of the furniture on a planned path, when the straight way back is out of reach, then take it to the carry pose."
        }).

% The arm cannot draw the entity back so near the body (a plate from a low shelf, the
% robot standing close): the base backs off with it as far as the hand had to come
% back, and the arm takes it from there to the carry pose of the pose backed off to.
plans:plan(entity_withdrawn_by_base(Entity, Hand),
    plan{ level: basic_manipulation,
          inputs: [entity-Entity, hand-Hand],
          heuristics: [ one_hand(Hand), retract_points(Entity, Hand, Out, _Carry, _Grasp),
                        withdraw_distance(Hand, Out, Distance) ],
          subgoals: seq([ achieve(robot_backed_off(Distance)),
                          achieve(entity_in_carry_pose(Entity, Hand)) ]),
          description: "Back the base off with the held entity, the arm held still, until the entity is out of the furniture, then take it to the carry pose on a planned path."
        }).

% The carry pose comes from where the beliefs have the held thing in the hand.  A thing
% that turned in the fingers as they closed sits nearer the body than that, and beside
% the robot its rim reaches into the robot's own torso: no arm pose holds it there, and
% the hand holds it further out to its side instead.
plans:plan(hand_at_carry_pose(Hand, Carry, Grasp),
    plan{ level: basic_manipulation,
          inputs: [hand-Hand, position-Carry, grasp-Grasp],
          heuristics: [carry_point_wide(Hand, Carry, Wide)],
          subgoals: try_in_order([ achieve(hand_at_pose(Hand, Carry, Grasp)),
                                   achieve(hand_at_pose(Hand, Wide, Grasp)) ]),
          description: "Take the held entity to the carry pose beside the robot on a planned path, else to one further out to the hand's side."
        }).

% Planned where the base stands when it is tried: a carry pose planned before the base
% moved lies as far ahead of it as the base went back (and a hand held out that far
% reaches into the furniture when the base comes near it again).
plans:plan(entity_in_carry_pose(Entity, Hand),
    plan{ level: basic_manipulation,
          inputs: [entity-Entity, hand-Hand],
          heuristics: [one_hand(Hand), carry_point(Entity, Hand, Carry, Grasp)],
          subgoals: achieve(hand_at_carry_pose(Hand, Carry, Grasp)),
          description: "Take the held entity to the carry pose beside the robot where the base stands now, on a planned path."
        }).

plans:plan(entity_retracted(_Entity, both),
    plan{ level: basic_manipulation,
          inputs: [entity-_, hand-both],
          subgoals: seq([]),
          description: "An entity held with both hands is carried where it was lifted to, above what stood beside it."
        }).

plans:plan(entity_dropped(Entity, Hand, Location),
    plan{ level: basic_manipulation,
          inputs: [entity-Entity, hand-Hand, location-Location],
          heuristics: [one_hand(Hand), drop_trajectory(Entity, Hand, Location, Above, Place, Grasp)],
          subgoals: monitor(not(touching(Hand)), entity_lost,
                            seq([ achieve(hand_at_pose(Hand, Above, Grasp)),
                                  achieve(hand_at_pose_via(Hand, Place, Grasp, [])) ])),
          description: "Bring the held entity down onto the location."
        }).

plans:plan(entity_dropped(Entity, both, Location),
    plan{ level: basic_manipulation,
          inputs: [entity-Entity, hand-both, location-Location],
          heuristics: [two_hand_drop(Entity, Location, LeftAbove, RightAbove, Left, Right, Grasps)],
          subgoals: seq([ achieve(hands_at_pose_straight(LeftAbove, RightAbove, Grasps)),
                          achieve(hands_at_pose_straight(Left, Right, Grasps)) ]),
          description: "Bring an entity held with both hands down onto the location."
        }).

plans:plan(entity_unhanded(Entity, Hand),
    plan{ level: basic_manipulation,
          inputs: [entity-Entity, hand-Hand],
          heuristics: [ one_hand(Hand),
                        opening_velocity(Hand, V),
                        release_opening(Entity, Opening),
                        retreat_positions(Hand, Entity, Retreats, Grasp) ],
          subgoals: seq([ achieve(hand_opened_to(Hand, Opening, V)),
                          tell(belief_released(Hand)),
                          try_each(member(Retreat, Retreats),
                                   achieve(hand_at_pose_via(Hand, Retreat, Grasp, []))),
                          achieve(arm_at_idle_pose(Hand)) ]),
          recover: [grip_failure],
          recovery: [ recovery(grip_failure, 2, retry(seq([]))) ],
          description: "Open the hand and withdraw it from the entity, the first way the arm reaches."
        }).

plans:plan(entity_unhanded(Entity, both),
    plan{ level: basic_manipulation,
          inputs: [entity-Entity, hand-both],
          heuristics: [ opening_velocity(left, V),
                        two_hand_retreat(Entity, Left, Right, Grasps) ],
          subgoals: seq([ par([ achieve(hand_not_gripping_with_end_vel(left, V)),
                                achieve(hand_not_gripping_with_end_vel(right, V)) ]),
                          tell(belief_released(both)),
                          achieve(hands_at_pose_straight(Left, Right, Grasps)),
                          achieve(arms_idle) ]),
          description: "Open both hands, draw them straight up off the handles, and withdraw them."
        }).

% Doors: grip the handle, move it along the hinge's arc, let go, withdraw.
plans:plan(articulation_at_pos(Part, Position),
    plan{ level: basic_manipulation,
          inputs: [part-Part, position-Position],
          heuristics: [door(Part), articulation_hand(Part, Hand)],
          subgoals: achieve(door_turned_by_handle(Part, Position, Hand)),
          recover: [container_stuck, grip_failure],
          % A stuck door: let go, take the arm back, and pull again; a handle the
          % fingers did not close on: the arm back, and the handle taken again. Either
          % way the door is looked at first (the hand may have pushed it), and the
          % handle is taken where it is seen now.
          recovery: [ recovery(container_stuck, 2,
                               retry(seq([ achieve(hand_not_gripping_with_end_vel(Hand, 0.05)),
                                           achieve(arm_at_idle_pose(Hand)),
                                           achieve(part_observed(Part, believed)) ]))),
                      recovery(grip_failure, 2,
                               retry(seq([ achieve(arm_at_idle_pose(Hand)),
                                           achieve(part_observed(Part, believed)) ]))) ],
          description: "Turn a door about its hinge by its handle."
        }).

plans:plan(door_turned_by_handle(Part, Position, Hand),
    plan{ level: basic_manipulation,
          inputs: [part-Part, position-Position, hand-Hand],
          heuristics: [ handle_grip(Part, Hand, Approach, Handle, Grasp),
                        handle_pregrasp_opening(Part, Opening),
                        opening_velocity(Hand, FingerVelocity),
                        articulation_path(Part, Position, Via, End),
                        handle_retreat(Part, End, Retreat),
                        closing_velocity(Part, V) ],
          subgoals: seq([ achieve(hand_opened_to(Hand, Opening, FingerVelocity)),
                          achieve(hand_at_pose(Hand, Approach, Grasp)),
                          achieve(hand_at_pose_via(Hand, Handle, Grasp, [])),
                          achieve(hand_gripping_with_end_vel(Hand, V, 0.0)),
                          achieve(hand_following_path(Hand, End, Grasp, Via, 0.5)),
                          achieve(gripper_opened(Hand)),
                          achieve(hand_at_pose_via(Hand, Retreat, Grasp, [])),
                          achieve(arm_at_idle_pose(Hand)),
                          achieve(part_observed(Part, Position)) ]),
          description: "Take the door's handle where the door is believed to be now, move it along the hinge's arc to Position, let go, and look at the door."
        }).

% Drawers: grip the handle and drive the base back to pull it out (the arm cannot pull
% that close to its own body); push it shut with the closed fingers of the other hand.
plans:plan(articulation_at_pos(Drawer, open),
    plan{ level: basic_manipulation,
          inputs: [part-Drawer, position-open],
          heuristics: [ drawer(Drawer),
                        articulation_hand(Drawer, Hand),
                        handle_grip(Drawer, Hand, Approach, Handle, Grasp),
                        drawer_pull_pose(Drawer, Hand, Pull),
                        handle_retreat(Drawer, Handle, Retreat0),
                        pulled(Drawer, Retreat0, Retreat),
                        closing_velocity(Drawer, V) ],
          subgoals: seq([ achieve(gripper_opened(Hand)),
                          achieve(hand_at_pose(Hand, Approach, Grasp)),
                          achieve(hand_at_pose_via(Hand, Handle, Grasp, [])),
                          achieve(hand_gripping_with_end_vel(Hand, V, 0.0)),
                          achieve(robot_at_pose_slowly(Pull, 0.1)),
                          achieve(gripper_opened(Hand)),
                          achieve(hand_at_pose_via(Hand, Retreat, Grasp, [])),
                          achieve(arm_at_idle_pose(Hand)),
                          achieve(part_observed(Drawer, open)) ]),
          recover: [container_stuck, grip_failure],
          % A stuck door or drawer: let go, take the arm back, and pull again.
          recovery: [ recovery(container_stuck, 2,
                               retry(seq([ achieve(hand_not_gripping_with_end_vel(Hand, 0.05)),
                                           achieve(arm_at_idle_pose(Hand)) ]))),
                      recovery(grip_failure, 2, retry(seq([achieve(arm_at_idle_pose(Hand))]))) ],
          description: "Pull a drawer open by its handle, stepping back with it."
        }).

plans:plan(articulation_at_pos(Drawer, closed),
    plan{ level: basic_manipulation,
          inputs: [part-Drawer, position-closed],
          heuristics: [ drawer(Drawer),
                        drawer_push(Drawer, Hand, Pose, Start, End, Grasp) ],
          subgoals: seq([ achieve(arm_at_idle_pose(Hand)),
                          achieve(robot_at_pose(Pose)),
                          achieve(gripper_closed(Hand)),
                          achieve(hand_at_pose(Hand, Start, Grasp)),
                          achieve(hand_following_path(Hand, End, Grasp, [], 0.5)),
                          achieve(hand_at_pose_via(Hand, Start, Grasp, [])),
                          achieve(arm_at_idle_pose(Hand)),
                          achieve(part_observed(Drawer, closed)) ]),
          recover: [container_stuck],
          recovery: [ recovery(container_stuck, 2,
                               retry(seq([ achieve(hand_not_gripping_with_end_vel(Hand, 0.05)),
                                           achieve(arm_at_idle_pose(Hand)) ]))) ],
          description: "Push a drawer shut with the closed fingers."
        }).

plans:plan(part_observed(Part, Expected),
    plan{ level: basic_manipulation,
          inputs: [part-Part, expected-Expected],
          heuristics: [ expected_opening(Part, Expected, Opening),
                        handle_position(Part, Opening, Handle),
                        perception_deadline(Deadline) ],
          subgoals: seq([ achieve(camera_looking_at(Handle)),
                          wait_for(>(time, Deadline)) ]),
          description: "Look at where a door's or drawer's handle should be (as believed, or open, or closed), so that the beliefs know how far it is open."
        }).

% Looking at a spot before deciding something about it (is it free?): the camera turns
% to it, then the plan waits for the percepts taken after it turned.
plans:plan(point_observed(Point),
    plan{ level: basic_manipulation,
          inputs: [point-Point],
          subgoals: seq([ achieve(camera_looking_at(Point)),
                          achieve(percepts_fresh) ]),
          description: "Look at a point and wait until what the camera sees there has reached the beliefs."
        }).

% A thing that slipped from a hand is looked for where it fell before anything else is
% decided (the designator may well find another that fits elsewhere): once believed on
% the floor it is driven around, and it is no longer clean. Fallen right in front of
% the base, it is hidden by the base: the robot backs off to see it.
plans:plan(drop_site_observed(Hand),
    plan{ level: basic_manipulation,
          inputs: [hand-Hand],
          heuristics: [drop_site_view(Hand, Point, Back)],
          subgoals: seq([ achieve(arms_idle),
                          achieve(robot_backed_off(Back)),
                          achieve(point_observed(Point)) ]),
          description: "Look at the floor or the surface below the hand that lost what it held, backing off first where the base would hide it."
        }).

plans:plan(percepts_fresh,
    plan{ level: basic_manipulation,
          heuristics: [perception_deadline(Deadline)],
          subgoals: wait_for(>(time, Deadline)),
          description: "Wait for the percepts of the camera's next frame."
        }).

plans:plan(grippers_dried,
    plan{ level: basic_manipulation,
          subgoals: for_each(empty_hand(Hand), achieve(gripper_dried(Hand))),
          description: "Dry the grippers of the hands that hold nothing (one that holds a thing cannot be dried)."
        }).

plans:plan(gripper_dried(Hand),
    plan{ level: basic_manipulation,
          inputs: [hand-Hand],
          subgoals: achieve(gripper_dry(Hand)),
          description: "Dry a wet, slippery gripper."
        }).

plans:holds(entity_gripped(Entity, Hand)) :-
    entity_in_hand(Entity, Hand).
plans:holds(arms_idle) :-
    forall(empty_hand(Hand), arm_idle(Hand)).
plans:holds(articulation_at_pos(Part, Position)) :-
    articulation_believed_at(Part, Position).
