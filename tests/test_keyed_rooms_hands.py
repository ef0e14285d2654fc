"""The keyed-rooms robot's hands: compound results, a put-back without its key refused, keys
set down on their spots in the bin, kept in their pockets while the robot turns, and put
back from there."""

import numpy as np
import pytest

from scenes.keyed_rooms_hands import then
from scenes.keyed_rooms_keys import KEY_HALF, PEDESTAL_HALF
from scenes.keyed_rooms_robot import BIN_CENTRE, BIN_WALL, POCKET_SLACK, pocket_centres
from scenes.keyed_rooms_stage import KeyedRoomsStage
from scenes.physical_env import PhysicalEnv
from skills.result import SkillResult, SkillStatus
from tests.test_keyed_rooms_stage import ROOM
from worlds.keyed_rooms import KeyedRooms

THREE_KEYS = {
    "rooms": [
        {
            "size": [3, 3],
            "exit": [3, 2, "E", "red"],
            "entry": None,
            "keys": [[2, 2, "blue"], [2, 2, "red"], [2, 2, "green"]],
        }
    ],
    "start": [2, 2, "N"],
}
"""Three keys on the start tile (its SE, SW and NW corners): two behind the robot."""


def _in_base(env: PhysicalEnv, body: str) -> np.ndarray:
    """Ground truth for the test only: ``body``'s position in the robot's base frame."""
    data = env.stage.scene.data
    base = data.body("deictic_robot/base")
    return base.xmat.reshape(3, 3).T @ (data.body(body).xpos - base.xpos)


def test_two_skills_run_in_turn_add_their_times_and_end_with_the_seconds_status() -> None:
    first = SkillResult(SkillStatus.DONE, "", 1.5, 750)
    second = SkillResult(SkillStatus.FAILED, "object lost", 0.5, 250)
    assert then(first, second) == SkillResult(SkillStatus.FAILED, "object lost", 2.0, 1000)


def test_putting_back_a_key_the_bin_camera_does_not_see_fails_before_moving() -> None:
    stage = KeyedRoomsStage()
    stage.reset(KeyedRooms.from_json(ROOM))  # facing east, the red key's pedestal ahead right
    result = stage.hands.put_back("red", 0.36, -0.36)
    assert result.status is SkillStatus.FAILED and "no red key seen in the bin" in result.reason
    assert result.steps == 0
    stage.close()


@pytest.fixture(scope="module")
def three_keys() -> PhysicalEnv:
    """The cross-checked env of :data:`THREE_KEYS`, reset."""
    env = PhysicalEnv(KeyedRoomsStage())
    env.reset(KeyedRooms.from_json(THREE_KEYS))
    yield env
    env.close()


def test_picked_keys_are_set_down_on_spots_stay_in_their_pockets_as_the_robot_turns_and_go_back(
    three_keys: PhysicalEnv,
) -> None:
    env = three_keys
    assert env.act("P").changed and env.state().held == (0, 1, 2)
    pockets = [np.array([BIN_CENTRE[0] + x, BIN_CENTRE[1] + y]) for x, y in pocket_centres()]

    def in_pockets() -> bool:
        """Whether each key lies flat on the bin's floor inside a pocket."""
        flat = BIN_CENTRE[2] + BIN_WALL + KEY_HALF[2]
        return all(
            min(np.abs(where[:2] - pocket).max() for pocket in pockets) < POCKET_SLACK + 0.001
            and abs(where[2] - flat) < 0.003  # not piled
            for where in (_in_base(env, f"key_{key}") for key in range(3))
        )

    assert in_pockets()
    for turn in "LR" * 6:  # the turns carry loose keys outward, the pockets' ribs stop them
        assert env.act(turn).changed
    assert in_pockets()
    assert env.act("D").changed and env.state().held == ()
    for key in range(3):
        on_pedestal = 2 * PEDESTAL_HALF[2] + KEY_HALF[2]
        assert abs(_in_base(env, f"key_{key}")[2] - on_pedestal) < 0.003


def test_a_lift_beyond_the_arms_reach_is_refused_without_moving() -> None:
    stage = KeyedRoomsStage()
    stage.reset(KeyedRooms.from_json(ROOM))
    result = stage.hands._lift("left", 1.0)  # neither the straight line nor a joint move
    assert result.status is SkillStatus.REFUSED and "IK did not converge" in result.reason
    assert result.steps == 0
    stage.close()
