"""Tests of the F/L/R base actions: grid bookkeeping, accuracy, refusals and determinism."""

import math

import numpy as np
import pytest

from benchmarks.base_skills_accuracy import AccuracyReport, run_sequence
from scenes.arena import WallSegment, ground_truth_base_pose, tile_centre
from skills.base.actions import grid_step, next_grid_pose
from skills.errors import SkillParameterError
from skills.result import SkillStatus
from tests.conftest import make_base


@pytest.mark.parametrize(
    ("heading_deg", "step"), [(0.0, (1, 0)), (45.0, (1, 1)), (180.0, (-1, 0)), (315.0, (1, -1))]
)
def test_grid_step_points_to_the_neighbouring_tile(heading_deg: float, step: tuple) -> None:
    assert grid_step(heading_deg) == step


def test_next_grid_pose_turns_by_one_step_and_wraps_the_heading() -> None:
    assert next_grid_pose((3, 3), 0.0, "R", 45.0) == ((3, 3), 315.0)
    assert next_grid_pose((3, 3), 270.0, "L", 90.0) == ((3, 3), 0.0)
    assert next_grid_pose((3, 3), 135.0, "F", 45.0) == ((2, 4), 135.0)


def test_an_unknown_action_name_is_rejected() -> None:
    with pytest.raises(SkillParameterError, match="'F', 'L', 'R', 'B'"):
        next_grid_pose((0, 0), 0.0, "X", 90.0)


def test_back_moves_to_the_tile_behind_keeping_the_heading() -> None:
    assert next_grid_pose((3, 3), 90.0, "B", 90.0) == ((3, 2), 90.0)


@pytest.mark.parametrize(("heading_deg", "turn_step_deg"), [(0.0, 30.0), (45.0, 90.0)])
def test_a_bad_turn_step_or_heading_is_rejected(heading_deg: float, turn_step_deg: float) -> None:
    with pytest.raises(SkillParameterError):
        make_base(heading_deg=heading_deg, turn_step_deg=turn_step_deg)


@pytest.mark.parametrize(("walled", "turn_step_deg"), [(False, 45.0), (True, 90.0)])
def test_random_action_sequences_end_on_the_predicted_tile_and_heading(
    walled: bool, turn_step_deg: float
) -> None:
    report = AccuracyReport()
    rng = np.random.default_rng(7)
    for _ in range(3):
        run_sequence(report, rng, 10, walled, turn_step_deg)
    assert report.actions == 30
    assert report.mismatches == 0
    assert report.max_position_error < 0.01
    assert report.max_heading_error_deg < 1.0


def test_a_diagonal_forward_moves_to_the_corner_neighbour() -> None:
    base = make_base(cols=4, rows=4, tile=(1, 1), heading_deg=45.0)
    result = base.actions.forward()
    x, y, _ = ground_truth_base_pose(base.model, base.data)
    assert result.status is SkillStatus.DONE
    assert base.actions.tile == (2, 2)
    assert math.dist((x, y), tile_centre(2, 2)) < 0.01


@pytest.mark.parametrize("heading_deg", [90.0, 135.0])
def test_forward_towards_a_near_wall_is_refused_and_leaves_the_robot_in_place(
    heading_deg: float,
) -> None:
    base = make_base(cols=2, rows=2, tile=(0, 1), heading_deg=heading_deg, outer_walls=True)
    before = ground_truth_base_pose(base.model, base.data)
    result = base.actions.forward()
    after = ground_truth_base_pose(base.model, base.data)
    assert result.status is SkillStatus.REFUSED
    assert result.steps > 0
    assert base.actions.tile == (0, 1)
    assert math.dist(before[:2], after[:2]) < 0.01
    assert abs(math.degrees(after[2] - before[2])) < 1.0


def test_forward_through_an_interior_wall_is_refused_but_forward_along_it_is_not() -> None:
    wall = WallSegment((1, 0), (1, 2))
    base = make_base(cols=3, rows=2, tile=(0, 0), turn_step_deg=90.0, interior_walls=(wall,))
    assert base.actions.forward().status is SkillStatus.REFUSED
    assert base.actions.left().done
    assert base.actions.forward().status is SkillStatus.DONE
    assert base.actions.tile == (0, 1)


def test_back_drives_one_tile_backwards_and_a_wall_behind_refuses_it() -> None:
    base = make_base(cols=2, rows=2, tile=(0, 1), heading_deg=90.0, outer_walls=True)
    assert base.actions.act("B").status is SkillStatus.DONE
    x, y, yaw = ground_truth_base_pose(base.model, base.data)
    assert base.actions.tile == (0, 0)
    assert math.dist((x, y), tile_centre(0, 0)) < 0.01
    assert abs(math.degrees(yaw) - 90.0) < 1.0
    refused = base.actions.act("B")
    assert refused.status is SkillStatus.REFUSED and "behind" in refused.reason
    assert base.actions.tile == (0, 0)


def test_forward_with_a_wall_one_tile_further_is_carried_out() -> None:
    base = make_base(cols=2, rows=2, tile=(0, 0), heading_deg=90.0, outer_walls=True)
    assert base.actions.forward().status is SkillStatus.DONE
    assert base.actions.tile == (0, 1)


def test_an_action_sequence_is_bit_identical_when_rerun_from_the_same_state() -> None:
    trajectories = []
    for _ in range(2):
        trajectory: list[np.ndarray] = []
        base = make_base(cols=2, rows=2, tile=(0, 0), outer_walls=True, trajectory=trajectory)
        for action in ("F", "L", "L", "F", "R", "F"):
            base.actions.act(action)
        trajectories.append(np.array(trajectory))
    assert np.array_equal(trajectories[0], trajectories[1])


def test_left_and_right_turn_by_the_turn_step_and_update_the_nominal_heading() -> None:
    base = make_base(turn_step_deg=90.0)
    assert base.actions.left().done
    assert base.actions.heading_deg == 90.0
    assert base.actions.right().done and base.actions.right().done
    assert base.actions.heading_deg == 270.0
    _, _, yaw = ground_truth_base_pose(base.model, base.data)
    assert abs(math.degrees(math.remainder(yaw + math.pi / 2, math.tau))) < 1.0
