"""Gymnasium environments of the worlds that have a MuJoCo scene.

``import scenes`` registers ``deictic/<Name>-MuJoCo-v0`` for every world of
:data:`scenes.registry.STAGES` (:func:`scenes.registry.register_gym_envs`; the entry
point is a string, so nothing heavy is imported until ``gymnasium.make``).
Observations, rewards and ``info`` are those of :class:`worlds.gym_env.DeicticEnv`;
``render_mode="rgb_array"`` returns frames of a
camera following the robot.
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from scenes.registry import make_env
from worlds.env import Env
from worlds.gym_env import DeicticEnv

#: Frame size of ``rgb_array`` renders, pixels.
FRAME_SIZE = (320, 240)


class MuJoCoDeicticEnv(DeicticEnv):
    """A world on the MuJoCo backend as a Gymnasium environment.

    Args:
        world: Registry name of a world with a scene.
        variant: Its action-set variant (default: the first).
        size: Size of the random instance drawn at each reset (``None``: the first
            training example).
        render_mode: ``"rgb_array"``, ``"ansi"`` or ``None``.
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array", "ansi"], "render_fps": 4}
    _camera: Any = None
    """The ``rgb_array`` camera, made at the first render."""

    def make_backend(self) -> Env:
        """Return the physics backend."""
        return make_env(self.world_class.name)

    def render(self) -> np.ndarray | str | None:
        """Return an RGB frame (``rgb_array``) or the propositional state (``ansi``)."""
        if self.render_mode != "rgb_array":
            return super().render()
        from robot_model.home import ROBOT_PREFIX
        from scenes.video import FollowCamera, render_model

        scene = self.backend.stage.scene
        if self._camera is None or self._camera.model is not render_model(scene):
            if self._camera is not None:
                self._camera.close()
            self._camera = FollowCamera(
                render_model(scene),
                ROBOT_PREFIX + "base",
                *FRAME_SIZE,
                see_through=self.backend.stage.see_through,
            )
            self._camera.view = getattr(scene, "render_data", None)
        return self._camera.render(scene.data)

    def close(self) -> None:
        """Free the renderers."""
        if self._camera is not None:
            self._camera.close()
            self._camera = None
        self.backend.close()
