"""benchmarks.physics_runs: the timed env keeps physical actions apart from focus ones."""

import argparse
import functools

import numpy as np
import pytest

from benchmarks.physics_runs import (
    TimedEnv,
    base_line,
    physical_line,
    random_episodes,
    replay_ratios,
    sizes_range,
)
from scenes.hanoi_stage import HanoiStage
from worlds.binary_add import BinaryAdd
from worlds.env import SymbolicEnv
from worlds.green_box import GreenBox
from worlds.hanoi import Hanoi


def test_the_timed_env_times_physical_actions_apart_from_focus_ones_and_marks_refusals():
    env = TimedEnv("green_box")
    env.reset(GreenBox.training_examples()[0])
    outcomes = [env.act(action) for action in ("U", "PS", "G")]  # focus, refused, a grasp
    assert len(env.seconds) == 3
    assert [changed for _, changed in env.physical] == [o.changed for o in outcomes[1:]]
    assert env.physical[0][1] is False and env.physical[1][1] is True
    assert physical_line(env).startswith("physical actions 2, wall median")
    env.close()


def test_a_range_of_sizes_is_read_from_the_command_line_within_its_bounds():
    assert sizes_range("8,12", 2, 12) == (8, 12)
    for bad in ("8", "12,8", "1,5", "8,13", "a,b"):
        with pytest.raises(argparse.ArgumentTypeError, match=bad):
            sizes_range(bad, 2, 12)


def test_the_base_line_gives_the_count_median_and_maximum_of_the_base_moves():
    assert base_line([]) == "no base moves"
    assert base_line([0.5, 0.9, 0.7]) == "3 base-moving actions, wall median 0.70 s, max 0.90 s"


def test_random_actions_are_drawn_in_proportion_to_the_weights_given():
    class Recording(SymbolicEnv):
        def __init__(self) -> None:
            super().__init__()
            self.actions: list[str] = []

        def act(self, action):
            self.actions.append(action)
            return super().act(action)

    draw = functools.partial(BinaryAdd, "1" * 11, "0" * 11, "carry")
    leaning, even = Recording(), Recording()
    random_episodes(leaning, draw, 200, np.random.default_rng(0), 50, weights={"L": 12.0})
    random_episodes(even, draw, 200, np.random.default_rng(0), 50)
    assert leaning.actions.count("L") > 100 > 50 > even.actions.count("L")


def test_a_replay_of_a_grasp_carry_put_with_its_weld_ends_in_the_moves_bit_identical_state():
    stage = HanoiStage()
    instance = Hanoi.training_examples()[0]
    start = instance.start()
    legal = next(a.name for a in instance.actions if instance.step(start, a.name) != start)
    wall, cpu, identical = replay_ratios(stage, lambda: (instance, legal), 1)
    stage.close()
    # the ratios are timed: a loaded machine can slow the replay more than the move
    assert identical == [True] and wall[0] > 0.0 and cpu[0] > 0.0
