"""Variants that are world classes of their own (worlds.registry.register_variant)."""

from __future__ import annotations

import pytest

from learner.reference import reference_path
from worlds.blocks import Blocks
from worlds.blocks_args import BlocksArgs
from worlds.errors import UnknownVariantError
from worlds.green_box_args import GreenBoxArgs
from worlds.registry import register_variant, variant_names, world_variant


def test_a_registered_variant_class_is_found_by_world_and_variant_name() -> None:
    assert world_variant("blocks", "args") is BlocksArgs
    assert world_variant("green_box", "args") is GreenBoxArgs
    assert world_variant("blocks") is Blocks
    assert world_variant("blocks", "default") is Blocks


def test_an_unknown_variant_names_the_valid_ones_registered_classes_included() -> None:
    assert variant_names("blocks") == ["default", "args", "tower"]
    with pytest.raises(UnknownVariantError, match="valid variants: default, args, tower"):
        world_variant("blocks", "nope")


def test_a_second_class_for_the_same_variant_is_refused() -> None:
    class Impostor(BlocksArgs):
        pass

    with pytest.raises(ValueError, match="registered twice"):
        register_variant(Impostor)


def test_a_variant_class_has_no_published_policy_of_its_base_world() -> None:
    assert reference_path(BlocksArgs, "args").name == "blocks.args.json"
    assert not reference_path(BlocksArgs, "args").exists()
    assert reference_path(Blocks, "default").name == "blocks.json"
