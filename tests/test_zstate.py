"""Z-states: physical state plus active sub-policy and call stack."""

from __future__ import annotations

from learner.zstate import ZState


def test_a_switch_keeps_the_physical_state_and_changes_the_mental_one() -> None:
    main = ZState("s")
    sub = main.switched(2)
    assert (sub.state, sub.subpolicy, sub.stack) == ("s", 2, (0,))
    assert main.stack == () and sub != main and sub.switched(0) == main


def test_z_states_are_hashable_for_loop_detection() -> None:
    assert len({ZState("s"), ZState("s"), ZState("s", 1)}) == 2
