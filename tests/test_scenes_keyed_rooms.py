"""The keyed-rooms scene: tags, walls and doors of an instance; each lock opens for its key,
bit-identically when run again."""

import mujoco
import numpy as np
import pytest

from perception.rfid import AreaReader
from robot_model.home import ROBOT_PREFIX
from scenes.keyed_rooms import compile_scene
from scenes.keyed_rooms_door_frame import DOOR_TRAVEL
from scenes.keyed_rooms_doors import CLOSE_DELAY, DoorLocks
from scenes.keyed_rooms_keys import KEY_TAG_PREFIX, pedestal_spot
from scenes.keyed_rooms_layout import TAG_PREFIX, Placement
from scenes.keyed_rooms_robot import BIN_CENTRE, BIN_READER, END_WALL_HEIGHT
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


def _key_in_bin(scene, key: int, room: int, tile: tuple[int, int], heading: int) -> None:
    """Reset with the robot on ``tile`` facing ``heading`` (2 E, 6 W) and ``key`` in its bin."""
    model, data = scene.model, scene.data
    scene.reset(tile, heading, room)
    x, y = scene.placement.centre(scene.placement.global_tile(room, tile))
    ahead = BIN_CENTRE[0] if heading == 2 else -BIN_CENTRE[0]
    address = model.jnt_qposadr[model.joint(f"key_{key}").id]
    data.qpos[address : address + 3] = (x + ahead, y, BIN_CENTRE[2] + 0.03)
    mujoco.mj_forward(model, data)


def test_the_overhead_reader_opens_the_door_for_a_robot_beyond_it_facing_on_only(scene) -> None:
    model, data = scene.model, scene.data
    locks = DoorLocks(model, ("red", "blue"))
    for heading, opens in ((2, True), (6, False)):  # facing on, facing the door
        _key_in_bin(scene, 1, 1, (1, 3), heading)  # room 2's entry tile, the red key
        locks.reset()
        locks.update(data)
        assert data.ctrl[model.actuator("door_0").id] == (DOOR_TRAVEL if opens else 0.0)


def test_the_beam_keeps_a_door_open_while_the_robot_is_in_the_doorway(scene) -> None:
    model, data = scene.model, scene.data
    locks = DoorLocks(model, ("red", "blue"))
    scene.reset((3, 2), 2)
    address = model.jnt_qposadr[model.joint("deictic_robot/").id]
    data.qpos[address] += 0.5  # centred in the opening, no key near a reader
    mujoco.mj_forward(model, data)
    assert not locks.doorway_clear(data, 0) and locks.doorway_clear(data, 1)
    locks.update(data)
    assert data.ctrl[model.actuator("door_0").id] == DOOR_TRAVEL


def test_a_shut_door_is_flush_with_its_wall_to_a_ray_from_the_room_beyond(scene) -> None:
    model, data = scene.model, scene.data
    scene.reset((1, 1), 4)
    x, y = scene.placement.centre(scene.placement.global_tile(1, (1, 3)))  # beyond door 0
    hits = {}
    for along in (0.0, 0.3, -0.3, 0.45, -0.45):  # the panel, then the wall beside it
        geom = np.zeros(1, dtype=np.int32)
        start = np.array([x, y + along, 0.6])
        distance = mujoco.mj_ray(model, data, start, np.array([-1.0, 0, 0]), None, 1, -1, geom)
        hits[along] = (model.geom(int(geom[0])).name, distance)
    assert {hits[a][0] for a in (0.0, 0.3, -0.3)} == {"door_0"}
    assert "door_0" not in {hits[a][0] for a in (0.45, -0.45)}
    distances = [distance for _, distance in hits.values()]
    assert max(distances) - min(distances) < 0.002


def test_a_door_opening_for_its_key_run_twice_from_one_reset_is_bit_identical(scene) -> None:
    model, data = scene.model, scene.data
    slide = model.jnt_qposadr[model.joint("door_0").id]
    runs = []
    for _ in range(2):
        _key_in_bin(scene, 1, 0, (3, 2), 2)  # in front of the red door, the red key in the bin
        locks = DoorLocks(model, ("red", "blue"))
        locks.reset()
        for _ in range(60):  # 0.6 s of control periods
            locks.update(data)
            mujoco.mj_step(model, data, nstep=round(0.01 / model.opt.timestep))
        runs.append(np.array(data.qpos))
    assert runs[0][slide] > 0.9 * DOOR_TRAVEL
    assert np.array_equal(runs[0], runs[1])


@pytest.mark.parametrize(
    ("seen", "spot"),
    [((0.33, -0.33), (0.36, -0.36)), ((-0.37, 0.35), (-0.36, 0.36)), ((0.4, 0.3), (0.36, 0.36))],
)
def test_a_key_seen_near_a_corner_goes_back_to_that_corners_pedestal(
    seen: tuple[float, float], spot: tuple[float, float]
) -> None:
    assert pedestal_spot(*seen) == pytest.approx(spot)


def test_the_bin_reader_reads_the_key_in_the_bin_and_none_on_the_pedestals(scene) -> None:
    bin_reader = ROBOT_PREFIX + BIN_READER
    reader = AreaReader(scene.model, bin_reader, (0.06, 0.1), END_WALL_HEIGHT, KEY_TAG_PREFIX)
    scene.reset((3, 1), 2, 0)  # beside the red key's pedestal
    assert reader.read(scene.data) == ()
    _key_in_bin(scene, 1, 0, (3, 1), 2)
    assert reader.read(scene.data) == ("red_1",)
