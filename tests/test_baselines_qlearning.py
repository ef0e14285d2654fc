"""Q-learning reaches the optimal policy on a small world whose optimum BFS knows."""

from __future__ import annotations

from itertools import permutations

import numpy as np
import pytest

from learner.baselines.protocol import Budget, greedy_path, train
from learner.baselines.qlearning import QLearner, QLearningOptions
from learner.baselines.tabular import TabularTask
from learner.errors import UsageError
from worlds.hanoi import Hanoi
from worlds.name_tags import NameTags
from worlds.search import shortest_solution


def three_tag_starts() -> list[NameTags]:
    return [NameTags(list(order)) for order in permutations(["Ann", "Bob", "Cal"])]


def trained(starts, seed: int = 0, extra_rounds: int = 0) -> QLearner:
    task = TabularTask(starts)
    rng = np.random.default_rng(seed)
    learner = QLearner(task, QLearningOptions(), rng)
    assert train(learner, Budget(max_actions=2_000_000), rng).converged
    for _ in range(extra_rounds):
        for start in task.start_ids:
            learner.run_episode(start, 1000)
    return learner


@pytest.mark.parametrize("starts", [three_tag_starts(), [Hanoi(3)]], ids=["3 tags", "hanoi 3"])
def test_the_greedy_policy_becomes_optimal_on_every_start(starts) -> None:
    learner = trained(starts, extra_rounds=300)
    for instance, start in zip(starts, learner.task.start_ids, strict=True):
        path = greedy_path(learner, start, 1000)
        assert path is not None and len(path) == shortest_solution(instance)


def test_converged_greedy_policy_solves_every_start() -> None:
    learner = trained(three_tag_starts())
    assert learner.unsolved(learner.task.start_ids, 1000) == []


def test_the_same_seed_gives_the_same_counts_and_another_seed_others() -> None:
    def counts(seed: int) -> tuple[int, int]:
        task = TabularTask(three_tag_starts())
        rng = np.random.default_rng(seed)
        result = train(QLearner(task, QLearningOptions(), rng), Budget(), rng)
        return result.physical_actions, result.episodes

    assert counts(3) == counts(3)
    assert counts(3) != counts(4)


@pytest.mark.parametrize(
    ("options", "message"),
    [
        ({"learning_rate": 0.0}, "learning rate 0.0"),
        ({"discount": 1.5}, "discount 1.5"),
        ({"epsilon": 1.0}, "epsilon 1.0"),
    ],
)
def test_bad_tuning_is_a_one_line_usage_error(options, message) -> None:
    with pytest.raises(UsageError, match=message):
        QLearningOptions(**options)
