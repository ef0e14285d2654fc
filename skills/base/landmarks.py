"""Correcting the odometry from walls the range finders sense, so the base does not drift.

Dead reckoning drifts: the IMU heading with its gyro's bias, the position with wheel
slip. In the tile worlds every wall stands on a tile edge, axis-aligned, its face
:data:`WALL_FACE_OFFSET` from the edge line (``scenes.arena``). At rest after an action
the robot reads its eight range finders (45 degrees apart); three neighbouring rays
whose hits lie on one straight line, the middle one meeting it square (the outer two
then reach it at equal distances, ``sqrt(2)`` times the middle one's, since the robot's
heading is on the 45-degree grid), have found a wall. The wall's direction, which must
be a multiple of 90 degrees, tells the heading error; the perpendicular ray's distance
to a face that must stand on a tile edge tells the position error across the wall.
Both corrections are applied with a gain below one, which averages the range finders'
noise over successive fixes. A hit that fits no wall (a door post, a table leg, a
person) makes no line of three and corrects nothing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from robot_model.specs import RANGEFINDER_NAMES, RANGEFINDER_RADIUS, TILE_SIZE
from skills.base.io import BaseIO
from skills.base.odometry import Odometry

WALL_FACE_OFFSET: float = 0.05
"""Distance of a wall face from its tile edge line, metres (half a 0.1 m wall)."""

COLLINEAR_TOLERANCE: float = 0.01
"""Largest distance of the middle hit from the line through the outer two, metres: a
diagonal ray cut short by a door post on a tile corner (0.1 m radius, 0.05 m proud of the
wall) moves it about 0.015 m."""

SPAN_TOLERANCE: float = 0.05
"""Allowed difference between the outer rays' distances, and from ``sqrt(2)`` times the
middle one's, metres, per metre of the middle distance plus one."""

MAX_HEADING_ERROR: float = math.radians(4.0)
"""Largest wall tilt from the axes that is read as heading error, radians."""

MAX_POSITION_ERROR: float = 0.15
"""Largest face offset from a tile edge that is read as position error, metres."""

HEADING_GAIN: float = 0.3
"""Fraction of a measured heading error removed per fix."""

POSITION_GAIN: float = 0.5
"""Fraction of a measured position error removed per fix."""

MAX_HEADING_STEP: float = math.radians(0.2)
"""Largest heading correction of one fix, radians: drift is slow, and a small step keeps the
next motion's start smooth while an outlier fix does little harm."""

MAX_POSITION_STEP: float = 0.003
"""Largest position correction of one fix along each axis, metres (a lateral step is what a
differential drive corrects slowest)."""

RAY_STEP: float = 2.0 * math.pi / len(RANGEFINDER_NAMES)
"""Angle between neighbouring range finders, radians."""

SCANS: int = 24
"""Readings of each range finder averaged per fix, at rest (a 15 Hz scanner would take 1.6 s;
the simulation does not spend that time)."""


@dataclass(frozen=True)
class WallFix:
    """What the range finders measured against the walls at one rest pose.

    Attributes:
        heading_error: Estimated minus true heading, radians (``None``: no wall seen).
        x_error: Estimated minus true x, metres (``None``: no wall across x seen).
        y_error: Estimated minus true y, metres (``None``: no wall across y seen).
    """

    heading_error: float | None
    x_error: float | None
    y_error: float | None


def _nearest_axis_offset(angle: float) -> float:
    """Return ``angle`` minus the nearest multiple of 90 degrees, radians."""
    quarter = 0.5 * math.pi
    return angle - round(angle / quarter) * quarter


def _square_on(before: float, middle: float, after: float) -> bool:
    """Whether three rays' distances (metres) fit a wall the middle ray meets square."""
    tolerance = SPAN_TOLERANCE * (1.0 + middle)
    return (
        abs(before - after) < tolerance
        and abs(0.5 * (before + after) / math.sqrt(2.0) - middle) < tolerance
    )


def _median(values: list[float]) -> float | None:
    if not values:
        return None
    ordered = sorted(values)
    middle = len(ordered) // 2
    return ordered[middle] if len(ordered) % 2 else 0.5 * (ordered[middle - 1] + ordered[middle])


def wall_fix(ranges: list[float], x: float, y: float, heading: float) -> WallFix:
    """Measure the pose error against axis-aligned walls on tile edges.

    Args:
        ranges: The range finder readings in :data:`RANGEFINDER_NAMES` order, metres
            (``-1``: no hit).
        x: Estimated x, metres.
        y: Estimated y, metres.
        heading: Estimated heading, radians.

    Returns:
        The errors measured (medians over every wall seen).
    """
    distances = [reading + RANGEFINDER_RADIUS for reading in ranges]
    points = [
        None
        if reading < 0.0
        else (
            x + distance * math.cos(heading + i * RAY_STEP),
            y + distance * math.sin(heading + i * RAY_STEP),
        )
        for i, (reading, distance) in enumerate(zip(ranges, distances, strict=True))
    ]
    tilts: list[float] = []
    offsets: tuple[list[float], list[float]] = ([], [])
    count = len(points)
    for i in range(count):
        before, middle, after = points[i - 1], points[i], points[(i + 1) % count]
        if before is None or middle is None or after is None:
            continue
        if not _square_on(distances[i - 1], distances[i], distances[(i + 1) % count]):
            continue
        dx, dy = after[0] - before[0], after[1] - before[1]
        length = math.hypot(dx, dy)
        off_line = abs(dx * (middle[1] - before[1]) - dy * (middle[0] - before[0])) / length
        tilt = _nearest_axis_offset(math.atan2(dy, dx))
        if off_line > COLLINEAR_TOLERANCE or abs(tilt) > MAX_HEADING_ERROR:
            continue
        tilts.append(tilt)
        across = 0 if abs(dx) < abs(dy) else 1  # the wall's normal axis
        ray = math.cos(heading + i * RAY_STEP) if across == 0 else math.sin(heading + i * RAY_STEP)
        if abs(ray) < math.cos(MAX_HEADING_ERROR):
            continue  # the middle ray meets the wall at a slant: its distance is not exact
        side = 1.0 if ray > 0 else -1.0
        face = middle[across]
        edge = round((face + side * WALL_FACE_OFFSET) / TILE_SIZE) * TILE_SIZE
        error = face - (edge - side * WALL_FACE_OFFSET)
        if abs(error) <= MAX_POSITION_ERROR:
            offsets[across].append(error)
    return WallFix(_median(tilts), _median(offsets[0]), _median(offsets[1]))


def relocalise(base_io: BaseIO, odometry: Odometry) -> WallFix:
    """Correct the odometry (and the IMU's heading) from the walls in sight, at rest.

    An ideal IMU has no heading error: then only the position is corrected.

    Returns:
        The fix measured before the correction.
    """
    ranges = [_mean_reading(base_io, i) for i in range(len(RANGEFINDER_NAMES))]
    fix = wall_fix(ranges, odometry.x, odometry.y, odometry.heading)
    if fix.heading_error is not None:
        correction = _clamp(HEADING_GAIN * fix.heading_error, MAX_HEADING_STEP)
        if base_io.correct_heading(correction):
            odometry.heading -= correction
    if fix.x_error is not None:
        odometry.x -= _clamp(POSITION_GAIN * fix.x_error, MAX_POSITION_STEP)
    if fix.y_error is not None:
        odometry.y -= _clamp(POSITION_GAIN * fix.y_error, MAX_POSITION_STEP)
    return fix


def _mean_reading(base_io: BaseIO, index: int) -> float:
    """The mean of :data:`SCANS` readings of one range finder, ``-1`` if any missed."""
    readings = [base_io.range(index) for _ in range(SCANS)]
    return -1.0 if min(readings) < 0.0 else sum(readings) / SCANS


def _clamp(value: float, limit: float) -> float:
    return max(-limit, min(limit, value))
