"""GraspAssist: a weld that only helps a grasp the fingers already make.

Soft-contact friction lets a held object creep and pivot between two flat fingers, which ruins
millimetre placement and writing. The GraspAssist is the one aid the robot gets in holding
things: a MuJoCo weld equality between a hand (its wrist body) and an object, declared by the
scene for every (hand, graspable body) pair (``add_assist_welds``) and inactive by default. Its
rule, applied every control period:

    the weld of a hand is switched ON (fixing the object at its current pose in the hand) when
    the gripper is commanded to close (finger command below the measured finger travel) and
    has settled (its finger encoder moved less than ``SETTLED_TRAVEL`` per control period,
    with both fingertip touch sensors of that hand reading at least ``TOUCH_THRESHOLD``, for
    ``SETTLED_PERIODS`` control periods in a row, so the squeeze has finished and the object
    is centred between the fingers), and both fingers are in contact with the same body that
    has a weld with this hand; it is switched OFF as soon as the gripper is
    commanded open, when a fingertip has reported no contact (below ``CONTACT_FORCE``, or
    neither fingertip firm) for ``RELEASE_PERIODS`` control periods in a row (50 ms: the
    touch reading is debounced), or when the weld carries more than ``BREAK_FORCE`` (the
    assist is as strong as a firm pinch, no stronger: a hard knock tears the object out of
    the hand).

Deciding *which* body to weld reads the contact list, like any scene mechanism; the decision
to assist is made from the touch sensors, the gripper encoder and its command alone, and the
skills never see the weld.
"""

import math
from collections.abc import Iterable

import mujoco
import numpy as np
from dm_control import mjcf

from skills.arm.ik import SIDES
from skills.arm.io import ArmIO

TOUCH_THRESHOLD: float = 0.5
"""Normal force on a fingertip touch sensor above which it reports contact, in newtons."""

CONTACT_FORCE: float = 0.05
"""Normal force on a fingertip touch sensor above which the fingertip is still in contact at
all, in newtons: a held object pressed harder against one finger than the other (the weld
fixes it a fraction of a millimetre off-centre) keeps a light touch on the other."""

SETTLED_TRAVEL: float = 0.0001
"""Largest finger travel in one control period for the gripper to count as settled, in m."""

SETTLED_PERIODS: int = 5
"""Consecutive settled control periods (50 ms) with both fingertips touching before the weld
engages. A weld engaged in the first settled period, while the squeeze still rises, fixes the
pinch unbalanced: the driven finger keeps pressing (4-5 N) and its coupled partner relaxes
towards no contact (under 0.2 N), so a carry loses the touch and the hold."""

RELEASE_PERIODS: int = 5
"""Consecutive control periods (50 ms) a fingertip must read no contact before the weld lets go
(the touch reading is debounced; opening the gripper releases at once)."""

BREAK_FORCE: float = 40.0
"""Force carried by the weld above which the assist lets go, in newtons."""

WELD_PREFIX: str = "grasp_assist"
"""Name prefix of the assist welds: ``grasp_assist:<side>:<body>``."""


def fingertips_touch(arm_io: ArmIO, side: str) -> bool:
    """Returns whether both fingertip touch sensors of a hand report contact."""
    return min(arm_io.fingertip_forces(side)) >= TOUCH_THRESHOLD


def fingertips_in_contact(arm_io: ArmIO, side: str) -> bool:
    """Returns whether both fingertips of a hand still touch something, one of them firmly.

    Both read at least ``CONTACT_FORCE`` and one at least ``TOUCH_THRESHOLD``: a grip whose
    forces have come apart (one finger pressing, the other barely touching) still holds.
    """
    forces = arm_io.fingertip_forces(side)
    return min(forces) >= CONTACT_FORCE and max(forces) >= TOUCH_THRESHOLD


def add_assist_welds(
    root: mjcf.RootElement, robot: mjcf.RootElement, bodies: Iterable[str]
) -> None:
    """Declares the (inactive) assist welds between both hands and the given bodies.

    Args:
        root: The scene's MJCF root, with the robot attached.
        robot: The attached robot's MJCF root.
        bodies: Names of the graspable free bodies in ``root``.
    """
    for side in SIDES:
        wrist = robot.find("body", f"{side}_wrist")
        for name in bodies:
            root.equality.add(
                "weld",
                name=f"{WELD_PREFIX}:{side}:{name}",
                body1=wrist,
                body2=root.find("body", name),
                active=False,
                solref=(0.004, 1.0),
            )


class GraspAssist:
    """Applies the GraspAssist rule (see module doc) to both hands.

    Args:
        model: Compiled model with the welds of ``add_assist_welds`` (none is fine).
        data: Its simulation data.
        prefix: Name prefix of the robot's elements.
        arm_io: Sensor and actuator access of the arms.
    """

    def __init__(
        self, model: mujoco.MjModel, data: mujoco.MjData, prefix: str, arm_io: ArmIO
    ) -> None:
        self.model = model
        self.data = data
        self.arm_io = arm_io
        self._welds: dict[str, dict[int, int]] = {side: {} for side in SIDES}
        for index in range(model.neq):
            parts = model.equality(index).name.split(":")
            if len(parts) == 3 and parts[0] == WELD_PREFIX and parts[1] in SIDES:
                self._welds[parts[1]][int(model.eq_obj2id[index])] = index
        self._fingers = {
            side: (
                model.geom(f"{prefix}{side}_finger_a").id,
                model.geom(f"{prefix}{side}_finger_b").id,
            )
            for side in SIDES
        }
        self._untouched = dict.fromkeys(SIDES, 0)
        self._settled = dict.fromkeys(SIDES, 0)
        self._last_opening = {side: arm_io.gripper_opening(side) for side in SIDES}
        self.active: dict[str, int | None] = dict.fromkeys(SIDES)
        """Index of the active weld of each hand, or None."""

    def rule_holds(self, side: str) -> bool:
        """Whether the gripper is closing and both fingertips report contact (sensors only)."""
        closing = self.arm_io.gripper_command(side) < self.arm_io.gripper_opening(side)
        return closing and fingertips_touch(self.arm_io, side)

    def update(self) -> None:
        """Switches each hand's weld on or off by the rule; call once per control period."""
        for side in SIDES:
            weld = self.active[side]
            opening = self.arm_io.gripper_opening(side)
            settled = abs(opening - self._last_opening[side]) < SETTLED_TRAVEL
            self._last_opening[side] = opening
            if weld is None:
                pinching = settled and self.rule_holds(side)
                self._settled[side] = self._settled[side] + 1 if pinching else 0
                if self._settled[side] >= SETTLED_PERIODS:
                    self._engage(side)
                continue
            touching = fingertips_in_contact(self.arm_io, side)
            self._untouched[side] = 0 if touching else self._untouched[side] + 1
            opened = self.arm_io.gripper_command(side) >= self.arm_io.gripper_opening(side)
            if opened or self._untouched[side] >= RELEASE_PERIODS or self._overloaded(weld):
                self.data.eq_active[weld] = 0
                self.active[side] = None

    def _engage(self, side: str) -> None:
        welds = self._welds[side]
        pinched = sorted(body for body in self._pinched_bodies(side) if body in welds)
        if not pinched:
            return
        weld = welds[pinched[0]]
        model, data = self.model, self.data
        hand, held = int(model.eq_obj1id[weld]), int(model.eq_obj2id[weld])
        hand_rotation = data.xmat[hand].reshape(3, 3)
        model.eq_data[weld, 3:6] = hand_rotation.T @ (data.xpos[held] - data.xpos[hand])
        inverse = np.zeros(4)
        mujoco.mju_negQuat(inverse, data.xquat[hand])
        relative = np.zeros(4)
        mujoco.mju_mulQuat(relative, inverse, data.xquat[held])
        model.eq_data[weld, 6:10] = relative
        model.eq_data[weld, 0:3] = 0.0
        data.eq_active[weld] = 1
        self.active[side] = weld
        self._untouched[side] = 0

    def _pinched_bodies(self, side: str) -> list[int]:
        finger_a, finger_b = self._fingers[side]
        touched: dict[int, set[int]] = {}
        geom_body = self.model.geom_bodyid
        for contact in self.data.contact[: self.data.ncon]:
            for finger, other in ((contact.geom1, contact.geom2), (contact.geom2, contact.geom1)):
                if finger in (finger_a, finger_b):
                    touched.setdefault(int(geom_body[other]), set()).add(int(finger))
        return [body for body, fingers in touched.items() if len(fingers) == 2]

    def _overloaded(self, weld: int) -> bool:
        data = self.data
        rows = data.efc_id[: data.ne].tolist()  # equality rows come first, a weld's together
        if weld not in rows:
            return False
        first = rows.index(weld)
        force = data.efc_force[first : first + 3].copy()  # its force rows
        return math.sqrt(force.dot(force)) > BREAK_FORCE  # np.linalg.norm's arithmetic
