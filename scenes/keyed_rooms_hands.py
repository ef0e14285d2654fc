"""The keyed-rooms robot's hands: a key picked from its pedestal into the bin, and back.

``pick``: the bin camera finds the half of the bin with the lowest pocket (so the piles
grow evenly over all four pockets); the robot turns (by up to two quarter turns) so that the
pedestal stands front-left or front-right, on that half's side; a one-hand top-down grasp on
the pedestal (GraspAssist), the key carried over the bin's side wall, lowered onto that
half's lowest pocket and let go just above it (so it lies square to the bin where the hand
put it), the arms back to their tucked posture and the turns undone. ``put_back``: the bin
camera locates the key of its colour in the bin (of two such keys, the one lying where the
hand set it down); the same turns bring the pedestal to the side of the half the key lies
in; the hand above it (a joint move), a grasp, a lift clear of the bin's walls, the hand's
RFID reader checking the key's tag, out over the side wall, a put on the pedestal, the arms
tucked, the turns undone. Each hand works only in its own half of the bin.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import mujoco
import numpy as np

from perception.keyed_rooms import KeyedRoomsPerception
from perception.rfid import RfidReader
from scenes.keyed_rooms_keys import KEY_HALF, KEY_SPOT, PEDESTAL_HALF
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
"""Height of the hand over the base when it carries a key into or out of the bin, metres:
the key passes over the bin's walls (2 cm over the front and back walls); the hand comes
down from there onto the spot."""
BESIDE_BIN = 0.045
"""How far beyond the bin's side wall a hand carrying a key passes on its way between the
bin and a pedestal, metres: from there the key crosses only the low side wall (a joint
move between two poses at one height dips; over the bin's front corner it would catch the
front wall)."""
RELEASE_GAP = 0.005
"""Gap between a lowered key's bottom and what it is set down on when the hand opens,
metres (the lowest the hand reaches over the bin's floor is about 1 cm above a key's
centre there, so a key cannot be pressed down to touch)."""
LOWEST_KEY = BIN_CENTRE[2] + BIN_WALL + KEY_HALF[2]
"""Height of the centre of a key lying on the bin's floor, base frame, metres: the lowest a
key in the bin can lie, so a grasp in the bin aims no lower (near the torso the hand reaches
down to about 5 mm below it, so a top face seen a centimetre low put it out of reach)."""
SPOT_HALF = 0.015
"""Half side of the square over a pocket whose median height the bin camera reads as the
pocket's top, metres. A key goes into the half with the lowest pocket (the bin's floor, or
the top of the pile there), onto that half's lower pocket, so the piles of the four
pockets never differ by more than one key (16 keys in four piles of four)."""
BIN_REGION = (
    (BIN_CENTRE[0] - BIN_HALF[0], BIN_CENTRE[0] + BIN_HALF[0]),
    (BIN_CENTRE[1] - BIN_HALF[1], BIN_CENTRE[1] + BIN_HALF[1]),
)
"""The bin's inside, ``((x_low, x_high), (y_low, y_high))`` in the base frame, metres."""
BIN_ATTEMPTS = 2
"""Grasps tried on a key in the bin before D fails."""
OFF_SPOT = 0.02
"""How far beyond its pedestal's corner spot (:data:`KEY_SPOT` along both base axes after
the turn) a key may stand before the hand sets out for it from the ready posture, metres.
A robot a few centimetres off its tile's centre (odometry drift with noisy sensors) sees
its tile's keys that much farther; a grasp transfer from the tucked posture to beyond the
spot solves into another arm branch, whose way down then outlasts the grasp's budget."""
GRASP_BUDGET = 8.0
"""Simulated-time budget of a key grasp from the tucked posture, seconds."""

Step = Callable[[], SkillResult]
"""One step of a compound skill."""


@dataclass(frozen=True)
class BinnedKey:
    """What the robot knows of a key it put into its bin.

    Attributes:
        colour: The key's paint, as the cameras saw it.
        tag: The value of the key's RFID tag (``<colour>_<index>``).
        stood: Where it stood when picked: levelled ``(east, north)`` from its tile's
            centre, metres.
        pocket: Where the hand set it down: ``(x, y)`` in the base frame, metres, or
            ``None`` if unknown (then the highest key of its colour is taken).
    """

    colour: str
    tag: str
    stood: tuple[float, float]
    pocket: tuple[float, float] | None = None


class KeyHands:
    """The arms, base and cameras of the robot handling keys.

    Args:
        arms: The arm controller.
        base: The mobile base (for the quarter turns).
        perception: The robot's perception (IMU yaw, the bin camera).
        data: The simulation state.
        tucked: The arms' tucked posture (14,), radians.
        ready: The nominal posture (14,) IK retries from, radians.
        tag_readers: Each hand's RFID reader of key tags, by side.

    Attributes:
        dropped_at: Where the last key picked was set down in the bin: ``(x, y)`` in the
            base frame, metres; ``None`` before the first.
    """

    def __init__(
        self,
        arms: Arms,
        base: MobileBase,
        perception: KeyedRoomsPerception,
        data: mujoco.MjData,
        tucked: np.ndarray,
        ready: np.ndarray,
        tag_readers: Mapping[str, RfidReader],
    ) -> None:
        self.arms, self.base, self.perception, self.data = arms, base, perception, data
        self.tucked, self.ready, self.tag_readers = tucked, ready, tag_readers
        self.dropped_at: tuple[float, float] | None = None

    def pick(self, east: float, north: float) -> SkillResult:
        """Turn so the key at (east, north) (levelled, metres) is in front on the side of the
        bin's half with the lowest pocket, pick it from its pedestal, drop it into that
        half, turn back."""
        levels = self._pocket_levels()
        _, y = _in_base(east, north, self.perception.yaw(self.data))
        own = 1.0 if y > 0.0 else -1.0
        mine, other = (levels[:2], levels[2:]) if own > 0 else (levels[2:], levels[:2])
        sign = own if min(mine) <= min(other) else -own

        def steps(side: str, sign: float, x: float, y: float) -> list[Step]:
            return [
                lambda: self._grasp_on_pedestal(side, x, y),
                lambda: self._lift(side, ACROSS_HEIGHT - self._hand_height(side)),
                lambda: self._beside_bin(side, sign),
                lambda: self._into_bin(side, sign),
            ]

        return self._at_pedestal(east, north, sign, steps)

    def _grasp_on_pedestal(self, side: str, x: float, y: float) -> SkillResult:
        """Grasp the key on the pedestal at ``(x, y)`` (base frame, metres) with ``side``'s
        hand; from the ready posture when the key stands more than :data:`OFF_SPOT` beyond
        the corner spot."""
        total = SkillResult(SkillStatus.DONE, "", 0.0, 0)
        if max(abs(x), abs(y)) > KEY_SPOT + OFF_SPOT:
            total = park(self.arms, (side,), self.ready).result
            if not total.done:
                return total
        height = 2 * PEDESTAL_HALF[2] + KEY_HALF[2]
        centre = np.array([x, y, height])
        yaw = math.atan2(y, x)  # square to two faces: keys stand turned 45 degrees
        caught = grasp(self.arms, side, centre, yaw, KEY_HALF[0], KEY_HALF[2], GRASP_BUDGET)
        return then(total, caught.result)

    def _pocket_levels(self) -> list[int]:
        """How many keys lie in each pocket (:func:`pocket_centres` order), from the height
        of what the bin camera sees over it."""
        spots = tuple((BIN_CENTRE[0] + dx, BIN_CENTRE[1] + dy) for dx, dy in pocket_centres())
        tops = self.perception.bin_surface(self.data, spots, SPOT_HALF)
        floor = BIN_CENTRE[2] + BIN_WALL
        return [max(0, round((top - floor) / (2 * KEY_HALF[2]))) for top in tops]

    def _hand_height(self, side: str) -> float:
        """Height of ``side``'s hand over the base (encoders), metres."""
        return float(self.arms.kinematics.hand_pose(side, self.arms.reference)[0][2])

    def _beside_bin(self, side: str, sign: float) -> SkillResult:
        """Carry what ``side``'s hand holds (``sign`` 1 left, -1 right) to
        :data:`BESIDE_BIN` beyond the bin's side wall on its side, at
        :data:`ACROSS_HEIGHT`, pointing down."""
        beside = np.array(
            [BIN_CENTRE[0], BIN_CENTRE[1] + sign * (BIN_HALF[1] + BESIDE_BIN), ACROSS_HEIGHT]
        )
        return self._hand_to(side, HandTarget(beside, top_down_rotation(0.5 * math.pi)))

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
        total = drop_into(self.arms, side, np.array([x, y, centre])).result
        if not total.done:
            return total
        self.dropped_at = (x, y)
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

    def _lift(self, side: str, height: float, holding: bool = True) -> SkillResult:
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
        self,
        east: float,
        north: float,
        sign: float,
        steps: Callable[[str, float, float, float], list[Step]],
    ) -> SkillResult:
        """Turn so the pedestal at (east, north) (levelled, metres) stands front-left
        (``sign`` 1) or front-right (-1), run ``steps(side, sign, x, y)`` of the hand on that
        side (``x, y`` in the base frame, metres), park the arms and undo the turns."""
        x, y = _in_base(east, north, self.perception.yaw(self.data))
        turns = quarter_turns(x, y, sign)
        total = SkillResult(SkillStatus.DONE, "", 0.0, 0)
        for turn in turns:
            total = then(total, self.base.actions.act(turn))
            if not total.done:
                return total
        x, y = _in_base(east, north, self.perception.yaw(self.data))
        side = SIDES[0] if sign > 0 else SIDES[1]
        run = [*steps(side, sign, x, y), lambda: park(self.arms, posture=self.tucked).result]
        undo = "".join("R" if turn == "L" else "L" for turn in reversed(turns))
        run += [lambda turn=turn: self.base.actions.act(turn) for turn in undo]
        for step in run:
            total = then(total, step())
            if not total.done:
                return total
        return total

    def put_back(self, key: BinnedKey) -> SkillResult:
        """Take ``key`` out of the bin and put it on the pedestal it stood on, turning first
        if the pedestal stands behind."""

        seen = self.perception.bin_key(self.data, key.colour, BIN_REGION, key.pocket)
        if seen is None:
            return SkillResult(SkillStatus.FAILED, f"no {key.colour} key seen in the bin", 0.0, 0)
        sign = 1.0 if seen.top[1] > BIN_CENTRE[1] else -1.0

        def steps(side: str, sign: float, x: float, y: float) -> list[Step]:
            height = 2 * PEDESTAL_HALF[2] + KEY_HALF[2]
            return [
                lambda: self._grasp_from_bin(side, key),
                lambda: self._beside_bin(side, sign),
                lambda: (
                    put(
                        self.arms, side, np.array([x, y, height]), math.atan2(y, x), GRASP_BUDGET
                    ).result
                ),
            ]

        return self._at_pedestal(*key.stood, sign, steps)

    def _grasp_from_bin(self, side: str, key: BinnedKey) -> SkillResult:
        """Take ``key`` out of the bin; after a grasp that closed on nothing
        (the key sat on another, or the fingers pushed it), tuck the arms so the bin camera
        sees the bin again, and try once more."""
        total = SkillResult(SkillStatus.DONE, "", 0.0, 0)
        for attempt in range(BIN_ATTEMPTS):
            if attempt:
                total = then(total, park(self.arms, posture=self.tucked).result)
                if not total.done:
                    return total
            total = then(total, self._grasp_in_bin(side, key))
            if ArmFailure.NOTHING_GRASPED.value not in total.reason:
                return total
        return total

    def _grasp_in_bin(self, side: str, key: BinnedKey) -> SkillResult:
        """Find ``key`` with the bin camera; bring ``side``'s hand above it (a joint move
        solved from the nominal posture: the tucked hand is too high for a straight
        transfer), grasp it, lift it to :data:`ACROSS_HEIGHT`, clear of the walls, and read
        its tag: another key's fails."""
        seen = self.perception.bin_key(self.data, key.colour, BIN_REGION, key.pocket)
        if seen is None:
            return SkillResult(SkillStatus.FAILED, f"no {key.colour} key seen in the bin", 0.0, 0)
        centre = np.array(seen.top) - np.array([0.0, 0.0, KEY_HALF[2]])
        centre[2] = max(centre[2], LOWEST_KEY)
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
        lifted = then(caught, self._lift(side, ACROSS_HEIGHT - self._hand_height(side)))
        if not lifted.done:
            return lifted
        read = self.tag_readers[side].read(self.data)
        if read != key.tag:
            wrong = f"the hand's reader reads key {read}, not {key.tag}"
            return SkillResult(SkillStatus.FAILED, wrong, lifted.sim_seconds, lifted.steps)
        return lifted


def quarter_turns(x: float, y: float, sign: float) -> str:
    """The turns (``L``, ``R``; at most two) that bring a pedestal at ``(x, y)`` (base frame,
    metres, near a diagonal) to the front-left (``sign`` 1) or front-right (-1) diagonal: an
    ``L`` turns the robot a quarter to the left, so its bearing drops 90 degrees."""
    bearing = math.degrees(math.atan2(y, x))
    quarters = round((bearing - 45.0 * sign) / 90.0) % 4
    return "R" if quarters == 3 else "L" * quarters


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
