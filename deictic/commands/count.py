"""``deictic count``: configuration counts, as the seed's tables give them."""

from __future__ import annotations

import argparse
from typing import Any

from deictic.inputs import print_json, world_class
from learner.errors import UsageError

NAME = "count"
HELP = (
    "enumerate a world's configurations (Tables 5.1, 5.7, 5.19, 5.28, sections 1.1.6, 5.4.1, 5.6.1)"
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``WORLD [--size N] [--colours K] [--room CxR] [--json]``."""
    parser.add_argument("world", metavar="WORLD", help="a registered world")
    parser.add_argument("--size", type=int, help="the world's size parameter")
    parser.add_argument("--colours", type=int, help="number of box colours (green_box)")
    parser.add_argument("--room", help="room size COLUMNSxROWS, e.g. 3x3 (keyed_rooms)")
    parser.add_argument("--json", action="store_true", help="print a JSON object")


def run(args: argparse.Namespace) -> int:
    """Print the counts."""
    args.variant = None
    cls = world_class(args)
    options: dict[str, Any] = {}
    if args.size is not None:
        options["size"] = args.size
    if args.colours is not None:
        options["colours"] = args.colours
    if args.room is not None:
        options["room"] = parse_room(args.room)
    for name in options:
        if name not in cls.count_options:
            valid = ", ".join(f"--{o}" for o in sorted(cls.count_options)) or "none"
            raise UsageError(f"--{name} does not apply to {cls.name}; valid options: {valid}")
    counts = cls.count(**options)
    if args.json:
        print_json(counts)
    else:
        for key, value in counts.items():
            print(f"{key}: {value:,}")
    return 0


def parse_room(text: str) -> tuple[int, int]:
    """Parse ``CxR`` into ``(columns, rows)``.

    Raises:
        UsageError: Naming the bad value.
    """
    parts = text.lower().split("x")
    if len(parts) != 2 or not all(p.isdigit() for p in parts):
        raise UsageError(f"--room {text!r} is not COLUMNSxROWS, e.g. 3x3")
    return int(parts[0]), int(parts[1])
