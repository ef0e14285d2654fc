"""The warehouse aisle of the green-box world: a row of pallets with coloured boxes on them.

The robot drives along the aisle (world +x) with the row of pallets on its left: pallet
``i`` stands on a stand beside stop ``i`` of the aisle, :data:`PALLET_AHEAD` ahead of and
:data:`PALLET_SIDE` left of the base when the robot is at that stop. Each stop has an
RFID tag on the floor (``place_<i>``, read by the base's reader); each pallet deck has a
load cell (a touch sensor) that weighs what stands on it. Every box is a cube of
:data:`BOX_EDGE` printed in its colour (:data:`LEGEND`, read by the head camera) with an
RFID tag at its centre carrying its colour code (read by the hand's reader after a grasp).

The left arm does the work, one-handed (the boxes are small); the right arm stays spread
out of the way. Between actions the left arm waits in the *looking* posture: spread to
the side, the hand 0.70 m up just beyond the pallets' far edge, out of the head camera's
view of the faced pallet; a held box hangs there above every stack while the robot
drives.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import mujoco
import numpy as np
from dm_control import mjcf

from perception.objects import ColourLegend, WorkRegion
from perception.rfid import TAG_PREFIX
from robot_model.home import ROBOT_PREFIX, reset_to_home
from scenes.arena import build_arena
from scenes.workbench import ready_posture
from skills.arm.arms import Arms
from skills.arm.grasp_assist import add_assist_welds
from skills.arm.ik import SIDES
from skills.arm.motion import MovePhase, run_phases
from skills.arm.result import ArmResult
from skills.base.io import BaseIO
from skills.base.odometry import Odometry
from skills.runner import SkillRunner

PALLET_SPACING = 0.45
"""Distance between neighbouring pallets (and aisle stops) along the aisle, metres."""
PALLET_AHEAD = 0.34
"""Pallet centre ahead of the base at its stop, metres."""
PALLET_SIDE = 0.34
"""Pallet centre left of the base at its stop, metres."""
STAND_HEIGHT = 0.40
"""Height of a pallet stand's top, metres."""
DECK_THICKNESS = 0.02
"""Thickness of a pallet deck, metres."""
DECK_TOP = STAND_HEIGHT + DECK_THICKNESS
"""Height of a pallet's deck, where the bottom box stands, metres."""
DECK_HALF = 0.07
"""Half the side of a (square) pallet deck, metres."""
BOX_EDGE = 0.03
"""Edge of every box, metres."""
BOX_MASS = 0.05
"""Mass of a box, kilograms."""
AISLE_Y = 0.5
"""World y of the aisle line the base drives on, metres."""
FIRST_STOP_X = 0.5
"""World x of stop 0, metres."""
PLACE_TAG_PREFIX = "place_"
"""Name prefix of the floor tags at the aisle stops (the value is the pallet index)."""
TORSO_LIFT = 0.2
"""Torso lift in the aisle, metres."""
HEAD_PAN = math.atan2(PALLET_SIDE, PALLET_AHEAD)
"""Head pan towards the faced pallet, radians (left)."""
HEAD_TILT = 0.6
"""Head tilt down onto the faced pallet, radians."""
REGION_MARGIN = 0.01
"""How far beyond the deck's edge the faced region reaches, metres (a box held in the
looking posture hangs just beyond)."""
IMAGE_SIZE = (320, 240)
"""Width and height of the head camera's perception images, pixels."""
WORK_SIDE = SIDES[0]
"""The hand that moves boxes (the left, on the pallets' side)."""
LOOK_ARM = (0.1, 1.5, 0.0, -2.0, 0.0, 1.0, 0.0)
"""Left arm joints of the looking posture (shoulder pitch, roll, yaw, elbow, forearm roll,
wrist pitch, wrist roll), radians; the right arm mirrors them."""
MIRRORED_JOINTS = (1, 2, 4, 6)
"""Arm joints whose sign flips from the left arm to the right."""
CLEAR_HEIGHT = 0.74
"""Height a hand rises to before swinging between postures (above every stack), metres."""
POSTURE_BUDGET = 5.0
"""Simulated-time budget of a change of posture, seconds."""
SETTLE_SECONDS = 0.3
"""Simulated time the scene settles at reset before anything is sensed, seconds."""

#: The printed colour of each colour code the scene supports (saturated, distinct hues).
LEGEND = ColourLegend(
    {
        "G": (0.10, 0.80, 0.10),
        "R": (0.90, 0.08, 0.08),
        "B": (0.10, 0.25, 0.95),
        "Y": (0.90, 0.80, 0.05),
        "P": (0.75, 0.10, 0.90),
        "O": (0.05, 0.85, 0.85),
    }
)
MAX_PALLETS = 8
"""Most pallets an aisle holds (the floor is four tiles long)."""


def look_posture() -> np.ndarray:
    """Return the ``(14,)`` arm joints with both arms in the looking posture."""
    right = [(-a if i in MIRRORED_JOINTS else a) for i, a in enumerate(LOOK_ARM)]
    return np.array([*LOOK_ARM, *right])


def stop_xy(index: int) -> tuple[float, float]:
    """World ``(x, y)`` of aisle stop ``index``, metres (also the odometry frame)."""
    return (FIRST_STOP_X + PALLET_SPACING * index, AISLE_Y)


def pallet_xy(index: int) -> tuple[float, float]:
    """World ``(x, y)`` of pallet ``index``'s centre, metres."""
    x, y = stop_xy(index)
    return (x + PALLET_AHEAD, y + PALLET_SIDE)


def faced_region() -> WorkRegion:
    """The faced pallet's deck as perception's work region, levelled base frame."""
    margin = DECK_HALF + REGION_MARGIN
    return WorkRegion(
        DECK_TOP,
        (PALLET_AHEAD - margin, PALLET_AHEAD + margin),
        (PALLET_SIDE - margin, PALLET_SIDE + margin),
    )


def box_name(index: int) -> str:
    """Body name of box ``index``."""
    return f"box{index}"


def add_pallet(arena: mjcf.RootElement, index: int, x: float, y: float, yaw: float = 0.0) -> None:
    """Add pallet ``index``: a stand, a deck with a load cell (touch sensor ``load<index>``)
    and its centre at world ``(x, y)``, turned by ``yaw`` radians about +z."""
    turn = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
    world = arena.worldbody
    world.add(
        "geom",
        name=f"stand{index}",
        type="box",
        pos=(x, y, STAND_HEIGHT / 2),
        quat=turn,
        size=(DECK_HALF - 0.01, DECK_HALF - 0.01, STAND_HEIGHT / 2),
        rgba=(0.35, 0.35, 0.38, 1),
    )
    deck = world.add("body", name=f"pallet{index}", pos=(x, y, STAND_HEIGHT), quat=turn)
    deck.add(
        "geom",
        name=f"deck{index}",
        type="box",
        pos=(0, 0, DECK_THICKNESS / 2),
        size=(DECK_HALF, DECK_HALF, DECK_THICKNESS / 2),
        rgba=(0.62, 0.48, 0.30, 1),
    )
    deck.add(
        "site",
        name=f"load{index}",
        type="box",
        pos=(0, 0, DECK_THICKNESS),
        size=(DECK_HALF, DECK_HALF, 0.004),
        rgba=(0, 0, 0, 0),
    )
    arena.sensor.add("touch", name=f"load{index}", site=f"load{index}")


def add_box(
    arena: mjcf.RootElement, index: int, half: float, colour: tuple[float, float, float], tag: str
) -> None:
    """Add box ``index`` (free, parked high until reset): a cube of half edge ``half`` m
    and :data:`BOX_MASS`, printed ``colour``, an RFID tag with value ``tag`` at its centre."""
    body = arena.worldbody.add("body", name=box_name(index), pos=(0, 0, half + 2.0 + index))
    body.add("freejoint", name=box_name(index))
    body.add(
        "geom",
        name=box_name(index),
        type="box",
        size=(half, half, half),
        mass=BOX_MASS,
        rgba=(*colour, 1),
        friction=(1.0, 0.01, 0.001),
        condim=4,
    )
    body.add("site", name=f"{TAG_PREFIX}{box_name(index)}:{tag}", size=(0.004,))


def add_assists(arena: mjcf.RootElement, boxes: int) -> None:
    """Add the grasp assist's welds between the robot's hands and ``boxes`` boxes."""
    robot = arena.find("attachment_frame", ROBOT_PREFIX.rstrip("/")).find_all("body")[0].root
    add_assist_welds(arena, robot, [box_name(i) for i in range(boxes)])


def _build(pallets: Sequence[str]) -> mjcf.RootElement:
    arena = build_arena(4, 1, robot_tile=(0, 0), outer_walls=False)
    arena.size.nconmax = 400
    for index in range(len(pallets)):
        add_pallet(arena, index, *pallet_xy(index))
        arena.worldbody.add(
            "site",
            name=f"{PLACE_TAG_PREFIX}{index}",
            type="cylinder",
            pos=(*stop_xy(index), 0.001),
            size=(0.03, 0.001),
            rgba=(0.9, 0.9, 0.9, 1),
        )
    colours = "".join(pallets)
    for index, colour in enumerate(colours):
        add_box(arena, index, BOX_EDGE / 2, LEGEND.colours[colour], colour)
    add_assists(arena, len(colours))
    return arena


def reset_looking(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    base: tuple[float, float, float],
    boxes: Sequence[Sequence[float]],
    ready: np.ndarray | None,
) -> tuple[Arms, np.ndarray]:
    """Reset a pallet scene: the base at ``base`` (world ``x``, ``y`` in metres, heading
    in radians), box ``i`` at ``boxes[i]`` (world position and quaternion, ``(7,)``), the
    torso lifted, the head on the faced pallet, the arms looking; then settle.

    This is the only time poses are written.

    Args:
        model: The compiled scene.
        data: Its simulation state.
        base: The base pose.
        boxes: Every box's free-joint pose.
        ready: The arms' nominal posture, ``None`` to compute it.

    Returns:
        The arm controller and the nominal posture (to pass to the next reset).
    """
    mujoco.mj_resetData(model, data)
    x, y, heading = base
    address = model.jnt_qposadr[list(model.jnt_type).index(mujoco.mjtJoint.mjJNT_FREE)]
    turn = (math.cos(heading / 2), 0.0, 0.0, math.sin(heading / 2))
    data.qpos[address : address + 7] = (x, y, 0.0, *turn)
    reset_to_home(model, data, ROBOT_PREFIX)
    posture = (("torso_lift", TORSO_LIFT), ("head_pan", HEAD_PAN), ("head_tilt", HEAD_TILT))
    for joint, value in posture:
        data.qpos[model.joint(ROBOT_PREFIX + joint).qposadr[0]] = value
        data.ctrl[model.actuator(ROBOT_PREFIX + joint).id] = value
    for index, pose in enumerate(boxes):
        adr = model.joint(box_name(index)).qposadr[0]
        data.qpos[adr : adr + 7] = pose
    mujoco.mj_forward(model, data)
    arms = Arms(model, data, ROBOT_PREFIX)
    names = arms.kinematics.model
    for index, angle in enumerate(look_posture()):
        data.qpos[model.joint(ROBOT_PREFIX + names.joint(index).name).qposadr[0]] = angle
    mujoco.mj_forward(model, data)
    arms.reference = arms.io.joint_positions()
    ready = ready_posture(arms.kinematics) if ready is None else ready
    arms.nominal_posture = ready
    arms.hold()
    for _ in range(round(SETTLE_SECONDS / model.opt.timestep)):
        mujoco.mj_step(model, data)
    return arms, ready


def world_to_base(odometry: Odometry, xy: Sequence[float], z: float) -> np.ndarray:
    """World point ``(x, y)`` at height ``z`` in the base frame by odometry, ``(3,)`` m."""
    dx, dy = np.subtract(xy, (odometry.x, odometry.y))
    cos, sin = math.cos(odometry.heading), math.sin(odometry.heading)
    return np.array([cos * dx + sin * dy, -sin * dx + cos * dy, z])


def look(arms: Arms) -> ArmResult:
    """Bring the working arm to the looking posture, rising clear of the stacks first
    (a held box hangs beside the head camera's view of the faced pallet, above the
    stacks, and must stay held)."""
    holding = (WORK_SIDE,) if arms.held[WORK_SIDE] is not None else ()
    arms.kinematics.set_torso_lift(arms.io.torso_lift())
    rise = CLEAR_HEIGHT - arms.kinematics.hand_pose(WORK_SIDE, arms.reference)[0][2]
    phases = [MovePhase(lambda a: _with_arm(a.reference, look_posture()), holding=holding)]
    if rise > 0:
        up = np.array([0.0, 0.0, rise])
        phases.insert(0, MovePhase(lambda a: a.line_path(WORK_SIDE, up), holding=holding))
    return run_phases(arms, phases, POSTURE_BUDGET)


class GreenBoxScene:
    """The compiled aisle of one instance's pallets, with the robot's skill stacks.

    Args:
        pallets: The start stacks, one string of colour codes per pallet, bottom first.

    Raises:
        ValueError: If a colour is not in :data:`LEGEND` or there are too many pallets.
    """

    def __init__(self, pallets: Sequence[str]) -> None:
        unknown = sorted({c for stack in pallets for c in stack} - set(LEGEND.colours))
        if unknown:
            raise ValueError(
                f"colour {unknown[0]!r} has no printed colour; the aisle prints "
                f"{', '.join(LEGEND.colours)}"
            )
        if len(pallets) > MAX_PALLETS:
            raise ValueError(f"at most {MAX_PALLETS} pallets fit the aisle, got {len(pallets)}")
        self.pallets = tuple(pallets)
        arena = _build(self.pallets)
        self.model = mujoco.MjModel.from_xml_string(arena.to_xml_string(), arena.get_assets())
        self.data = mujoco.MjData(self.model)
        self._ready: np.ndarray | None = None
        self.arms: Arms | None = None
        self.odometry: Odometry | None = None
        self.runner: SkillRunner | None = None

    def reset(self, robot_at: int) -> None:
        """Reset: boxes on their pallets, the robot at stop ``robot_at`` looking, settled.

        This is the only time poses are written.
        """
        x, y = stop_xy(robot_at)
        poses = []
        for index, stack in enumerate(self.pallets):
            px, py = pallet_xy(index)
            for height in range(len(stack)):
                poses.append((px, py, DECK_TOP + BOX_EDGE * (height + 0.5), 1.0, 0.0, 0.0, 0.0))
        self.arms, self._ready = reset_looking(
            self.model, self.data, (x, y, 0.0), poses, self._ready
        )
        base_io = BaseIO(self.model, self.data, ROBOT_PREFIX)
        self.odometry = Odometry(base_io, x, y)
        self.runner = SkillRunner(self.model, self.data, base_io)

    def load_cells(self) -> list[str]:
        """Names of the pallets' load cell sensors, first pallet first."""
        return [f"load{i}" for i in range(len(self.pallets))]

    def box_weight(self) -> float:
        """Weight of one box, newtons."""
        return BOX_MASS * float(-self.model.opt.gravity[2])

    def pallet_in_base(self, index: int) -> np.ndarray:
        """Pallet ``index``'s deck centre ``(x, y, z)`` in the base frame, by odometry, m."""
        return world_to_base(self.odometry, pallet_xy(index), DECK_TOP)

    def look(self) -> ArmResult:
        """Bring the working arm to the looking posture, rising clear of the stacks first
        (a held box hangs beside the head camera's view of the faced pallet, above the
        stacks, and must stay held)."""
        return look(self.arms)


def _with_arm(reference: np.ndarray, posture: np.ndarray) -> np.ndarray:
    """``reference`` with the working arm's joints from ``posture``."""
    target = np.array(reference)
    target[0:7] = posture[0:7]
    return target
