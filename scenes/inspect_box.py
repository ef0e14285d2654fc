"""A lidded box of the inspection cell, as MJCF.

A box is four blue walls and a floor with a yellow lid hinged along its far top edge
(a stiff hinge holds it at any angle); inside stands its contents, a green (ok) or red
(nok) block, which only an open lid shows. Its colour is set at reset
(:meth:`scenes.inspect_scene.InspectScene.arrange`).
"""

from __future__ import annotations

import numpy as np
from dm_control import mjcf

from scenes.fixtures import LID_HINGE_FRICTION
from scenes.inspect_layout import (
    BOX_HALF,
    BOX_MASS,
    ITEM_HALF,
    LID_HALF_THICKNESS,
    LID_LIP,
    RGB,
    WALL,
)
from scenes.workbench import ROBOT_POSITION

LID_FRICTION_SOLREF = (0.004, 1.0)
"""Time constant (s) and damping ratio of the lid hinge's dry friction (MuJoCo's soft
``frictionloss`` constraint): the stiffest the 2 ms step allows."""
LID_FRICTION_SOLIMP = (0.999, 0.9999, 0.001, 0.5, 2.0)
"""Impedance of that friction: near 1, so the constraint hardly yields. With MuJoCo's
defaults (0.02 s; 0.9 to 0.95) an open lid crept shut under its own weight, 0.17-0.33 rad
in 4 s from 1.15-0.65 rad, and a few presses of the button later the contents were hidden;
with these it creeps under 1 mrad in 4 s."""


def add_box(worldbody: mjcf.Element, index: int) -> None:
    """Add box ``index`` (body, freejoint ``box_<index>``) parked off the belts."""
    half_x, half_y, half_z = BOX_HALF
    name = f"box_{index}"
    body = worldbody.add("body", name=name, pos=ROBOT_POSITION + np.array([2.0 + index, 2.0, 0.1]))
    body.add("freejoint", name=name)
    # The side walls stand on the floor plate, so only the plate touches the rollers.
    wall_z, wall_half = WALL / 2, half_z - WALL / 2
    walls = (
        ((0.0, 0.0, -half_z + WALL / 2), (half_x, half_y, WALL / 2)),
        ((half_x - WALL / 2, 0.0, wall_z), (WALL / 2, half_y, wall_half)),
        ((-half_x + WALL / 2, 0.0, wall_z), (WALL / 2, half_y, wall_half)),
        ((0.0, half_y - WALL / 2, wall_z), (half_x, WALL / 2, wall_half)),
        ((0.0, -half_y + WALL / 2, wall_z), (half_x, WALL / 2, wall_half)),
    )
    mass = BOX_MASS / len(walls)
    for number, (offset, size) in enumerate(walls):
        body.add(
            "geom",
            name=f"{name}_wall_{number}",
            type="box",
            pos=offset,
            size=size,
            mass=mass,
            material="box",
            friction=(1.0, 0.01, 0.001),
            condim=4,
        )
    body.add(
        "geom",
        name=f"{name}_item",
        type="box",
        pos=(half_x - WALL - ITEM_HALF[0] - 0.005, 0.0, -half_z + WALL + ITEM_HALF[2]),
        size=ITEM_HALF,
        mass=0.02,
        rgba=(*RGB["ok"], 1.0),
        contype=0,
        conaffinity=0,
    )
    lid = body.add("body", name=f"{name}_lid", pos=(half_x, 0.0, half_z))
    lid.add(
        "joint",
        name=f"{name}_lid",
        type="hinge",
        axis=(0, 1, 0),
        range=(0.0, 2.0),
        damping=0.05,
        frictionloss=LID_HINGE_FRICTION,
        solreffriction=LID_FRICTION_SOLREF,
        solimpfriction=LID_FRICTION_SOLIMP,
    )
    lid.add(
        "geom",
        name=f"{name}_lid",
        type="box",
        pos=(-half_x - LID_LIP / 2, 0.0, LID_HALF_THICKNESS),
        size=(half_x + LID_LIP / 2, half_y, LID_HALF_THICKNESS),
        mass=0.05,
        material="lid",
    )
