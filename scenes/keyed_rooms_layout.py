"""Where a keyed-rooms instance's tiles, tags and walls are in the MuJoCo world.

One-metre floor tiles, rooms placed by :func:`worlds.keyed_rooms_layouts.place_rooms`,
symbolic rows growing south as in :mod:`worlds.grid`. Every floor tile carries an RFID tag
(a site ``rfid_tag_k<room>_<x>_<y>`` at its centre); the tile beyond the last exit is the
outside tile ``rfid_tag_outside``, walled on its three other sides. Walls of
:data:`WALL_HEIGHT` stand around every room, one box per tile edge, open where a door is.
"""

from __future__ import annotations

from dataclasses import dataclass

from dm_control import mjcf

from robot_model import TILE_SIZE
from robot_model.tiles import tile_centre
from worlds.grid import HEADINGS, STEPS
from worlds.keyed_rooms import KeyedRooms

WALL_HEIGHT = 2.0
"""Height of the walls, metres (the head cameras are about 0.86 m up)."""
WALL_THICKNESS = 0.1
"""Thickness of the walls, metres."""
TAG_PREFIX = "rfid_tag_"
"""Site-name prefix of the floor tags."""
OUTSIDE_TAG = "outside"
"""Tag value of the tile beyond the last exit."""


@dataclass(frozen=True)
class Placement:
    """Where an instance's tiles are in the MuJoCo world.

    Attributes:
        offsets: Each room's global ``(column, row)`` offset.
        rows: Rows of the bounding box of the rooms and the outside tile.
        columns: Its columns.
        column0: Global column of the bounding box's west edge.
        row0: Global row of its north edge.
    """

    offsets: tuple[tuple[int, int], ...]
    rows: int
    columns: int
    column0: int
    row0: int

    @classmethod
    def of(cls, world: KeyedRooms) -> Placement:
        """Return the placement of ``world``'s rooms and outside tile."""
        cells = [outside_cell(world)]
        for room, (c, r) in zip(world.rooms, world.offsets, strict=True):
            cells += [(c, r), (c + room.width - 1, r + room.height - 1)]
        column0, row0 = min(c for c, _ in cells), min(r for _, r in cells)
        rows = max(r for _, r in cells) - row0 + 1
        columns = max(c for c, _ in cells) - column0 + 1
        return cls(world.offsets, rows, columns, column0, row0)

    def global_tile(self, room: int, tile: tuple[int, int]) -> tuple[int, int]:
        """Return the global ``(column, row)`` of a room's 1-based tile."""
        c, r = self.offsets[room]
        return (c + tile[0] - 1, r + tile[1] - 1)

    def arena_tile(self, cell: tuple[int, int]) -> tuple[int, int]:
        """Return the :mod:`scenes.arena` tile of a global cell."""
        return (cell[0] - self.column0, self.rows - 1 - (cell[1] - self.row0))

    def centre(self, cell: tuple[int, int]) -> tuple[float, float]:
        """Return the world ``(x, y)`` of a global cell's centre, metres."""
        return tile_centre(*self.arena_tile(cell))


def outside_cell(world: KeyedRooms) -> tuple[int, int]:
    """Return the global cell of the outside tile, beyond the last room's exit door."""
    door = world.rooms[-1].exit
    c, r = world.offsets[-1]
    dc, dr = STEPS[HEADINGS.index(door.heading)]
    return (c + door.tile[0] - 1 + dc, r + door.tile[1] - 1 + dr)


def add_floor_tags(body: mjcf.Element, world: KeyedRooms, place: Placement) -> None:
    """Add the RFID tag of every floor tile and of the outside tile."""
    tags = [
        (f"k{index}_{x}_{y}", place.global_tile(index, (x, y)))
        for index, room in enumerate(world.rooms)
        for x in range(1, room.width + 1)
        for y in range(1, room.height + 1)
    ]
    tags.append((OUTSIDE_TAG, outside_cell(world)))
    for name, cell in tags:
        body.add(
            "site",
            name=f"{TAG_PREFIX}{name}",
            type="cylinder",
            pos=(*place.centre(cell), 0.001),
            size=(0.03, 0.001),
            group=4,
        )


def _edge(cell: tuple[int, int], heading: str) -> tuple[tuple[float, float], str]:
    """The midpoint (global cell units, corner coordinates) and axis of a cell's edge."""
    dc, dr = STEPS[HEADINGS.index(heading)]
    x, y = cell[0] + 0.5 + 0.5 * dc, cell[1] + 0.5 + 0.5 * dr
    return (x, y), ("ns" if dc else "ew")


def add_walls(body: mjcf.Element, world: KeyedRooms, place: Placement) -> None:
    """Add one wall box per room (and outside tile) edge, except the door edges."""
    openings = set()
    for index, room in enumerate(world.rooms):
        openings.add(_edge(place.global_tile(index, room.exit.tile), room.exit.heading)[0])
    cells = [
        place.global_tile(i, (x, y))
        for i, room in enumerate(world.rooms)
        for x in range(1, room.width + 1)
        for y in range(1, room.height + 1)
    ]
    cells.append(outside_cell(world))
    occupied = set(cells)
    edges = {}
    for cell in cells:
        for heading in ("N", "E", "S", "W"):
            dc, dr = STEPS[HEADINGS.index(heading)]
            middle, axis = _edge(cell, heading)
            neighbour = (cell[0] + dc, cell[1] + dr)
            same_room = neighbour in occupied and _room_of(world, place, cell) == _room_of(
                world, place, neighbour
            )
            if middle not in openings and not same_room:
                edges[middle] = axis
    for number, (middle, axis) in enumerate(sorted(edges.items())):
        x = (middle[0] - place.column0) * TILE_SIZE
        y = (place.rows - (middle[1] - place.row0)) * TILE_SIZE
        half = 0.5 * TILE_SIZE + 0.5 * WALL_THICKNESS
        size = (0.5 * WALL_THICKNESS, half) if axis == "ns" else (half, 0.5 * WALL_THICKNESS)
        body.add(
            "geom",
            name=f"wall_{number}",
            type="box",
            material="wall",
            pos=(x, y, 0.5 * WALL_HEIGHT),
            size=(*size, 0.5 * WALL_HEIGHT),
        )


def _room_of(world: KeyedRooms, place: Placement, cell: tuple[int, int]) -> int:
    """The room containing a global cell; ``len(rooms)`` for the outside tile."""
    for index, room in enumerate(world.rooms):
        c, r = place.offsets[index]
        if room.contains((cell[0] - c + 1, cell[1] - r + 1)):
            return index
    return len(world.rooms)
