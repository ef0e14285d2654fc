"""Filming a policy on the MuJoCo backend: an MP4 with the descriptor, action,
sub-policy and energy on each frame.

The policy runs on the physics backend (every action by the robot's skills, every
descriptor from its perception, checked against the symbolic model). A camera follows
the robot. The captions come from the same run on the symbolic model, which the
cross-check holds equal to the physical one.
"""

from __future__ import annotations

import sys
from collections.abc import Hashable
from pathlib import Path
from typing import Any

from tqdm import tqdm

from learner.backends import make_env
from learner.errors import LearnerError
from learner.executor import Execution, execute
from learner.policy import Policy, policy_column
from worlds.base import World
from worlds.env import Counters, StepResult, SymbolicEnv

#: The battery the robot starts with, in energy units (seed 1.1.6).
ENERGY = 100.0
#: Control periods (10 ms of simulated time) between two frames: real time at 20 fps.
PERIODS_PER_FRAME = 5
#: Frames held at the start and at the end of the video.
HOLD_FRAMES = 20


class RenderFailedError(LearnerError):
    """The physical run could not be rendered (a skill failed or perception disagreed)."""


def labels(policy: Policy, instance: World[Any]) -> list[list[str]]:
    """The overlay lines of each physical action of ``policy``'s run on ``instance``."""
    run = execute(policy, SymbolicEnv(), instance, trace=True)
    table = instance.descriptor_table
    energy, lines = ENERGY, []
    for cycle in run.trace:
        row = table.rows[cycle.descriptor - 1]
        features = " ".join(
            f"{name}={value}" for name, value in zip(table.features, row, strict=True) if value
        )
        for action in cycle.actions:
            if action in {a.name for a in instance.actions}:
                lines.append(
                    [
                        f"{table.label(cycle.descriptor)}: {features}",
                        f"policy {policy_column(cycle.subpolicy)}, action "
                        f"{' '.join(cycle.actions)}",
                        f"energy left {energy:.0f}",
                    ]
                )
                energy -= instance.action(action).cost
    return lines


class FilmingEnv:
    """An Env that runs a physical env and films every skill it performs.

    Args:
        env: The physical env (``scenes.physical_env.PhysicalEnv``).
        captions: Overlay lines of each physical action, in order.
        out: The MP4 file.
        size: ``(width, height)`` of the frames.
        progress: Updated once per action.
    """

    def __init__(
        self, env: Any, captions: list[list[str]], out: Path, size: tuple[int, int], progress: tqdm
    ) -> None:
        from scenes.video import Mp4Writer

        self.env = env
        self.captions = captions
        self.size = size
        self.progress = progress
        self.writer = Mp4Writer(out, *size)
        self.camera: Any = None
        self.caption: list[str] = captions[0] if captions else []
        self._index = self._periods = 0

    @property
    def counters(self) -> Counters:
        """The physical env's counters."""
        return self.env.counters

    @property
    def world(self) -> World[Any]:
        """The instance being run."""
        return self.env.world

    def reset(self, instance: World[Any]) -> None:
        """Reset the physical env, point the camera at the robot, hold the first frame."""
        from robot_model.home import ROBOT_PREFIX
        from scenes.video import FollowCamera

        self.env.reset(instance)
        scene = self.env.stage.scene
        self.camera = FollowCamera(
            scene.model, ROBOT_PREFIX + "base", *self.size, see_through=self.env.stage.see_through
        )
        self.env.stage.observer = self._observe
        self.hold(self.caption)

    def state(self) -> Hashable:
        """The perceived configuration."""
        return self.env.state()

    def descriptor(self) -> int:
        """The perceived descriptor."""
        return self.env.descriptor()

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


def film(
    policy: Policy, instance: World[Any], out: Path, size: tuple[int, int] = (640, 480)
) -> tuple[Execution, int]:
    """Film ``policy`` on ``instance`` on the MuJoCo backend into ``out``.

    Returns:
        The execution record and the number of frames written.

    Raises:
        UsageError: If the world has no MuJoCo scene.
        RenderFailedError: If a skill fails or perception disagrees with the model.
    """
    from scenes.errors import SceneError

    captions = labels(policy, instance)
    env = make_env("mujoco", instance.name)
    with tqdm(total=len(captions), desc=f"render {instance.name}", file=sys.stderr) as bar:
        filming = FilmingEnv(env, captions, out, size, bar)
        try:
            run = execute(policy, filming, instance)
            final = "task complete (Q)" if run.solved else f"stopped: {run.reason}"
            filming.hold([final, f"energy left {ENERGY - run.cost:.0f}"])
        except SceneError as error:
            raise RenderFailedError(str(error)) from None
        finally:
            filming.close()
    return run, filming.writer.frames
