"""Blocks on the MuJoCo backend: random actions, perception errors, learning, held-out runs.

Usage: ``MUJOCO_GL=egl python -m benchmarks.stacking_physics [--actions N] [--seed S]
[--noise on|off] [--replay K] [--learn] [--algos A,B] [--held-out K] [--episode N]``.

* Random actions (:func:`benchmarks.physics_runs.random_episodes`): random instances of
  2 to 7 blocks (``Blocks.random``), a new one every :data:`EPISODE` actions or after a
  mismatch; each action drawn uniformly from the five (so legal and illegal moves mix)
  runs on the physics backend with sensor noise on (``--noise off``: ideal sensors) and
  the cross-check on. Prints the mismatches, the wall and CPU time per physical action
  (median, 90th percentile; moves and refused ones apart) and the perceived block poses
  against the simulator's (ground truth, used only here): position and yaw errors,
  median and max, blocks with a visible top and covered blocks apart.
* ``--replay K``: for K moves, the ratio of the move's wall and CPU time (skills, IK and
  perception) to a raw ``mj_step`` replay of the same actuator commands.
* ``--learn``: learns blocks with each of ``--algos`` (default ``memory,reversing``) on
  both backends (:func:`benchmarks.physics_runs.learn_on_both`, ideal sensors as
  ``deictic learn``); prints wall and CPU times and whether policy, physical actions
  and episodes agree.
* ``--held-out K``: the memory-learned policy on K random instances of 5 to 7 blocks on
  physics, every action cross-checked.
* ``--episode N``: learns blocks with the first of ``--algos`` on the symbolic backend,
  then acts out its episode N (from 1) alone on physics from a fresh scene, every action
  cross-checked (ideal sensors); prints each move's outcome, or the stop. A stop of a
  learning run on physics is replayed in seconds this way.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from benchmarks.physics_runs import (
    TimedEnv,
    held_out,
    learn_on_both,
    random_episodes,
    replay_line,
    replay_ratios,
)
from learner.learn import learn
from learner.options import LearnOptions
from scenes.blocks_stage import BlocksStage
from scenes.errors import SceneError
from scenes.physical_env import PhysicalEnv
from skills.errors import SkillError
from worlds.blocks import Blocks
from worlds.env import StepResult, SymbolicEnv

EPISODE = 30
"""Random actions on one instance before the next."""
SIZES = (2, 7)
"""Fewest and most blocks of the random instances."""
HELD_OUT_SIZES = (5, 7)
"""Fewest and most blocks of the held-out instances."""

Errors = list[tuple[bool, float, float]]


class BlocksTimedEnv(TimedEnv):
    """A timed PhysicalEnv on the blocks stage that also keeps, for each physical action,
    its wall and CPU seconds apart by whether it moved a block."""

    def __init__(self, noise: np.random.Generator | None) -> None:
        super().__init__(Blocks.name, noise)
        self.by_outcome: dict[bool, list[tuple[float, float]]] = {True: [], False: []}
        """``(wall s, CPU s)`` of each physical action: moves (True) and refused (False)."""

    def act(self, action: str) -> StepResult:
        """Time one action, skills and perception together (physical ones kept)."""
        cpu = time.process_time()
        outcome = super().act(action)
        if self.world.action(action).kind == "physical":
            self.by_outcome[outcome.changed].append((self.seconds[-1], time.process_time() - cpu))
        return outcome


def _yaw_error(first: float, second: float) -> float:
    """Yaw difference of square footprints (period a quarter turn), radians."""
    return abs((first - second + np.pi / 4) % (np.pi / 2) - np.pi / 4)


def pose_errors(stage: BlocksStage) -> Errors:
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


def _quantiles(label: str, seconds: list[float]) -> str:
    seconds = sorted(seconds)
    return (
        f"  {label}: median {statistics.median(seconds):.3f} s, "
        f"p90 {seconds[int(0.9 * len(seconds))]:.3f} s, max {seconds[-1]:.3f} s"
    )


def summary(env: BlocksTimedEnv, mismatches: list[str], errors: Errors) -> None:
    """Print the figures of a random-action run."""
    moves, refused = env.by_outcome[True], env.by_outcome[False]
    print(
        f"random actions: {len(env.seconds)} ({len(moves) + len(refused)} physical: "
        f"{len(moves)} moves, {len(refused)} refused), mismatches or failed skills: "
        f"{len(mismatches)}"
    )
    for mismatch in mismatches[:5]:
        print(f"  {mismatch}")
    for clock, index in (("wall", 0), ("CPU", 1)):
        for label, timed in (("all physical", moves + refused), ("moves", moves)):
            if timed:
                print(_quantiles(f"{clock} per action, {label}", [t[index] for t in timed]))
    if refused:
        print(_quantiles("wall per action, refused", [t[0] for t in refused]))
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


def random_actions(count: int, rng: np.random.Generator, noise: bool) -> None:
    """Run ``count`` random actions cross-checked; print agreement, times, pose errors."""
    env = BlocksTimedEnv(np.random.default_rng(rng.integers(2**32)) if noise else None)
    errors: Errors = []

    def measure(checked: PhysicalEnv) -> None:
        errors.extend(pose_errors(checked.stage))

    _, mismatches = random_episodes(
        env,
        lambda: Blocks.random(rng, int(rng.integers(SIZES[0], SIZES[1] + 1))),
        count,
        rng,
        EPISODE,
        measure,
    )
    summary(env, mismatches, errors)
    env.close()


def replay_ratio(count: int, rng: np.random.Generator) -> None:
    """Print the median ratio of a move's wall time (and CPU time) to a raw ``mj_step``
    replay of the same actuator commands."""
    stage = BlocksStage()
    ratios = replay_ratios(stage, lambda: (Blocks.random(rng, 5), "MOVT"), count)
    stage.close()
    print(replay_line(ratios, "MOVT"), flush=True)


class EpisodeLog(SymbolicEnv):
    """A symbolic env that records each episode's instance and actions, in order."""

    def __init__(self) -> None:
        super().__init__()
        self.episodes: list[tuple[Blocks, list[str]]] = []

    def reset(self, instance: Blocks) -> None:
        """Start a new episode record, then reset."""
        self.episodes.append((instance, []))
        super().reset(instance)

    def act(self, action: str) -> StepResult:
        """Record ``action`` in the current episode, then act."""
        self.episodes[-1][1].append(action)
        return super().act(action)


def replay_episode(algo: str, number: int) -> None:
    """Act out episode ``number`` (from 1) of learning ``algo`` symbolically, alone on
    physics from a fresh scene; print each move's outcome, or where it stops."""
    log = EpisodeLog()
    learn(Blocks, None, LearnOptions(algo=algo), env=log)
    instance, actions = log.episodes[number - 1]
    env = PhysicalEnv(BlocksStage())
    print(f"{algo} episode {number} of {len(log.episodes)}: {instance.stacks}", flush=True)
    try:
        env.reset(instance)
        for action in actions:
            env.act(action)
            if instance.action(action).kind == "physical":
                print(f"  {action} -> {env.state()}", flush=True)
        print(f"episode {number} passed: {env.counters.physical_actions} physical actions")
    except (SceneError, SkillError) as error:
        print(f"episode {number} stopped after {env.counters.physical_actions} physical: {error}")
    env.close()


def _report(env: TimedEnv) -> None:
    seconds = sorted(env.moving)
    if seconds:
        print(_quantiles(f"wall per move ({len(seconds)})", seconds), flush=True)


def main() -> None:
    """Run and print the figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--actions", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--noise", choices=("on", "off"), default="on")
    parser.add_argument("--replay", type=int, default=0)
    parser.add_argument("--learn", action="store_true")
    parser.add_argument("--algos", default="memory,reversing")
    parser.add_argument("--held-out", type=int, default=0)
    parser.add_argument("--episode", type=int, default=0)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    if args.actions:
        random_actions(args.actions, rng, args.noise == "on")
    if args.replay:
        replay_ratio(args.replay, rng)
    if args.learn:
        cpu = time.process_time()
        learn_on_both(
            Blocks, None, lambda: BlocksTimedEnv(None), _report, tuple(args.algos.split(","))
        )
        print(f"learning on both backends: {time.process_time() - cpu:.0f} s of CPU")
    if args.episode:
        replay_episode(args.algos.split(",")[0], args.episode)
    if args.held_out:
        sizes = [
            int(s) for s in rng.integers(HELD_OUT_SIZES[0], HELD_OUT_SIZES[1] + 1, args.held_out)
        ]
        held_out(Blocks, None, sizes, rng, lambda: BlocksTimedEnv(None), _report)


if __name__ == "__main__":
    main()
