"""``deictic render``: offscreen pictures and videos.

``deictic render robot --out robot.png`` draws the robot from a few views.
``deictic render WORLD --policy P --out run.mp4 [--seed S] [--size N] [--instance FILE]``
films the robot performing a policy on the MuJoCo backend in a random (or given)
instance (:mod:`learner.filming`).
"""

from __future__ import annotations

import argparse
import os
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from learner.commands.common import load_policy
from learner.errors import UsageError
from learner.evaluate import read_instances
from learner.filming import film
from worlds.base import World
from worlds.registry import get_world, world_names

NAME = "render"
HELP = "render offscreen: `robot` draws the robot into a PNG; WORLD films a policy into an MP4"

TARGETS = ("robot",)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``TARGET --out PATH [--width W] [--height H]`` and the video options."""
    parser.add_argument(
        "target", metavar="TARGET", help=f"what to render: {', '.join(TARGETS)} or a world"
    )
    parser.add_argument("--out", required=True, help="output file (.png or .mp4)")
    parser.add_argument("--width", type=int, default=640, help="width of a view, pixels")
    parser.add_argument("--height", type=int, default=480, help="height of a view, pixels")
    parser.add_argument("--variant", help="the world's action-set variant (default: its first)")
    parser.add_argument("--policy", help="WORLD: 'reference' or a policy.json file")
    parser.add_argument("--seed", type=int, default=0, help="WORLD: seed of the random instance")
    parser.add_argument("--size", type=int, default=5, help="WORLD: size of the random instance")
    parser.add_argument("--instance", metavar="FILE", help="WORLD: a JSON instance (first line)")


def run(args: argparse.Namespace) -> int:
    """Render the target into ``--out``."""
    if args.target in TARGETS:
        return _robot(args)
    if args.target not in world_names():
        valid = ", ".join((*TARGETS, *world_names()))
        raise UsageError(f"unknown render target {args.target!r}; valid targets: {valid}")
    return _world(args)


def _robot(args: argparse.Namespace) -> int:
    """Draw the robot into ``--out`` atomically (a temporary file, then a rename)."""
    out = Path(args.out)
    if out.suffix.lower() != ".png":
        raise UsageError(f"--out {args.out!r} must end in .png for the robot views")
    if not (16 <= args.width <= 4096 and 16 <= args.height <= 4096):
        raise UsageError(f"view size {args.width}x{args.height} is out of range; 16 to 4096")
    os.environ.setdefault("MUJOCO_GL", "egl")
    from scenes.robot_views import render_robot_views

    out.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=out.parent, prefix=f".{out.stem}.", suffix=".png")
    os.close(handle)
    try:
        render_robot_views(Path(temporary), width=args.width, height=args.height)
        os.replace(temporary, out)
    finally:
        Path(temporary).unlink(missing_ok=True)
    print(out)
    return 0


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
    instance = _instance(args, cls)
    policy = load_policy(args.policy, instance)
    os.environ.setdefault("MUJOCO_GL", "egl")
    execution, frames = film(policy, instance, out, (args.width, args.height))
    print(
        f"{cls.name}: {'solved' if execution.solved else 'not solved'} in "
        f"{execution.physical_actions} physical actions; wrote {frames} frames to {out}"
    )
    return 0 if execution.solved else 1
