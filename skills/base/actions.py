"""The high-level base actions F, L and R of the tile worlds, built on the motion skills.

The robot keeps a nominal grid pose: the tile it stands on and a heading that is a multiple of
the turn step (45 degrees in an eight-direction world, 90 in a four-direction one). F drives to
the centre of the next tile in the heading direction (a diagonal tile is ``sqrt(2)`` tiles
away); L and R turn by one step. Every motion targets the nominal pose in the odometry frame, so
tracking errors of one action do not add up over the next ones; after every action the odometry
is corrected from the walls the range finders see (:mod:`skills.base.landmarks`) and, when the
floor's tags are known, along the way from the tags an F passes (:mod:`skills.base.tag_fix`),
so neither does the odometry's own drift. ``B``, the reversal of F (seed section 6.4), backs one
tile up, sensing the way with the rear range finder.
"""

import math

from robot_model.specs import (
    BACK_RANGEFINDER,
    FOOTPRINT_RADIUS,
    FRONT_RANGEFINDER,
    RANGEFINDER_RADIUS,
)
from robot_model.tiles import tile_centre
from skills.base.drive import DriveStraight
from skills.base.io import BaseIO
from skills.base.landmarks import relocalise
from skills.base.odometry import Odometry, wrap_angle
from skills.base.tag_fix import FloorTags, TagWatch, along_error, correct_along
from skills.base.turn import TurnInPlace
from skills.errors import SkillParameterError
from skills.result import SkillOutcome, SkillResult, SkillStatus
from skills.runner import SkillRunner

CLEARANCE_MARGIN: float = 0.05
"""Free space required between the footprint and an obstacle at the end of an F, in metres."""

SENSING_PERIODS: int = 3
"""Control periods during which F reads the front range finder before deciding, at rest."""

ACTIONS: tuple[str, ...] = ("F", "L", "R")
"""Names of the base actions."""

BACK: str = "B"
"""Name of the action that undoes an F: one tile straight back, the heading kept."""


def grid_step(heading_deg: float) -> tuple[int, int]:
    """Returns the tile offset of one F at a heading that is a multiple of 45 degrees.

    Args:
        heading_deg: Heading, in degrees counter-clockwise from world +x.

    Returns:
        ``(d_col, d_row)``, each in ``{-1, 0, 1}``.
    """
    heading = math.radians(heading_deg)
    return round(math.cos(heading)), round(math.sin(heading))


def next_grid_pose(
    tile: tuple[int, int], heading_deg: float, action: str, turn_step_deg: float
) -> tuple[tuple[int, int], float]:
    """Returns the nominal grid pose after an action that succeeds.

    Args:
        tile: ``(col, row)`` before the action.
        heading_deg: Heading before the action, in degrees.
        action: ``"F"``, ``"L"``, ``"R"`` or ``"B"``.
        turn_step_deg: Angle of one L or R, in degrees.

    Returns:
        ``(tile, heading_deg)`` after the action, the heading in ``[0, 360)``.

    Raises:
        SkillParameterError: If the action name is unknown.
    """
    if action in ("F", BACK):
        d_col, d_row = grid_step(heading_deg)
        sign = 1 if action == "F" else -1
        return (tile[0] + sign * d_col, tile[1] + sign * d_row), heading_deg
    if action in ("L", "R"):
        step = turn_step_deg if action == "L" else -turn_step_deg
        return tile, (heading_deg + step) % 360.0
    raise SkillParameterError(f"unknown action {action!r}, expected one of {(*ACTIONS, BACK)}")


class ForwardMove:
    """F (or B): senses the way at rest, then drives to the next tile centre or refuses.

    The move is refused when the range finder looking along the way sees an obstacle so close
    that the footprint would end less than ``CLEARANCE_MARGIN`` from it.

    Args:
        base_io: Sensor and actuator access of the base.
        drive: The drive along the grid line to the next tile centre (a negative distance
            backs up).
        rangefinder: Index of the range finder looking along the way.
    """

    def __init__(
        self, base_io: BaseIO, drive: DriveStraight, rangefinder: int = FRONT_RANGEFINDER
    ) -> None:
        self._base_io = base_io
        self._drive = drive
        self._rangefinder = rangefinder
        self._nearest_obstacle = math.inf
        self._sensing_periods = 0
        self._driving = False
        self._drive_start_time = 0.0

    def start(self) -> None:
        """Holds the base still while the front range finder is read."""
        self._base_io.command_wheels(0.0, 0.0)
        self._nearest_obstacle = math.inf
        self._sensing_periods = 0
        self._driving = False

    def control(self, time: float) -> SkillOutcome | None:
        """Runs one control period; see ``ProfileTrackingSkill.control``."""
        if self._driving:
            return self._drive.control(time - self._drive_start_time)
        reading = self._base_io.range(self._rangefinder)
        if reading >= 0.0:
            self._nearest_obstacle = min(self._nearest_obstacle, reading + RANGEFINDER_RADIUS)
        self._sensing_periods += 1
        if self._sensing_periods < SENSING_PERIODS:
            return None
        free_after_move = self._nearest_obstacle - abs(self._drive.distance) - FOOTPRINT_RADIUS
        if free_after_move < CLEARANCE_MARGIN:
            where = "ahead" if self._rangefinder == FRONT_RANGEFINDER else "behind"
            return SkillOutcome(
                SkillStatus.REFUSED,
                f"obstacle {self._nearest_obstacle:.3f} m {where}, closer than the next tile",
            )
        self._driving = True
        self._drive_start_time = time
        self._drive.start()
        return self._drive.control(0.0)

    def stop(self) -> None:
        """Commands both wheels to stand still."""
        self._drive.stop()


class BaseActions:
    """Executes F, L, R and B from a nominal grid pose and keeps that pose up to date.

    Args:
        runner: Runner of the robot's skills.
        odometry: Pose estimate of the robot, started at the centre of ``tile``.
        tile: ``(col, row)`` of the tile the robot stands on.
        heading_deg: Nominal heading, in degrees counter-clockwise from world +x; a multiple of
            ``turn_step_deg``.
        turn_step_deg: Angle of one L or R, 45 (eight directions) or 90 (four directions).
        tags: The floor's RFID tags as the base reads them (``None``: not used).

    Raises:
        SkillParameterError: If the turn step or the heading is not allowed.
    """

    def __init__(
        self,
        runner: SkillRunner,
        odometry: Odometry,
        tile: tuple[int, int],
        heading_deg: float,
        turn_step_deg: float,
        tags: FloorTags | None = None,
    ) -> None:
        if turn_step_deg not in (45.0, 90.0):
            raise SkillParameterError(f"turn_step_deg must be 45 or 90, got {turn_step_deg}")
        if heading_deg % turn_step_deg != 0.0:
            raise SkillParameterError(
                f"heading {heading_deg} is not a multiple of the turn step {turn_step_deg}"
            )
        self.runner = runner
        self.odometry = odometry
        self.tile = tile
        self.heading_deg = heading_deg % 360.0
        self.turn_step_deg = turn_step_deg
        self.tags = tags
        self.last_tag_correction: float | None = None
        """Along-track correction of the last F from the floor tags, metres (``None``:
        none measured)."""

    def act(self, action: str) -> SkillResult:
        """Executes one action by name and updates the nominal pose if it succeeds.

        Args:
            action: ``"F"``, ``"L"``, ``"R"`` or ``"B"``.

        Returns:
            The result of the action.

        Raises:
            SkillParameterError: If the action name is unknown.
        """
        tile, heading_deg = next_grid_pose(self.tile, self.heading_deg, action, self.turn_step_deg)
        if action in ("F", BACK):
            sign = 1.0 if action == "F" else -1.0
            skill = ForwardMove(
                self.runner.base_io,
                DriveStraight(
                    self.runner.base_io,
                    self.odometry,
                    distance=sign * math.dist(tile_centre(*self.tile), tile_centre(*tile)),
                    origin=tile_centre(*self.tile),
                    heading=math.radians(heading_deg),
                ),
                FRONT_RANGEFINDER if action == "F" else BACK_RANGEFINDER,
            )
        else:
            angle = wrap_angle(math.radians(heading_deg) - self.odometry.heading)
            skill = TurnInPlace(
                self.runner.base_io, self.odometry, angle, hold_point=tile_centre(*self.tile)
            )
        watch = None
        if action == "F" and self.tags is not None:
            skill = watch = TagWatch(skill, self.tags.read_tile, self.odometry)
        result = self.runner.run(skill)
        self.last_tag_correction = None
        if result.done and watch is not None:
            start, end = tile_centre(*self.tile), tile_centre(*tile)
            error = along_error(watch.crossings, start, end, (self.tile, tile), self.tags.radius)
            if error is not None:
                self.last_tag_correction = correct_along(self.odometry, error, start, end)
        if result.done:
            self.tile, self.heading_deg = tile, heading_deg
        if result.status is not SkillStatus.FAILED:
            relocalise(self.runner.base_io, self.odometry)
        return result

    def forward(self) -> SkillResult:
        """F: moves to the next tile in the heading direction, unless an obstacle is sensed."""
        return self.act("F")

    def left(self) -> SkillResult:
        """L: turns in place counter-clockwise by one turn step."""
        return self.act("L")

    def right(self) -> SkillResult:
        """R: turns in place clockwise by one turn step."""
        return self.act("R")
