"""ExtendPolicy: the trial runs, their endings, the candidates, the counts.

The expected counts are derived by hand on ``Corridor(3, "reach")`` with
``max_size=4`` and no sub-policies (D1 left end, D2 middle, D3 right end):

1. the empty policy has no entry for D1 at the start: learning situation, push
   ``R`` and ``L``;
2. ``{D1: R}``: R (1 action) reaches the middle, D2 has no entry: push ``R``, ``L``;
3. ``{D1: R, D2: R}``: R reaches the right end, the task is complete, ``Q`` is
   written at D3: success at cost 2;
4. ``{D1: R, D2: L}``: R, L is back at the start: a loop, discarded;
5. ``{D1: L}``: L at the left end changes nothing: a loop, discarded.

Five trials. Basic (resuming at the gap): trials 2 and 3 carry on where the robot
stands; trial 4 needs a reset and R, L; after it the robot is at the start, so trial
5 carries on there: 5 actions, 2 episodes. Literal basic: every trial after the
first is a reset: trial 2 (R), 3 (R, R), 4 (R, L), 5 (L), but trial 2 follows the
set-up of trial 1 in which nothing moved: 6 actions, 4 episodes. Memory: R, then R
(the success), then a reset for L at the start (no way back is known), then R known
(1 s) and L: 5 actions, 2 episodes. Reversing: R (L at 1 is then known from the
undo), R, then back by two undo moves and L: 5 actions, 1 episode.
"""

from __future__ import annotations

import pytest

from learner.extend import PolicySearch, SearchCounts, Snapshot
from learner.learn import learn
from learner.memory import Explorer
from learner.options import LearnOptions
from learner.zstate import ZState
from tests.corridor import Cell, Corridor
from worlds.binary_add import BinaryAdd
from worlds.env import SymbolicEnv


@pytest.mark.parametrize(
    ("algo", "resume", "actions", "episodes"),
    [
        ("basic", True, 5, 2),
        ("basic", False, 6, 4),
        ("memory", True, 5, 2),
        ("reversing", True, 5, 1),
    ],
)
def test_the_corridor_search_costs_what_the_hand_derivation_says(
    algo: str, resume: bool, actions: int, episodes: int
) -> None:
    options = LearnOptions(
        algo=algo, max_size=4, deepen_max_size=False, max_subpolicies=0, resume_at_gap=resume
    )
    result = learn(Corridor, "reach", options, examples=[Corridor(3, "reach")])
    assert (result.physical_actions, result.episodes, result.trials) == (actions, episodes, 5)
    assert dict(result.policy.entries) == {(0, 1): "R", (0, 2): "R", (0, 3): "Q"}
    assert result.cost == 2 and len(result.tied) == 1 and result.failed_actions == 1


def search_at(world: object, options: LearnOptions) -> PolicySearch:
    explorer = Explorer(SymbolicEnv(), options)
    start = explorer.begin_example(0, world)
    return PolicySearch(explorer, start, options, SearchCounts())


def situation(subpolicy: int, history: tuple[ZState, ...] = (), after_switch: bool = False):
    z = ZState("s", subpolicy)
    return Snapshot(z, 1, frozenset((z, *history)), 0.0, after_switch)


def test_main_policy_candidates_are_the_actions_then_the_next_unused_switch() -> None:
    search = search_at(Corridor(3, "return"), LearnOptions(max_subpolicies=2))
    assert search.candidates({}, situation(0)) == ["R", "L", "x1"]
    assert search.candidates({(0, 1): "x1"}, situation(0)) == ["R", "L", "x1", "x2"]


def test_a_sub_policy_offers_the_return_and_no_switch_follows_a_switch() -> None:
    search = search_at(Corridor(3, "return"), LearnOptions())
    assert search.candidates({(0, 1): "x1"}, situation(1)) == ["R", "L", "q"]
    assert search.candidates({(0, 1): "x1"}, situation(1, after_switch=True)) == ["R", "L"]


def test_a_switch_back_to_a_z_state_of_the_run_is_not_offered() -> None:
    search = search_at(Corridor(3, "return"), LearnOptions())
    assert search.candidates({}, situation(0, history=(ZState("s", 1),))) == ["R", "L"]


def test_switches_can_come_first_or_be_offered_literally() -> None:
    first = search_at(Corridor(3, "return"), LearnOptions(candidate_order="switches-first"))
    assert first.candidates({}, situation(0)) == ["x1", "R", "L"]
    literal = search_at(Corridor(3, "return"), LearnOptions(new_subpolicy_canonical=False))
    assert literal.candidates({}, situation(0)) == ["R", "L", "x1", "x2"]


def test_compound_actions_are_offered_only_where_their_switch_is_legal() -> None:
    search = search_at(BinaryAdd("0", "0", "compound"), LearnOptions())
    assert search.candidates({}, situation(0)) == ["W0", "W1", "W0.s", "W1.s", "L", "R"]
    assert search.candidates({}, situation(1)) == ["W0", "W1", "W0.q", "W1.q", "L", "R"]
    plain = LearnOptions(plain_switches_with_compound=True)
    both = search_at(BinaryAdd("0", "0", "compound"), plain)
    assert both.candidates({}, situation(0))[-1] == "x1"
    assert both.candidates({}, situation(1))[-1] == "q"
    without = search_at(BinaryAdd("0", "0", "compound"), LearnOptions(max_subpolicies=0))
    assert without.candidates({}, situation(0)) == ["W0", "W1", "L", "R"]


def test_a_task_complete_at_a_non_quit_entry_discards_the_policy() -> None:
    options = LearnOptions(max_size=4, max_subpolicies=0)
    search = search_at(Corridor(2, "reach"), options)
    assert search.extend_all([(0.0, {(0, 1): "R", (0, 3): "L"})]) == []
    assert search.extend_all([(5.0, {(0, 1): "R"})]) == [(6.0, {(0, 1): "R", (0, 3): "Q"})]


def test_quitting_before_the_task_is_complete_discards_the_policy() -> None:
    search = search_at(Corridor(2, "reach"), LearnOptions(max_subpolicies=0))
    assert search.extend_all([(0.0, {(0, 1): "Q"})]) == []


def test_max_size_stops_the_extension_of_full_policies() -> None:
    search = search_at(Corridor(3, "reach"), LearnOptions(max_size=1, max_subpolicies=0))
    assert search.extend_all([(0.0, {})]) == []  # {D1: R} is full at D2


def test_the_start_state_of_the_search_is_the_example_start() -> None:
    search = search_at(Corridor(3, "reach"), LearnOptions())
    assert search.start.state == Cell(0) and search.start.descriptor == 1
