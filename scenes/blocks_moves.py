"""The blocks stage's moves: grasp, carry and put a block, through the hand-over place.

A :class:`BlockMover` moves one block with one hand, or with both through the
hand-over place in front of the middle of the row when the destination lies on the
other side beyond the block's hand: ``grasp`` (the way in and the wrist side chosen
clear of the perceived blocks, :mod:`scenes.blocks_hands`), the hand's RFID reader
reading the block's tag, the wrist camera measuring the block in the hand, a lift and
a straight carry above every stack, ``put`` as measured, and the way back to the
looking posture.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import replace

import numpy as np

from perception.errors import FeatureNotSeenError
from perception.in_hand import WristCamera
from perception.objects import SeenObject, Stacks, free_places
from perception.rfid import RfidReader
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
from scenes.blocks_scene import BLOCK_EDGE, BlocksScene, hand_over, smooth_prefix
from scenes.workbench import TABLE_HEIGHT
from skills.arm.grasp import grasp, held_as_measured
from skills.arm.ik import SIDES, HandTarget, line_targets, top_down_rotation
from skills.arm.motion import MovePhase, run_phases
from skills.arm.put import object_to_hand, put
from skills.arm.result import ArmResult
from skills.errors import UnreachableTargetError
from skills.result import SkillResult, SkillStatus, combined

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


class BlockMover:
    """Moves blocks on one blocks table with the robot's hands.

    Args:
        scene: The table scene.
        readers: Each hand's RFID reader, by side.
        wrists: Each hand's wrist camera, by side.
        detect: Every block the head camera sees now (the stage's look, head turns
            included).
    """

    def __init__(
        self,
        scene: BlocksScene,
        readers: Mapping[str, RfidReader],
        wrists: Mapping[str, WristCamera],
        detect: Callable[[], list[SeenObject]],
    ) -> None:
        self.scene = scene
        self._readers = readers
        self._wrists = wrists
        self.detect = detect

    def carry(self, stacks: Stacks, block: SeenObject, onto: SeenObject | None) -> SkillResult:
        """Carry ``block`` onto ``onto`` (or to a free place on the table,
        :meth:`_table_place`), through the hand-over place when the destination lies on
        the other side beyond its hand's reach."""
        objects = [item for stack in stacks.stacks for item in stack]
        side = hand_for(float(block.position[1]))
        if onto is None:
            destination, surface = self._table_place(objects, block), TABLE_HEIGHT
        else:
            destination, surface = onto.position[:2], onto.top
        results = []
        centre = np.array([*destination, surface + block.half_size[2]])
        if hand_for(float(destination[1])) != side and not self._reaches(side, centre):
            results.append(self._pick_and_place(stacks, side, block, hand_over(), TABLE_HEIGHT))
            if not results[-1].done:
                return combined(results)
            block = self._handed_over(block)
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

    def _handed_over(self, block: SeenObject) -> SeenObject:
        """``block`` as seen on the hand-over place after the first hand put it there:
        where the camera sees it, its size as measured before, standing on the table (the
        put found the table by touch). The camera sees that block's top face only (its
        near face stands at the table's edge, outside the work region)."""
        seen = self._seen(block.name)
        position = np.array([*seen.position[:2], TABLE_HEIGHT + block.half_size[2]])
        return replace(seen, position=position, half_size=block.half_size)

    def _seen(self, name: str) -> SeenObject:
        for item in self.detect():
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

            index = stacks.find(item.name)[0]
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
