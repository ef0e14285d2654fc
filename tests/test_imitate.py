"""Learning descriptor features and a policy from demonstrations (learner.imitate)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from learner.demonstrations import make_demonstrations
from learner.errors import LearningFailedError, PolicyFormatError
from learner.evaluate import evaluate, random_instances
from learner.imitate import LearnedDescriptor, imitate, read_learned_descriptor
from learner.reference import reference_policy
from worlds.hanoi import Hanoi
from worlds.keyed_rooms import KeyedRooms
from worlds.two_rooms import TwoRooms


def demos_of(world, count, sizes, seed=0):
    policy = reference_policy(world.training_examples()[0])
    return list(make_demonstrations(policy, world, count, sizes, np.random.default_rng(seed)))


def test_two_rooms_learns_the_seeds_two_directions_from_eight_runs() -> None:
    result = imitate(demos_of(TwoRooms, 8, (2, 5)))
    assert result.descriptor.features == ("cone(charger)", "cone(doorway)")
    starts = list(TwoRooms.default().starts())
    wrapped = [result.descriptor.wrap(s) for s in starts]
    assert evaluate(result.policy, wrapped).solved == len(starts) == 792


def test_the_descriptor_table_has_dont_cares_and_a_last_row_for_anything_unseen() -> None:
    result = imitate(demos_of(TwoRooms, 8, (2, 5)))
    table = result.descriptor.table
    assert len(table) == len(result.descriptor.rows) + 1
    assert all(cell is None for cell in table.rows[-1])
    assert any(cell is None for row in table.rows[:-1] for cell in row)
    assert (0, len(table)) not in result.policy.entries


def test_hanoi_from_two_runs_moves_every_tower_of_up_to_ten_boxes() -> None:
    result = imitate(demos_of(Hanoi, 2, (1, 4)))
    towers = [result.descriptor.wrap(Hanoi(n)) for n in range(1, 11)]
    assert evaluate(result.policy, towers).solved == 10


def test_conflicting_demonstrations_cannot_be_told_apart() -> None:
    demos = demos_of(Hanoi, 1, (2, 2))
    twisted = [type(demos[0])(demos[0].instance, demos[0].configs, ("Q",) * len(demos[0].actions))]
    with pytest.raises(LearningFailedError, match="steps disagree"):
        imitate([demos[0], *twisted])
    with pytest.raises(LearningFailedError, match="no demonstrations"):
        imitate([])


def test_the_learned_descriptor_is_read_back_from_the_policy_file(tmp_path) -> None:
    result = imitate(demos_of(TwoRooms, 8, (2, 5)))
    path = tmp_path / "policy.json"
    path.write_text(json.dumps(result.policy_document()))
    assert read_learned_descriptor(path, "two_rooms") == result.descriptor
    path.write_text(json.dumps(result.policy.to_json()))
    assert read_learned_descriptor(path, "two_rooms") is None
    assert read_learned_descriptor(tmp_path / "missing.json", "two_rooms") is None
    with pytest.raises(PolicyFormatError, match="percepts-grammar"):
        LearnedDescriptor.from_json("two_rooms", {"features": []})
    with pytest.raises(PolicyFormatError, match="must have 1 values"):
        LearnedDescriptor.from_json(
            "two_rooms", {"grammar": "percepts", "features": ["a"], "rows": [[]]}
        )


def test_keyed_rooms_from_sixteen_runs_finds_the_seeds_four_room_features_and_solves() -> None:
    result = imitate(demos_of(KeyedRooms, 16, (1, 4)))
    found = set(result.descriptor.features)
    assert found == {
        "half(key)",
        "approach(exit)",
        "door_colour in held",
        "key_colour == door_colour",
    }
    instances = random_instances(KeyedRooms, 40, (1, 3), np.random.default_rng(5))
    wrapped = [result.descriptor.wrap(instance) for instance in instances]
    assert evaluate(result.policy, wrapped).solved == 40
