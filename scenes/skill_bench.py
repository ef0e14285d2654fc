"""Wall-clock benchmark of the base actions against raw physics stepping of the same model."""

import statistics
import time

import mujoco
import numpy as np
from dm_control import mjcf

from scenes.arena import build_arena, compile_arena
from skills.base.mobile_base import make_mobile_base
from skills.errors import SkillParameterError

ARENA_TILES: int = 5
"""Edge of the square open arena the benchmark drives in, in tiles."""

START_TILE: tuple[int, int] = (2, 2)
"""Tile the robot starts every benchmark run on."""

BENCHMARKS: tuple[tuple[str, float, float, str], ...] = (
    ("F", 0.0, 90.0, "F"),
    ("F_diagonal", 45.0, 45.0, "F"),
    ("L_45", 0.0, 45.0, "L"),
    ("R_90", 0.0, 90.0, "R"),
)
"""Name, start heading (degrees), turn step (degrees) and action of each benchmarked skill."""


def _time_once(
    arena: mjcf.RootElement,
    heading_deg: float,
    turn_step_deg: float,
    action: str,
) -> tuple[float, float, float]:
    model, data = compile_arena(arena)
    commands: list[np.ndarray] = []
    base = make_mobile_base(
        model,
        data,
        START_TILE,
        heading_deg,
        turn_step_deg,
        observer=lambda observed: commands.append(observed.ctrl.copy()),
    )
    begin = time.perf_counter()
    result = base.actions.act(action)
    skill_wall = time.perf_counter() - begin
    if not result.done:
        raise SkillParameterError(f"benchmarked skill did not finish: {result.reason}")

    _, raw_data = compile_arena(arena)
    control_steps = base.runner.control_steps
    begin = time.perf_counter()
    for command in commands:
        raw_data.ctrl[:] = command
        mujoco.mj_step(model, raw_data, nstep=control_steps)
    raw_wall = time.perf_counter() - begin
    if not np.array_equal(raw_data.qpos, data.qpos):
        raise SkillParameterError("replaying the recorded commands did not reproduce the skill")
    return result.sim_seconds, skill_wall, skill_wall / raw_wall


def bench_skills(repeats: int = 5) -> list[dict]:
    """Times each base action and the raw physics of the same number of steps.

    Every repeat compiles the scene, runs the action through the skill runner from the home
    pose and records the actuator commands. The raw physics baseline then replays these
    commands on a fresh ``MjData`` of the same model, one ``mj_step`` call per control period,
    and must end in the bit-identical state. One warm-up run per action is not
    counted.

    Args:
        repeats: Number of timed runs per action, at least 1.

    Returns:
        One dict per action with keys ``skill`` (name), ``sim_seconds`` (simulated duration),
        ``wall_seconds`` (wall time of the whole skill) and ``overhead`` (skill wall time over
        raw ``mj_step`` wall time), each a median over the repeats.

    Raises:
        SkillParameterError: If ``repeats`` is smaller than 1, an action does not finish, or
            the replay does not reproduce it.
    """
    if repeats < 1:
        raise SkillParameterError(f"repeats must be at least 1, got {repeats}")
    rows = []
    for name, heading_deg, turn_step_deg, action in BENCHMARKS:
        arena = build_arena(
            ARENA_TILES, ARENA_TILES, START_TILE, robot_heading_deg=heading_deg, outer_walls=False
        )
        _time_once(arena, heading_deg, turn_step_deg, action)
        runs = [_time_once(arena, heading_deg, turn_step_deg, action) for _ in range(repeats)]
        rows.append(median_row(name, runs))
    return rows


def median_row(skill: str, runs: list[tuple[float, float, float]]) -> dict:
    """Returns one benchmark row: the medians of ``(sim s, wall s, overhead)`` over runs.

    Args:
        skill: The skill's name.
        runs: One ``(sim_seconds, wall_seconds, overhead)`` triple per repeated run.

    Returns:
        ``{"skill", "sim_seconds", "wall_seconds", "overhead"}``.
    """
    sim_seconds, wall_seconds, overhead = (
        statistics.median(column) for column in zip(*runs, strict=True)
    )
    return {
        "skill": skill,
        "sim_seconds": sim_seconds,
        "wall_seconds": wall_seconds,
        "overhead": overhead,
    }
