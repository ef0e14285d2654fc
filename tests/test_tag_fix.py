"""skills.base.tag_fix: the moments the base's reader leaves and reaches floor tags correct
the odometry along the way."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robot_model.home import ROBOT_PREFIX
from scenes.registry import make_env
from skills.base.tag_fix import (
    MAX_TAG_STEP,
    ODOMETRY_LAG,
    TAG_GAIN,
    Crossing,
    FloorTags,
    TagWatch,
    along_error,
    correct_along,
)
from skills.errors import SkillParameterError
from skills.result import SkillOutcome, SkillStatus
from worlds.two_rooms import TwoRooms

START, END = (0.5, 0.5), (1.5, 0.5)
TILES = ((0, 0), (1, 0))
RADIUS = 0.2


def test_crossings_where_the_range_says_measure_no_error() -> None:
    crossings = [Crossing((0, 0), False, 0.7, 0.5), Crossing((1, 0), True, 1.3, 0.5)]
    assert along_error(crossings, START, END, TILES, RADIUS) == pytest.approx(0.0)


def test_an_odometry_ahead_along_the_way_measures_a_positive_error() -> None:
    crossings = [Crossing((0, 0), False, 0.73, 0.5), Crossing((1, 0), True, 1.33, 0.5)]
    assert along_error(crossings, START, END, TILES, RADIUS) == pytest.approx(0.03)


def test_a_lateral_offset_shortens_the_expected_chord() -> None:
    chord = math.sqrt(RADIUS**2 - 0.1**2)
    crossings = [Crossing((1, 0), True, 1.5 - chord, 0.6)]
    assert along_error(crossings, START, END, TILES, RADIUS) == pytest.approx(0.0)


def test_a_misread_tag_or_an_implausible_crossing_is_not_used() -> None:
    misread = [Crossing((4, 4), True, 1.0, 0.5), Crossing((0, 0), True, 0.7, 0.5)]
    assert along_error(misread, START, END, TILES, RADIUS) is None
    far = [Crossing((1, 0), True, 1.0, 0.5)]
    assert along_error(far, START, END, TILES, RADIUS) is None


def test_the_correction_takes_part_of_the_error_at_most_one_step() -> None:
    class Pose:
        x, y = 1.5, 0.5

    pose = Pose()
    assert correct_along(pose, 0.01, START, END) == pytest.approx(0.005)
    assert pose.x == pytest.approx(1.495)
    assert correct_along(pose, -1.0, START, END) == pytest.approx(-MAX_TAG_STEP)
    assert pose.x == pytest.approx(1.495 + MAX_TAG_STEP)


def test_floor_tags_need_a_positive_radius() -> None:
    with pytest.raises(SkillParameterError, match="radius"):
        FloorTags(lambda: None, 0.0)


def test_a_tag_watch_records_each_change_of_the_read_between_two_periods() -> None:
    class Pose:
        x, y = 0.5, 0.5

    class Drive:
        def start(self) -> None:
            pass

        def control(self, time: float) -> SkillOutcome | None:
            pose.x += 0.01
            return SkillOutcome(SkillStatus.DONE) if pose.x > 1.49 else None

        def stop(self) -> None:
            pass

    def read() -> tuple[int, int] | None:
        return (0, 0) if pose.x < 0.705 else (1, 0) if pose.x > 1.295 else None

    pose = Pose()
    watch = TagWatch(Drive(), read, pose)
    watch.start()
    while watch.control(0.0) is None:
        pass
    left, reached = watch.crossings
    assert (left.tile, left.reached, reached.tile, reached.reached) == ((0, 0), False, (1, 0), True)
    assert left.x == pytest.approx(0.705 + ODOMETRY_LAG * 0.01)
    assert reached.x == pytest.approx(1.295 + ODOMETRY_LAG * 0.01)


def test_on_the_robot_an_odometry_error_along_the_way_is_measured_and_reduced() -> None:
    rooms = TwoRooms("east-west", ((2, 2), (2, 2)), 0, (3, 1), (0, 0), "E")
    env = make_env("two_rooms", np.random.default_rng(0))
    env.reset(rooms)
    stage = env.stage
    base = stage.scene.model.body(ROBOT_PREFIX + "base").id
    actions = stage._base.actions
    actions.odometry.x += 0.03  # the robot believes itself 3 cm further east than it is
    env.act("F")
    assert actions.last_tag_correction == pytest.approx(TAG_GAIN * 0.03, abs=0.002)
    true = stage.scene.data.xpos[base]
    error = math.hypot(actions.odometry.x - true[0], actions.odometry.y - true[1])
    assert error < (1 - TAG_GAIN) * 0.03 + 0.004
    env.close()
