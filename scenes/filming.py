"""Filming a run on the MuJoCo backend: an Env wrapper that writes an MP4 as it acts.

:class:`FilmingEnv` wraps a :class:`~scenes.physical_env.PhysicalEnv`: every control
period of a skill may become a frame (real time at 20 fps), with the caption of the
action being performed drawn on it, from the stage's video camera
(:func:`scenes.video.stage_camera`: the scene camera that frames the work, or one
following the robot). The captions are given by the caller (the app computes them from
the symbolic run, which the cross-check holds equal to the physical one).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tqdm import tqdm

from worlds.base import World
from worlds.env import ForwardingEnv, StepResult

#: Control periods (10 ms of simulated time) between two frames: real time at 20 fps.
PERIODS_PER_FRAME = 5
#: Frames held at the start and at the end of the video.
HOLD_FRAMES = 20


class FilmingEnv(ForwardingEnv):
    """An Env that runs a physical env and films every skill it performs.

    Args:
        env: The physical env (``scenes.physical_env.PhysicalEnv``).
        captions: Overlay lines of each physical action, in order.
        out: The MP4 file.
        size: ``(width, height)`` of the frames.
        progress: Updated once per action.
        shadows: Whether the frames have shadows.
    """

    def __init__(
        self,
        env: Any,
        captions: list[list[str]],
        out: Path,
        size: tuple[int, int],
        progress: tqdm,
        shadows: bool = True,
    ) -> None:
        from scenes.video import Mp4Writer

        super().__init__(env)
        self.captions = captions
        self.size, self.shadows = size, shadows
        self.progress = progress
        self.writer = Mp4Writer(out, *size)
        self.camera: Any = None
        self.caption: list[str] = captions[0] if captions else []
        self._index = self._periods = 0

    def reset(self, instance: World[Any]) -> None:
        """Reset the physical env, take the stage's video camera, hold the first frame."""
        from scenes.video import stage_camera

        self.env.reset(instance)
        if self.camera is not None:
            self.camera.close()
        self.camera = stage_camera(self.env.stage, *self.size, self.shadows)
        self.env.stage.observer = self._observe
        self.hold(self.caption)

    def act(self, action: str) -> StepResult:
        """Perform ``action`` physically while filming it."""
        self.caption = self.captions[min(self._index, len(self.captions) - 1)]
        self._index += 1
        outcome = self.env.act(action)
        self.progress.update(1)
        return outcome

    def hold(self, caption: list[str]) -> None:
        """Write :data:`HOLD_FRAMES` frames of the current scene with ``caption``."""
        from scenes.video import overlay

        frame = overlay(self.camera.render(self.env.stage.scene.data), caption)
        for _ in range(HOLD_FRAMES):
            self.writer.write(frame)

    def _observe(self, data: Any) -> None:
        from scenes.video import overlay

        self._periods += 1
        if self._periods % PERIODS_PER_FRAME == 0:
            self.writer.write(overlay(self.camera.render(data), self.caption))

    def close(self) -> None:
        """Finish the video and free the renderers."""
        self.writer.close()
        if self.camera is not None:
            self.camera.close()
        self.env.close()
