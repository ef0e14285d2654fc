"""The two_rooms scene builder: walls, doorway, tags, charger and the robot's start."""

import math

from robot_model.home import ROBOT_PREFIX
from scenes.arena import ground_truth_base_pose
from scenes.two_rooms import compile_scene, heading_degrees, wall_segments
from worlds.two_rooms import TwoRooms


def test_walls_enclose_both_rooms_with_the_shared_wall_built_once_around_the_doorway():
    world = TwoRooms.default()  # two 5 x 10 rooms side by side, doorway on row 4
    assert wall_segments(world) == [
        ((0, 0), (10, 0)),
        ((0, 10), (10, 10)),
        ((0, 0), (0, 10)),
        ((5, 0), (5, 4)),
        ((5, 5), (5, 10)),
        ((10, 0), (10, 10)),
    ]


def test_stacked_rooms_of_different_widths_get_the_wider_rooms_outer_wall():
    world = TwoRooms("north-south", ((3, 2), (4, 3)), 1, (2, 3), (0, 0), "E")
    segments = wall_segments(world)
    assert ((0, 2), (1, 2)) in segments and ((2, 2), (4, 2)) in segments
    assert ((3, 0), (3, 2)) in segments and ((4, 2), (4, 5)) in segments


def test_every_tile_carries_its_rfid_tag_and_the_robot_stands_on_the_start_tile():
    world = TwoRooms("north-south", ((2, 2), (3, 2)), 0, (2, 3), (1, 3), "SW")
    scene = compile_scene(world)
    sites = {scene.model.site(i).name for i in range(scene.model.nsite)}
    assert {f"rfid_tag_{tag}" for tag in world.tags} <= sites
    assert "rfid_charger_pad" in sites
    x, y, yaw = ground_truth_base_pose(scene.model, scene.data)
    assert (x, y) == scene.placement.centre((1, 3))
    assert math.isclose(math.degrees(yaw) % 360, heading_degrees(world.heading))
    assert scene.model.body(ROBOT_PREFIX + "base") is not None


def test_headings_turn_from_clockwise_compass_numbers_to_counter_clockwise_degrees():
    assert [heading_degrees(h) for h in range(8)] == [90, 45, 0, 315, 270, 225, 180, 135]
