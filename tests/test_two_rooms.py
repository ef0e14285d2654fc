"""The two-rooms world of seed section 1.1."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from learner.executor import execute
from learner.reference import reference_policy
from worlds.env import SymbolicEnv
from worlds.errors import InvalidInstanceError, SizeOutOfRangeError, UnknownActionError
from worlds.grid import HEADINGS, cone_side, offset
from worlds.search import reachable
from worlds.two_rooms import (
    NotADoorwayError,
    TwoRooms,
    TwoRoomsConfig,
    charge_tile_dir,
    wall_line,
)

E, NE, SE, S = (HEADINGS.index(name) for name in ("E", "NE", "SE", "S"))


def _run(world: TwoRooms):
    return execute(reference_policy(world), SymbolicEnv(), world, trace=True)


def test_counts_reproduce_the_800_states_and_792_starts_of_section_1_1_6() -> None:
    assert TwoRooms.count() == {"states": 800, "initial": 792}


@pytest.mark.parametrize("side", [2, 3, 5])
def test_square_room_counts_match_direct_enumeration_of_poses(side: int) -> None:
    world = TwoRooms("east-west", ((side, side), (side, side)), 0, (side, 0), (0, 0), "E")
    poses = {TwoRoomsConfig(tile, h) for tile in world.tiles for h in range(8)}
    assert TwoRooms.count(size=side) == {"states": len(poses), "initial": len(poses) - 8}


def test_doubling_the_room_dimensions_quadruples_the_states_to_3200() -> None:
    world = TwoRooms("east-west", ((10, 20), (10, 20)), 8, (14, 12), (0, 0), "E")
    assert len(reachable(world, [world.start()], ["F", "L", "R"])) == 3200


def test_the_descriptor_table_is_table_1_1() -> None:
    table = TwoRooms.default().descriptor_table
    assert table.features == ("ChargeTileDir", "DoorwayDir")
    assert table.rows == (
        ("None", "Front"),
        ("None", "Left"),
        ("None", "Right"),
        ("Front", None),
        ("Left", None),
        ("Right", None),
        ("Under", None),
    )


def test_the_training_starts_see_the_doorway_to_the_right_and_to_the_left() -> None:
    first, second = TwoRooms.training_examples()
    assert (first.start_tile, HEADINGS[first.heading]) == ((0, 0), "E")
    assert (second.start_tile, HEADINGS[second.heading]) == ((0, 5), "S")
    assert first.descriptor(first.start()) == 3
    assert second.descriptor(second.start()) == 2
    seen = set()
    for world in (first, second):
        run = _run(world)
        assert run.solved and run.physical_actions <= world.optimum() + 1
        seen |= {cycle.descriptor for cycle in run.trace}
    assert seen == set(range(1, 8))  # every entry of Table 1.1 is met, so it can be learned


def test_table_1_1_solves_every_start_of_the_default_rooms_near_optimally() -> None:
    # The 22.5-degree cone is not always optimal (a 45-degree cone would be, but then no
    # single path meets both Left and Right; see docs/seed-notes.md): within 5 actions.
    for world in TwoRooms.default().starts():
        run = execute(reference_policy(world), SymbolicEnv(), world)
        assert run.solved, world.to_json()
        assert world.optimum() <= run.physical_actions <= world.optimum() + 5, world.to_json()


def test_table_1_1_solves_every_start_of_50_random_instances() -> None:
    rng = np.random.default_rng(11)
    for _ in range(50):
        for world in TwoRooms.random(rng, 6).starts():
            assert execute(reference_policy(world), SymbolicEnv(), world).solved, world.to_json()


def test_a_forward_move_drives_one_tile_including_diagonals() -> None:
    world = TwoRooms.default()
    assert world.step(TwoRoomsConfig((0, 0), E), "F") == TwoRoomsConfig((1, 0), E)
    assert world.step(TwoRoomsConfig((0, 0), SE), "F") == TwoRoomsConfig((1, 1), SE)
    assert world.step(TwoRoomsConfig((0, 0), E), "L") == TwoRoomsConfig((0, 0), NE)
    assert world.step(TwoRoomsConfig((0, 0), 7), "R") == TwoRoomsConfig((0, 0), 0)


@pytest.mark.parametrize(
    ("tile", "heading"),
    [((0, 0), 0), ((0, 0), 7), ((0, 0), 6), ((4, 0), E), ((4, 9), SE), ((4, 3), SE), ((4, 4), NE)],
)
def test_an_illegal_move_leaves_the_configuration_unchanged(tile, heading) -> None:
    world = TwoRooms.default()
    config = TwoRoomsConfig(tile, heading)
    assert world.step(config, "F") is config


def test_only_the_straight_move_passes_the_doorway() -> None:
    world = TwoRooms.default()
    assert world.doorway_tiles == ((4, 4), (5, 4))
    assert world.step(TwoRoomsConfig((4, 4), E), "F") == TwoRoomsConfig((5, 4), E)
    assert world.step(TwoRoomsConfig((5, 4), 6), "F") == TwoRoomsConfig((4, 4), 6)
    stacked = TwoRooms("north-south", ((3, 2), (4, 3)), 1, (0, 4), (1, 1), "S")
    assert stacked.step(TwoRoomsConfig((1, 1), S), "F") == TwoRoomsConfig((1, 2), S)
    assert stacked.step(TwoRoomsConfig((0, 1), SE), "F") == TwoRoomsConfig((0, 1), SE)


def test_an_unknown_action_raises() -> None:
    with pytest.raises(UnknownActionError, match="'X'"):
        TwoRooms.default().step(TwoRooms.default().start(), "X")


def test_the_goal_is_standing_on_the_charging_tile_in_any_heading() -> None:
    world = TwoRooms.default()
    assert all(world.is_goal(TwoRoomsConfig((9, 5), h)) for h in range(8))
    assert not world.is_goal(world.start())
    assert world.descriptor(TwoRoomsConfig((9, 5), 0)) == 7


def test_the_features_follow_the_charger_and_the_doorway() -> None:
    world = TwoRooms.default()
    assert world.features(TwoRoomsConfig((0, 4), E)) == ("None", "Front")
    assert world.features(TwoRoomsConfig((4, 4), E)) == ("None", "Front")
    assert world.features(TwoRoomsConfig((4, 4), NE)) == ("None", "Right")
    assert world.features(TwoRoomsConfig((4, 4), SE)) == ("None", "Left")
    assert world.features(TwoRoomsConfig((4, 4), 6))[1] == "Left"  # through is behind
    assert world.features(TwoRoomsConfig((5, 4), E))[0] == "Front"  # 14 degrees off
    assert world.features(TwoRoomsConfig((5, 4), SE))[0] == "Left"  # 31 degrees off
    assert world.features(TwoRoomsConfig((5, 4), NE))[0] == "Right"
    assert world.features(TwoRoomsConfig((8, 6), E))[0] == "Left"


def _features_by_rooms(world: TwoRooms, config: TwoRoomsConfig) -> tuple[str, str]:
    """The features by room membership and the doorway tiles, without the door posts."""
    tile, heading = config.tile, config.heading
    if world.room_of(world.charger) != world.room_of(tile):
        charge = "None"
    elif tile == world.charger:
        charge = "Under"
    else:
        charge = cone_side(heading, offset(world.charger, tile))
    near, far = world.doorway_tiles if world.room_of(tile) == 0 else world.doorway_tiles[::-1]
    return (charge, cone_side(heading, offset(far if tile == near else near, tile)))


def test_the_features_from_the_door_posts_equal_those_from_room_membership() -> None:
    rng = np.random.default_rng(11)
    for _ in range(40):
        world = TwoRooms.random(rng, 6)
        for tile in world.tiles:
            for heading in range(8):
                config = TwoRoomsConfig(tile, heading)
                assert world.features(config) == _features_by_rooms(world, config)


def test_the_door_posts_stand_on_the_doorway_corners_in_half_tiles() -> None:
    world = TwoRooms.default()  # doorway between (4, 4) and (5, 4)
    assert world.door_posts((4, 4)) == ((1, -1), (1, 1))
    assert world.door_posts((0, 0)) == ((9, 7), (9, 9))
    stacked = TwoRooms("north-south", ((3, 2), (3, 2)), 1, (0, 3), (0, 0), "S")
    assert stacked.door_posts((1, 1)) == ((-1, 1), (1, 1))
    assert stacked.charger_sighting((1, 1), stacked.door_posts((1, 1))) == "other room"
    assert stacked.charger_sighting((2, 2), stacked.door_posts((2, 2))) == (-2, 1)
    assert stacked.charger_sighting((0, 3), stacked.door_posts((0, 3))) == "under"


def test_charge_tile_dir_reads_under_none_or_the_side_of_the_charger() -> None:
    assert charge_tile_dir(E, "under") == "Under"
    assert charge_tile_dir(E, "other room") == "None"
    assert charge_tile_dir(E, (3, 1)) == "Front"
    assert charge_tile_dir(S, (3, 1)) == "Left"


def test_door_posts_that_do_not_frame_a_one_tile_doorway_are_an_error() -> None:
    with pytest.raises(NotADoorwayError, match="not one tile apart"):
        wall_line(((1, 1), (5, 1)))
    with pytest.raises(NotADoorwayError, match="not one tile apart"):
        wall_line(((1, 1), (3, 3)))


def test_a_charger_in_the_start_room_is_approached_directly() -> None:
    world = TwoRooms("east-west", ((4, 4), (3, 3)), 2, (3, 3), (0, 0), "S")
    assert world.features(world.start())[0] == "Left"
    run = _run(world)
    assert run.solved and run.physical_actions == world.optimum() == 4


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 10_000), st.lists(st.sampled_from(["F", "L", "R"]), max_size=30))
def test_the_undo_function_restores_every_configuration(seed: int, walk: list[str]) -> None:
    world = TwoRooms.random(np.random.default_rng(seed), 5)
    config = world.start()
    for action in walk:
        after = world.step(config, action)
        back = after
        for reverse in world.undo(config, action, after):
            back = world.step(back, reverse)
        assert back == config
        config = after


def test_the_propositional_state_is_the_tile_tag_and_the_facing() -> None:
    world = TwoRooms.default()
    assert world.propositional(world.start()) == (("Tile", "T1"), ("Facing", "E"))
    assert world.propositional(TwoRoomsConfig((5, 0), 0)) == (("Tile", "T51"), ("Facing", "N"))


def test_relabelling_the_tags_keeps_every_descriptor() -> None:
    world = TwoRooms.random(np.random.default_rng(3), 6)
    other, mapping = world.relabelled(np.random.default_rng(4))
    assert set(other.tags).isdisjoint(world.tags)
    for config in reachable(world, [world.start()], ["F", "L", "R"]):
        assert world.descriptor(config) == other.descriptor(mapping(config))


def test_the_json_document_round_trips() -> None:
    world = TwoRooms.random(np.random.default_rng(5), 7)
    again = TwoRooms.from_json(world.to_json())
    assert again.to_json() == world.to_json()
    untagged = {key: value for key, value in world.to_json().items() if key != "tags"}
    assert TwoRooms.from_json(untagged).tags[0] == "T1"


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"orientation": "diagonal"}, "orientation 'diagonal'"),
        ({"rooms": [[5, 10]]}, "rooms"),
        ({"rooms": [[5, 0], [5, 10]]}, "rooms"),
        ({"doorway": 10}, "doorway 10 is not on the shared wall; valid: 0 to 9"),
        ({"doorway": "4"}, "'doorway' must be int"),
        ({"charger": [10, 0]}, "charger"),
        ({"start": [0]}, "start"),
        ({"heading": "up"}, "heading 'up'"),
        ({"tags": ["T1", "T2"]}, "tags must name all 100 tiles"),
        ({"tags": ["T1"] * 100}, "must not repeat"),
    ],
)
def test_a_malformed_document_names_the_bad_value(change: dict, message: str) -> None:
    document = {**TwoRooms.default().to_json(), **change}
    with pytest.raises(InvalidInstanceError, match=message.replace("[", r"\[")):
        TwoRooms.from_json(document)


def test_a_document_without_a_key_names_it() -> None:
    document = TwoRooms.default().to_json()
    del document["charger"]
    with pytest.raises(InvalidInstanceError, match="missing the key 'charger'"):
        TwoRooms.from_json(document)


@pytest.mark.parametrize("size", [1, 31])
def test_random_rejects_out_of_range_sizes(size: int) -> None:
    with pytest.raises(SizeOutOfRangeError):
        TwoRooms.random(np.random.default_rng(0), size)


def test_random_instances_keep_each_side_in_range_and_never_start_on_the_charger() -> None:
    rng = np.random.default_rng(8)
    for _ in range(200):
        world = TwoRooms.random(rng, 4)
        assert all(2 <= side <= 4 for size in world.sizes for side in size)
        assert world.start_tile != world.charger
    assert len(list(TwoRooms.default().starts())) == 792


def test_each_room_has_its_led_in_the_north_west_corner() -> None:
    assert TwoRooms.default().leds() == (((0, 0), "red"), ((5, 0), "blue"))
    stacked = TwoRooms("north-south", ((3, 2), (4, 3)), 1, (0, 4), (1, 1), "S")
    assert stacked.leds() == (((0, 0), "red"), ((0, 2), "blue"))


def test_stacked_rooms_lead_through_the_doorway_to_a_charger_in_the_south_room() -> None:
    stacked = TwoRooms("north-south", ((3, 2), (4, 3)), 1, (3, 4), (0, 0), "E")
    assert stacked.doorway_tiles == ((1, 1), (1, 2))
    assert stacked.features(stacked.start()) == ("None", "Right")
    run = _run(stacked)
    assert run.solved and run.physical_actions == stacked.optimum()
