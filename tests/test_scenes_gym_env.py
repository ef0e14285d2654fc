"""Gymnasium: the symbolic and MuJoCo two_rooms environments pass the env checker."""

import gymnasium
import numpy as np
from gymnasium.utils.env_checker import check_env

import scenes
import worlds
from scenes.registry import scene_worlds


def test_importing_scenes_registers_a_mujoco_env_for_every_world_with_a_scene():
    assert worlds and scenes
    assert scene_worlds() == [
        "two_rooms",
        "binary_add",
        "name_tags",
        "keyed_rooms",
        "blocks",
        "green_box",
        "inspect",
        "hanoi",
    ]
    for identifier in (
        "TwoRooms",
        "BinaryAdd",
        "BinaryAddCarry",
        "NameTags",
        "KeyedRooms",
        "Blocks",
        "GreenBox",
        "Inspect",
        "Hanoi",
    ):
        assert f"deictic/{identifier}-MuJoCo-v0" in gymnasium.registry
    assert gymnasium.registry["deictic/TwoRooms-MuJoCo-v0"].entry_point == (
        "scenes.gym_env:MuJoCoDeicticEnv"
    )


def test_the_symbolic_two_rooms_env_passes_the_gymnasium_checker():
    env = gymnasium.make("deictic/TwoRooms-v0")
    check_env(env.unwrapped, skip_render_check=True)


def test_the_mujoco_two_rooms_env_passes_the_checker_and_renders_rgb_frames():
    env = gymnasium.make("deictic/TwoRooms-MuJoCo-v0", render_mode="rgb_array")
    check_env(env.unwrapped)
    observation, info = env.reset(seed=0)
    assert observation == 2  # D3: no charger in the west room, doorway to the right
    assert info["propositional"] == {"Tile": "T1", "Facing": "E"}
    frame = env.render()
    assert frame.shape == (240, 320, 3) and frame.dtype == np.uint8 and frame.std() > 0
    observation, reward, terminated, truncated, info = env.step(0)  # F
    assert (reward, terminated, truncated) == (-1.0, False, False)
    assert info["propositional"] == {"Tile": "T2", "Facing": "E"}
    env.close()
