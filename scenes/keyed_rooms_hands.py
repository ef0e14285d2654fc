"""The keyed-rooms robot's hands: a key picked from its pedestal into the bin, and back.

``pick``: a quarter turn first if the pedestal stands behind the robot, a one-hand
top-down grasp on the pedestal (GraspAssist), the key carried over the bin's walls, lowered
onto a spot of the bin and let go just above it (so it lies square to the bin where the
hand put it), the arms back to their tucked posture and the turn undone. ``put_back``: the
same quarter turn, the bin camera locates the key of the colour in the bin, the hand above
it (a joint move), a grasp, a lift clear of the bin's walls, a put on the pedestal, the
arms tucked, the turn undone.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import mujoco
import numpy as np

from perception.keyed_rooms import KeyedRoomsPerception
from scenes.keyed_rooms_keys import KEY_HALF, PEDESTAL_HALF
from scenes.keyed_rooms_robot import BIN_CENTRE, BIN_HALF, BIN_WALL, pocket_centres
from skills.arm.arms import Arms
from skills.arm.drop import drop_into
from skills.arm.grasp import APPROACH_HEIGHT, closing_yaw, grasp
from skills.arm.ik import SIDES, HandTarget, top_down_rotation
from skills.arm.motion import MovePhase, run_phases
from skills.arm.park import park
from skills.arm.put import put
from skills.arm.result import ArmFailure
from skills.base.mobile_base import MobileBase
from skills.errors import UnreachableTargetError
from skills.result import SkillResult, SkillStatus

ACROSS_HEIGHT = 0.425
"""Height of the hand over the base when it carries a key across to the bin, metres: the
key passes over the bin's walls; the hand comes down from there onto the spot."""
RELEASE_GAP = 0.005
"""Gap between a lowered key's bottom and what it is set down on when the hand opens,
metres (the lowest the hand reaches over the bin's floor is about 1 cm above a key's
centre there, so a key cannot be pressed down to touch)."""
SPOT_HALF = 0.015
"""Half side of the square over a spot (:data:`scenes.keyed_rooms_robot.BIN_SPOTS`) whose
median height the bin camera reads as the spot's top, metres. A key goes on the spot whose
top is lowest (the bin's floor, or the key there), so keys pile up, two high, only once
both spots of a half are taken."""
BIN_REGION = (
    (BIN_CENTRE[0] - BIN_HALF[0], BIN_CENTRE[0] + BIN_HALF[0]),
    (BIN_CENTRE[1] - BIN_HALF[1], BIN_CENTRE[1] + BIN_HALF[1]),
)
"""The bin's inside, ``((x_low, x_high), (y_low, y_high))`` in the base frame, metres."""
BIN_LIFT = 0.1
"""Straight lift of a hand with a key taken out of the bin's floor, metres (clearing the
walls; a key taken off another lifts a key's height less)."""
BIN_ATTEMPTS = 2
"""Grasps tried on a key in the bin before D fails."""
GRASP_BUDGET = 8.0
"""Simulated-time budget of a key grasp from the tucked posture, seconds."""

Step = Callable[[], SkillResult]
"""One step of a compound skill."""


class KeyHands:
    """The arms, base and cameras of the robot handling keys.

    Args:
        arms: The arm controller.
        base: The mobile base (for the quarter turns).
        perception: The robot's perception (IMU yaw, the bin camera).
        data: The simulation state.
        tucked: The arms' tucked posture (14,), radians.
        ready: The nominal posture (14,) IK retries from, radians.
    """

    def __init__(
        self,
        arms: Arms,
        base: MobileBase,
        perception: KeyedRoomsPerception,
        data: mujoco.MjData,
        tucked: np.ndarray,
        ready: np.ndarray,
    ) -> None:
        self.arms, self.base, self.perception, self.data = arms, base, perception, data
        self.tucked, self.ready = tucked, ready

    def pick(self, east: float, north: float) -> SkillResult:
        """Turn so the key at (east, north) (levelled, metres) is in front, pick it from its
        pedestal, drop it into the bin, turn back."""

        def steps(side: str, sign: float, x: float, y: float) -> list[Step]:
            height = 2 * PEDESTAL_HALF[2] + KEY_HALF[2]
            return [
                lambda: (
                    grasp(
                        self.arms,
                        side,
                        np.array([x, y, height]),
                        math.atan2(y, x),  # square to two faces: keys stand turned 45 degrees
                        KEY_HALF[0],
                        KEY_HALF[2],
                        GRASP_BUDGET,
                    ).result
                ),
                lambda: self._into_bin(side, sign),
            ]

        return self._at_pedestal(east, north, steps)

    def _into_bin(self, side: str, sign: float) -> SkillResult:
        """Set the key held in ``side``'s hand (``sign`` 1 left, -1 right) down at the
        centre of the lowest of its half's pockets in the bin (as the bin camera sees them),
        square to the bin: lowered to :data:`RELEASE_GAP` above it, let go, the open hand
        lifted clear of the walls."""
        half = pocket_centres()[:2] if sign > 0 else pocket_centres()[2:]
        spots = [(BIN_CENTRE[0] + dx, BIN_CENTRE[1] + dy) for dx, dy in half]
        tops = self.perception.bin_surface(self.data, tuple(spots), SPOT_HALF)
        lowest = int(np.argmin(tops))
        (x, y), centre = spots[lowest], tops[lowest] + KEY_HALF[2] + RELEASE_GAP
        start = self.arms.kinematics.hand_pose(side, self.arms.reference)[0]
        total = self._lift(side, ACROSS_HEIGHT - start[2])
        if not total.done:
            return total
        total = then(total, drop_into(self.arms, side, np.array([x, y, centre])).result)
        if not total.done:
            return total
        return then(total, self._lift(side, ACROSS_HEIGHT - centre, holding=False))

    def _hand_to(self, side: str, target: HandTarget) -> SkillResult:
        """Move ``side``'s hand (and what it holds) to ``target`` by a joint move solved from
        the nominal posture (over the bin, near the torso, a solve from afar does not
        converge)."""
        try:
            posture = self.arms.kinematics.solve({side: target}, self.ready)
        except UnreachableTargetError as error:
            return SkillResult(SkillStatus.REFUSED, str(error), 0.0, 0)
        return park(self.arms, (side,), posture).result

    def _lift(self, side: str, height: float = BIN_LIFT, holding: bool = True) -> SkillResult:
        """Lift ``side``'s hand (and what it holds, if ``holding``) ``height`` (metres)
        straight up; nothing to do for a height below 1 cm. Where the straight line leaves
        the arm's reach (a key grasped at its pocket's edge), a joint move to the lifted pose
        solved from the nominal posture (a held key stays held: ``park``)."""
        if height < 0.01:
            return SkillResult(SkillStatus.DONE, "", 0.0, 0)
        try:
            path = self.arms.line_path(side, np.array([0.0, 0.0, height]))
        except UnreachableTargetError:
            position, rotation = self.arms.kinematics.hand_pose(side, self.arms.reference)
            lifted = position + np.array([0.0, 0.0, height])
            return self._hand_to(side, HandTarget(lifted, rotation))
        lift = MovePhase(path, holding=(side,) if holding else ())
        return run_phases(self.arms, [lift], GRASP_BUDGET).result

    def _at_pedestal(
        self, east: float, north: float, steps: Callable[[str, float, float, float], list[Step]]
    ) -> SkillResult:
        """Turn a quarter if the pedestal at (east, north) (levelled, metres) stands behind
        the robot, run ``steps(side, sign, x, y)`` of the hand on its side (``x, y`` in the
        base frame, metres), park the arms and undo the turn."""
        x, y = _in_base(east, north, self.perception.yaw(self.data))
        turn = None
        if x < 0.0:
            turn = "L" if y > 0.0 else "R"
            result = self.base.actions.act(turn)
            if not result.done:
                return result
            x, y = _in_base(east, north, self.perception.yaw(self.data))
        side, sign = (SIDES[0], 1.0) if y > 0.0 else (SIDES[1], -1.0)
        run = [*steps(side, sign, x, y), lambda: park(self.arms, posture=self.tucked).result]
        if turn is not None:
            run.append(lambda: self.base.actions.act("R" if turn == "L" else "L"))
        total = SkillResult(SkillStatus.DONE, "", 0.0, 0)
        for step in run:
            total = then(total, step())
            if not total.done:
                return total
        return total

    def put_back(self, colour: str, east: float, north: float) -> SkillResult:
        """Take the key of ``colour`` out of the bin and put it on the pedestal at (east,
        north) (levelled, metres), turning first if the pedestal stands behind."""

        def steps(side: str, sign: float, x: float, y: float) -> list[Step]:
            del sign  # the key comes from wherever it lies in the bin
            height = 2 * PEDESTAL_HALF[2] + KEY_HALF[2]
            return [
                lambda: self._grasp_from_bin(side, colour),
                lambda: (
                    put(
                        self.arms, side, np.array([x, y, height]), math.atan2(y, x), GRASP_BUDGET
                    ).result
                ),
            ]

        return self._at_pedestal(east, north, steps)

    def _grasp_from_bin(self, side: str, colour: str) -> SkillResult:
        """Take the key of ``colour`` out of the bin; after a grasp that closed on nothing
        (the key sat on another, or the fingers pushed it), tuck the arms so the bin camera
        sees the bin again, and try once more."""
        total = SkillResult(SkillStatus.DONE, "", 0.0, 0)
        for attempt in range(BIN_ATTEMPTS):
            if attempt:
                total = then(total, park(self.arms, posture=self.tucked).result)
                if not total.done:
                    return total
            total = then(total, self._grasp_in_bin(side, colour))
            if ArmFailure.NOTHING_GRASPED.value not in total.reason:
                return total
        return total

    def _grasp_in_bin(self, side: str, colour: str) -> SkillResult:
        """Find the key of ``colour`` with the bin camera; bring ``side``'s hand above it
        (a joint move solved from the nominal posture: the tucked hand is too high for a
        straight transfer), grasp it and lift it clear of the walls."""
        seen = self.perception.bin_key(self.data, colour, BIN_REGION)
        if seen is None:
            return SkillResult(SkillStatus.FAILED, f"no {colour} key seen in the bin", 0.0, 0)
        centre = np.array(seen.top) - np.array([0.0, 0.0, KEY_HALF[2]])
        # close across the bin (along y): the wrist's natural direction, clear of the walls
        yaw = min(
            (closing_yaw(seen.yaw + turn) for turn in (0.0, 0.5 * math.pi)),
            key=lambda closing: abs(closing - 0.5 * math.pi),
        )
        above = HandTarget(centre + np.array([0.0, 0.0, APPROACH_HEIGHT]), top_down_rotation(yaw))
        moved = self._hand_to(side, above)
        if not moved.done:
            return moved
        caught = then(
            moved,
            grasp(self.arms, side, centre, yaw, KEY_HALF[0], KEY_HALF[2], GRASP_BUDGET).result,
        )
        if not caught.done:
            return caught
        # a key that lay on another lifts that much less: to the height of one from the floor
        piled = centre[2] - (BIN_CENTRE[2] + BIN_WALL + KEY_HALF[2]) > KEY_HALF[2]
        return then(caught, self._lift(side, BIN_LIFT - (2 * KEY_HALF[2] if piled else 0.0)))


def _in_base(east: float, north: float, yaw: float) -> tuple[float, float]:
    """A levelled offset turned into the base frame (x forward, y left)."""
    cos, sin = math.cos(yaw), math.sin(yaw)
    return (cos * east + sin * north, -sin * east + cos * north)


def then(first: SkillResult, second: SkillResult) -> SkillResult:
    """The result of two skills run one after the other (the second's status)."""
    return SkillResult(
        second.status,
        second.reason,
        first.sim_seconds + second.sim_seconds,
        first.steps + second.steps,
    )
