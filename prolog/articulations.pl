:- module(articulations,
          [ handle_position/3,            % +Part, +Opening, -[X, Y, Z]
            handle_normal/3,              % +Part, +Opening, -[NX, NY]
            articulation_waypoints/3,     % +Part, +Target, -Points
            articulation_working_pose/3,  % +Part, +Target, -[X, Y, Yaw]
            articulation_target/3,        % +Part, +Target, -Opening
            articulation_opening/2,       % +Part, -Opening
            clear_of_open_doors/1,        % +[X, Y, Yaw]
            clear_of_door_opened/2        % +[X, Y, Yaw], +Door
          ]).
:- use_module(library(lists), [numlist/3]).
:- use_module(library(apply), [maplist/3]).
:- use_module(semantic_map, [furniture/2, furniture_pose/2, furniture_size/2, hinge/2,
                             door_of/2, articulation/3, furniture_world/5,
                             container_region/4]).
:- use_module(beliefs, [part_state/3]).

/** <module> Geometry of doors and drawers: handles, paths, where to stand

A door of a cupboard turns about a vertical hinge at one front edge; its handle is a
vertical bar near the other edge, 1.0 m above the floor. A drawer slides out of the
front of the worktop; its handle is in the middle of its front. Openings are angles
(rad) for doors and distances (m) for drawers; `open` and `closed` are targets.

    ?- articulation_waypoints(cupboard_door, open, Points).
*/

handle_height(1.0).
handle_standoff(0.07).          % door thickness and handle posts
handle_inset(0.06).             % handle from the door's free edge
door_open_angle(1.4).
drawer_open_distance(0.30).
door_clearance(0.38).           % the simulator's footprint with the idle arms' overhang
                                % (FOOTPRINT + ARM_OVERHANG, python/sim/navigation.py)
path_step_angle(0.175).
path_step_distance(0.05).

%!  articulation_target(+Part, +Target, -Opening) is det.
%
%   The opening (angle or distance) that Target (open, closed) means for Part.

articulation_target(Part, open, Opening) :-
    (   articulation(Part, revolute, _) -> door_open_angle(Opening)
    ;   drawer_open_distance(Opening)
    ).
articulation_target(_, closed, 0.0).

%!  articulation_opening(+Part, -Opening) is det.
%
%   The believed opening of Part, from its last percept (closed when never seen).

articulation_opening(Part, Opening) :-
    (   articulation(Part, revolute, _), part_state(Part, angle, A), number(A)
    ->  Opening = A
    ;   part_state(Part, opening, D), number(D)
    ->  Opening = D
    ;   Opening = 0.0
    ).

%   door_geometry(+Door, -Container, -Sign, -HingeU, -HingeV, -Radius)
door_geometry(Door, Container, Sign, HU, HV, Radius) :-
    door_of(Door, Container),
    hinge(Door, Side),
    memberchk(Side, [left, right]),
    furniture_size(Container, [D, W|_]),
    (   Side == right -> Sign = 1.0 ; Sign = -1.0 ),
    handle_inset(Inset),
    HU is D/2,
    HV is Sign*W/2,
    Radius is W - Inset.

%!  handle_position(+Part, +Opening, -Position) is det.
%
%   Where the handle of Part is when Part is opened by Opening.

handle_position(Part, Opening, [X, Y, Z]) :-
    handle_height(Z0),
    (   door_geometry(Part, Container, Sign, HU, HV, R)
    ->  handle_standoff(A),
        U is HU + A*cos(Opening) + R*sin(Opening),
        V is HV + Sign*(A*sin(Opening) - R*cos(Opening)),
        furniture_world(Container, U, V, X, Y),
        Z = Z0
    ;   drawer_handle(Part, Opening, X, Y, Z)
    ).

drawer_handle(Drawer, Opening, X, Y, Z) :-
    furniture(Drawer, drawer),
    furniture_size(Drawer, [D|_]),
    handle_standoff(A),
    U is D/2 + A + Opening,
    furniture_world(Drawer, U, 0.0, X, Y),
    drawer_height(Drawer, Z).

drawer_height(Drawer, Z) :-
    container_region(Drawer, 0, Bottom, Top),
    Z is (Bottom + Top)/2.

%!  handle_normal(+Part, +Opening, -Normal) is det.
%
%   The outward normal of the face that carries the handle, in the floor plane.

handle_normal(Part, Opening, [NX, NY]) :-
    (   door_geometry(Part, Container, Sign, _, _, _)
    ->  furniture_pose(Container, [_, _, Yaw])
    ;   furniture_pose(Part, [_, _, Yaw]), Sign = 0.0
    ),
    A is Yaw + Sign*Opening,
    NX is cos(A),
    NY is sin(A).

%!  articulation_waypoints(+Part, +Target, -Points) is det.
%
%   The handle's positions and the hand's yaw ([X, Y, Z, Yaw]) from the believed opening
%   to the Target opening, in steps small enough for the hand to follow the hinge's arc.

articulation_waypoints(Part, Target, Points) :-
    articulation_opening(Part, From),
    articulation_target(Part, Target, To),
    (   articulation(Part, revolute, _) -> path_step_angle(Step) ; path_step_distance(Step) ),
    N is max(1, ceiling(abs(To - From)/Step)),
    numlist(1, N, Is),
    maplist(waypoint(Part, From, To, N), Is, Points).

%   A waypoint is [X, Y, Z, Yaw]: the handle's position, and the hand's yaw, which stays
%   the yaw it gripped the closed door with (the held handle turns freely in the hand).
waypoint(Part, From, To, N, I, [X, Y, Z, Yaw]) :-
    Opening is From + (To - From)*I/N,
    handle_position(Part, Opening, [X, Y, Z]),
    handle_normal(Part, 0.0, [NX, NY]),
    Yaw is atan2(-NY, -NX).

%!  articulation_working_pose(+Part, +Target, -Pose) is det.
%
%   Where to stand to move Part to Target: outside the swing of a door, on the side of
%   its handle; in front of a drawer with room for it to slide out, or, to push it
%   shut, in front of its middle.  To close a door believed open wider than the opening
%   plan turns it (a sticky door pulled again, a door swung on as the hand let go), the
%   pose moves with the handle, where it keeps clear of the door as it stands: even a
%   door 1 to 4 degrees wider put its handle at the edge of the arm's reach, and the
%   fingers, stopping short, closed on the bar instead of around it.

articulation_working_pose(Part, Target, [X, Y, Yaw]) :-
    door_geometry(Part, Container, Sign, HU, HV, R), !,
    furniture_pose(Container, [_, _, FYaw]),
    U is HU + R + 0.19,
    V is HV - Sign*(R + 0.31),
    furniture_world(Container, U, V, X0, Y0),
    Yaw is FYaw + pi,
    door_open_angle(Usual),
    articulation_opening(Part, Opening),
    (   Target == closed,
        Opening > Usual + 0.01,
        handle_position(Part, Usual, [UX, UY, _]),
        handle_position(Part, Opening, [OX, OY, _]),
        X1 is X0 + OX - UX,
        Y1 is Y0 + OY - UY,
        clear_of_door_at([X1, Y1], Part, Opening)
    ->  X = X1, Y = Y1
    ;   X = X0, Y = Y0
    ).
articulation_working_pose(Part, closed, [X, Y, Yaw]) :-
    furniture(Part, drawer), !,
    furniture_size(Part, [D|_]),
    furniture_pose(Part, [_, _, FYaw]),
    articulation_opening(Part, Opening),
    U is D/2 + 0.023 + Opening + 0.407,
    furniture_world(Part, U, 0.0, X, Y),
    Yaw is FYaw + pi.
articulation_working_pose(Part, _Target, [X, Y, Yaw]) :-
    furniture(Part, drawer),
    furniture_size(Part, [D|_]),
    furniture_pose(Part, [_, _, FYaw]),
    U is D/2 + 0.63,
    furniture_world(Part, U, -0.22, X, Y),
    Yaw is FYaw + pi.

%!  clear_of_open_doors(+Pose) is semidet.
%
%   A base at Pose keeps clear of every door believed open, as the door stands now.

clear_of_open_doors(Pose) :-
    forall(( door_geometry(Door, _, _, _, _, _),
             part_state(Door, state, open) ),
           ( articulation_opening(Door, Opening),
             clear_of_door_at(Pose, Door, Opening) )).

%!  clear_of_door_opened(+Pose, +Door) is semidet.
%
%   A base at Pose keeps clear of Door once it is opened (to the angle the opening plan
%   turns it to), for a standing pose chosen before the door is opened.

clear_of_door_opened(Pose, Door) :-
    door_open_angle(Angle),
    clear_of_door_at(Pose, Door, Angle).

clear_of_door_at([X, Y|_], Door, Opening) :-
    door_geometry(Door, Container, _, HU, HV, _),
    furniture_world(Container, HU, HV, HX, HY),
    handle_position(Door, Opening, [EX, EY, _]),
    segment_distance([X, Y], [HX, HY], [EX, EY], D),
    door_clearance(C),
    D > C.

segment_distance([PX, PY], [AX, AY], [BX, BY], D) :-
    DX is BX - AX, DY is BY - AY,
    L2 is DX*DX + DY*DY,
    T is max(0.0, min(1.0, ((PX - AX)*DX + (PY - AY)*DY) / max(L2, 1.0e-9))),
    CX is AX + T*DX, CY is AY + T*DY,
    D is sqrt((PX - CX)**2 + (PY - CY)**2).
