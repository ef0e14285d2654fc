"""The anytime stops: the replay check (offline, from memory, on the later examples
only) and the calibrated stop (only where the first success was always a cheapest)."""

from __future__ import annotations

from learner.anytime import Calibration, ReplayCheck
from learner.learn import learn
from learner.memory import Explorer
from learner.options import LearnOptions
from tests.corridor import Corridor
from worlds.env import SymbolicEnv
from worlds.green_box import GreenBox
from worlds.hanoi import Hanoi

OPTIONS = LearnOptions(algo="fast", anytime="replay")
EXACT = LearnOptions(algo="fast", anytime="off")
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
    exact = learn(Hanoi, options=EXACT)
    anytime = learn(Hanoi, options=OPTIONS)
    assert len(anytime.tied) == 1
    assert anytime.metric_minutes < exact.metric_minutes
    assert anytime.policy.entries == exact.policy.entries


def test_calibration_needs_one_verdict_and_every_verdict_yes() -> None:
    calibration = Calibration()
    calibration.record(None)
    assert not calibration.holds
    calibration.record(True)
    assert calibration.holds
    calibration.record(False)
    calibration.record(True)
    assert not calibration.holds


def test_the_calibrated_stop_learns_hanoi_cheaper_with_the_exact_policy() -> None:
    exact = learn(Hanoi, options=EXACT)
    calibrated = learn(Hanoi, options=LearnOptions(algo="fast", anytime="calibrated"))
    assert calibrated.physical_actions < exact.physical_actions
    assert calibrated.policy.entries == exact.policy.entries


def test_a_dearer_first_success_in_an_earlier_example_keeps_the_last_one_exact() -> None:
    exact = learn(GreenBox, options=EXACT)
    calibrated = learn(GreenBox, options=LearnOptions(algo="fast", anytime="calibrated"))
    assert (calibrated.physical_actions, calibrated.episodes) == (
        exact.physical_actions,
        exact.episodes,
    )
    assert calibrated.policy.entries == exact.policy.entries
