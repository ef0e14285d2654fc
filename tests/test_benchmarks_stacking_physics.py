"""The blocks benchmark's timed env: physical actions kept apart by outcome."""

from benchmarks.stacking_physics import BlocksTimedEnv
from worlds.blocks import Blocks


def test_a_refused_move_is_timed_as_refused_and_as_a_physical_action() -> None:
    env = BlocksTimedEnv(None)
    try:
        env.reset(Blocks([["A"], ["B", "C"]]))
        env.act("MOVT")  # refused: the focus stack is the single block A
        assert len(env.by_outcome[False]) == 1 and not env.by_outcome[True]
        assert [changed for _, changed in env.physical] == [False]
    finally:
        env.close()
