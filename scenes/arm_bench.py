"""Wall-clock benchmark of the arm skills against raw physics stepping of the same steps.

For every skill, each repeat builds its workbench scene, runs the skill's prerequisites (the
grasp before a put, for instance) untimed, snapshots the state, and times the skill through the
skill runner while recording the actuator commands of every control period. The raw baseline
restores the snapshot and replays those commands with one ``mj_step`` call per control period
(scene mechanisms and the GraspAssist are not replayed: the baseline is the bare physics of
the same number of steps). One warm-up run per skill is not counted.
"""

import time
from collections.abc import Callable, Sequence

import mujoco
import numpy as np

from scenes.fixtures import LidBoxSpec
from scenes.ink_board import (
    ERASER_GRIP_DEPTH,
    ERASER_HALF_SIZE,
    ERASER_TOOL_LENGTH,
    MARKER_GRIP_DEPTH,
    MARKER_HALF_WIDTH,
    MARKER_TOOL_LENGTH,
    BoardSpec,
)
from scenes.skill_bench import median_row
from scenes.workbench import TABLE_HEIGHT, FreeObject, Workbench, block, make_workbench
from skills.arm.arms import Arms
from skills.arm.bimanual import lift_box, put_box
from skills.arm.grasp import grasp
from skills.arm.lid import close_lid, open_lid
from skills.arm.press import press
from skills.arm.put import put
from skills.arm.result import ArmResult
from skills.arm.write import BoardCell, erase, write
from skills.errors import SkillParameterError

_BLOCK = (0.35, -0.18)
_BOX = FreeObject("box", (0.06, 0.1, 0.05), (0.37, 0.0, TABLE_HEIGHT + 0.05), 0.0, 0.3)
_LID_BOX = LidBoxSpec((0.40, -0.15, TABLE_HEIGHT))
_BUTTON = (0.36, 0.15, TABLE_HEIGHT + 0.03)
_BOARD = BoardSpec(columns=3, rows=2)
_CELL = BoardCell(_BOARD.cell_centre(1, 0), _BOARD.cell_width / 2, _BOARD.cell_height / 2)


def _table() -> Workbench:
    return make_workbench((block("block", *_BLOCK),))


def _board() -> Workbench:
    workbench = make_workbench(table=False, board=_BOARD)
    workbench.hold_tool("marker", "right", MARKER_GRIP_DEPTH, MARKER_HALF_WIDTH)
    workbench.hold_tool("eraser", "left", ERASER_GRIP_DEPTH, ERASER_HALF_SIZE[1])
    return workbench


def _grasp(arms: Arms) -> ArmResult:
    return grasp(arms, "right", np.array([*_BLOCK, TABLE_HEIGHT + 0.02]), np.pi / 2, 0.02, 0.02)


def _put(arms: Arms) -> ArmResult:
    return put(arms, "right", np.array([0.37, -0.1, TABLE_HEIGHT + 0.02]), 2.0)


def _lift(arms: Arms) -> ArmResult:
    return lift_box(arms, np.array(_BOX.position), 0.0, _BOX.half_size)


def _write(arms: Arms) -> ArmResult:
    return write(arms, "right", _CELL, "0", MARKER_TOOL_LENGTH)


BENCHMARKS: tuple[tuple[str, Callable[[], Workbench], tuple, Callable[[Arms], ArmResult]], ...] = (
    ("grasp", _table, (), _grasp),
    ("put", _table, (_grasp,), _put),
    ("lift", lambda: make_workbench((_BOX,)), (), _lift),
    (
        "put_box",
        lambda: make_workbench((_BOX,)),
        (_lift,),
        lambda arms: put_box(arms, np.array(_BOX.position) + np.array([0.0, 0.02, 0.0]), 0.0),
    ),
    ("write", _board, (), _write),
    ("erase", _board, (), lambda arms: erase(arms, "left", _CELL, ERASER_TOOL_LENGTH)),
    (
        "press",
        lambda: make_workbench(button=_BUTTON),
        (),
        lambda arms: press(arms, "left", np.array(_BUTTON), 0.007),
    ),
    (
        "open",
        lambda: make_workbench(lid_box=_LID_BOX),
        (),
        lambda arms: open_lid(arms, "right", _LID_BOX.hinge, _LID_BOX.lip_edge, 1.2),
    ),
    (
        "close",
        lambda: make_workbench(lid_box=_LID_BOX),
        (lambda arms: open_lid(arms, "right", _LID_BOX.hinge, _LID_BOX.lip_edge, 1.2),),
        lambda arms: close_lid(arms, "right", _LID_BOX.hinge, _LID_BOX.lip_edge, 1.2),
    ),
)
"""Name, scene builder, untimed prerequisites and timed skill of each benchmark."""


def _time_once(
    build: Callable[[], Workbench], before: tuple, skill: Callable[[Arms], ArmResult]
) -> tuple[float, float, float]:
    workbench = build()
    arms = workbench.arms
    for step in before:
        if not step(arms).done:
            raise SkillParameterError("a benchmark prerequisite did not finish")
    snapshot = mujoco.MjData(workbench.model)
    mujoco.mj_copyData(snapshot, workbench.model, workbench.data)
    commands: list[np.ndarray] = []
    arms.runner.observer = lambda data: commands.append(data.ctrl.copy())
    begin = time.perf_counter()
    result = skill(arms)
    skill_wall = time.perf_counter() - begin
    if not result.done:
        raise SkillParameterError(f"benchmarked skill did not finish: {result.result.reason}")
    control_steps = arms.runner.control_steps
    begin = time.perf_counter()
    for command in commands:
        snapshot.ctrl[:] = command
        mujoco.mj_step(workbench.model, snapshot, nstep=control_steps)
    raw_wall = time.perf_counter() - begin
    return result.result.sim_seconds, skill_wall, skill_wall / raw_wall


def bench_arm_skills(repeats: int = 3, skills: Sequence[str] | None = None) -> list[dict]:
    """Times each arm skill and the raw physics of the same number of steps.

    Args:
        repeats: Number of timed runs per skill, at least 1.
        skills: Names of the skills to time (default: every one of ``BENCHMARKS``).

    Returns:
        One dict per skill with keys ``skill`` (name), ``sim_seconds`` (simulated duration),
        ``wall_seconds`` (wall time of the whole skill, IK planning included) and ``overhead``
        (skill wall time over raw ``mj_step`` wall time), each a median over the repeats.

    Raises:
        SkillParameterError: If ``repeats`` is smaller than 1, a skill is unknown, or a skill
            does not finish.
    """
    if repeats < 1:
        raise SkillParameterError(f"repeats must be at least 1, got {repeats}")
    names = [name for name, *_ in BENCHMARKS]
    unknown = sorted(set(skills or ()) - set(names))
    if unknown:
        raise SkillParameterError(f"unknown skills {unknown}, expected some of {names}")
    rows = []
    for name, build, before, skill in BENCHMARKS:
        if skills is not None and name not in skills:
            continue
        _time_once(build, before, skill)
        runs = [_time_once(build, before, skill) for _ in range(repeats)]
        rows.append(median_row(name, runs))
    return rows
