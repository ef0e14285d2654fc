"""The inspection cell: three roller conveyors, lidded boxes, a button panel, the robot.

The robot stands at the workbench pose (:mod:`scenes.workbench`, facing +x) before three
parallel roller conveyors running along the base x axis at :data:`BELT_TOP`:

* the **incoming** belt on the base axis carries boxes towards the robot; the box at
  its near end stands at the inspection position (:data:`PICK_X`), the others queue
  behind it every :data:`PITCH` metres;
* the **Ok** belt on the left and the **NotOk** belt on the right carry boxes away;
  their position 0 is beside the inspection position.

Every roller is a hinge with its own velocity actuator; the boxes move only by contact
with turning rollers. The conveyor controller (:class:`Conveyor`, a scene mechanism
updated every control period) reads its own sensors only: light barriers (MuJoCo
rangefinders across the belts), the rollers' encoders and the buttons' switches.
Pressing ``next`` runs each outgoing belt whose position-0 barrier is broken on by one
pitch (encoder), and the incoming belt, when its inspection barrier is clear, until a
box breaks it. The ``rewind_ok`` / ``rewind_nok`` buttons run that belt, and the
incoming belt when its barrier is broken, one pitch backwards.

A box is four blue walls and a floor with a yellow lid hinged along its far top edge
(a stiff hinge holds it at any angle); inside stands its contents, a green (ok) or red
(nok) block, which only an open lid shows.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from dm_control import mjcf

from perception.box_inspection import CellLook, CellView
from perception.errors import FeatureNotSeenError
from perception.objects import ColourLegend, WorkRegion
from robot_model.home import ROBOT_PREFIX
from scenes.fixtures import LID_HINGE_FRICTION, add_button
from scenes.workbench import ROBOT_POSITION, Workbench, build_workbench_mjcf
from skills.arm.arms import Arms
from skills.arm.ik import HandTarget, hand_rotation
from skills.arm.lid import HAND_PITCH
from skills.arm.motion import MovePhase, run_phases
from skills.arm.result import ArmFailure, ArmResult, refused
from skills.errors import UnreachableTargetError

BELT_TOP = 0.40
"""Height of the rollers' tops above the floor, metres."""
PICK_X = 0.42
"""Base x of the inspection position and of the outgoing belts' position 0, metres."""
PITCH = 0.22
"""Distance between neighbouring box positions along a belt, metres."""
BELT_Y = {"in": 0.0, "ok": 0.16, "nok": -0.16}
"""Base y of each belt's axis, metres."""
BELT_END = PICK_X + 5.5 * PITCH
"""Far end of every belt, base x, metres (room for six boxes)."""
ROLLER_RADIUS = 0.015
"""Radius of a roller, metres."""
ROLLER_SPACING = 0.04
"""Distance between neighbouring rollers, metres."""
ROLLER_HALF_LENGTH = 0.06
"""Half the length of a roller, metres."""
BELT_SPEED = 0.15
"""Surface speed of a running belt, metres per second."""
ROLLER_ARMATURE = 0.002
"""Reflected inertia of a roller's drive, kg m^2 (a bare roller is too light for its
actuator's gain: a stop launched the boxes)."""
ROLLER_GAIN = 2.0
"""Velocity gain of a roller's actuator, N m s / rad."""
BOX_HALF = (0.06, 0.05, 0.04)
"""Half extents of a box's body, metres."""
LID_LIP = 0.03
"""Overhang of the lid beyond the box's near wall, metres."""
LID_HALF_THICKNESS = 0.004
"""Half the thickness of a lid, metres."""
WALL = 0.005
"""Thickness of a box's walls, metres."""
ITEM_HALF = 0.02
"""Half edge of the contents block, metres."""
BOX_MASS = 1.0
"""Mass of a box's body, kilograms."""
MAX_BOXES = 6
"""Most boxes a scene holds."""
BEAM_REACH = 0.10
"""A light barrier is broken when its ray meets something nearer than this, metres."""
BEAM_LEAD = 0.0015
"""How far the inspection barrier stands behind the pick pose's front edge, metres: a
box breaking it coasts on about this far while the rollers stop."""
ARRIVAL_TOLERANCE = 0.005
"""Largest distance of an arrived box's centre from its pick pose, metres."""
CONTROL_STEPS = 5
"""Physics steps per control period (10 ms), as the skills' runner."""
BUTTONS = {"next": (0.32, -0.40), "rewind_ok": (0.32, 0.40), "rewind_nok": (0.24, -0.40)}
"""Base ``(x, y)`` of each button of the panel, metres."""
BUTTON_TOP = 0.42
"""Height of the buttons' caps above the floor, metres."""
HEAD_TILT = 0.85
"""Head tilt of the robot looking at the belts, radians (down)."""
LOOK_ARM = (0.1, 1.5, 0.0, -2.0, 0.0, 1.0, 0.0)
"""Left arm joints of the looking posture (arms spread to the sides, out of the head
camera's view), radians; the right arm mirrors them."""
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
REGION = WorkRegion(BELT_TOP, (PICK_X - 0.1, PICK_X + 0.12), (-0.26, 0.26))
"""The belts' near ends as the detector's work region: position 0 of each belt, short
of the queue (a queued box's lid would touch an open lid in the image)."""


CELL_LOOK = CellLook(
    inspection=(PICK_X, BELT_Y["in"]),
    outgoing=((PICK_X, BELT_Y["ok"]), (PICK_X, BELT_Y["nok"])),
    closed_top=BELT_TOP + 2 * BOX_HALF[2] + 2 * LID_HALF_THICKNESS,
)
"""Where perception finds the cell's places (:func:`perception.box_inspection.read_cell`)."""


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
    return np.array([PICK_X + position * PITCH, BELT_Y[belt], BELT_TOP + BOX_HALF[2]])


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


LID_APPROACH = (-0.08, 0.12)
"""Offset ``(x, z)`` from the lip of the hand's pose before a lid skill, metres: in
front of and above the box, so the lid skill's approach comes down in front of it
instead of sweeping through it."""
APPROACH_BUDGET = 3.0
"""Simulated-time budget of the move before a lid skill, seconds."""


def approach_lid(arms: Arms, lip: np.ndarray, side: str) -> ArmResult:
    """Bring ``side``'s hand in front of and above a lid's lip, pointing as the lid
    skills (:mod:`skills.arm.lid`) point it; refused ``UNREACHABLE`` before moving.

    Args:
        arms: The arm controller.
        lip: ``(3,)`` the lid's lip midpoint (underside, closed), base frame, metres.
        side: The hand.
    """
    approach = np.array([np.cos(HAND_PITCH), 0.0, -np.sin(HAND_PITCH)])
    rotation = hand_rotation(approach, np.array([0.0, 1.0, 0.0]))
    offset = np.array([LID_APPROACH[0], 0.0, LID_APPROACH[1]])
    try:
        target = arms.solve({side: HandTarget(np.asarray(lip, dtype=float) + offset, rotation)})
    except UnreachableTargetError as error:
        return refused(ArmFailure.UNREACHABLE, str(error))
    return run_phases(arms, [MovePhase(target)], APPROACH_BUDGET)


def _materials(root: mjcf.RootElement) -> None:
    for name, rgb in RGB.items():
        root.asset.add("material", name=name, rgba=(*rgb, 1), specular=0.0)
    root.asset.add("material", name="roller", rgba=(0.55, 0.55, 0.57, 1))
    root.asset.add("material", name="frame", rgba=(0.35, 0.35, 0.38, 1))


def _add_belt(worldbody: mjcf.Element, root: mjcf.RootElement, belt: str) -> None:
    y = BELT_Y[belt]
    start = PICK_X - BOX_HALF[0] - 0.02
    count = int((BELT_END - start) / ROLLER_SPACING) + 1
    for index in range(count):
        x = start + index * ROLLER_SPACING
        position = ROBOT_POSITION + np.array([x, y, BELT_TOP - ROLLER_RADIUS])
        body = worldbody.add("body", name=f"{belt}_roller_{index}", pos=position)
        body.add(
            "joint",
            name=f"{belt}_roller_{index}",
            type="hinge",
            axis=(0, 1, 0),
            damping=0.01,
            armature=0.002,
        )
        body.add(
            "geom",
            type="cylinder",
            fromto=(0, -ROLLER_HALF_LENGTH, 0, 0, ROLLER_HALF_LENGTH, 0),
            size=(ROLLER_RADIUS,),
            mass=0.05,
            material="roller",
            friction=(1.0, 0.01, 0.001),
        )
        root.actuator.add(
            "velocity",
            name=f"{belt}_roller_{index}",
            joint=f"{belt}_roller_{index}",
            kv=ROLLER_GAIN,
        )
    for sign in (-1, 1):
        worldbody.add(
            "geom",
            name=f"{belt}_rail_{sign}",
            type="box",
            material="frame",
            pos=ROBOT_POSITION
            + np.array([0.5 * (start + BELT_END), y + sign * (ROLLER_HALF_LENGTH + 0.005), 0.2]),
            size=(0.5 * (BELT_END - start) + 0.02, 0.004, BELT_TOP / 2 - 0.01),
            contype=0,
            conaffinity=0,
        )


def _add_beam(
    worldbody: mjcf.Element, root: mjcf.RootElement, name: str, x: float, y: float, toward: float
) -> None:
    """A light barrier at base ``(x, y)``, box mid-height, shining along ``toward`` * +y."""
    position = ROBOT_POSITION + np.array([x, y, BELT_TOP + BOX_HALF[2]])
    zaxis = (0, toward, 0)
    worldbody.add("site", name=f"beam_{name}", pos=position, zaxis=zaxis, size=(0.004,), group=4)
    root.sensor.add("rangefinder", name=f"beam_{name}", site=f"beam_{name}")


def _add_box(worldbody: mjcf.Element, index: int) -> None:
    half_x, half_y, half_z = BOX_HALF
    name = f"box_{index}"
    body = worldbody.add("body", name=name, pos=ROBOT_POSITION + np.array([2.0 + index, 2.0, 0.1]))
    body.add("freejoint", name=name)
    walls = (
        ((0.0, 0.0, -half_z + WALL / 2), (half_x, half_y, WALL / 2)),
        ((half_x - WALL / 2, 0.0, 0.0), (WALL / 2, half_y, half_z)),
        ((-half_x + WALL / 2, 0.0, 0.0), (WALL / 2, half_y, half_z)),
        ((0.0, half_y - WALL / 2, 0.0), (half_x, WALL / 2, half_z)),
        ((0.0, -half_y + WALL / 2, 0.0), (half_x, WALL / 2, half_z)),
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
        pos=(half_x - WALL - ITEM_HALF - 0.005, 0.0, -half_z + WALL + ITEM_HALF),
        size=(ITEM_HALF, ITEM_HALF, ITEM_HALF),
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


def build_inspect_mjcf(boxes: int) -> mjcf.RootElement:
    """Return the MJCF of the inspection cell with ``boxes`` boxes parked off the belts."""
    arena = build_workbench_mjcf(table=False)
    arena.size.nconmax = 600
    arena.visual.quality.offsamples = 0
    _materials(arena)
    body = arena.worldbody
    for belt in BELT_Y:
        _add_belt(body, arena, belt)
    beam_x = PICK_X - BOX_HALF[0] + BEAM_LEAD
    _add_beam(body, arena, "in", beam_x, -0.08, 1.0)
    _add_beam(body, arena, "ok_0", PICK_X, 0.08, 1.0)
    _add_beam(body, arena, "nok_0", PICK_X, -0.08, -1.0)
    for name, (x, y) in BUTTONS.items():
        add_button(body, np.array([x, y, BUTTON_TOP]), ROBOT_POSITION, name=name)
    for index in range(boxes):
        _add_box(body, index)
    return arena


@dataclass
class _Run:
    """One belt's current run: the direction and when it ends.

    Attributes:
        direction: +1 carries boxes away from the robot, -1 towards it.
        until_travel: Belt travel that ends the run, metres (by the encoder), or ``None``.
        until_beam: Light barrier whose breaking ends the run, or ``None``.
        start_angle: The encoder's angle when the run began, radians.
        limit: Belt travel that ends the run in any case, metres.
    """

    direction: float
    until_travel: float | None = None
    until_beam: str | None = None
    start_angle: float = 0.0
    limit: float = 0.0


class Conveyor:
    """The belts' controller: buttons in, roller speeds out (see module doc).

    It senses the buttons' switches, the light barriers and the first roller's encoder
    of each belt, and commands every roller of a running belt at the belt speed.

    Args:
        model: The compiled cell.
    """

    def __init__(self, model: mujoco.MjModel) -> None:
        self._rollers = {
            belt: [
                model.actuator(f"{belt}_roller_{i}").id
                for i in range(model.nu)
                if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, f"{belt}_roller_{i}") >= 0
            ]
            for belt in BELT_Y
        }
        self._encoder = {belt: int(model.joint(f"{belt}_roller_0").qposadr[0]) for belt in BELT_Y}
        self._buttons = {name: int(model.joint(name).qposadr[0]) for name in BUTTONS}
        self._beams = {
            name: int(model.sensor_adr[model.sensor(f"beam_{name}").id])
            for name in ("in", "ok_0", "nok_0")
        }
        self.runs: dict[str, _Run] = {}
        self._pressed: dict[str, bool] = {}
        self.reset()

    def reset(self) -> None:
        """Stop every belt and forget the buttons."""
        self.runs = {}
        self._pressed = dict.fromkeys(BUTTONS, False)

    @property
    def idle(self) -> bool:
        """Whether every belt stands still."""
        return not self.runs

    def broken(self, data: mujoco.MjData, beam: str) -> bool:
        """Whether the light barrier ``beam`` (``in``, ``ok_0``, ``nok_0``) is broken."""
        distance = float(data.sensordata[self._beams[beam]])
        return 0.0 <= distance < BEAM_REACH

    def update(self, data: mujoco.MjData) -> None:
        """Start runs on button presses, end them on their events, drive the rollers."""
        for name, address in self._buttons.items():
            down = float(data.qpos[address]) <= -0.005
            if down and not self._pressed[name] and self.idle:
                self.start(data, name)
            self._pressed[name] = down
        for belt in list(self.runs):
            run = self.runs[belt]
            travel = abs(float(data.qpos[self._encoder[belt]]) - run.start_angle) * ROLLER_RADIUS
            if (
                (run.until_beam is not None and self.broken(data, run.until_beam))
                or (run.until_travel is not None and travel >= run.until_travel)
                or travel >= run.limit
            ):
                del self.runs[belt]
        for belt, actuators in self._rollers.items():
            run = self.runs.get(belt)
            speed = 0.0 if run is None else run.direction * BELT_SPEED / ROLLER_RADIUS
            data.ctrl[actuators] = speed

    def start(self, data: mujoco.MjData, button: str) -> None:
        """Start the runs of pressing ``button`` (what a press edge of its switch does)."""

        def run(belt: str, direction: float, beam: str | None = None) -> None:
            angle = float(data.qpos[self._encoder[belt]])
            travel = None if beam is not None else PITCH
            self.runs[belt] = _Run(direction, travel, beam, angle, 1.5 * PITCH)

        if button == "next":
            for belt in ("ok", "nok"):
                if self.broken(data, f"{belt}_0"):
                    run(belt, 1.0)
            if not self.broken(data, "in"):
                run("in", -1.0, beam="in")
            return
        belt = button.removeprefix("rewind_")
        run(belt, -1.0)
        if self.broken(data, "in"):
            run("in", 1.0)


class InspectScene(Workbench):
    """The compiled cell with ``boxes`` boxes, the robot looking at the belts.

    Args:
        boxes: How many boxes the scene holds (1 to :data:`MAX_BOXES`).
    """

    def __init__(self, boxes: int) -> None:
        if not 1 <= boxes <= MAX_BOXES:
            raise ValueError(f"a cell holds 1 to {MAX_BOXES} boxes, got {boxes}")
        self.boxes = boxes
        super().__init__(build_inspect_mjcf(boxes), (Conveyor,))
        self.conveyor: Conveyor = self.mechanisms[0]

    def reset(self) -> None:
        """Reset the robot to its looking posture, every box parked off the belts."""
        super().reset()
        model, data = self.model, self.data
        tilt = model.joint(f"{ROBOT_PREFIX}head_tilt")
        data.qpos[tilt.qposadr[0]] = HEAD_TILT
        data.ctrl[model.actuator(f"{ROBOT_PREFIX}head_tilt").id] = HEAD_TILT
        self._set_arm_joints(look_posture())

    def arrange(self, contents: tuple[str, ...]) -> None:
        """Reset with a box of each ``contents`` on the incoming belt, first at the
        inspection position, lids closed; the only time box poses are written.

        Raises:
            ValueError: If there are more contents than boxes, or one is unknown.
        """
        if len(contents) != self.boxes or any(c not in ("ok", "nok") for c in contents):
            raise ValueError(f"contents {contents!r} do not fill the {self.boxes} boxes")
        self.reset()
        model, data = self.model, self.data
        for index, content in enumerate(contents):
            joint = model.joint(f"box_{index}")
            address = joint.qposadr[0]
            data.qpos[address : address + 3] = ROBOT_POSITION + slot("in", index)
            data.qpos[address + 3 : address + 7] = (1.0, 0.0, 0.0, 0.0)
            model.geom_rgba[model.geom(f"box_{index}_item").id] = (*RGB[content], 1.0)
        data.qvel[:] = 0.0
        mujoco.mj_forward(model, data)

    def run_conveyor(self, button: str, budget_seconds: float = 3.0) -> float:
        """What a press of ``button`` does, without the robot's hand: start its runs,
        then step the physics (the conveyor updated every control period) until every
        belt stands still. For the scene's tests and benchmark.

        Returns:
            The simulated seconds the belts ran.

        Raises:
            ValueError: If ``button`` is not one of :data:`BUTTONS`.
            RuntimeError: If the belts still run after ``budget_seconds``.
        """
        if button not in BUTTONS:
            raise ValueError(f"no button {button!r}; buttons: {', '.join(BUTTONS)}")
        model, data = self.model, self.data
        start = data.time
        self.conveyor.start(data, button)
        while not self.conveyor.idle:
            if data.time - start > budget_seconds:
                raise RuntimeError(f"the belts still run after {budget_seconds} s")
            self.conveyor.update(data)
            mujoco.mj_step(model, data, nstep=CONTROL_STEPS)
        return float(data.time - start)
