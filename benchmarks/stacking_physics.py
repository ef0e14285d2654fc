"""Blocks on the MuJoCo backend: random actions, perception errors, learning, held-out runs.

Usage: ``MUJOCO_GL=egl python -m benchmarks.stacking_physics [--actions N] [--seed S]
[--replay K] [--learn] [--held-out K]``.

* Random actions: random instances of 2 to 7 blocks (``Blocks.random``), a new one
  every :data:`EPISODE` actions; each action drawn uniformly from the five (so legal
  and illegal moves mix) runs on the physics backend with the cross-check on. Prints
  the perception mismatches, the wall time per physical action (median, 90th
  percentile; legal and refused apart) and the perceived block poses against the
  simulator's (ground truth, used only here): position and yaw errors, median and
  max, blocks with a visible top and covered blocks apart.
* ``--replay K``: for the first K moves, the ratio of the move's wall time (skills,
  IK and perception) to a raw ``mj_step`` replay of the same actuator commands.
* ``--learn``: learns blocks with each of ``--algos`` (default ``memory,reversing``) on
  both backends; prints wall times and whether policy, physical actions and episodes
  agree.
* ``--held-out K``: runs the memory-learned policy on K random instances of 5 to 7
  blocks on physics, every action cross-checked (needs ``--learn``).
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from benchmarks.physics_runs import replay_line, replay_ratios
from learner.evaluate import random_instances
from learner.executor import execute
from learner.learn import learn
from learner.options import LearnOptions
from scenes.blocks_stage import BlocksStage
from scenes.errors import PerceptionMismatchError, SkillFailedError
from scenes.physical_env import PhysicalEnv
from worlds.blocks import Blocks
from worlds.env import StepResult

EPISODE = 30
"""Random actions on one instance before the next."""
SIZES = (2, 7)
"""Fewest and most blocks of the random instances."""
REPORT_EVERY = 100
"""Random actions between two printed summaries."""


class TimedEnv(PhysicalEnv):
    """A PhysicalEnv on the blocks stage that times every physical action."""

    def __init__(self) -> None:
        super().__init__(BlocksStage())
        self.seconds: dict[bool, list[float]] = {True: [], False: []}
        """Wall seconds of each physical action: moves (True) and refused ones (False)."""
        self.cpu_seconds: dict[bool, list[float]] = {True: [], False: []}
        """This process's CPU seconds of the same actions (the machine is shared)."""

    def act(self, action: str) -> StepResult:
        """Time one action, skills and perception together (physical ones kept)."""
        began, cpu = time.perf_counter(), time.process_time()
        outcome = super().act(action)
        if self.world.action(action).kind == "physical":
            self.seconds[outcome.changed].append(time.perf_counter() - began)
            self.cpu_seconds[outcome.changed].append(time.process_time() - cpu)
        return outcome


def _yaw_error(first: float, second: float) -> float:
    """Yaw difference of square footprints (period a quarter turn), radians."""
    return abs((first - second + np.pi / 4) % (np.pi / 2) - np.pi / 4)


def pose_errors(stage: BlocksStage) -> list[tuple[bool, float, float]]:
    """``(top visible, position error m, yaw error rad)`` of every block last seen."""
    errors = []
    for stack in stage.seen.stacks:
        for item in stack:
            position, rotation = stage.scene.object_pose(item.name)
            yaw = float(np.arctan2(rotation[1, 0], rotation[0, 0]))
            errors.append(
                (
                    item.top_visible,
                    float(np.linalg.norm(item.position - position)),
                    _yaw_error(item.yaw, yaw),
                )
            )
    return errors


def random_actions(count: int, rng: np.random.Generator) -> None:
    """Run ``count`` random actions; print agreement, wall times and pose errors every
    :data:`REPORT_EVERY` actions and at the end."""
    env = TimedEnv()
    failures, errors, done, physical = 0, [], 0, 0
    while done < count:
        instance = Blocks.random(rng, int(rng.integers(SIZES[0], SIZES[1] + 1)))
        env.reset(instance)
        errors += pose_errors(env.stage)
        for _ in range(min(EPISODE, count - done)):
            action = instance.actions[int(rng.integers(len(instance.actions)))]
            done += 1
            physical += action.kind == "physical"
            try:
                env.act(action.name)
            except (PerceptionMismatchError, SkillFailedError) as error:
                failures += 1
                print(f"{type(error).__name__}: {error}", flush=True)
                break
            finally:
                if done % REPORT_EVERY == 0 or done == count:
                    summary(env, done, physical, failures, errors)
            if action.kind == "physical":
                errors += pose_errors(env.stage)
    env.close()


def summary(
    env: TimedEnv, done: int, physical: int, failures: int, errors: list[tuple[bool, float, float]]
) -> None:
    """Print the figures so far."""
    legal, refused = sorted(env.seconds[True]), sorted(env.seconds[False])
    every = sorted(legal + refused)
    print(
        f"random actions: {done} ({physical} physical: {len(legal)} moves, "
        f"{len(refused)} refused), mismatches or failed skills: {failures}"
    )
    cpu_legal, cpu_refused = sorted(env.cpu_seconds[True]), sorted(env.cpu_seconds[False])
    rows = (
        ("wall", "all physical", every),
        ("wall", "moves", legal),
        ("wall", "refused", refused),
        ("CPU", "all physical", sorted(cpu_legal + cpu_refused)),
        ("CPU", "moves", cpu_legal),
    )
    for clock, label, seconds in rows:
        if seconds:
            print(
                f"  {clock} per action, {label}: median {statistics.median(seconds):.3f} s, "
                f"p90 {seconds[int(0.9 * len(seconds))]:.3f} s, max {seconds[-1]:.3f} s"
            )
    for label, visible in (("top visible", True), ("covered", False)):
        chosen = [(p, y) for v, p, y in errors if v is visible]
        if chosen:
            position, yaw = np.array(chosen).T
            print(
                f"  pose error, {label} ({len(chosen)} sightings): position median "
                f"{1000 * np.median(position):.1f} mm, max {1000 * position.max():.1f} mm; "
                f"yaw median {np.rad2deg(np.median(yaw)):.1f} deg, "
                f"max {np.rad2deg(yaw.max()):.1f} deg",
                flush=True,
            )


def replay_ratio(count: int, rng: np.random.Generator) -> None:
    """Print the median ratio of a move's wall time (and CPU time) to a raw ``mj_step``
    replay of the same actuator commands."""
    stage = BlocksStage()
    ratios = replay_ratios(stage, lambda: (Blocks.random(rng, 5), "MOVT"), count)
    stage.close()
    print(replay_line(ratios, "MOVT"), flush=True)


def learn_both(algos: list[str], held_out: int, rng: np.random.Generator) -> None:
    """Learn on both backends with each of ``algos``; run held-out instances."""
    for algo in algos:
        options = LearnOptions(algo=algo)
        began = time.perf_counter()
        symbolic = learn(Blocks, None, options)
        symbolic_wall = time.perf_counter() - began
        env = PhysicalEnv(BlocksStage())
        began = time.perf_counter()
        physics = learn(Blocks, None, options, env=env)
        physics_wall = time.perf_counter() - began
        same = (
            symbolic.policy.to_json() == physics.policy.to_json()
            and symbolic.physical_actions == physics.physical_actions
            and symbolic.episodes == physics.episodes
        )
        print(
            f"learn {algo}: physics {physics_wall:.0f} s ({physics.physical_actions} physical "
            f"actions, {physics.episodes} episodes), symbolic {symbolic_wall:.1f} s "
            f"({symbolic.physical_actions}, {symbolic.episodes}); same policy, actions and "
            f"episodes: {same}"
        )
        if algo == "memory" and held_out:
            instances = list(random_instances(Blocks, held_out, (5, 7), rng))
            runs = [execute(physics.policy, env, instance) for instance in instances]
            print(
                f"held-out (5-7 blocks) on physics: {sum(r.solved for r in runs)}/{len(runs)} "
                f"solved, every action cross-checked"
            )
        env.close()


def main() -> None:
    """Run and print the figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--actions", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--replay", type=int, default=0)
    parser.add_argument("--learn", action="store_true")
    parser.add_argument("--algos", default="memory,reversing")
    parser.add_argument("--held-out", type=int, default=0)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    if args.actions:
        random_actions(args.actions, rng)
    if args.replay:
        replay_ratio(args.replay, rng)
    if args.learn:
        learn_both(args.algos.split(","), args.held_out, rng)


if __name__ == "__main__":
    main()
