"""green_box on the MuJoCo backend: random actions cross-checked, wall time, perception error.

Usage: ``MUJOCO_GL=egl python -m benchmarks.green_box_physics [--actions 2000] [--seed 0]
[--max-size 8] [--noise off] [--replay K]``. Draws random instances (2 to ``--max-size``
boxes, 5 colours) and performs uniformly random actions of the world (``NXT``, ``U``, ``G``,
``PP``, ``PS``: legal and illegal mixed) on the physics backend with the robot's sensors
noisy (:mod:`robot_model.noise`; ``--noise off``: ideal sensors), every one cross-checked
by :class:`~scenes.physical_env.PhysicalEnv`, until ``--actions`` physical actions are
done; an instance is replaced after 25 actions, when its green box is held, or at a
mismatch (a failed skill or a skill error counts as one). Prints the number of physical
actions (legal, refused), mismatches, wall and CPU seconds, wall time per physical action
(perception included: median, 90th percentile; of all and of those that changed the
world, as a refused action moves nothing) and the error of the camera's top box of
the faced stack against the simulator's pose (ground truth, read here only): horizontal
position, height of the top, yaw (median and max). ``--replay K``: first, for K actions
that were done (``G`` or ``NXT`` from a random start), the ratio of the action's wall and
CPU time (skills, IK, perception) to a raw ``mj_step`` replay of the same actuator
commands (:func:`benchmarks.physics_runs.replay_ratios`).
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import numpy as np

from benchmarks.physics_runs import replay_line, replay_ratios
from robot_model.home import ROBOT_PREFIX
from scenes.errors import SceneError
from scenes.green_box_scene import BOX_EDGE, box_name
from scenes.green_box_stage import GreenBoxStage
from scenes.physical_env import PhysicalEnv
from skills.errors import SkillError
from worlds.green_box import GreenBox

ACTIONS_PER_INSTANCE = 25
"""Random actions in one instance before the next is drawn."""
PROGRESS_EVERY = 250
"""Physical actions between two printings of the figures so far."""


def top_box_errors(stage: GreenBoxStage) -> tuple[float, float, float] | None:
    """Errors of the camera's top box of the faced stack against the simulator's pose:
    horizontal distance (m), height of the top (m), yaw (rad, modulo a quarter turn)."""
    seen = stage.sight()
    if not seen.regions:
        return None
    top = max(seen.regions, key=lambda item: item.top)
    data = stage.scene.data
    base = data.body(f"{ROBOT_PREFIX}base")
    rotation = base.xmat.reshape(3, 3)
    heading = np.arctan2(rotation[1, 0], rotation[0, 0])
    cos, sin = np.cos(heading), np.sin(heading)
    unturn = np.array([[cos, sin, 0.0], [-sin, cos, 0.0], [0.0, 0.0, 1.0]])
    boxes = [data.body(box_name(i)) for i in range(len(stage.scene.pallets))]
    truths = [(unturn @ (body.xpos - base.xpos), body.xmat.reshape(3, 3)) for body in boxes]
    on_faced = [t for t in truths if np.linalg.norm(t[0][:2] - top.position[:2]) < 0.05]
    position, matrix = max(on_faced, key=lambda t: t[0][2])
    yaw = np.arctan2(matrix[1, 0], matrix[0, 0]) - heading - top.yaw
    return (
        float(np.linalg.norm(position[:2] - top.position[:2])),
        float(abs(position[2] + BOX_EDGE / 2 - top.top)),
        float(abs((yaw + np.pi / 4) % (np.pi / 2) - np.pi / 4)),
    )


def print_figures(
    seconds: list[float], moved: list[float], errors: list[tuple[float, float, float]]
) -> None:
    """Print the wall time per physical action (all, and those that changed the world)
    and the top box's errors (position, top, yaw: median and max); a figure with nothing to
    count is left out."""
    for name, values in (("physical action", seconds), ("action that changed the world", moved)):
        if not values:
            continue
        ordered = sorted(values)
        print(
            f"wall per {name}: median {statistics.median(ordered):.3f} s, "
            f"p90 {ordered[int(0.9 * len(ordered))]:.3f} s, max {ordered[-1]:.3f} s"
        )
    for index, (name, unit) in enumerate((("position", "m"), ("top", "m"), ("yaw", "rad"))):
        if not errors:
            break
        values = [e[index] for e in errors]
        print(
            f"top box {name} error: median {statistics.median(values):.4f} {unit}, "
            f"max {max(values):.4f} {unit} ({len(errors)} sightings)",
            flush=True,
        )


def replay_ratio(count: int, max_size: int, rng: np.random.Generator) -> None:
    """Print the ratios of done actions' wall and CPU time to a raw ``mj_step`` replay."""

    def draw() -> tuple[GreenBox, str]:
        instance = GreenBox.random(rng, int(rng.integers(2, max_size + 1)))
        return instance, ("G", "NXT")[int(rng.integers(2))]

    stage = GreenBoxStage()
    ratios = replay_ratios(stage, draw, count)
    stage.close()
    print(replay_line(ratios, "done actions"), flush=True)


def main() -> None:
    """Run and print the figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--actions", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--max-size", type=int, default=8)
    parser.add_argument("--noise", choices=("on", "off"), default="on")
    parser.add_argument("--replay", type=int, default=0)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    if args.replay:
        replay_ratio(args.replay, args.max_size, rng)
    noise = np.random.default_rng(args.seed + 1) if args.noise == "on" else None
    env = PhysicalEnv(GreenBoxStage(), noise)
    seconds: list[float] = []
    moved: list[float] = []
    refused = mismatches = 0
    errors: list[tuple[float, float, float]] = []
    began, cpu = time.perf_counter(), time.process_time()
    while len(seconds) < args.actions:
        world = GreenBox.random(rng, int(rng.integers(2, args.max_size + 1)))
        try:
            env.reset(world)
        except (SceneError, SkillError) as error:
            mismatches += 1
            print(f"mismatch at the reset of {world.to_json()}: {error}", flush=True)
            continue
        for _ in range(ACTIONS_PER_INSTANCE):
            action = world.actions[int(rng.integers(len(world.actions)))]
            start = time.perf_counter()
            try:
                outcome = env.act(action.name)
            except (SceneError, SkillError) as error:
                mismatches += 1
                print(f"mismatch in {world.to_json()}, {action.name}: {error}", flush=True)
                break
            if action.kind == "physical":
                seconds.append(time.perf_counter() - start)
                refused += not outcome.changed
                if outcome.changed:
                    moved.append(seconds[-1])
                measured = top_box_errors(env.stage)
                if measured is not None:
                    errors.append(measured)
            if outcome.complete or len(seconds) >= args.actions:
                break
            if len(seconds) % PROGRESS_EVERY == 0 and action.kind == "physical":
                print(f"  {len(seconds)} physical actions, {mismatches} mismatches", flush=True)
                print_figures(seconds, moved, errors)
    wall, cpu = time.perf_counter() - began, time.process_time() - cpu
    env.close()
    print(
        f"{len(seconds)} physical actions ({len(moved)} changed the world, "
        f"{refused} did not), {mismatches} mismatches (noise {args.noise}), {wall:.0f} s "
        f"wall, {cpu:.0f} s CPU, load average {os.getloadavg()[0]:.1f} at the end"
    )
    print_figures(seconds, moved, errors)


if __name__ == "__main__":
    main()
