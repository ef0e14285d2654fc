"""How far an arm keeps from the perceived blocks along a planned motion.

The robot checks a motion before it makes it, with its own arm model
(:class:`skills.arm.ik.ArmKinematics`: forward kinematics over the fourteen arm joints)
and the blocks its head camera saw (:class:`perception.objects.SeenObject` boxes): each
collision geom of the arm from the elbow out is covered by spheres
(:func:`cover_spheres`), and the clearance of a joint path is the least distance of
any sphere from any block's box, over configurations sampled along the path at most
:data:`SAMPLE_STEP` apart. Joint moves are straight lines in joint space
(:class:`skills.arm.trajectory.JointTrajectory`), so the samples follow the reference
the servos track.
"""

from __future__ import annotations

from collections.abc import Sequence

import mujoco
import numpy as np

from perception.objects import SeenObject
from skills.arm.ik import SIDES, ArmKinematics

ARM_PARTS = ("elbow", "forearm", "wrist", "palm", "finger_a", "finger_b")
"""Geoms of one arm (``<side>_<part>``) checked against the blocks: the upper arm stays
at shoulder height, above every stack the hands reach."""
HAND_PARTS = ("palm", "finger_a", "finger_b")
"""Parts that reach in among the blocks of the stack they work on (not checked against
that stack)."""
SAMPLE_STEP = 0.03
"""Largest joint change between two checked configurations of a path, radians (the
fingertips move at most about 2 cm)."""


def cover_spheres(geom_type: int, size: np.ndarray) -> tuple[np.ndarray, float]:
    """Centres ``(K, 3)`` in the geom's frame and the radius (m) of spheres that cover a
    geom of MuJoCo type ``geom_type`` and ``size`` (its MuJoCo size parameters, m).

    Raises:
        ValueError: For a geom type other than a sphere, capsule, cylinder or box.
    """
    if geom_type == mujoco.mjtGeom.mjGEOM_SPHERE:
        return np.zeros((1, 3)), float(size[0])
    if geom_type == mujoco.mjtGeom.mjGEOM_CAPSULE:
        radius, half_length, axis = float(size[0]), float(size[1]), 2
    elif geom_type == mujoco.mjtGeom.mjGEOM_CYLINDER:
        return np.zeros((1, 3)), float(np.hypot(size[0], size[1]))
    elif geom_type == mujoco.mjtGeom.mjGEOM_BOX:
        axis = int(np.argmax(size[:3]))
        radius = float(np.hypot(*np.delete(size[:3], axis)))
        half_length = float(size[axis])
    else:
        raise ValueError(f"no sphere cover for geom type {geom_type}")
    count = int(np.ceil(2 * half_length / radius)) + 1
    centres = np.zeros((count, 3))
    centres[:, axis] = np.linspace(-half_length, half_length, count)
    return centres, radius


def box_distances(points: np.ndarray, box: SeenObject) -> np.ndarray:
    """Distances ``(K,)`` (m) of ``points`` ``(K, 3)`` from ``box``'s upright box (0 inside)."""
    return boxes_distances(points, [box])[0]


def boxes_distances(points: np.ndarray, boxes: Sequence[SeenObject]) -> np.ndarray:
    """Distances ``(B, K)`` (m) of ``points`` ``(K, 3)`` from each of the ``B`` ``boxes``'
    upright boxes (0 inside)."""
    offset = points[None] - np.array([box.position for box in boxes])[:, None]
    cos = np.array([np.cos(box.yaw) for box in boxes])[:, None]
    sin = np.array([np.sin(box.yaw) for box in boxes])[:, None]
    local = np.stack(
        [
            cos * offset[..., 0] + sin * offset[..., 1],
            -sin * offset[..., 0] + cos * offset[..., 1],
            offset[..., 2],
        ],
        axis=-1,
    )
    outside = np.maximum(np.abs(local) - np.array([box.half_size for box in boxes])[:, None], 0.0)
    return np.linalg.norm(outside, axis=-1)


class ArmClearance:
    """Clearance of each arm from boxes, through the robot's own arm model.

    Args:
        kinematics: The arm model (its torso lift as set for planning).
    """

    def __init__(self, kinematics: ArmKinematics) -> None:
        self.kinematics = kinematics
        model = kinematics.model
        self._geoms: dict[str, np.ndarray] = {}
        """Per side: the ids of the covered geoms, in ``ARM_PARTS`` order."""
        self._local: dict[str, list[np.ndarray]] = {}
        """Per side: the sphere centres of each covered geom, in the geom's frame."""
        self._radii: dict[str, np.ndarray] = {}
        """Per side: the radius of each sphere, m."""
        self._hand: dict[str, np.ndarray] = {}
        """Per side: whether each sphere covers a hand part."""
        for side in SIDES:
            geoms = [model.geom(f"{side}_{part}") for part in ARM_PARTS]
            covers = [cover_spheres(int(geom.type[0]), geom.size) for geom in geoms]
            self._geoms[side] = np.array([geom.id for geom in geoms])
            self._local[side] = [centres for centres, _ in covers]
            self._radii[side] = np.concatenate([np.full(len(c), r) for c, r in covers])
            self._hand[side] = np.concatenate(
                [
                    np.full(len(c), part in HAND_PARTS)
                    for (c, _), part in zip(covers, ARM_PARTS, strict=True)
                ]
            )

    def spheres(self, side: str, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Centres ``(K, 3)`` (base frame, m), radii ``(K,)`` and hand flags ``(K,)`` of the
        spheres covering ``side``'s arm at joints ``q`` ``(14,)``."""
        return self._centres(side, [q])[0], self._radii[side], self._hand[side]

    def _centres(self, side: str, samples: Sequence[np.ndarray]) -> np.ndarray:
        """The sphere centres ``(N, K, 3)`` of :meth:`spheres` at each of the ``N`` joint
        ``samples``, the forward kinematics one sample at a time and each geom's spheres
        placed for all samples at once."""
        poses = [self.kinematics.geom_poses(q, self._geoms[side]) for q in samples]
        positions = np.stack([position for position, _ in poses])
        rotations = np.stack([rotation for _, rotation in poses])
        rotations = rotations.reshape(*rotations.shape[:2], 3, 3).transpose(0, 1, 3, 2)
        return np.concatenate(
            [
                positions[:, index, None] + local @ rotations[:, index]
                for index, local in enumerate(self._local[side])
            ],
            axis=1,
        )

    def at(
        self,
        side: str,
        q: np.ndarray,
        blocks: Sequence[SeenObject],
        worked: Sequence[SeenObject] = (),
    ) -> float:
        """Least distance (m, negative when overlapping) of ``side``'s arm at ``q``
        ``(14,)`` from ``blocks``; the hand parts are not checked against ``worked`` (the
        stack the hand grasps from or puts onto), the rest of the arm is."""
        return self._least(side, [q], blocks, worked)

    def along(
        self,
        side: str,
        start: np.ndarray,
        path: np.ndarray,
        blocks: Sequence[SeenObject],
        worked: Sequence[SeenObject] = (),
    ) -> float:
        """Least clearance (m, :meth:`at`) of ``side``'s arm moving from ``start`` ``(14,)``
        through the joint waypoints ``path`` ``(K, 14)`` in straight joint-space lines."""
        samples, previous = [], np.asarray(start, dtype=float)
        for waypoint in np.atleast_2d(path):
            count = max(1, int(np.ceil(np.abs(waypoint - previous).max() / SAMPLE_STEP)))
            fractions = np.arange(1, count + 1) / count
            samples.extend(previous + fractions[:, None] * (waypoint - previous))
            previous = waypoint
        return self._least(side, samples, blocks, worked)

    def _least(
        self,
        side: str,
        samples: Sequence[np.ndarray],
        blocks: Sequence[SeenObject],
        worked: Sequence[SeenObject],
    ) -> float:
        """Least distance (m) of ``side``'s arm at any of the joints ``samples`` from
        ``blocks``, and but for its hand parts from ``worked``; inf for none."""
        if not samples:
            return np.inf
        centres = self._centres(side, samples).reshape(-1, 3)
        radii = np.tile(self._radii[side], len(samples))
        least = np.inf
        if blocks:
            least = float((boxes_distances(centres, blocks) - radii).min())
        if worked:
            arm = ~np.tile(self._hand[side], len(samples))
            distances = boxes_distances(centres[arm], worked) - radii[arm]
            least = min(least, float(distances.min()))
        return least
