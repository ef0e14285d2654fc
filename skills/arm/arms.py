"""The arm controller of one robot: its sensors, its own model, and joint reference tracking.

``Arms`` is what every arm skill acts through. It keeps a joint reference for the fourteen arm
joints and tracks it with the position servos plus a model-based feed-forward: every control
period, ``ctrl = q_ref + (tau_ff + kv * qd_ref) / kp``, where ``tau_ff`` is the inverse dynamics
of the robot's own arm model at the *measured* encoder positions and the reference velocity and
acceleration. The servo's own feedback then acts on the encoder error, so gravity and the
servo's velocity damping do not make the arm sag or lag.
"""

import dataclasses
from collections.abc import Callable, Sequence
from typing import Protocol

import mujoco
import numpy as np

from skills.arm.grasp_assist import GraspAssist
from skills.arm.ik import SIDES, ArmKinematics, HandTarget, line_targets
from skills.arm.io import ArmIO
from skills.base.io import BaseIO
from skills.errors import UnreachableTargetError
from skills.runner import SkillRunner

JOINT_MAX_VELOCITY: float = 2.0
"""Joint velocity limit of arm trajectories, in rad/s."""

JOINT_MAX_ACCELERATION: float = 8.0
"""Joint acceleration limit of arm trajectories, in rad/s^2."""

JOINT_MAX_JERK: float = 150.0
"""Joint jerk limit of arm trajectories, in rad/s^3."""


_AT_REST = np.zeros(14)
"""Joint velocities and accelerations (14,) of a held reference (read only)."""
_AT_REST.setflags(write=False)

LINE_SPACING: float = 0.01
"""Distance between the IK waypoints of straight hand moves, in metres."""


class SceneMechanism(Protocol):
    """A mechanism of the scene (ink board, button...) updated between simulation steps.

    Attributes:
        every_step: Updated after every physics step while arm skills run (a marker's ink
            follows its tip's contact as the tip slides, up to 4 mm a control period),
            rather than once per control period.
    """

    every_step: bool

    def update(self, data: mujoco.MjData) -> None:
        """Updates the mechanism from the current simulation state."""


@dataclasses.dataclass(frozen=True)
class HeldObject:
    """What the robot knows about an object in one hand, from the grasp it made.

    Attributes:
        hand_in_object: Hand pose in the object's frame at the grasp: position (3,) in metres
            and rotation (3, 3).
    """

    hand_in_object: tuple[np.ndarray, np.ndarray]


class Arms:
    """Sensors, model, reference and runner of the two arms of one robot.

    Args:
        model: Compiled model containing the robot.
        data: Its simulation data.
        prefix: Name prefix of the robot's elements.
        mechanisms: Scene mechanisms updated while arm skills run: once per control period,
            or after every physics step (:attr:`SceneMechanism.every_step`).
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        prefix: str,
        mechanisms: tuple[SceneMechanism, ...] = (),
    ) -> None:
        self.model = model
        self.data = data
        self.io = ArmIO(model, data, prefix)
        self.base_io = BaseIO(model, data, prefix)
        stepped = [mechanism.update for mechanism in mechanisms if mechanism.every_step]
        self.runner = SkillRunner(
            model, data, self.base_io, after_step=_each(stepped) if stepped else None
        )
        self.kinematics = ArmKinematics(self.io.torso_lift())
        self.assist = GraspAssist(model, data, prefix, self.io)
        self.mechanisms = mechanisms
        self.held: dict[str, HeldObject | None] = dict.fromkeys(SIDES)
        self.reference = self.io.joint_positions()
        """Current joint reference, shape (14,), in radians."""
        self.nominal_posture: np.ndarray | None = None
        """Joint positions (14,) that IK retries from when a solve from the seed fails."""
        self.max_velocity = np.full(14, JOINT_MAX_VELOCITY)
        self.max_acceleration = np.full(14, JOINT_MAX_ACCELERATION)
        self.max_jerk = np.full(14, JOINT_MAX_JERK)
        self.line_spacing = LINE_SPACING
        """Distance between the IK waypoints of straight hand moves (transfers, line paths,
        the grasp's and put's descents), in metres; a scene may coarsen it (fewer IK solves)."""

    def solve(
        self,
        targets: dict[str, HandTarget],
        seed: np.ndarray | None = None,
        avoid_collisions: bool = True,
    ) -> np.ndarray:
        """Solves IK, by default from the current reference; see ``ArmKinematics.solve``.

        If the solve from the seed fails and ``nominal_posture`` is set, it is retried once from
        the nominal posture (for the target arms), which escapes the seed's local minimum.
        """
        self.kinematics.set_torso_lift(self.io.torso_lift())
        start = self.reference if seed is None else seed
        try:
            return self.kinematics.solve(targets, start, avoid_collisions)
        except UnreachableTargetError:
            if self.nominal_posture is None:
                raise
        retry = np.array(start)
        for side in targets:
            arm = slice(0, 7) if side == SIDES[0] else slice(7, 14)
            retry[arm] = self.nominal_posture[arm]
        return self.kinematics.solve(targets, retry, avoid_collisions)

    def solve_path(
        self, targets: Sequence[dict[str, HandTarget]], seed: np.ndarray | None = None
    ) -> np.ndarray:
        """Solves IK for a sequence of hand targets, each seeded with the previous solution.

        Args:
            targets: Hand targets by side, one dict per waypoint.
            seed: First seed, shape (14,); defaults to the current reference.

        Returns:
            Joint waypoints, shape (K, 14), in radians.

        Raises:
            UnreachableTargetError: If a waypoint is out of reach.
        """
        solutions = []
        previous = self.reference if seed is None else seed
        for waypoint in targets:
            previous = self.solve(waypoint, seed=previous)
            solutions.append(previous)
        return np.array(solutions)

    def line_path(self, side: str, offset: np.ndarray, spacing: float | None = None) -> np.ndarray:
        """Solves joint waypoints that move a hand by ``offset`` in a straight line.

        The line starts at the hand pose of the current reference and keeps its orientation.

        Args:
            side: The hand.
            offset: Displacement of the hand, shape (3,), base frame, in metres.
            spacing: Largest distance between waypoints, in metres (default
                ``line_spacing``).

        Returns:
            Joint waypoints, shape (K, 14), in radians.

        Raises:
            UnreachableTargetError: If the line leaves the arm's reach.
        """
        self.kinematics.set_torso_lift(self.io.torso_lift())
        start = HandTarget(*self.kinematics.hand_pose(side, self.reference))
        end = start.shifted(offset)
        spacing = self.line_spacing if spacing is None else spacing
        return self.solve_path([{side: t} for t in line_targets(start, end, spacing)])

    def transfer(self, side: str, target: HandTarget) -> list[np.ndarray]:
        """Solves a transfer of one hand to ``target`` that never moves down while moving across.

        The hand first rises straight up to the higher of its height and the target's, moves
        across at that height (a joint move between two poses at one height), then comes
        straight down to the target if it started higher; so a hand or a carried object passing
        over a stack or a fixture clears it as long as the start or the target is above it.

        Args:
            side: The hand.
            target: Where the hand goes.

        Returns:
            The joint targets (14,) or waypoints (K, 14) of the successive moves, one to three.

        Raises:
            UnreachableTargetError: If a pose of the transfer is out of reach.
        """
        self.kinematics.set_torso_lift(self.io.torso_lift())
        start = self.kinematics.hand_pose(side, self.reference)[0]
        height = max(start[2], target.position[2])
        up = np.array([0.0, 0.0, 1.0])
        moves = []
        seed = self.reference
        if height - start[2] > self.line_spacing:
            moves.append(self.line_path(side, (height - start[2]) * up))
            seed = moves[-1][-1]
        across = target.shifted((height - target.position[2]) * up)
        seed = self.solve({side: across}, seed=seed)
        moves.append(seed)
        if height - target.position[2] > self.line_spacing:
            moves.append(
                self.solve_path(
                    [{side: t} for t in line_targets(across, target, self.line_spacing)], seed
                )
            )
        return moves

    def track(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> None:
        """Sets the joint reference and commands the servos to follow it (see module doc).

        Args:
            q: Reference positions, shape (14,), in radians.
            qd: Reference velocities, shape (14,), in rad/s.
            qdd: Reference accelerations, shape (14,), in rad/s^2.
        """
        self.reference = q
        torque = self.kinematics.feedforward_torques(self.io.joint_positions(), qd, qdd)
        self.io.command_joints(q + (torque + self.io.damping * qd) / self.io.stiffness)

    def hold(self) -> None:
        """Keeps the arms at their current reference, at rest (see ``track``)."""
        self.track(self.reference, _AT_REST, _AT_REST)

    def hand_lag(self, side: str) -> np.ndarray:
        """Returns the hand position of the reference minus that of the encoders, shape (3,).

        Computed through the robot's own forward kinematics, in metres in the base frame; a
        hand blocked by contact shows a lag that grows along the blocked direction.
        """
        reference, _ = self.kinematics.hand_pose(side, self.reference)
        measured, _ = self.kinematics.hand_pose(side, self.io.joint_positions())
        return reference - measured

    def update_mechanisms(self) -> None:
        """Updates the scene mechanisms and the GraspAssist; once per control period."""
        for mechanism in self.mechanisms:
            if not mechanism.every_step:
                mechanism.update(self.data)
        self.assist.update()


def _each(
    updates: list[Callable[[mujoco.MjData], None]],
) -> Callable[[mujoco.MjData], None]:
    """One call that makes each of ``updates``, in order."""

    def update(data: mujoco.MjData) -> None:
        for each in updates:
            each(data)

    return update
