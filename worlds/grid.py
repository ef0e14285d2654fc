"""Tile-grid geometry shared by the grid worlds (``two_rooms``, ``keyed_rooms``).

Coordinates are tile indices ``(column, row)``: columns grow to the east, rows grow to
the south, as in the seed's figures, where the upper left tile is the north-west one
(``two_rooms`` counts from 0; ``keyed_rooms`` from 1, as Table 5.24 does; only
differences of coordinates matter here). Each tile is one unit square; a tile's centre is
at its integer coordinates. Headings are compass directions numbered clockwise from
north in steps of 45 degrees (``0`` = N, ``1`` = NE, ... ``7`` = NW); the four-heading
world uses only the even ones (N, E, S, W).

The robot-relative directions below are what the robot perceives of a target tile:
its bearing from the robot's tile centre, compared with the robot's heading.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from worlds.errors import InvalidInstanceError

#: Compass names of the eight headings, clockwise from north.
HEADINGS = ("N", "NE", "E", "SE", "S", "SW", "W", "NW")

#: One tile step ``(columns, rows)`` for each heading (rows grow to the south).
STEPS: tuple[tuple[int, int], ...] = (
    (0, -1),
    (1, -1),
    (1, 0),
    (1, 1),
    (0, 1),
    (-1, 1),
    (-1, 0),
    (-1, -1),
)

#: Where an eight-heading robot sees a target (:func:`cone_side`).
Side = Literal["Front", "Left", "Right"]
#: Where a four-heading robot sees a target (:func:`half_plane_side`).
HalfPlaneSide = Literal["forward", "left", "right"]


def heading_index(name: str) -> int:
    """Return the heading number of a compass name (``"N"`` -> 0, ``"SW"`` -> 5).

    Raises:
        InvalidInstanceError: If ``name`` is not one of :data:`HEADINGS`.
    """
    if name not in HEADINGS:
        raise InvalidInstanceError(f"heading {name!r} is not one of {', '.join(HEADINGS)}")
    return HEADINGS.index(name)


def ahead(tile: tuple[int, int], heading: int) -> tuple[int, int]:
    """Return the tile one step from ``tile`` in direction ``heading`` (0..7)."""
    dc, dr = STEPS[heading]
    return (tile[0] + dc, tile[1] + dr)


def cross_and_dot(heading: int, vector: tuple[int, int]) -> tuple[int, int]:
    """Return the cross and dot products of the heading step with ``vector``.

    The cross product is positive when ``vector`` points to the robot's right,
    negative to its left, zero when it lies on the heading's line.
    """
    hc, hr = STEPS[heading]
    vc, vr = vector
    return hc * vr - hr * vc, hc * vc + hr * vr


def cone_side(heading: int, vector: tuple[int, int]) -> Side:
    """Return where a target at ``vector`` (tiles) lies for a robot facing ``heading``.

    ``"Front"`` when the bearing of the target lies within 22.5 degrees of the heading
    (``|cross| < dot * tan(22.5°)``, tested exactly in integers as
    ``(|cross| + dot)^2 < 2 dot^2``; no integer vector lies exactly on the edge);
    otherwise ``"Left"`` when it is to the left *or directly behind*, ``"Right"`` when
    it is to the right. ``vector`` must not be ``(0, 0)``.

    Each F inside the cone shortens the distance (by at least ``2|v|cos(22.5°) - √2 > 0``
    for ``|v| >= 1``) and each turn brings the bearing 45 degrees closer without
    crossing to the other side, so following F/L/R reaches the target.
    """
    cross, dot = cross_and_dot(heading, vector)
    if dot > 0 and (abs(cross) + dot) ** 2 < 2 * dot * dot:
        return "Front"
    return "Right" if cross > 0 else "Left"


@dataclass(frozen=True, slots=True)
class Rect:
    """An axis-aligned rectangle of tiles (a room's floor).

    Attributes:
        column: Column of the north-west tile.
        row: Row of the north-west tile.
        width: Number of columns (east-west extent), at least 1.
        height: Number of rows (north-south extent), at least 1.
    """

    column: int
    row: int
    width: int
    height: int

    def contains(self, tile: tuple[int, int]) -> bool:
        """Whether ``tile`` is a floor tile of the rectangle."""
        return (
            self.column <= tile[0] < self.column + self.width
            and self.row <= tile[1] < self.row + self.height
        )

    def tiles(self) -> list[tuple[int, int]]:
        """The rectangle's tiles in row-major order (north to south, west to east)."""
        return [
            (self.column + c, self.row + r) for r in range(self.height) for c in range(self.width)
        ]

    def overlaps(self, other: Rect) -> bool:
        """Whether the two rectangles share a tile."""
        return (
            self.column < other.column + other.width
            and other.column < self.column + self.width
            and self.row < other.row + other.height
            and other.row < self.row + self.height
        )


def half_plane_side(heading: int, vector: tuple[int, int]) -> HalfPlaneSide:
    """Return where a target at ``vector`` lies for a four-heading robot.

    ``"forward"`` when the target is strictly ahead (in the open half-plane in front
    of the robot, at any sideways offset); otherwise ``"left"`` when it is to the left
    or directly behind, ``"right"`` when to the right. ``vector`` must not be
    ``(0, 0)``.
    """
    cross, dot = cross_and_dot(heading, vector)
    if dot > 0:
        return "forward"
    return "right" if cross > 0 else "left"


def approach_side(heading: int, target: tuple[int, int], through: int) -> HalfPlaneSide:
    """Return how a four-heading robot should move to leave through a door.

    The door is in front of the ``target`` tile (a vector from the robot, in tiles),
    crossed by driving in direction ``through``. The robot first drives onto the
    door's line (the row or column through ``target`` along ``through``), then along
    it: ``"forward"`` when driving ahead gets closer to that line, or runs along it
    toward the door; otherwise the side to turn to (``"left"`` also for turning
    around).
    """
    cross, dot = cross_and_dot(heading, STEPS[through])
    offset_cross, offset_dot = cross_and_dot(heading, target)
    if dot == 0:  # the door's line crosses the robot's path
        if offset_dot > 0:
            return "forward"
        return "right" if cross > 0 else "left"
    if offset_cross != 0:  # not yet on the door's line: turn toward it
        return "right" if offset_cross > 0 else "left"
    return "forward" if dot > 0 else "left"


def offset(target: tuple[int, int], origin: tuple[int, int]) -> tuple[int, int]:
    """Return the vector ``(columns, rows)`` from tile ``origin`` to tile ``target``."""
    return (target[0] - origin[0], target[1] - origin[1])
