"""The policy executor: the perceive-act cycle and its failure modes."""

from __future__ import annotations

from learner.executor import execute
from learner.policy import Policy
from learner.reference import reference_policy
from worlds.base import MAX_ACTION_CAP, MIN_ACTION_CAP
from worlds.env import StepResult, SymbolicEnv
from worlds.hanoi import Hanoi
from worlds.name_tags import NameTags

WORLD = NameTags(["Ann", "Bob"])  # D1 at the start; R then reaches the goal (D5)


def policy(**entries: str) -> Policy:
    table = {}
    for key, action in entries.items():
        column, descriptor = key.split("_")
        table[(0 if column == "main" else int(column[1:]), int(descriptor[1:]))] = action
    return Policy("name_tags", "default", table)


def test_a_complete_policy_solves_and_counts_physical_and_mental_actions() -> None:
    env = SymbolicEnv()
    run = execute(policy(main_D1="R", main_D5="Q"), env, WORLD)
    assert (run.solved, run.physical_actions, run.mental_actions, run.cost) == (True, 1, 1, 1.0)
    assert (env.counters.episodes, env.counters.physical_actions) == (1, 1)


def test_a_missing_entry_stops_the_run_and_names_the_descriptor() -> None:
    run = execute(policy(main_D1="R"), SymbolicEnv(), WORLD)
    assert not run.solved and run.reason == "no entry for D5 in main"


def test_a_repeated_configuration_is_detected_as_a_loop() -> None:
    run = execute(policy(main_D1="L"), SymbolicEnv(), WORLD)  # L at the left end: no change
    assert run.reason.startswith("loop") and run.physical_actions == 1


def test_declaring_completion_too_early_is_a_failure() -> None:
    run = execute(policy(main_D1="Q"), SymbolicEnv(), WORLD)
    assert not run.solved and "before the task was complete" in run.reason


def test_a_switch_is_followed_by_the_sub_policy_action_in_the_same_cycle() -> None:
    run = execute(policy(main_D1="x1", x1_D1="R", x1_D5="q", main_D5="Q"), SymbolicEnv(), WORLD,
                  trace=True)  # fmt: skip
    assert run.solved
    assert [c.actions for c in run.trace] == [("x1", "R"), ("q", "Q")]


def test_switching_from_a_sub_policy_again_is_refused() -> None:
    run = execute(policy(main_D1="x1", x1_D1="R", x1_D5="x2"), SymbolicEnv(), WORLD)
    assert run.reason == "illegal switch x2 in x1"


def test_two_switches_in_one_cycle_are_refused() -> None:
    run = execute(policy(main_D1="x1", x1_D1="x2"), SymbolicEnv(), WORLD)
    assert run.reason == "two switches in one cycle at D1"


def test_returning_from_the_main_policy_is_refused() -> None:
    run = execute(policy(main_D1="q"), SymbolicEnv(), WORLD)
    assert run.reason == "illegal switch q in main"


def test_an_action_bound_stops_a_long_run() -> None:
    run = execute(policy(main_D1="R", main_D5="Q"), SymbolicEnv(), WORLD, max_actions=0)
    assert run.reason == "more than 0 actions (max_actions)"


def test_a_run_that_exceeds_the_instances_action_cap_fails_with_that_reason(monkeypatch) -> None:
    instance = Hanoi(8)
    monkeypatch.setattr(Hanoi, "action_cap", lambda self: 100)
    run = execute(reference_policy(instance), SymbolicEnv(), instance)
    assert not run.solved and run.reason == "more than 100 actions (the instance's action cap)"


def test_the_action_cap_grows_with_the_instance_and_is_bounded() -> None:
    assert Hanoi(3).action_cap() == MIN_ACTION_CAP
    assert Hanoi(12).action_cap() == 4 * 2**12
    assert Hanoi(30).action_cap() == MAX_ACTION_CAP
    assert NameTags(["Bob", "Ann"]).action_cap() == max(MIN_ACTION_CAP, 100 * 9)


class ChangedBackOnce(SymbolicEnv):
    """After the first action an event puts the world back in its start configuration."""

    def act(self, action: str) -> StepResult:
        outcome = super().act(action)
        if self.counters.restarts == 0:
            self.change(self.world.start())
        return outcome


def test_after_a_world_change_the_loop_check_forgets_the_configurations_seen_before() -> None:
    run = execute(policy(main_D1="R", main_D5="Q"), ChangedBackOnce(), WORLD)
    assert run.solved and run.physical_actions == 2  # the start seen again is not a loop
    plain = execute(policy(main_D1="L"), ChangedBackOnce(), WORLD)
    assert plain.reason.startswith("loop") and plain.physical_actions == 2


def test_after_a_world_change_the_active_sub_policy_carries_on() -> None:
    table = policy(main_D1="x1", x1_D1="R", x1_D5="q", main_D5="Q")
    run = execute(table, ChangedBackOnce(), WORLD, trace=True)
    assert run.solved
    assert [c.actions for c in run.trace] == [("x1", "R"), ("R",), ("q", "Q")]
