"""``deictic faults``: inject faults on the robot and count those the cross-check misses.

``deictic faults WORLD --backend mujoco --trials N --seed S [--workers N] [--json]`` runs
``N`` trials (:mod:`scenes.faults`), cycling through the fault kinds: a push on the base,
a knock on a movable object, a stuck wheel, a blinded camera frame, a misread RFID tag.
It reports how many faults struck (``injected``), how many the env caught with a typed
error (``detected``), how many changed the configuration unnoticed (``silent``, which
must be 0) and how many changed nothing and passed (``harmless``), in all and by kind;
``not_struck`` counts faults that found nothing to strike (a knock with no movable object,
a push timed after a short action's end), ``false_alarms`` errors in trials whose fault did
not strike, ``stage_errors`` trials ended by an error that is not the cross-check's (a
stage bug; ``stage_error_details`` names the first ones' world, instance and error);
those count as neither injected nor detected.
Trials run in chunks of :data:`CHUNK` as independent jobs (:mod:`deictic.runner`).
"""

from __future__ import annotations

import argparse
import time
from typing import Any

from deictic.inputs import add_world_argument, print_json, world_class
from deictic.runner import ENGINES, Job, check_engine, default_workers, run_jobs
from learner.errors import UsageError

NAME = "faults"
HELP = "inject faults (pushes, knocks, a stuck wheel, a blinded camera, a misread tag) on physics"

CHUNK = 10
"""Trials per job (and per random instance)."""


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``WORLD --backend mujoco [--trials N] [--seed S] [--workers N] [--engine E] [--json]``."""
    add_world_argument(parser)
    parser.add_argument("--backend", default="mujoco", help="mujoco (the only one with faults)")
    parser.add_argument("--trials", type=int, default=200, help="fault trials (default 200)")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    parser.add_argument("--workers", type=int, default=default_workers())
    parser.add_argument("--engine", default="process", help=f"one of {', '.join(ENGINES)}")
    parser.add_argument("--address", help="--engine ray: the cluster's address (default: local)")
    parser.add_argument("--json", action="store_true", help="print a JSON object")


def run(args: argparse.Namespace) -> int:
    """Run the trials, print the counts; exit 1 if a fault was silent or a trial ended in a
    stage error."""
    cls = world_class(args)
    if args.backend != "mujoco":
        raise UsageError(f"--backend {args.backend!r} has no faults to inject; valid: mujoco")
    if args.trials < 1:
        raise UsageError(f"--trials {args.trials} must be a positive number")
    check_engine(args.engine, args.workers)
    from scenes.faults import KINDS, fault_trials_job
    from scenes.registry import scene_worlds

    if cls.name not in scene_worlds():
        raise UsageError(
            f"world {cls.name!r} has no MuJoCo scene; valid: {', '.join(scene_worlds())}"
        )
    began = time.perf_counter()
    numbers = list(range(args.trials))
    jobs = [
        Job(fault_trials_job, (cls.name, numbers[i : i + CHUNK], args.seed), f"trials {i}+")
        for i in range(0, args.trials, CHUNK)
    ]
    outcomes = [
        o
        for chunk in run_jobs(jobs, args.workers, args.engine, args.address, "faults")
        for o in chunk
    ]
    report = summary(outcomes, KINDS)
    report["world"], report["seed"] = cls.name, args.seed
    report["wall_seconds"] = round(time.perf_counter() - began, 1)
    if args.json:
        print_json(report)
    else:
        print(
            f"{cls.name}: {report['trials']} trials, {report['injected']} faults injected, "
            f"{report['detected']} detected, {report['silent']} silent, "
            f"{report['harmless']} changed nothing, {report['stage_errors']} stage errors"
        )
        for kind, counts in report["by_kind"].items():
            print(f"  {kind}: " + ", ".join(f"{k} {v}" for k, v in counts.items()))
        for detail in report["stage_error_details"]:
            print(f"  stage error ({detail['kind']}): {detail['error']}")
    return 0 if report["silent"] == 0 and report["stage_errors"] == 0 else 1


def summary(outcomes: list[Any], kinds: tuple[str, ...]) -> dict[str, Any]:
    """Count the outcomes (trial ``i`` at index ``i``) in all and by kind; keep the first
    silent ones' kinds and trial numbers and the first stage errors' and false alarms'
    descriptions."""

    def counts(chosen: list[Any]) -> dict[str, int]:
        struck = [o for o in chosen if o.injected]
        broken = [o for o in chosen if o.stage_error is not None]
        return {
            "injected": len(struck),
            "detected": sum(o.detected for o in struck),
            "silent": sum(o.silent for o in struck),
            "harmless": sum(not o.detected and not o.changed for o in struck),
            "not_struck": len(chosen) - len(struck) - len(broken),
            "false_alarms": sum(o.detected for o in chosen if not o.injected),
            "stage_errors": len(broken),
        }

    total = counts(outcomes)
    kept = ("injected", "detected", "silent", "harmless", "stage_errors")
    return {
        "trials": len(outcomes),
        **{k: total[k] for k in kept},
        "by_kind": {kind: counts([o for o in outcomes if o.kind == kind]) for kind in kinds},
        "first_silent": [o.kind for o in outcomes if o.silent][:5],
        "silent_trials": [number for number, o in enumerate(outcomes) if o.silent][:20],
        "stage_error_details": [
            {"trial": number, "kind": o.kind, "error": o.stage_error}
            for number, o in enumerate(outcomes)
            if o.stage_error
        ][:5],
        "false_alarm_details": [
            {"trial": number, "kind": o.kind, "error": o.error}
            for number, o in enumerate(outcomes)
            if o.detected and not o.injected
        ][:5],
    }
