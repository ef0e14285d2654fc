"""Filming a policy on the MuJoCo backend: an MP4 with the descriptor, action,
sub-policy and energy on each frame.

The policy runs on the physics backend (every action by the robot's skills, every
descriptor from its perception, checked against the symbolic model). The stage's video
camera films it: the scene camera that frames the work (the table of name tags, the board
of binary_add), else a camera following the robot. The captions come from the same run
on the symbolic model, which the cross-check holds equal to the physical one.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from deictic.backends import make_env
from learner.errors import LearnerError
from learner.executor import Execution, execute
from learner.policy import Policy, policy_column
from scenes.filming import FilmingEnv
from worlds.base import World
from worlds.env import SymbolicEnv

#: The battery the robot starts with, in energy units (seed 1.1.6).
ENERGY = 100.0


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


def film_key(world: str) -> str:
    """The name of a film of ``world``: the key of its sensor noise's seed
    (:func:`deictic.jobs.noise_generator`), so ``deictic render`` and ``deictic reproduce``
    draw the same noise."""
    return f"film {world}"


def film(
    policy: Policy,
    instance: World[Any],
    out: Path,
    size: tuple[int, int] = (640, 480),
    noise: np.random.Generator | None = None,
    shadows: bool = True,
) -> tuple[Execution, int]:
    """Film ``policy`` on ``instance`` on the MuJoCo backend into ``out``.

    ``noise`` is the generator of the robot's sensor noise (``None``: ideal sensors);
    ``shadows`` whether the frames have shadows.

    Returns:
        The execution record and the number of frames written.

    Raises:
        UsageError: If the world has no MuJoCo scene.
        RenderFailedError: If a skill fails or perception disagrees with the model.
    """
    from scenes.errors import SceneError

    env = make_env("mujoco", instance.name, noise)
    try:
        env.check(instance)
    except SceneError as error:
        raise RenderFailedError(str(error)) from None
    captions = labels(policy, instance)
    with tqdm(total=len(captions), desc=f"render {instance.name}", file=sys.stderr) as bar:
        filming = FilmingEnv(env, captions, out, size, bar, shadows)
        try:
            run = execute(policy, filming, instance)
            final = "task complete (Q)" if run.solved else f"stopped: {run.reason}"
            filming.hold([final, f"energy left {ENERGY - run.cost:.0f}"])
        except SceneError as error:
            raise RenderFailedError(str(error)) from None
        finally:
            filming.close()
    return run, filming.writer.frames
