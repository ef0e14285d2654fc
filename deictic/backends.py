"""The Env backends a command can run on: ``symbolic`` and ``mujoco``, and the
OpenGL library MuJoCo renders with.

``mujoco`` imports the physics stack only when asked for (docs/design.md: the learner
imports it only for ``--backend mujoco``). :func:`use_offscreen_gl` checks
``MUJOCO_GL`` before MuJoCo reads it (unset means ``egl``).
"""

from __future__ import annotations

import ctypes.util
import importlib.util
import os

import numpy as np

from learner.errors import UsageError
from worlds.env import Env, SymbolicEnv
from worlds.errors import did_you_mean

BACKENDS = ("symbolic", "mujoco")
"""Backend names, the default first."""

#: ``MUJOCO_GL`` values, the default first, and the shared library each one needs.
GL_LIBRARIES = {"egl": "EGL", "osmesa": "OSMesa", "glfw": "glfw"}


def use_offscreen_gl() -> str:
    """Set ``MUJOCO_GL`` to ``egl`` if unset; return it after checking it can work.

    Raises:
        UsageError: For a value MuJoCo does not know (empty included), a library
            that is not installed, or ``glfw`` without a display.
    """
    value = os.environ.setdefault("MUJOCO_GL", "egl")
    valid = ", ".join(GL_LIBRARIES)
    if value not in GL_LIBRARIES:
        raise UsageError(
            f"MUJOCO_GL {value!r} is not a rendering library; valid: {valid} (unset: egl)"
        )
    if value == "glfw":
        found = importlib.util.find_spec("glfw") is not None and bool(
            os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
        )
    else:
        found = ctypes.util.find_library(GL_LIBRARIES[value]) is not None
    if not found:
        missing = "no display or no glfw" if value == "glfw" else f"no lib{GL_LIBRARIES[value]}"
        raise UsageError(
            f"MUJOCO_GL {value!r} cannot render here ({missing}); valid: {valid} (unset: egl)"
        )
    return value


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
        raise UsageError(
            f"unknown backend {backend!r}; valid: {', '.join(BACKENDS)}"
            f"{did_you_mean(backend, BACKENDS)}"
        )
    require_scene(world)
    use_offscreen_gl()
    from scenes.registry import make_env as make_physical_env

    return make_physical_env(world, noise)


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
