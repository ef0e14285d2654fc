"""The exit door of a keyed room, found from the door plates the cameras see (seed 5.6).

Each exit door has two painted plates of its colour flanking its opening, standing out of
the wall face into the room it leads out of: their faces lie 0.05 to 0.1 m inside the
wall's line (the tile edge). A plate is placed on the robot's map of its room from the
robot's tile, as an offset in tile units (:meth:`perception.keyed_rooms.Seen.tile_offset`).
That offset carries the heading error of the IMU, which the walls keep to about 2 degrees
(docs/noise.md): 0.17 m at 5 m, more than a plate's depth inside its wall. So a plate is
not tested against the room's tiles but against the bands of its walls
(:data:`PLATE_SLACK` either side of each wall line); a door is two plates of one colour in
the band of one wall (:func:`exit_door`).

The other plates the robot can see are those of the previous room's exit door, which is
this room's entry: they stand just beyond the entry wall, by its opening, and are seen over
or through its shut panel. They locate a door on the entry tile leading back out of the
room, which is not this room's exit (the exit is never on the entry's wall), and are left
out. Plates of later rooms, seen through an open exit door, stand a tile or more beyond
the exit wall.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from perception.keyed_rooms import Seen
from robot_model import TILE_SIZE

PLATE_SLACK = 0.3
"""Half-width of a wall's band, in which a plate seen belongs to a door of that wall, tile
units: the plate's 0.05 to 0.1 m inside the wall line, plus 0.2 m of heading error's
displacement (2.3 degrees at 5 m)."""
PLATE_PAIR_SPAN = (0.5, 1.6)
"""Least and largest distance between a door's two plates as seen, tile units: they stand
0.85 m apart; one plate seen far off and edge-on can come out as two clusters some 0.15 m
apart along the ray (its front and its side, at depths some sigmas apart), which are no
door, while each of them and the other plate locate the same door."""


def door_from_plates(
    first: tuple[float, float], second: tuple[float, float]
) -> tuple[tuple[int, int], int]:
    """Locate a door from its two plates (tile-unit offsets of their visible faces).

    The plates stand on the room's side of the wall, either side of the opening; the
    wall runs along the axis on which they differ.

    Returns:
        The vector to the tile in front of the door and the heading through it
        (0 N, 2 E, 4 S, 6 W).
    """
    middle = (0.5 * (first[0] + second[0]), 0.5 * (first[1] + second[1]))
    across = 0 if abs(first[0] - second[0]) < abs(first[1] - second[1]) else 1
    value = middle[across]
    side = 1.0 if value > 0 else -1.0
    vector = [0, 0]
    vector[across] = round(value - 0.5 * side)
    vector[1 - across] = round(middle[1 - across])
    through = (2 if side > 0 else 6) if across == 0 else (4 if side > 0 else 0)
    return (vector[0], vector[1]), through


def walls_near(place: tuple[float, float], size: tuple[int, int]) -> frozenset[int]:
    """The walls of a room in whose band a point stands.

    Args:
        place: The point on the room's map, ``(x, y)`` in tile units (tile ``(1, 1)``'s
            centre is ``(1, 1)``; ``y`` grows south).
        size: The room's ``(columns, rows)``.

    Returns:
        The headings out of the room through those walls (0 N, 2 E, 4 S, 6 W).
    """
    (x, y), (columns, rows) = place, size
    lines = {0: (y, 0.5, x, columns), 4: (y, rows + 0.5, x, columns)}
    lines |= {6: (x, 0.5, y, rows), 2: (x, columns + 0.5, y, rows)}
    return frozenset(
        heading
        for heading, (across, line, along, length) in lines.items()
        if abs(across - line) <= PLATE_SLACK
        and 0.5 - PLATE_SLACK <= along <= length + 0.5 + PLATE_SLACK
    )


def exit_door(
    plates: Sequence[Seen],
    size: tuple[int, int],
    tile: tuple[int, int],
    entry: tuple[tuple[int, int], int] | None,
) -> tuple[tuple[int, int], int, str] | None:
    """The exit door of the robot's room, from the plates seen.

    Args:
        plates: The plates seen (offsets from the robot's tile centre).
        size: The room's ``(columns, rows)``.
        tile: The robot's ``(x, y)`` tile, 1-based.
        entry: The room's entry door, its tile and the heading out of the room through it
            (0 N, 2 E, 4 S, 6 W), or ``None`` for the first room.

    Returns:
        The vector from the robot's tile to the tile in front of the door, the heading
        through the door and its colour; ``None`` unless exactly one door is seen (by one
        pair of plates or more).
    """
    offsets = [plate.tile_offset(TILE_SIZE) for plate in plates]
    walls = [walls_near((tile[0] + east, tile[1] + south), size) for east, south in offsets]
    doors = set()
    for i, first in enumerate(plates):
        for j in range(i + 1, len(plates)):
            if plates[j].colour != first.colour or not walls[i] & walls[j]:
                continue
            if not PLATE_PAIR_SPAN[0] <= math.dist(offsets[i], offsets[j]) <= PLATE_PAIR_SPAN[1]:
                continue
            vector, through = door_from_plates(offsets[i], offsets[j])
            door_tile = (tile[0] + vector[0], tile[1] + vector[1])
            inside = 1 <= door_tile[0] <= size[0] and 1 <= door_tile[1] <= size[1]
            if inside and (door_tile, through) != entry:
                doors.add((vector, through, first.colour))
    return doors.pop() if len(doors) == 1 else None
