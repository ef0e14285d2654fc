"""The keyed-rooms scene: tags, walls and doors of an instance; each lock opens for its key."""

import mujoco
import pytest

from scenes.keyed_rooms import compile_scene
from scenes.keyed_rooms_door_frame import DOOR_TRAVEL
from scenes.keyed_rooms_doors import CLOSE_DELAY, DoorLocks
from scenes.keyed_rooms_layout import TAG_PREFIX, Placement
from scenes.keyed_rooms_robot import BIN_CENTRE
from worlds.keyed_rooms import KeyedRooms

TWO_ROOMS = {
    "rooms": [
        {"size": [3, 3], "exit": [3, 2, "E", "red"], "entry": None,
         "keys": [[2, 2, "blue"], [3, 1, "red"]]},
        {"size": [3, 4], "exit": [2, 4, "S", "blue"], "entry": [1, 3, "E"],
         "keys": [[3, 3, "blue"]]},
    ],
    "start": [1, 1, "S"],
}  # fmt: skip


@pytest.fixture(scope="module")
def scene():
    """The compiled two-room scene."""
    return compile_scene(KeyedRooms.from_json(TWO_ROOMS))


def test_every_floor_tile_and_the_outside_tile_carry_a_tag(scene) -> None:
    names = [scene.model.site(i).name for i in range(scene.model.nsite)]
    tags = sorted(n[len(TAG_PREFIX) :] for n in names if n.startswith(TAG_PREFIX))
    assert len(tags) == 9 + 12 + 1
    assert "outside" in tags and "k0_3_2" in tags and "k1_1_3" in tags


def test_the_second_room_lies_beyond_the_first_rooms_exit(scene) -> None:
    place = scene.placement
    exit_cell = place.global_tile(0, (3, 2))
    entry_cell = place.global_tile(1, (1, 3))
    assert (entry_cell[0] - exit_cell[0], entry_cell[1] - exit_cell[1]) == (1, 0)
    assert isinstance(place, Placement)


def test_a_door_opens_only_for_a_key_of_its_colour_and_shuts_after_its_delay(scene) -> None:
    model, data = scene.model, scene.data
    locks = DoorLocks(model, ("red", "blue"))
    x, y = scene.placement.centre(scene.placement.global_tile(0, (3, 2)))
    position = (x + BIN_CENTRE[0], y, BIN_CENTRE[2] + 0.03)  # where a carried key rides
    for key, opens in ((0, False), (1, True)):  # key_0 is blue, key_1 red
        scene.reset((1, 1), 4)
        locks.reset()
        address = model.jnt_qposadr[model.joint(f"key_{key}").id]
        data.qpos[address : address + 3] = position
        mujoco.mj_forward(model, data)
        locks.update(data)
        assert data.ctrl[model.actuator("door_0").id] == (DOOR_TRAVEL if opens else 0.0)
        assert data.ctrl[model.actuator("door_1").id] == 0.0
    data.qpos[address : address + 3] = (0.0, 0.0, 0.03)  # the key gone
    mujoco.mj_forward(model, data)
    data.time += CLOSE_DELAY + 0.01
    locks.update(data)
    assert data.ctrl[model.actuator("door_0").id] == 0.0
