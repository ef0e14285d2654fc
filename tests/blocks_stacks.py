"""Perceived stacks of blocks set out by hand for the blocks stage's planning tests."""

import numpy as np

from perception.objects import SeenObject
from scenes.blocks_scene import BLOCK_EDGE, PLACE_X
from scenes.workbench import TABLE_HEIGHT


def seen_stack(names: str, y: float) -> tuple[SeenObject, ...]:
    """The blocks ``names`` (bottom first) seen standing on the row's place at ``y`` (m)."""
    half = np.full(3, BLOCK_EDGE / 2)
    return tuple(
        SeenObject(
            name, np.array([PLACE_X, y, TABLE_HEIGHT + BLOCK_EDGE * (i + 0.5)]), half, 0.0, True, 99
        )
        for i, name in enumerate(names)
    )
