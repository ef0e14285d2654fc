"""The robot's own model of its two arms: forward kinematics, mink IK and inverse dynamics.

The model is ``robot.xml`` with every joint removed except the fourteen arm joints, so the base,
wheels, torso, head and fingers are rigid and the base is fixed at the origin of the *base
frame* (+x forward, +y left, +z up, origin on the floor between the wheels). mink therefore
never moves the base: its configuration is over the arm joints only. The torso height is a
parameter of the model, set from the torso encoder before each solve.
"""

import dataclasses
import functools
import math
from collections import OrderedDict

import mink
import mujoco
import numpy as np

from robot_model import load_robot
from robot_model.specs import ARM_JOINT_SUFFIXES
from skills.arm.ik_qp import ik_velocity
from skills.errors import SkillParameterError, UnreachableTargetError

SIDES: tuple[str, str] = ("left", "right")
"""The two arms, in the order of their joints in a 14-vector."""

ARM_DOF: int = len(ARM_JOINT_SUFFIXES)
"""Joints per arm."""

TORSO_HEIGHT_AT_ZERO_LIFT: float = 0.55
"""Height of the shoulder line above the floor with the torso lift at 0, in metres."""

POSITION_TOLERANCE: float = 0.001
"""Largest hand position error of an IK solution, in metres."""

ORIENTATION_TOLERANCE: float = 0.01
"""Largest hand orientation error of an IK solution, in radians."""

IK_ITERATIONS: int = 150
"""Most differential-IK steps of one solve."""

IK_STEP: float = 0.1
"""Integration step of the differential IK, in (virtual) seconds."""

IK_JOINT_SPEED: float = 3.0
"""Joint velocity limit of the differential IK, in rad/(virtual) s: at most 0.3 rad a step."""

POSTURE_COST: float = 1e-2
"""Weight of the posture task (stay near the seed) relative to the hand frame tasks."""

SOLVE_CACHE_SIZE: int = 8192
"""Most IK solves (solutions and failures) remembered, keyed on their exact inputs: planners
check the ways they try, the skill then solves its own way again, and every move from the
looking posture tries some of the same poses."""

COLLISION_MARGIN: float = 0.02
"""Smallest distance kept between an arm and the body or the other arm, in metres."""

BODY_GEOMS: tuple[str, ...] = ("chest", "torso_column", "chassis", "head")
"""Robot geoms the arms must keep clear of."""

ARM_GEOMS: tuple[str, ...] = ("forearm", "wrist", "palm", "finger_a", "finger_b")
"""Geom name suffixes of one arm checked for collisions (the upper arm hangs from the
shoulder and cannot reach the body)."""


_IDENTITY = np.eye(3)
_ORTHONORMAL_TOLERANCE = 1e-6 + 1e-5 * _IDENTITY
"""Largest deviation of each entry of ``R @ R.T`` from the identity for ``R`` to count as a
rotation (``np.allclose(R @ R.T, I, atol=1e-6)``, written out: it is checked for every
IK waypoint)."""


@dataclasses.dataclass(frozen=True)
class HandTarget:
    """A pose of a hand frame (the ``<side>_hand`` site between the fingertips) in the base frame.

    The hand frame's -z axis points out of the palm along the fingers; the fingers close along
    its y axis.

    Attributes:
        position: Hand site position, shape (3,), in metres.
        rotation: Hand frame orientation, rotation matrix of shape (3, 3) (columns are the hand
            axes in the base frame).
    """

    position: np.ndarray
    rotation: np.ndarray

    def __post_init__(self) -> None:
        position = np.asarray(self.position, dtype=float)
        rotation = np.asarray(self.rotation, dtype=float)
        if position.shape != (3,) or rotation.shape != (3, 3):
            raise SkillParameterError("a hand target needs a (3,) position and a (3, 3) rotation")
        if not np.all(np.abs(rotation @ rotation.T - _IDENTITY) <= _ORTHONORMAL_TOLERANCE):
            raise SkillParameterError("a hand target rotation must be orthonormal")
        object.__setattr__(self, "position", position)
        object.__setattr__(self, "rotation", rotation)

    def shifted(self, offset: np.ndarray) -> "HandTarget":
        """Returns the same orientation at ``position + offset`` (offset in metres, base frame)."""
        return HandTarget(self.position + np.asarray(offset, dtype=float), self.rotation)


def line_targets(start: HandTarget, end: HandTarget, spacing: float) -> list[HandTarget]:
    """Returns hand targets along the straight line from ``start`` to ``end``, start excluded.

    Args:
        start: Where the line begins (the hand is already there).
        end: Where it ends; its orientation is kept along the whole line.
        spacing: Largest distance between consecutive targets, in metres, positive.

    Raises:
        SkillParameterError: If the spacing is not positive.
    """
    if spacing <= 0.0:
        raise SkillParameterError(f"spacing must be positive, got {spacing}")
    count = max(1, int(np.ceil(np.linalg.norm(end.position - start.position) / spacing)))
    return [
        HandTarget(start.position + (end.position - start.position) * k / count, end.rotation)
        for k in range(1, count + 1)
    ]


def hand_rotation(approach: np.ndarray, closing: np.ndarray) -> np.ndarray:
    """Returns the hand orientation that points the fingers along ``approach``.

    Args:
        approach: Direction the fingers point (the hand's -z axis), shape (3,), base frame.
        closing: Direction the fingers close along (the hand's y axis), shape (3,); it is made
            orthogonal to ``approach``.

    Returns:
        Rotation matrix of shape (3, 3).

    Raises:
        SkillParameterError: If the two directions are parallel or zero.
    """
    z_axis = -np.asarray(approach, dtype=float)
    z_norm = np.linalg.norm(z_axis)
    y_axis = np.asarray(closing, dtype=float)
    if z_norm == 0.0:
        raise SkillParameterError("the approach direction must not be zero")
    z_axis = z_axis / z_norm
    y_axis = y_axis - (y_axis @ z_axis) * z_axis
    y_norm = np.linalg.norm(y_axis)
    if y_norm < 1e-9:
        raise SkillParameterError("the closing direction must not be parallel to the approach")
    y_axis = y_axis / y_norm
    return np.column_stack([np.cross(y_axis, z_axis), y_axis, z_axis])


def top_down_rotation(yaw: float) -> np.ndarray:
    """Returns the orientation of a hand pointing straight down, closing along ``yaw``.

    Args:
        yaw: Heading of the closing axis in the base frame, in radians (0: closing along +x).
    """
    return _top_down_rotation(float(yaw), math.copysign(1.0, yaw)).copy()


@functools.lru_cache(maxsize=4096)
def _top_down_rotation(yaw: float, sign: float) -> np.ndarray:
    """:func:`top_down_rotation`, remembered by yaw and its sign (``0.0 == -0.0`` as a key,
    but their sines differ in sign); planners ask for a few yaws often."""
    return hand_rotation(np.array([0.0, 0.0, -1.0]), np.array([np.cos(yaw), np.sin(yaw), 0.0]))


_SOLVED: OrderedDict[bytes, np.ndarray | str] = OrderedDict()
"""Solution, or the message of the failure, by the exact inputs of an ``ArmKinematics``
solve, the least recently used first. Every arm model is compiled from the same XML
(:func:`_arm_only_mjcf`) and differs only in its torso lift, so a solve is a deterministic
function of the torso lift, the seed, the targets in order and whether collisions are
avoided."""


def _arm_only_model() -> mujoco.MjModel:
    """A fresh compiled arm-only model (each ``ArmKinematics`` changes its own)."""
    xml, assets = _arm_only_mjcf()
    return mujoco.MjModel.from_xml_string(xml, assets)


@functools.cache
def _arm_only_mjcf() -> tuple[str, dict]:
    """The arm-only model's XML and assets, built once (parsing the robot costs 0.2-0.6 s,
    and every scene reset makes new ``Arms``)."""
    robot = load_robot()
    arm_joints = {f"{side}_{suffix}" for side in SIDES for suffix in ARM_JOINT_SUFFIXES}
    for joint in robot.find_all("joint"):
        if joint.name not in arm_joints:
            joint.remove()
    for section in (robot.actuator, robot.sensor, robot.equality):
        for child in list(section.all_children()):
            child.remove()
    for geom in robot.find_all("geom"):
        geom.contype, geom.conaffinity = 1, 1
    robot.option.flag.contact = "disable"
    return robot.to_xml_string(), robot.get_assets()


class ArmKinematics:
    """Forward kinematics, IK and inverse dynamics of the arms, in the base frame.

    Joint vectors have shape (14,): the left arm's seven joints from the shoulder outward, then
    the right arm's (names in ``ARM_JOINT_SUFFIXES``).

    Args:
        torso_lift: Initial torso lift, in metres.
    """

    def __init__(self, torso_lift: float = 0.0) -> None:
        self.model = _arm_only_model()
        if self.model.nq != 2 * ARM_DOF:
            raise SkillParameterError(f"arm model has {self.model.nq} joints, expected 14")
        self._dynamics = mujoco.MjData(self.model)
        dynamics = self._dynamics
        self._inverse_views = (dynamics.qpos, dynamics.qvel, dynamics.qacc, dynamics.qfrc_inverse)
        """Views of the inverse dynamics' inputs and output in ``_dynamics`` (made once: they
        are read every control period)."""
        self._torso = self.model.body("torso").id
        self._torso_offset = np.array(self.model.body_pos[self._torso])
        self.configuration = mink.Configuration(self.model)
        self._hand_sites = {side: self.model.site(f"{side}_hand").id for side in SIDES}
        self._frame_tasks = {
            side: mink.FrameTask(f"{side}_hand", "site", 1.0, 1.0, lm_damping=1e-3)
            for side in SIDES
        }
        self._posture = mink.PostureTask(self.model, cost=POSTURE_COST)
        names = [self.model.joint(j).name for j in range(self.model.njnt)]
        self._limits = [
            mink.ConfigurationLimit(self.model),
            mink.VelocityLimit(self.model, dict.fromkeys(names, IK_JOINT_SPEED)),
        ]
        self._collision_limit = mink.CollisionAvoidanceLimit(
            self.model,
            [
                ([f"{side}_{g}" for side in SIDES for g in ARM_GEOMS], list(BODY_GEOMS)),
                ([f"left_{g}" for g in ARM_GEOMS], [f"right_{g}" for g in ARM_GEOMS]),
            ],
            minimum_distance_from_collisions=COLLISION_MARGIN,
            collision_detection_distance=COLLISION_MARGIN + 0.05,
        )
        self.lower = np.array(self.model.jnt_range[:, 0])
        self.upper = np.array(self.model.jnt_range[:, 1])
        self.set_torso_lift(torso_lift)

    def set_torso_lift(self, lift: float) -> None:
        """Sets the torso lift of the model, in metres (as read from the torso encoder)."""
        self.model.body_pos[self._torso] = self._torso_offset + np.array([0.0, 0.0, lift])

    def hand_pose(self, side: str, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Returns the hand site pose for joint positions ``q``.

        Args:
            side: ``"left"`` or ``"right"``.
            q: Arm joint positions, shape (14,), in radians.

        Returns:
            Position (3,) in metres and rotation matrix (3, 3), in the base frame.
        """
        data = self._dynamics
        data.qpos[:] = q
        mujoco.mj_kinematics(self.model, data)
        site = self._hand_sites[side]
        return np.array(data.site_xpos[site]), np.array(data.site_xmat[site]).reshape(3, 3)

    def geom_poses(self, q: np.ndarray, geoms: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Returns the poses of the arm model's geoms ``geoms`` (ids, shape (G,)) for joint
        positions ``q`` (14,): positions (G, 3) in metres and rotation matrices (G, 9) (row
        major), in the base frame."""
        data = self._dynamics
        data.qpos[:] = q
        mujoco.mj_kinematics(self.model, data)
        return data.geom_xpos[geoms], data.geom_xmat[geoms]

    def solve(
        self, targets: dict[str, HandTarget], seed: np.ndarray, avoid_collisions: bool = True
    ) -> np.ndarray:
        """Solves for joint positions that put each given hand at its target.

        Hands without a target stay near the seed (posture task). Differential IK: mink's QP
        (:func:`skills.arm.ik_qp.ik_velocity`) with the hand frame tasks, the posture task,
        joint position and velocity limits and, optionally, collision avoidance between the
        arms and the body, integrated until the hands are within ``POSITION_TOLERANCE`` and
        ``ORIENTATION_TOLERANCE``. A solve with the same inputs (torso lift, seed, targets,
        collision flag) as one of the last ``SOLVE_CACHE_SIZE`` (of any arm model) gives that
        one's outcome without iterating.

        Args:
            targets: Hand target by side, one or both sides.
            seed: Starting joint positions, shape (14,), in radians (the current encoders).
            avoid_collisions: Whether to keep the arms clear of the body and of each other.

        Returns:
            Joint positions, shape (14,), in radians, within the joint limits.

        Raises:
            SkillParameterError: If a side is unknown or no target is given.
            UnreachableTargetError: If the solve does not converge (target out of reach, or
                only reachable through a joint limit or a collision).
        """
        if not targets or not set(targets) <= set(SIDES):
            raise SkillParameterError(f"targets must be keyed by some of {SIDES}, got {targets}")
        seed = np.clip(np.asarray(seed, dtype=float), self.lower, self.upper)
        key = b"".join(
            [
                self.model.body_pos[self._torso].tobytes(),
                seed.tobytes(),
                bytes([avoid_collisions]),
                *(
                    side.encode() + t.position.tobytes() + t.rotation.tobytes()
                    for side, t in targets.items()
                ),
            ]
        )
        known = _SOLVED.get(key)
        if known is None:
            try:
                known = self._solve(targets, seed, avoid_collisions)
            except UnreachableTargetError as error:
                known = str(error)
            _SOLVED[key] = known
            if len(_SOLVED) > SOLVE_CACHE_SIZE:
                _SOLVED.popitem(last=False)
        else:
            _SOLVED.move_to_end(key)
        if isinstance(known, str):
            raise UnreachableTargetError(known)
        return known.copy()

    def _solve(
        self, targets: dict[str, HandTarget], seed: np.ndarray, avoid_collisions: bool
    ) -> np.ndarray:
        """The differential IK of :meth:`solve` from ``seed`` (within the joint limits).

        Raises:
            UnreachableTargetError: If the solve does not converge.
        """
        configuration = self.configuration
        configuration.update(seed)
        self._posture.set_target(seed)
        tasks = [self._posture]
        for side, target in targets.items():
            task = self._frame_tasks[side]
            task.set_target(
                mink.SE3.from_rotation_and_translation(
                    mink.SO3.from_matrix(target.rotation), target.position
                )
            )
            tasks.append(task)
        limits = [*self._limits, self._collision_limit] if avoid_collisions else self._limits
        for _ in range(IK_ITERATIONS):
            if self._converged(targets):
                return np.array(configuration.q)
            velocity = ik_velocity(configuration, tasks, IK_STEP, 1e-3, limits)
            configuration.integrate_inplace(velocity, IK_STEP)
        if self._converged(targets):
            return np.array(configuration.q)
        errors = {
            side: float(np.linalg.norm(self._frame_tasks[side].compute_error(configuration)[:3]))
            for side in targets
        }
        raise UnreachableTargetError(f"IK did not converge; hand position errors (m): {errors}")

    def _converged(self, targets: dict[str, HandTarget]) -> bool:
        for side in targets:
            error = self._frame_tasks[side].compute_error(self.configuration)
            if np.linalg.norm(error[:3]) > POSITION_TOLERANCE:
                return False
            if np.linalg.norm(error[3:]) > ORIENTATION_TOLERANCE:
                return False
        return True

    def feedforward_torques(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
        """Returns the joint torques that move the unloaded arms along a reference.

        Inverse dynamics of the robot's own model (gravity, inertia, joint damping), evaluated
        at the measured positions and the reference velocity and acceleration.

        Args:
            q: Measured joint positions, shape (14,), in radians.
            qd: Reference joint velocities, shape (14,), in rad/s.
            qdd: Reference joint accelerations, shape (14,), in rad/s^2.

        Returns:
            Joint torques, shape (14,), in newton-metres.
        """
        qpos, qvel, qacc, torques = self._inverse_views
        qpos[:] = q
        qvel[:] = qd
        qacc[:] = qdd
        mujoco.mj_inverse(self.model, self._dynamics)
        return torques.copy()
