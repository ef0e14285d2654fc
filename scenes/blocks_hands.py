"""Which hand, which wrist side and which way in: the blocks stage's choices for a grasp.

A block is grasped by the hand on its side of the table (:func:`hand_for`), the fingers
closing along the row's normal with the wrist on one of two sides
(:func:`wrist_sides`), the side whose elbow comes down beside the lower neighbour
first (:func:`elbow_order`).

The hand comes in from the looking posture by the way the robot's own arm model
finds clear of the perceived blocks (:func:`grasp_approach`): the grasp skill's own
transfer (up, a joint move across, down) when it keeps :data:`CLEAR_MARGIN` from
every block, else a joint move straight to the pose above the grasp, else a joint
move to the front of the row (:data:`FRONT_X`, nearer the robot, where no stack
stands) and a straight line in from there; the descent to the grasp is checked too.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from weakref import WeakKeyDictionary

import mink
import numpy as np

from perception.objects import SeenObject, Stacks
from scenes.blocks_clearance import ArmClearance
from scenes.blocks_scene import BLOCK_EDGE, BlocksScene, looking, smooth_prefix
from scenes.workbench import TABLE_HEIGHT
from skills.arm.arms import Arms
from skills.arm.grasp import FINGER_BELOW_HAND, SURFACE_CLEARANCE, closing_yaw
from skills.arm.ik import SIDES, ArmKinematics, HandTarget, line_targets, top_down_rotation
from skills.arm.result import ArmFailure, ArmResult
from skills.errors import UnreachableTargetError

CLOSING_YAW = 0.01
"""Closing direction of the left hand on a block square to the row, and the yaw the
left hand puts blocks down with, radians (just above zero: ``grasp.closing_yaw``
keeps it); the right hand's is its mirror image."""
SQUARING_YAW = 0.15
"""Largest yaw below zero the closing fingers square up, radians."""
FOREARM_REACH = 0.1
"""How far outward of the hand a forearm reaching down passes over the row, metres."""
CLEAR_MARGIN = 0.01
"""Least clearance of an arm from every block along an approach it takes as it is,
metres (perceived poses are within 3 mm, the servos track within a few mm)."""
TURN_STEP = 0.1
"""Largest turn of the hand between two waypoints of a line that turns it, radians."""
HIGH_STEP = 0.03
"""Step between the heights tried for the highest pose above a grasp, metres."""
FRONT_X = 0.16
"""Distance ahead of the base of the front of the row, where a hand comes down before
going straight in to a grasp, metres (the row's blocks start at 0.32 m)."""


_CLEARANCES: WeakKeyDictionary[ArmKinematics, ArmClearance] = WeakKeyDictionary()
"""The clearance model of each arm model, built once (a move plans with several planners)."""


def hand_for(y: float) -> str:
    """The hand on the side of the table where ``y`` lies (left for ``y >= 0``)."""
    return SIDES[0] if y >= 0 else SIDES[1]


def grasp_yaw(yaw: float, side: str) -> float:
    """The closing direction of a hand's fingers on a block of ``yaw``, radians.

    The fingers close along the row's normal (+x), so the open fingers stay clear of
    the neighbouring places: the block's yaw turned by quarter turns into
    ``[-pi/4, pi/4)``. The left hand reaches high stacks only with its wrist turned
    to a closing direction just above zero, the right hand just below a half turn (the
    mirror image), so a yaw a little on the wrong side of zero (up to
    :data:`SQUARING_YAW`) is taken as :data:`CLOSING_YAW`: the closing fingers square
    the block up.
    """
    mirror = 1.0 if side == SIDES[0] else -1.0
    square = float((mirror * yaw + np.pi / 4) % (np.pi / 2) - np.pi / 4)
    closing = square + np.pi / 2 if square < -SQUARING_YAW else max(square, CLOSING_YAW)
    return closing if mirror > 0 else np.pi - closing


def wrist_sides(yaw: float) -> tuple[float, float]:
    """The closing directions to try on a block of ``yaw``, radians: just above zero
    (the fingers grip most evenly), then just below a half turn (reaches higher with the
    right hand); see :func:`grasp_yaw`."""
    return grasp_yaw(yaw, SIDES[0]), grasp_yaw(yaw, SIDES[1])


def elbow_order(
    yaws: tuple[float, float], side: str, y: float, stacks: Stacks, moved: str
) -> tuple[float, float]:
    """The closing directions ``yaws`` (:func:`wrist_sides`) ordered so that ``side``'s
    elbow comes down beside the lower of the stacks next to ``y`` (m).

    With its wrist on its own side (the left hand closing just above zero, the right
    just below a half turn) a hand's elbow comes down outward of it, with the wrist on
    the other side inward of it (a right hand putting a block down beside a five-high
    stack swept its forearm through that stack). Stacks within :data:`FOREARM_REACH`
    count, without the block ``moved``; equal heights keep ``yaws``.
    """
    inward = -1.0 if side == SIDES[0] else 1.0
    tops = {True: TABLE_HEIGHT, False: TABLE_HEIGHT}
    """Tallest top beside ``y``: inward (True) and outward (False), metres."""
    for stack in stacks.stacks:
        rest = [item for item in stack if item.name != moved]
        if rest:
            offset = (float(rest[-1].position[1]) - y) * inward
            if BLOCK_EDGE < abs(offset) <= FOREARM_REACH:
                tops[offset > 0] = max(tops[offset > 0], rest[-1].top)
    own, other = yaws if side == SIDES[0] else yaws[::-1]
    if tops[True] != tops[False]:
        return (own, other) if tops[True] > tops[False] else (other, own)
    return yaws


def first_reachable(skill: Callable[[float], ArmResult], yaws: tuple[float, ...]) -> ArmResult:
    """Run ``skill`` with the first of ``yaws`` it does not refuse as out of reach."""
    for yaw in yaws[:-1]:
        result = skill(yaw)
        if result.failure is not ArmFailure.UNREACHABLE:
            return result
    return skill(yaws[-1])


def turning_targets(start: HandTarget, end: HandTarget, spacing: float) -> list[HandTarget]:
    """Hand targets along the straight line from ``start`` to ``end`` (start excluded),
    the orientation turning evenly (geodesic interpolation) from ``start``'s to ``end``'s;
    at most ``spacing`` (m) and :data:`TURN_STEP` apart."""
    first, last = mink.SO3.from_matrix(start.rotation), mink.SO3.from_matrix(end.rotation)
    angle = float(np.linalg.norm(first.inverse().multiply(last).log()))
    distance = float(np.linalg.norm(end.position - start.position))
    count = max(1, int(np.ceil(distance / spacing)), int(np.ceil(angle / TURN_STEP)))
    return [
        HandTarget(
            start.position + (end.position - start.position) * k / count,
            first.interpolate(last, k / count).as_matrix(),
        )
        for k in range(1, count + 1)
    ]


def grasp_pose(item: SeenObject, yaw: float) -> HandTarget:
    """The hand pose of :func:`skills.arm.grasp.grasp` on ``item`` closing along ``yaw``
    (radians): at its centre, the fingertips above the surface it stands on."""
    bottom = item.bottom + FINGER_BELOW_HAND + SURFACE_CLEARANCE
    position = np.array([*item.position[:2], max(float(item.position[2]), bottom)])
    return HandTarget(position, top_down_rotation(closing_yaw(yaw)))


@dataclass(frozen=True)
class Approach:
    """A way in to a grasp, planned before the arm moves.

    Attributes:
        yaw: The grasp's closing direction, radians.
        moves: Joint targets ``(14,)`` or waypoints ``(K, 14)`` bringing the hand above
            the grasp before the grasp skill starts; empty for the skill's own transfer.
        clearance: Least distance of the arm from the blocks on the way in and down, m.
    """

    yaw: float
    moves: tuple[np.ndarray, ...]
    clearance: float


class ApproachPlanner:
    """Plans a hand's way in to a grasp clear of the perceived blocks (module doc).

    Args:
        arms: The arm controller (its reference is where the hand starts).
    """

    def __init__(self, arms: Arms) -> None:
        self.arms = arms
        clearance = _CLEARANCES.get(arms.kinematics)
        if clearance is None:
            clearance = _CLEARANCES[arms.kinematics] = ArmClearance(arms.kinematics)
        self.clearance = clearance

    def _line(
        self, side: str, start: HandTarget, end: HandTarget, seed: np.ndarray, turning=False
    ) -> np.ndarray:
        """Waypoints ``(K, 14)`` of ``side``'s hand in a straight line from ``start``
        (its pose at ``seed``) to ``end``, keeping ``end``'s orientation or ``turning``
        (:func:`turning_targets`).

        Raises:
            UnreachableTargetError: If the IK cannot follow the line smoothly.
        """
        arms = self.arms
        along = turning_targets if turning else line_targets
        targets = [{side: t} for t in along(start, end, arms.line_spacing)]
        path = arms.solve_path(targets, seed=seed)
        if len(smooth_prefix(seed, path)) < len(path):
            raise UnreachableTargetError("the IK turns the wrist over along the line")
        return path

    def _ways_in(self, side: str, above: HandTarget) -> Iterator[tuple[np.ndarray, ...]]:
        """The joint moves to ``above`` other than the skill's own transfer, each planned
        only when the ones before it were not taken: a line at the higher of the hand's
        and ``above``'s heights, the hand turning, then down (the transfer's joint move
        across sags); a joint move to the highest pose above ``above`` the hand reaches
        and a line down; a joint move straight there; a joint move to the front of the
        row and a line in. A way out of reach is left out."""
        arms, start = self.arms, self.arms.reference
        here = HandTarget(*arms.kinematics.hand_pose(side, start))
        height = max(here.position[2], above.position[2])
        over = HandTarget(np.array([*above.position[:2], height]), above.rotation)
        front = HandTarget(np.array([FRONT_X, *above.position[1:]]), above.rotation)

        def across() -> tuple[np.ndarray, ...]:
            path = self._line(side, here, over, start, turning=True)
            if height - above.position[2] > arms.line_spacing:
                return path, self._line(side, over, above, path[-1])
            return (path,)

        def highest() -> tuple[np.ndarray, ...]:
            way = self._highest_above(side, above, height)
            if way is None:
                raise UnreachableTargetError("no pose straight above is reached")
            return way

        def straight() -> tuple[np.ndarray, ...]:
            return (arms.solve({side: above}, seed=start),)

        def by_front() -> tuple[np.ndarray, ...]:
            at_front = arms.solve({side: front}, seed=start)
            return at_front, self._line(side, front, above, at_front)

        for way in (across, highest, straight, by_front):
            try:
                moves = way()
            except UnreachableTargetError:
                continue
            yield moves

    def _highest_above(
        self, side: str, above: HandTarget, height: float
    ) -> tuple[np.ndarray, ...] | None:
        """A joint move to the highest pose straight above ``above`` the hand reaches, at
        most ``height`` (m; tried :data:`HIGH_STEP` apart), and the line down; None if
        none is reached above ``above``."""
        arms = self.arms
        for top in np.arange(height, above.position[2] + arms.line_spacing, -HIGH_STEP):
            high = HandTarget(np.array([*above.position[:2], top]), above.rotation)
            try:
                at_top = arms.solve({side: high})
                return at_top, self._line(side, high, above, at_top)
            except UnreachableTargetError:
                continue
        return None

    def _checked(
        self,
        side: str,
        moves: tuple[np.ndarray, ...],
        target: HandTarget,
        blocks: Sequence[SeenObject],
        worked: Sequence[SeenObject],
    ) -> float:
        """Clearance (m) of ``moves`` and the descent from their end to ``target``.

        Raises:
            UnreachableTargetError: If the descent is out of reach.
        """
        last = moves[-1] if moves[-1].ndim == 1 else moves[-1][-1]
        above = HandTarget(*self.arms.kinematics.hand_pose(side, last))
        descent = self._line(side, above, target, last)
        path = np.vstack([*(np.atleast_2d(move) for move in moves), descent])
        return self.clearance.along(side, self.arms.reference, path, blocks, worked)

    def put_clearance(
        self,
        side: str,
        target: HandTarget,
        approach_height: float,
        blocks: Sequence[SeenObject],
        worked: Sequence[SeenObject] = (),
    ) -> float:
        """Clearance (m) of ``side``'s arm on the put skill's way from where it is to
        ``target`` (its own transfer above it, then down); -inf if out of reach."""
        above = target.shifted([0.0, 0.0, approach_height])
        try:
            moves = tuple(self.arms.transfer(side, above))
            return self._checked(side, moves, target, blocks, worked)
        except UnreachableTargetError:
            return -np.inf

    def descent_clearance(
        self,
        side: str,
        target: HandTarget,
        approach_height: float,
        blocks: Sequence[SeenObject],
    ) -> float:
        """Clearance (m) of ``side``'s arm coming straight down onto ``target`` from
        ``approach_height`` above it (the end of a put or a grasp); -inf if out of reach."""
        above = target.shifted([0.0, 0.0, approach_height])
        try:
            start = self.arms.solve({side: above})
            descent = self._line(side, above, target, start)
        except UnreachableTargetError:
            return -np.inf
        return self.clearance.along(side, start, descent, blocks)

    def plan(
        self,
        side: str,
        grasp_pose: Callable[[float], HandTarget],
        approach_height: float,
        yaws: Sequence[float],
        blocks: Sequence[SeenObject],
        worked: Sequence[SeenObject],
    ) -> Approach | None:
        """The way in to the hand pose ``grasp_pose(yaw)`` for one of ``yaws``.

        The ways are tried in order: for each yaw whose grasp skill's own transfer
        reaches (the skill's choice: such a wrist also reaches the carry's heights),
        that transfer, then :meth:`_ways_in`; then :meth:`_ways_in` of the other yaws.
        The first that keeps :data:`CLEAR_MARGIN` from ``blocks`` (and, but for the
        hand, from ``worked``, the stack grasped from) down to the grasp is taken; if
        none does, the skill's own choice unless it touches a block, else the clearest.
        None if nothing reaches.
        """
        tried: list[Approach] = []
        ways = self._candidates(side, grasp_pose, approach_height, yaws)
        for yaw, target, moves, own in ways:
            try:
                clear = self._checked(side, moves, target, blocks, worked)
            except UnreachableTargetError:
                continue
            tried.append(Approach(yaw, () if own else moves, clear))
            if clear >= CLEAR_MARGIN:
                return tried[-1]
        if not tried:
            return None
        if not tried[0].moves and tried[0].clearance >= 0.0:
            return tried[0]
        return max(tried, key=lambda approach: approach.clearance)

    def _candidates(
        self,
        side: str,
        grasp_pose: Callable[[float], HandTarget],
        approach_height: float,
        yaws: Sequence[float],
    ) -> Iterator[tuple[float, HandTarget, tuple[np.ndarray, ...], bool]]:
        """The ways in of :meth:`plan` in its order, each planned only when the ones
        before it were not taken: ``(yaw, grasp pose, moves, whether the skill's own
        transfer)``. A yaw whose transfer does not reach has its ways after those of
        every yaw whose transfer does."""
        unreached = []
        for yaw in yaws:
            target = grasp_pose(yaw)
            above = target.shifted([0.0, 0.0, approach_height])
            try:
                transfer = tuple(self.arms.transfer(side, above))
            except UnreachableTargetError:
                unreached.append((yaw, target, above))
                continue
            yield yaw, target, transfer, True
            for moves in self._ways_in(side, above):
                yield yaw, target, moves, False
        for yaw, target, above in unreached:
            for moves in self._ways_in(side, above):
                yield yaw, target, moves, False

    def way_back(
        self, scene: BlocksScene, side: str, blocks: Sequence[SeenObject], clear_of: float
    ) -> list[np.ndarray]:
        """The moves bringing ``side``'s hand back to the looking posture.

        Tried in order (:meth:`_ways_back`), the first that keeps :data:`CLEAR_MARGIN`
        from ``blocks`` is taken, else the scene's own unless it touches a block, else
        the clearest.
        """
        tried = []
        for moves in self._ways_back(scene, side, clear_of):
            clear = self.clearance.along(side, self.arms.reference, np.vstack(moves), blocks)
            if clear >= CLEAR_MARGIN:
                return moves
            tried.append((clear, moves))
        if tried[0][0] >= 0.0:
            return tried[0][1]
        return max(tried, key=lambda tried_way: tried_way[0])[1]

    def _ways_back(
        self, scene: BlocksScene, side: str, clear_of: float
    ) -> Iterator[list[np.ndarray]]:
        """The ways back to the looking posture, each planned only when the ones before
        it were not taken: the scene's own (:meth:`BlocksScene.look_moves`: up, out
        beyond the row when still below ``clear_of`` (m), a joint move); up and a joint
        move; up and a line to the looking pose, the hand turning, then a joint move to
        the posture; up and a line to the front of the row (:data:`FRONT_X`), then a
        joint move (a line out of reach is left out)."""
        arms = self.arms
        yield scene.look_moves(side, clear_of)
        up = scene.look_moves(side, TABLE_HEIGHT)[:-1]
        seed = up[-1][-1] if up else arms.reference
        yield [*up, looking(side, seed)]
        here = HandTarget(*arms.kinematics.hand_pose(side, seed))
        ends = (
            (HandTarget(*arms.kinematics.hand_pose(side, looking(side, seed))), True),
            (HandTarget(np.array([FRONT_X, *here.position[1:]]), here.rotation), False),
        )
        for end, turning in ends:
            try:
                line = self._line(side, here, end, seed, turning=turning)
            except UnreachableTargetError:
                continue
            yield [*up, line, looking(side, line[-1])]
