"""Shared runs of the physics benchmarks: learning on both backends, held-out instances
with the learned policy, random actions; wall time per action on a timed PhysicalEnv."""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable, Mapping
from typing import Any

import mujoco
import numpy as np

from learner.executor import execute
from learner.learn import learn
from learner.options import LearnOptions
from scenes.errors import SceneError
from scenes.physical_env import PhysicalEnv
from scenes.registry import make_stage
from scenes.stage import Stage
from skills.errors import SkillError
from worlds.base import World
from worlds.env import StepResult, SymbolicEnv


class TimedEnv(PhysicalEnv):
    """A PhysicalEnv that records the wall time of each action, perception included.

    Args:
        world: The registry name of the world.
        noise: The generator of the sensor noise; ``None`` for ideal sensors.
    """

    def __init__(self, world: str, noise: np.random.Generator | None = None) -> None:
        super().__init__(make_stage(world), noise)
        self.seconds: list[float] = []
        self.moving: list[float] = []
        """Wall seconds of the actions that changed the configuration (focus included)."""
        self.physical: list[tuple[float, bool]] = []
        """Wall seconds of each physical action (not focus), and whether it changed the
        configuration (a refused one does not)."""

    def act(self, action: str) -> StepResult:
        """Time one action, skills and perception together."""
        physical = self.world.action(action).kind == "physical"
        began = time.perf_counter()
        outcome = super().act(action)
        self.seconds.append(time.perf_counter() - began)
        if outcome.changed:
            self.moving.append(self.seconds[-1])
        if physical:
            self.physical.append((self.seconds[-1], outcome.changed))
        return outcome


def wall_line(env: TimedEnv) -> str:
    """The wall time per action (median, 90th percentile) and simulated time of ``env``."""
    seconds = sorted(env.seconds)
    if not seconds:
        return "no actions"
    return (
        f"{len(seconds)} actions, wall per action median {statistics.median(seconds):.2f} s, "
        f"p90 {seconds[int(0.9 * len(seconds))]:.2f} s, simulated "
        f"{env.counters.sim_seconds / len(seconds):.2f} s per action; {len(env.moving)} "
        f"moving actions, wall median {statistics.median(env.moving or [float('nan')]):.2f} s"
    )


def base_line(seconds: list[float]) -> str:
    """The count, median and maximum wall seconds of the actions that drove the base."""
    if not seconds:
        return "no base moves"
    return (
        f"{len(seconds)} base-moving actions, wall median {statistics.median(seconds):.2f} s, "
        f"max {max(seconds):.2f} s"
    )


def sizes_range(text: str, low: int, high: int) -> tuple[int, int]:
    """Parse a command-line range ``LO,HI`` of instance sizes within ``low..high``.

    Raises:
        argparse.ArgumentTypeError: If ``text`` is not two numbers in order in the range.
    """
    try:
        first, last = (int(part) for part in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not LO,HI") from None
    if not low <= first <= last <= high:
        raise argparse.ArgumentTypeError(f"{text!r}: valid sizes are {low} to {high}")
    return first, last


def physical_line(env: TimedEnv) -> str:
    """The wall time per physical action of ``env`` (median, 90th percentile, max), all
    of them and those that changed the configuration (a refused one changes nothing)."""

    def figures(seconds: list[float]) -> str:
        if not seconds:
            return "none"
        ordered = sorted(seconds)
        return (
            f"{len(ordered)}, wall median {statistics.median(ordered):.2f} s, "
            f"p90 {ordered[int(0.9 * len(ordered))]:.2f} s, max {ordered[-1]:.2f} s"
        )

    every = [seconds for seconds, _ in env.physical]
    moved = [seconds for seconds, changed in env.physical if changed]
    return f"physical actions {figures(every)}; of them changed the world {figures(moved)}"


def learn_on_both(
    world: type[World[Any]],
    variant: str | None,
    make: Callable[[], TimedEnv],
    report: Callable,
    algos: tuple[str, ...] = ("memory", "reversing"),
) -> None:
    """Learn with ``algos`` on both backends; report agreement and times."""
    for algo in algos:
        options = LearnOptions(algo=algo)
        symbolic = learn(world, variant, options)
        env = make()
        began = time.perf_counter()
        physics = learn(world, variant, options, env=env)
        wall = time.perf_counter() - began
        same = (
            physics.policy.to_json() == symbolic.policy.to_json()
            and physics.physical_actions == symbolic.physical_actions
            and physics.episodes == symbolic.episodes
        )
        print(
            f"learn {world.name} {variant} {algo}: physics {wall:.0f} s wall, "
            f"{physics.physical_actions} actions, {physics.episodes} episodes; symbolic "
            f"{symbolic.physical_actions} actions, {symbolic.episodes} episodes; "
            f"same policy, actions and episodes: {same}",
            flush=True,
        )
        report(env)
        env.close()


def held_out(
    world: type[World[Any]],
    variant: str | None,
    sizes: list[int],
    rng: np.random.Generator,
    make: Callable[[], TimedEnv],
    report: Callable,
) -> None:
    """Run the memory-learned policy on random instances of ``sizes`` on physics."""
    policy = learn(world, variant, LearnOptions(algo="memory")).policy
    env = make()
    solved = 0
    for size in sizes:
        instance = world.random(rng, size, variant)
        run = execute(policy, env, instance)
        twin = execute(policy, SymbolicEnv(), instance)
        agree = run.solved and run.physical_actions == twin.physical_actions
        solved += agree
        print(f"  {instance.to_json()}: solved {run.solved} as symbolic {agree}", flush=True)
    print(f"held-out {world.name} {variant}: {solved}/{len(sizes)} solved", flush=True)
    report(env)
    env.close()


def random_actions(
    world: type[World[Any]],
    variant: str | None,
    count: int,
    sizes: tuple[int, int],
    rng: np.random.Generator,
    make: Callable[[], TimedEnv],
    report: Callable,
    episode_actions: int = 20,
    measure: Callable[[PhysicalEnv], None] | None = None,
    weights: Mapping[str, float] | None = None,
) -> None:
    """``count`` random actions on random instances, every one cross-checked.

    A mismatch (or a failed skill) is counted and the run goes on with a new instance;
    ``measure`` (if given) is called after every action that passed the check; actions
    are drawn as :func:`random_episodes` draws them (``weights``).
    """
    env = make()
    done, mismatches = random_episodes(
        env,
        lambda: world.random(rng, int(rng.integers(sizes[0], sizes[1] + 1)), variant),
        count,
        rng,
        episode_actions,
        measure,
        weights,
    )
    print(f"random {world.name} {variant}: {done} actions, {len(mismatches)} mismatches")
    for mismatch in mismatches[:5]:
        print(f"  {mismatch}")
    report(env)
    env.close()


def random_episodes(
    env: PhysicalEnv,
    draw: Callable[[], World[Any]],
    count: int,
    rng: np.random.Generator,
    episode_actions: int = 20,
    measure: Callable[[PhysicalEnv], None] | None = None,
    weights: Mapping[str, float] | None = None,
) -> tuple[int, list[str]]:
    """Perform ``count`` random actions (physical and focus) on ``env``, every one
    cross-checked, in episodes of ``episode_actions`` on instances from ``draw``.

    A mismatch, a failed skill or a skill error (such as an unreachable arm target) is
    counted, printed, and the run goes on with a new instance; ``measure`` (if given) is
    called after every action that passed the check. Actions are drawn uniformly, or in
    proportion to ``weights`` (by action name; 1 for a name not in it) if given.

    Returns:
        The actions performed and the mismatch messages.
    """
    mismatches: list[str] = []
    done = 0
    while done < count:
        instance = draw()
        where = f"reset of {instance.to_json()}"
        try:
            env.reset(instance)
            names = [action.name for action in instance.actions]
            odds = None if weights is None else np.array([weights.get(n, 1.0) for n in names])
            for _ in range(min(episode_actions, count - done)):
                if odds is None:
                    action = names[int(rng.integers(len(names)))]
                else:
                    action = names[int(rng.choice(len(names), p=odds / odds.sum()))]
                where = f"{instance.to_json()}, action {done}"
                done += 1
                env.act(action)
                if measure is not None:
                    measure(env)
        except (SceneError, SkillError) as error:
            mismatches.append(f"{where}: {type(error).__name__}: {error}")
            print(f"  mismatch {mismatches[-1]}", flush=True)
        print(f"  {done} random actions, {len(mismatches)} mismatches so far", flush=True)
    return done, mismatches


def replay_ratios(
    stage: Stage[Any], draw: Callable[[], tuple[World[Any], str]], count: int
) -> tuple[list[float], list[float], list[bool]]:
    """Ratios of an action's wall and CPU time (skills, IK, perception) to a raw
    ``mj_step`` replay of the same trajectory, for ``count`` actions that were done.

    The replay sets, every control period, the actuator commands and the active
    equality constraints (a grasp's weld) the skills had set, on a copy of the state
    before the action; it runs neither the skills' control loop nor perception.

    Args:
        stage: The stage (its skills call its observer every control period).
        draw: Returns an instance to reset and the action to perform in its start.
        count: How many done actions to time.

    Returns:
        The wall-time ratios, the CPU-time ratios, and whether each replay ended in the
        action's bit-identical joint positions, ``count`` of each.
    """
    ratios: list[float] = []
    cpu_ratios: list[float] = []
    identical: list[bool] = []
    while len(ratios) < count:
        instance, action = draw()
        stage.reset(instance)
        stage.perceive()
        model, data = stage.scene.model, stage.scene.data
        snapshot = mujoco.MjData(model)
        mujoco.mj_copyData(snapshot, model, data)
        periods: list[tuple[np.ndarray, np.ndarray]] = []
        stage.observer = lambda seen, into=periods: into.append(
            (seen.ctrl.copy(), seen.eq_active.copy())
        )
        began, cpu = time.perf_counter(), time.process_time()
        result = stage.act(action)
        stage.perceive()
        wall, cpu = time.perf_counter() - began, time.process_time() - cpu
        stage.observer = None
        if not result.done or not periods:
            continue
        steps = stage.scene.arms.runner.control_steps
        began, replay_cpu = time.perf_counter(), time.process_time()
        for command, welds in periods:
            snapshot.ctrl[:] = command
            snapshot.eq_active[:] = welds
            mujoco.mj_step(model, snapshot, nstep=steps)
        ratios.append(wall / (time.perf_counter() - began))
        cpu_ratios.append(cpu / (time.process_time() - replay_cpu))
        identical.append(bool(np.array_equal(snapshot.qpos, data.qpos)))
    return ratios, cpu_ratios, identical


def replay_line(ratios: tuple[list[float], list[float], list[bool]], what: str) -> str:
    """The medians and maxima of :func:`replay_ratios`' wall and CPU ratios over ``what``."""
    wall, cpu, identical = ratios
    return (
        f"move / raw mj_step replay over {len(wall)} {what}: wall median "
        f"{statistics.median(wall):.2f}, max {max(wall):.2f}; CPU median "
        f"{statistics.median(cpu):.2f}, max {max(cpu):.2f}; "
        f"{sum(identical)} of {len(identical)} replays bit-identical"
    )
