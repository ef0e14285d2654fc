"""The keyed-rooms robot's hands: compound results, the turns that bring a pedestal to a
hand, a put-back without its key refused, keys set down on their spots in the bin, kept in
their pockets while the robot turns, and put back from there; a piled key put back by the
hand of its half; a key set onto the lower half of a full bin, the piles kept in the bin
while the robot drives."""

import math
from dataclasses import replace

import mujoco
import numpy as np
import pytest

from scenes.keyed_rooms_hands import BinnedKey, quarter_turns, then
from scenes.keyed_rooms_keys import KEY_HALF, PEDESTAL_HALF
from scenes.keyed_rooms_robot import (
    BIN_CENTRE,
    BIN_HALF,
    BIN_SPOTS,
    BIN_WALL,
    POCKET_SLACK,
    pocket_centres,
)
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

TWO_REDS = {
    "rooms": [{**ROOM["rooms"][0], "keys": [[2, 2, "blue"], [3, 1, "red"], [2, 2, "red"]]}],
    "start": ROOM["start"],
}
"""The room of ``ROOM`` with a second red key (2) in the middle tile."""


def _in_base(env: PhysicalEnv, body: str) -> np.ndarray:
    """Ground truth for the test only: ``body``'s position in the robot's base frame."""
    data = env.stage.scene.data
    base = data.body("deictic_robot/base")
    return base.xmat.reshape(3, 3).T @ (data.body(body).xpos - base.xpos)


def test_two_skills_run_in_turn_add_their_times_and_end_with_the_seconds_status() -> None:
    first = SkillResult(SkillStatus.DONE, "", 1.5, 750)
    second = SkillResult(SkillStatus.FAILED, "object lost", 0.5, 250)
    assert then(first, second) == SkillResult(SkillStatus.FAILED, "object lost", 2.0, 1000)


@pytest.mark.parametrize(
    ("x", "y", "sign", "turns"),
    [
        (0.36, 0.36, 1.0, ""),
        (0.36, 0.36, -1.0, "L"),
        (-0.36, 0.36, 1.0, "L"),
        (-0.36, 0.36, -1.0, "LL"),
        (0.36, -0.36, 1.0, "R"),
        (0.36, -0.36, -1.0, ""),
        (-0.36, -0.36, 1.0, "LL"),
        (-0.36, -0.36, -1.0, "R"),
    ],
)
def test_the_turns_bring_a_pedestal_to_the_front_on_the_chosen_hands_side(
    x: float, y: float, sign: float, turns: str
) -> None:
    assert quarter_turns(x, y, sign) == turns
    bearing = math.degrees(math.atan2(y, x)) - 90.0 * (turns.count("L") - turns.count("R"))
    assert (bearing - 45.0 * sign) % 360.0 == pytest.approx(0.0)


def _into_bin(env: PhysicalEnv, piles: dict[int, list[int]]) -> None:
    """A reset for the test: ``piles[pocket]`` (pocket in :data:`BIN_SPOTS` order, left half
    then right) lie in the bin, bottom first, on their spots, square to the bin."""
    model, data = env.stage.scene.model, env.stage.scene.data
    base = data.body("deictic_robot/base")
    turn, spots = base.xmat.reshape(3, 3), [(x, s * y) for s in (1, -1) for x, y in BIN_SPOTS]
    yaw = math.atan2(turn[1, 0], turn[0, 0])
    for pocket, keys in piles.items():
        for level, key in enumerate(keys):
            x, y = spots[pocket]
            z = BIN_CENTRE[2] + BIN_WALL + (2 * level + 1) * KEY_HALF[2] + 0.0005 * level
            address = model.jnt_qposadr[model.joint(f"key_{key}").id]
            data.qpos[address : address + 3] = base.xpos + turn @ (BIN_CENTRE[0] + x, y, z)
            data.qpos[address + 3 : address + 7] = (math.cos(yaw / 2), 0, 0, math.sin(yaw / 2))
    mujoco.mj_forward(model, data)


def test_a_key_piled_in_the_left_half_goes_back_to_a_pedestal_on_the_right_by_the_left_hand() -> (
    None
):
    env = PhysicalEnv(KeyedRoomsStage())
    env.reset(KeyedRooms.from_json(ROOM))  # facing east, the red key's pedestal ahead right
    _into_bin(env, {0: [0, 1]})  # the red key on the blue one, in the left rear pocket
    stage = env.stage
    result = stage.hands.put_back(BinnedKey("red", "red_1", (0.36, -0.36)))  # turns right, back
    assert result.done, result.reason
    on_pedestal = 2 * PEDESTAL_HALF[2] + KEY_HALF[2]
    assert abs(_in_base(env, "key_1")[2] - on_pedestal) < 0.003
    assert np.allclose(_in_base(env, "key_1")[:2], (0.36, -0.36), atol=0.01)
    assert stage.perception.heading(stage.scene.data) == 2
    env.close()


def _spot(pocket: int) -> tuple[float, float]:
    """Where ``_into_bin`` lays the keys of ``pocket``: ``(x, y)`` in the base frame, metres."""
    x, y = BIN_SPOTS[pocket % 2]
    return (BIN_CENTRE[0] + x, y if pocket < 2 else -y)


@pytest.mark.parametrize(
    ("wanted", "pocket", "done"), [("red_1", 2, True), ("red_2", 2, False), ("red_2", 0, True)]
)
def test_of_two_keys_of_one_colour_the_hand_takes_the_one_where_it_was_set_down_and_reads_it(
    wanted: str, pocket: int, done: bool
) -> None:
    env = PhysicalEnv(KeyedRoomsStage())
    env.reset(KeyedRooms.from_json(TWO_REDS))  # facing east, key 1's pedestal ahead right
    _into_bin(env, {0: [0, 2], 2: [1]})  # red key 2 on the blue one, red key 1 lower
    result = env.stage.hands.put_back(BinnedKey("red", wanted, (0.36, -0.36), _spot(pocket)))
    taken = "key_1" if pocket == 2 else "key_2"
    on_pedestal = np.allclose(_in_base(env, taken)[:2], (0.36, -0.36), atol=0.01)
    assert result.done is done and on_pedestal is done, result.reason
    if not done:  # the hand lifted key 1 and read its tag
        assert "reads key red_1, not red_2" in result.reason
    env.close()


def test_a_key_goes_onto_the_lower_half_of_a_full_bin_and_the_piles_stay_in_the_bin_driving() -> (
    None
):
    env = PhysicalEnv(KeyedRoomsStage())
    world = KeyedRooms.training_examples()[0]
    env.reset(world)
    stage = env.stage
    stage.place(0, (2, 1), 2)  # on the teal key's tile facing east: its pedestal front-right
    # 11 keys of the other rooms: the right half three high, the left half three and two
    _into_bin(env, {0: [2, 3, 4], 1: [5, 6], 2: [7, 8, 9], 3: [10, 11, 12]})
    assert stage.act("P").done  # a turn right, the left hand, and back
    floor = BIN_CENTRE[2] + BIN_WALL
    teal = _in_base(env, "key_0")
    assert teal[1] > 0.0 and abs(teal[2] - (floor + 5 * KEY_HALF[2])) < 0.003
    for action in "FBLR":
        assert stage.act(action).done
    inside = [
        abs(where[0] - BIN_CENTRE[0]) < BIN_HALF[0] and abs(where[1]) < BIN_HALF[1]
        for where in (_in_base(env, f"key_{key}") for key in (0, *range(2, 13)))
    ]
    assert all(inside)
    env.close()


def test_putting_back_a_key_the_bin_camera_does_not_see_fails_before_moving() -> None:
    stage = KeyedRoomsStage()
    stage.reset(KeyedRooms.from_json(ROOM))  # facing east, the red key's pedestal ahead right
    result = stage.hands.put_back(BinnedKey("red", "red_1", (0.36, -0.36)))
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


@pytest.mark.parametrize("shift", [(-0.046, 0.0), (0.0, 0.046)])
def test_a_robot_drifted_off_its_tile_centre_re_centres_from_its_keys_picks_and_puts_back(
    shift: tuple[float, float],
) -> None:
    env = PhysicalEnv(KeyedRoomsStage())
    env.reset(KeyedRooms.from_json(ROOM))  # facing east, the red key's pedestal ahead right
    scene = env.stage.scene
    address = scene.model.joint("deictic_robot/").qposadr[0]
    centre = scene.data.qpos[address : address + 2].copy()
    scene.data.qpos[address : address + 2] += shift  # the drift: odometry believes the centre
    mujoco.mj_forward(scene.model, scene.data)
    assert env.act("P").changed  # cross-checked: the red key held, by the bin's reader
    key = _in_base(env, "key_1")
    assert abs(key[0] - BIN_CENTRE[0]) < BIN_HALF[0] and abs(key[1]) < BIN_HALF[1]
    assert np.hypot(*(scene.data.qpos[address : address + 2] - centre)) < 0.01  # re-centred
    assert env.act("D").changed  # cross-checked: back on its pedestal, seen there
    env.close()


def test_a_key_on_the_bins_floor_seen_a_centimetre_low_is_still_grasped_at_the_floor() -> None:
    env = PhysicalEnv(KeyedRoomsStage())
    env.reset(KeyedRooms.from_json(ROOM))  # facing east, the red key's pedestal ahead right
    _into_bin(env, {2: [1]})  # on the floor of the right half's rear pocket, near the torso
    perception = env.stage.perception
    seen_by_camera = perception.bin_key

    def seen_low(*arguments, **keywords):  # as a noisy depth once gave it
        seen = seen_by_camera(*arguments, **keywords)
        x, y, z = seen.top
        return replace(seen, top=(x, y, z - 0.012))

    perception.bin_key = seen_low
    result = env.stage.hands.put_back(BinnedKey("red", "red_1", (0.36, -0.36)))
    assert result.done, result.reason
    assert np.allclose(_in_base(env, "key_1")[:2], (0.36, -0.36), atol=0.01)
    env.close()
