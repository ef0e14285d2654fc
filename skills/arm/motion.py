"""Arm skills as sequences of phases: joint moves, guarded moves, gripper moves and checks.

An ``ArmSequence`` is a skill for ``skills.runner.SkillRunner``. Each control period it updates
the scene mechanisms and the GraspAssist, holds the wheels at their encoder angles from the
start (velocity commands proportional to the drift, zero when still), then lets its current
phase set the joint reference (tracked by ``Arms.track``) or the gripper command. A phase
ends done (the next one starts), or with an ``ArmFailure`` (the skill ends failed, holding
the arm where it is).
"""

from collections.abc import Callable, Sequence
from typing import Protocol

import numpy as np

from skills.arm.arms import Arms
from skills.arm.grasp_assist import TOUCH_THRESHOLD, fingertips_in_contact, fingertips_touch
from skills.arm.result import ArmFailure, ArmResult
from skills.arm.trajectory import JointPath, JointTrajectory
from skills.errors import SkillParameterError
from skills.result import SkillOutcome, SkillStatus

SETTLE_TIME: float = 0.05
"""Time a move waits after its trajectory for the encoders to settle, at most, in seconds."""

SETTLE_TOLERANCE: float = 0.002
"""Largest joint error for a move to count as settled, in radians."""

LOSS_PERIODS: int = 5
"""Consecutive control periods without both fingertip contacts that mean the object is lost."""

GRIPPER_SPEED: float = 0.15
"""Finger command speed of the gripper, in m/s."""

GRIPPER_CLOSED: float = 0.002
"""Finger travel below which a gripper counts as fully closed, in metres."""

SQUEEZE: float = 0.01
"""How far past the first contact the finger command goes to grip, in metres (5 N)."""

GRIP_SETTLE_TIME: float = 0.12
"""Time the gripper squeezes or opens before its phase ends, in seconds."""

WHEEL_HOLD_GAIN: float = 10.0
"""Wheel velocity command per radian of wheel encoder drift while the arms work, in 1/s."""


class Phase(Protocol):
    """One step of an arm skill."""

    def begin(self, arms: Arms) -> None:
        """Starts the phase from the current reference and sensors."""

    def step(self, arms: Arms, elapsed: float) -> bool | ArmFailure:
        """Runs one control period ``elapsed`` s after the phase began; True when done."""


class Guard(Protocol):
    """A condition on the sensors that ends a guarded move when it becomes true."""

    def begin(self, arms: Arms) -> None:
        """Takes its baseline when the move begins."""

    def __call__(self, arms: Arms) -> bool:
        """Whether the condition holds now."""


def holds(arms: Arms, side: str) -> bool:
    """Whether a hand holds something: both fingertips touch it (one firmly, see
    ``fingertips_in_contact``) and the gripper is not closed."""
    return fingertips_in_contact(arms.io, side) and arms.io.gripper_opening(side) > GRIPPER_CLOSED


class TouchGuard:
    """Fires when either fingertip of a hand touches something.

    Args:
        side: The hand.
    """

    def __init__(self, side: str) -> None:
        self.side = side

    def begin(self, arms: Arms) -> None:
        """Needs no baseline."""

    def __call__(self, arms: Arms) -> bool:
        """Whether a fingertip reads at least ``TOUCH_THRESHOLD``."""
        return max(arms.io.fingertip_forces(self.side)) >= TOUCH_THRESHOLD


class LagGuard:
    """Fires when some hand's lag along ``direction`` has grown by ``threshold`` since the move
    began (the hand is held back by contact; the lag it had already, under a load, is the
    baseline).

    Args:
        sides: The hands watched.
        direction: Direction of the motion, shape (3,), base frame.
        threshold: Growth of the lag that means contact, in metres.
    """

    def __init__(self, sides: Sequence[str], direction: np.ndarray, threshold: float) -> None:
        self.sides = tuple(sides)
        self.direction = np.asarray(direction, dtype=float) / np.linalg.norm(direction)
        self.threshold = threshold
        self._baseline: dict[str, float] = {}

    def _lag(self, arms: Arms, side: str) -> float:
        return float(arms.hand_lag(side) @ self.direction)

    def begin(self, arms: Arms) -> None:
        """Records each hand's lag along the direction."""
        self._baseline = {side: self._lag(arms, side) for side in self.sides}

    def __call__(self, arms: Arms) -> bool:
        """Whether any hand's lag grew by the threshold."""
        return any(
            self._lag(arms, side) - self._baseline[side] >= self.threshold for side in self.sides
        )


class MovePhase:
    """Moves the arms to a joint target, or through joint waypoints, jerk-limited.

    A single target (14,) gives a synchronized ``JointTrajectory`` from the reference; waypoints
    (K, 14) give a ``JointPath`` from the reference through them (a hand line or arc).

    Args:
        target: Joint target, shape (14,), or waypoints, shape (K, 14), in radians; or a
            planner called with the arms when the phase begins that returns one of them
            (for moves that start wherever a guarded move stopped).
        holding: Hands that must keep holding their object; losing it fails the phase.
        guard: Optional contact condition that ends the move early (done).
        guard_required: Whether ending without the guard firing is a ``NO_CONTACT`` failure.
        speed_scale: Fraction of the arms' velocity limit to use, in (0, 1].
        hold_check: Test of "still holding" per side; defaults to ``holds``.

    Raises:
        SkillParameterError: If ``speed_scale`` is not in (0, 1].
    """

    def __init__(
        self,
        target: np.ndarray | Callable[[Arms], np.ndarray],
        holding: Sequence[str] = (),
        guard: Guard | None = None,
        guard_required: bool = False,
        speed_scale: float = 1.0,
        hold_check: Callable[[Arms, str], bool] = holds,
    ) -> None:
        if not 0.0 < speed_scale <= 1.0:
            raise SkillParameterError(f"speed_scale must be in (0, 1], got {speed_scale}")
        self.target = target
        self.holding = tuple(holding)
        self.guard = guard
        self.guard_required = guard_required
        self.speed_scale = speed_scale
        self.hold_check = hold_check
        self._trajectory: JointTrajectory | JointPath | None = None
        self._lost = 0

    def begin(self, arms: Arms) -> None:
        """Plans the trajectory from the current reference."""
        scale = self.speed_scale
        limits = (scale * arms.max_velocity, scale * arms.max_acceleration, arms.max_jerk)
        target = self.target(arms) if callable(self.target) else self.target
        if target.ndim == 1:
            self._trajectory = JointTrajectory(arms.reference, target, *limits)
        else:
            self._trajectory = JointPath(np.vstack([arms.reference, target]), *limits)
        self._lost = 0
        if self.guard is not None:
            self.guard.begin(arms)

    def step(self, arms: Arms, elapsed: float) -> bool | ArmFailure:
        """Tracks the trajectory, watching the held objects and the guard."""
        trajectory = self._trajectory
        if self.holding:
            held = all(self.hold_check(arms, side) for side in self.holding)
            self._lost = 0 if held else self._lost + 1
            if self._lost >= LOSS_PERIODS:
                arms.hold()
                return ArmFailure.OBJECT_LOST
        if self.guard is not None and self.guard(arms):
            arms.hold()
            return True
        arms.track(*trajectory.sample(elapsed))
        if elapsed < trajectory.duration:
            return False
        if self.guard_required:
            return ArmFailure.NO_CONTACT
        error = np.abs(arms.io.joint_positions() - trajectory.target).max()
        return bool(error < SETTLE_TOLERANCE or elapsed > trajectory.duration + SETTLE_TIME)


class GripperPhase:
    """Moves a gripper's finger command towards ``opening`` at ``GRIPPER_SPEED``.

    When closing with ``until_contact``, the command stops at the first moment both fingertips
    touch and then squeezes ``SQUEEZE`` further; a gripper that closes fully without contact
    simply ends closed (the grasp's hold check then reports ``NOTHING_GRASPED``).

    Args:
        side: The hand.
        opening: Target finger travel, in metres from closed.
        until_contact: Whether to stop closing on contact and squeeze.
    """

    def __init__(self, side: str, opening: float, until_contact: bool = False) -> None:
        self.side = side
        self.opening = opening
        self.until_contact = until_contact
        self._start = 0.0
        self._contact_time: float | None = None

    def begin(self, arms: Arms) -> None:
        """Starts from the gripper's current command."""
        self._start = arms.io.gripper_command(self.side)
        self._contact_time = None

    def step(self, arms: Arms, elapsed: float) -> bool | ArmFailure:
        """Ramps the finger command; ends after the squeeze or the opening has settled."""
        arms.hold()
        io, side = arms.io, self.side
        if self._contact_time is not None:
            return elapsed - self._contact_time >= GRIP_SETTLE_TIME
        if self.until_contact and fingertips_touch(io, side):
            io.command_gripper(side, io.gripper_opening(side) - SQUEEZE)
            self._contact_time = elapsed
            return False
        travel = GRIPPER_SPEED * elapsed
        distance = self.opening - self._start
        io.command_gripper(side, self._start + float(np.clip(distance, -travel, travel)))
        ramp_time = abs(distance) / GRIPPER_SPEED
        return elapsed >= ramp_time + GRIP_SETTLE_TIME


class CheckPhase:
    """Ends done if ``check(arms)`` holds, otherwise fails with ``failure``.

    Args:
        check: Condition on the sensors.
        failure: Failure reported when it does not hold.
    """

    def __init__(self, check: Callable[[Arms], bool], failure: ArmFailure) -> None:
        self.check = check
        self.failure = failure

    def begin(self, arms: Arms) -> None:
        """Nothing to prepare."""

    def step(self, arms: Arms, elapsed: float) -> bool | ArmFailure:
        """Evaluates the check once."""
        arms.hold()
        return True if self.check(arms) else self.failure


class ArmSequence:
    """A skill that runs phases one after the other (see module doc).

    Args:
        arms: The arm controller.
        phases: The phases, in order.
    """

    def __init__(self, arms: Arms, phases: Sequence[Phase]) -> None:
        self.arms = arms
        self.phases = tuple(phases)
        self.failure: ArmFailure | None = None
        self._index = 0
        self._phase_start = 0.0
        self._wheel_hold = (0.0, 0.0)

    def _hold_wheels(self) -> None:
        base_io = self.arms.base_io
        (left, right), (left_hold, right_hold) = base_io.wheel_angles(), self._wheel_hold
        base_io.command_wheels(
            WHEEL_HOLD_GAIN * (left_hold - left), WHEEL_HOLD_GAIN * (right_hold - right)
        )

    def start(self) -> None:
        """Holds the base still and begins the first phase."""
        self._wheel_hold = self.arms.base_io.wheel_angles()
        self._hold_wheels()
        self.failure = None
        self._index = 0
        self._phase_start = 0.0
        self.phases[0].begin(self.arms)

    def control(self, time: float) -> SkillOutcome | None:
        """Runs one control period of the current phase."""
        arms = self.arms
        arms.update_mechanisms()
        self._hold_wheels()
        while True:
            status = self.phases[self._index].step(arms, time - self._phase_start)
            if isinstance(status, ArmFailure):
                self.failure = status
                return SkillOutcome(SkillStatus.FAILED, f"{status.value} in phase {self._index}")
            if not status:
                return None
            self._index += 1
            if self._index == len(self.phases):
                return SkillOutcome(SkillStatus.DONE)
            self._phase_start = time
            self.phases[self._index].begin(arms)

    def stop(self) -> None:
        """Holds the arms at their reference and the base still."""
        self.arms.base_io.command_wheels(0.0, 0.0)
        self.arms.hold()


def run_phases(arms: Arms, phases: Sequence[Phase], budget_seconds: float) -> ArmResult:
    """Runs phases as one skill under the arms' runner and types its result.

    Args:
        arms: The arm controller.
        phases: The phases, in order.
        budget_seconds: Simulated-time budget, in seconds.

    Returns:
        The result; a spent budget is the failure ``BUDGET``.
    """
    sequence = ArmSequence(arms, phases)
    result = arms.runner.run(sequence, budget_seconds)
    failure = sequence.failure
    if result.status is SkillStatus.FAILED and failure is None:
        failure = ArmFailure.BUDGET
    return ArmResult(result, failure)
