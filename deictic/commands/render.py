"""``deictic render``: offscreen pictures and videos.

* ``deictic render robot --out robot.png`` draws the robot from four views;
* ``deictic render robot --skill write --out write.mp4`` films one arm skill (H.264);
* ``deictic render WORLD --policy P --out run.mp4 [--seed S] [--size N] [--instance F]
  [--noise on|off]`` films the robot performing a policy on the MuJoCo backend in a random
  (or given) instance (:mod:`deictic.filming`), its sensors noisy (seeded by ``--seed``)
  unless ``--noise off``.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from deictic.backends import require_scene, use_offscreen_gl
from deictic.filming import film, film_key
from deictic.inputs import add_force_argument, add_noise_argument, load_policy, noise_on
from deictic.jobs import noise_generator
from deictic.outputs import OutputSet
from learner.errors import UsageError
from learner.evaluate import read_instances
from scenes.registry import scene_worlds
from worlds.base import World
from worlds.errors import did_you_mean
from worlds.registry import get_world, world_names

NAME = "render"
HELP = (
    "render offscreen: `robot` (four views as PNG, or one arm skill with --skill as MP4), "
    "or WORLD --policy P (the robot performing the policy in the world's scene, MP4)"
)

TARGETS = ("robot",)
#: Arm skills that ``--skill`` can film (``scenes.arm_bench.BENCHMARKS``).
SKILLS = ("grasp", "put", "lift", "put_box", "write", "erase", "press", "open", "close")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``TARGET --out PATH [--skill NAME] [--width W] [--height H]`` and the world options."""
    parser.add_argument(
        "target", metavar="TARGET", help=f"what to render: {', '.join((*TARGETS, *scene_worlds()))}"
    )
    parser.add_argument("--out", required=True, help="output file: .png, or .mp4 for videos")
    add_force_argument(parser)
    parser.add_argument("--skill", help=f"robot: film one arm skill: {', '.join(SKILLS)}")
    parser.add_argument("--width", type=int, default=640, help="width (of one view), pixels")
    parser.add_argument("--height", type=int, default=480, help="height (of one view), pixels")
    parser.add_argument("--variant", help="WORLD: its action-set variant (default: its first)")
    parser.add_argument("--policy", help="WORLD: 'reference' or a policy.json file")
    parser.add_argument(
        "--seed", type=int, default=0, help="WORLD: seed of the random instance and the noise"
    )
    add_noise_argument(parser)
    parser.add_argument("--size", type=int, default=5, help="WORLD: size of the random instance")
    parser.add_argument("--instance", metavar="FILE", help="WORLD: a JSON instance (first line)")


def run(args: argparse.Namespace) -> int:
    """Render the target into ``--out``."""
    if args.target in TARGETS:
        return _robot(args)
    if args.target not in world_names():
        targets = (*TARGETS, *scene_worlds())
        raise UsageError(
            f"unknown render target {args.target!r}; valid targets: {', '.join(targets)}"
            f"{did_you_mean(args.target, targets)}"
        )
    require_scene(args.target)
    return _world(args)


def _robot(args: argparse.Namespace) -> int:
    """Draw the robot or film one arm skill into ``--out`` atomically."""
    out = Path(args.out)
    suffix = ".mp4" if args.skill else ".png"
    if out.suffix.lower() != suffix:
        what = "a skill video" if args.skill else "the robot views"
        raise UsageError(f"--out {args.out!r} must end in {suffix} for {what}")
    if args.skill is not None and args.skill not in SKILLS:
        raise UsageError(
            f"unknown skill {args.skill!r}; valid skills: {', '.join(SKILLS)}"
            f"{did_you_mean(args.skill, SKILLS)}"
        )
    if not (16 <= args.width <= 4096 and 16 <= args.height <= 4096):
        raise UsageError(f"size {args.width}x{args.height} is out of range; 16 to 4096")
    if args.skill and (args.width % 16 or args.height % 16):
        raise UsageError(f"video size {args.width}x{args.height} must be multiples of 16")
    use_offscreen_gl()
    if args.skill:
        from scenes.arm_video import render_skill_video

        def draw(path: Path) -> None:
            render_skill_video(args.skill, path, width=args.width, height=args.height)
    else:
        from scenes.robot_views import render_robot_views

        def draw(path: Path) -> None:
            render_robot_views(path, width=args.width, height=args.height)

    write_through_temporary(args, draw)
    print(out)
    return 0


def write_through_temporary(args: argparse.Namespace, draw: Callable[[Path], None]) -> None:
    """Call ``draw`` on a temporary file beside ``--out``, then rename it to ``--out``.

    ``--out`` is checked first (:class:`deictic.outputs.OutputSet`); whatever was
    there stays intact if drawing fails or is interrupted, and an earlier file is
    replaced only with ``--force``.
    """
    with OutputSet.single_file(args.out, force=args.force) as outputs:
        draw(outputs.temporary(outputs.names[0]))
        outputs.commit()


def _instance(args: argparse.Namespace, cls: type[World[Any]]) -> World[Any]:
    if args.instance is not None:
        return read_instances(Path(args.instance), cls, args.variant)[0]
    low, high = cls.size_limits
    if not low <= args.size <= high:
        raise UsageError(f"--size {args.size} is out of range; valid: {low} to {high}")
    return cls.random(np.random.default_rng(args.seed), args.size, args.variant)


def _world(args: argparse.Namespace) -> int:
    """Film ``--policy`` in the world's MuJoCo scene; print a one-line summary."""
    if args.policy is None:
        raise UsageError(f"rendering {args.target} needs --policy (reference or a policy.json)")
    out = Path(args.out)
    if out.suffix.lower() != ".mp4":
        raise UsageError(f"--out {args.out!r} must end in .mp4 for a video")
    if args.width % 16 or args.height % 16 or args.width <= 0 or args.height <= 0:
        raise UsageError(f"frame size {args.width}x{args.height}: positive multiples of 16")
    cls = get_world(args.target)
    cls.check_variant(args.variant)
    noise = noise_generator(noise_on(args), args.seed, film_key(cls.name))
    instance = _instance(args, cls)
    policy = load_policy(args.policy, instance)
    use_offscreen_gl()
    result: list[Any] = []

    def draw(path: Path) -> None:
        result.extend(film(policy, instance, path, (args.width, args.height), noise))

    write_through_temporary(args, draw)
    execution, frames = result
    print(
        f"{cls.name}: {'solved' if execution.solved else f'not solved ({execution.reason})'} in "
        f"{execution.physical_actions} physical actions; wrote {frames} frames to {out}"
    )
    return 0 if execution.solved else 1
