"""The hanoi world acted out by the robot among three pallets.

A :class:`HanoiStage` owns the warehouse of one instance (:mod:`scenes.hanoi_scene`),
the robot's warehouse perception (:mod:`perception.hanoi`) and its record of the three
stacks: what the camera last saw on each pallet (the instance's inventory at the start;
the camera sees the faced pallet at every perception and before every grasp and put),
less the box a grasp took and plus the box a put left, each named by the hand's RFID
tag. The load cells count every pallet's boxes after every action; the IMU heading
says which pallet the robot faces.

Each move (``MLR`` ... ``MFR``, and reversing learning's ``UNDO_*``) names the pallet the
box comes from, the one it goes to and the one faced afterwards
(:func:`worlds.hanoi.move_pallets`). It is refused, before anything moves, when the load
cell weighs the first pallet empty or the camera's record says the second pallet's top
box is smaller (:func:`worlds.hanoi.move_blocker` on the perceived sizes). Otherwise the
base turns in place to face the first pallet, the camera checks its stack, the left hand
grasps the top box (the camera's centre, top and size) and lifts it to the looking
posture, the hand's RFID tag must carry the size the camera read; the base turns to the
second pallet, the camera checks it, the hand puts the box on its top box (or the deck
centre) and returns to looking; the base turns to face the last pallet.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Callable, Mapping
from types import MappingProxyType
from typing import ClassVar

import mujoco
import numpy as np

from perception.errors import PerceptionError
from perception.hanoi import WarehousePerception, WarehouseSighting
from perception.levelled_camera import LevelledCamera
from perception.objects import ObjectDetector, SeenObject
from perception.rfid import RfidReader
from robot_model.home import ROBOT_PREFIX
from scenes.built_scenes import BuiltScenes
from scenes.errors import BeyondSceneError
from scenes.green_box_scene import DECK_TOP, IMAGE_SIZE, WORK_SIDE, faced_region, look
from scenes.green_box_stage import CLOSING_YAW, HAND_TAG_RANGE, MOVE_BUDGET, closing_yaw
from scenes.hanoi_scene import CENTRE, EDGES, LEGEND, HanoiScene, facing_heading, size_tag
from scenes.kept_reading import KeptReading
from scenes.stage import Percept
from skills.arm.grasp import grasp
from skills.arm.put import put
from skills.base.turn import TurnInPlace
from skills.result import SkillResult, SkillStatus, combined, refused_as, refused_for
from worlds.hanoi import PALLETS, Hanoi, HanoiConfig, move_blocker, move_pallets

MAX_BOXES = len(EDGES)
"""Most boxes staged: one of each size the warehouse builds (the 50 mm box, the widest,
opens each finger 37 mm of the 40 mm the gripper allows)."""
TURN_SETTLED = 0.02
"""Heading error under which the robot already faces a pallet (no turn), radians."""

Stacks = list[tuple[int, ...]]


class Refusal(enum.Enum):
    """Why a move was refused (nothing moved)."""

    EMPTY_PALLET = "the load cell weighs the pallet the box should come from empty"
    ONTO_SMALLER = "the camera saw a smaller box on top of the pallet it should go on"


def _build(boxes: int) -> tuple[HanoiScene, WarehousePerception]:
    """Build the warehouse of ``boxes`` boxes and the robot's perception of it."""
    scene = HanoiScene(boxes)
    camera = LevelledCamera(scene.model, ROBOT_PREFIX, "head_rgbd", *IMAGE_SIZE)
    hand_reader = f"{ROBOT_PREFIX}{WORK_SIDE}_hand_rfid_reader"
    perception = WarehousePerception(
        scene.model,
        ObjectDetector(camera, LEGEND, faced_region()),
        RfidReader(scene.model, hand_reader, HAND_TAG_RANGE),
        scene.load_cells(),
        scene.box_weight(),
        DECK_TOP,
        EDGES,
    )
    return scene, perception


class HanoiStage:
    """The robot among the three pallets of a hanoi instance."""

    see_through: tuple[str, ...] = ()
    """No material needs drawing translucent."""
    video_cameras: tuple[str, ...] = ()
    """No fixed scene camera: videos follow the robot's base."""
    video_view: ClassVar[Mapping[str, float]] = MappingProxyType(
        {"distance": 1.6, "elevation": -65.0, "azimuth": -150.0}
    )
    """The video camera's distance (m), elevation and azimuth (degrees): steeply above
    the robot, all three pallets and their stacks in view while it turns between them."""

    def __init__(self) -> None:
        self.scene: HanoiScene | None = None
        self.perception: WarehousePerception | None = None
        self.world: Hanoi | None = None
        self.record: Stacks = []
        self._reading: KeptReading[WarehouseSighting] = KeptReading()
        self._built: BuiltScenes[int, tuple[HanoiScene, WarehousePerception]] = BuiltScenes(
            MAX_BOXES, lambda built: built[1].close()
        )
        self.observer: Callable[[mujoco.MjData], None] | None = None
        """Called after every control period of a skill (videos record through it)."""

    def close(self) -> None:
        """Free the rendering contexts of every scene built."""
        self._built.close()
        self.scene = self.perception = None

    def check(self, world: Hanoi) -> None:
        """Check that the robot can move ``world``'s boxes in the warehouse.

        Raises:
            BeyondSceneError: If ``world`` has more than :data:`MAX_BOXES` boxes.
        """
        if world.boxes > MAX_BOXES:
            raise BeyondSceneError(
                f"hanoi with {world.boxes} boxes is beyond the MuJoCo warehouse (it builds "
                f"boxes of {len(EDGES)} sizes); valid: 1 to {MAX_BOXES} boxes"
            )

    def reset(self, world: Hanoi) -> None:
        """Stack ``world``'s boxes on Source, the robot facing Destination.

        A scene is built once per number of boxes and reset afterwards.
        """
        self.check(world)
        self.scene, self.perception = self._built.get(world.boxes, lambda: _build(world.boxes))
        self.world = world
        start = world.start()
        rank = {size: index for index, size in enumerate(world.sizes)}
        self.record = [tuple(rank[size] for size in stack) for stack in start.stacks]
        self.scene.reset(self.record, start.facing)
        self.scene.arms.runner.observer = self._observe
        self.scene.runner.observer = self._observe
        self._reading.drop()

    def _observe(self, data: mujoco.MjData) -> None:
        if self.observer is not None:
            self.observer(data)

    # ------------------------------------------------------------ perception
    def look_afresh(self) -> None:
        """Drop the last reading if the scene has moved since (:mod:`scenes.kept_reading`)."""
        self._reading.drop_if_stale(self.scene.data)

    def sight(self) -> WarehouseSighting:
        """The sensors' reading now (the last one while nothing has moved); the faced
        stack goes into the record."""
        if self._reading.value is None:
            sighting = self._reading.keep(self.perception.sight(self.scene.data), self.scene.data)
            self.record[self.scene.faced_pallet()] = sighting.ranks
        return self._reading.value

    def _config(self) -> HanoiConfig:
        sizes = self.world.sizes
        stacks = tuple(tuple(sizes[rank] for rank in stack) for stack in self.record)
        return HanoiConfig((stacks[0], stacks[1], stacks[2]), self.scene.faced_pallet())

    def perceive(self) -> Percept[HanoiConfig]:
        """Return the perceived configuration, the sensors' quantities and the features."""
        seen = self.sight()
        config = self._config()
        return self._percept(config, seen.loads, seen.held)

    def expected(self, config: HanoiConfig) -> Percept[HanoiConfig]:
        """Return what the robot should perceive in ``config``."""
        return self._percept(config, tuple(len(stack) for stack in config.stacks), None)

    def _percept(
        self, config: HanoiConfig, loads: tuple[int, ...], held: int | None
    ) -> Percept[HanoiConfig]:
        quantities = {
            "facing": PALLETS[config.facing],
            "faced stack": config.stacks[config.facing],
            "loads": loads,
            "held tag": held,
        }
        return Percept(config, quantities, self.world.features(config))

    # ----------------------------------------------------------- the actions
    def focus(self, action: str) -> SkillResult:
        """Hanoi has no focus actions.

        Raises:
            worlds.errors.UnknownActionError: For any action that is not the world's.
        """
        self.world.action(action)  # raises for an unknown action
        return SkillResult(SkillStatus.DONE, "", 0.0, 0)

    def act(self, action: str) -> SkillResult:
        """Run the skills of the move ``action``, or refuse it."""
        self.world.action(action)  # raises for an unknown action
        seen = self.sight()
        faced = self.scene.faced_pallet()
        origin, target, face = move_pallets(faced, action)
        if not seen.loads[origin]:
            return refused_for(Refusal.EMPTY_PALLET)
        if move_blocker(self.record[origin], self.record[target]) == "smaller":
            moved, below = EDGES[self.record[origin][-1]], EDGES[self.record[target][-1]]
            return refused_as(
                Refusal.ONTO_SMALLER,
                f"a {1000 * moved:.0f} mm box onto a {1000 * below:.0f} mm box",
            )
        self._reading.drop()
        steps: list[SkillResult] = []
        for part in (
            lambda: self._turn_to(origin),
            lambda: self._grasp(origin, seen.stack if origin == faced else None),
            lambda: self._turn_to(target),
            lambda: self._put(target),
            lambda: self._turn_to(face),
        ):
            steps.append(part())
            if not steps[-1].done:
                break
        return combined(steps)

    def _turn_to(self, pallet: int) -> SkillResult:
        """Turn in place about the centre until the robot faces ``pallet``."""
        scene = self.scene
        angle = math.remainder(facing_heading(pallet) - scene.odometry.heading, 2 * math.pi)
        if abs(angle) < TURN_SETTLED:
            return SkillResult(SkillStatus.DONE, "", 0.0, 0)
        result = scene.runner.run(TurnInPlace(scene.runner.base_io, scene.odometry, angle, CENTRE))
        if result.done and scene.faced_pallet() != pallet:
            return combined([result], f"turned to pallet {PALLETS[pallet]}, the IMU disagrees")
        return result

    def _recorded_stack(
        self, pallet: int, holding: bool = False
    ) -> tuple[tuple[SeenObject, ...], str | None]:
        """The camera's boxes on the faced ``pallet`` (``holding``: the held box may hang
        in view), and why they are not the record's (``None`` when they are)."""
        try:
            stack, ranks = self.perception.faced(self.scene.data, holding)
        except PerceptionError as error:
            return (), f"pallet {PALLETS[pallet]}: {error}"
        if ranks != self.record[pallet]:
            return stack, f"pallet {PALLETS[pallet]} shows sizes {ranks}, not {self.record[pallet]}"
        return stack, None

    def _grasp(self, pallet: int, stack: tuple[SeenObject, ...] | None) -> SkillResult:
        """Grasp the top box of the faced ``pallet`` (``stack``: the camera's boxes there,
        ``None`` to look) and lift it to the looking posture; the record loses it once
        the hand's tag says it is the box the camera saw on top."""
        if stack is None:
            stack, wrong = self._recorded_stack(pallet)
            if wrong is not None:
                return combined([], wrong)
        rank = self.record[pallet][-1]
        top, edge = stack[-1], EDGES[rank]
        centre = np.array([*top.position[:2], top.top - edge / 2])
        arms = self.scene.arms
        half = edge / 2
        steps = [
            grasp(arms, WORK_SIDE, centre, closing_yaw(top.yaw), half, half, MOVE_BUDGET).result
        ]
        if not steps[-1].done:
            return combined(steps)
        held = self.perception.held(self.scene.data)
        if held != int(size_tag(rank)):
            return combined(steps, f"the hand reads tag {held!r}, the camera saw {size_tag(rank)}")
        steps.append(look(arms).result)
        if steps[-1].done:
            self.record[pallet] = self.record[pallet][:-1]
        return combined(steps)

    def _put(self, pallet: int) -> SkillResult:
        """Put the held box on the camera's top box of the faced ``pallet`` (or its deck
        centre) and return to the looking posture; the record gains the box the hand's
        tag names (the camera sees it at the next perception facing ``pallet``)."""
        stack, wrong = self._recorded_stack(pallet, holding=True)
        if wrong is not None:
            return combined([], wrong)
        held = self.perception.held(self.scene.data)
        tags = [int(size_tag(r)) for r in range(len(EDGES))]
        if held not in tags:
            return combined([], f"the hand reads tag {held!r}, no box's")
        rank = tags.index(held)
        edge = EDGES[rank]
        if stack:
            centre = np.array([*stack[-1].position[:2], stack[-1].top + edge / 2])
        else:
            centre = self.scene.pallet_in_base(pallet) + np.array([0.0, 0.0, edge / 2])
        arms = self.scene.arms
        steps = [put(arms, WORK_SIDE, centre, CLOSING_YAW, MOVE_BUDGET).result]
        if steps[-1].done:
            steps.append(look(arms).result)
        if all(step.done for step in steps):
            self.record[pallet] = (*self.record[pallet], rank)
        return combined(steps)
