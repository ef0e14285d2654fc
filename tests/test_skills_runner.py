"""Tests of the skill runner: budgets, typed results and input validation."""

import math

import mujoco
import numpy as np
import pytest

from skills.base.drive import DriveStraight
from skills.errors import SkillParameterError
from skills.result import SkillStatus
from skills.runner import SkillRunner, step_period
from tests.conftest import make_base


def test_a_skill_that_overruns_its_budget_fails_and_stops_the_wheels() -> None:
    base = make_base()
    result = base.runner.run(DriveStraight(base.base_io, base.odometry, 1.0), budget_seconds=0.3)
    assert result.status is SkillStatus.FAILED
    assert "budget" in result.reason
    assert result.sim_seconds == pytest.approx(0.3)
    assert tuple(base.data.ctrl[:2]) == (0.0, 0.0)


def test_the_result_counts_simulated_seconds_and_physics_steps() -> None:
    base = make_base()
    result = base.runner.run(DriveStraight(base.base_io, base.odometry, 0.3))
    assert result.done
    assert result.steps == round(result.sim_seconds / base.model.opt.timestep)
    assert base.data.time == pytest.approx(result.sim_seconds)


def test_a_non_positive_budget_is_rejected() -> None:
    base = make_base()
    with pytest.raises(SkillParameterError):
        base.runner.run(DriveStraight(base.base_io, base.odometry, 0.3), budget_seconds=0.0)


def test_a_control_period_below_one_step_is_rejected() -> None:
    base = make_base()
    with pytest.raises(SkillParameterError):
        SkillRunner(base.model, base.data, base.base_io, control_steps=0)


def test_the_robot_stays_upright_through_a_full_speed_drive() -> None:
    base = make_base(cols=5, rows=5, tile=(2, 2), heading_deg=45.0)
    uprightness = []
    base.runner.observer = lambda _: uprightness.append(base.base_io.imu_uprightness())
    base.runner.run(DriveStraight(base.base_io, base.odometry, math.sqrt(2.0)))
    assert min(uprightness) > math.cos(math.radians(2.0))


def test_a_period_with_the_sensors_in_its_last_step_only_equals_mj_step_bit_for_bit() -> None:
    base = make_base()
    model = base.model
    base.data.ctrl[:2] = (3.0, -2.0)  # the wheels turning: range finders, IMU, encoders move
    twin = mujoco.MjData(model)
    mujoco.mj_copyData(twin, model, base.data)
    flags = model.opt.disableflags
    for _ in range(20):
        step_period(model, base.data, 5)
        mujoco.mj_step(model, twin, nstep=5)
    assert model.opt.disableflags == flags
    for name in ("qpos", "qvel", "act", "qacc_warmstart", "sensordata", "xpos", "cacc"):
        assert np.array_equal(getattr(base.data, name), getattr(twin, name)), name
    assert base.data.time == twin.time


def test_a_period_that_calls_back_after_each_step_equals_mj_step_bit_for_bit() -> None:
    base = make_base()
    model = base.model
    base.data.ctrl[:2] = (3.0, -2.0)
    twin = mujoco.MjData(model)
    mujoco.mj_copyData(twin, model, base.data)
    seen: list[tuple[float, bool]] = []

    def after_step(data: mujoco.MjData) -> None:  # the time, and whether the sensors ran
        seen.append((data.time, bool(model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_SENSOR)))

    for _ in range(4):
        step_period(model, base.data, 5, after_step)
        mujoco.mj_step(model, twin, nstep=5)
    step = model.opt.timestep
    assert [time for time, _ in seen] == pytest.approx([step * (i + 1) for i in range(20)])
    assert [quiet for _, quiet in seen] == [True, True, True, True, False] * 4
    for name in ("qpos", "qvel", "act", "qacc_warmstart", "sensordata", "xpos", "cacc"):
        assert np.array_equal(getattr(base.data, name), getattr(twin, name)), name
