"""The green-box world acted out by the robot in a warehouse aisle.

A :class:`GreenBoxStage` owns the aisle of one instance (:mod:`scenes.green_box_scene`),
the robot's aisle perception (:mod:`perception.green_box`) and its mental state: the
focus pointer and its record of the row (what the camera last saw on each pallet, kept
up to date by what it sees at the faced pallet; the load cells count every pallet's boxes
after every action). The physical actions, each from what the sensors say:

* ``NXT`` drives the base along the aisle to the next pallet the load cells weigh boxes
  on (cyclic: from the last, back to the first); ``LEFT``/``RIGHT`` (reversing
  learning's undo moves) drive one pallet;
* ``G`` grasps the top box of the faced stack (as the head camera sees it) with the
  left hand, checks the tag it reads is the colour the camera saw, and lifts it to the
  looking posture;
* ``PS`` puts the held box on the faced stack's top box;
* ``PP`` drives to the first pallet at or right of the robot the load cells weigh empty,
  checks with the camera that it is empty, and puts the box on its deck.

An action the world calls illegal is refused from what the sensors say, before anything
moves, with a :class:`Refusal`. Focus actions are mental: the pointer moves by the world's
own rules over the perceived configuration; nothing moves.
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Mapping
from types import MappingProxyType
from typing import ClassVar

import mujoco
import numpy as np

from perception.green_box import AislePerception, AisleSighting
from perception.levelled_camera import LevelledCamera
from perception.objects import ObjectDetector
from perception.rfid import RfidReader
from robot_model.home import ROBOT_PREFIX
from scenes.built_scenes import BuiltScenes
from scenes.green_box_scene import (
    BOX_EDGE,
    DECK_TOP,
    IMAGE_SIZE,
    LEGEND,
    PALLET_SPACING,
    PLACE_TAG_PREFIX,
    WORK_SIDE,
    GreenBoxScene,
    faced_region,
    stop_xy,
)
from scenes.kept_reading import KeptReading
from scenes.stage import Percept
from skills.arm.grasp import grasp
from skills.arm.put import put
from skills.base.drive import DriveStraight
from skills.result import SkillResult, SkillStatus, combined, refused_for
from worlds.green_box import GreenBox, GreenBoxConfig

HAND_TAG_RANGE = 0.05
"""Read range of the hand's RFID reader: only the tag of the box in the hand, metres."""
PLACE_TAG_RANGE = 0.1
"""Read range of the base's RFID reader over the floor tags, metres."""
CLOSING_YAW = 0.01
"""Closing direction of the left hand on a box square to the aisle, radians (just above
zero: the left hand reaches high stacks with its wrist turned so)."""
SQUARING_YAW = 0.15
"""Largest yaw below zero the closing fingers square up, radians."""
MOVE_BUDGET = 8.0
"""Simulated-time budget of a grasp or a put, seconds."""
SCENES_KEPT = 8
"""Most compiled scenes (start arrangements) kept for later resets, the least recently
used freed first: each holds a model and a rendering context, and random instances are
all different (a run of 1,250 random actions kept 15 GB of them)."""


class Refusal(enum.Enum):
    """Why an action was refused (nothing moved)."""

    HOLDING = "the hand already holds a box"
    NOT_HOLDING = "the hand holds no box"
    EMPTY_PALLET = "the faced pallet holds no box"
    NO_OTHER_STACK = "no other pallet holds boxes"


def closing_yaw(yaw: float) -> float:
    """The left hand's closing direction on a box of ``yaw``, radians: the yaw turned by
    quarter turns into ``[-pi/4, pi/4)``, a little below zero taken as
    :data:`CLOSING_YAW` (the closing fingers square the box up)."""
    square = float((yaw + np.pi / 4) % (np.pi / 2) - np.pi / 4)
    return square + np.pi / 2 if square < -SQUARING_YAW else max(square, CLOSING_YAW)


def _build(pallets: tuple[str, ...]) -> tuple[GreenBoxScene, AislePerception]:
    """Build the aisle of ``pallets`` and the robot's perception of it."""
    scene = GreenBoxScene(pallets)
    model = scene.model
    camera = LevelledCamera(model, ROBOT_PREFIX, "head_rgbd", *IMAGE_SIZE)
    base_reader = f"{ROBOT_PREFIX}base_rfid_reader"
    hand_reader = f"{ROBOT_PREFIX}{WORK_SIDE}_hand_rfid_reader"
    perception = AislePerception(
        model,
        # each run of one colour is its own region: a colour that recurs higher up the
        # stack (R, Y, R) is several runs, not one object
        ObjectDetector(camera, LEGEND, faced_region(), one_per_colour=False),
        RfidReader(model, base_reader, PLACE_TAG_RANGE, PLACE_TAG_PREFIX),
        RfidReader(model, hand_reader, HAND_TAG_RANGE),
        scene.load_cells(),
        scene.box_weight(),
        DECK_TOP,
        BOX_EDGE,
    )
    return scene, perception


class GreenBoxStage:
    """The robot in the aisle of a green-box instance."""

    see_through: tuple[str, ...] = ()
    """No material needs drawing translucent."""
    video_cameras: tuple[str, ...] = ()
    """No fixed scene camera: videos follow the robot's base."""
    video_view: ClassVar[Mapping[str, float]] = MappingProxyType(
        {"distance": 2.0, "elevation": -40.0, "azimuth": -120.0}
    )
    """The video camera's distance (m), elevation and azimuth (degrees): from beyond the
    pallets, looking down at the faced stack with the robot behind it."""

    def __init__(self) -> None:
        self.scene: GreenBoxScene | None = None
        self.perception: AislePerception | None = None
        self.world: GreenBox | None = None
        self.row: list[str] = []
        self.focus_place = 0
        self._reading: KeptReading[AisleSighting] = KeptReading()
        self._built: BuiltScenes[tuple[str, ...], tuple[GreenBoxScene, AislePerception]] = (
            BuiltScenes(SCENES_KEPT, lambda built: built[1].close())
        )
        self.observer: Callable[[mujoco.MjData], None] | None = None
        """Called after every control period of a skill (videos record through it)."""

    def close(self) -> None:
        """Free the rendering contexts of every scene built."""
        self._built.close()
        self.scene = self.perception = None

    def reset(self, world: GreenBox) -> None:
        """Set the boxes out on ``world``'s pallets, the robot at the first stack.

        A scene is built once per start arrangement and reset afterwards (the
        :data:`SCENES_KEPT` most recently used are kept).
        """
        self.scene, self.perception = self._built.get(world.pallets, lambda: _build(world.pallets))
        start = world.start()
        self.scene.reset(start.robot)
        self.scene.arms.runner.observer = self._observe
        self.scene.runner.observer = self._observe
        self.world = world
        self.row = list(world.pallets)  # the warehouse's inventory of the start
        self.focus_place = start.focus
        self._reading.drop()

    def _observe(self, data: mujoco.MjData) -> None:
        if self.observer is not None:
            self.observer(data)

    # ------------------------------------------------------------ perception
    def look_afresh(self) -> None:
        """Drop the last reading if the scene has moved since (:mod:`scenes.kept_reading`)."""
        self._reading.drop_if_stale(self.scene.data)

    def sight(self) -> AisleSighting:
        """The sensors' reading now (the last one while nothing has moved)."""
        if self._reading.value is None:
            sighting = self._reading.keep(self.perception.sight(self.scene.data), self.scene.data)
            if sighting.place is not None:
                self.row[sighting.place] = sighting.stack
        return self._reading.value

    def _config(self, seen: AisleSighting) -> GreenBoxConfig:
        return GreenBoxConfig(tuple(self.row), seen.place, seen.held, self.focus_place)

    def perceive(self) -> Percept[GreenBoxConfig]:
        """Return the perceived configuration, the sensors' quantities and the features."""
        seen = self.sight()
        return self._percept(self._config(seen), seen)

    def expected(self, config: GreenBoxConfig) -> Percept[GreenBoxConfig]:
        """Return what the robot should perceive in ``config``."""
        should = AisleSighting(
            config.robot,
            config.pallets[config.robot],
            tuple(len(p) for p in config.pallets),
            config.holding,
        )
        return self._percept(config, should)

    def _percept(self, config: GreenBoxConfig, seen: AisleSighting) -> Percept[GreenBoxConfig]:
        quantities = {
            "place tag": seen.place,
            "faced stack": seen.stack,
            "loads": seen.loads,
            "held tag": seen.held,
            "focus": config.focus,
        }
        return Percept(config, quantities, self.world.features(config))

    # ----------------------------------------------------------- the actions
    def focus(self, action: str) -> SkillResult:
        """Move the focus pointer over the perceived configuration; nothing moves."""
        self.focus_place = self.world.step(self._config(self.sight()), action).focus
        return SkillResult(SkillStatus.DONE, "", 0.0, 0)

    def act(self, action: str) -> SkillResult:
        """Run the skills of ``action`` (``NXT``, ``G``, ``PS``, ``PP``, ``LEFT``,
        ``RIGHT``), or refuse it."""
        spec = self.world.action(action)  # raises for an unknown action
        if spec.kind == "focus":
            return self.focus(action)
        seen = self.sight()
        before = self._config(seen)
        result = {
            "NXT": self._next,
            "LEFT": lambda s: self._drive(s.place, (s.place - 1) % len(s.loads)),
            "RIGHT": lambda s: self._drive(s.place, (s.place + 1) % len(s.loads)),
            "G": self._grasp,
            "PS": self._put_on_stack,
            "PP": self._put_on_pallet,
        }[action](seen)
        if result.status is not SkillStatus.REFUSED:
            self._reading.drop()
        if result.done:
            self.focus_place = self.world.step(before, action).focus
        return result

    def _next(self, seen: AisleSighting) -> SkillResult:
        count = len(seen.loads)
        ahead = [(seen.place + k) % count for k in range(1, count)]
        target = next((i for i in ahead if seen.loads[i]), None)
        if target is None:
            return refused_for(Refusal.NO_OTHER_STACK)
        return self._drive(seen.place, target)

    def _drive(self, place: int, target: int) -> SkillResult:
        """Drive along the aisle line from stop ``place`` to stop ``target``."""
        scene = self.scene
        skill = DriveStraight(
            scene.runner.base_io,
            scene.odometry,
            distance=PALLET_SPACING * (target - place),
            origin=stop_xy(place),
            heading=0.0,
        )
        result = scene.runner.run(skill)
        arrived = self.perception.place(scene.data)
        if result.done and arrived != target:
            return combined([result], f"drove to pallet {target}, the floor tag reads {arrived}")
        return result

    def _grasp(self, seen: AisleSighting) -> SkillResult:
        if seen.held is not None:
            return refused_for(Refusal.HOLDING)
        if not seen.stack:
            return refused_for(Refusal.EMPTY_PALLET)
        colour = seen.stack[-1]
        top = max(seen.regions, key=lambda item: item.top)
        arms = self.scene.arms
        centre = np.array([*top.position[:2], top.top - BOX_EDGE / 2])
        half = BOX_EDGE / 2
        steps = [
            grasp(arms, WORK_SIDE, centre, closing_yaw(top.yaw), half, half, MOVE_BUDGET).result
        ]
        if steps[-1].done:
            held = self.perception.held(self.scene.data)
            if held != colour:
                return combined(steps, f"the hand reads tag {held!r}, the camera saw {colour!r}")
            steps.append(self.scene.look().result)
        return combined(steps)

    def _put_on_stack(self, seen: AisleSighting) -> SkillResult:
        if seen.held is None:
            return refused_for(Refusal.NOT_HOLDING)
        if not seen.stack:
            return refused_for(Refusal.EMPTY_PALLET)
        top = max(seen.regions, key=lambda item: item.top)
        return self._put_at(np.array([*top.position[:2], top.top + BOX_EDGE / 2]), [])

    def _put_on_pallet(self, seen: AisleSighting) -> SkillResult:
        if seen.held is None:
            return refused_for(Refusal.NOT_HOLDING)
        count = len(seen.loads)
        ahead = [(seen.place + k) % count for k in range(count)]
        target = next(i for i in ahead if not seen.loads[i])  # N - 1 boxes stand on N pallets
        steps = []
        if target != seen.place:
            steps.append(self._drive(seen.place, target))
            if not steps[-1].done:
                return combined(steps)
        if self.perception.faced(self.scene.data)[0]:
            return combined(steps, f"pallet {target} weighs empty, the camera sees boxes on it")
        deck = self.scene.pallet_in_base(target)
        return self._put_at(deck + np.array([0.0, 0.0, BOX_EDGE / 2]), steps)

    def _put_at(self, centre: np.ndarray, steps: list[SkillResult]) -> SkillResult:
        arms = self.scene.arms
        steps.append(put(arms, WORK_SIDE, centre, CLOSING_YAW, MOVE_BUDGET).result)
        if steps[-1].done:
            steps.append(self.scene.look().result)
        return combined(steps)
