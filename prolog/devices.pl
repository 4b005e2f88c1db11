:- module(devices,
          [ device/2,                   % ?Device, ?Kind
            device_switch_position/2,   % +Device, -[X, Y, Z]
            tap_spout_position/2,       % +Tap, -[X, Y, Z]
            device_believed_on/1        % +Device
          ]).
:- use_module(semantic_map, [furniture/2, furniture_size/2, furniture_world/5, part_of/2]).
:- use_module(beliefs, [part_state/3]).

/** <module> Devices of the kitchen: the tap and the hot plate, and their switches

The a-priori layout of the devices that the semantic map implies: a push switch on the
worktop beside each device (in front and to the side of the sink for its tap, beside
the hot plate for the plate), 3 cm high, and the tap's spout over the back of the sink.
The simulator builds the same layout (python/sim/kitchen.py). Whether a device is on
is believed from its percepts.

    ?- device_switch_position(hot_plate, P).
*/

switch_height(0.03).

%!  device(?Device, ?Kind) is nondet.
%
%   Device is a switchable device of the kitchen: a tap (of a sink) or a hot plate.

device(Tap, tap) :-
    furniture(Sink, sink),
    part_of(Tap, Sink),
    furniture(Tap, tap).
device(Plate, hot_plate) :-
    furniture(Plate, hot_plate).

%!  device_switch_position(+Device, -Position) is semidet.
%
%   The top of the device's push switch.

device_switch_position(Tap, [X, Y, Z]) :-
    device(Tap, tap), !,
    part_of(Tap, Sink),
    furniture_size(Sink, [D, W|_]),
    support_height(Sink, Top),
    U is D/2 - 0.08, V is -W/2 - 0.12,
    furniture_world(Sink, U, V, X, Y),
    switch_height(H),
    Z is Top + H.
device_switch_position(Plate, [X, Y, Z]) :-
    device(Plate, hot_plate),
    furniture_size(Plate, [D, W|_]),
    support_height(Plate, Top),
    U is D/2 - 0.03, V is W/2 + 0.07,
    furniture_world(Plate, U, V, X, Y),
    switch_height(H),
    Z is Top + H.

%!  tap_spout_position(+Tap, -Position) is semidet.
%
%   Where the water leaves the tap.

tap_spout_position(Tap, [X, Y, Z]) :-
    device(Tap, tap),
    part_of(Tap, Sink),
    furniture_size(Sink, [D|_]),
    support_height(Sink, Top),
    U is -D/2 + 0.1,
    furniture_world(Sink, U, 0.0, X, Y),
    Z is Top + 0.28.

support_height(Thing, Top) :-
    part_of(Thing, Support),
    furniture_size(Support, [_, _, Top]), !.

%!  device_believed_on(+Device) is semidet.
%
%   The robot last saw the device switched on.

device_believed_on(Device) :-
    part_state(Device, on, On),
    On == true.
