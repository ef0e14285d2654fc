"""Runs skills against the simulation with a control period and a simulated-time budget."""

import math
from collections.abc import Callable
from typing import Protocol

import mujoco

from skills.base.io import BaseIO
from skills.errors import SimulationWarningError, SkillParameterError
from skills.result import SkillOutcome, SkillResult, SkillStatus

DEFAULT_CONTROL_STEPS: int = 5
"""Physics steps per control period (10 ms at the 2 ms timestep)."""

DEFAULT_BUDGET_SECONDS: float = 6.0
"""Simulated-time budget of a skill unless the caller gives another, in seconds."""

MAX_TILT: float = math.radians(15.0)
"""Tilt of the IMU from the vertical beyond which the robot counts as tipping, in radians."""


class Skill(Protocol):
    """What the runner needs from a skill."""

    def start(self) -> None:
        """Prepares the skill from the current sensor readings."""

    def control(self, time: float) -> SkillOutcome | None:
        """Runs one control period at ``time`` seconds since the start; returns the outcome."""

    def stop(self) -> None:
        """Commands the actuators the skill uses to rest."""


def _warning_count(data: mujoco.MjData) -> int:
    return int(data.warning.number.sum())


_NO_SENSORS = int(mujoco.mjtDisableBit.mjDSBL_SENSOR)


def step_period(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    steps: int,
    after_step: Callable[[mujoco.MjData], None] | None = None,
) -> None:
    """Advance the physics by ``steps`` steps, computing the sensors in the last one only.

    The sensors feed nothing back into the physics, and each step's ``mj_forward``
    overwrites the sensor data, so the state and every array of ``data`` come out
    bit-identical to ``mj_step(model, data, nstep=steps)``, without the cost of the sensors
    in the other steps (the range finders' rays are tested against every geom; with the
    binary_add board's ink pixels in the physics model they were a sixth of a step).

    Args:
        model: The compiled model (its disable flags are restored on return).
        data: Its simulation data, advanced in place.
        steps: Physics steps, at least 1.
        after_step: Called with ``data`` after every step (a scene mechanism that follows
            contacts as they happen); it must not change the physics.
    """
    flags = model.opt.disableflags
    batches = [steps - 1, 1] if after_step is None else [1] * steps
    try:
        for index, count in enumerate(batches):
            if not count:
                continue
            last = index == len(batches) - 1
            model.opt.disableflags = flags if last else flags | _NO_SENSORS
            mujoco.mj_step(model, data, nstep=count)
            if after_step is not None:
                after_step(data)
    finally:
        model.opt.disableflags = flags


class SkillRunner:
    """Steps the physics between the control periods of a skill until it ends.

    Args:
        model: Compiled model containing the robot.
        data: Its simulation data, advanced in place.
        base_io: Sensor access of the base (for the tipping check).
        control_steps: Physics steps per control period, at least 1.
        observer: Called with the data after every control period, just before the physics
            advances (commands set, state not yet stepped); for logging and benchmarks.
        after_step: Called with the data after every physics step (see :func:`step_period`).

    Raises:
        SkillParameterError: If ``control_steps`` is smaller than 1.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        base_io: BaseIO,
        control_steps: int = DEFAULT_CONTROL_STEPS,
        observer: Callable[[mujoco.MjData], None] | None = None,
        after_step: Callable[[mujoco.MjData], None] | None = None,
    ) -> None:
        if control_steps < 1:
            raise SkillParameterError(f"control_steps must be at least 1, got {control_steps}")
        self.model = model
        self.data = data
        self.base_io = base_io
        self.control_steps = control_steps
        self.observer = observer
        self.after_step = after_step
        self.control_period = control_steps * model.opt.timestep
        """Control period, in seconds."""

    def run(self, skill: Skill, budget_seconds: float = DEFAULT_BUDGET_SECONDS) -> SkillResult:
        """Runs a skill until it ends, its budget is spent, or the robot tips.

        Args:
            skill: The skill to run.
            budget_seconds: Simulated time the skill may take, in seconds, positive.

        Returns:
            The skill's result, with the simulated time and physics steps it took.

        Raises:
            SkillParameterError: If the budget is not positive.
            SimulationWarningError: If MuJoCo raised a warning while the skill ran.
        """
        if budget_seconds <= 0.0:
            raise SkillParameterError(f"budget_seconds must be positive, got {budget_seconds}")
        model, data = self.model, self.data
        warnings_before = _warning_count(data)
        min_uprightness = math.cos(MAX_TILT)
        max_periods = math.ceil(budget_seconds / self.control_period - 1e-9)
        skill.start()
        periods = 0
        while True:
            outcome = skill.control(periods * self.control_period)
            if outcome is not None:
                break
            if periods == max_periods:
                skill.stop()
                outcome = SkillOutcome(
                    SkillStatus.FAILED, f"budget of {budget_seconds} s simulated time spent"
                )
                break
            if self.base_io.imu_uprightness() < min_uprightness:
                skill.stop()
                outcome = SkillOutcome(SkillStatus.FAILED, "the robot is tipping over")
                break
            if self.observer is not None:
                self.observer(data)
            step_period(model, data, self.control_steps, self.after_step)
            periods += 1
        if _warning_count(data) != warnings_before:
            raise SimulationWarningError(f"MuJoCo warned while running {type(skill).__name__}")
        steps = periods * self.control_steps
        return SkillResult(outcome.status, outcome.reason, steps * model.opt.timestep, steps)
