"""Perception of the two_rooms features on rendered scenes, in both orientations."""

import numpy as np
import pytest

from perception.errors import FeatureNotSeenError
from perception.two_rooms import TwoRoomsPerception, door_posts, lamp_tile
from robot_model.home import ROBOT_PREFIX
from scenes.two_rooms import HEAD_CAMERAS, LOOK, PERCEPTION_IMAGE_SIZE, compile_scene
from worlds.two_rooms import (
    TwoRooms,
    TwoRoomsConfig,
    WallLine,
    doorway_tile,
    in_robot_room,
    wall_line,
)

# Two 3 x 3 rooms; the robot stands in the first room's centre tile facing east (side
# by side) or south (stacked), i.e. facing the second room.
LAYOUTS = {
    "east-west": {"rooms": [[3, 3], [3, 3]], "doorway": 1, "robot": (1, 1), "heading": "E"},
    "north-south": {"rooms": [[3, 3], [3, 3]], "doorway": 1, "robot": (1, 1), "heading": "S"},
}


def _world(orientation: str, charger: tuple[int, int]) -> TwoRooms:
    layout = LAYOUTS[orientation]
    return TwoRooms(
        orientation,
        layout["rooms"],
        layout["doorway"],
        charger,
        layout["robot"],
        layout["heading"],
    )


def _perceive(world: TwoRooms, tile: tuple[int, int] | None = None, time: float = 0.0):
    scene = compile_scene(world)
    if tile is not None:
        scene.place_robot(tile, world.heading)
    scene.data.time = time
    scene.blink()
    perception = TwoRoomsPerception(
        scene.model, ROBOT_PREFIX, HEAD_CAMERAS, LOOK, PERCEPTION_IMAGE_SIZE
    )
    try:
        return perception.perceive(scene.data)
    finally:
        perception.close()


def _beside(orientation: str, ahead: int, side: int) -> tuple[int, int]:
    """A first-room tile ``ahead`` tiles toward the second room, ``side`` to the left."""
    if orientation == "east-west":  # facing east: left is north (smaller rows)
        return (1 + ahead, 1 - side)
    return (1 + side, 1 + ahead)  # facing south: left is east


@pytest.mark.parametrize("orientation", list(LAYOUTS))
@pytest.mark.parametrize(
    ("ahead", "side", "expected"),
    [(1, 0, "Front"), (0, 1, "Left"), (0, -1, "Right"), (-1, 0, "Left"), (1, 1, "Left")],
)
def test_moving_the_charging_tile_changes_charge_tile_dir_as_the_robot_sees_it(
    orientation, ahead, side, expected
):
    world = _world(orientation, _beside(orientation, ahead, side))
    percept = _perceive(world)
    assert percept.features[0] == expected
    assert percept.features == world.features(world.start())


@pytest.mark.parametrize("orientation", list(LAYOUTS))
def test_a_charging_tile_in_the_other_room_reads_none_even_seen_through_the_doorway(
    orientation,
):
    through_doorway = (4, 1) if orientation == "east-west" else (1, 4)
    world = _world(orientation, through_doorway)
    percept = _perceive(world)
    assert percept.charger == "other room"
    assert percept.features == ("None", "Front")


@pytest.mark.parametrize("orientation", list(LAYOUTS))
def test_the_robot_on_the_charging_tile_reads_under(orientation):
    percept = _perceive(_world(orientation, (1, 1)))
    assert percept.charger == "under" and percept.features[0] == "Under"


@pytest.mark.parametrize("orientation", list(LAYOUTS))
@pytest.mark.parametrize("time", [0.25, 0.75], ids=["lit", "dark"])
def test_the_led_colour_tells_the_rooms_apart_whether_the_led_is_lit_or_dark(orientation, time):
    world = _world(orientation, (0, 0))
    second_room = (4, 1) if orientation == "east-west" else (1, 4)
    assert _perceive(world, time=time).led == "red"
    assert _perceive(world, second_room, time).led == "blue"


@pytest.mark.parametrize("orientation", list(LAYOUTS))
def test_every_pose_of_small_rooms_perceives_the_symbolic_features(orientation):
    world = TwoRooms(
        orientation,
        ((2, 3), (3, 2)),
        1,
        (3, 1) if orientation == "east-west" else (1, 3),
        (0, 0),
        "N",
    )
    scene = compile_scene(world)
    perception = TwoRoomsPerception(
        scene.model, ROBOT_PREFIX, HEAD_CAMERAS, LOOK, PERCEPTION_IMAGE_SIZE
    )
    tags = dict(zip(world.tiles, world.tags, strict=True))
    for tile in world.tiles:
        for heading in range(8):
            scene.place_robot(tile, heading)
            percept = perception.perceive(scene.data)
            config = TwoRoomsConfig(tile, heading)
            assert (percept.tag, percept.heading) == (tags[tile], heading)
            assert percept.features == world.features(config), (tile, heading)
    perception.close()


def test_perception_measures_the_inputs_the_world_computes_in_random_instances_and_poses():
    rng = np.random.default_rng(5)
    for _ in range(3):
        world = TwoRooms.random(rng, 3)
        scene = compile_scene(world)
        perception = TwoRoomsPerception(
            scene.model, ROBOT_PREFIX, HEAD_CAMERAS, LOOK, PERCEPTION_IMAGE_SIZE
        )
        for _ in range(4):
            tile = world.tiles[int(rng.integers(len(world.tiles)))]
            config = TwoRoomsConfig(tile, int(rng.integers(8)))
            scene.place_robot(config.tile, config.heading)
            seen = perception.perceive(scene.data)
            posts = world.door_posts(tile)
            assert (seen.heading, seen.posts) == (config.heading, posts), world.to_json()
            assert seen.charger == world.charger_sighting(tile, posts), world.to_json()
            assert seen.features == world.features(config), world.to_json()
        perception.close()


def test_door_posts_locate_the_doorway_tiles_on_both_sides_of_the_wall():
    posts = door_posts([(2.5, -0.5), (2.45, 0.52)])  # wall line 2.5 tiles east
    assert posts == ((5, -1), (5, 1))
    wall = wall_line(posts)
    assert (wall.across, wall.wall, wall.along) == (0, 5, 0)
    assert doorway_tile(wall) == (2, 0)  # the doorway tile on the robot's side
    assert in_robot_room(wall, (1.0, 3.0)) and not in_robot_room(wall, (4.0, 0.0))
    beside = wall_line(door_posts([(0.5, -0.5), (0.5, 0.5)]))  # the robot is on the doorway tile
    assert doorway_tile(beside) == (1, 0)


def test_a_door_post_hidden_behind_the_other_is_one_tile_farther_along_the_wall():
    posts = door_posts([(0.5, -3.5)])  # seen down the wall line from 3.5 tiles
    assert posts == ((1, -9), (1, -7))
    wall = wall_line(posts)
    assert (wall.across, wall.wall, wall.along) == (0, 1, -8)


def test_door_posts_that_cannot_be_two_seen_posts_are_an_error():
    with pytest.raises(FeatureNotSeenError, match="hides no other"):
        door_posts([(1.5, 1.5)])
    with pytest.raises(FeatureNotSeenError, match="saw 0"):
        door_posts([])
    with pytest.raises(FeatureNotSeenError, match="saw 3"):
        door_posts([(0.5, 0.5), (0.5, 1.5), (0.5, 2.5)])


def test_two_lamp_sightings_on_one_tile_are_one_lamp_and_two_tiles_are_refused():
    wall = WallLine(0, 3, 0)  # the wall one and a half tiles east of the robot
    # The lamp, and two edge pixels of it read with the depth of the wall behind.
    assert lamp_tile([(-1.04, -0.04), (-1.47, 0.03)], wall) == (-1, 0)
    assert lamp_tile([(3.0, 0.0)], wall) == "other room"
    with pytest.raises(FeatureNotSeenError, match=r"lamps seen on 2 tiles"):
        lamp_tile([(-1.0, 0.0), (-3.0, 1.0)], wall)
