"""No drift: the base's pose error over many random actions with sensor noise on.

Usage: ``MUJOCO_GL=egl python -m benchmarks.drift [--worlds W,...] [--actions N]
[--seed S] [--perceive] [--noise off] [--progress K] [--json]``.

For every world with a MuJoCo scene (or ``--worlds``) it draws a random instance and
performs ``--actions`` random physical actions of the world, one after the other in one
episode, with the robot's sensors noisy (:mod:`robot_model.noise`). After every action
it measures (from the simulation state, which the robot never reads) how far the base
stands from the nearest tile centre and how far its heading is from the nearest
45-degree heading: the robot believes itself on a tile centre on the grid after every
action, so these bound its real pose error from below, and an error past half a tile
would put it on another tile. ``--perceive`` runs every action through the physics env
with the cross-check against the symbolic model (slower), and counts mismatches; without
it the stage's skills run alone. Prints the error distribution (median, 99th percentile,
max) per world; ``--progress K`` also prints the figures so far every K actions (a long
run's log then tells how far it got).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Any

import numpy as np
from tqdm import tqdm

from robot_model.noise import sensing
from scenes.errors import SceneError
from scenes.faults import base_pose_error
from scenes.registry import make_env, scene_worlds
from skills.result import SkillStatus
from worlds.registry import get_world

#: Room size of the random instances (``World.random``'s size argument).
SIZE = 6


def drift_run(
    world: str, actions: int, seed: int, perceive: bool, noise: bool, progress: int = 0
) -> dict[str, Any]:
    """Perform ``actions`` random actions in a random instance of ``world``; every
    ``progress`` actions (0: never) print the figures so far."""
    rng = np.random.default_rng(seed)
    cls = get_world(world)
    instance = cls.random(rng, SIZE)
    names = [a.name for a in instance.actions if a.kind == "physical"]
    env = make_env(world, np.random.default_rng(seed + 1) if noise else None)
    env.reset(instance)
    scene = env.stage.scene
    positions, headings, mismatches, stopped = [], [], [], None
    began = time.perf_counter()
    for index in tqdm(range(actions), desc=f"drift {world}", file=sys.stderr, leave=False):
        action = names[int(rng.integers(len(names)))]
        try:
            if perceive:
                env.act(action)
            else:
                with sensing(env.noise):
                    result = env.stage.act(action)
                if result.status is SkillStatus.FAILED:
                    stopped = f"action {index} {action} failed: {result.reason}"
                    break
        except SceneError as error:
            mismatches.append(f"action {index}: {error}")
            if progress:
                print(f"{world} mismatch {mismatches[-1]}", flush=True)
            env.reset(instance)  # start afresh: the robot was put down again
        position, heading = base_pose_error(scene.model, scene.data)
        positions.append(position)
        headings.append(heading)
        if progress and len(positions) % progress == 0:
            print(
                f"{world} after {len(positions)} actions: mismatches {len(mismatches)}, "
                f"position error {_distribution(positions)} m, "
                f"heading error {_distribution(headings)} deg, "
                f"{time.perf_counter() - began:.0f} s wall",
                flush=True,
            )
    env.close()
    wall = time.perf_counter() - began
    return {
        "world": world,
        "actions": len(positions),
        "perceived": perceive,
        "noise": noise,
        "mismatches": len(mismatches),
        "first_mismatches": mismatches[:3],
        "stopped": stopped,
        "position_error_m": _distribution(positions),
        "heading_error_deg": _distribution(headings),
        "sim_seconds": round(float(scene.data.time), 1),
        "wall_seconds": round(wall, 1),
    }


def _distribution(values: list[float]) -> dict[str, float]:
    if not values:
        return {}
    array = np.array(values)
    return {
        "median": round(float(np.median(array)), 4),
        "p99": round(float(np.percentile(array, 99)), 4),
        "max": round(float(array.max()), 4),
    }


def main(argv: list[str] | None = None) -> int:
    """Run and print the figures; exit 1 on a mismatch or a failed skill."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--worlds", help="comma-separated worlds (default: every scene)")
    parser.add_argument("--actions", type=int, default=10_000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--perceive", action="store_true", help="cross-check every action")
    parser.add_argument("--noise", choices=("on", "off"), default="on")
    parser.add_argument("--progress", type=int, default=0, help="print figures every K actions")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    worlds = args.worlds.split(",") if args.worlds else scene_worlds()
    rows = [
        drift_run(w, args.actions, args.seed, args.perceive, args.noise == "on", args.progress)
        for w in worlds
    ]
    if args.json:
        print(json.dumps(rows, indent=2))
    for row in rows if not args.json else ():
        position, heading = row["position_error_m"], row["heading_error_deg"]
        print(
            f"{row['world']}: {row['actions']} actions ({row['sim_seconds']:.0f} s simulated, "
            f"{row['wall_seconds']:.0f} s wall), mismatches {row['mismatches']}; position "
            f"error median {position['median']:.4f} m, p99 {position['p99']:.4f} m, max "
            f"{position['max']:.4f} m; heading error median {heading['median']:.3f} deg, "
            f"p99 {heading['p99']:.3f} deg, max {heading['max']:.3f} deg"
            + (f"; stopped: {row['stopped']}" if row["stopped"] else "")
        )
    return 0 if all(not r["mismatches"] and not r["stopped"] for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
