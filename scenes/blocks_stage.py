"""The blocks world acted out by the robot: one-hand moves of blocks seen by the head camera.

A :class:`BlocksStage` owns the table scene of one set of blocks
(:mod:`scenes.blocks_scene`), the object detector (:mod:`perception.objects`) and the
robot's mental state (the focus pointer and the virtual sticker, 5.3). Every physical
action starts from what the head camera sees:

* ``MOVT`` moves the focus stack's top block to a free place on the table;
* ``MOVS`` moves the stickered block onto the focus stack's top block;
* ``MOV.X.Y`` (the undo moves of reversing learning) moves block X onto Y or the table.

A move is a grasp, a carry and a put by the hand on the block's side of the table,
then both arms park in the looking posture; when the destination lies on the other
side, the first hand puts the block on the hand-over place in the middle and the other
hand carries it on. After each grasp the hand's RFID reader must read the tag of the
block the camera named. A move the seed calls illegal is refused from what the camera
sees, before anything moves, with a :class:`Refusal`.

Focus actions are mental: the pointer and the sticker move by the world's own rules
over the perceived stacks (:meth:`worlds.blocks.Blocks.step`); nothing moves.
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Mapping
from dataclasses import replace
from types import MappingProxyType
from typing import ClassVar

import mujoco
import numpy as np

from perception.errors import FeatureNotSeenError
from perception.in_hand import WristCamera
from perception.levelled_camera import LevelledCamera
from perception.objects import ObjectDetector, SeenObject, Stacks, build_stacks, free_places
from perception.rfid import RfidReader
from robot_model.home import ROBOT_PREFIX
from scenes.blocks_hands import (
    CLEAR_MARGIN,
    FOREARM_REACH,
    ApproachPlanner,
    elbow_order,
    first_reachable,
    grasp_pose,
    hand_for,
    wrist_sides,
)
from scenes.blocks_scene import (
    BLOCK_EDGE,
    HEAD_ASIDE,
    IMAGE_SIZE,
    BlocksScene,
    check_size,
    hand_over,
    smooth_prefix,
    work_region,
)
from scenes.stage import Percept
from scenes.workbench import TABLE_HEIGHT
from skills.arm.grasp import grasp, held_as_measured
from skills.arm.ik import SIDES, HandTarget, line_targets, top_down_rotation
from skills.arm.motion import MovePhase, run_phases
from skills.arm.put import object_to_hand, put
from skills.arm.result import ArmResult
from skills.errors import UnreachableTargetError
from skills.result import SkillResult, SkillStatus, combined, refused_for
from worlds.blocks import Blocks, BlocksConfig
from worlds.blocks_layouts import TABLE, canonical

TAG_RANGE = 0.05
"""Read range of a hand's RFID reader: only the tag of the block in the hand, metres."""


APPROACH_HEIGHT = 0.05
"""Height above a grasp or a put where the hand's slow straight descent starts (and to
which it lifts or retreats), metres: the open fingertips, 1 cm below the hand, stay 1 cm
above a block's top (the arm skills' default is 7 cm; the transfers clear every stack)."""
MOVE_BUDGET = 8.0
"""Simulated-time budget of each grasp and each put, seconds (a transfer from the
looking posture is long)."""
APPROACH_BUDGET = 6.0
"""Simulated-time budget of a hand's way in above a grasp when it is not the grasp's
own transfer (:class:`~scenes.blocks_hands.ApproachPlanner`), seconds."""


CARRY_CLEARANCE = 0.03
"""Height a carried block's bottom keeps above the tallest stack, metres."""
CARRY_BUDGET = 4.0
"""Simulated-time budget of lifting a grasped block clear and carrying it over, seconds."""


REACH_MARGIN = 0.025
"""Depth below a put's target its hand must reach for the put to go across the middle
without a hand-over, metres (the put's guarded descent goes 1.5 cm below the target)."""
REGRIP_FORCE = 1.0
"""Least fingertip force of a balanced grip, newtons (an even pinch reads 2-3 N on each
fingertip): a weaker finger means the block sits off-centre in the fingers, so it is put
back and grasped again."""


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
        """Carry ``block`` onto ``onto`` (or to a free place on its side of the table)."""
        objects = [item for stack in stacks.stacks for item in stack]
        side = hand_for(float(block.position[1]))
        if onto is None:
            destination, surface = self._table_place(objects, block), TABLE_HEIGHT
        else:
            destination, surface = onto.position[:2], onto.top
        self._last_look = None  # the arms move
        results = []
        centre = np.array([*destination, surface + block.half_size[2]])
        if hand_for(float(destination[1])) != side and not self._reaches(side, centre):
            results.append(self._pick_and_place(stacks, side, block, hand_over(), TABLE_HEIGHT))
            if not results[-1].done:
                return combined(results)
            block = self._seen(block.name)
            side = hand_for(float(destination[1]))
        results.append(self._pick_and_place(stacks, side, block, destination, surface))
        return combined(results)

    def _reaches(self, side: str, centre: np.ndarray) -> bool:
        """Whether ``side``'s hand puts a block down at ``centre`` ``(3,)`` (m) across the
        middle (a hand reaches about 8 cm past it from a stack's height on): the put's
        poses above it and :data:`REACH_MARGIN` below it solve.

        Such a move needs no hand-over: the other hand reaching down to the hand-over
        place passes its forearm over this side's innermost place and once knocked the
        four-high stack standing there over."""
        arms = self.scene.arms
        up = np.array([0.0, 0.0, 1.0])
        poses = (centre + APPROACH_HEIGHT * up, centre - REACH_MARGIN * up)
        for yaw in wrist_sides(0.0):
            try:
                for position in poses:
                    arms.solve({side: HandTarget(position, top_down_rotation(yaw))})
            except UnreachableTargetError:
                continue
            return True
        return False

    def _free_places(self, objects: list[SeenObject], side: str) -> list[np.ndarray]:
        """The free places on ``side``, those whose outward neighbours stand lowest (the
        hand's forearm reaches in over them) first, nearest the middle among equals."""
        places = self.scene.places
        free = set(free_places(places, objects, BLOCK_EDGE / 2))
        mine = [i for i in free if hand_for(float(places[i, 1])) == side]

        def outward_top(index: int) -> float:
            y = abs(float(places[index, 1]))
            beside = [
                item.top
                for item in objects
                if hand_for(float(item.position[1])) == side
                and y < abs(float(item.position[1])) <= y + FOREARM_REACH
            ]
            return max(beside, default=TABLE_HEIGHT)

        ranked = sorted(mine, key=lambda i: (outward_top(i), abs(float(places[i, 1]))))
        return [places[i] for i in ranked]

    def _table_place(self, objects: list[SeenObject], block: SeenObject) -> np.ndarray:
        """The free place ``block`` goes to: the first of its side's, then the other
        side's (:meth:`_free_places`) where the arm model finds a put's way down from the
        carry's height (:meth:`_carry_over`), with a wrist side, clear of the other blocks by
        :data:`~scenes.blocks_hands.CLEAR_MARGIN`; else its side's first (a forearm
        reaching down beside a five-high stack knocked it over)."""
        side = hand_for(float(block.position[1]))
        ranked = [
            *self._free_places(objects, side),
            *self._free_places(objects, SIDES[1 - SIDES.index(side)]),
        ]
        others = [item for item in objects if item.name != block.name]
        tallest = max((item.top for item in others), default=TABLE_HEIGHT)
        carried = max(block.position[2], tallest + 2 * block.half_size[2] + CARRY_CLEARANCE)
        planner = ApproachPlanner(self.scene.arms)
        for place in ranked:
            centre = np.array([*place, TABLE_HEIGHT + block.half_size[2]])
            hand = hand_for(float(place[1]))
            for yaw in wrist_sides(0.0):
                target = HandTarget(centre, top_down_rotation(yaw))
                clear = planner.descent_clearance(hand, target, carried - centre[2], others)
                if clear >= CLEAR_MARGIN:
                    return place
        return ranked[0]

    def _look_back(
        self, stacks: Stacks, side: str, block: SeenObject, centre: np.ndarray
    ) -> ArmResult:
        """Bring ``side``'s arm back to the looking posture clear of the blocks, ``block``
        now standing at ``centre`` ``(3,)`` (m) (:meth:`ApproachPlanner.way_back`)."""
        blocks = [item for stack in stacks.stacks for item in stack if item.name != block.name]
        blocks.append(replace(block, position=np.asarray(centre, dtype=float)))
        planner = ApproachPlanner(self.scene.arms)
        return self.scene.look_along(planner.way_back(self.scene, side, blocks, _clear_of(stacks)))

    def _seen(self, name: str) -> SeenObject:
        for item in self._detect():
            if item.name == name:
                return item
        raise FeatureNotSeenError(f"block {name!r} is not seen")

    def _carry_over(
        self, stacks: Stacks, side: str, block: SeenObject, destination: np.ndarray
    ) -> ArmResult:
        """Lift the held ``block`` straight up until its bottom clears every stack by
        :data:`CARRY_CLEARANCE`, then carry it in a straight line at that height to above
        ``destination`` ``(2,)`` (m). A joint move across (``put``'s transfer) sags in
        between and once swept a carried block through a tall stack; the line is left to
        that transfer only where the IK cannot follow it smoothly."""
        arms = self.scene.arms
        others = [[item for item in stack if item.name != block.name] for stack in stacks.stacks]
        tallest = max((stack[-1].top for stack in others if stack), default=TABLE_HEIGHT)
        arms.kinematics.set_torso_lift(arms.io.torso_lift())
        start = HandTarget(*arms.kinematics.hand_pose(side, arms.reference))
        lifted = start.shifted(
            [
                0.0,
                0.0,
                max(0.0, tallest + 2 * block.half_size[2] + CARRY_CLEARANCE - start.position[2]),
            ]
        )
        above = HandTarget(np.array([*destination, lifted.position[2]]), start.rotation)
        paths, seed = [], arms.reference
        for begin, end in ((start, lifted), (lifted, above)):
            if np.linalg.norm(end.position - begin.position) < arms.line_spacing:
                continue
            targets = [{side: t} for t in line_targets(begin, end, arms.line_spacing)]
            try:
                path = arms.solve_path(targets, seed=seed)
            except UnreachableTargetError:
                break
            if len(smooth_prefix(seed, path)) < len(path):
                break
            paths.append(path)
            seed = path[-1]
        if not paths:
            return ArmResult(SkillResult(SkillStatus.DONE, "", 0.0, 0))
        return run_phases(arms, [MovePhase(path, (side,)) for path in paths], CARRY_BUDGET)

    def _grasp_balanced(self, stacks: Stacks, side: str, block: SeenObject) -> list[ArmResult]:
        """Grasp ``block`` (the wrist's better side first, :func:`wrist_sides`); if the
        grip is unbalanced (:data:`REGRIP_FORCE`), put it back where it stood, look again
        and grasp it once more."""
        arms = self.scene.arms

        def attempt(item: SeenObject) -> list[ArmResult]:
            size = item.half_size
            yaws = elbow_order(
                wrist_sides(item.yaw), side, float(item.position[1]), stacks, item.name
            )

            def skill(yaw: float) -> ArmResult:
                return grasp(
                    arms,
                    side,
                    item.position,
                    yaw,
                    size[0],
                    size[2],
                    budget_seconds=MOVE_BUDGET,
                    approach_height=APPROACH_HEIGHT,
                )

            index = self._find(stacks, item.name)[0]
            worked = stacks.stacks[index]
            others = [
                i for stack in stacks.stacks[:index] + stacks.stacks[index + 1 :] for i in stack
            ]
            approach = ApproachPlanner(arms).plan(
                side, lambda yaw: grasp_pose(item, yaw), APPROACH_HEIGHT, yaws, others, worked
            )
            if approach is None:  # nothing reaches: the skill refuses
                return [first_reachable(skill, yaws)]
            steps = []
            if approach.moves:
                steps.append(run_phases(arms, [*map(MovePhase, approach.moves)], APPROACH_BUDGET))
                if not steps[-1].done:
                    return steps
            return [*steps, skill(approach.yaw)]

        steps = attempt(block)
        if steps[-1].done and min(arms.io.fingertip_forces(side)) < REGRIP_FORCE:
            steps.append(self._put(stacks, side, block, block.position, block.yaw))
            if steps[-1].done:
                steps.append(self._look_back(stacks, side, block, block.position))
            if steps[-1].done:
                steps += attempt(self._seen(block.name))
        return steps

    def _put(
        self, stacks: Stacks, side: str, block: SeenObject, centre: np.ndarray, yaw: float
    ) -> ArmResult:
        """Put the held ``block`` with its centre at ``centre`` squared to ``yaw``, the
        elbow beside the lower of the ``stacks`` next to it (:func:`elbow_order`), unless
        the arm model finds only the other wrist side's way down clear of the blocks."""
        arms = self.scene.arms
        yaws = elbow_order(wrist_sides(yaw), side, float(centre[1]), stacks, block.name)
        others = [item for stack in stacks.stacks for item in stack if item.name != block.name]
        below = [item for item in others if item.covers(centre, BLOCK_EDGE / 2)]
        planner = ApproachPlanner(arms)

        def clearance(closing: float) -> float:
            target = object_to_hand(arms, side, centre, closing)
            return planner.put_clearance(side, target, APPROACH_HEIGHT, others, below)

        first = clearance(yaws[0])
        if first < CLEAR_MARGIN and clearance(yaws[1]) > max(first, 0.0):
            yaws = yaws[::-1]
        return first_reachable(
            lambda closing: put(
                arms,
                side,
                centre,
                closing,
                budget_seconds=MOVE_BUDGET,
                approach_height=APPROACH_HEIGHT,
            ),
            yaws,
        )

    def _pick_and_place(
        self,
        stacks: Stacks,
        side: str,
        block: SeenObject,
        destination: np.ndarray,
        surface: float,
    ) -> SkillResult:
        """Grasp ``block`` with one hand, check its tag, measure it in the hand with the
        wrist camera (the put places it as measured), put it on ``surface`` at
        ``destination`` and park both arms in the looking posture."""
        steps = self._grasp_balanced(stacks, side, block)
        if steps[-1].done:
            tag = self._readers[side].read(self.scene.data)
            if tag != block.name:
                reason = f"the {side} hand reads tag {tag!r}, the camera saw {block.name!r}"
                return combined([s.result for s in steps], failed=reason)
            in_hand = self._wrists[side].measure(self.scene.data, block.name, block.half_size)
            self.scene.arms.held[side] = held_as_measured(in_hand.centre, in_hand.yaw)
            steps.append(self._carry_over(stacks, side, block, destination))
        if steps[-1].done:
            centre = np.array([*destination, surface + block.half_size[2]])
            steps.append(self._put(stacks, side, block, centre, 0.0))
        if steps[-1].done:
            steps.append(self._look_back(stacks, side, block, centre))
        failed = None if steps[-1].done else f"{side} hand: {steps[-1].result.reason}"
        return combined([s.result for s in steps], failed=failed)


def _clear_of(stacks: Stacks) -> float:
    """Height a hand must rise above before swinging across the table, metres: a block's
    edge and the carry clearance above the tallest stack (a move may put one more block
    on it)."""
    tallest = max(stack[-1].top for stack in stacks.stacks)
    return tallest + BLOCK_EDGE + CARRY_CLEARANCE
