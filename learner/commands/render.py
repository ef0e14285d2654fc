"""``deictic render``: offscreen pictures and videos of the robot.

* ``deictic render robot --out robot.png`` draws the robot from four views;
* ``deictic render robot --skill write --out write.mp4`` films one arm skill (H.264).
"""

from __future__ import annotations

import argparse
import os
import tempfile
from collections.abc import Callable
from pathlib import Path

from learner.errors import UsageError

NAME = "render"
HELP = "render offscreen: `robot` (four views as PNG, or one arm skill with --skill as MP4)"

TARGETS = ("robot",)
#: Arm skills that ``--skill`` can film (``scenes.arm_bench.BENCHMARKS``).
SKILLS = ("grasp", "put", "lift", "put_box", "write", "erase", "press", "open", "close")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``TARGET --out PATH [--skill NAME] [--width W] [--height H]``."""
    parser.add_argument("target", metavar="TARGET", help=f"what to render: {', '.join(TARGETS)}")
    parser.add_argument("--out", required=True, help="output file: .png, or .mp4 with --skill")
    parser.add_argument("--skill", help=f"film one arm skill: {', '.join(SKILLS)}")
    parser.add_argument("--width", type=int, default=640, help="width (of one view), pixels")
    parser.add_argument("--height", type=int, default=480, help="height (of one view), pixels")


def run(args: argparse.Namespace) -> int:
    """Render the target into ``--out`` atomically (a temporary file, then a rename)."""
    if args.target not in TARGETS:
        raise UsageError(f"unknown render target {args.target!r}; valid targets: robot")
    out = Path(args.out)
    suffix = ".mp4" if args.skill else ".png"
    if out.suffix.lower() != suffix:
        what = "a skill video" if args.skill else "the robot views"
        raise UsageError(f"--out {args.out!r} must end in {suffix} for {what}")
    if args.skill is not None and args.skill not in SKILLS:
        raise UsageError(f"unknown skill {args.skill!r}; valid skills: {', '.join(SKILLS)}")
    if not (16 <= args.width <= 4096 and 16 <= args.height <= 4096):
        raise UsageError(f"size {args.width}x{args.height} is out of range; 16 to 4096")
    if args.skill and (args.width % 16 or args.height % 16):
        raise UsageError(f"video size {args.width}x{args.height} must be multiples of 16")
    os.environ.setdefault("MUJOCO_GL", "egl")
    if args.skill:
        from scenes.arm_video import render_skill_video

        def draw(path: Path) -> None:
            render_skill_video(args.skill, path, width=args.width, height=args.height)
    else:
        from scenes.robot_views import render_robot_views

        def draw(path: Path) -> None:
            render_robot_views(path, width=args.width, height=args.height)

    write_through_temporary(out, draw)
    print(out)
    return 0


def write_through_temporary(out: Path, draw: Callable[[Path], None]) -> None:
    """Call ``draw`` on a temporary file beside ``out``, then rename it to ``out``.

    Whatever was at ``out`` stays intact if drawing fails.
    """
    out.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=out.parent, prefix=f".{out.stem}.", suffix=out.suffix)
    os.close(handle)
    try:
        draw(Path(temporary))
        os.replace(temporary, out)
    finally:
        Path(temporary).unlink(missing_ok=True)
