:- module(map_places,
          [ furniture_local/5,          % +Name, +X, +Y, -U, -V
            furniture_world/5,          % +Name, +U, +V, -X, -Y
            place_at/2,                 % +[X, Y, Z], -Place
            standing_pose/2             % +Target, -[X, Y, Yaw]
          ]).
:- use_module(library(error), [must_be/2, existence_error/2]).
:- use_module(library(lists), [member/2]).
:- use_module('../ontology', [subclass_of/2]).
:- use_module(frames, [rotate/5]).
:- use_module(facts, [room_size/1, furniture/2, furniture_pose/2, furniture_size/2,
                      part_of/2, articulation/3, supporting_surface/3,
                      container_region/4]).

/** <module> Map places: where a point is, and where the robot can stand

Frames of furniture (origin at the centre of its footprint, +U out of its front), the
place of a point (in a container, on a surface, on the floor) and the poses from which
the robot's base can work at furniture or at a point.

    ?- place_at([4.3, 3.7, 0.95], Place).
    Place = in(cupboard).
*/

% Distance from a furniture edge to the robot's base centre when standing there.
standing_distance(0.35).
% Clearance the robot's base needs from walls and furniture (its radius and a margin).
base_clearance(0.28).

%!  furniture_local(+Name, +X, +Y, -U, -V) is det.
%!  furniture_world(+Name, +U, +V, -X, -Y) is det.
%
%   Convert between the world frame and Name's own frame (origin at the centre of its
%   footprint, +U out of its front).
%
%   @error existence_error(furniture, Name) if Name is not in the map.

furniture_local(Name, X, Y, U, V) :-
    must_be_furniture(Name, [FX, FY, Yaw]),
    NYaw is -Yaw,
    DX is X - FX,
    DY is Y - FY,
    rotate(DX, DY, NYaw, U, V).
:- det(furniture_local/5).

furniture_world(Name, U, V, X, Y) :-
    must_be_furniture(Name, [FX, FY, Yaw]),
    rotate(U, V, Yaw, DX, DY),
    X is FX + DX,
    Y is FY + DY.
:- det(furniture_world/5).

must_be_furniture(Name, Pose) :-
    must_be(atom, Name),
    (   furniture_pose(Name, Pose)
    ->  true
    ;   existence_error(furniture, Name)
    ).

%!  place_at(+Point, -Place) is semidet.
%
%   Place is where a thing at `Point = [X, Y, Z]` is: `in(Container)` (inside a
%   cupboard, drawer, dishwasher or the sink, open drawers included) or `on(Surface)`
%   (the most specific surface: the hot plate rather than the worktop), or
%   `on(floor)`.  Fails for a point in the air away from every surface.

place_at([X, Y, Z], Place) :-
    (   inside_container(X, Y, Z, Container)
    ->  Place = in(Container)
    ;   on_surface(X, Y, Z, Surface)
    ->  Place = on(Surface)
    ;   Z < 0.15
    ->  Place = on(floor)
    ).

inside_container(X, Y, Z, Container) :-
    container_regions(Regions),
    member(region(Container, Bottom, Top, Ext), Regions),
    Z >= Bottom - 0.03,
    Z < Top,
    furniture_local(Container, X, Y, U, V),
    furniture_size(Container, [D, W, _]),
    U >= -D/2, U =< D/2 + Ext,
    abs(V) =< W/2,
    !.

% Each level of each container, parts before the furniture they belong to (so that the
% drawer wins over the worktop), with how far the container pulls out.  Tabled: a
% percept asks for the place of its point, and the map changes only when reloaded.
:- table container_regions/1 as incremental.
container_regions(Regions) :-
    findall(region(Container, Bottom, Top, Ext),
            ( container_order(Container),
              container_region(Container, _, Bottom, Top),
              extension(Container, Ext)
            ),
            Regions).

container_order(Container) :-
    distinct(Container, container_region(Container, _, _, _)),
    part_of(Container, _).
container_order(Container) :-
    distinct(Container, container_region(Container, _, _, _)),
    \+ part_of(Container, _).

extension(Container, Ext) :-
    (   articulation(Container, prismatic, [_, Ext])
    ->  true
    ;   Ext = 0.0
    ).

on_surface(X, Y, Z, Surface) :-
    surfaces_by_height(ByHeight),
    member(H-Surface, ByHeight),
    Z >= H - 0.03,
    Z =< H + 0.35,
    furniture_local(Surface, X, Y, U, V),
    furniture_size(Surface, [D, W, _]),
    abs(U) =< D/2,
    abs(V) =< W/2,
    !.

% Height-Surface pairs, highest first (the hot plate before the worktop it stands on).
:- table surfaces_by_height/1 as incremental.
surfaces_by_height(ByHeight) :-
    findall(H-S, supporting_surface(S, H, _), Pairs),
    sort(1, @>=, Pairs, ByHeight).

%!  standing_pose(+Target, -Pose) is nondet.
%
%   Pose `[X, Y, Yaw]` is a place for the robot's base from which to work at Target,
%   closest first.  Target is a piece of furniture (stand in front of it, facing it) or
%   a point `[X, Y, Z]` (stand in front of the furniture the point is on or in, level
%   with the point).  Tables can be worked at from every side, other furniture only
%   from its front.  Poses outside the room or inside other furniture are left out.
%
%   @error existence_error(furniture, Target) for an unknown furniture name.

standing_pose(Target, Pose) :-
    must_be(nonvar, Target),
    (   is_list(Target)
    ->  Target = [X, Y|_],
        (   Target = [_, _, Z]
        ->  true
        ;   Z = 0.0
        ),
        (   place_at([X, Y, Z], Place),
            arg(1, Place, Name),
            Name \== floor
        ->  whole(Name, Furniture)
        ;   nearest_furniture(X, Y, Furniture)
        ),
        furniture_local(Furniture, X, Y, U, V)
    ;   must_be_furniture(Target, _),
        whole(Target, Furniture),
        U = 0.0,
        V = 0.0
    ),
    findall(Cost-P, standing_candidate(Furniture, U, V, Cost, P), Pairs),
    keysort(Pairs, Sorted),
    member(_-Pose, Sorted).

whole(Part, Whole) :-
    (   part_of(Part, Middle)
    ->  whole(Middle, Whole)
    ;   Whole = Part
    ).

nearest_furniture(X, Y, Furniture) :-
    findall(D-F,
            ( furniture_pose(F, [FX, FY, _]),
              \+ part_of(F, _),
              D is (FX-X)**2 + (FY-Y)**2
            ),
            Pairs),
    keysort(Pairs, [_-Furniture|_]).

standing_candidate(Furniture, U, V, Cost, [X, Y, Yaw]) :-
    furniture(Furniture, Type),
    furniture_size(Furniture, [D, W, _]),
    furniture_pose(Furniture, [_, _, FYaw]),
    standing_distance(Dist),
    (   subclass_of(Type, table)
    ->  member(Side, ['+x', '-x', '+y', '-y'])
    ;   Side = '+x'
    ),
    side_stand(Side, D, W, U, V, Dist, SU, SV, Facing),
    furniture_world(Furniture, SU, SV, X, Y),
    Yaw0 is FYaw + Facing,
    Yaw is atan2(sin(Yaw0), cos(Yaw0)),
    base_inside_room(X, Y),
    \+ base_in_furniture(X, Y),
    Cost is sqrt((SU-U)**2 + (SV-V)**2).

side_stand('+x', D, W, _, V, Dist, SU, SV, 3.141592653589793) :-
    SU is D/2 + Dist, clamp(V, W, SV).
side_stand('-x', D, W, _, V, Dist, SU, SV, 0.0) :-
    SU is -D/2 - Dist, clamp(V, W, SV).
side_stand('+y', D, W, U, _, Dist, SU, SV, -1.5707963267948966) :-
    SV is W/2 + Dist, clamp(U, D, SU).
side_stand('-y', D, W, U, _, Dist, SU, SV, 1.5707963267948966) :-
    SV is -W/2 - Dist, clamp(U, D, SU).

clamp(V, Length, C) :-
    Half is Length/2 - 0.1,
    C is max(-Half, min(Half, V)).

base_inside_room(X, Y) :-
    room_size([RX, RY]),
    base_clearance(C),
    X >= C, X =< RX - C,
    Y >= C, Y =< RY - C.

base_in_furniture(X, Y) :-
    furniture(F, _),
    \+ part_of(F, _),
    furniture_local(F, X, Y, U, V),
    furniture_size(F, [D, W, _]),
    base_clearance(C),
    abs(U) < D/2 + C,
    abs(V) < W/2 + C,
    !.
