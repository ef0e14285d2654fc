"""One-dimensional jerk-limited motion profiles, computed once with ruckig and then sampled."""

import ruckig

from skills.errors import SkillParameterError


class JerkLimitedProfile:
    """A time-optimal motion of one coordinate to rest, under velocity/acceleration/jerk limits.

    Args:
        start: Start value of the coordinate (metres or radians).
        target: Target value of the coordinate, same unit.
        max_velocity: Velocity limit, unit per second, positive.
        max_acceleration: Acceleration limit, unit per second squared, positive.
        max_jerk: Jerk limit, unit per second cubed, positive.
        start_velocity: Velocity at the start, unit per second.
        start_acceleration: Acceleration at the start, unit per second squared.

    Raises:
        SkillParameterError: If a limit is not positive or ruckig finds no trajectory.
    """

    def __init__(
        self,
        start: float,
        target: float,
        max_velocity: float,
        max_acceleration: float,
        max_jerk: float,
        start_velocity: float = 0.0,
        start_acceleration: float = 0.0,
    ) -> None:
        if min(max_velocity, max_acceleration, max_jerk) <= 0.0:
            raise SkillParameterError("profile limits must be positive")
        parameters = ruckig.InputParameter(1)
        parameters.current_position = [start]
        parameters.current_velocity = [start_velocity]
        parameters.current_acceleration = [start_acceleration]
        parameters.target_position = [target]
        parameters.max_velocity = [max_velocity]
        parameters.max_acceleration = [max_acceleration]
        parameters.max_jerk = [max_jerk]
        self._trajectory = ruckig.Trajectory(1)
        result = ruckig.Ruckig(1).calculate(parameters, self._trajectory)
        if result not in (ruckig.Result.Working, ruckig.Result.Finished):
            raise SkillParameterError(f"ruckig found no profile from {start} to {target}: {result}")
        self.duration: float = self._trajectory.duration
        """Duration of the motion, in seconds."""
        self.target = target

    def sample(self, time: float) -> tuple[float, float, float]:
        """Returns the reference position, velocity and acceleration at a time.

        Args:
            time: Time since the start of the motion, in seconds; past the end the profile rests
                at its target.
        """
        if time >= self.duration:
            return self.target, 0.0, 0.0
        position, velocity, acceleration = self._trajectory.at_time(time)
        return position[0], velocity[0], acceleration[0]
