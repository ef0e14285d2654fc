"""The Env backends a command can run on: ``symbolic`` and ``mujoco``.

``mujoco`` imports the physics stack only when asked for (DESIGN.md: the learner
imports it only for ``--backend mujoco``).
"""

from __future__ import annotations

import os

from learner.errors import UsageError
from worlds.env import Env, SymbolicEnv

BACKENDS = ("symbolic", "mujoco")
"""Backend names, the default first."""


def make_env(backend: str, world: str) -> Env:
    """Return a fresh Env of ``backend`` for the world named ``world``.

    Raises:
        UsageError: For an unknown backend, or a world without a MuJoCo scene.
    """
    if backend == "symbolic":
        return SymbolicEnv()
    if backend != "mujoco":
        raise UsageError(f"unknown backend {backend!r}; valid: {', '.join(BACKENDS)}")
    require_scene(world)
    os.environ.setdefault("MUJOCO_GL", "egl")
    from scenes.registry import make_env as make_physical_env

    return make_physical_env(world)


def require_scene(world: str) -> None:
    """Check that the world named ``world`` has a MuJoCo scene (:data:`scenes.registry.STAGES`).

    Raises:
        UsageError: Naming the worlds that have scenes.
    """
    from scenes.errors import SceneError
    from scenes.registry import check_scene

    try:
        check_scene(world)
    except SceneError as error:
        raise UsageError(str(error)) from None
