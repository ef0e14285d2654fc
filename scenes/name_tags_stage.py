"""The name-tags world acted out by the robot: tags picked and put by hand (seed 5.2).

A :class:`NameTagsStage` keeps one compiled :class:`~scenes.name_tags.NameTagsScene` per
set of names and maps the world's actions onto skills:

* ``R`` / ``L``: the base drives to the next station to the right / left (a quarter turn,
  ``PLACE_SPACING`` straight, a quarter turn back), so the robot's attention and both
  hands move one place along the row;
* ``G``: the facing tag is grasped, by the left hand if it is free, else by the right, at
  the pose the head camera measured, and carried in the carry posture;
* ``PL`` / ``PR``: the tag in the left / right hand is put on the facing place;
* ``GL`` / ``GR`` (reversal actions): grasp with the named hand.

Every action first perceives, and an action the world calls illegal is refused from what
was sensed, with a :class:`Refusal` reason.

Perception (:meth:`NameTagsStage.perceive`), from sensors only:

* the station (the facing place): the base RFID reader over the stations' floor tags;
* the tags on the table: the project's object detector (:mod:`perception.objects`) on the
  head RGB-D camera; a tag's name is its printed colour code, and its place follows from
  its position along the row (the row's offset in the base frame is measured from the
  tags themselves, so base drift does not matter);
* the hands: holding from the fingertip touch sensors and the gripper encoder, the name
  from the hand's RFID reader.
"""

from __future__ import annotations

import enum
from collections.abc import Callable

import mujoco
import numpy as np

from perception.errors import FeatureNotSeenError
from perception.levelled_camera import Capture, LevelledCamera
from perception.objects import ObjectDetector, SeenObject
from perception.rfid import RfidReader
from robot_model.tiles import tile_centre
from scenes.built_scenes import BuiltScenes
from scenes.errors import BeyondSceneError, NoFocusActionsError
from scenes.name_tags import (
    FACING_Y,
    PLACE_SPACING,
    PLACE_X,
    STATION_TAG_PREFIX,
    TAG_HALF_SIZE,
    TAG_PREFIX,
    VIDEO_CAMERA,
    NameTagsScene,
    head_pan,
    work_region,
)
from scenes.stage import Percept
from scenes.workbench import TABLE_HEIGHT
from skills.arm.arms import LINE_SPACING, Arms
from skills.arm.grasp import APPROACH_HEIGHT, DESCENT_SPEED, grasp
from skills.arm.grasp_assist import TOUCH_THRESHOLD
from skills.arm.ik import line_targets
from skills.arm.motion import CheckPhase, GripperPhase, MovePhase, holds, run_phases
from skills.arm.park import park
from skills.arm.put import RELEASE_OPENING, UP, object_to_hand
from skills.arm.result import ArmFailure, ArmResult, refused
from skills.base.drive import DriveStraight
from skills.base.mobile_base import MobileBase, make_mobile_base
from skills.base.odometry import wrap_angle
from skills.base.turn import TurnInPlace
from skills.errors import UnreachableTargetError
from skills.result import SkillResult, SkillStatus, refused_as
from worlds.name_tags import NameTags, NameTagsConfig, tag_features

PERCEPTION_IMAGE_SIZE = (320, 240)
"""Width and height of the head camera's perception image, pixels."""
STATION_READ_RANGE = 0.03
"""Range of the base reader over the stations' floor tags, metres."""
HAND_READ_RANGE = 0.05
"""Range of a hand's reader over the tag it holds, metres."""
PLACE_TOLERANCE = 0.2
"""Largest offset of a tag from its place, in place spacings."""
RESTING_GAP = 0.012
"""Largest gap between a tag's bottom and the table top for the tag to lie on the table, m."""
PLACE_PROBE = 0.015
"""Half size of the square probed for table at a place, metres."""
TABLE_BAND = 0.03
"""Heights within this of the table top count as the table or a tag on it, metres."""
MIN_TABLE_PIXELS = 5
"""Pixels of table a place needs to be seen."""
RELEASE_HEIGHT = 0.003
"""Height above its resting pose at which a put tag is let go, metres."""
PUT_BUDGET = 6.0
"""Simulated-time budget of putting a tag down, seconds."""
MAX_TAGS = 12
"""Longest row the robot perceives whole from every station (the head pans to see it)."""
VIEW_SPAN = (MAX_TAGS - 1) * PLACE_SPACING
"""Farthest place from the facing one, along the row, the head camera sees whole, metres."""
CLOSING_YAW = np.pi / 2
"""Direction the fingers close along on a tag lying on its place, radians about the base's
+z: along the row, across the tag's narrow width (on its long faces; held by its two small
ends it pivoted between the fingertips and came loose while carried)."""
SCENES_KEPT = 4
"""Compiled scenes (with their renderers, about 160 MB each) kept for reuse; the least
recently used one is closed when another set of names needs a scene."""
SIDES = {"L": "left", "R": "right"}


class Refusal(enum.Enum):
    """Why the robot refused an action, from what it sensed."""

    ROW_END = "end of the row"
    """No place beyond the facing one in that direction."""
    NO_TAG = "no tag"
    """The facing place is empty (grasp)."""
    HANDS_FULL = "hands full"
    """The hand to grasp with (both, for ``G``) already holds a tag."""
    HAND_EMPTY = "hand empty"
    """The hand to put from holds nothing."""
    PLACE_OCCUPIED = "place occupied"
    """A tag lies on the facing place (put)."""


class NameTagsStage:
    """The robot at the table of a name-tags instance."""

    see_through: tuple[str, ...] = ()
    """Nothing is drawn translucent in videos."""
    video_cameras: tuple[str, ...] = (VIDEO_CAMERA,)
    """The camera beyond the table, looking at the row and the robot."""
    place_tolerance: float = PLACE_SPACING / 2
    """A tag knocked farther than this from where it would be has left its place, metres
    (half the places' spacing: the judge of ``deictic faults``, :mod:`scenes.faults`)."""

    def __init__(self) -> None:
        self._scenes: BuiltScenes[tuple[str, ...], tuple[NameTagsScene, ObjectDetector]] = (
            BuiltScenes(SCENES_KEPT, lambda built: built[1].close())
        )
        self._scene: NameTagsScene | None = None
        self._detector: ObjectDetector | None = None
        self._base: MobileBase | None = None
        self._readers: dict[str, RfidReader] = {}
        self._station = 0
        self.world: NameTags | None = None
        self.observer: Callable[[mujoco.MjData], None] | None = None
        """Called after every control period of a skill (videos record through it)."""

    @property
    def scene(self) -> NameTagsScene:
        """The scene of the current instance."""
        return self._scene

    def close(self) -> None:
        """Free the renderers."""
        self._scenes.close()

    def check(self, world: NameTags) -> None:
        """Check that the head camera sees ``world``'s whole row from every station.

        Raises:
            BeyondSceneError: If the row has more than :data:`MAX_TAGS` tags.
        """
        if world.size() > MAX_TAGS:
            raise BeyondSceneError(
                f"name_tags rows of {world.size()} tags are beyond the MuJoCo table (the "
                f"head camera sees places up to {VIEW_SPAN:.2f} m along the row from the "
                f"facing one); valid: 2 to {MAX_TAGS} tags"
            )

    def reset(self, world: NameTags) -> None:
        """Set the tags on their start places and the robot at station 0, hands empty.

        Raises:
            BeyondSceneError: If the row is longer than the robot perceives whole.
        """
        self.check(world)
        key = tuple(sorted(world.names))
        self._scene, self._detector = self._scenes.get(key, lambda: _build(key))
        scene = self._scene
        scene.reset(world.names)
        model, data = scene.model, scene.data
        self._readers = {
            "station": RfidReader(
                model, scene.prefix + "base_rfid_reader", STATION_READ_RANGE, STATION_TAG_PREFIX
            ),
            **{
                side: RfidReader(
                    model, f"{scene.prefix}{side}_hand_rfid_reader", HAND_READ_RANGE, TAG_PREFIX
                )
                for side in SIDES.values()
            },
        }
        self._base = make_mobile_base(model, data, (0, 0), 0.0, 90.0, observer=self._observe)
        self._station = 0
        scene.workbench.arms.runner.observer = self._observe
        self.world = world

    def _observe(self, data: mujoco.MjData) -> None:
        if self.observer is not None:
            self.observer(data)

    # ------------------------------------------------------------- perception
    def _sense(self) -> tuple[NameTagsConfig, dict[int, SeenObject], float, Capture]:
        """Sense the configuration, the tags on the table by place, the row's offset along
        the base's y axis (metres) and the head camera's capture."""
        data = self.scene.data
        capture = self._detector.camera.capture(data)
        station = self._readers["station"].read(data)
        if station is None:
            raise FeatureNotSeenError("the base reader reads no station tag")
        facing = int(station)
        arms = self.scene.workbench.arms
        hands = {}
        for side in SIDES.values():
            name = self._readers[side].read(data) if holds(arms, side) else None
            if holds(arms, side) and name is None:
                raise FeatureNotSeenError(f"the {side} hand holds a tag whose RFID it cannot read")
            hands[side] = name
        lying = [
            seen
            for seen in self._detector.measure(capture)
            if seen.bottom <= TABLE_HEIGHT + RESTING_GAP and abs(seen.position[0] - PLACE_X) < 0.02
        ]
        offsets = [(FACING_Y - seen.position[1]) / PLACE_SPACING for seen in lying]
        shift = float(np.median([o - round(o) for o in offsets])) if offsets else 0.0
        places: dict[int, SeenObject] = {}
        for seen, offset in zip(lying, offsets, strict=True):
            if abs(offset - shift - round(offset - shift)) > PLACE_TOLERANCE:
                raise FeatureNotSeenError(f"tag {seen.name} lies between places ({offset:.2f})")
            place = facing + round(offset - shift)
            if place in places or not 0 <= place < self.scene.places:
                raise FeatureNotSeenError(f"tag {seen.name} seen on place {place}")
            places[place] = seen
        table = tuple(places[p].name if p in places else None for p in range(self.scene.places))
        config = NameTagsConfig(table, facing, hands["left"], hands["right"])
        return config, places, shift * PLACE_SPACING, capture

    def perceive(self) -> Percept[NameTagsConfig]:
        """Return the perceived configuration, quantities and features."""
        config, _, _, _ = self._sense()
        seen = {*config.table, config.left, config.right} - {None}
        missing = sorted(set(self.world.names) - seen)
        if missing:
            raise FeatureNotSeenError(f"tags {missing} are seen neither on a place nor in a hand")
        return self._percept(config)

    def expected(self, config: NameTagsConfig) -> Percept[NameTagsConfig]:
        """Return what the robot should perceive in ``config``, shaped as :meth:`perceive`."""
        return self._percept(config)

    def _percept(self, config: NameTagsConfig) -> Percept[NameTagsConfig]:
        table, robot = config.table, config.robot
        held = tuple(tag for tag in (config.left, config.right) if tag is not None)
        left = table[robot - 1] if robot > 0 else None
        right = table[robot + 1] if robot < len(table) - 1 else None
        at_end = robot == len(table) - 1
        quantities = {
            "station": robot,
            "left hand": config.left,
            "right hand": config.right,
            "facing tag": table[robot],
            "left neighbour": left,
            "right neighbour": right,
            "row": " ".join(tag or "-" for tag in table),
        }
        features = tag_features(held, table[robot], left, right, at_end)
        return Percept(config, quantities, features)

    # ---------------------------------------------------------------- actions
    def focus(self, action: str) -> SkillResult:
        """name_tags has no focus actions.

        Raises:
            NoFocusActionsError: Always.
        """
        raise NoFocusActionsError(f"name_tags has no focus action {action!r}")

    def act(self, action: str) -> SkillResult:
        """Sense, then drive, grasp, put or refuse (see the module doc)."""
        config, places, shift, capture = self._sense()
        facing = config.robot
        arms = self.scene.workbench.arms
        if action in ("R", "L"):
            step = 1 if action == "R" else -1
            if not _table_at(capture, FACING_Y + shift - step * PLACE_SPACING):
                return refused_as(Refusal.ROW_END, f"the table ends {SIDES[action]} of the place")
            return self._drive(step)
        if action in ("G", "GL", "GR"):
            if facing not in places:
                return refused_as(Refusal.NO_TAG, "nothing on the facing place")
            free = [side for side in ("left", "right") if getattr(config, side) is None]
            side = SIDES[action[1]] if action != "G" else (free[0] if free else None)
            if side not in free:
                return refused_as(Refusal.HANDS_FULL, f"no free hand for {action}")
            seen = places[facing]
            picked = _then(  # across the narrow width: on the long faces, fingers along the row
                self._over_place(side),
                lambda: (
                    grasp(
                        arms, side, seen.position, seen.yaw, seen.half_size[0], seen.half_size[2]
                    ).result
                ),
            )
            return _then(picked, lambda: park(arms, [side]).result)
        side = SIDES[action[1]]
        if getattr(config, side) is None:
            return refused_as(Refusal.HAND_EMPTY, f"the {side} hand holds no tag")
        if facing in places:
            return refused_as(Refusal.PLACE_OCCUPIED, f"{places[facing].name} is on the place")
        target = np.array([PLACE_X, FACING_Y + shift, TABLE_HEIGHT + TAG_HALF_SIZE[2]])
        placed = _then(self._over_place(side), lambda: _place(arms, side, target).result)
        return _then(placed, lambda: park(arms, [side]).result)

    def _over_place(self, side: str) -> SkillResult:
        """Bring ``side``'s hand over the facing place (the other arm keeps its reference)."""
        arms = self.scene.workbench.arms
        target = np.array(arms.reference)
        arm = slice(0, 7) if side == "left" else slice(7, 14)
        target[arm] = self.scene.over_place[side][arm]
        holding = [side] if holds(arms, side) else []
        return run_phases(arms, [MovePhase(target, holding=holding)], PUT_BUDGET).result

    def _drive(self, step: int) -> SkillResult:
        """Drive to the next station: quarter turn, one spacing straight, turn back; the head
        pans meanwhile to keep the row's middle in view (``head_pan``)."""
        base = self._base
        odometry = base.odometry
        origin = self._station_point(self._station)
        heading = -np.pi / 2 if step > 0 else np.pi / 2
        target = self._station_point(self._station + step)
        skills = [
            lambda: TurnInPlace(
                base.base_io, odometry, wrap_angle(heading - odometry.heading), origin
            ),
            lambda: DriveStraight(base.base_io, odometry, PLACE_SPACING, origin, heading),
            lambda: TurnInPlace(base.base_io, odometry, wrap_angle(-odometry.heading), target),
        ]
        model = self.scene.model
        pan = head_pan(self.scene.places, self._station + step)  # the head turns meanwhile
        self.scene.data.ctrl[model.actuator(f"{self.scene.prefix}head_pan").id] = pan
        seconds, steps = 0.0, 0
        for skill in skills:
            result = base.runner.run(skill())
            seconds += result.sim_seconds
            steps += result.steps
            if not result.done:
                return SkillResult(SkillStatus.FAILED, result.reason, seconds, steps)
        self._station += step
        return SkillResult(SkillStatus.DONE, "", seconds, steps)

    @staticmethod
    def _station_point(station: int) -> tuple[float, float]:
        """Station ``station`` in the odometry frame (the robot starts at station 0)."""
        x, y = tile_centre(0, 0)
        return (x, y - station * PLACE_SPACING)


def _place(arms: Arms, side: str, position: np.ndarray) -> ArmResult:
    """Put the held tag down with its centre at ``position`` (base frame): carried above
    the place, lowered to ``RELEASE_HEIGHT`` above its resting pose, released and left.

    ``skills.arm.put`` presses the tag onto the table until the hand lags; a tag held at
    its two ends pivots under that press and slips out of one finger, so the tag is let go
    just above the table instead (it drops ``RELEASE_HEIGHT``).
    """
    target = object_to_hand(arms, side, position + RELEASE_HEIGHT * UP, CLOSING_YAW)
    try:
        above = target.shifted(APPROACH_HEIGHT * UP)
        transfer = arms.transfer(side, above)
        q_above = transfer[-1] if transfer[-1].ndim == 1 else transfer[-1][-1]
        descent = arms.solve_path(
            [{side: t} for t in line_targets(above, target, LINE_SPACING)], seed=q_above
        )
    except UnreachableTargetError as error:
        return refused(ArmFailure.UNREACHABLE, str(error))
    holding = (side,)
    phases = [
        *(MovePhase(move, holding=holding) for move in transfer),
        MovePhase(descent, holding=holding, speed_scale=DESCENT_SPEED),
        GripperPhase(side, arms.io.gripper_opening(side) + RELEASE_OPENING),
        MovePhase(lambda arms: arms.line_path(side, APPROACH_HEIGHT * UP)),
        CheckPhase(
            lambda arms: max(arms.io.fingertip_forces(side)) < TOUCH_THRESHOLD, ArmFailure.STUCK
        ),
    ]
    result = run_phases(arms, phases, PUT_BUDGET)
    if result.done:
        arms.held[side] = None
    return result


def _table_at(capture: Capture, y: float) -> bool:
    """Whether the head camera sees the table top (or a tag on it) at the place centred at
    base-frame ``y`` on the row line."""
    points = capture.points
    near = (
        capture.seen
        & (np.abs(points[..., 0] - PLACE_X) < PLACE_PROBE)
        & (np.abs(points[..., 1] - y) < PLACE_PROBE)
        & (np.abs(points[..., 2] - TABLE_HEIGHT) < TABLE_BAND)
    )
    return int(near.sum()) >= MIN_TABLE_PIXELS


def _then(first: SkillResult, second: Callable[[], SkillResult]) -> SkillResult:
    """Run ``second`` after ``first`` if it is done; the sum of both, failed unless both
    are done."""
    if not first.done:  # the robot chose to act on what it sensed: a refusal is a failure
        return SkillResult(SkillStatus.FAILED, first.reason, first.sim_seconds, first.steps)
    after = second()
    status = SkillStatus.DONE if after.done else SkillStatus.FAILED
    return SkillResult(
        status, after.reason, first.sim_seconds + after.sim_seconds, first.steps + after.steps
    )


def _build(names: tuple[str, ...]) -> tuple[NameTagsScene, ObjectDetector]:
    """Build the scene of a row of ``names`` and its head-camera detector."""
    scene = NameTagsScene(names)
    camera = LevelledCamera(scene.model, scene.prefix, "head_rgbd", *PERCEPTION_IMAGE_SIZE)
    region = work_region(scene.places)
    wide = (region.y_range[0] - 1.0, region.y_range[1] + 1.0)  # the base drives along
    detector = ObjectDetector(
        camera, scene.legend, type(region)(region.height, region.x_range, wide)
    )
    return scene, detector
