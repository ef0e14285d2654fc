"""Typed percepts below the descriptor (worlds.percepts)."""

from __future__ import annotations

from dataclasses import replace

from worlds.binary_add import BinaryAdd
from worlds.blocks import Blocks, BlocksConfig
from worlds.blocks_layouts import canonical
from worlds.green_box import GreenBox
from worlds.hanoi import Hanoi
from worlds.keyed_rooms import KeyedRooms
from worlds.percepts import EMPTY_TOP, PERCEPTS
from worlds.two_rooms import TwoRooms


def test_blocks_percepts_name_the_focus_block_its_neighbours_and_the_sticker() -> None:
    world = Blocks([["C", "A", "D"], ["B"]])
    config = BlocksConfig(canonical(world.stacks), focus="A", sticker="B")
    assert PERCEPTS["blocks"](world, config) == {
        "focus": ("entity", "A"),
        "on_focus": ("entity", "D"),
        "under_focus": ("entity", "C"),
        "sticker": ("entity", "B"),
        "focus_height": ("number", 1),
        "stacks": ("number", 2),
    }


def test_green_box_percepts_see_the_focused_and_held_colours_and_places() -> None:
    world = GreenBox(["RG", "", "B"])
    start = world.start()
    up = world.step(world.step(start, "U"), "U")
    seen = PERCEPTS["green_box"](world, up)
    assert seen["focused"] == ("entity", "G") and seen["focus_place"] == ("number", 2)
    held = PERCEPTS["green_box"](world, world.step(start, "G"))
    assert held["focused"] == held["held"] == ("entity", "G")
    assert held["stacks_seen"] == ("number", 2)


def test_hanoi_sees_top_sizes_with_empty_pallets_larger_than_any_box() -> None:
    world = Hanoi(3)
    seen = PERCEPTS["hanoi"](world, world.start())
    assert seen["boxes"] == ("number", 3)
    tops = sorted(seen[f"{side}_top"][1] for side in ("front", "right", "left"))
    assert tops == [1, EMPTY_TOP, EMPTY_TOP]  # the smallest box tops the one stack


def test_two_rooms_sees_the_charger_only_in_its_own_room() -> None:
    world = TwoRooms.default()
    for start in world.starts():
        config = start.start()
        seen = PERCEPTS["two_rooms"](start, config)
        visible = start.room_of(start.charger) == start.room_of(config.tile)
        assert seen["charger_visible"] == ("flag", visible)
        assert (seen["charger"][1] is None) == (not visible)


def test_binary_add_sees_no_digits_left_of_the_sum() -> None:
    world = BinaryAdd("01", "11", "carry")
    config = world.start()
    assert PERCEPTS["binary_add"](world, config)["upper"] == ("entity", "1")
    left = world.step(world.step(world.step(config, "L"), "L"), "L")
    seen = PERCEPTS["binary_add"](world, left)
    assert seen["left_of_sum"] == ("flag", True) and seen["upper"] == ("entity", None)


def test_keyed_rooms_sees_the_exit_and_the_focused_key_only_inside_a_room() -> None:
    world = KeyedRooms.training_examples()[0]
    inside = PERCEPTS["keyed_rooms"](world, world.start())
    assert inside["outside"] == ("flag", False) and inside["exit"][1] is not None
    assert inside["held"] == ("set", frozenset())
    outside = replace(world.start(), room=len(world.rooms), tile=(0, 0), focus=None)
    seen = PERCEPTS["keyed_rooms"](world, outside)
    assert seen["outside"] == ("flag", True)
    assert seen["exit"][1] is None and seen["key"][1] is None and seen["door_colour"][1] is None
