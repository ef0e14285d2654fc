"""Correcting the odometry along the way from the floor tiles' RFID tags the base passes.

Every floor tile carries an RFID tag at its centre, and the base's reader reports the
tag within its read range (a circle of radius ``radius`` on the floor around the tag;
the tiles are larger than two radii, so between two tags the reader reports none). The
tag read says which tile the robot is on but not where on it; the *moments* the read
changes say more. While an F drives, :class:`TagWatch` reads the tag every control
period and records each change with the odometry's position then: the midpoint of the
last period's position and this one's (which removes the half period the change waits
for on average), moved on by the odometry's lag behind the reader (:data:`ODOMETRY_LAG`).
Leaving the start tile's tag, the reader is ``radius`` past its
centre along the way; reaching the next tile's tag, ``radius`` before it (less, by the
lateral offset from the line of the centres, which the odometry estimates). The
differences, along the way, are the odometry's along-track error, which the range
finders cannot see when no wall stands across the way (:mod:`skills.base.landmarks`).

A read that names neither tile of the move (a misread tag) or a change that puts the
odometry further off than :data:`MAX_ALONG_ERROR` is not used: a wrong fix would move
the robot, while a skipped one only leaves the error to the next.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from skills.base.odometry import Odometry
from skills.errors import SkillParameterError
from skills.result import SkillOutcome
from skills.runner import Skill

Tile = tuple[int, int]
TileReader = Callable[[], Tile | None]
"""Reads the base's RFID reader: the ``(col, row)`` of the tile whose tag is in range, or
``None`` (no tag in range, or an unknown one)."""

ODOMETRY_LAG: float = 0.79
"""How far the odometry's position lags the tag reader's while driving, in control
periods of travel (measured with ideal sensors: the odometry trails the base by 0.79 of
the last period's travel at every speed, and catches up at rest)."""

MAX_ALONG_ERROR: float = 0.1
"""Largest along-track error a crossing is believed to measure, metres."""

TAG_GAIN: float = 0.5
"""Fraction of the measured along-track error removed per F."""

MAX_TAG_STEP: float = 0.02
"""Largest along-track correction of one F, metres."""


@dataclass(frozen=True)
class FloorTags:
    """The base's view of the floor tags: its reader and its read range on the floor.

    Attributes:
        read_tile: The base's RFID reader, as a tile.
        radius: Read range of the reader on the floor around a tag, metres.

    Raises:
        SkillParameterError: If the radius is not positive.
    """

    read_tile: TileReader
    radius: float

    def __post_init__(self) -> None:
        if self.radius <= 0.0:
            raise SkillParameterError(f"radius must be positive, got {self.radius}")


@dataclass(frozen=True)
class Crossing:
    """The reader leaving or reaching a tag's range.

    Attributes:
        tile: The tile of the tag.
        reached: True when the tag came into range, False when it left.
        x: Odometry x at the change, metres.
        y: Odometry y at the change, metres.
    """

    tile: Tile
    reached: bool
    x: float
    y: float


class TagWatch:
    """A skill that runs ``skill`` and records the tag reads' changes meanwhile.

    Args:
        skill: The skill (an F's drive).
        read_tile: The base's RFID reader.
        odometry: The pose estimate the skill updates.
    """

    def __init__(self, skill: Skill, read_tile: TileReader, odometry: Odometry) -> None:
        self.skill = skill
        self.read_tile = read_tile
        self.odometry = odometry
        self.crossings: list[Crossing] = []
        self._tile: Tile | None = None
        self._position = (odometry.x, odometry.y)

    def start(self) -> None:
        """Starts the skill and reads the tag the robot starts on."""
        self.skill.start()
        self.crossings = []
        self._tile = self.read_tile()
        self._position = (self.odometry.x, self.odometry.y)

    def control(self, time: float) -> SkillOutcome | None:
        """Runs one control period of the skill, then reads the tag."""
        outcome = self.skill.control(time)
        tile = self.read_tile()
        position = (self.odometry.x, self.odometry.y)
        if tile != self._tile:
            now, before = 0.5 + ODOMETRY_LAG, 0.5 - ODOMETRY_LAG
            x = now * position[0] + before * self._position[0]
            y = now * position[1] + before * self._position[1]
            if self._tile is not None:
                self.crossings.append(Crossing(self._tile, False, x, y))
            if tile is not None:
                self.crossings.append(Crossing(tile, True, x, y))
            self._tile = tile
        self._position = position
        return outcome

    def stop(self) -> None:
        """Stops the skill."""
        self.skill.stop()


def along_error(
    crossings: list[Crossing],
    start: tuple[float, float],
    end: tuple[float, float],
    tiles: tuple[Tile, Tile],
    radius: float,
) -> float | None:
    """Measure the odometry's along-track error of one F from its tag crossings.

    Args:
        crossings: The crossings recorded while driving.
        start: Centre of the start tile (odometry frame), metres.
        end: Centre of the tile driven to, metres.
        tiles: ``(start tile, end tile)``.
        radius: Read range of the reader on the floor, metres.

    Returns:
        The mean of the crossings' errors (estimated minus true position along the
        way, metres), or ``None`` if no crossing could be used.

    Raises:
        SkillParameterError: If the centres coincide.
    """
    length = math.dist(start, end)
    if length == 0.0:
        raise SkillParameterError("an F between two tiles with the same centre")
    ux, uy = (end[0] - start[0]) / length, (end[1] - start[1]) / length
    errors = []
    for crossing in crossings:
        if crossing.tile not in tiles or crossing.reached != (crossing.tile == tiles[1]):
            continue
        centre = start if crossing.tile == tiles[0] else end
        dx, dy = crossing.x - centre[0], crossing.y - centre[1]
        along, lateral = dx * ux + dy * uy, -dx * uy + dy * ux
        if abs(lateral) >= radius:
            continue
        expected = math.sqrt(radius * radius - lateral * lateral)
        error = along - (expected if not crossing.reached else -expected)
        if abs(error) <= MAX_ALONG_ERROR:
            errors.append(error)
    return sum(errors) / len(errors) if errors else None


def correct_along(
    odometry: Odometry, error: float, start: tuple[float, float], end: tuple[float, float]
) -> float:
    """Remove part of a measured along-track ``error`` (metres) from the odometry.

    Returns:
        The correction applied, metres along the way from ``start`` to ``end``.
    """
    step = max(-MAX_TAG_STEP, min(MAX_TAG_STEP, TAG_GAIN * error))
    length = math.dist(start, end)
    odometry.x -= step * (end[0] - start[0]) / length
    odometry.y -= step * (end[1] - start[1]) / length
    return step
