"""The independent jobs of a reproduction, as :class:`~deictic.runner.Job` functions.

Each function builds its own environment, so a job runs the same in this process, in a
pool worker or on a Ray node. Physics jobs draw their sensor noise from a generator
seeded by the run's seed and the job's own key (:func:`job_seed`), never from a stream
shared between jobs: results do not depend on how jobs are spread.
"""

from __future__ import annotations

import time
import zlib
from dataclasses import dataclass
from typing import Any

import numpy as np

from deictic.backends import make_env
from learner.evaluate import FAILURES_KEPT, EvaluationReport, evaluate
from learner.learn import LearningResult, learn
from learner.options import LearnOptions
from learner.policy import Policy
from worlds.base import World
from worlds.env import Env
from worlds.registry import get_world


def job_seed(seed: int, key: str) -> np.random.SeedSequence:
    """Return the seed sequence of the job named ``key`` in the run seeded ``seed``."""
    return np.random.SeedSequence([seed, zlib.crc32(key.encode())])


def noise_generator(noise: bool, seed: int, key: str) -> np.random.Generator | None:
    """Return the sensor-noise generator of the physics job named ``key`` in the run
    seeded ``seed``, or ``None`` (ideal sensors) when ``noise`` is off."""
    return np.random.default_rng(job_seed(seed, key)) if noise else None


@dataclass
class LearnedRun:
    """One learning job's outcome.

    Attributes:
        result: The learning result (``None`` when the robot's run stopped).
        backend: The backend it learned on.
        sim_seconds: Simulated time of every action (0 on the symbolic backend), seconds.
        wall_seconds: Wall-clock time of the job, environment set-up included, seconds.
        error: Why the robot's run stopped (a skill failed or perception disagreed).
    """

    result: LearningResult | None
    backend: str
    sim_seconds: float
    wall_seconds: float
    error: str | None = None

    def stats(self) -> dict[str, Any]:
        """The ``stats.json`` document of the run with simulated and per-action times
        (``{"backend", "error"}`` when it stopped)."""
        if self.result is None:
            return {"backend": self.backend, "error": self.error}
        actions = self.result.physical_actions + self.result.mental_actions
        return {
            **self.result.stats(self.backend),
            "sim_seconds": round(self.sim_seconds, 3),
            "job_wall_seconds": round(self.wall_seconds, 3),
            "wall_per_action": round(self.wall_seconds / actions, 5) if actions else 0.0,
        }


def learn_key(world: str, variant: str, algo: str) -> str:
    """The name of the job that learns ``world``/``variant`` with ``algo`` (its noise's
    seed: ``deictic learn`` and ``deictic reproduce`` draw the same noise)."""
    return f"learn {world} {variant} {algo}"


def learn_job(
    world: str,
    variant: str,
    algo: str,
    backend: str = "symbolic",
    noise: bool = True,
    seed: int = 0,
) -> LearnedRun:
    """Learn ``world``/``variant`` with ``algo`` from its training examples on ``backend``.

    Args:
        world: Registry name of the world.
        variant: Its action-set variant.
        algo: A deictic learner (``basic``, ``memory``, ``reversing``).
        backend: ``symbolic`` or ``mujoco``.
        noise: Sensor noise on the physics backend.
        seed: The run's seed (the noise generator's).
    """
    began = time.perf_counter()
    env = make_env(backend, world, noise_generator(noise, seed, learn_key(world, variant, algo)))
    result, error = None, None
    try:
        result = learn(get_world(world), variant, LearnOptions(algo=algo), env=env)
    except robot_errors() as stopped:
        error = str(stopped)
    finally:
        _close(env)
    wall = time.perf_counter() - began
    return LearnedRun(result, backend, env.counters.sim_seconds, wall, error)


@dataclass
class EvaluatedChunk:
    """One evaluation job's outcome.

    Attributes:
        reports: One single-instance report per instance (see :func:`merge_reports`).
        physical_actions: Physical actions of all the runs, solved or not.
        sim_seconds: Simulated time of all the runs, seconds.
        wall_seconds: Wall-clock time of the job, seconds.
    """

    reports: list[EvaluationReport]
    physical_actions: int
    sim_seconds: float
    wall_seconds: float


def evaluate_job(
    policy: Policy,
    instances: list[World[Any]],
    backend: str = "symbolic",
    noise: bool = True,
    seed: int = 0,
    key: str = "",
) -> EvaluatedChunk:
    """Run ``policy`` once on each of ``instances`` (a chunk of held-out instances).

    Args:
        policy: The policy.
        instances: The chunk.
        backend: ``symbolic`` or ``mujoco``.
        noise: Sensor noise on the physics backend.
        seed: The run's seed.
        key: The chunk's name; with ``seed`` it seeds the noise.
    """
    began = time.perf_counter()
    env = make_env(backend, policy.world, noise_generator(noise, seed, f"evaluate {key}"))
    try:
        reports = [evaluate_stopping(policy, instance, env) for instance in instances]
    finally:
        _close(env)
    counters = env.counters
    return EvaluatedChunk(
        reports, counters.physical_actions, counters.sim_seconds, time.perf_counter() - began
    )


def evaluate_stopping(policy: Policy, instance: World[Any], env: Env) -> EvaluationReport:
    """One instance's report; a run the robot stopped is a failure naming why.

    A failed skill or a perception mismatch (:func:`robot_errors`) ends that run only: it
    is counted as a failure with the error's message as its reason.
    """
    try:
        return evaluate(policy, [instance], lambda: env)
    except robot_errors() as stopped:
        failure = {"instance": instance.to_json(), "reason": str(stopped)}
        return EvaluationReport(instances=1, failures=[failure])


def robot_errors() -> tuple[type[Exception], ...]:
    """The errors that stop a run on the robot: a failed skill, a perception mismatch."""
    from scenes.errors import SceneError

    return (SceneError,)


def merge_reports(reports: list[EvaluationReport]) -> EvaluationReport:
    """Merge single-instance reports, in order, into the report of one evaluation.

    The result equals :func:`learner.evaluate.evaluate` on all the instances at once.
    """
    merged = EvaluationReport()
    total, ratios = 0, []
    for report in reports:
        merged.instances += report.instances
        merged.solved += report.solved
        if report.solved:
            total += report.max_actions
            merged.max_actions = max(merged.max_actions, report.max_actions)
            if report.optimal_ratio is not None:
                ratios.append(report.optimal_ratio)
        merged.failures.extend(report.failures[: FAILURES_KEPT - len(merged.failures)])
    if merged.solved:
        merged.mean_actions = total / merged.solved
    if ratios:
        merged.optimal_ratio = float(np.mean(ratios))
    return merged


def _close(env: Env) -> None:
    close = getattr(env, "close", None)
    if close is not None:
        close()
