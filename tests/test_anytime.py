"""The anytime replay check: offline, from memory, on the later examples only."""

from __future__ import annotations

from learner.anytime import ReplayCheck
from learner.learn import learn
from learner.memory import Explorer
from learner.options import LearnOptions
from tests.corridor import Corridor
from worlds.env import SymbolicEnv
from worlds.hanoi import Hanoi

OPTIONS = LearnOptions(algo="fast", anytime="replay")
REACH = {(0, 1): "R", (0, 2): "R", (0, 3): "Q"}


def explorer_knowing_the_longer_corridor() -> tuple[Explorer, list[Corridor], SymbolicEnv]:
    env = SymbolicEnv()
    examples = Corridor.training_examples("reach")
    explorer = Explorer(env, OPTIONS)
    explorer.begin_example(1, examples[1])
    explorer.act(explorer.env.state(), "R")
    explorer.act(explorer.env.state(), "R")
    explorer.begin_example(0, examples[0])
    return explorer, examples, env


def test_a_policy_that_solves_the_later_examples_from_memory_passes() -> None:
    explorer, examples, env = explorer_knowing_the_longer_corridor()
    before = env.counters.physical_actions
    assert ReplayCheck(explorer, examples, OPTIONS).passes(REACH, 0) == (2.0, REACH)
    assert env.counters.physical_actions == before
    assert explorer.world is examples[0]


def test_a_policy_with_a_hole_or_an_unknown_transition_does_not_pass() -> None:
    explorer, examples, _ = explorer_knowing_the_longer_corridor()
    check = ReplayCheck(explorer, examples, OPTIONS)
    assert check.passes({(0, 1): "R", (0, 3): "Q"}, 0) is None
    assert check.passes({(0, 1): "L", (0, 2): "R", (0, 3): "Q"}, 0) is None


def test_a_later_example_never_visited_is_inconclusive() -> None:
    examples = Corridor.training_examples("reach")
    explorer = Explorer(SymbolicEnv(), OPTIONS)
    explorer.begin_example(0, examples[0])
    assert ReplayCheck(explorer, examples, OPTIONS).passes(REACH, 0) is None


def test_the_robot_stops_acting_at_the_first_success_of_the_last_example() -> None:
    exact = learn(Hanoi, options=LearnOptions(algo="fast"))
    anytime = learn(Hanoi, options=OPTIONS)
    assert len(anytime.tied) == 1
    assert anytime.metric_minutes < exact.metric_minutes
    assert anytime.policy.entries == exact.policy.entries
