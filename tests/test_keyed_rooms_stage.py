"""The keyed-rooms stage: door refusal, pick-up and put-back, exit and backing in, a door seen
along its wall or far off with a heading error, determinism."""

import math

import numpy as np
import pytest

from robot_model.noise import sensing
from scenes.keyed_rooms_stage import KeyedRoomsStage
from scenes.physical_env import PhysicalEnv
from worlds.keyed_rooms import KeyedRooms

ROOM = {
    "rooms": [
        {
            "size": [3, 3],
            "exit": [3, 2, "E", "red"],
            "entry": None,
            "keys": [[2, 2, "blue"], [3, 1, "red"]],
        }
    ],
    "start": [3, 1, "E"],
}


TWO_ROOMS = {
    "rooms": [
        dict(ROOM["rooms"][0]),
        {
            "size": [3, 3],
            "exit": [3, 3, "S", "blue"],
            "entry": [1, 2, "E"],
            "keys": [[2, 2, "blue"]],
        },
    ],
    "start": [3, 1, "E"],
}
RUN = ["F", "P", "D", "P", "R", "F", "L", "F", "B", "F"]
"""Into the wall, pick the red key, put it back, pick it again, out of the red door, back in
backwards, out again."""


@pytest.fixture(scope="module")
def run() -> tuple[PhysicalEnv, list[tuple[bool, bool]], np.ndarray]:
    """The cross-checked run of :data:`RUN`."""
    env = PhysicalEnv(KeyedRoomsStage())
    env.reset(KeyedRooms.from_json(ROOM))
    outcomes = [(r.changed, r.complete) for r in map(env.act, RUN)]
    qpos = np.array(env.stage.scene.data.qpos)
    yield env, outcomes, qpos
    env.close()


def test_the_robot_picks_puts_back_and_repicks_the_key_and_backs_in_through_its_door(
    run: tuple[PhysicalEnv, list[tuple[bool, bool]], np.ndarray],
) -> None:
    env, outcomes, _ = run
    changed = [(True, False)] * 6
    assert outcomes == [(False, False), *changed, (True, True), (True, False), (True, True)]
    assert env.state().held == (1,)


def test_d_without_a_key_from_this_tile_is_refused_and_b_into_a_wall_too() -> None:
    env = PhysicalEnv(KeyedRoomsStage())
    env.reset(KeyedRooms.from_json(dict(ROOM, start=[1, 1, "E"])))
    assert not env.act("D").changed
    assert not env.act("B").changed
    env.close()


def test_the_entry_door_is_one_way_forward_but_opens_to_back_through() -> None:
    env = PhysicalEnv(KeyedRoomsStage())
    env.reset(KeyedRooms.from_json(TWO_ROOMS))
    for action in ["P", "R", "F", "L", "F"]:  # the red key, into room 2's entry tile
        env.act(action)
    assert env.state().room == 1
    turned = [env.act(action).changed for action in ["L", "L", "F", "L", "L", "B"]]
    assert turned == [True, True, False, True, True, True]
    assert (env.state().room, env.state().tile) == (0, (3, 2))
    env.close()


def test_a_closed_door_refuses_f_without_its_key_like_a_wall() -> None:
    env = PhysicalEnv(KeyedRoomsStage())
    document = dict(ROOM, start=[3, 2, "E"])
    env.reset(KeyedRooms.from_json(document))
    assert not env.act("F").changed
    env.close()


def test_the_stage_is_bit_identical_when_run_again(
    run: tuple[PhysicalEnv, list[tuple[bool, bool]], np.ndarray],
) -> None:
    _, _, qpos = run
    env = PhysicalEnv(KeyedRoomsStage())
    env.reset(KeyedRooms.from_json(ROOM))
    for action in RUN:
        env.act(action)
    assert np.array_equal(np.array(env.stage.scene.data.qpos), qpos)
    env.close()


ALONG_THE_WALL = {
    "rooms": [
        {"size": [5, 4], "exit": [5, 4, "S", "purple"], "entry": None,
         "keys": [[4, 1, "purple"]]},
        {"size": [4, 5], "exit": [3, 5, "S", "navy"], "entry": [3, 1, "S"],
         "keys": [[4, 4, "navy"], [4, 1, "purple"]]},
    ],
    "start": [1, 4, "N"],
}  # fmt: skip
"""The robot starts in the row along the south wall, its exit door four tiles east in that
wall: the door's plates are seen almost edge-on."""


def test_a_door_seen_along_its_wall_four_tiles_away_is_perceived_with_noisy_sensors() -> None:
    env = PhysicalEnv(KeyedRoomsStage(), np.random.default_rng(0))
    env.reset(KeyedRooms.from_json(ALONG_THE_WALL))  # cross-checked: the door is seen
    with sensing(env.noise):
        assert env.stage.perceive().quantities["door"] == ((4, 0), 4, "purple")
    env.close()


FAR_DOOR = {
    "rooms": [
        {"size": [3, 3], "exit": [1, 3, "S", "blue"], "entry": None,
         "keys": [[3, 3, "gold"], [2, 1, "blue"]]},
        {"size": [5, 4], "exit": [2, 4, "S", "teal"], "entry": [2, 1, "S"],
         "keys": [[1, 2, "purple"], [4, 4, "teal"], [5, 1, "purple"]]},
    ],
    "start": [2, 3, "E"],
}  # fmt: skip
"""A random instance of the 10,000-action benchmark: from the second room's tile (5, 1)
facing west, its exit door stands 4.6 m away to the south-west; the blue plates of the
first room's exit are seen just beyond the north wall, by the entry."""


def test_a_door_four_and_a_half_metres_off_is_seen_with_a_two_degree_heading_error() -> None:
    env = PhysicalEnv(KeyedRoomsStage(), np.random.default_rng(0))
    env.reset(KeyedRooms.from_json(FAR_DOOR))
    env.noise.heading_error = math.radians(2.0)  # the IMU's, as the walls leave it at worst
    with sensing(env.noise):  # the robot looks as it is put down
        env.stage.place(1, (5, 1), 6)
        assert env.stage.perceive().quantities["door"] == ((-3, 3), 4, "teal")
    env.close()
