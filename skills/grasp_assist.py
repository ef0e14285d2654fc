"""GraspAssist: finger adhesion that only helps a grasp the fingers already make.

Each finger of each hand carries a MuJoCo ``adhesion`` actuator (``<side>_grasp_assist_a`` and
``_b`` in ``robot.xml``), which pulls the finger onto what it touches. The assist is the only
help the robot gets in holding things, and its rule is:

    the adhesion of a hand is on exactly while its gripper is commanded to close (the finger
    command is below the measured finger travel) AND both of its fingertip touch sensors read
    at least ``TOUCH_THRESHOLD``; it is off otherwise, in particular as soon as the gripper is
    commanded open.

So it never grabs an object that the two fingers do not both touch, never works through one
finger, and lets go on release. It is updated every control period from sensor readings only.
"""

from skills.arm_ik import SIDES
from skills.arm_io import ArmIO

TOUCH_THRESHOLD: float = 0.5
"""Normal force on a fingertip touch sensor above which it reports contact, in newtons."""


def fingertips_touch(arm_io: ArmIO, side: str) -> bool:
    """Returns whether both fingertip touch sensors of a hand report contact."""
    return min(arm_io.fingertip_forces(side)) >= TOUCH_THRESHOLD


class GraspAssist:
    """Applies the GraspAssist rule to both hands.

    Args:
        arm_io: Sensor and actuator access of the arms.
    """

    def __init__(self, arm_io: ArmIO) -> None:
        self.arm_io = arm_io

    def active(self, side: str) -> bool:
        """Returns whether the rule switches the assist of a hand on, from its sensors now."""
        closing = self.arm_io.gripper_command(side) < self.arm_io.gripper_opening(side)
        return closing and fingertips_touch(self.arm_io, side)

    def update(self) -> None:
        """Switches each hand's adhesion on or off by the rule; call once per control period."""
        for side in SIDES:
            self.arm_io.command_assist(side, self.active(side))
