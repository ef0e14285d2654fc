"""Agreement with noise on: random actions on every staged world, every one cross-checked.

Usage: ``MUJOCO_GL=egl python -m benchmarks.noisy_agreement [--worlds W,...]
[--actions N] [--episode-actions K] [--max-size M] [--seed S] [--noise off]``.

For every world with a MuJoCo scene (or ``--worlds``) it draws instances from the
world's held-out set (:func:`learner.held_out_sets.held_out`, each variant in turn;
those the scene takes, and with ``--max-size`` those of at most that
:meth:`~worlds.base.World.size`), and performs ``--actions`` random actions (physical
and focus) in episodes of ``--episode-actions``, through the physics env with the
robot's sensors noisy (:mod:`robot_model.noise`: base, IMU, range, cameras, RFID, the
arm, head, torso and gripper encoders and the fingertip touch sensors). Every reset and action is
cross-checked against the symbolic model; a mismatch (or a failed skill, or a skill
error) is counted, printed, and the run goes on with a new instance. Prints per world
the actions, the mismatches and the wall time (a world stopped by an unexpected error
is reported and the next one runs), and the wall time per physical action (focus actions
left out), all of them and those that changed the world; exits 1 if any world had a
mismatch.
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np

from benchmarks.physics_runs import TimedEnv, physical_line, random_episodes, wall_line
from learner.held_out_sets import held_out
from scenes.errors import BeyondSceneError
from scenes.registry import scene_worlds
from worlds.base import World
from worlds.registry import get_world


def pool(world: str, seed: int, max_size: int | None = None) -> list[World]:
    """Return the held-out instances of every variant of ``world`` that its scene takes
    (of at most ``max_size``, if given)."""
    cls = get_world(world)
    env = TimedEnv(world)
    chosen = []
    for variant in cls.variants:
        for part in held_out(cls, variant, seed=seed):
            for instance in part.instances:
                if max_size is not None and instance.size() > max_size:
                    continue
                try:
                    env.check(instance)
                except BeyondSceneError:
                    continue
                chosen.append(instance)
    env.close()
    return chosen


def agreement(
    world: str, actions: int, episode: int, seed: int, noise: bool, max_size: int | None = None
) -> int:
    """Run and print one world's random actions; return its mismatch count."""
    rng = np.random.default_rng(seed)
    instances = pool(world, seed, max_size)
    env = TimedEnv(world, np.random.default_rng(seed + 1) if noise else None)
    began = time.perf_counter()
    done, mismatches = random_episodes(
        env, lambda: instances[int(rng.integers(len(instances)))], actions, rng, episode
    )
    print(
        f"{world} (noise {'on' if noise else 'off'}): {done} random actions on "
        f"{env.counters.episodes} episodes, {len(mismatches)} mismatches, "
        f"{time.perf_counter() - began:.0f} s wall; {wall_line(env)}; {physical_line(env)}",
        flush=True,
    )
    env.close()
    return len(mismatches)


def main(argv: list[str] | None = None) -> int:
    """Run every world; exit 1 on any mismatch."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--worlds", help="comma-separated worlds (default: every scene)")
    parser.add_argument("--actions", type=int, default=60)
    parser.add_argument("--episode-actions", type=int, default=12)
    parser.add_argument("--max-size", type=int, help="largest instance size drawn")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--noise", choices=("on", "off"), default="on")
    args = parser.parse_args(argv)
    worlds = args.worlds.split(",") if args.worlds else scene_worlds()
    failed = False
    for world in worlds:
        try:
            found = agreement(
                world,
                args.actions,
                args.episode_actions,
                args.seed,
                args.noise == "on",
                args.max_size,
            )
        except Exception as error:  # a world's crash is reported, the rest run
            print(f"{world}: stopped by {type(error).__name__}: {error}", flush=True)
            found = 1
        failed = failed or bool(found)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
