"""Synchronized, jerk-limited joint trajectories to rest, computed offline with ruckig."""

import numpy as np
import ruckig

from skills.base.profile import JerkLimitedProfile
from skills.errors import SkillParameterError


class JointTrajectory:
    """A synchronized, jerk-limited motion of ``n`` joints from rest to rest.

    All joints start and arrive together, in phase (ruckig's phase synchronization), so the
    motion is a straight line in joint space traversed with a jerk-limited speed profile.

    Args:
        start: Start joint positions, shape (n,), in radians (or metres for slide joints).
        target: Target joint positions, shape (n,), same units.
        max_velocity: Velocity limit per joint, shape (n,) or scalar, unit/s, positive.
        max_acceleration: Acceleration limit, shape (n,) or scalar, unit/s^2, positive.
        max_jerk: Jerk limit, shape (n,) or scalar, unit/s^3, positive.

    Raises:
        SkillParameterError: If the shapes disagree, a limit is not positive, or ruckig finds
            no trajectory.
    """

    def __init__(
        self,
        start: np.ndarray,
        target: np.ndarray,
        max_velocity: np.ndarray | float,
        max_acceleration: np.ndarray | float,
        max_jerk: np.ndarray | float,
    ) -> None:
        start = np.asarray(start, dtype=float)
        target = np.asarray(target, dtype=float)
        if start.ndim != 1 or start.shape != target.shape or start.size == 0:
            raise SkillParameterError(
                f"start and target must be equal 1-D shapes, got {start.shape}, {target.shape}"
            )
        dofs = start.size
        limits = [
            np.broadcast_to(np.asarray(limit, dtype=float), (dofs,))
            for limit in (max_velocity, max_acceleration, max_jerk)
        ]
        if min(float(limit.min()) for limit in limits) <= 0.0:
            raise SkillParameterError("trajectory limits must be positive")
        parameters = ruckig.InputParameter(dofs)
        parameters.current_position = start.tolist()
        parameters.current_velocity = [0.0] * dofs
        parameters.current_acceleration = [0.0] * dofs
        parameters.target_position = target.tolist()
        parameters.target_velocity = [0.0] * dofs
        parameters.target_acceleration = [0.0] * dofs
        parameters.max_velocity = limits[0].tolist()
        parameters.max_acceleration = limits[1].tolist()
        parameters.max_jerk = limits[2].tolist()
        parameters.synchronization = ruckig.Synchronization.Phase
        self._trajectory = ruckig.Trajectory(dofs)
        result = ruckig.Ruckig(dofs).calculate(parameters, self._trajectory)
        if result not in (ruckig.Result.Working, ruckig.Result.Finished):
            raise SkillParameterError(f"ruckig found no trajectory: {result}")
        self.duration: float = self._trajectory.duration
        """Duration of the motion, in seconds."""
        self.target = target

    def sample(self, time: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Returns the reference positions, velocities and accelerations at a time.

        Args:
            time: Time since the start of the motion, in seconds; past the end the reference
                rests at the target.

        Returns:
            Three arrays of shape (n,).
        """
        if time >= self.duration:
            zeros = np.zeros_like(self.target)
            return self.target.copy(), zeros, zeros.copy()
        position, velocity, acceleration = self._trajectory.at_time(time)
        return np.array(position), np.array(velocity), np.array(acceleration)


class JointPath:
    """A jerk-limited motion through joint-space waypoints, from rest to rest.

    The path is piecewise linear through ``waypoints`` (dense IK solutions along a hand line or
    arc, so the hand follows that curve); one ruckig profile of the path parameter ``s`` (0 at
    the first waypoint, ``K - 1`` at the last) times it, with its limits chosen so that no joint
    exceeds its own velocity, acceleration or jerk limit on any segment.

    Args:
        waypoints: Joint positions, shape (K, n), K >= 2, in radians.
        max_velocity: Velocity limit per joint, shape (n,) or scalar, unit/s, positive.
        max_acceleration: Acceleration limit, shape (n,) or scalar, unit/s^2, positive.
        max_jerk: Jerk limit, shape (n,) or scalar, unit/s^3, positive.

    Raises:
        SkillParameterError: If there are fewer than two waypoints or a limit is not positive.
    """

    def __init__(
        self,
        waypoints: np.ndarray,
        max_velocity: np.ndarray | float,
        max_acceleration: np.ndarray | float,
        max_jerk: np.ndarray | float,
    ) -> None:
        waypoints = np.asarray(waypoints, dtype=float)
        if waypoints.ndim != 2 or waypoints.shape[0] < 2:
            raise SkillParameterError(f"a path needs (K >= 2, n) waypoints, got {waypoints.shape}")
        self.waypoints = waypoints
        self._slopes = np.diff(waypoints, axis=0)
        steepest = np.maximum(np.abs(self._slopes).max(axis=0), 1e-9)
        path_limits = [
            float(np.min(np.broadcast_to(limit, steepest.shape) / steepest))
            for limit in (max_velocity, max_acceleration, max_jerk)
        ]
        self._profile = JerkLimitedProfile(0.0, float(waypoints.shape[0] - 1), *path_limits)
        self.duration: float = self._profile.duration
        """Duration of the motion, in seconds."""
        self.target = waypoints[-1]

    def sample(self, time: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Returns the reference positions, velocities and accelerations at a time.

        Args:
            time: Time since the start of the motion, in seconds.

        Returns:
            Three arrays of shape (n,).
        """
        s, s_velocity, s_acceleration = self._profile.sample(time)
        segment = min(int(s), self._slopes.shape[0] - 1)
        slope = self._slopes[segment]
        position = self.waypoints[segment] + (s - segment) * slope
        return position, s_velocity * slope, s_acceleration * slope
