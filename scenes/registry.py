"""The registry of MuJoCo stages: which worlds have a scene, and how to stage them.

:data:`STAGES` is the one place a new scene is added: the CLI verbs (``--backend
mujoco``, ``render WORLD``), videos and the ``deictic/<Name>-MuJoCo-v0`` Gymnasium ids
all follow from it. Entries are import strings, so listing the scenes imports nothing
heavy; a stage module is imported when a stage is made.
"""

from __future__ import annotations

import importlib
from typing import Any

import gymnasium
import numpy as np

from scenes.errors import UnknownSceneError
from scenes.physical_env import PhysicalEnv
from scenes.stage import Stage
from worlds.gym_env import MAX_EPISODE_STEPS, env_id
from worlds.registry import get_world

#: World name -> ``"module:Class"`` of its stage (scene, skills and perception).
STAGES: dict[str, str] = {
    "two_rooms": "scenes.two_rooms_stage:TwoRoomsStage",
    "binary_add": "scenes.binary_add_stage:BinaryAddStage",
    "name_tags": "scenes.name_tags_stage:NameTagsStage",
    "keyed_rooms": "scenes.keyed_rooms_stage:KeyedRoomsStage",
    "blocks": "scenes.blocks_stage:BlocksStage",
    "green_box": "scenes.green_box_stage:GreenBoxStage",
    "inspect": "scenes.inspect_stage:InspectStage",
    "hanoi": "scenes.hanoi_stage:HanoiStage",
}


def scene_worlds() -> list[str]:
    """Return the names of the worlds that have a MuJoCo scene."""
    return list(STAGES)


def check_scene(world: str) -> None:
    """Check that ``world`` has a MuJoCo scene (without importing its stage).

    Raises:
        UnknownSceneError: Naming the worlds that have scenes.
    """
    if world not in STAGES:
        raise UnknownSceneError(
            f"world {world!r} has no MuJoCo scene; worlds with scenes: {', '.join(STAGES)}"
        )


def make_stage(world: str) -> Stage[Any]:
    """Return a new stage for ``world``.

    Raises:
        UnknownSceneError: Naming the worlds that have scenes.
    """
    check_scene(world)
    module, name = STAGES[world].split(":")
    return getattr(importlib.import_module(module), name)()


def make_env(world: str, noise: np.random.Generator | None = None) -> PhysicalEnv:
    """Return a :class:`~scenes.physical_env.PhysicalEnv` on a new stage for ``world``
    (the ``--backend mujoco`` factory), its sensors noisy when ``noise`` is given.

    Raises:
        UnknownSceneError: Naming the worlds that have scenes.
    """
    return PhysicalEnv(make_stage(world), noise)


def register_gym_envs() -> None:
    """Register ``deictic/<Name>-MuJoCo-v0`` for every world with a scene (idempotent)."""
    for name in scene_worlds():
        world = get_world(name)
        for variant in world.variants:
            identifier = env_id(world, variant, "MuJoCo")
            if identifier in gymnasium.registry:
                continue
            gymnasium.register(
                id=identifier,
                entry_point="scenes.gym_env:MuJoCoDeicticEnv",
                kwargs={"world": name, "variant": variant},
                max_episode_steps=MAX_EPISODE_STEPS,
            )
