"""Policies: entries, JSON and the seed's table layout."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from learner.errors import PolicyFormatError
from learner.policy import Policy, format_descriptor_table, switch_target
from learner.reference import reference_policy
from worlds.name_tags import NameTags

WORLD = NameTags(["Bob", "Ann"])


def test_a_policy_round_trips_through_json() -> None:
    policy = reference_policy(WORLD)
    again = Policy.from_json(json.loads(json.dumps(policy.to_json())), WORLD)
    assert again == policy
    assert again.subpolicies == 1 and len(again) == 11


def test_with_entry_returns_a_new_policy_and_leaves_the_old_one_alone() -> None:
    empty = Policy("name_tags", "default")
    one = empty.with_entry(0, 1, "R")
    assert (empty.action(0, 1), one.action(0, 1)) == (None, "R")


def test_switch_targets_are_parsed_from_x_actions_only() -> None:
    assert [switch_target(a) for a in ("x1", "x12", "q", "Q", "x0", "R")] == [
        1, 12, None, None, None, None,
    ]  # fmt: skip


@pytest.mark.parametrize(
    ("document", "message"),
    [
        ([], "must be an object"),
        ({"world": "name_tags"}, "missing the key 'policies'"),
        ({"world": "name_tags", "policies": {"sub": {}}}, "unknown sub-policy 'sub'"),
        ({"world": "name_tags", "policies": {"main": {"X1": "R"}}}, "bad descriptor 'X1'"),
        ({"world": "name_tags", "policies": {"main": {"D11": "R"}}}, "D11 does not exist"),
        ({"world": "name_tags", "policies": {"main": {"D1": "JUMP"}}}, "unknown action 'JUMP'"),
        ({"world": "blocks", "policies": {}}, "is for world 'blocks'"),
    ],
)
def test_malformed_policies_are_rejected_with_the_bad_value_named(document, message) -> None:
    with pytest.raises(PolicyFormatError, match=message):
        Policy.from_json(document, WORLD)


def test_saving_is_atomic_and_loading_reports_missing_or_broken_files(tmp_path: Path) -> None:
    path = tmp_path / "policy.json"
    reference_policy(WORLD).save(path)
    assert Policy.load(path, WORLD) == reference_policy(WORLD)
    assert [p.name for p in tmp_path.iterdir()] == ["policy.json"]
    with pytest.raises(PolicyFormatError, match="cannot read"):
        Policy.load(tmp_path / "missing.json")
    (tmp_path / "broken.json").write_text("{not json")
    with pytest.raises(PolicyFormatError, match="is not JSON"):
        Policy.load(tmp_path / "broken.json")


def test_the_table_layout_has_a_row_per_descriptor_and_a_column_per_policy() -> None:
    lines = reference_policy(WORLD).format_table(WORLD).splitlines()
    assert lines[0].split("|")[-3:-1] == [" Main policy ", " Sub-policy "]
    assert len(lines) == 2 + 10
    assert lines[3] == "| D2 | 0 | False | True |  | False | x1 | G |"
    assert format_descriptor_table(WORLD).splitlines()[-1] == "| D10 | 2 |  |  |  |  |"
