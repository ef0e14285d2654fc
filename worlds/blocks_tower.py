"""Build the tower of named blocks with the high-level action ``ON`` (seed 7.3.1, 2.5).

The variant ``tower`` of the blocks world: the instance names a tower ``T1..Tn`` of
its blocks, and the task is complete when every ``T(i+1)`` rests directly on ``Ti``
(where ``T1`` stands does not matter). The robot's mental focus is on one *pair* of
the tower, ``(Ti, Ti+1)``. Actions:

* ``ON`` (physical, high-level): put ``Ti+1`` directly on ``Ti`` for the focus pair,
  by :meth:`BlocksTower.place`. Here ``place`` is the symbolic model of ``on(X, Y)``:
  the blocks above ``X`` and above ``Y`` go to the table, top first, then ``X`` onto
  ``Y``. :mod:`learner.compose` replaces it by a *learned* ``on(X, Y)`` policy of
  :mod:`worlds.blocks_args`, run with the arguments ``X = Ti+1``, ``Y = Ti`` (the
  seed's "tasks as high-level actions"). It is illegal when the pair is already on.
* ``UPT`` (focus): the next pair up the tower; ``BASE`` (focus): the lowest pair.

Instance JSON: ``{"stacks": [["C", "A"], ["B"]], "tower": ["B", "C", "A"]}`` (the
stacks as in :mod:`worlds.blocks`; the tower bottom first, 2 or more distinct blocks of
the stacks). The focus starts on the lowest pair.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from itertools import pairwise
from typing import Any, Self

import numpy as np

from worlds.base import Action, DescriptorTable, World, as_names, check_size, require
from worlds.blocks import Blocks, BlocksConfig
from worlds.blocks_args import BlocksArgs
from worlds.blocks_layouts import TABLE, Layout, canonical, count_layouts, locate, move, support
from worlds.errors import InvalidInstanceError
from worlds.registry import register_variant

_ACTIONS = (
    Action("ON", "physical"),
    Action("UPT", "focus", 0.0),
    Action("BASE", "focus", 0.0),
)

_TABLE = DescriptorTable(
    features=("PairOn", "BelowBuilt", "TopPair"),
    rows=tuple(
        (pair, below, top)
        for below in (True, False)
        for pair in (False, True)
        for top in (False, True)
    ),
)

#: Training towers: (stacks left to right, tower bottom first).
TRAINING_TOWERS: tuple[tuple[tuple[tuple[str, ...], ...], tuple[str, ...]], ...] = (
    ((("A",), ("B",), ("C",)), ("A", "B", "C")),
    ((("C", "B", "A"),), ("A", "B", "C")),
    ((("C", "A", "B"), ("D",)), ("A", "B", "C", "D")),
    ((("B", "D"), ("A", "C")), ("D", "C", "B", "A")),
    ((("C",), ("A", "B")), ("B", "C", "A")),
    ((("B", "C", "A"),), ("C", "A", "B")),
    ((("C", "A", "G", "B", "E", "D", "F"),), ("A", "D", "C", "E", "G")),
)


@dataclass(frozen=True, slots=True)
class TowerConfig:
    """A tower-task configuration.

    Attributes:
        stacks: The layout, stacks bottom block first, sorted by bottom block name.
        level: The focus pair ``(T(level+1), T(level+2))`` in 1-based tower names,
            0 = the lowest pair.
    """

    stacks: Layout
    level: int = 0


def place_by_clearing(stacks: Layout, block: str, target: str) -> Layout:
    """Return ``stacks`` after putting ``block`` directly on ``target`` (``on(X, Y)``).

    The blocks above ``block`` and above ``target`` move to the table, top first,
    then ``block`` moves onto ``target``: the least number of moves (see
    :meth:`worlds.blocks.Blocks.optimum`).
    """
    for base in (block, target):
        index, height = locate(stacks, base)
        for above in reversed(stacks[index][height + 1 :]):
            stacks = move(stacks, above, TABLE)
    return move(stacks, block, target)


@register_variant
class BlocksTower(World[TowerConfig]):
    """An instance of the tower task: the start stacks and the tower to build."""

    name = "blocks"
    title = "build the tower of named blocks with the high-level action ON = on(X, Y)"
    section = "7.3.1"
    variants = ("tower",)
    size_name = "tower blocks"
    size_limits = (2, 12)
    parameters = (
        "stacks: the start stacks left to right, bottom block first",
        "tower: 2 or more distinct blocks of the stacks, bottom first",
    )

    def __init__(
        self,
        stacks: list[list[str]] | tuple[tuple[str, ...], ...],
        tower: list[str] | tuple[str, ...],
        variant: str | None = None,
    ) -> None:
        super().__init__(variant)
        if not isinstance(tower, list | tuple) or len(tower) < 2:
            raise InvalidInstanceError(f"tower must list 2 or more blocks, got {tower!r}")
        self.tower = as_names(tower, "tower")
        # The blocks world of the same stacks checks them and performs undo's moves.
        self._blocks = BlocksArgs(stacks, (self.tower[1], self.tower[0]))
        self.stacks, self.blocks = self._blocks.stacks, self._blocks.blocks
        missing = [b for b in self.tower if b not in self.blocks]
        if missing:
            raise InvalidInstanceError(f"tower block {missing[0]!r} is not in the stacks")

    def place(self, stacks: Layout, block: str, target: str) -> Layout:
        """The effect of ``ON``: ``block`` directly on ``target`` (:func:`place_by_clearing`)."""
        return place_by_clearing(stacks, block, target)

    # ----------------------------------------------------------------- actions
    @property
    def actions(self) -> tuple[Action, ...]:
        """``ON`` (physical, high-level), ``UPT`` and ``BASE`` (focus)."""
        return _ACTIONS

    @property
    def reversal_actions(self) -> tuple[Action, ...]:
        """``DOWNT`` (focus one pair down) and the blocks world's named moves ``MOV.X.Y``."""
        moves = tuple(a for a in self._blocks.reversal_actions if a.name.startswith("MOV."))
        return (Action("DOWNT", "focus", 0.0), *moves)

    def start(self) -> TowerConfig:
        """The instance's stacks, the focus on the lowest pair."""
        return TowerConfig(canonical(self.stacks))

    def _pair_on(self, stacks: Layout, level: int) -> bool:
        return support(stacks, self.tower[level + 1]) == self.tower[level]

    def step(self, config: TowerConfig, action: str) -> TowerConfig:
        """Apply one action; an illegal one returns ``config`` unchanged."""
        top = len(self.tower) - 2
        if action == "UPT":
            return replace(config, level=config.level + 1) if config.level < top else config
        if action == "DOWNT":
            return replace(config, level=config.level - 1) if config.level > 0 else config
        if action == "BASE":
            return replace(config, level=0)
        if action == "ON":
            if self._pair_on(config.stacks, config.level):
                return config
            block, target = self.tower[config.level + 1], self.tower[config.level]
            return replace(config, stacks=canonical(self.place(config.stacks, block, target)))
        self.action(action)  # raises UnknownActionError
        moved = self._blocks.step(BlocksConfig(config.stacks, config.stacks[0][0]), action)
        return replace(config, stacks=moved.stacks)

    def is_goal(self, config: TowerConfig) -> bool:
        """Every tower block rests directly on the one before it."""
        return all(self._pair_on(config.stacks, level) for level in range(len(self.tower) - 1))

    def undo(self, before: TowerConfig, action: str, after: TowerConfig) -> tuple[str, ...]:
        """``UPT`` by ``DOWNT``, ``BASE`` by ``UPT`` back up, a move by named moves.

        A layout change is undone by moving every block that is not at the bottom of
        its stack to the table, top first, then building ``before``'s stacks bottom up.
        """
        if before == after:
            return ()
        if action == "UPT":
            return ("DOWNT",)
        if action == "DOWNT":
            return ("UPT",)
        if action == "BASE":
            return ("UPT",) * before.level
        down = tuple(f"MOV.{b}.{TABLE}" for stack in after.stacks for b in reversed(stack[1:]))
        up = tuple(f"MOV.{b}.{below}" for stack in before.stacks for below, b in pairwise(stack))
        return (*down, *up)

    # ------------------------------------------------------------ perception
    @property
    def descriptor_table(self) -> DescriptorTable:
        """Eight descriptors: every value of PairOn, BelowBuilt, TopPair."""
        return _TABLE

    def features(self, config: TowerConfig) -> tuple[Any, ...]:
        """PairOn, BelowBuilt, TopPair, as the robot perceives them.

        * PairOn: the upper block of the focus pair rests directly on the lower one.
        * BelowBuilt: every pair below the focus pair is on (true for the lowest pair).
        * TopPair: the focus pair is the tower's top pair.
        """
        level = config.level
        below = all(self._pair_on(config.stacks, lower) for lower in range(level))
        return (self._pair_on(config.stacks, level), below, level == len(self.tower) - 2)

    def propositional(self, config: TowerConfig) -> tuple[tuple[str, Any], ...]:
        """Level (1-based), then On<X> for every block: the block directly on it."""
        above = {
            lower: upper
            for s in config.stacks
            for lower, upper in zip(s, (*s[1:], None), strict=True)
        }
        return (("Level", config.level + 1), *((f"On{b}", above[b]) for b in self.blocks))

    # ---------------------------------------------------------- the domain
    @classmethod
    def training_examples(cls, variant: str | None = None) -> list[Self]:
        """Four small towers (:data:`TRAINING_TOWERS`)."""
        return [cls(stacks, tower, variant) for stacks, tower in TRAINING_TOWERS]

    @classmethod
    def random(cls, rng: np.random.Generator, size: int, variant: str | None = None) -> Self:
        """A tower of ``size`` blocks among ``size`` to ``2 size`` blocks in random stacks.

        The stacks are :meth:`Blocks.random`'s; the tower is a uniform ordered choice
        of ``size`` of their blocks.
        """
        check_size(cls, size)
        total = size + int(rng.integers(0, size + 1))
        stacks = Blocks.random(rng, total).stacks
        blocks = sorted(b for s in stacks for b in s)
        return cls(stacks, [blocks[int(i)] for i in rng.permutation(total)[:size]], variant)

    def size(self) -> int:
        """The size parameter: the number of tower blocks."""
        return len(self.tower)

    def to_json(self) -> dict[str, Any]:
        """``{"stacks": [[...], ...], "tower": [...]}``."""
        return {"stacks": [list(s) for s in self.stacks], "tower": list(self.tower)}

    @classmethod
    def from_json(cls, document: dict[str, Any], variant: str | None = None) -> Self:
        """Inverse of :meth:`to_json`."""
        return cls(require(document, "stacks", list), require(document, "tower", list), variant)

    def relabelled(self, rng: np.random.Generator) -> tuple[Self, Callable[[Any], Any]]:
        """Rename every block, keeping their alphabetical order; the tower follows."""
        fresh = sorted({f"b{int(k):06d}" for k in rng.choice(10**6, len(self.blocks), False)})
        rename = dict(zip(self.blocks, fresh, strict=True))

        def mapping(config: TowerConfig) -> TowerConfig:
            stacks = canonical([tuple(rename[b] for b in s) for s in config.stacks])
            return TowerConfig(stacks, config.level)

        stacks = [[rename[b] for b in s] for s in self.stacks]
        return type(self)(stacks, [rename[b] for b in self.tower], self.variant), mapping

    @classmethod
    def count(cls, size: int = 5, **options: Any) -> dict[str, int]:
        """``physical``: the layouts of ``size`` blocks (Table 5.7's count)."""
        return {"physical": count_layouts(check_size(cls, size))}
