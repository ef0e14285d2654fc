"""The keyed-rooms stage on a one-room scene: door refusal, pick-up, exit, determinism."""

import numpy as np
import pytest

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


@pytest.fixture(scope="module")
def run() -> tuple[PhysicalEnv, list[tuple[bool, bool]], np.ndarray]:
    """One cross-checked run: into a wall, pick the red key, through the red door."""
    env = PhysicalEnv(KeyedRoomsStage())
    env.reset(KeyedRooms.from_json(ROOM))
    outcomes = [(r.changed, r.complete) for r in map(env.act, ["F", "P", "R", "F", "L", "F"])]
    qpos = np.array(env.stage.scene.data.qpos)
    yield env, outcomes, qpos
    env.close()


def test_the_robot_is_refused_by_the_wall_picks_the_key_and_leaves_through_its_door(
    run: tuple[PhysicalEnv, list[tuple[bool, bool]], np.ndarray],
) -> None:
    env, outcomes, _ = run
    assert outcomes == [
        (False, False),
        (True, False),
        (True, False),
        (True, False),
        (True, False),
        (True, True),
    ]
    assert env.state().held == (1,)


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
    for action in ["F", "P", "R", "F", "L", "F"]:
        env.act(action)
    assert np.array_equal(np.array(env.stage.scene.data.qpos), qpos)
    env.close()
