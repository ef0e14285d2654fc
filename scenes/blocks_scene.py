"""The blocks world's table: the robot before a row of places holding named block stacks.

The robot stands at the workbench table (:mod:`scenes.workbench`); the table carries
a row of :data:`MAX_BLOCKS` places along the base y axis (enough for every block on
the table), each stack on one place, and a hand-over place in the middle of the row.
Each block is a cube printed in its own colour of the scene's legend (its name, as
the camera reads it) with an RFID tag at its centre (its name, as the hand's reader
reads it after a grasp).

Bodies at rest sleep (MuJoCo's sleeping islands): blocks nobody touches cost no
contact solving, and wake when a hand or another body touches them.

The robot looks at the table with its arms spread to the sides (:data:`LOOK_ARM`), so
the head camera sees every place; the arms come back there after every move.
"""

from __future__ import annotations

from collections.abc import Sequence

import mujoco
import numpy as np

from perception.kinematics import encoder_readings
from perception.objects import ColourLegend, WorkRegion, spread_colours
from perception.rfid import TAG_PREFIX
from robot_model.home import ROBOT_PREFIX
from scenes.errors import BeyondSceneError
from scenes.workbench import (
    ROBOT_POSITION,
    TABLE_HEIGHT,
    TABLE_X,
    FreeObject,
    Workbench,
    build_workbench_mjcf,
)
from skills.arm.arms import Arms
from skills.arm.ik import SIDES, HandTarget, line_targets
from skills.arm.motion import MovePhase, run_phases
from skills.arm.result import ArmFailure, ArmResult
from skills.errors import UnreachableTargetError

BLOCK_EDGE = 0.04
"""Edge of every block, metres."""
MAX_BLOCKS = 10
"""Most blocks a scene holds (the places of a wider row would be out of reach)."""
PLACE_X = 0.34
"""Distance of the row of places ahead of the base, metres (the hands' table band)."""
HAND_OVER_X = 0.30
"""Distance of the hand-over place ahead of the base, metres: 4 cm nearer than the row,
so a hand reaching down to it passes its forearm in front of the innermost places (at
the row's distance a forearm struck a four-high stack there); its block stands flush
with the table's near edge (the camera sees its top face only)."""
PLACES_HALF_SPAN = 0.36
"""The row runs from ``-PLACES_HALF_SPAN`` (right) to ``+PLACES_HALF_SPAN`` (left), m."""
HEAD_TILT = 0.75
"""Head tilt of the robot looking at the table, radians (down)."""
LOOK_ARM = (0.1, 1.5, 0.0, -2.0, 0.0, 1.0, 0.0)
"""Left arm joints (shoulder pitch, roll, yaw, elbow, forearm roll, wrist pitch, wrist
roll) of the looking posture, radians; the right arm mirrors them. The hand is out of
the head camera's view, 0.70 m high, above the tallest stack the hands reach."""
LOOK_HEIGHT = 0.70
"""Height a hand rises to, straight up, before swinging to the looking posture, m."""
LINE_SPACING = 0.03
"""Distance between the IK waypoints of the hands' straight moves here, metres (the arm
skills' default is 1 cm: three times the IK solves for lines no straighter to the eye)."""
RISE_JOINT_STEP = 0.3
"""Largest joint change between two waypoints of the rise (:data:`LINE_SPACING` apart),
radians: the rise stops before a waypoint where the IK turns the wrist over (such a flip
once made the rise last 7.9 s and spend the budget)."""
OUTWARD_Y = 0.40
"""Distance from the base axis beyond the row (its last place is at 0.36 m) to which a
hand that cannot rise above the stacks moves out before swinging to the looking posture,
metres."""
LOOK_BUDGET = 8.0
"""Simulated-time budget of going back to the looking posture, seconds."""
MIRRORED_JOINTS = (1, 2, 4, 6)
"""Arm joints whose sign flips from the left arm to the right."""
IMAGE_SIZE = (320, 240)
"""Width and height of the head camera's perception images, pixels."""
BLOCK_MASS = 0.08
"""Mass of a block, kilograms."""
HEAD_ASIDE = 0.45
"""Head pan of a look aside, radians (positive: left): panned this far the head camera
sees its half of the row up to ten blocks high and the hand-over place (the centred view
cuts a stack of two off on the outermost places, of five on their neighbours)."""
HEAD_SETTLED = 0.005
"""Largest head pan error, and change per control period, of a settled head, radians."""
HEAD_BUDGET = 2.0
"""Simulated-time budget of turning the head, seconds."""


def look_posture() -> np.ndarray:
    """Return the ``(14,)`` arm joints of the looking posture (left arm, then right)."""
    right = [(-a if i in MIRRORED_JOINTS else a) for i, a in enumerate(LOOK_ARM)]
    return np.array([*LOOK_ARM, *right])


def looking(side: str, q: np.ndarray) -> np.ndarray:
    """The joints ``q`` ``(14,)`` with ``side``'s arm in the looking posture."""
    arm = slice(0, 7) if side == SIDES[0] else slice(7, 14)
    target = np.array(q, dtype=float)
    target[arm] = look_posture()[arm]
    return target


def places() -> np.ndarray:
    """Return the ``(MAX_BLOCKS, 2)`` centres ``(x, y)`` of the stack places, metres.

    Half lie left of the base axis (the left hand's), half right (the right hand's),
    left to right; the middle of the row is the hand-over place (:func:`hand_over`).
    """
    ys = np.linspace(PLACES_HALF_SPAN, -PLACES_HALF_SPAN, MAX_BLOCKS + 1)
    ys = np.delete(ys, MAX_BLOCKS // 2)
    return np.column_stack([np.full(MAX_BLOCKS, PLACE_X), ys])


def hand_over() -> np.ndarray:
    """Return the ``(2,)`` hand-over place in front of the middle of the row, which both
    hands reach."""
    return np.array([HAND_OVER_X, 0.0])


def work_region() -> WorkRegion:
    """The table top as perception's work region (the arms' looking posture lies outside:
    the wrists stand 3 mm nearer than the table's edge, their blue rings once passed for
    a blue block when the region reached 4 cm nearer)."""
    half_span = PLACES_HALF_SPAN + BLOCK_EDGE
    return WorkRegion(TABLE_HEIGHT, TABLE_X, (-half_span, half_span))


def check_size(blocks: int) -> None:
    """Check that ``blocks`` blocks fit the table's row of places.

    Raises:
        BeyondSceneError: If there are more than :data:`MAX_BLOCKS` blocks.
    """
    if blocks > MAX_BLOCKS:
        raise BeyondSceneError(
            f"blocks with {blocks} blocks is beyond the MuJoCo table (a wider row of "
            f"places is out of the hands' reach); valid: 1 to {MAX_BLOCKS} blocks"
        )


def legend(names: Sequence[str]) -> ColourLegend:
    """The colour of each block, evenly spread hues in name order."""
    return ColourLegend(dict(zip(sorted(names), spread_colours(len(names)), strict=True)))


def smooth_prefix(start: np.ndarray, path: np.ndarray) -> np.ndarray:
    """The waypoints of ``path`` ``(K, 14)`` before its first joint step above
    :data:`RISE_JOINT_STEP` (from ``start`` ``(14,)``, radians)."""
    steps = np.abs(np.diff(np.vstack([start, path]), axis=0)).max(axis=1)
    jumps = np.flatnonzero(steps > RISE_JOINT_STEP)
    return path[: jumps[0]] if jumps.size else path


class HeadPhase:
    """Turns the head to a pan angle while the arms hold still; done once its encoder
    reads the angle and has stopped (:data:`HEAD_SETTLED`).

    Args:
        model: The compiled scene.
        data: Its simulation data.
        pan: The head pan to turn to, radians.
    """

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, pan: float) -> None:
        self.model, self.data, self.pan = model, data, pan
        joint = f"{ROBOT_PREFIX}head_pan"
        self._actuator = model.actuator(joint).id
        self._encoder = {joint: int(model.sensor(f"{joint}_encoder").adr[0])}
        self._last = np.inf

    def _reading(self) -> float:
        return next(iter(encoder_readings(self.model, self.data, self._encoder).values()))

    def begin(self, arms: Arms) -> None:
        """Commands the head servo to the pan angle."""
        self.data.ctrl[self._actuator] = self.pan
        self._last = np.inf

    def step(self, arms: Arms, elapsed: float) -> bool | ArmFailure:
        """Holds the arms; True once the head has settled at the angle."""
        arms.hold()
        reading = self._reading()
        moved, self._last = abs(reading - self._last), reading
        return abs(reading - self.pan) < HEAD_SETTLED and moved < HEAD_SETTLED


class BlocksScene(Workbench):
    """The compiled table with one block per name, the robot looking at it.

    Args:
        names: The block names (a scene is built per set of names).

    Raises:
        ValueError: If the names repeat or there are none.
        BeyondSceneError: If there are more than :data:`MAX_BLOCKS` names.
    """

    def __init__(self, names: Sequence[str]) -> None:
        self.names = tuple(sorted(names))
        if len(set(self.names)) != len(self.names) or not self.names:
            raise ValueError(f"block names must be distinct and not empty, got {names!r}")
        check_size(len(self.names))
        self.legend = legend(self.names)
        self.places = places()
        half = BLOCK_EDGE / 2
        blocks = tuple(
            FreeObject(
                name, (half, half, half), (*place, TABLE_HEIGHT + half), 0.0, BLOCK_MASS, (*rgb, 1)
            )
            for place, (name, rgb) in zip(self.places, self.legend.colours.items(), strict=False)
        )
        arena = build_workbench_mjcf(blocks)
        for name in self.names:
            arena.find("body", name).add("site", name=f"{TAG_PREFIX}{name}", size=(0.004,))
        super().__init__(arena)
        self.model.opt.enableflags |= int(mujoco.mjtEnableBit.mjENBL_SLEEP)

    def reset(self) -> None:
        """Reset the robot to its looking posture; blocks keep their compiled poses.

        The ready posture of the workbench stays the arms' nominal posture (IK retries
        start from it); the looking posture is where :meth:`look` parks them.
        """
        super().reset()
        model, data = self.model, self.data
        tilt = model.joint(f"{ROBOT_PREFIX}head_tilt")
        data.qpos[tilt.qposadr[0]] = HEAD_TILT
        data.ctrl[model.actuator(f"{ROBOT_PREFIX}head_tilt").id] = HEAD_TILT
        self._set_arm_joints(look_posture())
        self.arms.line_spacing = LINE_SPACING

    def arrange(self, stacks: Sequence[Sequence[str]]) -> None:
        """Reset the scene with ``stacks`` on places spread along the table, left first.

        This is the only time block poses are written.

        Raises:
            ValueError: If the stacks do not hold every block exactly once.
        """
        if sorted(b for s in stacks for b in s) != list(self.names):
            raise ValueError(f"stacks {stacks!r} do not hold the blocks {self.names}")
        self.reset()
        model, data = self.model, self.data
        spread = np.round(np.linspace(0, MAX_BLOCKS - 1, len(stacks) + 2)[1:-1]).astype(int)
        if len(set(spread)) < len(spread):  # 9 or 10 stacks: from one end of the row
            spread = np.round(np.linspace(0, MAX_BLOCKS - 1, len(stacks))).astype(int)
        for place, stack in zip(self.places[spread], stacks, strict=True):
            for height, name in enumerate(stack):
                address = model.joint(name).qposadr[0]
                centre = (*place, TABLE_HEIGHT + BLOCK_EDGE * (height + 0.5))
                data.qpos[address : address + 3] = ROBOT_POSITION + np.array(centre)
                data.qpos[address + 3 : address + 7] = (1.0, 0.0, 0.0, 0.0)
        data.qvel[:] = 0.0
        mujoco.mj_forward(model, data)

    def look(self, side: str, clear_of: float = TABLE_HEIGHT) -> ArmResult:
        """Bring one arm back to the looking posture by :meth:`look_moves`."""
        return self.look_along(self.look_moves(side, clear_of))

    def look_along(self, moves: Sequence[np.ndarray]) -> ArmResult:
        """Run ``moves`` (joint targets ``(14,)`` or waypoints ``(K, 14)``) back to the
        looking posture."""
        return run_phases(self.arms, [*map(MovePhase, moves)], LOOK_BUDGET)

    def look_moves(self, side: str, clear_of: float = TABLE_HEIGHT) -> list[np.ndarray]:
        """The moves bringing one arm back to the looking posture: straight up, then a
        joint move.

        The rise goes as high towards :data:`LOOK_HEIGHT` as the IK follows the line
        smoothly (:data:`RISE_JOINT_STEP`). A hand that stays below ``clear_of`` (m, the
        height the joint move must start above to pass over every stack; the right hand
        over the hand-over place reaches 0.61 m) first moves straight out beyond the row
        (:data:`OUTWARD_Y`) at that height: a joint move from there once swept its
        fingers through a tall stack. Everything is planned before the arm moves.
        """
        arms = self.arms
        rise = self._rise(side)
        paths = [] if rise is None else [rise]
        seed = arms.reference if rise is None else rise[-1]
        if arms.kinematics.hand_pose(side, seed)[0][2] < clear_of:
            out = self._outward(side, seed)
            paths += [] if out is None else [out]
        last = paths[-1][-1] if paths else arms.reference
        return [*paths, looking(side, last)]

    def _outward(self, side: str, seed: np.ndarray) -> np.ndarray | None:
        """Waypoints ``(K, 14)`` moving the hand straight out to :data:`OUTWARD_Y` from its
        pose at ``seed`` ``(14,)``, or None if the IK cannot follow the line smoothly."""
        arms = self.arms
        start = HandTarget(*arms.kinematics.hand_pose(side, seed))
        outward = OUTWARD_Y if side == SIDES[0] else -OUTWARD_Y
        end = HandTarget(np.array([start.position[0], outward, start.position[2]]), start.rotation)
        try:
            path = arms.solve_path(
                [{side: t} for t in line_targets(start, end, arms.line_spacing)], seed=seed
            )
        except UnreachableTargetError:
            return None
        return path if len(smooth_prefix(seed, path)) == len(path) else None

    def _rise(self, side: str) -> np.ndarray | None:
        """The waypoints ``(K, 14)`` of :meth:`look`'s rise, or None for no rise: the line
        towards :data:`LOOK_HEIGHT` as far as the IK reaches it without a joint step over
        :data:`RISE_JOINT_STEP`."""
        arms = self.arms
        arms.kinematics.set_torso_lift(arms.io.torso_lift())
        start = HandTarget(*arms.kinematics.hand_pose(side, arms.reference))
        end = HandTarget(
            np.array([*start.position[:2], max(LOOK_HEIGHT, start.position[2])]), start.rotation
        )
        waypoints, seed = [], arms.reference
        for target in line_targets(start, end, arms.line_spacing):
            try:
                solution = arms.solve({side: target}, seed=seed)
            except UnreachableTargetError:
                break
            if np.abs(solution - seed).max() > RISE_JOINT_STEP:
                break
            waypoints.append(solution)
            seed = solution
        return np.array(waypoints) if waypoints else None

    def turn_head(self, pan: float) -> ArmResult:
        """Turn the head to ``pan`` radians (positive: left), the arms held still."""
        return run_phases(self.arms, [HeadPhase(self.model, self.data, pan)], HEAD_BUDGET)

    def hand_reader(self, side: str) -> str:
        """Name of the RFID reader site in a hand."""
        if side not in SIDES:
            raise ValueError(f"no hand {side!r}; hands: {', '.join(SIDES)}")
        return f"{ROBOT_PREFIX}{side}_hand_rfid_reader"
