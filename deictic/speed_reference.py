"""The machine's speed reference: the wall time of a raw MuJoCo step of the robot.

Wall times of the same run on two machines of one kind (or on one machine on two days)
have differed by a factor of two to four here, more than most changes to the code. A run
that reports the raw step of a fixed scene beside its own times can be compared with a
run elsewhere by their ratio: the raw step runs no code of this project.
"""

from __future__ import annotations

import statistics
import time

import mujoco

REFERENCE_BATCHES = 5
"""Batches of steps timed; the reference is their median."""
REFERENCE_STEPS = 400
"""Physics steps per batch (two_rooms' 2 ms timestep: 0.8 s simulated)."""


def raw_step_microseconds(batches: int = REFERENCE_BATCHES, steps: int = REFERENCE_STEPS) -> float:
    """Return the wall time of one ``mj_step`` of two_rooms' default scene, microseconds.

    The robot stands at rest at its start, its actuators idle; the median over
    ``batches`` batches of ``steps`` steps after as many to settle.

    Args:
        batches: Batches timed, at least 1.
        steps: Steps per batch, at least 1.

    Raises:
        ValueError: If ``batches`` or ``steps`` is below 1.
    """
    if batches < 1 or steps < 1:
        raise ValueError(f"batches and steps must be at least 1, got {batches} and {steps}")
    from scenes.two_rooms import compile_scene
    from worlds.two_rooms import TwoRooms

    scene = compile_scene(TwoRooms.default())
    model, data = scene.model, scene.data
    mujoco.mj_step(model, data, nstep=steps)
    times = []
    for _ in range(batches):
        began = time.perf_counter()
        mujoco.mj_step(model, data, nstep=steps)
        times.append((time.perf_counter() - began) / steps * 1e6)
    return round(statistics.median(times), 2)
