"""R-max explores its optimistic model, then follows optimal paths on small worlds."""

from __future__ import annotations

from itertools import permutations

import numpy as np
import pytest

from learner.baselines.protocol import Budget, greedy_path, train
from learner.baselines.rmax import RMaxLearner, RMaxOptions
from learner.baselines.tabular import TabularTask
from learner.baselines.variants import GreenBoxWithoutFocus
from learner.errors import UsageError
from worlds.cheapest import cheapest_solution
from worlds.green_box import GreenBox
from worlds.hanoi import Hanoi
from worlds.name_tags import NameTags
from worlds.search import shortest_solution

THREE_TAGS = [NameTags(list(order)) for order in permutations(["Ann", "Bob", "Cal"])]


def trained(starts, threshold: int = 1) -> tuple[RMaxLearner, object]:
    task = TabularTask(starts)
    rng = np.random.default_rng(0)
    learner = RMaxLearner(task, RMaxOptions(threshold), rng)
    return learner, train(learner, Budget(max_actions=1_000_000), rng)


@pytest.mark.parametrize("starts", [THREE_TAGS, [Hanoi(3)]], ids=["3 tags", "hanoi 3"])
def test_the_learned_policy_is_optimal_on_every_start(starts) -> None:
    learner, result = trained(starts)
    assert result.converged
    for instance, start in zip(starts, learner.task.start_ids, strict=True):
        path = greedy_path(learner, start, 1000)
        assert path is not None and len(path) == shortest_solution(instance)


def test_unequal_costs_are_planned_by_cost() -> None:
    starts = GreenBox.all_starts(3, 2)
    learner, result = trained([GreenBoxWithoutFocus(s) for s in starts])
    assert result.converged
    costs = learner.task.action_costs
    for instance, start in zip(starts, learner.task.start_ids, strict=True):
        path = greedy_path(learner, start, 1000)
        assert sum(costs[a] for a in path) == cheapest_solution(instance)


def test_every_reachable_pair_becomes_known_exactly_at_the_threshold() -> None:
    once, _ = trained(THREE_TAGS)
    twice, result = trained(THREE_TAGS, threshold=2)
    assert result.converged
    assert once.values_learned() == twice.values_learned()
    assert 1 not in twice.attempts


def test_r_max_is_deterministic() -> None:
    counts = [trained(THREE_TAGS)[1] for _ in range(2)]
    assert counts[0].physical_actions == counts[1].physical_actions
    assert counts[0].episodes == counts[1].episodes


def test_a_threshold_below_one_is_a_usage_error() -> None:
    with pytest.raises(UsageError, match="known-count threshold 0"):
        RMaxOptions(0)
