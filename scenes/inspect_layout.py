"""The inspection cell's geometry and looks: belts, boxes, places, the camera's legend.

The robot stands at the workbench pose (:mod:`scenes.workbench`, facing +x) before three
parallel roller conveyors running along the base x axis at :data:`BELT_TOP`: the
**incoming** belt on the base axis, whose near end is the inspection position
(:data:`PICK_X`), the **Ok** belt on the left and the **NotOk** belt on the right, whose
position 0 (:data:`OUT_X`) is a little nearer the robot than the inspection position.
Box positions along a belt are :data:`PITCH` apart. Everything here is in the robot's
base frame at reset, metres.
"""

from __future__ import annotations

import numpy as np

from perception.box_inspection import CellLook, CellView
from perception.errors import FeatureNotSeenError
from perception.objects import ColourLegend, WorkRegion

BELT_TOP = 0.40
"""Height of the rollers' tops above the floor, metres."""
PICK_X = 0.44
"""Base x of the inspection position, metres."""
OUT_X = 0.34
"""Base x of the outgoing belts' position 0, metres: nearer the robot than the
inspection position, where both hands reach a box on either outgoing belt."""
PITCH = 0.30
"""Distance between neighbouring box positions along a belt, metres (the lid's lip of a box
at an outgoing position 1 stands clear of the camera's work region beyond the inspection
box: at 0.24 m the two lids were seen as one)."""
BELT_Y = {"in": 0.0, "ok": 0.16, "nok": -0.16}
"""Base y of each belt's axis, metres."""
ROLLER_RADIUS = 0.015
"""Radius of a roller, metres."""
ROLLER_SPACING = 0.04
"""Distance between neighbouring rollers, metres."""
ROLLER_HALF_LENGTH = 0.075
"""Half the length of a roller, metres: a box put down up to :data:`CARRY_TOLERANCE`
aside of its belt's axis still rests on the rollers' full width (one overhanging a
roller's end was steered sideways off the belt as it ran)."""
BELT_SPEED = 0.15
"""Surface speed of a running belt, metres per second."""
ROLLER_ARMATURE = 0.002
"""Reflected inertia of a roller's drive, kg m^2 (a bare roller is too light for its
actuator's gain: a stop launched the boxes)."""
ROLLER_GAIN = 2.0
"""Velocity gain of a roller's actuator, N m s / rad."""
BOX_HALF = (0.06, 0.05, 0.06)
"""Half extents of a box's body, metres (12 cm tall: the palms of a two-handed carry,
held above the rollers by the fingers beneath them, press the walls level with the
box's centre of mass; on a lower box they pressed its top edge and it pivoted)."""
LID_LIP = 0.03
"""Overhang of the lid beyond the box's near wall, metres."""
LID_HALF_THICKNESS = 0.004
"""Half the thickness of a lid, metres."""
WALL = 0.005
"""Thickness of a box's walls, metres."""
ITEM_HALF = (0.02, 0.02, 0.04)
"""Half extents of the contents block, metres."""
BOX_MASS = 0.75
"""Mass of a box's body, kilograms (a small tote with its contents; a lighter box tipped
over backwards under the lid skill's push instead of its lid opening)."""
MAX_BOXES = 6
"""Most boxes a scene holds."""
BELT_END = OUT_X + (MAX_BOXES + 0.5) * PITCH
"""Far end of every belt, base x, metres: room for all the boxes down one outgoing belt
(positions 1 to :data:`MAX_BOXES`)."""
BEAM_REACH = 0.10
"""A light barrier is broken when its ray meets something nearer than this, metres."""
LINE_POSITIONS = {"in": MAX_BOXES - 1, "ok": MAX_BOXES, "nok": MAX_BOXES}
"""How many positions down each belt (from position 1, beyond the camera's work region)
have a light barrier: every place a box of the instance can wait or be sent to."""
BEAM_LEAD = 0.0015
"""How far the inspection barrier stands behind the pick pose's front edge, metres: a
box breaking it coasts on about this far while the rollers stop."""
RETURN_SETBACK = 0.01
"""How far short of the pick pose (towards the robot) a box carried back to the
inspection position is set down, metres: a carry leaves a box up to about 7 mm beyond
its target along x, and the box must break the inspection light barrier."""
CARRY_TOLERANCE = 0.025
"""Largest distance of a carried box's centre from its target, metres (measured 5-18 mm:
the box slides a little between the palms)."""
ARRIVAL_TOLERANCE = 0.005
"""Largest distance of an arrived box's centre from its pick pose, metres."""
CONTROL_STEPS = 5
"""Physics steps per control period (10 ms), as the skills' runner."""
BUTTONS = {"next": (0.32, -0.40), "rewind_ok": (0.32, 0.40), "rewind_nok": (0.24, -0.40)}
"""Base ``(x, y)`` of each button of the panel, metres."""
BUTTON_TOP = 0.42
"""Height of the buttons' caps above the floor, metres."""
READY_HAND = (0.40, 0.22, 0.58)
"""Left hand position of the cell's ready posture (the right one mirrored), metres: above
the boxes at the outgoing positions 0, hands pointing down. It is the scene's nominal
posture, from which an IK solve that fails from the current joints is retried
(:meth:`skills.arm.arms.Arms.solve`); the skills themselves start and end in the looking
posture."""
HEAD_TILT = 0.85
"""Head tilt of the robot looking at the belts, radians (down)."""
LOOK_ARM = (-0.6, 0.5, 0.0, -1.6, 0.0, 1.5, 0.0)
"""Left arm joints of the looking posture, radians; the right arm mirrors them. The hands
stand 0.63 m high beside the belts (base ``(0.41, +-0.40)``), out of the head camera's
view, and every skill starts and ends here: of the postures out of view, the one nearest
the skills' own ends (0.8 s of arm travel instead of 1.1 s with the arms spread straight
out)."""
MIRRORED_JOINTS = (1, 2, 4, 6)
"""Arm joints whose sign flips from the left arm to the right."""
IMAGE_SIZE = (160, 120)
"""Width and height of the head camera's perception images, pixels."""
RGB = {
    "box": (0.05, 0.25, 0.95),
    "lid": (0.95, 0.85, 0.05),
    "ok": (0.05, 0.85, 0.15),
    "nok": (0.95, 0.05, 0.05),
}
"""The printed colours the camera names things by."""
LEGEND = ColourLegend(RGB)
"""The colour legend of the object detector."""
REGION = WorkRegion(BELT_TOP, (OUT_X - 0.1, PICK_X + BOX_HALF[0] + 0.015), (-0.26, 0.26))
"""The belts' near ends as the detector's work region: position 0 of each belt, short
of the queue and of the outgoing positions 1 (a box there merged with the inspection box
into one object)."""


CELL_LOOK = CellLook(
    inspection=(PICK_X, BELT_Y["in"]),
    outgoing=((OUT_X, BELT_Y["ok"]), (OUT_X, BELT_Y["nok"])),
    closed_top=BELT_TOP + 2 * BOX_HALF[2] + 2 * LID_HALF_THICKNESS,
    match_radius=0.05,
)
"""Where perception finds the cell's places (:func:`perception.box_inspection.read_cell`).
A box is at a place within 5 cm of it: a carried box lands up to 2.5 cm
(:data:`CARRY_TOLERANCE`) from its target and a closed box's seen centre is about 1 cm
off towards the wall the camera sees more of; places are 16 cm or more apart."""


def box_centre(view: CellView) -> np.ndarray:
    """The ``(3,)`` centre of the inspection box, base frame, metres, as seen.

    A closed lid hides the walls' top edges, so the box is measured by its lid (which
    overhangs the near wall by :data:`LID_LIP`); an open box by its walls.

    Raises:
        FeatureNotSeenError: If no box is seen at the inspection position.
    """
    box, lid = view.inspection_box, view.lid
    if box is None:
        raise FeatureNotSeenError("no box is seen at the inspection position")
    if view.lid_open or lid is None:
        return np.array(box.position)
    top = lid.top - 2 * LID_HALF_THICKNESS
    return np.array([lid.position[0] + LID_LIP / 2, lid.position[1], top - BOX_HALF[2]])


def lid_angle(lid_top: float) -> float:
    """The opening angle of a lid whose top is seen at ``lid_top`` metres, radians.

    The lid turns about its hinge at the top of the walls; its far end rises to
    ``hinge + L sin(angle) + 2 t cos(angle)`` (``L`` its length, ``t`` half its
    thickness), solved here by a few fixed-point steps.
    """
    length = 2 * BOX_HALF[0] + LID_LIP
    rise = lid_top - (BELT_TOP + 2 * BOX_HALF[2])
    angle = 0.0
    for _ in range(4):
        sine = (rise - 2 * LID_HALF_THICKNESS * np.cos(angle)) / length
        angle = float(np.arcsin(np.clip(sine, 0.0, 1.0)))
    return angle


def look_posture() -> np.ndarray:
    """Return the ``(14,)`` arm joints of the looking posture (left arm, then right)."""
    right = [(-a if i in MIRRORED_JOINTS else a) for i, a in enumerate(LOOK_ARM)]
    return np.array([*LOOK_ARM, *right])


def slot(belt: str, position: int) -> np.ndarray:
    """Return the base-frame ``(3,)`` centre of a box at ``position`` of ``belt``, metres."""
    start = PICK_X if belt == "in" else OUT_X
    return np.array([start + position * PITCH, BELT_Y[belt], BELT_TOP + BOX_HALF[2]])


def hinge_and_lip(centre: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The lid's hinge point and lip midpoint (underside, closed) of a box at ``centre``.

    Args:
        centre: ``(3,)`` the box body's centre, base frame, metres.

    Returns:
        ``(hinge, lip)``, each ``(3,)``, base frame, metres.
    """
    half_x, _, half_z = BOX_HALF
    hinge = np.asarray(centre, dtype=float) + np.array([half_x, 0.0, half_z])
    return hinge, hinge - np.array([2 * half_x + LID_LIP, 0.0, 0.0])
