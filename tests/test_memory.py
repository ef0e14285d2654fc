"""Experience memory: offline recall, catching up, nearest-first choice."""

from __future__ import annotations

from learner.memory import Explorer, Outcome, Route, TransitionMemory
from learner.options import LearnOptions
from tests.corridor import Cell, Corridor
from worlds.binary_add import BinaryAdd
from worlds.env import SymbolicEnv


def explorer_in(world: Corridor, algo: str) -> tuple[Explorer, SymbolicEnv]:
    env = SymbolicEnv()
    explorer = Explorer(env, LearnOptions(algo=algo))
    explorer.begin_example(0, world)
    return explorer, env


def walk_right(explorer: Explorer, steps: int) -> None:
    for position in range(steps):
        explorer.act(Cell(position), "R")


def test_a_remembered_transition_is_replayed_offline_without_acting() -> None:
    explorer, env = explorer_in(Corridor(5, "reach"), "memory")
    first = explorer.act(Cell(0), "R")
    again = explorer.act(Cell(0), "R")
    assert first == again == Outcome(Cell(1), 2, 1.0, False)
    assert (env.counters.physical_actions, env.counters.episodes) == (1, 1)


def test_catching_up_without_undo_resets_and_follows_the_known_route() -> None:
    explorer, env = explorer_in(Corridor(5, "reach"), "memory")
    walk_right(explorer, 3)  # robot at 3; only rightward moves are known
    explorer.act(Cell(1), "L")  # reset (10 s) + R (1 s) beats no known way back
    assert (env.counters.physical_actions, env.counters.episodes) == (3 + 1 + 1, 2)
    assert env.state() == Cell(0)


def test_catching_up_prefers_a_known_route_forward_to_a_reset() -> None:
    explorer, env = explorer_in(Corridor(5, "reach"), "memory")
    walk_right(explorer, 3)
    explorer.act(Cell(1), "L")  # robot back at 0 after the reset above
    explorer.act(Cell(3), "R")  # R R R known: 3 s, cheaper than a reset
    assert (env.counters.physical_actions, env.counters.episodes) == (5 + 3 + 1, 2)


def test_a_reset_is_cheaper_than_a_long_known_route() -> None:
    explorer, env = explorer_in(Corridor(20, "reach"), "memory")
    walk_right(explorer, 12)  # at 12; going on to 11 needs a way back
    explorer.act(Cell(11), "L")  # reset + 11 R = 21 s
    assert (env.counters.physical_actions, env.counters.episodes) == (12 + 11 + 1, 2)


def test_undo_actions_back_the_robot_up_without_a_reset() -> None:
    explorer, env = explorer_in(Corridor(20, "reach"), "reversing")
    walk_right(explorer, 12)
    explorer.act(Cell(0), "L")  # twelve undo moves back to 0, then the (illegal) L
    assert (env.counters.physical_actions, env.counters.episodes) == (12 + 12 + 1, 1)


def test_a_one_action_undo_that_is_a_task_action_is_known_without_acting() -> None:
    explorer, env = explorer_in(Corridor(4, "reach"), "reversing")
    explorer.act(Cell(0), "R")
    assert explorer.recall(Cell(1), "L") == Outcome(Cell(0), 1, 1.0, False)
    assert explorer.recall(Cell(0), "L") is None  # an illegal move is not implied
    assert env.counters.physical_actions == 1


def test_the_nearest_needed_transition_is_chosen_by_the_metric() -> None:
    explorer, _ = explorer_in(Corridor(20, "reach"), "memory")
    walk_right(explorer, 12)
    needs = [(Cell(0), "L"), (Cell(12), "R"), (Cell(11), "L")]
    assert explorer.nearest(needs) == (Cell(12), "R")  # where the robot stands
    assert explorer.nearest([(Cell(11), "L"), (Cell(0), "L")]) == (Cell(0), "L")  # reset only


def test_the_memory_keeps_the_cheapest_route_from_the_start() -> None:
    memory = TransitionMemory("a", 1, False)
    memory.add_route("a", Route(("x",), "b", 1.0))
    memory.add_route("b", Route(("y",), "c", 1.0))
    memory.add_route("a", Route(("z",), "c", 1.0))
    assert memory.route_from_start("c") == (1.0, ["z"])
    assert memory.cheapest_route("b", "c") == (1.0, ["y"])
    assert memory.cheapest_route("c", "a") is None
    assert memory.distances("a", {"b", "c"}) == [("b", 1.0), ("c", 1.0)]


def test_fast_backs_up_by_a_reset_when_that_is_cheaper_than_the_undo_route() -> None:
    explorer, env = explorer_in(Corridor(20, "reach"), "fast")
    walk_right(explorer, 15)
    explorer.act(Cell(0), "L")  # back by undo: 15 s; a reset: 10 s; then the illegal L
    assert (env.counters.physical_actions, env.counters.episodes) == (15 + 1, 2)


def test_one_outcome_serves_every_action_of_the_same_physical_part() -> None:
    env = SymbolicEnv()
    example = BinaryAdd.training_examples("compound")[1]
    for algo, shared in (("fast", True), ("reversing", False)):
        explorer = Explorer(env, LearnOptions(algo=algo))
        start = explorer.begin_example(0, example)
        written = explorer.act(start.state, "W1")
        assert (explorer.recall(start.state, "W1.s") == written) is shared
        assert (explorer.recall(start.state, "W0.s") is None) and explorer.recall(
            start.state, "L"
        ) is None
