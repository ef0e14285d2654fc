"""Markers from the head cameras: clustering points and finding the cylinders' axes."""

import numpy as np
import pytest

from perception.errors import UnknownSensorError
from perception.head_views import HeadViews, MarkerSpec, cluster
from robot_model.home import ROBOT_PREFIX
from scenes.arena import build_arena, compile_arena
from scenes.two_rooms import HEAD_CAMERAS, LOOK, compile_scene
from worlds.two_rooms import TwoRooms


def test_points_of_one_colour_split_into_markers_by_distance_nearest_first():
    def visible_side(east: float, north: float) -> np.ndarray:
        """Points of a 0.1 m cylinder's side that faces the robot at the origin."""
        angles = np.arctan2(north, east) + np.linspace(-1.0, 1.0, 9)
        return np.stack([east - 0.1 * np.cos(angles), north - 0.1 * np.sin(angles), np.ones(9)], 1)

    points = np.concatenate([visible_side(2.0, 1.0), visible_side(2.0, 0.0)])
    markers = cluster(points, MarkerSpec("yellow", 0.1))
    assert [m.pixels for m in markers] == [9, 9]
    assert np.allclose([(m.east, m.north) for m in markers], [(2.0, 0.0), (2.0, 1.0)], atol=0.02)


def test_the_head_cameras_locate_the_door_posts_charger_lamp_and_led_of_a_scene():
    world = TwoRooms("east-west", ((3, 3), (3, 3)), 1, (4, 1), (1, 1), "E")
    scene = compile_scene(world)
    views = HeadViews(scene.model, ROBOT_PREFIX, HEAD_CAMERAS)
    specs = (LOOK.door_post, LOOK.charger_lamp, *LOOK.leds)
    found = {
        (m.colour, round(m.east, 1), round(m.north, 1)) for m in views.markers(scene.data, specs)
    }
    views.close()
    # posts on the corners 1.5 tiles east, the lamp 3 tiles east, the red LED 1.35 north-west
    assert {("yellow", 1.5, 0.5), ("yellow", 1.5, -0.5), ("green", 3.0, 0.0)} <= found
    (led,) = [(east, north) for colour, east, north in found if colour == "red"]
    assert np.allclose(led, (-1.35, 1.35), atol=0.06)


def test_a_camera_chain_joint_without_an_encoder_is_an_error_not_read_from_its_servo():
    arena = build_arena(2, 2, outer_walls=False)
    arena.find("sensor", ROBOT_PREFIX + "torso_lift_encoder").remove()
    model, _ = compile_arena(arena)
    with pytest.raises(UnknownSensorError, match="torso_lift' of the camera chain has no"):
        HeadViews(model, ROBOT_PREFIX, ("head_rgbd",))
