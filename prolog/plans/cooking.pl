:- module(cooking, []).

/** <module> Higher-level manipulation for cooking: devices, water, stirring, pouring

Switch a device on or off by pressing its switch, fill a container with tap water,
stir the content of a container, and transfill the content of one container into
another by tilting it. Each checks its result in the robot's beliefs, which come from
what the camera sees (the device's state, a container's fill level and content).

    ?- plan_slot(container_filled, subgoals, S).
*/

:- multifile plans:plan/2, plans:holds/1.
:- use_module('../heuristics', [container_full/1, designator_id/2, device_state/2]).

plans:plan(device_switched(Device, State),
    plan{ level: higher_level,
          inputs: [device-Device, state-State],
          heuristics: [ switch_hand(Device, Hand),
                        switch_press(Device, Hand, Pose, Above, Pressed) ],
          prepare: [arms_idle],
          subgoals: seq([ achieve(robot_at_pose(Pose)),
                          achieve(gripper_closed(Hand)),
                          achieve(hand_at_pose(Hand, Above, top)),
                          achieve(hand_at_pose_via(Hand, Pressed, top, [])),
                          achieve(hand_at_pose_via(Hand, Above, top, [])),
                          achieve(arm_at_idle_pose(Hand)),
                          achieve(camera_looking_at(Pressed)),
                          wait_for(believed(device_state(Device, State)), 2.0, location_unreachable) ]),
          recover: [location_unreachable],
          % the press did not take (the finger slid off the switch): press again
          recovery: [ recovery(location_unreachable, 1, retry(seq([]))) ],
          description: "Switch a device on or off by pressing its switch, and see that it is."
        }).

plans:plan(container_filled(Container0),
    plan{ level: higher_level,
          inputs: [container-Container0],
          heuristics: [ designator_id(Container0, Container),
                        under_tap_location(Container, Location),
                        fill_timeout(Container, Timeout) ],
          subgoals: seq([ achieve(entity_placed_at_location(Container, Location)),
                          achieve(device_switched(tap, on)),
                          wait_for(believed(container_full(Container)), Timeout, location_unreachable),
                          achieve(device_switched(tap, off)) ]),
          description: "Fill a container with tap water: put it under the tap, open the tap, wait until it is full enough, close the tap."
        }).

plans:plan(content_stirred(Container0, Condition),
    plan{ level: higher_level,
          inputs: [container-Container0, until-Condition],
          heuristics: [ designator_id(Container0, Container),
                        stirring_tool(Tool) ],
          subgoals: seq([ achieve(entity_perceived(Tool)),
                          achieve(entity_picked_up(Tool, any)),
                          achieve(content_stirred_with(Container, Tool, Condition)) ]),
          description: "Stir the content of a container with a wooden spoon until a condition holds (the water boils, the pasta is cooked)."
        }).

plans:plan(content_stirred_with(Container, Tool, Condition),
    plan{ level: higher_level,
          inputs: [container-Container, tool-Tool, until-Condition],
          heuristics: [ holding_hand(Tool, Hand),
                        stirring_circle(Container, Hand, Pose, Look, Above, Circle, Asides) ],
          subgoals: seq([ achieve(robot_at_pose(Pose)),
                          achieve(camera_looking_at(Look)),
                          achieve(hand_at_pose(Hand, Above, top)),
                          pursue([ wait_for(believed(Condition)),
                                   loop(seq([ achieve(hand_at_pose_via(Hand, Above, top, Circle)),
                                              try_in_order([ try_each(member(Aside, Asides),
                                                                      achieve(hand_at_pose_via(Hand, Aside, top, []))),
                                                             seq([]) ]),
                                              try_in_order([perceive(Container), seq([])]),
                                              achieve(hand_at_pose_via(Hand, Above, top, [])) ])) ]),
                          achieve(hand_at_pose(Hand, Above, top)),
                          achieve(entity_retracted(Tool, Hand)) ]),
          description: "Stand at the container and stir with the tool in hand, round and round, until the condition holds; after each round the arm is drawn aside in a straight line, high above the rim, and the robot looks in (the arm hides the container while it stirs); then the tool is carried beside the robot."
        }).

plans:plan(content_transfilled(From0, To0),
    plan{ level: higher_level,
          inputs: [from-From0, to-To0],
          heuristics: [ designator_id(From0, From),
                        designator_id(To0, To) ],
          subgoals: seq([ achieve(entity_perceived(From)),
                          achieve(entity_perceived(To)),
                          achieve(entity_picked_up(From, any)),
                          achieve(content_poured(From, To)) ]),
          description: "Pour the content of one container into another."
        }).

plans:plan(content_poured(From, To),
    plan{ level: higher_level,
          inputs: [from-From, to-To],
          heuristics: [ holding_hand(From, Hand),
                        one_hand(Hand),
                        pouring_pose(From, To, Hand, Pose, Above, Turn),
                        pouring_approach(Pose, Above, Near),
                        Back is -Turn ],
          subgoals: seq([ achieve(robot_at_pose(Pose)),
                          achieve(hand_at_pose_via(Hand, Above, side, [Near])),
                          achieve(camera_looking_at(Above)),
                          achieve(wrist_turned_by(Hand, roll, Turn)),
                          wait_for(believed(container_empty(From)), 10.0, location_unreachable),
                          achieve(wrist_turned_by(Hand, roll, Back)),
                          achieve(entity_retracted(From, Hand)) ]),
          description: "Pour the content of a held container into another one: bring it up and over in straight lines (upright: a planned path may tip it), hold it beside the other's middle, watch it, tip it over until it is seen empty, set it upright, and draw it back beside the robot (a base that drives off with the arm over the other container sweeps it along)."
        }).

plans:plan(content_poured(From, To),
    plan{ level: higher_level,
          inputs: [from-From, to-To],
          heuristics: [ holding_hand(From, both),
                        two_hand_pouring_pose(From, To, Pose) ],
          subgoals: seq([ achieve(robot_at_pose(Pose)),
                          achieve(content_tipped_into(From, To)) ]),
          description: "Pour the content of a container held in both hands into another one: stand where the container, as the hands hold it, comes just short of the other's middle, and tip it over."
        }).

plans:plan(content_tipped_into(From, To),
    plan{ level: higher_level,
          inputs: [from-From, to-To],
          heuristics: [ two_hand_pouring_hands(From, To, Left, Right, Grasps, Look, Tilt),
                        Back is -Tilt ],
          subgoals: seq([ achieve(hands_at_pose_straight(Left, Right, Grasps)),
                          achieve(camera_looking_at(Look)),
                          achieve(wrist_turned_by(both, pitch, Tilt)),
                          wait_for(believed(container_empty(From)), 15.0, location_unreachable),
                          achieve(wrist_turned_by(both, pitch, Back)) ]),
          description: "Hold a container held in both hands just short of another's middle, tip it forward with both wrists until it is seen empty, tip it back."
        }).

plans:holds(device_switched(Device, State)) :-
    device_state(Device, State).
plans:holds(container_filled(Container0)) :-
    designator_id(Container0, Container),
    container_full(Container).
