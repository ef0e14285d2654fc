"""Demonstrated runs: making, writing and reading them back (learner.demonstrations)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from learner.demonstrations import (
    demo_sizes,
    demonstrate,
    make_demonstrations,
    read_demonstrations,
    write_demonstrations,
)
from learner.errors import UsageError
from learner.policy import Policy
from learner.reference import reference_policy
from worlds.blocks import Blocks
from worlds.name_tags import NameTags


def test_a_demonstration_records_every_configuration_and_action_ending_with_q() -> None:
    world = Blocks([["A", "B"]])
    demo = demonstrate(reference_policy(world), world)
    assert demo.actions[-1] == "Q" and demo.configs[0] == world.start()
    assert world.is_goal(demo.configs[-1]) and len(demo.configs) == len(demo.actions)


def test_demonstrations_round_trip_through_jsonl(tmp_path) -> None:
    policy = reference_policy(Blocks([["A"], ["B"]]))
    demos = list(make_demonstrations(policy, Blocks, 5, (2, 5), np.random.default_rng(0)))
    path = tmp_path / "demos.jsonl"
    write_demonstrations(path, demos)
    again = read_demonstrations(path, Blocks)
    assert [d.actions for d in again] == [d.actions for d in demos]
    assert [d.configs for d in again] == [d.configs for d in demos]
    assert len(read_demonstrations(path, Blocks, limit=2)) == 2
    assert demo_sizes(Blocks) == (2, 6)


def test_a_demonstration_that_breaks_the_rules_is_refused_naming_the_line(tmp_path) -> None:
    world = Blocks([["A", "B"]])
    document = demonstrate(reference_policy(world), world).to_json()
    document["steps"][1]["config"]["focus"] = "Z"
    path = tmp_path / "bad.jsonl"
    path.write_text("\n" + json.dumps(document) + "\n")
    with pytest.raises(UsageError, match=r"bad\.jsonl:2: step 2: the configuration"):
        read_demonstrations(path, Blocks)
    path.write_text("{not json\n")
    with pytest.raises(UsageError, match=r"bad\.jsonl:1: not JSON"):
        read_demonstrations(path, Blocks)
    with pytest.raises(UsageError, match="cannot read demonstrations"):
        read_demonstrations(tmp_path / "missing.jsonl", Blocks)


def test_failing_or_switching_demonstrators_are_refused() -> None:
    world = Blocks([["B", "A"]])
    with pytest.raises(UsageError, match="fails on"):
        demonstrate(Policy("blocks", "default", {}), world)
    tags = NameTags.training_examples()[1]
    with pytest.raises(UsageError, match="must not switch"):
        demonstrate(reference_policy(tags), tags)
