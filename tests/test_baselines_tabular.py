"""The lazy integer compilation: first-visit ids, memoised steps, the Markov check."""

from __future__ import annotations

import pytest

from learner.baselines.tabular import GOAL_REWARD, UNVISITED, NonMarkovFeaturesError, TabularTask
from learner.errors import LearnerError
from worlds.base import Action
from worlds.name_tags import NameTags


class CountingLine:
    """A corridor 0..3: ``R`` moves right, ``L`` left; the goal is cell 3."""

    name = "line"
    actions = (Action("R", "physical"), Action("L", "physical", 2.0))

    def __init__(self, start: int = 0, features=lambda cell: (("Cell", cell),)) -> None:
        self._start = start
        self._features = features
        self.steps = 0

    def start(self) -> int:
        return self._start

    def step(self, cell: int, action: str) -> int:
        self.steps += 1
        return min(cell + 1, 3) if action == "R" else max(cell - 1, 0)

    def is_goal(self, cell: int) -> bool:
        return cell == 3

    def propositional(self, cell: int):
        return self._features(cell)

    def describe(self) -> str:
        return f"line from {self._start}"


def test_states_get_ids_in_first_visit_order_and_steps_are_memoised() -> None:
    world = CountingLine()
    task = TabularTask([world])
    assert task.start_ids == [0] and task.state_count == 1
    assert task.next_state == [UNVISITED, UNVISITED]
    assert task.step(0, 0) == 1 and task.step(0, 0) == 1
    assert world.steps == 1
    assert task.step(1, 1) == 0 and world.steps == 2


def test_rewards_are_minus_the_cost_plus_ten_on_completion() -> None:
    task = TabularTask([CountingLine(start=2)])
    goal = task.step(0, 0)
    assert task.is_goal[goal]
    assert task.reward[0] == -1.0 + GOAL_REWARD
    task.step(0, 1)
    assert task.reward[1] == -2.0


def test_configurations_sharing_a_propositional_state_are_rejected() -> None:
    task = TabularTask([CountingLine(features=lambda cell: (("Far", cell > 1),))])
    with pytest.raises(NonMarkovFeaturesError, match="share the propositional state"):
        task.step(0, 0)


def test_start_sets_must_be_non_empty_and_share_one_action_set() -> None:
    with pytest.raises(LearnerError, match="at least one start"):
        TabularTask([])
    with pytest.raises(LearnerError, match="mix action sets"):
        TabularTask([CountingLine(), NameTags(["Bob", "Ann"])])


def test_several_start_instances_share_one_state_space() -> None:
    task = TabularTask([NameTags(["Bob", "Ann"]), NameTags(["Ann", "Bob"])])
    assert task.start_ids == [0, 1]
    assert task.step(0, 2) == task.state_count - 1  # G picks Bob up: a new state
