"""The seed's start sets: 720 orders, 10080 green-box starts, 256 problems, ..."""

from __future__ import annotations

import pytest

from learner.baselines.starts import NotLearnableError, baseline_variants, start_sets
from learner.errors import UsageError


def sizes(world: str, variant: str | None = None, quick: bool = False) -> list[int]:
    return [len(part.build()) for part in start_sets(world, variant, quick)]


def test_name_tags_trains_on_all_720_orders_of_figure_5_1() -> None:
    (part,) = start_sets("name_tags")
    starts = part.build()
    assert len(starts) == 720
    assert sorted(starts[0].names) == ["Ann", "Bob", "Cal", "Dan", "Eve", "Fay"]


def test_green_box_trains_on_the_10080_five_box_three_colour_starts() -> None:
    assert sizes("green_box") == [10080]


def test_binary_add_has_256_four_bit_and_16_two_bit_problems() -> None:
    assert sizes("binary_add") == [256]
    assert sizes("binary_add", "2-bit") == [16]


def test_hanoi_runs_three_to_six_boxes_as_separate_parts() -> None:
    parts = start_sets("hanoi")
    assert [p.label for p in parts] == ["3 boxes", "4 boxes", "5 boxes", "6 boxes"]


def test_blocks_starts_leave_out_those_already_solved() -> None:
    for part in start_sets("blocks", "mov", quick=True):
        assert all(not s.is_goal(s.start()) for s in part.build())


def test_inspect_is_not_learnable_and_says_why() -> None:
    with pytest.raises(NotLearnableError, match="partially observable"):
        baseline_variants("inspect")


def test_unknown_worlds_and_variants_name_the_valid_choices() -> None:
    with pytest.raises(UsageError, match="valid worlds: name_tags"):
        start_sets("chess")
    with pytest.raises(UsageError, match="valid: sticker, mov"):
        start_sets("blocks", "teleport")
