"""Shared test set-up: headless rendering through EGL, and a factory for robots in tile scenes."""

import os
from collections.abc import Iterator

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco
import numpy as np
import pytest

from scenes.arena import WallSegment, build_arena, compile_arena
from skills.base.mobile_base import MobileBase, make_mobile_base


def make_base(
    cols: int = 3,
    rows: int = 3,
    tile: tuple[int, int] = (1, 1),
    heading_deg: float = 0.0,
    turn_step_deg: float = 45.0,
    outer_walls: bool = False,
    interior_walls: tuple[WallSegment, ...] = (),
    obstacles: tuple[tuple[tuple[float, float, float], tuple[float, float, float]], ...] = (),
    trajectory: list[np.ndarray] | None = None,
) -> MobileBase:
    """Builds an arena with the robot on ``tile`` and returns its skill stack.

    Args:
        cols: Arena columns.
        rows: Arena rows.
        tile: Start tile of the robot.
        heading_deg: Start heading, in degrees.
        turn_step_deg: Turn step of the actions, in degrees.
        outer_walls: Whether the arena has walls around it.
        interior_walls: Wall segments on tile edges inside the arena.
        obstacles: Static boxes as ``(centre, half_sizes)`` in metres, added to the arena.
        trajectory: If given, receives ``concatenate(qpos, qvel)`` at every control period.
    """
    arena = build_arena(cols, rows, tile, heading_deg, outer_walls, interior_walls)
    for centre, half_sizes in obstacles:
        arena.worldbody.add("geom", type="box", pos=centre, size=half_sizes)
    model, data = compile_arena(arena)

    def record(observed: mujoco.MjData) -> None:
        trajectory.append(np.concatenate([observed.qpos, observed.qvel]))

    observer = record if trajectory is not None else None
    return make_mobile_base(model, data, tile, heading_deg, turn_step_deg, observer=observer)


@pytest.fixture
def inspect_unstaged() -> Iterator[None]:
    """As if inspect had no MuJoCo scene: every world has one now, and the refusal of a
    world without one must stay tested. The registry's order is restored afterwards."""
    from scenes.registry import STAGES

    saved = dict(STAGES)
    del STAGES["inspect"]
    yield
    STAGES.clear()
    STAGES.update(saved)


def staged_but_inspect() -> str:
    """The worlds with scenes as :func:`inspect_unstaged` leaves them, comma-separated."""
    from scenes.registry import scene_worlds

    return ", ".join(world for world in scene_worlds() if world != "inspect")
