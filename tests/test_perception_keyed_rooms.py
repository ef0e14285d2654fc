"""Keyed-rooms perception: doors located from their plates, paints told apart by hue, a key
in the bin located, with ideal and with noisy images."""

import mujoco
import numpy as np
import pytest

from perception.keyed_rooms import KEY_CLUSTER, KeyedRoomsPerception, _clusters
from robot_model import noise
from scenes.keyed_rooms import compile_scene
from scenes.keyed_rooms_keys import KEY_HALF
from scenes.keyed_rooms_layout import TAG_PREFIX
from scenes.keyed_rooms_paint import PAINT_HUES, paint_rgb
from scenes.keyed_rooms_robot import BIN_CAMERA, BIN_CENTRE, BIN_HALF, BIN_SPOTS
from scenes.keyed_rooms_stage import HEAD_IMAGE_SIZE, HEAD_WINDOW
from scenes.two_rooms import HEAD_CAMERAS
from worlds.keyed_rooms import KeyedRooms

ROOM = {
    "rooms": [
        {"size": [3, 3], "exit": [3, 2, "E", "red"], "entry": None,
         "keys": [[2, 2, "blue"], [3, 1, "red"]]}
    ],
    "start": [1, 2, "E"],
}  # fmt: skip


BIN = (BIN_CAMERA, (160, 120))


def _key_points(centre: tuple[float, float], count: int) -> np.ndarray:
    """``count`` points of a key's faces around ``centre`` (metres, base frame)."""
    return np.array(centre) + np.random.default_rng(0).uniform(-0.02, 0.02, (count, 2))


def test_a_lone_stray_point_beside_a_key_is_not_a_key_of_its_own() -> None:
    key = (2.36, -3.36)  # 4.1 m away; the stray 15 cm farther along the ray
    stray = np.array(key) * (1.0 + 0.15 / np.hypot(*key))
    points = np.vstack([_key_points(key, 24), stray])
    seen = _clusters(points, "blue", KEY_CLUSTER, 0.0)
    assert len(seen) == 1 and np.allclose((seen[0].east, seen[0].north), key, atol=0.02)


@pytest.mark.parametrize("apart", [0.28, 1.0])
def test_keys_of_one_colour_apart_are_two_even_one_seen_as_a_single_point(apart: float) -> None:
    points = np.vstack([_key_points((1.0, 1.0), 24), [(1.0 + apart, 1.0)]])
    assert len(_clusters(points, "blue", KEY_CLUSTER, 0.0)) == 2
    assert len(_clusters(points[-1:], "blue", KEY_CLUSTER, 0.0)) == 1  # alone: a key


def test_every_paint_is_classified_as_itself_in_light_and_shade() -> None:
    scene = compile_scene(KeyedRooms.from_json(ROOM))
    perception = KeyedRoomsPerception(
        scene.model,
        "deictic_robot/",
        ((("head_rgbd",), (16, 12), None),),
        PAINT_HUES,
        TAG_PREFIX,
        BIN,
    )
    for shade in (0.4, 1.0):
        pixels = np.array(
            [[np.round(255 * shade * np.array(paint_rgb(name))) for name in PAINT_HUES]],
            dtype=np.uint8,
        )
        _, labels = perception.painted(pixels)
        assert [perception.names[i] for i in labels] == list(PAINT_HUES)
    perception.close()


@pytest.mark.parametrize("noisy", [False, True])
def test_the_robot_sees_both_keys_and_the_door_from_its_start(noisy: bool) -> None:
    scene = compile_scene(KeyedRooms.from_json(ROOM))
    perception = KeyedRoomsPerception(
        scene.model,
        "deictic_robot/",
        ((HEAD_CAMERAS, HEAD_IMAGE_SIZE, HEAD_WINDOW),),
        PAINT_HUES,
        TAG_PREFIX,
        BIN,
    )
    with noise.sensing(noise.SensorNoise(np.random.default_rng(3)) if noisy else None):
        look = perception.look(scene.data)
    keys = sorted((k.colour, round(k.east), round(-k.north)) for k in look.keys)
    assert keys == [("blue", 1, 0), ("red", 2, -1)]
    plates = [p for p in look.plates if p.colour == "red"]
    assert len(plates) == 2
    assert perception.tag(scene.data) == "k0_1_2"
    assert perception.heading(scene.data) == 2
    perception.close()


@pytest.mark.parametrize("noisy", [False, True])
def test_a_key_lying_turned_in_the_bin_is_located_by_its_top_face_within_3_mm(
    noisy: bool,
) -> None:
    scene = compile_scene(KeyedRooms.from_json(ROOM))
    model, data = scene.model, scene.data
    perception = KeyedRoomsPerception(
        model, "deictic_robot/", ((("head_rgbd",), (16, 12), None),), PAINT_HUES, TAG_PREFIX, BIN
    )
    x, y = scene.placement.centre(scene.placement.global_tile(0, (1, 2)))  # robot faces east
    address = model.jnt_qposadr[model.joint("key_1").id]  # the red key, put in the bin
    turn = 0.3
    data.qpos[address : address + 7] = (
        x + BIN_CENTRE[0] + 0.02,
        y - 0.04,
        BIN_CENTRE[2] + 0.005 + KEY_HALF[2],
        np.cos(turn / 2),
        0.0,
        0.0,
        np.sin(turn / 2),
    )
    mujoco.mj_forward(model, data)
    region = tuple((c - h, c + h) for c, h in zip(BIN_CENTRE[:2], BIN_HALF[:2], strict=False))
    with noise.sensing(noise.SensorNoise(np.random.default_rng(3)) if noisy else None):
        seen = perception.bin_key(data, "red", region)
        assert seen is not None and perception.bin_key(data, "blue", region) is None
    assert np.allclose(seen.top[:2], (BIN_CENTRE[0] + 0.02, -0.04), atol=0.003)
    assert abs(seen.top[2] - (BIN_CENTRE[2] + 0.005 + 2 * KEY_HALF[2])) < 0.003
    assert abs((seen.yaw - turn + np.pi / 4) % (np.pi / 2) - np.pi / 4) < 0.05
    perception.close()


@pytest.mark.parametrize("noisy", [False, True])
def test_the_bin_camera_sees_a_keys_top_over_its_spot_and_the_floor_over_an_empty_one(
    noisy: bool,
) -> None:
    scene = compile_scene(KeyedRooms.from_json(ROOM))
    model, data = scene.model, scene.data
    perception = KeyedRoomsPerception(
        model, "deictic_robot/", ((("head_rgbd",), (16, 12), None),), PAINT_HUES, TAG_PREFIX, BIN
    )
    x, y = scene.placement.centre(scene.placement.global_tile(0, (1, 2)))  # robot faces east
    address = model.jnt_qposadr[model.joint("key_1").id]
    floor = BIN_CENTRE[2] + 0.005
    (dx, dy) = BIN_SPOTS[1]  # the front spots, in their pockets
    data.qpos[address : address + 3] = (x + BIN_CENTRE[0] + dx, y + dy, floor + KEY_HALF[2])
    mujoco.mj_forward(model, data)
    spots = ((BIN_CENTRE[0] + dx, dy), (BIN_CENTRE[0] + dx, -dy))
    with noise.sensing(noise.SensorNoise(np.random.default_rng(3)) if noisy else None):
        key_top, empty = perception.bin_surface(data, spots, 0.015)
    assert abs(key_top - (floor + 2 * KEY_HALF[2])) < 0.003
    assert abs(empty - floor) < 0.003
    perception.close()
