"""Two-rooms world: go to the charging tile (seed section 1.1).

Two rectangular rooms share one wall with a one-tile-wide doorway. The robot stands
on a tile facing one of eight headings (N, NE, ... NW, 45 degrees apart) and drives
``F`` (one tile forward, diagonals included) or turns in place by 45 degrees (``L``,
``R``). The task is complete when it stands on the charging tile, which may lie in
either room. Every tile carries an RFID tag with a unique value; a blinking LED sits
in each room's north-west corner tile, red in the first (west or north) room, blue in
the second.

Geometry (tile coordinates of :mod:`worlds.grid`): the first room's north-west tile
is ``(0, 0)``. Side by side (``"east-west"``), the second room lies east of the first
and both north walls are aligned on row 0; ``doorway`` counts rows from the north
and must lie on the shared part of the wall. Stacked (``"north-south"``), the second
room lies south of the first, both west walls on column 0, and ``doorway`` counts
columns from the west. ``F`` fails (the robot stays) when the tile ahead is outside
both rooms, or in the other room and not straight through the doorway: a diagonal
move past the doorway's edge would clip the wall.

Instance JSON::

    {"orientation": "east-west", "rooms": [[5, 10], [5, 10]], "doorway": 4,
     "charger": [7, 6], "start": [0, 0], "heading": "E",
     "tags": ["T1", "T2", ...]}

``rooms`` holds ``[width, height]`` (columns, rows) of the first and second room;
``charger`` and ``start`` are ``[column, row]`` tiles; ``tags`` (optional, default
``T1..Tn``) names the tiles of the first room then the second, each row-major.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, replace
from typing import Any, Literal, Self

import numpy as np

from worlds.base import Action, DescriptorTable, World, as_names, check_size, require
from worlds.errors import InvalidInstanceError, WorldError
from worlds.grid import HEADINGS, Rect, Side, ahead, cone_side, heading_index, offset
from worlds.registry import register
from worlds.search import reachable, shortest_solution

ORIENTATIONS = ("east-west", "north-south")

_ACTIONS = (Action("F", "physical"), Action("L", "physical"), Action("R", "physical"))

_TABLE = DescriptorTable(
    features=("ChargeTileDir", "DoorwayDir"),
    rows=(
        ("None", "Front"),
        ("None", "Left"),
        ("None", "Right"),
        ("Front", None),
        ("Left", None),
        ("Right", None),
        ("Under", None),
    ),
)

# The reverse of a move: turn around (four 45-degree turns), drive back, turn around.
_UNDO_FORWARD = ("L", "L", "L", "L", "F", "L", "L", "L", "L")


# The descriptor features as functions of what the robot perceives. Offsets are
# ``(columns east, rows south)`` from the centre of the robot's tile; the world
# computes the inputs from its geometry (:meth:`TwoRooms.features`), the robot's
# perception measures them (``perception.two_rooms``), and both call these functions.

#: A door post's offset in half tiles: posts stand on tile corners, so both are odd.
PostOffset = tuple[int, int]
#: The charging tile as sensed: its offset in tiles when it is in the robot's room,
#: ``"under"`` when the robot's RFID reader is on it, else ``"other room"``.
ChargerSighting = tuple[int, int] | Literal["under", "other room"]


class NotADoorwayError(WorldError):
    """Two door posts that do not frame a one-tile doorway in a wall."""


@dataclass(frozen=True, slots=True)
class WallLine:
    """The shared wall as located from the two door posts, in half tiles.

    Attributes:
        across: Axis across the wall (0: the wall runs north-south, 1: east-west).
        wall: Offset of the wall line on that axis (odd).
        along: Offset of the doorway's centre along the wall (even).
    """

    across: int
    wall: int
    along: int


def wall_line(posts: tuple[PostOffset, PostOffset]) -> WallLine:
    """Locate the wall and the doorway from the two door posts.

    Raises:
        NotADoorwayError: If the posts are not one tile apart on a wall line.
    """
    (a0, a1), (b0, b1) = posts
    if a0 == b0 and abs(a1 - b1) == 2:
        return WallLine(0, a0, (a1 + b1) // 2)
    if a1 == b1 and abs(a0 - b0) == 2:
        return WallLine(1, a1, (a0 + b0) // 2)
    raise NotADoorwayError(f"door posts at {posts} (half tiles) are not one tile apart on a wall")


def in_robot_room(wall: WallLine, point: tuple[float, float]) -> bool:
    """The room test: whether a point (offset in tiles) lies in the robot's room.

    Each room is a rectangle on one side of the wall line; the robot's centre is at
    the origin, so its room is the side the origin is on.
    """
    return (2 * point[wall.across] - wall.wall) * -wall.wall > 0


def doorway_tile(wall: WallLine) -> tuple[int, int]:
    """The doorway-tile choice: the doorway tile on the robot's side of the wall, or
    the one beyond it when the robot stands on it (offset in tiles)."""
    step = 1 if wall.wall > 0 else -1
    for across in (wall.wall - step, wall.wall + step):
        doubled = [0, 0]
        doubled[wall.across], doubled[1 - wall.across] = across, wall.along
        if doubled != [0, 0]:
            break
    return (doubled[0] // 2, doubled[1] // 2)


def charge_tile_dir(heading: int, charger: ChargerSighting) -> str:
    """ChargeTileDir: ``"Under"``, ``"None"`` (in the other room, unseen through the
    walls), else the side of the charging tile (:func:`worlds.grid.cone_side`)."""
    if charger == "under":
        return "Under"
    if charger == "other room":
        return "None"
    return cone_side(heading, charger)


def doorway_dir(heading: int, posts: tuple[PostOffset, PostOffset]) -> Side:
    """DoorwayDir: the side of :func:`doorway_tile` (so ``Front`` on the doorway tile
    only when facing straight through the opening).

    Raises:
        NotADoorwayError: If the posts are not one tile apart on a wall line.
    """
    return cone_side(heading, doorway_tile(wall_line(posts)))


@dataclass(frozen=True, slots=True)
class TwoRoomsConfig:
    """A two-rooms configuration (the robot's pose; the rooms never change).

    Attributes:
        tile: The ``(column, row)`` tile the robot stands on.
        heading: The robot's heading, 0..7 clockwise from north.
    """

    tile: tuple[int, int]
    heading: int


@register
class TwoRooms(World[TwoRoomsConfig]):
    """An instance of the two-rooms world: the rooms, doorway, charger and start."""

    name = "two_rooms"
    title = "go to the charging tile"
    section = "1.1"
    size_name = "side"
    size_limits = (2, 30)
    parameters = (
        "orientation: east-west (side by side) or north-south (stacked)",
        "rooms: width and height of each room, in tiles",
        "doorway: position of the one-tile doorway along the shared wall",
        "charger: the charging tile, in either room",
        "start, heading: the robot's start tile and heading (N, NE, ... NW)",
    )

    def __init__(
        self,
        orientation: str,
        rooms: tuple[tuple[int, int], tuple[int, int]],
        doorway: int,
        charger: tuple[int, int],
        start: tuple[int, int],
        heading: str,
        tags: tuple[str, ...] | list[str] | None = None,
        variant: str | None = None,
    ) -> None:
        super().__init__(variant)
        if orientation not in ORIENTATIONS:
            raise InvalidInstanceError(
                f"orientation {orientation!r} is not one of {', '.join(ORIENTATIONS)}"
            )
        self.orientation = orientation
        self.sizes = _room_sizes(rooms)
        (w1, h1), (w2, h2) = self.sizes
        first = Rect(0, 0, w1, h1)
        if orientation == "east-west":
            second, shared = Rect(w1, 0, w2, h2), min(h1, h2)
            self.doorway_tiles = ((w1 - 1, doorway), (w1, doorway))
            self.door_corners = ((w1, doorway), (w1, doorway + 1))
        else:
            second, shared = Rect(0, h1, w2, h2), min(w1, w2)
            self.doorway_tiles = ((doorway, h1 - 1), (doorway, h1))
            self.door_corners = ((doorway, h1), (doorway + 1, h1))
        """The tile corners at the two ends of the doorway, where the door posts stand
        (corner ``(i, j)`` is the north-west corner of tile ``(i, j)``)."""
        if not (isinstance(doorway, int) and 0 <= doorway < shared):
            raise InvalidInstanceError(
                f"doorway {doorway!r} is not on the shared wall; valid: 0 to {shared - 1}"
            )
        self.doorway = doorway
        self.rooms = (first, second)
        self.tiles = (*first.tiles(), *second.tiles())
        self.charger = self._tile(charger, "charger")
        self.start_tile = self._tile(start, "start")
        self.heading = heading_index(heading)
        names = [f"T{i}" for i in range(1, len(self.tiles) + 1)] if tags is None else tags
        self.tags = as_names(list(names), "tags")
        if len(self.tags) != len(self.tiles):
            raise InvalidInstanceError(
                f"tags must name all {len(self.tiles)} tiles, got {len(self.tags)}"
            )
        self._tag = dict(zip(self.tiles, self.tags, strict=True))
        self._features: dict[TwoRoomsConfig, tuple[str, str]] = {}

    def _tile(self, value: Any, key: str) -> tuple[int, int]:
        tile = tuple(value) if isinstance(value, list | tuple) else ()
        if len(tile) != 2 or not all(isinstance(v, int) for v in tile) or tile not in self.tiles:
            raise InvalidInstanceError(f"{key} {value!r} is not a [column, row] tile of the rooms")
        return (int(tile[0]), int(tile[1]))

    # ----------------------------------------------------------------- geometry
    def room_of(self, tile: tuple[int, int]) -> int:
        """Return 0 for a tile of the first (west/north) room, 1 for the second."""
        return 0 if self.rooms[0].contains(tile) else 1

    def leds(self) -> tuple[tuple[tuple[int, int], str], ...]:
        """The blinking LEDs: ``(tile, colour)`` in each room's north-west corner."""
        return ((self.tiles[0], "red"), ((self.rooms[1].column, self.rooms[1].row), "blue"))

    def can_move(self, tile: tuple[int, int], target: tuple[int, int]) -> bool:
        """Whether ``F`` can drive from ``tile`` to the neighbouring ``target``.

        Within one room every move is free (rooms are convex rectangles); between the
        rooms only the straight move through the doorway is.
        """
        if target not in self._tag:
            return False
        if self.room_of(tile) == self.room_of(target):
            return True
        return {tile, target} == set(self.doorway_tiles)

    # ----------------------------------------------------------------- actions
    @property
    def actions(self) -> tuple[Action, ...]:
        """``F``, ``L``, ``R``, physical, 1 energy unit each (1.1.2, 1.1.6)."""
        return _ACTIONS

    def start(self) -> TwoRoomsConfig:
        """The robot on its start tile with its start heading."""
        return TwoRoomsConfig(self.start_tile, self.heading)

    def step(self, config: TwoRoomsConfig, action: str) -> TwoRoomsConfig:
        """Apply one action; ``F`` into a wall returns ``config`` unchanged."""
        if action == "F":
            target = ahead(config.tile, config.heading)
            return replace(config, tile=target) if self.can_move(config.tile, target) else config
        if action in ("L", "R"):
            turn = -1 if action == "L" else 1
            return replace(config, heading=(config.heading + turn) % 8)
        self.action(action)  # raises UnknownActionError
        return config

    def is_goal(self, config: TwoRoomsConfig) -> bool:
        """The robot stands on the charging tile (any heading)."""
        return config.tile == self.charger

    def undo(self, before: TwoRoomsConfig, action: str, after: TwoRoomsConfig) -> tuple[str, ...]:
        """``L`` and ``R`` undo each other; a move is undone by turning around (four
        45-degree turns), driving back and turning around again."""
        if before == after:
            return ()
        if action == "F":
            return _UNDO_FORWARD
        return ("R",) if action == "L" else ("L",)

    # ------------------------------------------------------------ perception
    @property
    def descriptor_table(self) -> DescriptorTable:
        """Table 1.1's seven descriptors."""
        return _TABLE

    def features(self, config: TwoRoomsConfig) -> tuple[str, str]:
        """ChargeTileDir and DoorwayDir, both relative to the robot's heading.

        The robot sees the bearing from its tile's centre to a target tile's centre.
        A target is ``Front`` when that bearing lies within 22.5 degrees of the
        heading, otherwise ``Left`` when it is to the left or directly behind,
        ``Right`` when to the right (:func:`worlds.grid.cone_side`).

        * ChargeTileDir: ``"None"`` when the charging tile is not in the room the robot
          stands in (it cannot see it through the walls), ``Under`` when the robot's
          RFID reader is on it, else the side of the charging tile.
        * DoorwayDir: the side of the doorway tile on the robot's side of the wall;
          when the robot stands on that tile, the side of the doorway tile beyond it
          (so ``Front`` only when facing straight through the opening).

        Both are computed by the module's feature functions (:func:`charge_tile_dir`,
        :func:`doorway_dir`) from the quantities the robot perceives, which here come
        from the geometry (:meth:`door_posts`, :meth:`charger_sighting`); the robot's
        perception measures the same quantities and calls the same functions.

        Table 1.1's policy always reaches the charger: each ``F`` taken on ``Front``
        is legal (a target within 22.5 degrees of a straight heading is more rows or
        columns ahead than aside, and of a diagonal one is ahead in both axes, so the
        next tile lies between the robot and the target in the same rectangle) and
        shortens the Euclidean distance to the target; a turn toward ``Left``/``Right``
        moves the target's relative bearing 45 degrees toward the heading without
        crossing to the other side, so at most four turns come between moves; and on
        the doorway tile ``Front`` means the straight move into the other room. (The
        path is not always a shortest one; docs/seed-notes.md says why a 45-degree
        cone, which would be, is not used.)
        """
        features = self._features.get(config)
        if features is None:
            posts = self.door_posts(config.tile)
            features = (
                charge_tile_dir(config.heading, self.charger_sighting(config.tile, posts)),
                doorway_dir(config.heading, posts),
            )
            self._features[config] = features
        return features

    def door_posts(self, tile: tuple[int, int]) -> tuple[PostOffset, PostOffset]:
        """The two door posts' offsets from ``tile``'s centre, in half tiles, sorted.

        The posts stand on :attr:`door_corners`, the corners at the two ends of the
        doorway's edge (listed in increasing order, so the offsets are sorted).
        """
        (c0, r0), (c1, r1) = self.door_corners
        x, y = 2 * tile[0] + 1, 2 * tile[1] + 1
        return ((2 * c0 - x, 2 * r0 - y), (2 * c1 - x, 2 * r1 - y))

    def charger_sighting(
        self, tile: tuple[int, int], posts: tuple[PostOffset, PostOffset]
    ) -> ChargerSighting:
        """What a robot on ``tile`` senses of the charging tile (the room test by the
        door posts, :func:`in_robot_room`)."""
        if tile == self.charger:
            return "under"
        target = offset(self.charger, tile)
        return target if in_robot_room(wall_line(posts), target) else "other room"

    def propositional(self, config: TwoRoomsConfig) -> tuple[tuple[str, Any], ...]:
        """Tile (the RFID tag id under the robot) and Facing (1.1.3)."""
        return (("Tile", self._tag[config.tile]), ("Facing", HEADINGS[config.heading]))

    # ---------------------------------------------------------- the domain
    @classmethod
    def default(cls, variant: str | None = None) -> Self:
        """The rebuilt Figure 1.1: two 5 x 10 rooms side by side (100 tiles).

        The doorway is on the 5th row from the north (row 4) and the charger at
        ``(9, 5)`` in the east room, where the path from the doorway turns right and
        then back left, so the two training starts meet all seven descriptors; the
        robot starts in the north-west corner facing east.
        """
        return cls("east-west", ((5, 10), (5, 10)), 4, (9, 5), (0, 0), "E", variant=variant)

    def with_start(self, tile: tuple[int, int], heading: str) -> Self:
        """Return the same rooms with another start tile and heading."""
        document = {**self.to_json(), "start": list(tile), "heading": heading}
        return type(self).from_json(document, self.variant)

    def starts(self) -> Iterator[Self]:
        """Every start of these rooms: each tile but the charger, each heading."""
        for tile in self.tiles:
            if tile != self.charger:
                for heading in HEADINGS:
                    yield self.with_start(tile, heading)

    @classmethod
    def training_examples(cls, variant: str | None = None) -> list[Self]:
        """The two starts of 1.1.6 in the default rooms: the upper left corner facing
        east, and on the west wall 6 tiles down (row 5) facing south."""
        rooms = cls.default(variant)
        return [rooms, rooms.with_start((0, 5), "S")]

    @classmethod
    def random(cls, rng: np.random.Generator, size: int, variant: str | None = None) -> Self:
        """Each room side drawn in ``2..size``; orientation, doorway, charger (any
        tile) and start (any other tile, any heading) drawn uniformly."""
        check_size(cls, size)
        orientation = ORIENTATIONS[int(rng.integers(2))]
        sides = [int(v) for v in rng.integers(2, size + 1, size=4)]
        rooms = ((sides[0], sides[1]), (sides[2], sides[3]))
        along = 1 if orientation == "east-west" else 0
        doorway = int(rng.integers(min(rooms[0][along], rooms[1][along])))
        layout = cls(orientation, rooms, doorway, (0, 0), (0, 0), "N", variant=variant)
        charger = layout.tiles[int(rng.integers(len(layout.tiles)))]
        others = [tile for tile in layout.tiles if tile != charger]
        start = others[int(rng.integers(len(others)))]
        heading = HEADINGS[int(rng.integers(8))]
        return cls(orientation, rooms, doorway, charger, start, heading, variant=variant)

    def size(self) -> int:
        """The size parameter: the longest side of either room, in tiles."""
        return max(max(side) for side in self.sizes)

    def to_json(self) -> dict[str, Any]:
        """The module docstring's document."""
        return {
            "orientation": self.orientation,
            "rooms": [list(size) for size in self.sizes],
            "doorway": self.doorway,
            "charger": list(self.charger),
            "start": list(self.start_tile),
            "heading": HEADINGS[self.heading],
            "tags": list(self.tags),
        }

    @classmethod
    def from_json(cls, document: dict[str, Any], variant: str | None = None) -> Self:
        """Inverse of :meth:`to_json` (``tags`` may be left out)."""
        tags = require(document, "tags", list) if "tags" in document else None
        return cls(
            require(document, "orientation", str),
            require(document, "rooms", list),
            require(document, "doorway", int),
            require(document, "charger", list),
            require(document, "start", list),
            require(document, "heading", str),
            tags,
            variant,
        )

    def relabelled(self, rng: np.random.Generator) -> tuple[Self, Callable[[Any], Any]]:
        """Give every tile's RFID tag a fresh random value; poses map to themselves."""
        numbers = rng.choice(10 * len(self.tags), size=len(self.tags), replace=False)
        document = {**self.to_json(), "tags": [f"R{int(n)}" for n in numbers]}
        return type(self).from_json(document, self.variant), lambda config: config

    # ---------------------------------------------------------------- counts
    @classmethod
    def count(cls, size: int | None = None, **options: Any) -> dict[str, int]:
        """``states`` (robot poses) and ``initial`` (poses off the charger), by
        enumeration of the poses reachable from the start.

        Args:
            size: ``None`` for the default instance (1.1.3 and 1.1.6: 800 states,
                792 starts); else two ``size`` x ``size`` rooms side by side.
        """
        if size is None:
            world = cls.default()
        else:
            check_size(cls, size)
            world = cls("east-west", ((size, size), (size, size)), 0, (size, 0), (0, 0), "E")
        states = reachable(world, [world.start()], [a.name for a in world.actions])
        return {
            "states": len(states),
            "initial": sum(not world.is_goal(config) for config in states),
        }

    def optimum(self) -> int | None:
        """The least number of actions to the charger, by breadth-first search."""
        return shortest_solution(self)


def _room_sizes(rooms: Any) -> tuple[tuple[int, int], tuple[int, int]]:
    valid = (
        isinstance(rooms, list | tuple)
        and len(rooms) == 2
        and all(
            isinstance(room, list | tuple)
            and len(room) == 2
            and all(isinstance(v, int) and not isinstance(v, bool) and v >= 1 for v in room)
            for room in rooms
        )
    )
    if not valid:
        raise InvalidInstanceError(
            f"rooms {rooms!r} must be two [width, height] pairs of positive integers"
        )
    return ((rooms[0][0], rooms[0][1]), (rooms[1][0], rooms[1][1]))
