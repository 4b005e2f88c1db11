:- module(robot_interface,
          [ basic_goal/5,               % ?Name, ?Parameters, ?Channel, ?Figure8Class, ?Description
            basic_goal/2                % ?Name, ?Parameters
          ]).

/** <module> The basic goals of the robot interface: the one table of what the body does

The basic goals that plans perform (`perform(Name, Params)`) and the simulator's robot
(python/sim/robot.py) runs, each with

  - its parameters, the names of the keys of its parameter dict;
  - the channel it occupies while it runs: `base`, `camera`, `arm` (the arm its `arm`
    parameter names, both arms for `both`), `both_arms`, or `hand` (the hand its `hand`
    parameter names).  A new base or camera goal preempts the running one; a busy arm
    or hand refuses a new goal;
  - the class of the paper's Figure 8 it counts for: `navigation`, `turning` (counted
    from the base's turns on the spot, whichever goal made them), `arm` (the row of each
    arm its channel occupies) or `none`.

plan_check/0 refuses a plan that performs a goal not in the table.  The Python executive
reads the table through the bridge when it starts (`executive_basic_goals/1`): it builds
the rows of the execution statistics from the class column, and refuses to run with a
simulator whose robot does not run every goal of the table with the same parameters and
channel.  Adding a parameter is one change here plus the controller that reads it.

    ?- basic_goal(gripper, Params, Channel, _, _).
    Params = [hand, position, velocity, end_velocity],
    Channel = hand.
*/

%!  basic_goal(?Name, ?Parameters, ?Channel, ?Figure8Class, ?Description) is nondet.
%
%   Name is a basic goal of the robot interface that takes the parameters Parameters
%   (a list of atoms), occupies Channel and counts for Figure8Class; Description says
%   what it does, as text.  In the order of the rows of Figure 8.

basic_goal(base_navigate, [x, y, yaw, waypoints, max_vel, end_vel, avoid], base, navigation,
           "Drive the base to a pose, along a planned path round the furniture and the things to avoid.").
basic_goal(base_turn, [angle, max_vel], base, turning,
           "Turn the base on the spot to an absolute yaw.").
basic_goal(arm_joints, [arm, angles, max_vel, planned], arm, arm,
           "Move an arm to joint angles, straight in joint space or along a planned path.").
basic_goal(arm_pose, [arm, position, grasp, yaw, via, planned, max_vel], arm, arm,
           "Move a hand to a position and grasp orientation, through via points or along a planned path.").
basic_goal(arms_pose, [left, right], both_arms, arm,
           "Move both hands together, each as arm_pose does (a thing held in both hands).").
basic_goal(wrist_turn, [arm, angle, by, joint, max_vel], arm, arm,
           "Turn the wrist of an arm (or of both together) to an angle or by an angle.").
basic_goal(gripper, [hand, position, velocity, end_velocity], hand, none,
           "Open or close a gripper to an opening; closing on a thing holds it.").
basic_goal(gripper_dry, [hand], hand, none,
           "Dry a wet gripper (it holds nothing).").
basic_goal(camera, [pan, tilt, zoom], camera, none,
           "Point and zoom the camera.").

%!  basic_goal(?Name, ?Parameters) is nondet.
%
%   Name is in the table of basic_goal/5 with Parameters.

basic_goal(Name, Parameters) :-
    basic_goal(Name, Parameters, _, _, _).
