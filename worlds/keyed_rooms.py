"""Keyed-rooms world: navigate a sequence of rooms with keyed doors (seed section 5.6).

A sequence of 1 to 5 rectangular rooms (each side 3 to 5 tiles) is linked by coloured
exit doors. Each room has 1 to 3 coloured keys on its floor (several may share a
tile), at least one matching its exit door. The robot faces N, E, S or W; ``F``
drives one tile forward, ``L``/``R`` turn 90 degrees, ``P`` picks up every key on
the robot's tile, and the focus action ``NK`` moves the mental focus pointer to the
next key on the floor of the current room. ``F`` fails facing a wall, or facing the
exit door without a key of its colour; with one, it drives through the door onto the
next room's entry tile, keeping its heading (the keys are kept, not used up). The
task is complete once the robot has left the last room.

Rooms are laid out in 2D, without overlap: room 1's north-west tile is the origin
and each next room lies beyond its predecessor's exit door, its entry tile next to
the door tile. The last exit leads outside, onto no room's floor. The entry door is
one-way (``F`` facing it fails like a wall). Coordinates inside a room are the
seed's (Table 5.24): ``(x, y)``, 1-based, x = column from the west, y = row from
the north.

Focus pointer: on entering a room (and at the start) it is on the first key of the
room, in the instance's key order, that is on the floor; ``NK`` cycles over the
room's keys still on the floor in that order; when ``P`` lifts the focused key the
pointer moves to the next floor key (none when the floor is bare).

Instance JSON::

    {"rooms": [{"size": [4, 4], "exit": [4, 3, "E", "red"], "entry": null,
                "keys": [[4, 2, "yellow"], [1, 3, "green"], [2, 4, "red"]]},
               {"size": [3, 3], "exit": [3, 3, "S", "yellow"], "entry": [1, 1, "E"],
                "keys": [[3, 1, "yellow"], [2, 3, "purple"]]}],
     "start": [1, 1, "E"]}

``size`` is ``[L, W]`` (columns, rows); ``exit`` is the tile in front of the door,
the direction driven through it and its colour; ``entry`` (``null`` for room 1) the
entry tile and the heading on arrival, which is the previous exit's direction.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any, Self

import numpy as np

from worlds.base import Action, DescriptorTable, World, check_size, require
from worlds.errors import InvalidInstanceError, WorldError
from worlds.grid import HEADINGS, ahead, approach_side, half_plane_side, offset
from worlds.keyed_rooms_layouts import (
    COLOURS,
    count_room_layouts,
    fewest_actions,
    figure_5_9,
    place_rooms,
    random_rooms,
)
from worlds.keyed_rooms_room_specs import Room, parse_rooms
from worlds.registry import register

_ACTIONS = (
    Action("F", "physical"),
    Action("L", "physical"),
    Action("R", "physical"),
    Action("P", "physical"),
    Action("NK", "focus", cost=0.0),
)
# Backing up one tile (also back through a door) and putting down the keys lifted
# from this tile: needed only to undo F and P exactly (section 6.4).
_REVERSAL_ACTIONS = (Action("B", "physical"), Action("D", "physical"))
# The physical action that undoes each physical one; the focus is restored with NK.
_REVERSES = {"L": ("R",), "R": ("L",), "F": ("B",), "B": ("F",), "P": ("D",), "D": ("P",)}

_TABLE = DescriptorTable(
    features=("RobotOutside", "HoldingMkey", "KeyDir", "KeyMatch", "ExitDir"),
    rows=(
        *(
            (False, False, direction, match, None)
            for match in (False, True)
            for direction in ("forward", "left", "right", "over")
        ),
        (False, True, None, None, "forward"),
        (False, True, None, None, "left"),
        (False, True, None, None, "right"),
        (True, None, None, None, None),
    ),
)

FOUR_HEADINGS = ("N", "E", "S", "W")

#: The features once the robot is outside the last room.
OUTSIDE_FEATURES = (True, None, None, None, None)


def room_features(
    heading: int,
    door: tuple[tuple[int, int], int, str],
    held_colours: frozenset[str],
    focused: tuple[tuple[int, int], str] | None,
) -> tuple[Any, ...]:
    """The five features inside a room, from quantities the robot perceives.

    See :meth:`KeyedRooms.features` for their definitions.

    Args:
        heading: The robot's heading (0 N, 2 E, 4 S, 6 W).
        door: The exit door: the vector ``(columns east, rows south)`` from the robot's
            tile to the tile in front of the door, the heading driven through it, and
            the door's colour.
        held_colours: The colours of the keys the robot carries.
        focused: The focused key's vector from the robot's tile and its colour, or
            ``None`` when no key is on the floor.

    Returns:
        ``(RobotOutside, HoldingMkey, KeyDir, KeyMatch, ExitDir)``.
    """
    vector, through, colour = door
    exit_dir = approach_side(heading, vector, through)
    holding = colour in held_colours
    if focused is None:
        return (False, holding, None, None, exit_dir)
    key_vector, key_colour = focused
    key_dir = "over" if key_vector == (0, 0) else half_plane_side(heading, key_vector)
    return (False, holding, key_dir, key_colour == colour, exit_dir)


@dataclass(frozen=True, slots=True)
class KeyedRoomsConfig:
    """A keyed-rooms configuration.

    Attributes:
        room: The room the robot is in, 0-based; the number of rooms when outside.
        tile: The robot's ``(x, y)`` tile in that room, 1-based; ``(0, 0)`` outside.
        heading: The robot's heading in :data:`worlds.grid.HEADINGS` numbering (0 N,
            2 E, 4 S, 6 W).
        held: Indices (into :attr:`KeyedRooms.keys`) of the keys the robot carries,
            ascending.
        focus: Index of the key the focus pointer is on, or ``None``.
    """

    room: int
    tile: tuple[int, int]
    heading: int
    held: tuple[int, ...] = ()
    focus: int | None = None


@register
class KeyedRooms(World[KeyedRoomsConfig]):
    """An instance of the keyed-rooms world: the rooms, their keys and the start."""

    name = "keyed_rooms"
    title = "navigate rooms with keyed doors"
    section = "5.6"
    size_name = "rooms"
    size_limits = (1, 5)
    parameters = (
        "rooms: 1 to 5 rooms in sequence, each L x W tiles with L, W in 3..5",
        "exit: each room's exit door (tile, direction, colour), on any wall",
        "entry: each later room's entry tile, on any wall but its exit wall",
        "keys: 1 to 3 coloured keys per room, one at least of the exit colour",
        "start: the robot's tile and heading in room 1",
    )
    count_options = frozenset({"room"})

    def __init__(
        self, rooms: tuple[Room, ...], start: tuple[int, int, str], variant: str | None = None
    ) -> None:
        super().__init__(variant)
        self.rooms = tuple(rooms)
        self.offsets = place_rooms(self.rooms)
        self.keys = tuple((i, key) for i, room in enumerate(self.rooms) for key in room.keys)
        first = 0
        self._room_keys: list[tuple[int, ...]] = []
        for room in self.rooms:
            self._room_keys.append(tuple(range(first, first + len(room.keys))))
            first += len(room.keys)
        x, y, heading = start
        if not self.rooms[0].contains((x, y)) or heading not in FOUR_HEADINGS:
            raise InvalidInstanceError(
                f"start {list(start)!r} must be [x, y, heading] in room 1, heading N/E/S/W"
            )
        self.start_pose = (int(x), int(y), heading)

    # ----------------------------------------------------------------- actions
    @property
    def actions(self) -> tuple[Action, ...]:
        """``F``, ``L``, ``R``, ``P`` (physical, cost 1) and ``NK`` (focus, cost 0)."""
        return _ACTIONS

    @property
    def reversal_actions(self) -> tuple[Action, ...]:
        """``B`` (back up one tile) and ``D`` (put back the keys lifted here)."""
        return _REVERSAL_ACTIONS

    def start(self) -> KeyedRoomsConfig:
        """The robot at its start pose in room 1, focused on the room's first key."""
        x, y, heading = self.start_pose
        return KeyedRoomsConfig(0, (x, y), HEADINGS.index(heading), (), self._room_keys[0][0])

    def _enter(
        self, config: KeyedRoomsConfig, room: int, tile: tuple[int, int], heading: int
    ) -> KeyedRoomsConfig:
        """``config`` moved into ``room``, the focus on the room's first floor key."""
        entered = replace(config, room=room, tile=tile, heading=heading)
        return replace(entered, focus=self._next_floor_key(entered, None))

    def _floor_keys(self, config: KeyedRoomsConfig) -> tuple[int, ...]:
        if config.room == len(self.rooms):
            return ()
        return tuple(k for k in self._room_keys[config.room] if k not in config.held)

    def _next_floor_key(self, config: KeyedRoomsConfig, after: int | None) -> int | None:
        """The first floor key of the room after ``after`` in cyclic key order."""
        floor = self._floor_keys(config)
        if not floor:
            return None
        later = [k for k in floor if after is not None and k > after]
        return later[0] if later else floor[0]

    def step(self, config: KeyedRoomsConfig, action: str) -> KeyedRoomsConfig:
        """Apply one action; an illegal one returns ``config`` unchanged."""
        if action not in ("F", "L", "R", "P", "NK", "B", "D"):
            self.action(action)  # raises UnknownActionError
        outside = config.room == len(self.rooms)
        if action == "B":
            return self._back(config)
        if outside:
            return config
        if action in ("L", "R"):
            return replace(config, heading=(config.heading + (-2 if action == "L" else 2)) % 8)
        if action == "F":
            return self._forward(config)
        if action == "NK":
            focus = self._next_floor_key(config, config.focus)
            return config if focus == config.focus else replace(config, focus=focus)
        lifted = self._keys_here(config, on_floor=action == "P")
        if not lifted:
            return config
        if action == "P":
            moved = replace(config, held=tuple(sorted((*config.held, *lifted))))
            focus = config.focus
            if focus in lifted:
                focus = self._next_floor_key(moved, focus)
            return replace(moved, focus=focus)
        held = tuple(k for k in config.held if k not in lifted)
        focus = lifted[0] if config.focus is None else config.focus
        return replace(config, held=held, focus=focus)

    def _keys_here(self, config: KeyedRoomsConfig, on_floor: bool) -> tuple[int, ...]:
        """Keys of the robot's tile: on the floor, or (for ``D``) lifted from it."""
        return tuple(
            k
            for k in self._room_keys[config.room]
            if self.keys[k][1].tile == config.tile and (k in config.held) != on_floor
        )

    def _forward(self, config: KeyedRoomsConfig) -> KeyedRoomsConfig:
        room = self.rooms[config.room]
        target = ahead(config.tile, config.heading)
        if room.contains(target):
            return replace(config, tile=target)
        door = room.exit
        if (config.tile, HEADINGS[config.heading]) != (door.tile, door.heading):
            return config
        if door.colour not in self.held_colours(config):
            return config
        following = config.room + 1
        if following == len(self.rooms):
            return replace(config, room=following, tile=(0, 0), heading=0, focus=None)
        entry = self.rooms[following].entry
        return self._enter(config, following, entry.tile, config.heading)

    def _back(self, config: KeyedRoomsConfig) -> KeyedRoomsConfig:
        if config.room == len(self.rooms):
            door = self.rooms[-1].exit
            return self._enter(config, config.room - 1, door.tile, HEADINGS.index(door.heading))
        room = self.rooms[config.room]
        target = ahead(config.tile, (config.heading + 4) % 8)
        if room.contains(target):
            return replace(config, tile=target)
        entry = room.entry
        if entry is None or (config.tile, HEADINGS[config.heading]) != (entry.tile, entry.heading):
            return config
        return self._enter(
            config, config.room - 1, self.rooms[config.room - 1].exit.tile, config.heading
        )

    def held_colours(self, config: KeyedRoomsConfig) -> frozenset[str]:
        """The colours of the keys the robot carries."""
        return frozenset(self.keys[k][1].colour for k in config.held)

    def is_goal(self, config: KeyedRoomsConfig) -> bool:
        """The robot has left the last room."""
        return config.room == len(self.rooms)

    def undo(
        self, before: KeyedRoomsConfig, action: str, after: KeyedRoomsConfig
    ) -> tuple[str, ...]:
        """``L``/``R`` undo each other, as do ``F``/``B`` and ``P``/``D``; then ``NK``
        as often as needed to put the focus pointer back (a door passage or
        a pick-up may have moved it; an ``NK`` is undone by cycling on)."""
        if before == after:
            return ()
        actions = list(_REVERSES.get(action, ()))
        config = after
        for name in actions:
            config = self.step(config, name)
        for _ in range(len(self.keys) + 1):
            if config == before:
                return tuple(actions)
            actions.append("NK")
            config = self.step(config, "NK")
        raise WorldError(f"no reversal found for {action} from {before} to {after}")

    # ------------------------------------------------------------ perception
    @property
    def descriptor_table(self) -> DescriptorTable:
        """Table 5.25's twelve descriptors."""
        return _TABLE

    def features(self, config: KeyedRoomsConfig) -> tuple[Any, ...]:
        """RobotOutside, HoldingMkey, KeyDir, KeyMatch, ExitDir (5.6.4).

        * RobotOutside: the robot has driven out of the last room's exit door.
        * HoldingMkey: a key the robot carries has the colour of this room's exit door
          (the robot sees the door's colour and the keys in its hands).
        * KeyDir: where the focused key lies: ``over`` when it is on the robot's tile,
          ``forward`` when it is strictly ahead (any tile in the half-plane in front,
          whatever its sideways offset), else ``left`` or ``right`` by the side it is
          on (directly behind counts as ``left``). ``None`` when no key is on the floor.
        * KeyMatch: the focused key's colour is the exit door's colour.
        * ExitDir: the exit door seen from the robot: ``forward`` when driving ahead
          takes it onto the door's line (the row or column leading straight through
          the door) or along that line to and through the door; otherwise the side to
          turn to (``left`` for turning around). See :func:`worlds.grid.approach_side`.

        With these definitions Table 5.26's policy reaches the goal from every
        configuration: toward the key every ``F`` shortens the Manhattan distance and
        at most two turns come between moves (rooms are convex); toward the door every
        step lies on a shortest path onto the door's line and through the door.
        """
        if config.room == len(self.rooms):
            return OUTSIDE_FEATURES
        room = self.rooms[config.room]
        door = offset(room.exit.tile, config.tile)
        focused = None
        if config.focus is not None:
            key = self.keys[config.focus][1]
            focused = (offset(key.tile, config.tile), key.colour)
        return room_features(
            config.heading,
            (door, HEADINGS.index(room.exit.heading), room.exit.colour),
            self.held_colours(config),
            focused,
        )

    def propositional(self, config: KeyedRoomsConfig) -> tuple[tuple[str, Any], ...]:
        """Table 5.24's features, plus the focus pointer and the keys carried.

        RobotLocDir ``(r, x, y, d)`` (1-based room; ``(0, 0, 0, 0)`` outside), then
        per room RoomSize<i>, ExitLocCol<i>, EntryLoc<i> (rooms 2 on), Key<i>.<k>
        ``(x, y, c)`` (``(-1, -1, c)`` once picked up); then FocusKey (``"Key<i>.<k>"``
        or ``None``) and Holding (the carried keys' names).
        """
        if config.room == len(self.rooms):
            robot: tuple[Any, ...] = (0, 0, 0, 0)
        else:
            robot = (config.room + 1, *config.tile, HEADINGS[config.heading])
        features: list[tuple[str, Any]] = [("RobotLocDir", robot)]
        names = self.key_names()
        for i, room in enumerate(self.rooms, start=1):
            door = room.exit
            features.append((f"RoomSize{i}", (room.width, room.height)))
            features.append((f"ExitLocCol{i}", (*door.tile, door.heading, door.colour)))
            if room.entry is not None:
                features.append((f"EntryLoc{i}", (*room.entry.tile, room.entry.heading)))
            for k in self._room_keys[i - 1]:
                key = self.keys[k][1]
                place = (-1, -1) if k in config.held else key.tile
                features.append((names[k], (*place, key.colour)))
        focus = None if config.focus is None else names[config.focus]
        features.append(("FocusKey", focus))
        features.append(("Holding", tuple(names[k] for k in config.held)))
        return tuple(features)

    def key_names(self) -> tuple[str, ...]:
        """The seed's names ``Key<i>.<k>`` of the keys, in :attr:`keys` order."""
        names = []
        for i, keys in enumerate(self._room_keys, start=1):
            names.extend(f"Key{i}.{k}" for k in range(1, len(keys) + 1))
        return tuple(names)

    # ---------------------------------------------------------- the domain
    @classmethod
    def training_examples(cls, variant: str | None = None) -> list[Self]:
        """The rebuilt Figure 5.9 (see :func:`worlds.keyed_rooms_layouts.figure_5_9`)."""
        rooms, start = figure_5_9()
        return [cls(rooms, start, variant)]

    @classmethod
    def random(cls, rng: np.random.Generator, size: int, variant: str | None = None) -> Self:
        """``size`` rooms of random sides 3..5, doors, 1..3 keys each with colours
        from :data:`worlds.keyed_rooms_layouts.COLOURS`, and a random start pose."""
        check_size(cls, size)
        rooms = random_rooms(rng, size)
        first = rooms[0]
        x = int(rng.integers(1, first.width + 1))
        y = int(rng.integers(1, first.height + 1))
        return cls(rooms, (x, y, FOUR_HEADINGS[int(rng.integers(4))]), variant)

    def size(self) -> int:
        """The size parameter: the number of rooms."""
        return len(self.rooms)

    def to_json(self) -> dict[str, Any]:
        """The module docstring's document."""
        return {
            "rooms": [room.to_json() for room in self.rooms],
            "start": list(self.start_pose),
        }

    @classmethod
    def from_json(cls, document: dict[str, Any], variant: str | None = None) -> Self:
        """Inverse of :meth:`to_json`."""
        rooms = parse_rooms(require(document, "rooms", list))
        start = require(document, "start", list)
        if len(start) != 3 or not all(isinstance(v, int) for v in start[:2]):
            raise InvalidInstanceError(f"start {start!r} must be [x, y, heading]")
        return cls(rooms, (start[0], start[1], start[2]), variant)

    def relabelled(self, rng: np.random.Generator) -> tuple[Self, Callable[[Any], Any]]:
        """Rename the colours (doors and keys alike) by a random one-to-one map."""
        used = sorted({room.exit.colour for room in self.rooms} | {k.colour for _, k in self.keys})
        fresh = [f"c{int(n)}" for n in rng.choice(100 * len(used), size=len(used), replace=False)]
        rename = dict(zip(used, fresh, strict=True))
        rooms = tuple(room.recoloured(rename) for room in self.rooms)
        return type(self)(rooms, self.start_pose, self.variant), lambda config: config

    # ---------------------------------------------------------------- counts
    @classmethod
    def count(cls, room: tuple[int, int] = (3, 3), **options: Any) -> dict[str, int]:
        """``room_layouts``: the partial environments of one ``room`` (5.6.1).

        See :func:`worlds.keyed_rooms_layouts.count_room_layouts` for the rule;
        ``(3, 3)`` gives the seed's 884,520.
        """
        return {"room_layouts": count_room_layouts(room, COLOURS[:3])}

    def optimum(self) -> int | None:
        """The least number of physical actions to leave the last room (search)."""
        return fewest_actions(self)
