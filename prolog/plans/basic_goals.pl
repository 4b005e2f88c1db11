:- module(basic_goals, []).

/** <module> Plans of the basic goal layer: one basic goal of the robot interface each

These wrap the robot interface of python/sim (the paper's Player layer): the base, the
arms, the grippers and the camera. Each names the goal by the state it reaches, so
achieve/1 skips it when that state already holds.

    ?- goal_plan(robot_at_pose([1.0, 2.0, 0.0]), P).
*/

:- multifile plans:plan/2, plans:holds/1.
:- use_module('../heuristics', [arm_idle/1, robot_near_pose/1]).

plans:plan(robot_at_pose([X, Y, Yaw]),
    plan{ level: basic_goal,
          inputs: [pose-[X, Y, Yaw]],
          heuristics: [floor_obstacles([X, Y], Avoid)],
          subgoals: perform(base_navigate, _{x: X, y: Y, yaw: Yaw, avoid: Avoid}),
          recover: [navigation_blocked],
          % The base ran into something its floor plan did not show (an arm in the way
          % of a door, an obstacle put down): back off a little and plan the drive again.
          recovery: [ recovery(navigation_blocked, 1, retry(seq([achieve(robot_backed_off(0.15))]))) ],
          description: "Drive the base to a pose on a collision-free path."
        }).

plans:plan(robot_at_pose_with_end_vel([X, Y, Yaw], Velocity),
    plan{ level: basic_goal,
          inputs: [pose-[X, Y, Yaw], end_velocity-Velocity],
          heuristics: [floor_obstacles([X, Y], Avoid)],
          subgoals: perform(base_navigate, _{x: X, y: Y, yaw: Yaw, end_vel: Velocity, avoid: Avoid}),
          description: "Drive the base to a pose and arrive still moving, so that a reach can start before the base stops."
        }).

plans:plan(robot_at_pose_slowly([X, Y, Yaw], MaxVelocity),
    plan{ level: basic_goal,
          inputs: [pose-[X, Y, Yaw], max_velocity-MaxVelocity],
          heuristics: [floor_obstacles([X, Y], Avoid)],
          subgoals: perform(base_navigate, _{x: X, y: Y, yaw: Yaw, max_vel: MaxVelocity, avoid: Avoid}),
          description: "Drive the base slowly, as when it pulls a drawer open with a hand on its handle."
        }).

plans:plan(robot_backed_off(Distance),
    plan{ level: basic_goal,
          inputs: [distance-Distance],
          heuristics: [backed_off_pose(Distance, [X, Y, Yaw])],
          subgoals: perform(base_navigate, _{x: X, y: Y, yaw: Yaw, max_vel: 0.2}),
          description: "Back the base off a little, straight away from what it faces, to get clear of what it ran into."
        }).

plans:plan(robot_turned(Angle),
    plan{ level: basic_goal,
          inputs: [angle-Angle],
          subgoals: perform(base_turn, _{angle: Angle}),
          description: "Turn the base on the spot to an angle."
        }).

% A grasp is top or side, or grasp(Type, Yaw) with the yaw across which the fingers
% close (python/sim/README.md).
plans:plan(hand_at_pose(Hand, Position, Grasp),
    plan{ level: basic_goal,
          inputs: [hand-Hand, position-Position, grasp-Grasp],
          heuristics: [grasp_parts(Grasp, Type, Yaw)],
          subgoals: perform(arm_pose, _{arm: Hand, position: Position, grasp: Type, yaw: Yaw,
                                        planned: @(true)}),
          recover: [location_unreachable],
          % The planner samples: a second search from the same start often succeeds.
          recovery: [ recovery(location_unreachable, 2, retry(seq([]))) ],
          description: "Move one end effector to a position on a planned collision-free trajectory."
        }).

plans:plan(hand_at_pose_via(Hand, Position, Grasp, Via),
    plan{ level: basic_goal,
          inputs: [hand-Hand, position-Position, grasp-Grasp, via-Via],
          heuristics: [grasp_parts(Grasp, Type, Yaw)],
          subgoals: perform(arm_pose, _{arm: Hand, position: Position, grasp: Type, yaw: Yaw,
                                        via: Via, planned: @(false)}),
          description: "Move one end effector in straight lines through trajectory points to a position."
        }).

plans:plan(hand_following_path(Hand, Position, Grasp, Via, MaxVelocity),
    plan{ level: basic_goal,
          inputs: [hand-Hand, position-Position, grasp-Grasp, via-Via, max_velocity-MaxVelocity],
          heuristics: [grasp_parts(Grasp, Type, Yaw)],
          subgoals: perform(arm_pose, _{arm: Hand, position: Position, grasp: Type, yaw: Yaw,
                                        via: Via, planned: @(false), max_vel: MaxVelocity}),
          description: "Move one end effector slowly along trajectory points, as a door's handle along its arc."
        }).

plans:plan(hands_at_pose(Left, Right, Grasps),
    plan{ level: basic_goal,
          inputs: [left-Left, right-Right, grasps-Grasps],
          heuristics: [arm_targets(Left, Right, Grasps, true, LeftTarget, RightTarget)],
          subgoals: perform(arms_pose, _{left: LeftTarget, right: RightTarget}),
          description: "Move both end effectors together on planned paths."
        }).

plans:plan(hands_at_pose_straight(Left, Right, Grasps),
    plan{ level: basic_goal,
          inputs: [left-Left, right-Right, grasps-Grasps],
          heuristics: [arm_targets(Left, Right, Grasps, false, LeftTarget, RightTarget)],
          subgoals: perform(arms_pose, _{left: LeftTarget, right: RightTarget}),
          description: "Move both end effectors together in straight lines, keeping what they hold in shape."
        }).

plans:plan(hand_gripping_with_end_vel(Hand, Velocity, EndVelocity),
    plan{ level: basic_goal,
          inputs: [hand-Hand, velocity-Velocity, end_velocity-EndVelocity],
          subgoals: perform(gripper, _{hand: Hand, position: 0.0, velocity: Velocity,
                                       end_velocity: EndVelocity}),
          description: "Close the fingers until they stall on what is between them."
        }).

plans:plan(hand_not_gripping_with_end_vel(Hand, Velocity),
    plan{ level: basic_goal,
          inputs: [hand-Hand, velocity-Velocity],
          subgoals: perform(gripper, _{hand: Hand, position: 0.09, velocity: Velocity}),
          description: "Open the fingers."
        }).

plans:plan(hand_opened_to(Hand, Opening, Velocity),
    plan{ level: basic_goal,
          inputs: [hand-Hand, opening-Opening, velocity-Velocity],
          subgoals: perform(gripper, _{hand: Hand, position: Opening, velocity: Velocity}),
          description: "Open the fingers to a given opening, as to let go of what they hold."
        }).

plans:plan(arm_wrist_turned(Hand, Angle),
    plan{ level: basic_goal,
          inputs: [hand-Hand, angle-Angle],
          subgoals: perform(wrist_turn, _{arm: Hand, angle: Angle}),
          description: "Turn the wrist of one arm."
        }).

plans:plan(arm_wrist_turned_by(Hand, Joint, Turn),
    plan{ level: basic_goal,
          inputs: [hand-Hand, joint-Joint, turn-Turn],
          subgoals: perform(wrist_turn, _{arm: Hand, joint: Joint, by: Turn}),
          description: "Turn a wrist joint (roll or pitch) of one arm, or of both together, by an angle from where it is."
        }).

plans:plan(arm_at_idle_pose(Hand),
    plan{ level: basic_goal,
          inputs: [hand-Hand],
          subgoals: perform(arm_joints, _{arm: Hand, angles: idle, planned: @(true)}),
          recover: [location_unreachable],
          recovery: [ recovery(location_unreachable, 2, retry(seq([]))) ],
          description: "Move one arm to its idle pose, safe for driving."
        }).

plans:plan(camera_pointed(Pan, Tilt, Zoom),
    plan{ level: basic_goal,
          inputs: [pan-Pan, tilt-Tilt, zoom-Zoom],
          subgoals: perform(camera, _{pan: Pan, tilt: Tilt, zoom: Zoom}),
          description: "Point the camera."
        }).

plans:plan(camera_looking_at(Point),
    plan{ level: basic_goal,
          inputs: [point-Point],
          heuristics: [camera_angles_towards(Point, Pan, Tilt)],
          subgoals: perform(camera, _{pan: Pan, tilt: Tilt, zoom: 1.0}),
          description: "Point the camera at a point, from where the robot stands."
        }).

plans:plan(gripper_dry(Hand),
    plan{ level: basic_goal,
          inputs: [hand-Hand],
          subgoals: perform(gripper_dry, _{hand: Hand}),
          description: "Wipe the fingers of one gripper dry."
        }).

plans:holds(robot_at_pose(Pose)) :-
    robot_near_pose(Pose).
plans:holds(arm_at_idle_pose(Hand)) :-
    arm_idle(Hand).
