"""The keyed-rooms world of seed section 5.6."""

from __future__ import annotations

from collections import Counter
from itertools import product

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from learner.executor import execute
from learner.reference import reference_policy
from worlds.env import SymbolicEnv
from worlds.errors import InvalidInstanceError, SizeOutOfRangeError, UnknownActionError
from worlds.keyed_rooms import KeyedRooms, KeyedRoomsConfig
from worlds.keyed_rooms_layouts import count_room_layouts
from worlds.keyed_rooms_room_specs import Door, Entry, Key, Room

N, E, S, W = 0, 2, 4, 6

# Figure 5.8 as Table 5.24 gives it (colours by their initials).
FIGURE_5_8 = {
    "rooms": [
        {
            "size": [4, 4],
            "exit": [4, 3, "E", "R"],
            "entry": None,
            "keys": [[4, 2, "Y"], [1, 3, "G"], [2, 4, "R"]],
        },
        {
            "size": [3, 3],
            "exit": [3, 3, "S", "Y"],
            "entry": [1, 1, "E"],
            "keys": [[3, 1, "Y"], [2, 3, "P"]],
        },
    ],
    "start": [1, 1, "E"],
}

TABLE_5_24 = (
    ("RobotLocDir", (1, 1, 1, "E")),
    ("RoomSize1", (4, 4)),
    ("ExitLocCol1", (4, 3, "E", "R")),
    ("Key1.1", (4, 2, "Y")),
    ("Key1.2", (1, 3, "G")),
    ("Key1.3", (2, 4, "R")),
    ("RoomSize2", (3, 3)),
    ("ExitLocCol2", (3, 3, "S", "Y")),
    ("EntryLoc2", (1, 1, "E")),
    ("Key2.1", (3, 1, "Y")),
    ("Key2.2", (2, 3, "P")),
)


def _figure_5_8() -> KeyedRooms:
    return KeyedRooms.from_json(FIGURE_5_8)


def _distinct_colours(world: KeyedRooms) -> bool:
    colours = [key.colour for _, key in world.keys]
    return len(set(colours)) == len(colours)


def test_a_3x3_room_has_the_884520_partial_environments_of_section_5_6_1() -> None:
    assert KeyedRooms.count() == {"room_layouts": 884_520}
    assert KeyedRooms.count(room=(3, 3)) == {"room_layouts": 884_520}


def test_a_3x4_room_gives_2721732_not_the_seeds_misprinted_2721074() -> None:
    assert KeyedRooms.count(room=(3, 4)) == {"room_layouts": 2_721_732}


def test_the_counting_rule_matches_brute_force_over_every_room_specification() -> None:
    width, height, colours = 2, 2, ("red", "blue")
    tiles = [(x, y) for x in range(1, width + 1) for y in range(1, height + 1)]
    poses = list(product(tiles, "NESW"))
    pairs = [(tile, c) for tile in tiles for c in colours]
    key_lists = [keys for n in (1, 2, 3) for keys in product(pairs, repeat=n)]
    rooms = set()
    for (exit_tile, through), colour, (entry_tile, heading) in product(poses, colours, poses):
        door, entry = Door(exit_tile, through, colour), Entry(entry_tile, heading)
        try:
            Room(width, height, door, entry, (Key(exit_tile, colour),))
        except InvalidInstanceError:
            continue  # the doors themselves are illegal
        for keys in key_lists:
            if any(c == colour for _, c in keys):
                rooms.add((door, entry, tuple(sorted(Counter(keys).items()))))
    assert len(rooms) == count_room_layouts((width, height), colours)


def test_count_rejects_a_room_it_cannot_count() -> None:
    with pytest.raises(InvalidInstanceError, match="room"):
        KeyedRooms.count(room=(0, 3))


def test_the_descriptor_table_is_table_5_25() -> None:
    table = _figure_5_8().descriptor_table
    assert table.features == ("RobotOutside", "HoldingMkey", "KeyDir", "KeyMatch", "ExitDir")
    assert len(table) == 12
    assert table.rows[0] == (False, False, "forward", False, None)
    assert table.rows[7] == (False, False, "over", True, None)
    assert table.rows[9] == (False, True, None, None, "left")
    assert table.rows[11] == (True, None, None, None, None)


def test_the_propositional_features_reproduce_table_5_24() -> None:
    world = _figure_5_8()
    features = world.propositional(world.start())
    assert features[: len(TABLE_5_24)] == TABLE_5_24
    assert features[len(TABLE_5_24) :] == (("FocusKey", "Key1.1"), ("Holding", ()))


def test_the_rebuilt_figure_5_9_needs_48_actions_and_table_5_26_takes_them() -> None:
    (world,) = KeyedRooms.training_examples()
    sizes = sorted((room.width, room.height) for room in world.rooms)
    assert sizes == [(3, 3), (3, 3), (3, 3), (4, 4), (5, 5)]
    assert len(world.keys) == 14
    doors = [room.exit.colour for room in world.rooms]
    assert doors == ["teal", "gold", "yellow", "violet", "navy"]
    assert world.start_pose == (2, 2, "W")
    assert all(row >= world.rooms[0].height for _, row in world.offsets[1:])  # north room
    assert world.optimum() == 48
    run = execute(reference_policy(world), SymbolicEnv(), world)
    assert run.solved and run.physical_actions == 48


def test_table_5_26_solves_300_random_environments_of_1_to_5_rooms() -> None:
    rng = np.random.default_rng(26)
    for _ in range(300):
        world = KeyedRooms.random(rng, int(rng.integers(1, 6)))
        assert execute(reference_policy(world), SymbolicEnv(), world).solved, world.to_json()


def test_table_5_26_is_optimal_when_all_key_colours_are_distinct() -> None:
    rng = np.random.default_rng(6)
    checked = 0
    while checked < 40:
        world = KeyedRooms.random(rng, int(rng.integers(1, 4)))
        if _distinct_colours(world):
            run = execute(reference_policy(world), SymbolicEnv(), world)
            assert run.physical_actions == world.optimum(), world.to_json()
            checked += 1


def test_moves_turns_and_walls() -> None:
    world = _figure_5_8()
    start = world.start()
    assert world.step(start, "F") == KeyedRoomsConfig(0, (2, 1), E, (), 0)
    assert world.step(start, "L") == KeyedRoomsConfig(0, (1, 1), N, (), 0)
    assert world.step(start, "R") == KeyedRoomsConfig(0, (1, 1), S, (), 0)
    facing_wall = KeyedRoomsConfig(0, (1, 1), N, (), 0)
    assert world.step(facing_wall, "F") is facing_wall
    assert world.step(start, "P") is start  # no key here


def test_the_exit_door_opens_only_with_a_key_of_its_colour() -> None:
    world = _figure_5_8()
    at_door = KeyedRoomsConfig(0, (4, 3), E, (), 0)
    assert world.step(at_door, "F") is at_door
    with_green = KeyedRoomsConfig(0, (4, 3), E, (1,), 0)
    assert world.step(with_green, "F") is with_green
    with_red = KeyedRoomsConfig(0, (4, 3), E, (2,), 0)
    assert world.step(with_red, "F") == KeyedRoomsConfig(1, (1, 1), E, (2,), 3)
    entered = world.step(with_red, "F")
    back_to_entry = KeyedRoomsConfig(1, (1, 1), W, (2,), 3)
    assert world.step(back_to_entry, "F") is back_to_entry  # the entry door is one-way
    assert world.step(entered, "L") == KeyedRoomsConfig(1, (1, 1), N, (2,), 3)


def test_picking_up_lifts_every_key_on_the_tile_and_moves_the_focus() -> None:
    rooms = [dict(FIGURE_5_8["rooms"][0], keys=[[2, 2, "R"], [2, 2, "G"], [3, 3, "Y"]])]
    rooms[0]["exit"] = [4, 3, "E", "R"]
    world = KeyedRooms.from_json({"rooms": rooms, "start": [2, 2, "N"]})
    start = world.start()
    assert start.focus == 0 and world.descriptor(start) == 8  # over the matching key
    lifted = world.step(start, "P")
    assert lifted == KeyedRoomsConfig(0, (2, 2), N, (0, 1), 2)
    assert world.features(lifted)[1] is True


def test_the_focus_pointer_cycles_over_the_keys_on_the_floor() -> None:
    world = _figure_5_8()
    config = world.start()
    focus = []
    for _ in range(4):
        config = world.step(config, "NK")
        focus.append(config.focus)
    assert focus == [1, 2, 0, 1]
    lone = KeyedRoomsConfig(0, (1, 1), E, (0, 1), 2)
    assert world.step(lone, "NK") is lone


def test_the_goal_is_outside_the_last_room_where_only_backing_up_acts() -> None:
    world = _figure_5_8()
    leaving = KeyedRoomsConfig(1, (3, 3), S, (0,), None)
    outside = world.step(leaving, "F")
    assert outside == KeyedRoomsConfig(2, (0, 0), 0, (0,), None)
    assert world.is_goal(outside) and not world.is_goal(leaving)
    assert world.descriptor(outside) == 12
    assert all(world.step(outside, a) is outside for a in ("F", "L", "R", "P", "NK", "D"))
    assert world.step(outside, "B") == KeyedRoomsConfig(1, (3, 3), S, (0,), 3)


def test_the_key_and_exit_directions_are_robot_relative() -> None:
    world = _figure_5_8()
    # Focus on Key1.1 at (4, 2) from (1, 1).
    assert world.features(KeyedRoomsConfig(0, (1, 1), E, (), 0))[2] == "forward"
    assert world.features(KeyedRoomsConfig(0, (1, 2), S, (), 0))[2] == "left"
    assert world.features(KeyedRoomsConfig(0, (1, 2), N, (), 0))[2] == "right"
    assert world.features(KeyedRoomsConfig(0, (4, 2), N, (), 0))[2] == "over"
    assert world.features(KeyedRoomsConfig(0, (4, 1), N, (), 0))[2] == "left"  # behind
    # Holding the red key; the exit tile is (4, 3), through it eastward.
    assert world.features(KeyedRoomsConfig(0, (1, 1), E, (2,), 0))[4] == "right"
    assert world.features(KeyedRoomsConfig(0, (1, 1), S, (2,), 0))[4] == "forward"
    assert world.features(KeyedRoomsConfig(0, (1, 3), S, (2,), 0))[4] == "left"
    assert world.features(KeyedRoomsConfig(0, (1, 3), W, (2,), 0))[4] == "left"
    assert world.features(KeyedRoomsConfig(0, (4, 3), E, (2,), 0))[4] == "forward"
    assert world.features(KeyedRoomsConfig(0, (4, 3), N, (2,), 0))[4] == "right"


def test_an_unknown_action_raises() -> None:
    world = _figure_5_8()
    with pytest.raises(UnknownActionError, match="'X'"):
        world.step(world.start(), "X")


def test_the_focus_action_is_free_and_the_others_cost_one() -> None:
    world = _figure_5_8()
    assert [(a.name, a.kind, a.cost) for a in world.actions] == [
        ("F", "physical", 1.0),
        ("L", "physical", 1.0),
        ("R", "physical", 1.0),
        ("P", "physical", 1.0),
        ("NK", "focus", 0.0),
    ]


@settings(max_examples=60, deadline=None)
@given(
    st.integers(0, 10_000),
    st.lists(st.sampled_from(["F", "F", "F", "L", "R", "P", "NK", "B", "D"]), max_size=60),
)
def test_the_undo_function_restores_every_configuration(seed: int, walk: list[str]) -> None:
    rng = np.random.default_rng(seed)
    world = KeyedRooms.random(rng, int(rng.integers(1, 6)))
    policy = reference_policy(world)
    config = world.start()
    for wander in walk:
        # Half the steps follow Table 5.26, so the walk also passes doors and leaves.
        follow = policy.action(0, world.descriptor(config)) if rng.random() < 0.5 else None
        action = wander if follow in (None, "Q") else follow
        after = world.step(config, action)
        back = after
        for reverse in world.undo(config, action, after):
            back = world.step(back, reverse)
        assert back == config, (action, config, after)
        config = after


def test_relabelling_the_colours_keeps_every_descriptor() -> None:
    rng = np.random.default_rng(9)
    world = KeyedRooms.random(rng, 3)
    other, mapping = world.relabelled(rng)
    config = world.start()
    for action in ["NK", "F", "R", "F", "P", "L", "NK", "F", "F", "P"] * 3:
        assert world.descriptor(config) == other.descriptor(mapping(config))
        config = world.step(config, action)


def test_the_json_document_round_trips() -> None:
    rng = np.random.default_rng(12)
    for size in (1, 3, 5):
        world = KeyedRooms.random(rng, size)
        assert KeyedRooms.from_json(world.to_json()).to_json() == world.to_json()
    assert _figure_5_8().to_json() == FIGURE_5_8


def _changed(room: int, part: str, value) -> dict:
    rooms = [dict(r) for r in FIGURE_5_8["rooms"]]
    rooms[room][part] = value
    return {"rooms": rooms, "start": FIGURE_5_8["start"]}


@pytest.mark.parametrize(
    ("document", "message"),
    [
        ({"start": [1, 1, "E"]}, "missing the key 'rooms'"),
        ({"rooms": [], "start": [1, 1, "E"]}, "1 to 5 rooms"),
        (_changed(0, "exit", [4, 3, "U", "R"]), "direction 'U'"),
        (_changed(0, "exit", [3, 3, "E", "R"]), "not a tile on its E wall"),
        (_changed(0, "keys", [[1, 1, "G"]]), "no key matches the exit door's colour 'R'"),
        (_changed(0, "keys", []), "1 to 3 keys"),
        (_changed(0, "keys", [[5, 1, "R"]]), "not on the room's floor"),
        (_changed(0, "size", [4]), r"rooms\[0\].size must be \[L, W\]"),
        (_changed(1, "entry", [1, 1, "S"]), "entry must be"),
        (_changed(1, "entry", None), "entry must be"),
        (_changed(1, "entry", [2, 1, "E"]), "not a tile on the W wall"),
        (_changed(1, "exit", [1, 1, "W", "Y"]), "exit door's wall"),
        (_changed(0, "entry", [1, 1, "E"]), "room 1 has no entry door"),
        ({**FIGURE_5_8, "start": [5, 1, "E"]}, "start"),
        ({**FIGURE_5_8, "start": [1, 1, "NE"]}, "start"),
    ],
)
def test_a_malformed_document_names_the_bad_value(document: dict, message: str) -> None:
    with pytest.raises(InvalidInstanceError, match=message):
        KeyedRooms.from_json(document)


def test_rooms_that_overlap_or_exit_into_a_room_are_rejected() -> None:
    square = {"size": [3, 3], "keys": [[1, 1, "R"]]}
    loop = [
        {**square, "exit": [3, 1, "E", "R"], "entry": None},
        {**square, "exit": [3, 3, "S", "R"], "entry": [1, 1, "E"]},
        {**square, "exit": [1, 3, "W", "R"], "entry": [3, 1, "S"]},
        {**square, "exit": [1, 1, "N", "R"], "entry": [3, 3, "W"]},
    ]
    with pytest.raises(InvalidInstanceError, match="exit door opens into another room"):
        KeyedRooms.from_json({"rooms": loop, "start": [1, 1, "E"]})
    loop.append({**square, "exit": [3, 1, "E", "R"], "entry": [1, 3, "N"]})
    with pytest.raises(InvalidInstanceError, match="room 5 overlaps an earlier room"):
        KeyedRooms.from_json({"rooms": loop, "start": [1, 1, "E"]})


@pytest.mark.parametrize("size", [0, 6])
def test_random_rejects_out_of_range_sizes(size: int) -> None:
    with pytest.raises(SizeOutOfRangeError):
        KeyedRooms.random(np.random.default_rng(0), size)


def test_random_environments_keep_the_seeds_ranges() -> None:
    rng = np.random.default_rng(13)
    for size in [1, 2, 3, 4, 5] * 20:
        world = KeyedRooms.random(rng, size)
        assert len(world.rooms) == size
        for room in world.rooms:
            assert 3 <= room.width <= 5 and 3 <= room.height <= 5
            assert 1 <= len(room.keys) <= 3


def test_backing_up_and_putting_down_undo_a_door_passage_a_pick_up_and_the_exit() -> None:
    world = _figure_5_8()
    before = KeyedRoomsConfig(0, (4, 3), E, (2,), 1)
    after = world.step(before, "F")
    assert world.undo(before, "F", after) == ("B", "NK")
    leaving = KeyedRoomsConfig(1, (3, 3), S, (0,), 4)
    outside = world.step(leaving, "F")
    assert world.undo(leaving, "F", outside) == ("B", "NK")
    over = KeyedRoomsConfig(0, (2, 4), S, (), 2)
    lifted = world.step(over, "P")
    assert lifted == KeyedRoomsConfig(0, (2, 4), S, (2,), 0)
    assert world.undo(over, "P", lifted) == ("D", "NK", "NK")
    assert world.undo(over, "NK", world.step(over, "NK")) == ("NK", "NK")
    assert world.undo(over, "F", world.step(over, "F")) == ()


def test_room_layouts_count_in_closed_form_up_to_the_largest_room() -> None:
    # 199,959,840 is what enumerating every key multiset of a 6 x 6 room gave.
    assert KeyedRooms.count(room=(6, 6)) == {"room_layouts": 199_959_840}
    assert KeyedRooms.count(room=(9, 9)) == {"room_layouts": 5_003_418_600}
