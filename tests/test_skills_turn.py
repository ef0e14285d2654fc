"""Tests of the turn-in-place skill."""

import math

import numpy as np
import pytest

from scenes.arena import ground_truth_base_pose, tile_centre
from skills.base.turn import TurnInPlace
from skills.result import SkillStatus
from tests.conftest import make_base


@pytest.mark.parametrize("angle_deg", [45.0, -90.0, 180.0])
def test_turn_in_place_ends_within_a_tenth_of_a_degree_on_the_same_spot(angle_deg: float) -> None:
    base = make_base(heading_deg=90.0)
    result = base.runner.run(TurnInPlace(base.base_io, base.odometry, math.radians(angle_deg)))
    x, y, yaw = ground_truth_base_pose(base.model, base.data)
    assert result.status is SkillStatus.DONE
    assert abs(math.degrees(math.remainder(yaw - math.radians(90.0 + angle_deg), math.tau))) < 0.1
    assert math.dist((x, y), tile_centre(1, 1)) < 1e-3


def test_turn_is_bit_identical_when_run_twice_from_the_same_state() -> None:
    trajectories = []
    for _ in range(2):
        trajectory: list[np.ndarray] = []
        base = make_base(trajectory=trajectory)
        base.runner.run(TurnInPlace(base.base_io, base.odometry, math.radians(-45.0)))
        trajectories.append(np.array(trajectory))
    assert len(trajectories[0]) > 50
    assert np.array_equal(trajectories[0], trajectories[1])


def test_the_heading_estimate_follows_the_turn_through_the_wrap_around() -> None:
    base = make_base(heading_deg=135.0)
    for _ in range(3):
        base.runner.run(TurnInPlace(base.base_io, base.odometry, math.radians(90.0)))
    assert base.odometry.heading == pytest.approx(math.radians(405.0), abs=math.radians(0.2))
