"""The seed's published policies, kept as JSON data in ``reference_policies/``.

Tables 1.1, 5.4, 5.12, 5.17, 5.21, 5.22, 5.26, 5.32 and 5.34. A file is named after
the world, with ``.<variant>`` for a non-default variant (``binary_add.carry.json``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from learner.policy import Policy
from worlds.base import World
from worlds.registry import get_world

REFERENCE_DIR = Path(__file__).with_name("reference_policies")


def reference_path(world: type[World[Any]], variant: str | None = None) -> Path:
    """Return the file holding the published policy of ``world``'s ``variant``."""
    variant = world.check_variant(variant)
    default = get_world(world.name).variants[0]  # a variant class's base world's default
    suffix = "" if variant == default else f".{variant}"
    return REFERENCE_DIR / f"{world.name}{suffix}.json"


def reference_policy(instance: World[Any]) -> Policy:
    """Return the seed's published policy for ``instance``'s world and variant."""
    return Policy.load(reference_path(type(instance), instance.variant), instance)
