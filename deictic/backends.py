"""The Env backends a command can run on: ``symbolic`` and ``mujoco``.

``mujoco`` imports the physics stack only when asked for (DESIGN.md: the learner
imports it only for ``--backend mujoco``).
"""

from __future__ import annotations

import os

import numpy as np

from learner.errors import UsageError
from worlds.env import Env, SymbolicEnv

BACKENDS = ("symbolic", "mujoco")
"""Backend names, the default first."""


def make_env(backend: str, world: str, noise: np.random.Generator | None = None) -> Env:
    """Return a fresh Env of ``backend`` for the world named ``world``.

    Args:
        backend: ``symbolic`` or ``mujoco``.
        world: Registry name of the world.
        noise: On ``mujoco``, the generator of the robot's sensor noise (``None``:
            ideal sensors); the symbolic backend has no sensors.

    Raises:
        UsageError: For an unknown backend, or a world without a MuJoCo scene.
    """
    if backend == "symbolic":
        return SymbolicEnv()
    if backend != "mujoco":
        raise UsageError(f"unknown backend {backend!r}; valid: {', '.join(BACKENDS)}")
    os.environ.setdefault("MUJOCO_GL", "egl")
    from scenes.errors import SceneError
    from scenes.registry import make_env as make_physical_env

    try:
        return make_physical_env(world, noise)
    except SceneError as error:
        raise UsageError(str(error)) from None
