"""LearnPolicy: success lists, minimum cost, ties, determinism, the seed's worlds."""

from __future__ import annotations

import itertools

import pytest

from learner.behaviour import same_behaviour
from learner.executor import execute
from learner.held_out_sets import held_out
from learner.learn import cost_table, coverage_key, learn, learn_all, smallest_key
from learner.options import LearnOptions
from learner.policy import Policy
from learner.reference import reference_policy
from tests.corridor import Corridor
from worlds.env import SymbolicEnv
from worlds.name_tags import NameTags
from worlds.registry import all_worlds


class RecordingEntries(dict):
    """A policy table that remembers which cells the executor looked up."""

    def __init__(self, *args: object) -> None:
        super().__init__(*args)
        self.looked_up: set[tuple[int, int]] = set()

    def get(self, key: tuple[int, int], default: object = None) -> object:
        self.looked_up.add(key)
        return super().get(key, default)


def brute_force_minimum(world: type, variant: str) -> tuple[float, set[frozenset]]:
    """Every complete one-sub-policy table, run by the executor on the examples.

    Returns the least total cost and the solving policies cut down to the cells
    their runs looked up, independently of the learner's search.
    """
    examples = world.training_examples(variant)
    cells = [(m, d) for m in (0, 1) for d in (1, 2, 3)]
    options = {0: ("R", "L", "x1", "Q"), 1: ("R", "L", "q", "Q")}
    best, found = float("inf"), set()
    for choice in itertools.product(*(options[m] for m, _ in cells)):
        table = RecordingEntries(zip(cells, choice, strict=True))
        policy = Policy(world.name, variant, table)
        runs = [execute(policy, SymbolicEnv(), example) for example in examples]
        if not all(run.solved for run in runs):
            continue
        cost = sum(run.cost for run in runs)
        used = frozenset((cell, table[cell]) for cell in table.looked_up)
        if cost < best:
            best, found = cost, set()
        if cost == best:
            found.add(used)
    return best, found


@pytest.mark.parametrize("algo", ["basic", "memory", "reversing"])
def test_the_minimum_cost_policies_are_those_of_a_brute_force(algo: str) -> None:
    least, expected = brute_force_minimum(Corridor, "return")
    options = LearnOptions(
        algo=algo,
        max_size=6,
        max_subpolicies=1,
        subpolicy_deepening=False,
        deepen_max_size=False,
    )
    result = learn(Corridor, "return", options)
    assert result.cost == least == 6
    assert {frozenset(p.entries.items()) for p in result.tied} == expected


def test_the_return_corridor_needs_and_gets_one_sub_policy() -> None:
    result = learn(Corridor, "return", LearnOptions())
    assert result.policy.subpolicies == 1 and result.max_size == 6
    assert all(execute(result.policy, SymbolicEnv(), Corridor(n, "return")).solved for n in (2, 9))


def test_the_coverage_rule_prefers_fewer_sub_policies_then_more_main_entries() -> None:
    assert coverage_key({(0, 1): "R"}) < coverage_key({(0, 1): "x1", (1, 1): "R"})
    assert coverage_key({(0, 1): "R", (0, 2): "L"}) < coverage_key({(0, 1): "R"})
    assert smallest_key({(0, 1): "R"}) < smallest_key({(0, 1): "R", (0, 2): "L"})


def execute_cost(policy: Policy) -> float:
    return sum(execute(policy, SymbolicEnv(), e).cost for e in NameTags.training_examples())


def test_deepening_from_one_finds_only_the_smallest_name_tags_policies() -> None:
    result = learn(NameTags, options=LearnOptions(deepen_from=1))
    assert (len(result.tied), result.max_size, len(result.policy), result.cost) == (3, 11, 11, 68)


def test_without_deepening_every_minimum_cost_name_tags_policy_is_found() -> None:
    result = learn(NameTags, options=LearnOptions(deepen_max_size=False))
    assert (len(result.tied), result.max_size, result.cost) == (44, 20, 68)
    reference = reference_policy(NameTags.figure_5_1())
    instances = list(held_out(NameTags, "default")[1].instances)
    assert same_behaviour(result.policy, reference, instances)


@pytest.mark.parametrize("algo", ["basic", "memory", "reversing"])
def test_name_tags_is_learned_as_table_5_4_behaves(algo: str) -> None:
    result = learn(NameTags, options=LearnOptions(algo=algo))
    reference = reference_policy(NameTags.figure_5_1())
    instances = [i for part in held_out(NameTags, "default") for i in part.instances]
    assert same_behaviour(result.policy, reference, instances)
    assert len(result.tied) == 3 and result.cost == 68 == execute_cost(reference)


def test_two_runs_give_identical_policies_and_counts() -> None:
    first = learn(NameTags, options=LearnOptions(algo="memory"))
    second = learn(NameTags, options=LearnOptions(algo="memory"))
    assert first.tied == second.tied
    assert first.stats()["physical_actions"] == second.stats()["physical_actions"]
    assert {k: v for k, v in first.stats().items() if k != "wall_seconds"} == {
        k: v for k, v in second.stats().items() if k != "wall_seconds"
    }


def test_memory_costs_fewer_actions_and_episodes_than_basic() -> None:
    basic = learn(NameTags, options=LearnOptions(algo="basic"))
    memory = learn(NameTags, options=LearnOptions(algo="memory"))
    assert memory.physical_actions < basic.physical_actions / 10
    assert memory.episodes < basic.episodes / 10
    assert memory.tied == [p.with_source(memory.policy.source) for p in basic.tied]


def test_the_metric_uses_the_configured_seconds() -> None:
    result = learn(NameTags, options=LearnOptions(algo="reversing", episode_seconds=100.0))
    assert result.metric_minutes == pytest.approx(
        (result.physical_actions + 100.0 * result.episodes) / 60
    )


def test_learn_all_learns_every_registered_world_and_variant() -> None:
    results = learn_all(algos=("memory",))
    expected = [(w.name, v) for w in all_worlds() for v in w.variants]
    assert [(r.world, r.variant) for r in results] == expected
    table = cost_table(results).splitlines()
    assert len(table) == 2 + len(expected) and table[2].startswith(f"| {expected[0][0]} |")
