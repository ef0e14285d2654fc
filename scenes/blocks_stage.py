"""The blocks world acted out by the robot: one-hand moves of blocks seen by the head camera.

A :class:`BlocksStage` owns the table scene of one set of blocks
(:mod:`scenes.blocks_scene`), the object detector (:mod:`perception.objects`) and the
robot's mental state (the focus pointer and the virtual sticker, 5.3). Every physical
action starts from what the head camera sees:

* ``MOVT`` moves the focus stack's top block to a free place on the table;
* ``MOVS`` moves the stickered block onto the focus stack's top block;
* ``MOV.X.Y`` (the undo moves of reversing learning) moves block X onto Y or the table.

A move (:mod:`scenes.blocks_moves`) is a grasp, a carry and a put by the hand on the
block's side of the table, then both arms park in the looking posture; when the
destination lies on the other side beyond that hand's reach, the first hand puts the
block on the hand-over place in front of the middle and the other hand carries it on.
After each grasp the hand's RFID reader must read the tag of the block the camera
named. A move the seed calls illegal is refused from what the camera
sees, before anything moves, with a :class:`Refusal`.

Focus actions are mental: the pointer and the sticker move by the world's own rules
over the perceived stacks (:meth:`worlds.blocks.Blocks.step`); nothing moves.
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Mapping
from types import MappingProxyType
from typing import ClassVar

import mujoco
import numpy as np

from perception.errors import FeatureNotSeenError
from perception.in_hand import WristCamera
from perception.levelled_camera import LevelledCamera
from perception.objects import ObjectDetector, SeenObject, Stacks, build_stacks
from perception.rfid import RfidReader
from robot_model.home import ROBOT_PREFIX
from scenes.blocks_hands import (
    hand_for,
)
from scenes.blocks_moves import BlockMover
from scenes.blocks_scene import (
    HEAD_ASIDE,
    IMAGE_SIZE,
    BlocksScene,
    check_size,
    work_region,
)
from scenes.stage import Percept
from scenes.workbench import TABLE_HEIGHT
from skills.arm.ik import SIDES
from skills.result import SkillResult, SkillStatus, refused_for
from worlds.blocks import Blocks, BlocksConfig
from worlds.blocks_layouts import TABLE, canonical

TAG_RANGE = 0.05
"""Read range of a hand's RFID reader: only the tag of the block in the hand, metres."""


class Refusal(enum.Enum):
    """Why a move was refused (nothing moved)."""

    NO_STICKER = "no block carries the sticker"
    NOT_CLEAR = "the block to move has another block on it"
    SAME_STACK = "the stickered block is in the focus stack"
    SINGLE_BLOCK = "the focus stack is a single block on the table"
    TARGET_NOT_CLEAR = "the target block has another block on it"
    ONTO_ITSELF = "a block cannot go onto itself"


class BlocksStage:
    """The robot at the table of a blocks-world instance."""

    see_through: tuple[str, ...] = ()
    """No material needs drawing translucent."""
    video_cameras: tuple[str, ...] = ()
    """No fixed scene camera: videos follow the robot's base."""
    video_view: ClassVar[Mapping[str, float]] = MappingProxyType(
        {"distance": 1.5, "elevation": -45.0, "azimuth": 170.0}
    )
    """The video camera's distance (m), elevation and azimuth (degrees): from beyond the
    table, looking down at the blocks with the robot behind them."""

    def __init__(self) -> None:
        self.scene: BlocksScene | None = None
        self.detector: ObjectDetector | None = None
        self.world: Blocks | None = None
        self.focus_block = ""
        self.sticker: str | None = None
        self._readers: dict[str, RfidReader] = {}
        self._wrists: dict[str, WristCamera] = {}
        self._last_look: Stacks | None = None
        self._mover: BlockMover | None = None
        self._built: dict[tuple[str, ...], tuple[BlocksScene, ObjectDetector, dict, dict]] = {}
        self.observer: Callable[[mujoco.MjData], None] | None = None
        """Called after every control period of a skill (videos record through it)."""

    def close(self) -> None:
        """Free the rendering contexts of every scene built."""
        for _, detector, _, wrists in self._built.values():
            detector.close()
            for wrist in wrists.values():
                wrist.close()
        self._built.clear()
        self.scene = self.detector = None

    def check(self, world: Blocks) -> None:
        """Check that ``world``'s blocks fit the table.

        Raises:
            BeyondSceneError: If ``world`` has more than ``MAX_BLOCKS`` blocks.
        """
        check_size(len(world.blocks))

    def reset(self, world: Blocks) -> None:
        """Set the blocks out in ``world``'s start stacks; focus on the left stack's bottom.

        A scene is built once per set of block names and reset afterwards.

        Raises:
            BeyondSceneError: If ``world`` has more than ``MAX_BLOCKS`` blocks.
        """
        self.check(world)
        names = tuple(sorted(world.blocks))
        if names not in self._built:
            scene = BlocksScene(names)
            camera = LevelledCamera(scene.model, ROBOT_PREFIX, "head_rgbd", *IMAGE_SIZE)
            readers = {
                side: RfidReader(scene.model, scene.hand_reader(side), TAG_RANGE) for side in SIDES
            }
            wrists = {
                side: WristCamera(scene.model, ROBOT_PREFIX, side, scene.legend) for side in SIDES
            }
            self._built[names] = (
                scene,
                ObjectDetector(camera, scene.legend, work_region()),
                readers,
                wrists,
            )
        self.scene, self.detector, self._readers, self._wrists = self._built[names]
        self._mover = BlockMover(self.scene, self._readers, self._wrists, self._detect)
        self.scene.arrange(world.stacks)
        self._last_look = None
        self.scene.arms.runner.observer = self._observe
        self.world = world
        self.focus_block, self.sticker = world.stacks[0][0], None

    def _observe(self, data: mujoco.MjData) -> None:
        if self.observer is not None:
            self.observer(data)

    # ------------------------------------------------------------ perception
    def look(self) -> Stacks:
        """The stacks the head camera sees now (the last look while nothing has moved).

        Raises:
            FeatureNotSeenError: If a block is unseen, or seen neither on the table nor
                on another block.
        """
        if self._last_look is not None:
            return self._last_look
        stacks = build_stacks(self._detect(), TABLE_HEIGHT)
        seen = sorted(item.name for stack in stacks.stacks for item in stack)
        if stacks.loose or seen != list(self.scene.names):
            missing = sorted(set(self.scene.names) - set(seen))
            loose = [
                f"{item.name} (bottom {item.bottom:.3f} m at {np.round(item.position[:2], 3)})"
                for item in stacks.loose
            ]
            raise FeatureNotSeenError(f"blocks unseen {missing}, not standing {loose}")
        self._last_look = stacks
        return stacks

    def _detect(self) -> list[SeenObject]:
        """Every block the head camera sees, by name order: in the centred view, and for
        a block that view cuts at its edge (or misses) in the view aside on its side
        (:data:`~scenes.blocks_scene.HEAD_ASIDE`; both sides for a missed block), the
        head turning back to the middle afterwards.

        Raises:
            FeatureNotSeenError: If the head does not turn.
        """
        data = self.scene.data
        seen = {item.name: item for item in self.detector.detect(data)}
        sides = {hand_for(float(item.position[1])) for item in seen.values() if item.clipped}
        if len(seen) < len(self.scene.names):
            sides = set(SIDES)
        if not sides:
            return list(seen.values())
        for side in (side for side in SIDES if side in sides):
            self._turn_head(HEAD_ASIDE if side == SIDES[0] else -HEAD_ASIDE)
            for item in self.detector.detect(data):
                first = seen.get(item.name)
                if first is None or (first.clipped and not item.clipped):
                    seen[item.name] = item
        self._turn_head(0.0)
        return sorted(seen.values(), key=lambda item: item.name)

    def _turn_head(self, pan: float) -> None:
        turned = self.scene.turn_head(pan)
        if not turned.done:
            raise FeatureNotSeenError(f"the head did not turn to {pan} rad: {turned.result.reason}")

    def look_afresh(self) -> None:
        """Drop the last look: the next :meth:`look` renders the camera again.

        The physics env calls this before every cross-check, so a block knocked or moved
        by anything but the robot's own skills is seen (:class:`~scenes.stage.Stage`).
        """
        self._last_look = None

    @property
    def seen(self) -> Stacks:
        """The stacks of the last look (looking now if anything moved since)."""
        return self.look()

    def _config(self, stacks: Stacks) -> BlocksConfig:
        return BlocksConfig(canonical(stacks.names()), self.focus_block, self.sticker)

    def perceive(self) -> Percept[BlocksConfig]:
        """Return the perceived stacks with the mental state, and the features."""
        return self._percept(self._config(self.look()))

    def expected(self, config: BlocksConfig) -> Percept[BlocksConfig]:
        """Return what the robot should perceive in ``config``."""
        return self._percept(config)

    def _percept(self, config: BlocksConfig) -> Percept[BlocksConfig]:
        quantities = {
            "stacks": config.stacks,
            "focus": config.focus,
            "sticker": config.sticker,
        }
        return Percept(config, quantities, self.world.features(config))

    # ----------------------------------------------------------- the actions
    def focus(self, action: str) -> SkillResult:
        """Move the focus pointer or the sticker over the perceived stacks; nothing moves."""
        config = self.world.step(self._config(self.look()), action)
        self.focus_block, self.sticker = config.focus, config.sticker
        return SkillResult(SkillStatus.DONE, "", 0.0, 0)

    def act(self, action: str) -> SkillResult:
        """Run the move of ``action`` (``MOVT``, ``MOVS`` or ``MOV.X.Y``), or refuse it."""
        self.world.action(action)  # raises for an unknown action
        stacks = self.look()
        before = self._config(stacks)
        if action == "MOVT":
            result = self._move_top(stacks)
        elif action == "MOVS":
            result = self._move_sticker(stacks)
        else:
            _, block, target = action.split(".")
            result = self._move(stacks, block, None if target == TABLE else target)
        if result.done:
            mental = self.world.step(before, action)
            self.focus_block, self.sticker = mental.focus, mental.sticker
        return result

    def _move_top(self, stacks: Stacks) -> SkillResult:
        stack = stacks.stacks[self._find(stacks, self.focus_block)[0]]
        if len(stack) == 1:
            return refused_for(Refusal.SINGLE_BLOCK)
        return self._carry(stacks, stack[-1], None)

    def _move_sticker(self, stacks: Stacks) -> SkillResult:
        if self.sticker is None:
            return refused_for(Refusal.NO_STICKER)
        index, height = self._find(stacks, self.sticker)
        focus_index = self._find(stacks, self.focus_block)[0]
        if index == focus_index:
            return refused_for(Refusal.SAME_STACK)
        if height != len(stacks.stacks[index]) - 1:
            return refused_for(Refusal.NOT_CLEAR)
        return self._carry(stacks, stacks.stacks[index][-1], stacks.stacks[focus_index][-1])

    def _move(self, stacks: Stacks, block: str, target: str | None) -> SkillResult:
        index, height = self._find(stacks, block)
        if height != len(stacks.stacks[index]) - 1:
            return refused_for(Refusal.NOT_CLEAR)
        if target is None:
            if height == 0:
                return refused_for(Refusal.SINGLE_BLOCK)
            return self._carry(stacks, stacks.stacks[index][-1], None)
        if target == block:
            return refused_for(Refusal.ONTO_ITSELF)
        target_index, target_height = self._find(stacks, target)
        if target_height != len(stacks.stacks[target_index]) - 1:
            return refused_for(Refusal.TARGET_NOT_CLEAR)
        return self._carry(stacks, stacks.stacks[index][-1], stacks.stacks[target_index][-1])

    @staticmethod
    def _find(stacks: Stacks, block: str) -> tuple[int, int]:
        where = stacks.find(block)
        if where is None:
            raise FeatureNotSeenError(f"block {block!r} is not seen")
        return where

    # ------------------------------------------------------------ the motion
    def _carry(self, stacks: Stacks, block: SeenObject, onto: SeenObject | None) -> SkillResult:
        """Carry ``block`` onto ``onto`` (or to a free place on the table)."""
        self._last_look = None  # the arms move
        return self._mover.carry(stacks, block, onto)
