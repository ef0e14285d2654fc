"""The deictic robot model: a two-arm, differential-drive wheeled robot in MJCF.

Attributes:
    ROBOT_XML: Path of the hand-readable MJCF file of the robot.
    TILE_SIZE: Edge length of one floor tile of the worlds, in metres.
"""

import pathlib

from dm_control import mjcf

from robot_model.specs import TILE_SIZE

ROBOT_XML: pathlib.Path = pathlib.Path(__file__).with_name("robot.xml")

__all__ = ["ROBOT_XML", "TILE_SIZE", "load_robot"]


def load_robot() -> mjcf.RootElement:
    """Loads the robot as a fresh dm_control MJCF tree, ready to be attached into a scene.

    Returns:
        The root element of the robot model (model name ``deictic_robot``).
    """
    return mjcf.from_path(str(ROBOT_XML))
