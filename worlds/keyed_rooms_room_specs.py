"""The room specifications of a keyed-rooms instance: rooms, their doors and keys, and their JSON.

A :class:`Room` is one room's specification (its size, exit and entry doors and
keys), in the room's own 1-based ``(x, y)`` coordinates (x = column from the west,
y = row from the north), validated on construction.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from worlds.errors import InvalidInstanceError

#: The directions a door can be crossed in (the wall it is on, seen from inside).
WALLS = ("N", "E", "S", "W")

#: The opposite of each direction: a door entered heading E is on the W wall.
OPPOSITE = {"N": "S", "S": "N", "E": "W", "W": "E"}
#: The largest room side an instance document may give.
MAX_SIDE = 9


@dataclass(frozen=True, slots=True)
class Door:
    """An exit door: the tile in front of it, the direction through it, its colour."""

    tile: tuple[int, int]
    heading: str
    colour: str


@dataclass(frozen=True, slots=True)
class Entry:
    """An entry door: the tile the robot arrives on and its heading on arrival."""

    tile: tuple[int, int]
    heading: str


@dataclass(frozen=True, slots=True)
class Key:
    """A key on a room's floor: its tile and colour."""

    tile: tuple[int, int]
    colour: str


@dataclass(frozen=True, slots=True)
class Room:
    """One room of the sequence.

    Attributes:
        width: L, the number of columns.
        height: W, the number of rows.
        exit: The exit door, on any wall.
        entry: The entry door (``None`` for the first room), not on the exit's wall.
        keys: 1 to 3 keys, at least one of the exit door's colour.

    Raises:
        InvalidInstanceError: If any of these rules is broken.
    """

    width: int
    height: int
    exit: Door
    entry: Entry | None
    keys: tuple[Key, ...]

    def __post_init__(self) -> None:
        if not (1 <= self.width <= MAX_SIDE and 1 <= self.height <= MAX_SIDE):
            raise InvalidInstanceError(
                f"room size {[self.width, self.height]} must be 1 to {MAX_SIDE} tiles a side"
            )
        if not self.on_wall(self.exit.tile, self.exit.heading):
            raise InvalidInstanceError(
                f"exit {self.exit} is not a tile on its {self.exit.heading} wall"
            )
        if self.entry is not None:
            wall = OPPOSITE.get(self.entry.heading, "")
            if not self.on_wall(self.entry.tile, wall):
                raise InvalidInstanceError(
                    f"entry {self.entry} is not a tile on the {wall or '?'} wall"
                )
            if wall == self.exit.heading:
                raise InvalidInstanceError(f"entry {self.entry} is on the exit door's wall")
        if not 1 <= len(self.keys) <= 3:
            raise InvalidInstanceError(f"a room has 1 to 3 keys, got {len(self.keys)}")
        for key in self.keys:
            if not self.contains(key.tile):
                raise InvalidInstanceError(f"key {key} is not on the room's floor")
        if all(key.colour != self.exit.colour for key in self.keys):
            raise InvalidInstanceError(
                f"no key matches the exit door's colour {self.exit.colour!r}"
            )

    def contains(self, tile: tuple[int, int]) -> bool:
        """Whether ``(x, y)`` is a floor tile of the room."""
        return 1 <= tile[0] <= self.width and 1 <= tile[1] <= self.height

    def on_wall(self, tile: tuple[int, int], wall: str) -> bool:
        """Whether ``tile`` is a floor tile along the room's ``wall`` (N, E, S or W)."""
        x, y = tile
        edge = {"N": y == 1, "S": y == self.height, "W": x == 1, "E": x == self.width}
        return self.contains(tile) and edge.get(wall, False)

    def to_json(self) -> dict[str, Any]:
        """``{"size", "exit", "entry", "keys"}`` as in :mod:`worlds.keyed_rooms`."""
        door, entry = self.exit, self.entry
        return {
            "size": [self.width, self.height],
            "exit": [*door.tile, door.heading, door.colour],
            "entry": None if entry is None else [*entry.tile, entry.heading],
            "keys": [[*key.tile, key.colour] for key in self.keys],
        }

    def recoloured(self, rename: Mapping[str, str]) -> Room:
        """The same room with every colour renamed by ``rename``."""
        door = Door(self.exit.tile, self.exit.heading, rename[self.exit.colour])
        keys = tuple(Key(key.tile, rename[key.colour]) for key in self.keys)
        return Room(self.width, self.height, door, self.entry, keys)


def parse_rooms(documents: Sequence[Any]) -> tuple[Room, ...]:
    """Build rooms from the ``rooms`` list of an instance document.

    Raises:
        InvalidInstanceError: Naming the first malformed room part.
    """
    if not 1 <= len(documents) <= 5:
        raise InvalidInstanceError(f"rooms must list 1 to 5 rooms, got {len(documents)}")
    rooms = []
    for i, document in enumerate(documents):
        where = f"rooms[{i}]"
        if not isinstance(document, dict):
            raise InvalidInstanceError(f"{where} must be an object with size, exit, entry, keys")
        for part in ("size", "exit", "entry", "keys"):
            if part not in document:
                raise InvalidInstanceError(f"{where} is missing the key {part!r}")
        width, height = _integers(document["size"], 2, f"{where}.size", "[L, W]")
        door = document["exit"]
        x, y = _integers(
            door[:2] if isinstance(door, list) else None,
            2,
            f"{where}.exit",
            "[x, y, direction, colour]",
        )
        heading, colour = _heading(door, f"{where}.exit"), door[3] if len(door) == 4 else None
        if not (isinstance(colour, str) and colour):
            raise InvalidInstanceError(f"{where}.exit colour must be a non-empty string")
        entry = document["entry"]
        arrival = None
        if entry is not None:
            ex, ey = _integers(
                entry[:2] if isinstance(entry, list) else None,
                2,
                f"{where}.entry",
                "[x, y, direction] or null",
            )
            arrival = Entry((ex, ey), _heading(entry, f"{where}.entry"))
        keys = document["keys"]
        if not isinstance(keys, list):
            raise InvalidInstanceError(f"{where}.keys must be a list of [x, y, colour]")
        parsed = []
        for key in keys:
            kx, ky = _integers(
                key[:2] if isinstance(key, list) else None, 2, f"{where}.keys", "[x, y, colour]"
            )
            if len(key) != 3 or not (isinstance(key[2], str) and key[2]):
                raise InvalidInstanceError(f"{where}.keys entry {key!r} must be [x, y, colour]")
            parsed.append(Key((kx, ky), key[2]))
        rooms.append(Room(width, height, Door((x, y), heading, colour), arrival, tuple(parsed)))
    return tuple(rooms)


def _integers(value: Any, length: int, where: str, shape: str) -> tuple[int, ...]:
    if not (
        isinstance(value, list)
        and len(value) == length
        and all(isinstance(v, int) and not isinstance(v, bool) for v in value)
    ):
        raise InvalidInstanceError(f"{where} must be {shape} with integer coordinates")
    return tuple(value)


def _heading(value: list[Any], where: str) -> str:
    heading = value[2] if len(value) >= 3 else None
    if heading not in WALLS:
        raise InvalidInstanceError(f"{where} direction {heading!r} is not one of N, E, S, W")
    return heading
