"""Every registered world, every algorithm: learning succeeds from the seed's
training examples and the chosen policy is checked on the held-out test set."""

from __future__ import annotations

import pytest

from learner.evaluate import evaluate
from learner.held_out_sets import held_out
from learner.learn import learn
from learner.options import ALGORITHMS, LearnOptions
from learner.reference import reference_policy
from worlds.registry import all_worlds

#: Instances taken from each part of a held-out set (the benchmark runs them all).
SAMPLE = 40

CASES = [
    pytest.param(world, variant, algo, id=f"{world.name}-{variant}-{algo}")
    for world in all_worlds()
    for variant in world.variants
    for algo in ALGORITHMS
]


@pytest.mark.parametrize(("world", "variant", "algo"), CASES)
def test_the_learned_policy_solves_the_held_out_set_no_dearer_than_the_published(
    world: type, variant: str, algo: str
) -> None:
    result = learn(world, variant, LearnOptions(algo=algo))
    reference = reference_policy(world.training_examples(variant)[0])
    instances = [i for part in held_out(world, variant) for i in list(part.instances)[:SAMPLE]]
    ours, theirs = evaluate(result.policy, instances), evaluate(reference, instances)
    assert ours.solved == ours.instances
    assert ours.mean_actions <= theirs.mean_actions
