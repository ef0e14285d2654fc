"""``deictic render``: offscreen pictures and videos.

``deictic render robot --out robot.png`` draws the robot from a few views.
"""

from __future__ import annotations

import argparse
import os
import tempfile
from pathlib import Path

from learner.errors import UsageError

NAME = "render"
HELP = "render offscreen: `robot` draws the robot from four views into a PNG"

TARGETS = ("robot",)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``TARGET --out PATH [--width W] [--height H]``."""
    parser.add_argument("target", metavar="TARGET", help=f"what to render: {', '.join(TARGETS)}")
    parser.add_argument("--out", required=True, help="output file (.png)")
    parser.add_argument("--width", type=int, default=640, help="width of one view, pixels")
    parser.add_argument("--height", type=int, default=480, help="height of one view, pixels")


def run(args: argparse.Namespace) -> int:
    """Render the target into ``--out`` atomically (a temporary file, then a rename)."""
    if args.target not in TARGETS:
        raise UsageError(f"unknown render target {args.target!r}; valid targets: robot")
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
