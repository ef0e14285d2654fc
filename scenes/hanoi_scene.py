"""The warehouse of the hanoi world: three pallets around the robot, boxes of five sizes
(the stage, :mod:`scenes.hanoi_stage`, uses the four smallest).

The robot stands at :data:`CENTRE` and turns in place to face a pallet. Pallet ``k``
(Source, Temporary, Destination: :data:`worlds.hanoi.PALLETS`) is *faced* when the base's
heading is :func:`facing_heading` ``(k)``; it then stands where a green-box pallet stands
at its aisle stop (:data:`scenes.green_box_scene.PALLET_AHEAD` ahead,
:data:`~scenes.green_box_scene.PALLET_SIDE` left), so the head camera, the looking
posture and the left hand's reach are the aisle's. The pallets follow each other
clockwise a third of a turn apart: whichever the robot faces, the next one clockwise is
a third of a turn to its right (R) and the other one a third of a turn to its left (L).

The pallets, their load cells, the boxes and the reset are green-box's
(:mod:`scenes.green_box_scene`); here the boxes are cubes of the edges in :data:`EDGES`
(box ``r`` of a stack by size is the ``r``-th smallest), all liftable by one hand, each
printed in its own hue (:data:`LEGEND`, for the camera to tell touching boxes apart; the
stage reads a box's size from its measured footprint, never from its colour) with an
RFID tag carrying its edge in millimetres.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import mujoco
import numpy as np
from dm_control import mjcf

from perception.objects import ColourLegend
from robot_model.home import ROBOT_PREFIX
from scenes.arena import build_arena
from scenes.green_box_scene import (
    BOX_MASS,
    DECK_TOP,
    PALLET_AHEAD,
    PALLET_SIDE,
    add_assists,
    add_box,
    add_pallet,
    reset_looking,
    world_to_base,
)
from scenes.green_box_scene import LEGEND as AISLE_LEGEND
from skills.arm.arms import Arms
from skills.base.io import BaseIO
from skills.base.odometry import Odometry
from skills.runner import SkillRunner
from worlds.hanoi import DESTINATION, PALLETS

CENTRE = (1.0, 1.0)
"""World ``(x, y)`` where the robot stands and turns, metres (the odometry frame)."""
THIRD_TURN = 2 * math.pi / 3
"""Angle between neighbouring pallets seen from :data:`CENTRE`, radians."""
EDGES = (0.022, 0.029, 0.036, 0.043, 0.050)
"""Edge of each box size, smallest first, metres (every one fits in one hand)."""
#: The printed hue of each box size, smallest first (green-box's first five; only to
#: separate touching boxes in an image).
LEGEND = ColourLegend({code: AISLE_LEGEND.colours[code] for code in "GRBYP"})


def facing_heading(pallet: int) -> float:
    """Base heading that faces ``pallet`` (Destination at heading 0), radians."""
    return math.remainder(-THIRD_TURN * (pallet - DESTINATION), 2 * math.pi)


def pallet_xy(pallet: int) -> tuple[float, float]:
    """World ``(x, y)`` of ``pallet``'s deck centre, metres."""
    heading = facing_heading(pallet)
    cos, sin = math.cos(heading), math.sin(heading)
    return (
        CENTRE[0] + cos * PALLET_AHEAD - sin * PALLET_SIDE,
        CENTRE[1] + sin * PALLET_AHEAD + cos * PALLET_SIDE,
    )


def size_tag(rank: int) -> str:
    """The RFID tag value of a box of size ``rank`` (0: smallest): its edge in mm."""
    return str(round(1000 * EDGES[rank]))


def _build(boxes: int) -> mjcf.RootElement:
    arena = build_arena(2, 2, robot_tile=(0, 0), outer_walls=False)
    arena.size.nconmax = 400
    for pallet in range(len(PALLETS)):
        add_pallet(arena, pallet, *pallet_xy(pallet), facing_heading(pallet))
    colours = list(LEGEND.colours.values())
    for rank in range(boxes):
        add_box(arena, rank, EDGES[rank] / 2, colours[rank], size_tag(rank))
    add_assists(arena, boxes)
    return arena


class HanoiScene:
    """The compiled warehouse of ``boxes`` boxes, with the robot's skill stacks.

    Args:
        boxes: The number of boxes (box ``r`` is the ``r``-th smallest).

    Raises:
        ValueError: If there are no boxes or more than :data:`EDGES` has sizes.
    """

    def __init__(self, boxes: int) -> None:
        if not 1 <= boxes <= len(EDGES):
            raise ValueError(f"the warehouse holds 1 to {len(EDGES)} boxes, got {boxes}")
        self.boxes = boxes
        arena = _build(boxes)
        self.model = mujoco.MjModel.from_xml_string(arena.to_xml_string(), arena.get_assets())
        self.data = mujoco.MjData(self.model)
        self._ready: np.ndarray | None = None
        self.arms: Arms | None = None
        self.odometry: Odometry | None = None
        self.runner: SkillRunner | None = None

    def reset(self, stacks: Sequence[Sequence[int]], facing: int) -> None:
        """Reset: the boxes on the pallets, the robot facing pallet ``facing``, settled.

        Args:
            stacks: The size ranks (0: smallest) on each pallet, bottom first.
            facing: The pallet the robot faces.

        This is the only time poses are written.
        """
        poses: list[tuple[float, ...]] = [()] * self.boxes
        for pallet, stack in enumerate(stacks):
            x, y = pallet_xy(pallet)
            half_turn = facing_heading(pallet) / 2
            quat = (math.cos(half_turn), 0.0, 0.0, math.sin(half_turn))
            height = DECK_TOP
            for rank in stack:
                poses[rank] = (x, y, height + EDGES[rank] / 2, *quat)
                height += EDGES[rank]
        base = (*CENTRE, facing_heading(facing))
        self.arms, self._ready = reset_looking(self.model, self.data, base, poses, self._ready)
        base_io = BaseIO(self.model, self.data, ROBOT_PREFIX)
        self.odometry = Odometry(base_io, *CENTRE)
        self.runner = SkillRunner(self.model, self.data, base_io)

    def load_cells(self) -> list[str]:
        """Names of the pallets' load cell sensors, Source first."""
        return [f"load{pallet}" for pallet in range(len(PALLETS))]

    def box_weight(self) -> float:
        """Weight of one box (every box has the same mass), newtons."""
        return BOX_MASS * float(-self.model.opt.gravity[2])

    def faced_pallet(self) -> int:
        """The pallet whose facing heading is nearest the odometry's (IMU) heading."""
        heading = self.odometry.heading
        return min(
            range(len(PALLETS)),
            key=lambda k: abs(math.remainder(heading - facing_heading(k), 2 * math.pi)),
        )

    def pallet_in_base(self, pallet: int) -> np.ndarray:
        """``pallet``'s deck centre ``(x, y, z)`` in the base frame, by odometry, metres."""
        return world_to_base(self.odometry, pallet_xy(pallet), DECK_TOP)
