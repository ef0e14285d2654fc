"""Assembly of the base skill stack (sensors, odometry, runner, actions) for one robot."""

import dataclasses
from collections.abc import Callable

import mujoco

from robot_model.home import ROBOT_PREFIX
from robot_model.tiles import tile_centre
from skills.base.actions import BaseActions
from skills.base.io import BaseIO
from skills.base.odometry import Odometry
from skills.base.tag_fix import FloorTags
from skills.runner import SkillRunner


@dataclasses.dataclass
class MobileBase:
    """The base skill stack of one robot in a compiled tile scene.

    Attributes:
        model: Compiled model of the scene.
        data: Its simulation data.
        base_io: Sensor and actuator access of the base.
        odometry: Pose estimate, started at the centre of the start tile.
        runner: Runner of the robot's skills.
        actions: The F/L/R actions.
    """

    model: mujoco.MjModel
    data: mujoco.MjData
    base_io: BaseIO
    odometry: Odometry
    runner: SkillRunner
    actions: BaseActions


def make_mobile_base(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    tile: tuple[int, int],
    heading_deg: float,
    turn_step_deg: float,
    prefix: str = ROBOT_PREFIX,
    observer: Callable[[mujoco.MjData], None] | None = None,
    tags: FloorTags | None = None,
) -> MobileBase:
    """Builds the skill stack of a robot known to stand on ``tile`` facing ``heading_deg``.

    The start tile and heading are the robot's prior knowledge (where it was put down); from
    then on it only knows what its sensors tell it.

    Args:
        model: Compiled model of the scene.
        data: Its simulation data, with the robot at rest at its home pose.
        tile: ``(col, row)`` of the start tile.
        heading_deg: Start heading, in degrees counter-clockwise from world +x.
        turn_step_deg: Angle of one L or R, 45 or 90 degrees.
        prefix: Name prefix of the robot's elements in the model.
        observer: Passed to the ``SkillRunner``.
        tags: The floor's RFID tags, for the F's along-track correction (``None``: not
            used).

    Returns:
        The assembled stack.
    """
    base_io = BaseIO(model, data, prefix)
    odometry = Odometry(base_io, *tile_centre(*tile))
    runner = SkillRunner(model, data, base_io, observer=observer)
    actions = BaseActions(runner, odometry, tile, heading_deg, turn_step_deg, tags)
    return MobileBase(model, data, base_io, odometry, runner, actions)
