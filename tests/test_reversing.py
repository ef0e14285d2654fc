"""Reversing actions: undo routes from the world, one episode per example."""

from __future__ import annotations

import pytest

from learner.learn import learn
from learner.options import LearnOptions
from learner.reversing import IrreversibleActionError, undo_route
from tests.corridor import Cell, Corridor
from worlds.name_tags import NameTags


def test_the_undo_route_comes_from_the_world() -> None:
    world = Corridor(3, "return")
    assert undo_route(world, Cell(0), "R", Cell(1)) == ("L",)
    assert undo_route(world, Cell(1), "R", Cell(2, True)) == ("LU",)


class OneWayCorridor(Corridor):
    """A corridor whose moves cannot be undone."""

    def undo(self, before: Cell, action: str, after: Cell) -> tuple[str, ...]:
        return ()


def test_a_changing_transition_without_undo_is_an_error() -> None:
    with pytest.raises(IrreversibleActionError, match="no undo for R"):
        undo_route(OneWayCorridor(3, "reach"), Cell(0), "R", Cell(1))


@pytest.mark.parametrize("world", [Corridor, NameTags])
def test_with_a_fixed_max_size_each_training_example_takes_one_episode(world: type) -> None:
    variant = "return" if world is Corridor else None
    options = LearnOptions(algo="reversing", max_size=11, deepen_max_size=False)
    result = learn(world, variant, options)
    assert result.episodes == len(world.training_examples(variant))


def test_without_deepening_reversing_needs_one_episode_per_example() -> None:
    memory = learn(NameTags, options=LearnOptions(algo="memory", deepen_max_size=False))
    reversing = learn(NameTags, options=LearnOptions(algo="reversing", deepen_max_size=False))
    assert reversing.episodes == 3 < memory.episodes
    assert reversing.policy.entries == memory.policy.entries


def test_deepening_costs_reversing_an_episode_per_return_to_an_earlier_example() -> None:
    memory = learn(NameTags, options=LearnOptions(algo="memory"))
    reversing = learn(NameTags, options=LearnOptions(algo="reversing"))
    assert len(NameTags.training_examples()) < reversing.episodes < memory.episodes
    assert reversing.policy.entries == memory.policy.entries
