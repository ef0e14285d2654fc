"""Table-top fixtures of the workbench: a push button, a box with a hinged lid, pallets.

Each fixture is added to a scene's worldbody in the robot's base frame (``origin`` is the
world position of the base frame's origin). The button and the lid are scene mechanisms only
in the sense that they have joints and springs; ``ButtonMechanism`` counts presses.
"""

import dataclasses

import mujoco
import numpy as np
from dm_control import mjcf

BUTTON_TRAVEL: float = 0.008
"""Stroke of the button cap, in metres."""

BUTTON_PRESSED_DEPTH: float = 0.005
"""Depth past which the button counts as pressed, in metres."""

LID_HALF_THICKNESS: float = 0.004
"""Half the lid's thickness, in metres."""

LID_HINGE_FRICTION: float = 0.08
"""Dry friction of the lid hinge, in N m: a stiff hinge holds the lid at any angle."""

BUTTON_RADIUS: float = 0.018
"""Radius of the button cap, in metres."""


@dataclasses.dataclass(frozen=True)
class LidBoxSpec:
    """A box fixed on the table with a lid hinged along its far top edge.

    The lid overhangs the box's near wall by ``lip`` so that a finger can get under it.

    Attributes:
        centre: Centre of the box's footprint on the table, base frame, metres.
        half_size: Half extents ``(x, y, z)`` of the box body, in metres.
        lip: Overhang of the lid beyond the near wall, in metres.
    """

    centre: tuple[float, float, float]
    half_size: tuple[float, float, float] = (0.06, 0.07, 0.04)
    lip: float = 0.025

    @property
    def hinge(self) -> np.ndarray:
        """Position of the hinge axis (along y) at the box's far top edge, base frame (3,)."""
        x, y, z = self.centre
        return np.array([x + self.half_size[0], y, z + 2 * self.half_size[2]])

    @property
    def lip_edge(self) -> np.ndarray:
        """Midpoint of the lid's near edge, on its underside, lid closed, base frame (3,)."""
        return self.hinge - np.array([2 * self.half_size[0] + self.lip, 0.0, 0.0])


def add_button(
    worldbody: mjcf.Element, position: np.ndarray, origin: np.ndarray, name: str = "button"
) -> None:
    """Adds a push button whose housing stands on the table, cap top at ``position``.

    Args:
        worldbody: The scene's worldbody.
        position: Centre of the cap's top face at rest, base frame, shape (3,), metres.
        origin: World position of the base frame origin, shape (3,), metres.
        name: Name of the cap's body and slide joint (``<name>_housing``, ``<name>_cap``
            for the geoms).
    """
    top = origin + np.asarray(position, dtype=float)
    worldbody.add(
        "geom",
        name=f"{name}_housing",
        type="cylinder",
        pos=top - np.array([0.0, 0.0, 0.02]),
        size=(0.03, 0.01),
        rgba=(0.3, 0.3, 0.3, 1),
    )
    cap = worldbody.add("body", name=name, pos=top - np.array([0.0, 0.0, 0.005]))
    cap.add(
        "joint",
        name=name,
        type="slide",
        axis=(0, 0, 1),
        range=(-BUTTON_TRAVEL, 0.0),
        stiffness=150.0,
        springref=0.01,
        damping=1.0,
        limited=True,
    )
    cap.add(
        "geom",
        name=f"{name}_cap",
        type="cylinder",
        size=(BUTTON_RADIUS, 0.005),
        mass=0.01,
        rgba=(0.85, 0.1, 0.1, 1),
    )


class ButtonMechanism:
    """Counts presses of the button (the cap pushed past ``BUTTON_PRESSED_DEPTH``).

    Args:
        model: Compiled model with the button of ``add_button``.
    """

    every_step: bool = False
    """Updated once per control period."""

    def __init__(self, model: mujoco.MjModel) -> None:
        self._qpos = int(model.joint("button").qposadr[0])
        self.presses = 0
        self.pressed = False

    def reset(self) -> None:
        """Forgets earlier presses."""
        self.presses = 0
        self.pressed = False

    def update(self, data: mujoco.MjData) -> None:
        """Counts a press when the cap goes down past the threshold."""
        down = float(data.qpos[self._qpos]) <= -BUTTON_PRESSED_DEPTH
        if down and not self.pressed:
            self.presses += 1
        self.pressed = down


def add_lid_box(worldbody: mjcf.Element, spec: LidBoxSpec, origin: np.ndarray) -> None:
    """Adds a lidded box; the lid hinge joint is named ``lid`` (0 closed, positive open).

    Args:
        worldbody: The scene's worldbody.
        spec: The box.
        origin: World position of the base frame origin, shape (3,), metres.
    """
    half_x, half_y, half_z = spec.half_size
    centre = origin + np.asarray(spec.centre, dtype=float)
    wall = 0.005
    walls = (
        ((0.0, 0.0, wall / 2), (half_x, half_y, wall / 2)),
        ((half_x - wall / 2, 0.0, half_z), (wall / 2, half_y, half_z)),
        ((-half_x + wall / 2, 0.0, half_z), (wall / 2, half_y, half_z)),
        ((0.0, half_y - wall / 2, half_z), (half_x, wall / 2, half_z)),
        ((0.0, -half_y + wall / 2, half_z), (half_x, wall / 2, half_z)),
    )
    for index, (offset, size) in enumerate(walls):
        worldbody.add(
            "geom",
            name=f"lid_box_wall_{index}",
            type="box",
            pos=centre + np.array(offset),
            size=size,
            rgba=(0.25, 0.35, 0.7, 1),
        )
    hinge = origin + spec.hinge
    lid = worldbody.add("body", name="lid", pos=hinge)
    lid.add(
        "joint",
        name="lid",
        type="hinge",
        axis=(0, 1, 0),
        range=(0.0, 2.0),
        damping=0.05,
        frictionloss=LID_HINGE_FRICTION,
    )
    lid.add(
        "geom",
        name="lid",
        type="box",
        pos=(-half_x - spec.lip / 2, 0.0, LID_HALF_THICKNESS),
        size=(half_x + spec.lip / 2, half_y, LID_HALF_THICKNESS),
        mass=0.05,
        rgba=(0.3, 0.45, 0.8, 1),
    )


def add_pallet(
    worldbody: mjcf.Element,
    name: str,
    centre: tuple[float, float, float],
    half_size: tuple[float, float, float],
    origin: np.ndarray,
) -> None:
    """Adds a fixed pallet (a flat box) with its top face centred at ``centre`` (base frame)."""
    top = origin + np.asarray(centre, dtype=float)
    worldbody.add(
        "geom",
        name=name,
        type="box",
        pos=top - np.array([0.0, 0.0, half_size[2]]),
        size=half_size,
        rgba=(0.6, 0.45, 0.25, 1),
    )
