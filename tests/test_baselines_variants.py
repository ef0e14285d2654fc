"""The adapters: blocks with MOV.X.Y, green_box without FocusPos and U, action subsets."""

from __future__ import annotations

import pytest

from learner.baselines.variants import ActionSubset, BlocksMoves, GreenBoxWithoutFocus
from learner.errors import LearnerError
from worlds.binary_add import BinaryAdd
from worlds.blocks import Blocks
from worlds.green_box import GreenBox


def test_blocks_moves_has_n_squared_moves_and_no_focus_actions() -> None:
    world = BlocksMoves(Blocks([["B"], ["C", "A"]]))
    assert len(world.actions) == 9
    assert {a.kind for a in world.actions} == {"physical"}
    layout = world.start()
    after = world.step(layout, "MOV.A.B")
    assert world.is_goal(after) and not world.is_goal(layout)
    assert world.step(layout, "MOV.C.B") == layout  # C is not clear
    assert [name for name, _ in world.propositional(layout)] == ["OnA", "OnB", "OnC"]


def test_green_box_without_focus_drops_u_and_focus_pos() -> None:
    inner = GreenBox(["RG", "", "B"], 3)
    world = GreenBoxWithoutFocus(inner)
    assert [a.name for a in world.actions] == ["NXT", "G", "PP", "PS"]
    assert world.actions[2].cost == inner.action("PP").cost
    after = world.step(world.start(), "G")
    assert after.focus == 0 and after.holding == "G" and world.is_goal(after)
    assert "FocusPos" not in dict(world.propositional(after))


def test_action_subsets_keep_the_world_order_and_reject_unknown_names() -> None:
    world = ActionSubset(BinaryAdd("01", "11"), ("R", "L", "W1", "W0"))
    assert [a.name for a in world.actions] == ["W0", "W1", "L", "R"]
    with pytest.raises(LearnerError, match="'W2' is not one of binary_add's"):
        ActionSubset(BinaryAdd("01", "11"), ("W2",))
