"""A learned task as a high-level action: the tower task calling the learned on(X, Y)."""

from __future__ import annotations

import numpy as np
import pytest

from learner.compose import LearnedTask, composed_tower
from learner.errors import SubtaskFailedError
from learner.evaluate import evaluate, random_instances
from learner.learn import learn
from learner.policy import Policy
from worlds.blocks_args import BlocksArgs


@pytest.fixture(scope="module")
def on_policy() -> Policy:
    return learn(BlocksArgs, "args").policy


def test_on_runs_the_learned_policy_with_the_focus_pair_as_arguments(on_policy) -> None:
    task = LearnedTask(on_policy)
    tower = composed_tower(task)([["A", "C", "D"], ["B"]], ["B", "C", "D"])
    built = tower.step(tower.start(), "ON")
    assert built.stacks == (("A",), ("B", "C"), ("D",))
    assert task.calls == 1 and task.physical_actions == 2


def test_a_failing_subtask_is_an_error_naming_the_instance() -> None:
    empty = Policy("blocks", "args", {})
    tower = composed_tower(LearnedTask(empty))([["A"], ["B"]], ["A", "B"])
    with pytest.raises(SubtaskFailedError, match="no entry for D"):
        tower.step(tower.start(), "ON")


def test_the_tower_policy_learned_over_the_learned_on_builds_random_towers(on_policy) -> None:
    task = LearnedTask(on_policy)
    tower = composed_tower(task)
    policy = learn(tower, "tower").policy
    rng = np.random.default_rng(2)
    report = evaluate(policy, random_instances(tower, 300, (3, 6), rng, "tower"))
    assert report.solved == report.instances == 300
    assert task.calls > 300 and task.physical_actions >= task.calls
