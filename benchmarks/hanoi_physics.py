"""hanoi on the MuJoCo backend: random moves cross-checked, held-out instances, wall time,
perception error, and the wall time of a move against a raw ``mj_step`` replay.

Usage: ``MUJOCO_GL=egl python -m benchmarks.hanoi_physics [--actions 2000] [--held-out 4,5]
[--replay K] [--seed 0] [--noise off]``. The robot's sensors are noisy
(:mod:`robot_model.noise`) in the random moves and the held-out runs; ``--noise off``:
ideal sensors. Each part prints its wall and CPU seconds and the load average.

* ``--actions N``: N uniformly random moves (``MLR`` ... ``MFR``, legal and refused
  mixed) on instances of 1 to 5 boxes (a new one every 20 moves or at a failure), each
  cross-checked by :class:`~scenes.physical_env.PhysicalEnv`
  (:func:`benchmarks.physics_runs.random_actions`); prints the mismatches, the wall time
  per move (perception included; of all moves and of those that changed the world, as a
  refused move moves nothing) and, after every move, the error of each box the camera
  sees on the faced pallet against the simulator's pose (ground truth, read here only):
  horizontal centre, top height, yaw (modulo a quarter turn) and measured edge.
* ``--held-out N,...``: the memory-learned policy on physics on an instance of each
  number of boxes listed (the training examples have 3 and 4; an instance of N boxes
  has sizes ``1..N``, and the box sizes do not change the moves).
* ``--replay K``: for K legal moves, the ratio of the move's wall time (skills, IK,
  perception) to a raw ``mj_step`` replay of the same actuator commands.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from collections.abc import Callable

import numpy as np

from benchmarks.physics_runs import (
    TimedEnv,
    held_out,
    random_actions,
    replay_line,
    replay_ratios,
    wall_line,
)
from perception.hanoi import measured_edges
from robot_model.home import ROBOT_PREFIX
from scenes.green_box_scene import box_name
from scenes.hanoi_scene import EDGES, LEGEND
from scenes.hanoi_stage import MAX_BOXES, HanoiStage
from worlds.hanoi import Hanoi

SIZES = (1, MAX_BOXES)
"""Fewest and most boxes of a random instance."""

PROGRESS_EVERY = 50
"""Random moves between two printings of the figures so far."""

BoxErrors = list[tuple[float, float, float, float]]
Errors = list[tuple[float, float, float, float, int, str]]
"""Box errors, each with the number of actions done and the configuration then."""


def faced_errors(stage: HanoiStage) -> BoxErrors:
    """Errors of every box the camera sees on the faced pallet against the simulator:
    horizontal centre (m), top height (m), yaw (rad, modulo a quarter turn), edge (m).

    The colour of a box names its size rank here only, to find its simulated body.
    """
    stack = stage.sight().stack
    data = stage.scene.data
    base = data.body(f"{ROBOT_PREFIX}base")
    heading = float(np.arctan2(base.xmat[3], base.xmat[0]))
    cos, sin = np.cos(heading), np.sin(heading)
    unturn = np.array([[cos, sin, 0.0], [-sin, cos, 0.0], [0.0, 0.0, 1.0]])
    names = list(LEGEND.colours)
    found = []
    for item, edge in zip(stack, measured_edges(stack, stage.perception.deck_top), strict=True):
        rank = names.index(item.name)
        body = data.body(box_name(rank))
        position = unturn @ (body.xpos - base.xpos)
        yaw = np.arctan2(body.xmat[3], body.xmat[0]) - heading - item.yaw
        found.append(
            (
                float(np.linalg.norm(position[:2] - item.position[:2])),
                float(abs(position[2] + EDGES[rank] / 2 - item.top)),
                float(abs((yaw + np.pi / 4) % (np.pi / 2) - np.pi / 4)),
                float(abs(edge - EDGES[rank])),
            )
        )
    return found


def print_moves(env: TimedEnv, errors: Errors) -> None:
    """Print the wall time per move (all, and those that changed the world) and the
    perception errors."""
    print(wall_line(env), flush=True)
    moved = sorted(env.moving)
    if moved:
        print(
            f"{len(moved)} moves changed the world, {len(env.seconds) - len(moved)} did not; "
            f"wall per move that changed it: median {statistics.median(moved):.2f} s, "
            f"p90 {moved[int(0.9 * len(moved))]:.2f} s, max {moved[-1]:.2f} s",
            flush=True,
        )
    for index, name in enumerate(("centre", "top height", "yaw", "edge")):
        values = np.array([e[index] for e in errors])
        if len(values):
            scale, unit = (1.0, "rad") if name == "yaw" else (1000.0, "mm")
            worst = int(values.argmax())
            print(
                f"box {name} error: median {scale * np.median(values):.4g} {unit}, "
                f"max {scale * values.max():.4g} {unit} ({len(values)} boxes seen; the max "
                f"after action {errors[worst][4]}, {errors[worst][5]})",
                flush=True,
            )


def replay_ratio(count: int, rng: np.random.Generator) -> None:
    """Print the median ratio of a legal move's wall time to a raw ``mj_step`` replay."""

    def draw() -> tuple[Hanoi, str]:
        instance = Hanoi.random(rng, int(rng.integers(SIZES[0], SIZES[1] + 1)))
        return instance, instance.actions[int(rng.integers(len(instance.actions)))].name

    stage = HanoiStage()
    ratios = replay_ratios(stage, draw, count)
    stage.close()
    print(replay_line(ratios, "legal moves"), flush=True)


def timed(part: str, run: Callable[[], None]) -> None:
    """Run one part of the benchmark and print its wall and CPU seconds and the load."""
    began, cpu = time.perf_counter(), time.process_time()
    run()
    print(
        f"{part}: {time.perf_counter() - began:.0f} s wall, {time.process_time() - cpu:.0f} s "
        f"CPU, load average {os.getloadavg()[0]:.1f} at the end",
        flush=True,
    )


def main() -> None:
    """Run and print the figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--actions", type=int, default=0)
    parser.add_argument("--held-out", default="", help="numbers of boxes, comma-separated")
    parser.add_argument("--replay", type=int, default=0)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--noise", choices=("on", "off"), default="on")
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    noise = np.random.default_rng(args.seed + 1) if args.noise == "on" else None
    make = lambda: TimedEnv("hanoi", noise)  # noqa: E731 - the benchmarks' env factory
    if args.held_out:
        sizes = [int(boxes) for boxes in args.held_out.split(",")]
        timed(
            "held-out",
            lambda: held_out(Hanoi, None, sizes, rng, make, lambda env: print(wall_line(env))),
        )
    if args.replay:
        timed("replay", lambda: replay_ratio(args.replay, rng))
    if args.actions:
        errors: Errors = []

        def measure(env: TimedEnv) -> None:
            where = str(env.state())
            errors.extend((*error, len(env.seconds), where) for error in faced_errors(env.stage))
            if len(env.seconds) % PROGRESS_EVERY == 0:
                print_moves(env, errors)

        timed(
            "random moves",
            lambda: random_actions(
                Hanoi,
                None,
                args.actions,
                SIZES,
                rng,
                make,
                lambda env: print_moves(env, errors),
                measure=measure,
            ),
        )


if __name__ == "__main__":
    main()
