"""Base class of the motion skills: track a jerk-limited profile of one coordinate.

A motion skill moves one coordinate of the base (distance along a line, or heading) from its
measured value to a target along a ``JerkLimitedProfile`` computed once at the start. Every
control period it updates the odometry, samples the profile, and lets the subclass turn the
reference into wheel velocity commands with feedback on the odometry. If a bumper is touched on
the way, it commands the wheels to stand still at once, waits until the encoders and the IMU
report that the base has stopped, plans a second profile from the measured value back to the
start value, and reports a failure once back.
"""

import abc
import enum
import math

from skills.base.io import BaseIO
from skills.base.odometry import Odometry
from skills.base.profile import JerkLimitedProfile
from skills.errors import SkillParameterError
from skills.result import SkillOutcome, SkillStatus

BUMPER_FORCE_THRESHOLD: float = 1.0
"""Normal force on a bumper segment above which it counts as touched, in newtons."""

SETTLE_TIMEOUT: float = 0.5
"""Longest time allowed after the profile ends for the errors to settle, in seconds."""

STILL_TRAVEL: float = 0.00015
"""Largest travel per control period for the base to count as still, in metres: just over one
encoder count of each wheel (a wheel resting on a count's edge toggles it)."""

STILL_ROTATION: float = math.radians(0.005)
"""Largest heading change per control period for the base to count as still, in radians."""


class Phase(enum.Enum):
    """Phases of a motion skill."""

    GOING = "going"
    """Tracking the profile to the target."""
    STOPPING = "stopping"
    """Standing still after a bumper contact, until the base has stopped."""
    RETURNING = "returning"
    """Tracking the profile back to the start value."""


class ProfileTrackingSkill(abc.ABC):
    """Tracks a jerk-limited profile of one coordinate with odometry feedback.

    Args:
        base_io: Sensor and actuator access of the base.
        odometry: Pose estimate, shared with the other skills of the same robot.
        max_velocity: Velocity limit of the coordinate, unit per second.
        max_acceleration: Acceleration limit, unit per second squared.
        max_jerk: Jerk limit, unit per second cubed.

    Raises:
        SkillParameterError: If a limit is not positive.
    """

    def __init__(
        self,
        base_io: BaseIO,
        odometry: Odometry,
        max_velocity: float,
        max_acceleration: float,
        max_jerk: float,
    ) -> None:
        if min(max_velocity, max_acceleration, max_jerk) <= 0.0:
            raise SkillParameterError("motion limits must be positive")
        self.base_io = base_io
        self.odometry = odometry
        self._limits = (max_velocity, max_acceleration, max_jerk)
        self._start_value = 0.0
        self._profile: JerkLimitedProfile | None = None
        self._profile_start_time = 0.0
        self._phase = Phase.GOING

    @abc.abstractmethod
    def _prepare(self) -> None:
        """Fixes the skill's geometry from the freshly updated odometry when it starts."""

    @abc.abstractmethod
    def _measure(self) -> float:
        """Returns the current value of the coordinate from the odometry."""

    @abc.abstractmethod
    def _target(self) -> float:
        """Returns the target value of the coordinate, computed when the skill starts."""

    @abc.abstractmethod
    def _command(self, reference: float, reference_velocity: float) -> None:
        """Commands the wheels to follow the reference, with feedback on the odometry."""

    @abc.abstractmethod
    def _settled(self, reference: float) -> bool:
        """Returns whether the odometry errors to the (final) reference are within tolerance."""

    def start(self) -> None:
        """Fixes the skill's geometry and plans the profile from the measured coordinate."""
        self.odometry.update()
        self._prepare()
        self._start_value = self._measure()
        self._profile = JerkLimitedProfile(self._start_value, self._target(), *self._limits)
        self._profile_start_time = 0.0
        self._phase = Phase.GOING

    def control(self, time: float) -> SkillOutcome | None:
        """Runs one control period.

        Args:
            time: Simulated time since the skill started, in seconds.

        Returns:
            The outcome once the skill has ended, otherwise None.
        """
        self.odometry.update()
        if self._phase is Phase.STOPPING:
            if self.still():
                self._phase = Phase.RETURNING
                self._profile = JerkLimitedProfile(
                    self._measure(), self._start_value, *self._limits
                )
                self._profile_start_time = time
            return None
        if self._phase is Phase.GOING and self.base_io.bumper_force() > BUMPER_FORCE_THRESHOLD:
            self._phase = Phase.STOPPING
            self.stop()
            return None
        profile = self._profile
        elapsed = time - self._profile_start_time
        reference, reference_velocity, _ = profile.sample(elapsed)
        self._command(reference, reference_velocity)
        if elapsed < profile.duration:
            return None
        if self._settled(reference) and self.still():
            self.stop()
            if self._phase is Phase.RETURNING:
                return SkillOutcome(SkillStatus.FAILED, "bumper contact; returned to the start")
            return SkillOutcome(SkillStatus.DONE)
        if elapsed > profile.duration + SETTLE_TIMEOUT:
            self.stop()
            return SkillOutcome(SkillStatus.FAILED, f"did not settle within {SETTLE_TIMEOUT} s")
        return None

    def still(self) -> bool:
        """Returns whether the encoders and the IMU saw no motion during the last period."""
        return (
            abs(self.odometry.last_travel) < STILL_TRAVEL
            and abs(self.odometry.last_rotation) < STILL_ROTATION
        )

    def stop(self) -> None:
        """Commands both wheels to stand still."""
        self.base_io.command_wheels(0.0, 0.0)
