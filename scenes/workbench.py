"""Test fixtures for the arm skills: the robot in front of a table, with objects and fixtures.

The robot stands at ``ROBOT_POSITION`` facing +x. Everything is specified in the robot's *base
frame* (origin on the floor between the wheels, +x forward, +y left), which at reset coincides
with the world frame shifted by ``ROBOT_POSITION``. The scene has a table, free objects (blocks,
tags, boxes, marker, eraser), and optional fixtures (ink whiteboard, button, lidded box,
pallets) built by ``scenes.fixtures`` and ``scenes.ink_board``.
"""

import dataclasses
from collections.abc import Callable

import mujoco
import numpy as np
from dm_control import mjcf

from robot_model.home import reset_to_home
from scenes.arena import ROBOT_PREFIX, build_arena
from scenes.fixtures import ButtonMechanism, LidBoxSpec, add_button, add_lid_box, add_pallet
from scenes.ink_board import (
    BoardSpec,
    InkBoard,
    add_eraser,
    add_ink_board,
    add_marker,
    is_ink_pixel,
    remove_ink_pixels,
)
from scenes.render_twin import RenderTwin
from skills.arm.arms import Arms, SceneMechanism
from skills.arm.grasp import FINGER_INNER_OFFSET, grip
from skills.arm.grasp_assist import add_assist_welds
from skills.arm.ik import SIDES, ArmKinematics, HandTarget, top_down_rotation

ROBOT_POSITION: np.ndarray = np.array([0.5, 0.5, 0.0])
"""World position of the robot's base frame origin at reset, in metres."""

TORSO_LIFT: float = 0.2
"""Torso lift of the robot in the workbench, in metres (shoulders 0.75 m above the floor)."""

HEAD_TILT: float = 0.4
"""Head tilt of the robot in the workbench, in radians (down: the head camera sees the board
and the table's near half)."""

TABLE_HEIGHT: float = 0.40
"""Height of the table top above the floor, in metres."""

TABLE_X: tuple[float, float] = (0.28, 0.62)
"""Near and far edges of the table along the base x axis, in metres."""

TABLE_HALF_WIDTH: float = 0.5
"""Half the table's extent along the base y axis, in metres."""

READY_HAND: tuple[float, float, float] = (0.34, 0.2, 0.55)
"""Left hand position of the ready posture (the right one is mirrored), base frame, metres."""


@dataclasses.dataclass(frozen=True)
class FreeObject:
    """A box-shaped free object.

    Attributes:
        name: Body name (also the geom's).
        half_size: Half extents ``(x, y, z)`` in its own frame, in metres.
        position: Centre in the base frame at reset, in metres.
        yaw: Rotation about +z at reset, in radians.
        mass: Mass, in kilograms.
        rgba: Colour.
    """

    name: str
    half_size: tuple[float, float, float]
    position: tuple[float, float, float]
    yaw: float = 0.0
    mass: float = 0.1
    rgba: tuple[float, float, float, float] = (0.8, 0.3, 0.2, 1.0)


def block(name: str, x: float, y: float, yaw: float = 0.0, edge: float = 0.04) -> FreeObject:
    """A cubic block of ``edge`` metres resting on the table at ``(x, y)`` (base frame)."""
    half = edge / 2
    return FreeObject(name, (half, half, half), (x, y, TABLE_HEIGHT + half), yaw, 0.08)


def tag(name: str, x: float, y: float, yaw: float = 0.0) -> FreeObject:
    """A name-tag-sized card (6 x 3 x 2 cm) lying on the table at ``(x, y)`` (base frame)."""
    return FreeObject(
        name, (0.015, 0.03, 0.01), (x, y, TABLE_HEIGHT + 0.01), yaw, 0.03, (0.9, 0.9, 0.3, 1)
    )


def _add_free_object(worldbody: mjcf.Element, item: FreeObject) -> None:
    position = ROBOT_POSITION + np.array(item.position)
    body = worldbody.add("body", name=item.name, pos=position, euler=(0.0, 0.0, item.yaw))
    body.add("freejoint", name=item.name)
    body.add(
        "geom",
        name=item.name,
        type="box",
        size=item.half_size,
        mass=item.mass,
        rgba=item.rgba,
        friction=(1.0, 0.01, 0.001),
        condim=4,
    )


def build_workbench_mjcf(
    objects: tuple[FreeObject, ...] = (),
    table: bool = True,
    board: BoardSpec | None = None,
    button: tuple[float, float, float] | None = None,
    lid_box: LidBoxSpec | None = None,
    pallets: tuple[tuple[str, tuple[float, float, float], tuple[float, float, float]], ...] = (),
) -> mjcf.RootElement:
    """Builds the MJCF of the workbench around the robot.

    Args:
        objects: Free objects of the scene.
        table: Whether to add the table.
        board: The whiteboard's grid, or None for no board; with a board come a marker and
            an eraser (parked on the floor behind the robot until ``Workbench.hold_tool``).
        button: Top centre of a push button's cap, base frame, or None.
        lid_box: A box with a hinged lid, or None.
        pallets: ``(name, top centre, half size)`` of fixed pallets, base frame.

    Returns:
        The root element, with the GraspAssist welds of every graspable body.
    """
    arena = build_arena(2, 2, robot_tile=(0, 0), outer_walls=False)
    arena.size.nconmax = 400
    if table:
        x0, x1 = TABLE_X
        arena.worldbody.add(
            "geom",
            name="table",
            type="box",
            pos=ROBOT_POSITION + np.array([(x0 + x1) / 2, 0.0, TABLE_HEIGHT / 2]),
            size=((x1 - x0) / 2, TABLE_HALF_WIDTH, TABLE_HEIGHT / 2),
            rgba=(0.55, 0.42, 0.30, 1),
        )
    for item in objects:
        _add_free_object(arena.worldbody, item)
    graspable = [item.name for item in objects]
    for name, centre, half_size in pallets:
        add_pallet(arena.worldbody, name, centre, half_size, ROBOT_POSITION)
    if button is not None:
        add_button(arena.worldbody, np.array(button), ROBOT_POSITION)
    if lid_box is not None:
        add_lid_box(arena.worldbody, lid_box, ROBOT_POSITION)
    if board is not None:
        add_ink_board(arena.worldbody, board, ROBOT_POSITION)
        add_marker(arena.worldbody, ROBOT_POSITION + np.array([-0.5, 0.3, 0.01]))
        add_eraser(arena.worldbody, ROBOT_POSITION + np.array([-0.5, -0.3, 0.02]))
        graspable += ["marker", "eraser"]
    robot = arena.find("attachment_frame", ROBOT_PREFIX.rstrip("/")).find_all("body")[0].root
    add_assist_welds(arena, robot, graspable)
    return arena


def add_video_camera(
    worldbody: mjcf.Element,
    name: str,
    position: tuple[float, float, float],
    target: tuple[float, float, float],
    fovy: float = 45.0,
) -> None:
    """Adds a fixed scene camera for videos, looking from ``position`` at ``target``.

    Args:
        worldbody: The scene's worldbody.
        name: The camera's name (a stage lists it in ``video_cameras``).
        position: Camera position in the base frame at reset, metres.
        target: Point it looks at, base frame at reset, metres (not straight below it).
        fovy: Vertical field of view, degrees.
    """
    forward = np.asarray(target, dtype=float) - np.asarray(position, dtype=float)
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    worldbody.add(
        "camera",
        name=name,
        pos=ROBOT_POSITION + np.asarray(position, dtype=float),
        xyaxes=(*right, *up),
        fovy=fovy,
    )


def ready_posture(
    kinematics: ArmKinematics, hand: tuple[float, float, float] = READY_HAND
) -> np.ndarray:
    """Returns the ready posture: both hands above the table's near edge, pointing down.

    Args:
        kinematics: The arm model, at the workbench torso lift.
        hand: The left hand's position, base frame, metres (the right one mirrored).

    Returns:
        Joint positions, shape (14,), in radians.
    """
    x, y, z = hand
    seed = np.array([-0.5, 0.0, 0.0, -1.2, 0.0, 1.7, 0.0] * 2)
    targets = {
        side: HandTarget(np.array([x, sign * y, z]), top_down_rotation(np.pi / 2))
        for side, sign in zip(SIDES, (1.0, -1.0), strict=True)
    }
    return kinematics.solve(targets, seed)


def make_workbench(
    objects: tuple[FreeObject, ...] = (),
    table: bool = True,
    board: BoardSpec | None = None,
    button: tuple[float, float, float] | None = None,
    lid_box: LidBoxSpec | None = None,
    pallets: tuple[tuple[str, tuple[float, float, float], tuple[float, float, float]], ...] = (),
) -> "Workbench":
    """Builds and compiles a workbench with its mechanisms (ink board, button counter).

    Args: as ``build_workbench_mjcf``.

    Returns:
        The workbench, reset (robot ready, tools not yet in hand).
    """
    mechanisms = []
    if board is not None:
        mechanisms.append(lambda model, render: InkBoard(model, board, ROBOT_POSITION, render))
    if button is not None:
        mechanisms.append(lambda model, _: ButtonMechanism(model))
    arena = build_workbench_mjcf(objects, table, board, button, lid_box, pallets)
    return Workbench(arena, tuple(mechanisms))


class Workbench:
    """A compiled workbench scene with the robot's arm controller, reset to the ready posture.

    Args:
        arena: The MJCF from ``build_workbench_mjcf`` with any fixtures added.
        mechanisms: Builders of the scene mechanisms, called with the compiled physics model
            and the render model.
        posture: The scene's nominal arm posture (14,) from the arm model at the workbench's
            torso lift; the arms start in it at every reset.
    """

    def __init__(
        self,
        arena: mjcf.RootElement,
        mechanisms: tuple[Callable[[mujoco.MjModel, mujoco.MjModel], SceneMechanism], ...] = (),
        posture: Callable[[ArmKinematics], np.ndarray] = ready_posture,
    ) -> None:
        assets = arena.get_assets()
        self.render_model = mujoco.MjModel.from_xml_string(arena.to_xml_string(), assets)
        """The model cameras and videos draw: the physics model with the ink pixels."""
        self.model = self.render_model
        """The physics model: the ink pixels left out (:mod:`scenes.render_twin`)."""
        self._twin: RenderTwin | None = None
        if remove_ink_pixels(arena):
            self.model = mujoco.MjModel.from_xml_string(arena.to_xml_string(), assets)
            self._twin = RenderTwin(self.model, self.render_model, is_ink_pixel)
        self.data = mujoco.MjData(self.model)
        self.mechanisms: tuple[SceneMechanism, ...] = tuple(
            build(self.model, self.render_model) for build in mechanisms
        )
        self._posture = posture
        self._ready: np.ndarray | None = None
        self.arms: Arms | None = None
        self.reset()

    def reset(self) -> Arms:
        """Resets the scene: objects at their initial poses, robot ready; returns new ``Arms``."""
        model, data = self.model, self.data
        mujoco.mj_resetData(model, data)
        reset_to_home(model, data, ROBOT_PREFIX)
        lift = model.joint(f"{ROBOT_PREFIX}torso_lift")
        data.qpos[lift.qposadr[0]] = TORSO_LIFT
        data.ctrl[model.actuator(f"{ROBOT_PREFIX}torso_lift").id] = TORSO_LIFT
        tilt = model.joint(f"{ROBOT_PREFIX}head_tilt")
        data.qpos[tilt.qposadr[0]] = HEAD_TILT
        data.ctrl[model.actuator(f"{ROBOT_PREFIX}head_tilt").id] = HEAD_TILT
        if self._ready is None:
            self._ready = self._posture(ArmKinematics(TORSO_LIFT))
        for mechanism in self.mechanisms:
            reset = getattr(mechanism, "reset", None)
            if reset is not None:
                reset()
        mujoco.mj_forward(model, data)
        self.arms = Arms(model, data, ROBOT_PREFIX, self.mechanisms)
        self.arms.nominal_posture = self._ready
        self._set_arm_joints(self._ready)
        return self.arms

    def _set_arm_joints(self, q: np.ndarray) -> None:
        model, data, arms = self.model, self.data, self.arms
        names = arms.kinematics.model
        for index in range(14):
            joint = model.joint(ROBOT_PREFIX + names.joint(index).name)
            data.qpos[joint.qposadr[0]] = q[index]
        mujoco.mj_forward(model, data)
        arms.reference = arms.io.joint_positions()
        arms.hold()
        mujoco.mj_forward(model, data)

    def hold_tool(self, body: str, side: str, depth: float, half_width: float) -> None:
        """Reset-time helper: puts a tool between a hand's open fingers and grips it.

        The tool's z axis is aligned with the hand's z axis (so its -z end points out along
        the fingers) with its origin ``depth`` metres beyond the hand site; then the gripper
        closes until both fingertips touch (``grasp.grip``).

        Args:
            body: Name of the tool's free body.
            side: The hand.
            depth: Distance of the tool origin beyond the hand site along the fingers, metres.
            half_width: Half the tool's width across the fingers, in metres.

        Raises:
            RuntimeError: If the hand does not end up holding the tool.
        """
        model, data = self.model, self.data
        site = data.site(f"{ROBOT_PREFIX}{side}_hand")
        rotation = np.array(site.xmat).reshape(3, 3)
        quaternion = np.zeros(4)
        mujoco.mju_mat2Quat(quaternion, rotation.ravel())
        joint = model.joint(body)
        data.qpos[joint.qposadr[0] : joint.qposadr[0] + 3] = site.xpos - depth * rotation[:, 2]
        data.qpos[joint.qposadr[0] + 3 : joint.qposadr[0] + 7] = quaternion
        opening = half_width - FINGER_INNER_OFFSET - 0.0003
        for finger in ("a", "b"):
            finger_joint = model.joint(f"{ROBOT_PREFIX}{side}_finger_{finger}")
            data.qpos[finger_joint.qposadr[0]] = opening
        self.arms.io.command_gripper(side, opening)
        mujoco.mj_forward(model, data)
        result = grip(self.arms, side)
        if not result.done:
            raise RuntimeError(f"the {side} hand did not grip the {body}: {result.result.reason}")

    def render_data(self, data: mujoco.MjData | None = None) -> mujoco.MjData:
        """Return the data of :attr:`render_model` showing ``data`` (the workbench's own
        unless given); the render twin's data, or ``data`` itself without ink pixels."""
        data = self.data if data is None else data
        return data if self._twin is None else self._twin.data(data)

    def mechanism(self, kind: type) -> SceneMechanism:
        """Returns the scene's mechanism of a type (``InkBoard``, ``ButtonMechanism``).

        Raises:
            KeyError: If the scene has none.
        """
        for mechanism in self.mechanisms:
            if isinstance(mechanism, kind):
                return mechanism
        raise KeyError(f"the workbench has no {kind.__name__}")

    def object_pose(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """Ground truth for tests: an object's centre and rotation (3, 3) in the base frame.

        The base is held still during arm skills, so the base frame is its reset pose.
        """
        body = self.data.body(name)
        return np.array(body.xpos) - ROBOT_POSITION, np.array(body.xmat).reshape(3, 3)
