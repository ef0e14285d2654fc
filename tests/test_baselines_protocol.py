"""The seed's protocol: rounds over the starts, budgets, counts of physical and focus actions."""

from __future__ import annotations

from itertools import permutations

import numpy as np
import pytest

from learner.baselines.protocol import Budget, train
from learner.baselines.qlearning import QLearner, QLearningOptions
from learner.baselines.rmax import RMaxLearner, RMaxOptions
from learner.baselines.tabular import TabularTask
from learner.errors import UsageError
from worlds.blocks import Blocks
from worlds.name_tags import NameTags


def q_learner(starts, seed: int = 0) -> tuple[QLearner, np.random.Generator]:
    rng = np.random.default_rng(seed)
    return QLearner(TabularTask(starts), QLearningOptions(), rng), rng


def test_the_first_round_starts_once_from_every_start() -> None:
    starts = [NameTags(list(order)) for order in permutations(["Ann", "Bob", "Cal"])]
    rng = np.random.default_rng(0)
    learner = RMaxLearner(TabularTask(starts), RMaxOptions(), rng)
    result = train(learner, Budget(), rng)
    assert result.converged and result.starts == 6
    assert result.episodes >= 6 and result.rounds >= 1
    assert result.physical_actions == sum(learner.action_counts)


def test_an_action_budget_stops_training_unconverged_at_exactly_the_budget() -> None:
    learner, rng = q_learner([NameTags(["Dan", "Cal", "Bob", "Ann"])])
    result = train(learner, Budget(max_actions=500), rng)
    assert not result.converged and result.physical_actions == 500
    assert result.unsolved_starts == 1


def test_an_episode_budget_stops_training_after_that_many_episodes() -> None:
    learner, rng = q_learner([NameTags(["Dan", "Cal", "Bob", "Ann"])])
    result = train(learner, Budget(max_episodes=3, episode_step_limit=10), rng)
    assert not result.converged and result.episodes == 3 and result.physical_actions == 30


def test_focus_actions_are_counted_apart_from_physical_ones() -> None:
    starts = [s for s in Blocks.all_starts(3) if not s.is_goal(s.start())]
    learner, rng = q_learner(starts)
    result = train(learner, Budget(), rng)
    assert result.converged and result.mental_actions > 0 and result.physical_actions > 0
    assert result.actions == sum(learner.action_counts)


@pytest.mark.parametrize("field", ["max_actions", "max_episodes", "episode_step_limit"])
def test_budgets_must_be_positive(field) -> None:
    with pytest.raises(UsageError, match=f"{field.replace('_', '-')} 0 is not a positive"):
        Budget(**{field: 0})
