"""Interrupted runs on every world (issue 16, part 3; seed 7.3.3).

Run: ``python -m benchmarks.interruptions [--runs 1000] [--changes] [--physics 10]
[--physics-only]``.

For every registered world and K = 1, 2, 3 it runs the published policy on ``--runs``
random instances, each interrupted at K random moments (:mod:`learner.interrupt`: an
errand of 1-4 random actions, the return by undo, resume), on the symbolic backend,
and prints the task success, the interruptions and the extra actions against the same
runs uninterrupted; two_rooms also with the go-to-charger errand (its published
policy). ``--physics N`` runs two_rooms, the staged world, on the MuJoCo backend the
same way with N runs per K on rooms of 3 to 7 tiles a side (``MUJOCO_GL=egl`` is set
when missing); ``--physics-only`` skips the symbolic table. ``--changes`` makes an
event of the world move an object during every interruption where the world declares
one (:meth:`worlds.base.World.event`; symbolic backend only).
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable

import numpy as np

from deictic.backends import make_env
from learner.evaluate import evaluate, random_instances
from learner.interrupt import Errand, InterruptingEnv, PolicyErrand, RandomErrand
from learner.reference import reference_policy
from worlds.env import Env, SymbolicEnv
from worlds.registry import all_worlds

#: Instance sizes per world (the others: their whole size range).
SIZES = {"blocks": (2, 25), "hanoi": (1, 10), "binary_add": (1, 64), "inspect": (1, 50)}


#: Room sides of the two_rooms instances on the MuJoCo backend (as
#: ``benchmarks/two_rooms_physics.py``).
PHYSICS_SIZES = (3, 7)


def measure(
    name: str,
    runs: int,
    count: int,
    env_factory: Callable[[], Env],
    charger: bool,
    seed: int,
    sizes: tuple[int, int] | None = None,
    changes: bool = False,
) -> str:
    """Return one table row: ``runs`` interrupted runs of world ``name`` with K = ``count``."""
    cls = next(c for c in all_worlds() if c.name == name)
    rng = np.random.default_rng(seed)
    sizes = sizes or SIZES.get(name, cls.size_limits)
    instances = list(random_instances(cls, runs, sizes, rng))
    policy = reference_policy(instances[0])
    errand: Errand = PolicyErrand(policy) if charger else RandomErrand()
    moments = np.random.default_rng(seed + 1)
    wrapper = InterruptingEnv(env_factory(), policy, count, moments, errand, changes)
    began = time.perf_counter()
    report = evaluate(policy, instances, lambda: wrapper)
    tally = wrapper.finish()
    per = tally.extra_actions / max(tally.interruptions, 1)
    return (
        f"| {name}{' (charger errand)' if charger else ''} | {count} | "
        f"{report.solved}/{report.instances} | {tally.interruptions} | {tally.world_changes} | "
        f"{tally.extra_actions} | {per:.1f} | {time.perf_counter() - began:.0f} |"
    )


def main(argv: list[str] | None = None) -> None:
    """Print the table of interrupted runs."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=1000, help="symbolic runs per world and K")
    parser.add_argument("--physics", type=int, default=0, help="two_rooms MuJoCo runs per K")
    parser.add_argument("--physics-only", action="store_true", help="skip the symbolic table")
    parser.add_argument("--changes", action="store_true", help="events move objects")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    print(
        "| world | K | solved | interruptions | world changes | extra actions "
        "| per interruption | s |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for cls in [] if args.physics_only else all_worlds():
        for count in (1, 2, 3):
            changes = args.changes
            row = measure(cls.name, args.runs, count, SymbolicEnv, False, args.seed, None, changes)
            print(row, flush=True)
    for count in () if args.physics_only else (1, 2, 3):
        row = measure("two_rooms", args.runs, count, SymbolicEnv, True, args.seed)
        print(row, flush=True)
    if args.physics:
        print("\nMuJoCo backend:\n")
        for count in (1, 2, 3):

            def physical() -> Env:
                return make_env("mujoco", "two_rooms")

            row = measure(
                "two_rooms", args.physics, count, physical, False, args.seed, PHYSICS_SIZES
            )
            print(row, flush=True)


if __name__ == "__main__":
    main()
