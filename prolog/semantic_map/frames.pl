:- module(map_frames,
          [ rotate/5,                   % +U, +V, +Yaw, -X, -Y
            footprint_extent/3          % +[X, Y, Yaw], +[Depth, Width, _], -Extent
          ]).
:- use_module(library(lists), [member/2, min_list/2, max_list/2]).
:- use_module(library(pairs), [pairs_keys_values/3]).

/** <module> Map frames: turning floor vectors and footprints by a yaw

The planar arithmetic the semantic map shares between reading the world file (where a
door or a tap sits, what a top covers) and answering queries (seat covers, furniture
frames).

    ?- rotate(1.0, 0.0, 1.5707963267948966, X, Y).
    X = 6.123233995736766e-17,
    Y = 1.0.
*/

%!  rotate(+U, +V, +Yaw, -X, -Y) is det.
%
%   (X, Y) is the vector (U, V) turned by Yaw (radians, counter-clockwise).

rotate(U, V, Yaw, X, Y) :-
    C is cos(Yaw),
    S is sin(Yaw),
    X is C*U - S*V,
    Y is S*U + C*V.
:- det(rotate/5).

%!  footprint_extent(+Pose, +Size, -Extent) is det.
%
%   Extent `[XMin, YMin, XMax, YMax]` is the axis-aligned box around the footprint of
%   something of `Size = [Depth, Width, _]` centred at `Pose = [X, Y, Yaw]`.

footprint_extent([X, Y, Yaw], [D, W, _], [XMin, YMin, XMax, YMax]) :-
    HD is D/2,
    HW is W/2,
    findall(CX-CY,
            ( member(U, [HD, -HD]),
              member(V, [HW, -HW]),
              rotate(U, V, Yaw, DX, DY),
              CX is X + DX,
              CY is Y + DY
            ),
            Corners),
    pairs_keys_values(Corners, Xs, Ys),
    min_list(Xs, XMin),
    max_list(Xs, XMax),
    min_list(Ys, YMin),
    max_list(Ys, YMax).
:- det(footprint_extent/3).
