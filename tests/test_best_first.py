"""The best-first scheduler of ``--algo fast``: levels, backtracking, determinism,
and a learner that sees the world only through the Env protocol."""

from __future__ import annotations

from collections.abc import Hashable
from typing import Any

import pytest

from learner.learn import learn
from learner.options import LearnOptions
from tests.corridor import Corridor
from worlds.base import World
from worlds.binary_add import BinaryAdd
from worlds.box_inspection import Inspect
from worlds.env import Counters, StepResult, SymbolicEnv
from worlds.hanoi import Hanoi
from worlds.name_tags import NameTags

FAST = LearnOptions(algo="fast")

#: What the learner may read of an instance: the action set (with its declared
#: physical parts), the undo function, the descriptor table's size, its name for
#: messages, and whether the task is complete at the start (the set-up tells).
STATIC = {"actions", "action", "undo", "descriptor_table", "describe", "is_goal"}


class RecordedWorld:
    """An instance seen through a recorder: every attribute the learner reads."""

    def __init__(self, world: World[Any], log: list[tuple[str, tuple[Any, ...]]]) -> None:
        self._world, self._log = world, log

    def __getattr__(self, name: str) -> Any:
        value = getattr(self._world, name)
        if not callable(value):
            self._log.append((name, ()))
            return value

        def recorded(*args: Any) -> Any:
            self._log.append((name, args))
            return value(*args)

        return recorded


class RecordingEnv:
    """A symbolic Env that records every call the learner makes of it."""

    def __init__(self) -> None:
        self._env = SymbolicEnv()
        self.calls: list[str] = []

    @property
    def counters(self) -> Counters:
        self.calls.append("counters")
        return self._env.counters

    @property
    def world(self) -> World[Any]:
        self.calls.append("world")
        return self._env.world

    def reset(self, instance: RecordedWorld) -> None:
        self.calls.append("reset")
        self._env.reset(instance._world)

    def state(self) -> Hashable:
        self.calls.append("state")
        return self._env.state()

    def descriptor(self) -> int:
        self.calls.append("descriptor")
        return self._env.descriptor()

    def act(self, action: str) -> StepResult:
        self.calls.append("act")
        return self._env.act(action)


@pytest.mark.parametrize(
    ("world", "variant", "anytime"),
    [
        (BinaryAdd, "compound", "off"),
        (NameTags, "default", "off"),
        (Hanoi, "default", "replay"),
        (Hanoi, "default", "calibrated"),
    ],
)
def test_the_learner_uses_only_the_env_protocol_the_action_set_and_undo(
    world: type[World[Any]], variant: str, anytime: str
) -> None:
    log: list[tuple[str, tuple[Any, ...]]] = []
    examples = world.training_examples(variant)
    recorded = [RecordedWorld(example, log) for example in examples]
    env = RecordingEnv()
    options = LearnOptions(algo="fast", anytime=anytime)
    result = learn(world, variant, options, env=env, examples=recorded)  # type: ignore[arg-type]
    assert set(env.calls) <= {"counters", "reset", "state", "descriptor", "act"}
    assert {name for name, _ in log} <= STATIC
    starts = {example.start() for example in examples}
    assert all(args[0] in starts for name, args in log if name == "is_goal")
    plain = learn(world, variant, options)
    assert result.policy.entries == plain.policy.entries
    assert result.physical_actions == plain.physical_actions == env._env.counters.physical_actions


def test_two_runs_give_identical_policies_and_counts() -> None:
    first, second = learn(BinaryAdd, "compound", FAST), learn(BinaryAdd, "compound", FAST)
    assert [p.entries for p in first.tied] == [p.entries for p in second.tied]
    assert first.stats()["physical_actions"] == second.stats()["physical_actions"]
    assert (first.episodes, first.trials) == (second.episodes, second.trials)


def test_the_return_corridor_gets_the_brute_force_minimum_with_one_sub_policy() -> None:
    result = learn(Corridor, "return", FAST)
    assert result.cost == 6
    assert {m for m, _ in result.policy.entries} == {0, 1}


def test_an_example_with_no_extension_sends_the_search_back_to_the_earlier_one() -> None:
    visited: list[int] = []
    result = learn(Inspect, options=FAST, progress=lambda i, n, s: visited.append(i))
    assert visited[:3] == [0, 1, 0] and visited[-1] == 2
    assert result.policy.entries


def test_fast_learns_binary_addition_cheaper_than_reversing() -> None:
    fast = learn(BinaryAdd, "compound", FAST)
    reversing = learn(BinaryAdd, "compound", LearnOptions(algo="reversing"))
    assert fast.metric_minutes < reversing.metric_minutes / 2
    assert fast.policy.entries == reversing.policy.entries


def test_stats_record_the_fast_options() -> None:
    stats = learn(Corridor, "reach", FAST).stats()
    assert (stats["algo"], stats["legality"], stats["anytime"]) == (
        "fast",
        "defer-until-failure",
        "calibrated",
    )
    assert stats["feature_legality"] is True
    assert "legality" not in learn(Corridor, "reach", LearnOptions()).stats()
