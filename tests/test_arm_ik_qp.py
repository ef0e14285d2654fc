"""One differential-IK step handed to DAQP directly: bit-identical to mink.solve_ik."""

import mink
import numpy as np
import pytest

from scenes.workbench import TORSO_LIFT, ready_posture
from skills.arm.ik import IK_STEP, ArmKinematics, HandTarget, top_down_rotation
from skills.arm.ik_qp import ik_velocity


@pytest.fixture(scope="module")
def kinematics() -> ArmKinematics:
    return ArmKinematics(TORSO_LIFT)


def _tasks(kinematics: ArmKinematics, rng: np.random.Generator, sides: list[str]) -> list:
    tasks = [kinematics._posture]
    for side in sides:
        target = HandTarget(
            rng.uniform([0.2, -0.4, 0.3], [0.6, 0.4, 0.8]), top_down_rotation(rng.uniform(0, 3))
        )
        task = kinematics._frame_tasks[side]
        task.set_target(
            mink.SE3.from_rotation_and_translation(
                mink.SO3.from_matrix(target.rotation), target.position
            )
        )
        tasks.append(task)
    return tasks


def test_the_step_is_mink_s_bit_for_bit_with_and_without_collision_avoidance(kinematics):
    rng = np.random.default_rng(7)
    seed = ready_posture(kinematics)
    configuration = kinematics.configuration
    limits = [*kinematics._limits, kinematics._collision_limit]
    for trial in range(60):
        q = np.clip(seed + rng.normal(0.0, 0.6, 14), kinematics.lower, kinematics.upper)
        configuration.update(q)
        kinematics._posture.set_target(
            np.clip(seed + rng.normal(0.0, 0.1, 14), kinematics.lower, kinematics.upper)
        )
        tasks = _tasks(kinematics, rng, (["left"], ["right"], ["left", "right"])[trial % 3])
        chosen = limits if trial % 2 else kinematics._limits
        expected = mink.solve_ik(configuration, tasks, IK_STEP, "daqp", 1e-3, limits=chosen)
        assert np.array_equal(ik_velocity(configuration, tasks, IK_STEP, 1e-3, chosen), expected)


def test_a_step_needs_an_active_limit(kinematics):
    kinematics.configuration.update(ready_posture(kinematics))
    tasks = _tasks(kinematics, np.random.default_rng(1), ["left"])
    with pytest.raises(ValueError, match="no limit"):
        ik_velocity(kinematics.configuration, tasks, IK_STEP, 1e-3, [])
