"""Interruptible policies: errands in the middle of a run, then resume (learner.interrupt)."""

from __future__ import annotations

import numpy as np
import pytest

from learner.errors import UsageError
from learner.evaluate import evaluate, random_instances
from learner.executor import execute
from learner.interrupt import InterruptingEnv, PolicyErrand, RandomErrand
from learner.policy import Policy
from learner.reference import reference_policy
from worlds.blocks import Blocks
from worlds.env import SymbolicEnv
from worlds.keyed_rooms import KeyedRooms
from worlds.registry import all_worlds
from worlds.two_rooms import TwoRooms

SIZES = {"hanoi": (1, 6), "keyed_rooms": (1, 3), "binary_add": (1, 12)}


@pytest.mark.parametrize("cls", all_worlds(), ids=lambda c: c.name)
def test_every_world_solves_every_run_with_three_interruptions_and_counts_them(cls) -> None:
    rng = np.random.default_rng(11)
    low = cls.size_limits[0]
    sizes = SIZES.get(cls.name, (low, low + 6))
    instances = list(random_instances(cls, 40, sizes, rng))
    policy = reference_policy(instances[0])
    plain = evaluate(policy, instances)
    wrapper = InterruptingEnv(SymbolicEnv(), policy, 3, np.random.default_rng(1))
    report = evaluate(policy, instances, lambda: wrapper)
    tally = wrapper.finish()
    assert report.solved == plain.solved == 40
    assert report.mean_actions == plain.mean_actions
    assert tally.interruptions == 120 and tally.changed_returns == 0
    assert tally.extra_actions > 0 and tally.extra_physical_actions >= 0


def test_extra_actions_are_the_errands_and_the_returns_exactly() -> None:
    world = TwoRooms.default()
    policy = reference_policy(world)
    errand = RandomErrand((1, 1))
    inner = SymbolicEnv()
    wrapper = InterruptingEnv(inner, policy, 1, np.random.default_rng(0), errand)
    plain = execute(policy, SymbolicEnv(), world)
    before = inner.counters.physical_actions + inner.counters.mental_actions
    outcome = execute(policy, wrapper, world)
    tally = wrapper.finish()
    total = inner.counters.physical_actions + inner.counters.mental_actions - before
    baseline = plain.physical_actions + plain.mental_actions
    assert outcome.solved and tally.interruptions == 1
    assert tally.extra_actions == total - 2 * baseline
    assert tally.extra_actions in (0, 1 + 1, 1 + 9)  # nothing changed, a turn, or a move


def test_a_go_to_charger_errand_reaches_the_charger_and_comes_back() -> None:
    world = TwoRooms.default()
    policy = reference_policy(world)
    env = SymbolicEnv()
    env.reset(world)
    start = env.state()
    done = PolicyErrand(policy).run(env, np.random.default_rng(0))
    assert world.is_goal(env.state()) and done
    for before, action, after in reversed(done):
        for reverse in world.undo(before, action, after):
            env.act(reverse)
    assert env.state() == start


def test_bad_interruption_settings_are_usage_errors() -> None:
    policy = reference_policy(TwoRooms.default())
    with pytest.raises(UsageError, match="--interrupt 0"):
        InterruptingEnv(SymbolicEnv(), policy, 0, np.random.default_rng(0))
    with pytest.raises(UsageError, match="1 <= low <= high"):
        RandomErrand((3, 2))
    with pytest.raises(UsageError, match="main policy only"):
        PolicyErrand(Policy("two_rooms", "default", {(1, 1): "F"}))


@pytest.mark.parametrize("cls", all_worlds(), ids=lambda c: c.name)
def test_every_world_solves_every_run_when_events_move_objects_during_interruptions(cls) -> None:
    rng = np.random.default_rng(12)
    low = cls.size_limits[0]
    instances = list(random_instances(cls, 40, SIZES.get(cls.name, (low, low + 6)), rng))
    policy = reference_policy(instances[0])
    inner = SymbolicEnv()
    wrapper = InterruptingEnv(inner, policy, 3, np.random.default_rng(2), changes=True)
    report = evaluate(policy, instances, lambda: wrapper)
    tally = wrapper.finish()
    assert report.solved == 40 and tally.interruptions > 0
    assert tally.world_changes == inner.counters.restarts
    assert (tally.world_changes > 0) == (cls.name in ("blocks", "green_box", "name_tags"))


def test_world_changes_need_an_env_an_event_can_change() -> None:
    policy = reference_policy(TwoRooms.default())
    with pytest.raises(UsageError, match="world changes need"):
        InterruptingEnv(UnchangeableEnv(), policy, 1, np.random.default_rng(0), changes=True)


class UnchangeableEnv:
    """An Env without ``change`` (as the MuJoCo backend)."""

    counters = SymbolicEnv().counters


def test_an_excursion_errand_performs_only_actions_that_change_the_world() -> None:
    world = Blocks([["C", "A"], ["B"], ["D"]])
    env = SymbolicEnv()
    env.reset(world)
    for seed in range(20):
        before = env.counters.physical_actions + env.counters.mental_actions
        done = RandomErrand((3, 3), excursion=True).run(env, np.random.default_rng(seed))
        after = env.counters.physical_actions + env.counters.mental_actions
        assert len(done) == 3 == after - before  # three attempts, three changes


def test_a_glance_needs_no_physical_reversal_action_to_be_undone() -> None:
    world = KeyedRooms.training_examples()[0]
    env = SymbolicEnv()
    env.reset(world)
    drawn = set()
    for seed in range(20):
        errand = RandomErrand((1, 4), excursion=True, without_reversal_skills=True)
        for before, action, after in errand.run(env, np.random.default_rng(seed)):
            assert not {"B", "D"}.intersection(world.undo(before, action, after))
            drawn.add(action)
    assert drawn == {"L", "R"} or drawn == {"L", "R", "NK"}  # never F (B) or P (D)
