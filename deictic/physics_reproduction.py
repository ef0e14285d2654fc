"""The reproduction on the robot: every world with a MuJoCo scene, learned and checked on physics.

For each world of :func:`scenes.registry.scene_worlds` (every variant) and each of
:data:`ALGOS`, the world is learned from the seed's training examples twice, on the
symbolic model and on the robot, and the two runs must agree: the same actions,
episodes and policies. Each policy learned on physics then runs on a sample of the
world's held-out instances on physics, and one run per world is filmed. Every learning
run, evaluation chunk and film is an independent :class:`~deictic.runner.Job`, so
``--workers`` and ``--engine`` spread them without changing any result.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from deictic.filming import film, film_key
from deictic.jobs import (
    LearnedRun,
    evaluate_job,
    job_seed,
    learn_job,
    merge_reports,
    noise_generator,
)
from deictic.outputs import OutputSet
from deictic.runner import Job, run_jobs
from deictic.speed_reference import raw_step_microseconds
from learner.held_out_sets import held_out
from learner.policy import Policy
from worlds.base import World
from worlds.registry import get_world

ALGOS = ("memory", "reversing")
"""The learners run on physics (the basic learner needs many more episodes)."""
CHUNK = 4
"""Held-out instances per evaluation job."""
#: Keys of a learning run's statistics compared between the backends.
COMPARED = ("physical_actions", "mental_actions", "episodes", "trials", "training_cost")
#: Keys that are timings (they differ from run to run; everything else is bit-identical).
TIMINGS = frozenset({"wall_seconds", "job_wall_seconds", "wall_per_action", "reference_step_us"})
#: Width and height of the films, pixels. They are drawn without shadows: on a software
#: renderer a frame with them costs about five times as much (``deictic render`` keeps them).
FILM_SIZE = (320, 240)


@dataclass(frozen=True)
class Settings:
    """What a physics reproduction runs.

    Attributes:
        worlds: The worlds (each must have a scene).
        instances: Held-out instances per world on physics.
        seed: The run's seed (held-out sample, sensor noise).
        noise: Sensor noise on.
        out: Folder of the films (``None``: no films).
        workers: Processes of the ``process`` engine.
        engine: ``process`` or ``ray``.
        address: The Ray cluster's address.
    """

    worlds: tuple[str, ...]
    instances: int = 8
    seed: int = 0
    noise: bool = True
    out: Path | None = None
    workers: int = 1
    engine: str = "process"
    address: str | None = None


def held_out_sample(cls: type[World[Any]], variant: str, count: int, seed: int) -> list[World]:
    """Return ``count`` held-out instances of ``cls`` drawn without replacement by ``seed``,
    from those its MuJoCo scene can hold (a stage's ``check``; hanoi's pallets take at
    most 5 boxes, inspect's belt 6)."""
    from scenes.physical_env import PhysicalEnv
    from scenes.registry import make_stage

    env = PhysicalEnv(make_stage(cls.name))
    try:
        pool = [
            i
            for part in held_out(cls, variant, seed=seed)
            for i in part.instances
            if _holds(env, i)
        ]
    finally:
        env.close()
    rng = np.random.default_rng(job_seed(seed, f"held-out {cls.name} {variant}"))
    chosen = sorted(rng.choice(len(pool), size=min(count, len(pool)), replace=False))
    return [pool[int(index)] for index in chosen]


def _holds(env: Any, instance: World[Any]) -> bool:
    """Whether ``env``'s scene can hold ``instance`` (:meth:`PhysicalEnv.check`)."""
    from scenes.errors import BeyondSceneError

    try:
        env.check(instance)
    except BeyondSceneError:
        return False
    return True


def reproduce(settings: Settings) -> dict[str, Any]:
    """Run the physics reproduction; return its JSON document.

    The document has ``learning`` (one row per world, variant and algorithm, symbolic
    and physics side by side, with ``agree``), ``evaluation`` (one row per physics
    policy), ``films``, the total ``wall_seconds`` and the machine's
    ``reference_step_us`` (:func:`~deictic.speed_reference.raw_step_microseconds`,
    timed before any job starts).
    """
    reference = raw_step_microseconds()
    began = time.perf_counter()
    runs = [
        (world, variant, algo)
        for world in settings.worlds
        for variant in get_world(world).variants
        for algo in ALGOS
    ]
    symbolic = _run(settings, [_learn(settings, run, "symbolic") for run in runs], "learn")
    physics = _run(
        settings,
        [
            _learn(settings, run, "mujoco", float(done.result.physical_actions))
            for run, done in zip(runs, symbolic, strict=True)
        ],
        "learn on physics",
    )
    pairs = list(zip(symbolic, physics, strict=True))
    rows = [learning_row(on_model, on_robot) for on_model, on_robot in pairs]
    policies = [(p.result.policy, p.result.algo) for _, p in pairs if p.result is not None]
    evaluation = evaluate_on_physics(settings, policies)
    films = film_runs(settings, policies, evaluation)
    return {
        "learning": rows,
        "evaluation": evaluation,
        "films": films,
        "noise": settings.noise,
        "seed": settings.seed,
        "wall_seconds": round(time.perf_counter() - began, 3),
        "reference_step_us": reference,
    }


def _learn(settings: Settings, run: tuple[str, str, str], backend: str, cost: float = 0.0) -> Job:
    """The job of learning ``run`` (world, variant, algorithm) on ``backend``; a physics
    job's ``cost`` is the symbolic run's physical actions (the longest start first)."""
    world, variant, algo = run
    arguments = (world, variant, algo, backend, settings.noise, settings.seed)
    return Job(learn_job, arguments, f"{backend} {world} {algo}", cost)


def learning_row(symbolic: LearnedRun, physics: LearnedRun) -> dict[str, Any]:
    """Put a symbolic and a physics learning run side by side; ``agree`` when they match."""
    left, right = symbolic.stats(), physics.stats()
    ran = physics.result is not None
    same_policy = ran and symbolic.result.policy.to_json() == physics.result.policy.to_json()
    same_ties = ran and [p.to_json() for p in symbolic.result.tied] == [
        p.to_json() for p in physics.result.tied
    ]
    return {
        "world": left["world"],
        "variant": left["variant"],
        "algo": left["algo"],
        "symbolic": left,
        "physics": right,
        "same_policy": same_policy,
        "agree": same_policy and same_ties and all(left[k] == right.get(k) for k in COMPARED),
    }


def evaluate_on_physics(settings: Settings, policies: list[tuple[Policy, str]]) -> list[dict]:
    """Run each policy on its world's held-out sample on physics, in chunks of :data:`CHUNK`.

    A policy that both learners found (the same table; only its ``source`` names the
    learner) acts alike on every instance: it runs once, and its row names both learners
    (``"learned on physics (memory, reversing)"``).
    """
    found: dict[tuple, tuple[Policy, list[str]]] = {}
    for policy, algo in policies:
        same = (policy.world, policy.variant, tuple(sorted(policy.entries.items())))
        found.setdefault(same, (policy, []))[1].append(algo)
    jobs, owners = [], []
    for index, (policy, algos) in enumerate(found.values()):
        cls = get_world(policy.world)
        sample = held_out_sample(cls, policy.variant, settings.instances, settings.seed)
        for start in range(0, len(sample), CHUNK):
            key = f"{policy.world} {policy.variant} {algos[0]} {start}"
            chunk = sample[start : start + CHUNK]
            arguments = (policy, chunk, "mujoco", settings.noise, settings.seed, key)
            jobs.append(Job(evaluate_job, arguments, key))
            owners.append(index)
    done = _run(settings, jobs, "evaluate")
    rows = []
    for index, (policy, algos) in enumerate(found.values()):
        parts = [chunk for owner, chunk in zip(owners, done, strict=True) if owner == index]
        report = merge_reports([r for chunk in parts for r in chunk.reports])
        actions = sum(chunk.physical_actions for chunk in parts)
        wall = sum(chunk.wall_seconds for chunk in parts)
        rows.append(
            {
                "world": policy.world,
                "variant": policy.variant,
                "policy": f"learned on physics ({', '.join(algos)})",
                **report.to_json(),
                "physical_actions": actions,
                "sim_seconds": round(sum(chunk.sim_seconds for chunk in parts), 3),
                "job_wall_seconds": round(wall, 3),
                "wall_per_action": round(wall / actions, 5) if actions else 0.0,
            }
        )
    return rows


def film_runs(
    settings: Settings, policies: list[tuple[Policy, str]], evaluation: list[dict[str, Any]]
) -> list[dict[str, Any]]:
    """Film the first physics policy of each world on its first held-out instance.

    The films whose worlds' held-out runs (``evaluation``'s rows) took the most simulated
    time start first, so that no long film starts last.
    """
    if settings.out is None:
        return []
    firsts: dict[str, Policy] = {}
    for policy, _ in policies:
        firsts.setdefault(policy.world, policy)
    simulated = {(row["world"], row["variant"]): row["sim_seconds"] for row in evaluation}
    jobs = []
    for world, policy in firsts.items():
        instance = held_out_sample(get_world(world), policy.variant, 1, settings.seed)[0]
        out = settings.out / f"{world}.mp4"
        arguments = (policy, instance, out, settings.noise, settings.seed)
        cost = simulated.get((world, policy.variant), 0.0)
        jobs.append(Job(film_job, arguments, f"film {world}", cost))
    return _run(settings, jobs, "film")


def film_job(policy: Policy, instance: World, out: Path, noise: bool, seed: int) -> dict:
    """Film ``policy`` on ``instance`` into ``out`` (through a temporary file beside it,
    renamed into place when the film is complete; a film of an earlier run is replaced);
    return what was filmed."""
    rng = noise_generator(noise, seed, film_key(policy.world))
    with OutputSet.single_file(out, force=True) as outputs:
        path = outputs.temporary(out.name)
        run, frames = film(policy, instance, path, FILM_SIZE, noise=rng, shadows=False)
        outputs.commit()
    return {"world": policy.world, "file": str(out), "frames": frames, "solved": run.solved}


def _run(settings: Settings, jobs: list[Job], what: str) -> list[Any]:
    return run_jobs(jobs, settings.workers, settings.engine, settings.address, what)


def untimed(document: Any) -> Any:
    """Return ``document`` without its timing keys (what must be bit-identical)."""
    if isinstance(document, dict):
        return {k: untimed(v) for k, v in document.items() if k not in TIMINGS}
    if isinstance(document, list):
        return [untimed(v) for v in document]
    return document


def format_report(document: dict[str, Any]) -> str:
    """Return the physics reproduction's markdown: learning cost side by side, held-out
    runs on physics, films and the total wall time."""
    lines = [
        "## Learning cost: symbolic model | robot (MuJoCo)\n",
        "| world | variant | algo | actions sym | actions phys | episodes sym | episodes phys "
        "| metric min | same policy | agree | wall s | sim s | wall s/action |",
        "|" + " --- |" * 13,
    ]
    for row in document["learning"]:
        sym, phys = row["symbolic"], row["physics"]
        if "error" in phys:
            lines.append(
                f"| {row['world']} | {row['variant']} | {row['algo']} | "
                f"{sym['physical_actions']} | stopped: {phys['error']} |" + " |" * 8
            )
            continue
        lines.append(
            f"| {row['world']} | {row['variant']} | {row['algo']} | {sym['physical_actions']} | "
            f"{phys['physical_actions']} | {sym['episodes']} | {phys['episodes']} | "
            f"{phys['metric_minutes']:.1f} | {_yes(row['same_policy'])} | {_yes(row['agree'])} | "
            f"{phys['job_wall_seconds']:.1f} | {phys['sim_seconds']:.0f} | "
            f"{phys['wall_per_action']:.3f} |"
        )
    lines += [
        "",
        "## Held-out instances on the robot\n",
        "| world | variant | policy | solved | mean actions | actions run | sim s | wall s "
        "| wall s/action |",
        "|" + " --- |" * 9,
    ]
    for row in document["evaluation"]:
        lines.append(
            f"| {row['world']} | {row['variant']} | {row['policy']} | "
            f"{row['solved']}/{row['instances']} | {row['mean_actions']:.1f} | "
            f"{row['physical_actions']} | {row['sim_seconds']:.0f} | "
            f"{row['job_wall_seconds']:.1f} | {row['wall_per_action']:.3f} |"
        )
    if document["films"]:
        lines += ["", "## Films\n"]
        lines += [f"- {f['world']}: {f['file']} ({f['frames']} frames)" for f in document["films"]]
    noise = "on" if document["noise"] else "off"
    lines += [
        "",
        f"Sensor noise {noise}; total wall time {document['wall_seconds']:.0f} s; the "
        f"machine's raw mj_step of two_rooms' scene {document['reference_step_us']:.0f} us "
        "(its speed reference).",
    ]
    return "\n".join(lines) + "\n"


def succeeded(document: dict[str, Any]) -> bool:
    """Whether every pair of learning runs agrees and every held-out instance is solved."""
    return all(row["agree"] for row in document["learning"]) and all(
        row["solved"] == row["instances"] for row in document["evaluation"]
    )


def _yes(value: bool) -> str:
    return "yes" if value else "NO"
