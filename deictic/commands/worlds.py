"""``deictic worlds``: the registered worlds, their parameters, and which have a scene."""

from __future__ import annotations

import argparse

from deictic.inputs import print_json
from scenes.registry import scene_worlds
from worlds.registry import all_worlds

NAME = "worlds"
HELP = "list the registered task worlds with their specification parameters"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``--json`` for a machine-readable list."""
    parser.add_argument("--json", action="store_true", help="print JSON instead of text")


def run(args: argparse.Namespace) -> int:
    """Print one entry per registered world."""
    scenes = scene_worlds()
    entries = [
        {
            "name": cls.name,
            "title": cls.title,
            "section": cls.section,
            "variants": list(cls.variants),
            "size": {
                "parameter": cls.size_name,
                "min": cls.size_limits[0],
                "max": cls.size_limits[1],
            },
            "parameters": list(cls.parameters),
            "mujoco_scene": cls.name in scenes,
        }
        for cls in all_worlds()
    ]
    if args.json:
        print_json(entries)
        return 0
    for entry in entries:
        variants = ", ".join(entry["variants"])
        size = entry["size"]
        scene = "; MuJoCo scene" if entry["mujoco_scene"] else ""
        print(
            f"{entry['name']}: {entry['title']} "
            f"(seed {entry['section']}; variants: {variants}{scene})"
        )
        print(f"  size: {size['parameter']} {size['min']}..{size['max']}")
        for line in entry["parameters"]:
            print(f"  - {line}")
    return 0
