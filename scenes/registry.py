"""The registry of MuJoCo scenes: which worlds have one, and how to stage them.

Entries are import strings, so listing the scenes imports nothing heavy; the stage
module is imported when a :class:`~scenes.physical_env.PhysicalEnv` needs it.
"""

from __future__ import annotations

import importlib
from typing import Any

from scenes.errors import UnknownSceneError

#: World name -> ``"module:Class"`` of its stage (scene, skills and perception).
STAGES: dict[str, str] = {
    "two_rooms": "scenes.two_rooms_stage:TwoRoomsStage",
}


def scene_worlds() -> list[str]:
    """Return the names of the worlds that have a MuJoCo scene."""
    return list(STAGES)


def make_stage(world: str) -> Any:
    """Return a new stage for ``world``.

    Raises:
        UnknownSceneError: Naming the worlds that have scenes.
    """
    if world not in STAGES:
        raise UnknownSceneError(
            f"world {world!r} has no MuJoCo scene; worlds with scenes: {', '.join(STAGES)}"
        )
    module, name = STAGES[world].split(":")
    return getattr(importlib.import_module(module), name)()


def make_env(world: str) -> Any:
    """Return a :class:`~scenes.physical_env.PhysicalEnv` for ``world`` (the learner's
    ``--backend mujoco`` factory)."""
    from scenes.physical_env import PhysicalEnv

    return PhysicalEnv(world)
