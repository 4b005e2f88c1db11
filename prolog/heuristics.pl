:- module(heuristics, []).
:- reexport(heuristics/core,
            [ robot_parameter/2,          % ?Name, ?Value
              robot_near_pose/1,          % +Pose
              empty_hand/1,               % ?Hand
              arm_idle/1,                 % +Hand
              carry_speed/2,              % +Hand, -Speed
              backed_off_pose/2,          % +Distance, -Pose
              opening_velocity/2,         % +Hand, -Velocity
              closing_velocity/2,         % +Entity, -Velocity
              gripping_end_velocity/2,    % +Entity, -Velocity
              one_hand/1,                 % +Hand
              grasp_parts/3,              % +Grasp, -Type, -Yaw
              arm_targets/6,              % +Left, +Right, +Grasps, +Planned, -LeftTarget, -RightTarget
              designator_id/2,            % +DesignatorOrId, -Id
              designator_has_reference/1, % +Entity
              entity_match_within_reach/1, % +Entity
              entity_object/2,            % +Entity, -Object
              entity_in_hand/2,           % +Entity, ?Hand
              entity_container/2,         % +Entity, -Container
              container_open_or_none/1,   % +Container
              container_closed_or_none/1, % +Container
              container_part/2,           % ?Container, ?Part
              articulation_believed_at/2, % +Part, +Position
              gripping_hand/2,            % +Entity, ?Hand
              chosen_hand/3               % +Entity, +Requested, -Hand
            ]).
:- reexport(heuristics/memory,
            [ closing_deferred/1          % ?Container
            ]).
:- reexport(heuristics/standing_poses,
            [ carry_hand/3,               % +Entity, +Location, -Hand
              grip_standing_pose/3,       % +Entity, +Hand, -Pose
              put_down_place/5            % +Location, +Entity, +Hand, -Point, -Pose
            ]).
:- reexport(heuristics/locations,
            [ entity_at_location/2,       % +Entity, +Location
              location_litter/3,          % +Location, +Entity, -Thing
              parking_spot/4,             % +Location, +Entity, -Hand, -Spot
              litter_destination/2,       % +Thing, -Destination
              location_free/2             % +Point, +Entity
            ]).
:- reexport(heuristics/grasping,
            [ grip_trajectory/6,          % +Entity, +Hand, -Entry, -Approach, -Grip, -Grasp
              two_hand_grip/6,            % +Entity, -LeftApproach, -RightApproach, -LeftGrip, -RightGrip, -Grasps
              lift_position/4,            % +Entity, +Hand, -Position, -Grasp
              two_hand_lift/3,            % +Entity, -Path, -Grasps
              retract_points/5,           % +Entity, +Hand, -Out, -Carry, -Grasp
              carry_point/4,              % +Entity, +Hand, -Carry, -Grasp
              carry_point_wide/3,         % +Hand, +Carry, -Wide
              withdraw_distance/3,        % +Hand, +Out, -Distance
              raised_point/3,             % +Hand, +Rise, -Point
              two_hand_retreat/4,         % +Entity, -Left, -Right, -Grasps
              drop_site_view/3,           % +Hand, -Point, -Back
              drop_trajectory/6,          % +Entity, +Hand, +Point, -Approach, -Put, -Grasp
              two_hand_drop/7,            % +Entity, +Point, -LeftApproach, -RightApproach, -Left, -Right, -Grasps
              retreat_positions/4,        % +Hand, +Entity, -Positions, -Grasp
              release_opening/2,          % +Entity, -Opening
              grip_opening/2              % +Entity, -Opening
            ]).
:- reexport(heuristics/articulated).        % all it exports: plans name each of them
:- reexport(articulations,
            [ handle_position/3           % +Part, +Opening, -Position
            ]).
:- reexport(heuristics/searching,
            [ search_place/2,             % +Entity, -Place
              view_pose/3,                % +Place, -Pose, -Tilt
              view_pans/2,                % +Place, -Pans
              view_pans/3,                % +Place, +Pose, -Pans
              camera_angles_towards/3     % +Point, -Pan, -Tilt
            ]).
:- reexport(heuristics/table_setting,
            [ cover_item/3,               % +Persons, -Person, -Type
              cover_designators/5,        % +Person, +Type, -Strict, -Lenient, -Location
              cover_item_placed/2         % +Person, +Type
            ]).
:- reexport(heuristics/cooking).           % all it exports: plans name each of them
:- reexport(heuristics/navigation,
            [ floor_obstacles/2           % +[X, Y], -Rectangles
            ]).

/** <module> Heuristics: the parameters that plans abstract from

The heuristic slot of a plan names goals of this module; they bind the plan's free
parameters (hand, standing pose, grip pose, trajectory, closing velocity, ...) from
the robot's beliefs, the semantic map and the designators, when the plan is expanded.
A heuristic that cannot supply a value throws the plan failure that says why, for
instance plan_failure(hand_unavailable, Context).

This module is the facade: its export list is what plans may name (in their heuristics
slot, in for_each/2 and try_each/2, in believed/1 conditions and in their holds/1
clauses), and plan_check/0 refuses a plan that names anything else.  The heuristics
themselves are in modules of their own under heuristics/, each with its export list:

    * heuristics/core.pl: the robot's parameters and state, designator ids, entities
      and containers, the choice of hand, furniture geometry
    * heuristics/memory.pl: what a run remembers (designators made, grips, containers
      left open, rejected standing poses), reset by the executive
    * heuristics/standing_poses.pl: where the base stands to grip, put down and carry
    * heuristics/locations.pl: the spot for a thing at a location, and its litter
    * heuristics/grasping.pl: gripping, lifting, retracting, putting down, letting go
    * heuristics/articulated.pl: opening and closing doors and drawers
    * heuristics/searching.pl: where to look and from where
    * heuristics/table_setting.pl: the items of a cover
    * heuristics/cooking.pl: switches, water, stirring, pouring
    * heuristics/navigation.pl: the loose things the base drives around

    ?- heuristics:view_pose(cupboard, Pose, Tilt).
*/
