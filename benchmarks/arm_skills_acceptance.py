"""Acceptance run of the arm skills, with ground truth from the simulator to check results.

Object poses handed to the skills come from one of two sources (``--sources``), and the
figures of each are reported side by side:

* ``truth``: the simulator's poses, converted into the robot's base frame through the true
  base pose (the stand-in for perception);
* ``perception``: the head camera through the one object detector
  (:mod:`perception.objects`: encoders, forward kinematics, IMU levelling, identity by
  colour), the head tilted down to the table and the arms in the looking posture of the
  blocks scene (:func:`scenes.blocks_scene.look_posture`) while it looks, then back where
  they were (so the skills start as in the ``truth`` run; the looks' simulated time is
  reported apart); a box's size comes from the camera too.

The skills themselves only use encoders and touch; placement errors are measured against
the simulator in both runs. Parts:

* ``cycles``: grasp-and-put cycles of a block (right hand) and a name tag (left hand) to
  random reachable poses on the table; every cycle must succeed, placement error <= 5 mm;
* ``tower``: five blocks stacked into a tower, which must stay standing;
* ``boxes``: two-handed lift and put of three box sizes onto a pallet and onto another box;
  all must succeed and the boxes end level;
* ``board``: 0, 1 and carry marks written into 20 cells and read back by the ink recogniser
  through the head camera, then every cell erased and read back blank (the board is a
  fixture at a known place and the tools are gripped at reset: one run, either source);
* ``failures``: closing on nothing, an unreachable target and an object knocked out of the
  hand during a carry, each with its own typed failure.

Run it as ``MUJOCO_GL=egl python -m benchmarks.arm_skills_acceptance`` (``--help``
for the sizes); it prints a JSON summary.
"""

import argparse
import dataclasses
import json
import time

import mujoco
import numpy as np

from perception.camera import CameraRenderer
from perception.ink import InkReader
from perception.levelled_camera import LevelledCamera
from perception.objects import ColourLegend, ObjectDetector, WorkRegion, spread_colours
from scenes.blocks_scene import HEAD_TILT, look_posture
from scenes.ink_board import (
    ERASER_GRIP_DEPTH,
    ERASER_HALF_SIZE,
    ERASER_TOOL_LENGTH,
    MARKER_GRIP_DEPTH,
    MARKER_HALF_WIDTH,
    MARKER_TOOL_LENGTH,
    BoardSpec,
)
from scenes.workbench import (
    ROBOT_PREFIX,
    TABLE_HALF_WIDTH,
    TABLE_HEIGHT,
    TABLE_X,
    FreeObject,
    Workbench,
    block,
    make_workbench,
    tag,
)
from skills.arm.bimanual import lift_box, put_box
from skills.arm.grasp import grasp
from skills.arm.park import park
from skills.arm.put import put
from skills.arm.result import ArmFailure
from skills.arm.write import BoardCell, erase, write

KNOCK: tuple[float, float, float] = (0.0, 0.0, 200.0)
"""Force of the knock on a carried block, in newtons, for 0.15 s (a test disturbance)."""

REACH_X: tuple[float, float] = (0.31, 0.38)
"""Range of random target x on the table, base frame, metres (all yaws reachable there)."""

REACH_Y: tuple[float, float] = (0.10, 0.32)
"""Range of random target |y| on the table on each hand's side, base frame, metres."""


def _base_pose(workbench: Workbench) -> tuple[np.ndarray, np.ndarray]:
    body = workbench.data.body(ROBOT_PREFIX.rstrip("/") + "/")
    return np.array(body.xpos), np.array(body.xmat).reshape(3, 3)


def _in_base(workbench: Workbench, name: str) -> tuple[np.ndarray, float]:
    """The object's centre and yaw in the current base frame (perception stand-in)."""
    origin, rotation = _base_pose(workbench)
    body = workbench.data.body(name)
    position = rotation.T @ (np.array(body.xpos) - origin)
    object_rotation = rotation.T @ np.array(body.xmat).reshape(3, 3)
    return position, float(np.arctan2(object_rotation[1, 0], object_rotation[0, 0]))


SOURCES = ("truth", "perception")
"""Where the object poses handed to the skills come from."""

HEAD_STEPS = 1000
"""Most physics steps waited for the head to tilt down to the table, after the park."""
HEAD_SETTLED = 0.005
"""Head tilt error at which the head counts as settled, radians."""

BLOCK_RGB = (0.8, 0.3, 0.2)
"""Colour of the cycles' block and of the box under a box, the workbench default."""
TAG_RGB = (0.9, 0.9, 0.3)
"""Colour of a name tag, the workbench default."""
BOX_RGB = (0.2, 0.6, 0.2)
"""Colour of the two-handed box."""


class Locator:
    """Object poses in the base frame from the simulator or from the head camera.

    Args:
        workbench: The scene.
        source: One of :data:`SOURCES`.
        colours: Object name -> printed colour (perception's legend).
    """

    def __init__(
        self, workbench: Workbench, source: str, colours: dict[str, tuple[float, float, float]]
    ) -> None:
        if source not in SOURCES:
            raise ValueError(f"unknown source {source!r}; sources: {', '.join(SOURCES)}")
        self.workbench = workbench
        self.source = source
        self.detector: ObjectDetector | None = None
        if source == "perception":
            camera = LevelledCamera(workbench.model, ROBOT_PREFIX, "head_rgbd", 320, 240)
            region = WorkRegion(TABLE_HEIGHT, TABLE_X, (-TABLE_HALF_WIDTH, TABLE_HALF_WIDTH))
            self.detector = ObjectDetector(camera, ColourLegend(colours), region)
        self.look_seconds: list[float] = []
        """Simulated seconds of each look: the arms to the looking posture and back."""

    def locate(self, name: str) -> tuple[np.ndarray, float, np.ndarray | None]:
        """The object's centre (3,), yaw (rad) and, from the camera, half size (3,) (m).

        Raises:
            RuntimeError: If the camera does not see the object.
        """
        if self.detector is None:
            return (*_in_base(self.workbench, name), None)
        model, data = self.workbench.model, self.workbench.data
        data.ctrl[model.actuator(f"{ROBOT_PREFIX}head_tilt").id] = HEAD_TILT
        arms = self.workbench.arms
        posture = arms.reference
        seconds = park(arms, posture=look_posture()).result.sim_seconds
        tilt = data.sensor(f"{ROBOT_PREFIX}head_tilt_encoder")
        for _ in range(HEAD_STEPS):  # the head tilts down to the table while the arms park
            if abs(float(tilt.data[0]) - HEAD_TILT) < HEAD_SETTLED:
                break
            mujoco.mj_step(model, data)
        seen = {item.name: item for item in self.detector.detect(data)}
        seconds += park(arms, posture=posture).result.sim_seconds  # back where it was
        self.look_seconds.append(seconds)
        if name not in seen:
            raise RuntimeError(f"the head camera does not see {name!r}")
        return seen[name].position, seen[name].yaw, seen[name].half_size

    def close(self) -> None:
        """Free the camera's rendering context."""
        if self.detector is not None:
            self.detector.close()


def _to_world(workbench: Workbench, point: np.ndarray) -> np.ndarray:
    origin, rotation = _base_pose(workbench)
    return origin + rotation @ point


def _closing_yaw_of(name: str, yaw: float) -> float:
    """Blocks are cubes (any face pair); tags close across their narrow local x axis."""
    if name.startswith("block"):
        return min((yaw + k * np.pi / 2 for k in range(-4, 5)), key=lambda a: abs(np.cos(a)))
    return yaw


def cycles(count: int, seed: int, source: str) -> dict:
    """Grasp-and-put cycles to random poses; returns successes, errors and times."""
    rng = np.random.default_rng(seed)
    workbench = make_workbench((block("block", 0.35, -0.2), tag("tag", 0.35, 0.2)))
    arms = workbench.arms
    locator = Locator(workbench, source, {"block": BLOCK_RGB, "tag": TAG_RGB})
    items = (("block", "right", 0.02, 0.02, -1.0), ("tag", "left", 0.015, 0.01, 1.0))
    successes, errors, sim_seconds, wall_seconds, failures = 0, [], [], [], []
    for index in range(count):
        name, side, half_width, half_height, sign = items[index % 2]
        position, yaw, _ = locator.locate(name)
        target = np.array(
            [rng.uniform(*REACH_X), sign * rng.uniform(*REACH_Y), TABLE_HEIGHT + half_height]
        )
        target_yaw = rng.uniform(0.0, np.pi)
        begin = time.perf_counter()
        picked = grasp(arms, side, position, _closing_yaw_of(name, yaw), half_width, half_height)
        placed = put(arms, side, target, target_yaw) if picked.done else picked
        wall_seconds.append(time.perf_counter() - begin)
        sim_seconds.append(picked.result.sim_seconds + placed.result.sim_seconds)
        world_target = _to_world(workbench, target)
        error = float(np.linalg.norm(workbench.data.body(name).xpos[:2] - world_target[:2]))
        if picked.done and placed.done and error <= 0.005:
            successes += 1
        else:
            failures.append(
                {
                    "cycle": index,
                    "grasp": picked.result.reason,
                    "put": placed.result.reason,
                    "error_m": error,
                }
            )
        errors.append(error)
        if not placed.done:
            break
    locator.close()
    return {
        "cycles": count,
        "successes": successes,
        "max_placement_error_mm": 1000 * max(errors),
        "median_sim_seconds": float(np.median(sim_seconds)),
        "median_wall_seconds": float(np.median(wall_seconds)),
        "median_look_sim_seconds": float(np.median(locator.look_seconds or [0.0])),
        "failures": failures,
    }


def tower(height: int, source: str) -> dict:
    """Stacks ``height`` blocks of 3.5 cm, each its own colour, into a tower; returns whether
    it stands."""
    edge = 0.035
    names = [f"block_{k}" for k in range(height)]
    colours = dict(zip(names, spread_colours(height), strict=True))
    starts = [(0.33, -0.32 + 0.06 * k) for k in range(height)]
    workbench = make_workbench(
        tuple(
            dataclasses.replace(block(name, x, y, edge=edge), rgba=(*colours[name], 1.0))
            for name, (x, y) in zip(names, starts, strict=True)
        )
    )
    arms = workbench.arms
    locator = Locator(workbench, source, colours)
    base = np.array([0.42, -0.15])
    results = []
    for level, name in enumerate(names):
        position, yaw, _ = locator.locate(name)
        closing = min((yaw + k * np.pi / 2 for k in range(-4, 5)), key=lambda a: abs(np.sin(a)))
        picked = grasp(arms, "right", position, closing, edge / 2, edge / 2)
        target = np.array([*base, TABLE_HEIGHT + edge / 2 + level * edge])
        placed = put(arms, "right", target, 0.0) if picked.done else picked
        results.append((picked.result.reason, placed.result.reason))
        if not placed.done:
            break
    park(arms, ["right"])
    locator.close()
    mujoco.mj_step(workbench.model, workbench.data, nstep=500)
    top = np.array(workbench.data.body(names[-1]).xpos)
    expected_top = _to_world(workbench, np.array([*base, TABLE_HEIGHT + edge * (height - 0.5)]))
    offsets = [
        float(np.linalg.norm(workbench.data.body(name).xpos[:2] - expected_top[:2]))
        for name in names
    ]
    return {
        "blocks": height,
        "all_placed": all(not reason for pair in results for reason in pair),
        "standing": bool(abs(top[2] - expected_top[2]) < 0.005 and max(offsets) < 0.01),
        "max_block_offset_mm": 1000 * max(offsets),
        "failures": [pair for pair in results if any(pair)],
    }


def _tilt_deg(workbench: Workbench, name: str) -> float:
    return float(np.degrees(np.arccos(min(1.0, workbench.data.body(name).xmat[8]))))


def boxes(source: str) -> list[dict]:
    """Two-handed moves of three box sizes onto a pallet and onto another box."""
    rows = []
    for half_y in (0.06, 0.08, 0.10):
        half = (0.06, half_y, 0.05)
        start = (0.37, 0.12, TABLE_HEIGHT + half[2])
        pallet_top = TABLE_HEIGHT + 0.02
        under = FreeObject(
            "under", (0.06, 0.06, 0.03), (0.37, -0.12, TABLE_HEIGHT + 0.03), 0.0, 1.0
        )
        for support in ("pallet", "box"):
            pallets = (("pallet", (0.37, -0.12, pallet_top), (0.06, 0.06, 0.01)),)
            objects = (FreeObject("box", half, start, 0.0, 0.3, (*BOX_RGB, 1)),)
            if support == "box":
                objects, pallets, top = (*objects, under), (), TABLE_HEIGHT + 0.06
            else:
                top = pallet_top
            workbench = make_workbench(objects, pallets=pallets)
            arms = workbench.arms
            locator = Locator(workbench, source, {"box": BOX_RGB, "under": BLOCK_RGB})
            position, yaw, seen_half = locator.locate("box")
            locator.close()
            lifted = lift_box(arms, position, yaw, half if seen_half is None else seen_half)
            carry_tilt = _tilt_deg(workbench, "box")
            target = np.array([0.37, -0.12, top + half[2]])
            placed = put_box(arms, target, 0.0) if lifted.done else lifted
            mujoco.mj_step(workbench.model, workbench.data, nstep=250)
            error = np.linalg.norm(workbench.data.body("box").xpos - _to_world(workbench, target))
            rows.append(
                {
                    "box_half_size": half,
                    "onto": support,
                    "done": lifted.done and placed.done,
                    "reason": placed.result.reason,
                    "carry_tilt_deg": carry_tilt,
                    "final_tilt_deg": _tilt_deg(workbench, "box"),
                    "placement_error_mm": 1000 * float(error),
                    "support_tilt_deg": _tilt_deg(workbench, "under") if support == "box" else 0,
                }
            )
    return rows


def board() -> dict:
    """Writes 20 cells, reads them; erases them, reads them; returns the accuracies."""
    spec = BoardSpec()
    workbench = make_workbench(table=False, board=spec)
    workbench.hold_tool("marker", "right", MARKER_GRIP_DEPTH, MARKER_HALF_WIDTH)
    workbench.hold_tool("eraser", "left", ERASER_GRIP_DEPTH, ERASER_HALF_SIZE[1])
    arms = workbench.arms
    cells = [(column, row) for row in range(spec.rows) for column in range(spec.columns)]
    symbols = {cell: ("0", "1", "carry")[index % 3] for index, cell in enumerate(cells)}

    def board_cell(column: int, row: int) -> BoardCell:
        return BoardCell(spec.cell_centre(column, row), spec.cell_width / 2, spec.cell_height / 2)

    write_seconds, failures = [], []
    for cell, symbol in symbols.items():
        result = write(arms, "right", board_cell(*cell), symbol, MARKER_TOOL_LENGTH)
        write_seconds.append(result.result.sim_seconds)
        if not result.done:
            failures.append({"write": cell, "reason": result.result.reason})
    park(arms, ["right"])
    renderer = CameraRenderer(workbench.render_model, 640, 480)
    reader = InkReader(renderer, f"{ROBOT_PREFIX}head_rgbd", f"{ROBOT_PREFIX}base", spec.form())
    written = [reading.symbol.value for reading in reader.look(workbench.render_data()).read(cells)]
    for cell in cells:
        result = erase(arms, "left", board_cell(*cell), ERASER_TOOL_LENGTH)
        if not result.done:
            failures.append({"erase": cell, "reason": result.result.reason})
    park(arms, ["left"])
    erased = [reading.symbol.value for reading in reader.look(workbench.render_data()).read(cells)]
    renderer.close()
    return {
        "cells": len(cells),
        "read_correct_after_writing": sum(
            got == symbols[cell] for got, cell in zip(written, cells, strict=True)
        ),
        "read_blank_after_erasing": sum(got == "blank" for got in erased),
        "max_write_sim_seconds": max(write_seconds),
        "failures": failures,
    }


def failures(source: str) -> dict:
    """The three typed failures of the acceptance list."""
    workbench = make_workbench((block("block", 0.35, -0.2),))
    locator = Locator(workbench, source, {"block": BLOCK_RGB})
    arms = workbench.arms
    empty = grasp(arms, "right", np.array([0.33, -0.3, TABLE_HEIGHT + 0.02]), np.pi / 2, 0.02, 0.02)
    arms = workbench.reset()
    far = grasp(arms, "right", np.array([0.9, -0.2, TABLE_HEIGHT + 0.02]), 0.0, 0.02, 0.02)
    arms = workbench.reset()
    position, _, _ = locator.locate("block")
    locator.close()
    arms = workbench.arms
    grasp(arms, "right", position, np.pi / 2, 0.02, 0.02)
    block_id = workbench.model.body("block").id
    periods = []

    def knock(data: mujoco.MjData) -> None:
        periods.append(None)
        data.xfrc_applied[block_id, :3] = KNOCK if 20 <= len(periods) < 35 else 0.0

    arms.runner.observer = knock
    knocked = put(arms, "right", np.array([0.37, -0.1, TABLE_HEIGHT + 0.02]), 2.0)
    arms.runner.observer = None
    return {
        "closing_on_nothing": empty.failure.value if empty.failure else None,
        "unreachable": far.failure.value if far.failure else None,
        "knocked_out": knocked.failure.value if knocked.failure else None,
        "all_distinct_and_expected": (empty.failure, far.failure, knocked.failure)
        == (ArmFailure.NOTHING_GRASPED, ArmFailure.UNREACHABLE, ArmFailure.OBJECT_LOST),
    }


def main() -> None:
    """Parses the sizes, runs the parts and prints the JSON summary."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cycles", type=int, default=100, help="grasp-and-put cycles")
    parser.add_argument("--tower", type=int, default=5, help="blocks in the tower")
    parser.add_argument("--seed", type=int, default=0, help="seed of the random targets")
    parser.add_argument(
        "--parts", default="cycles,tower,boxes,board,failures", help="comma-separated parts"
    )
    parser.add_argument(
        "--sources", default=",".join(SOURCES), help="comma-separated sources of object poses"
    )
    arguments = parser.parse_args()
    parts = arguments.parts.split(",")
    summary: dict = {}
    for source in arguments.sources.split(","):
        if source not in SOURCES:
            parser.error(f"unknown source {source!r}; sources: {', '.join(SOURCES)}")
        runs = {}
        if "cycles" in parts:
            runs["cycles"] = cycles(arguments.cycles, arguments.seed, source)
        if "tower" in parts:
            runs["tower"] = tower(arguments.tower, source)
        if "boxes" in parts:
            runs["boxes"] = boxes(source)
        if "failures" in parts:
            runs["failures"] = failures(source)
        summary[source] = runs
    if "board" in parts:
        summary["board"] = board()
    print(json.dumps(summary, indent=2))


if __name__ == "__main__":
    main()
