"""Blocks world with task arguments: stack block X on block Y (seed 7.3.1).

The variant ``args`` of :mod:`worlds.blocks`: the same stacks, focus pointer,
sticker and actions, but the goal ``on(X, Y)`` names its two blocks as *arguments* of
the instance instead of the fixed ``A`` and ``B``. The descriptor's features refer to
the arguments: ``FocusBlock`` is ``"X"`` when the focus block is the instance's
first argument, ``"Y"`` for the second and ``"O"`` for any other block, so one
policy over these descriptors serves every binding of ``(X, Y)``.

Instance JSON: ``{"stacks": [["C", "F"], ["A"]], "goal": ["C", "A"]}`` (the stacks
as in :mod:`worlds.blocks`, the goal ``[X, Y]``: put ``X`` directly on ``Y``). Any
block names are allowed; ``A`` and ``B`` need not exist.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Self

import numpy as np

from worlds.base import DescriptorTable, require
from worlds.blocks import FIGURE_5_4, Blocks, BlocksConfig
from worlds.blocks_layouts import canonical, locate
from worlds.errors import InvalidInstanceError
from worlds.registry import register_variant

#: The default task's labels of its goal blocks, and the argument labels replacing them.
_ARGUMENT_LABELS = {"A": "X", "B": "Y"}

#: Table 5.9's twenty descriptors over argument labels (``O``: a block not in the goal).
_TABLE = DescriptorTable(
    features=("FocusBlock", "OnFocusBlk", "VSinUse"),
    rows=tuple(
        tuple(_ARGUMENT_LABELS.get(cell, cell) if isinstance(cell, str) else cell for cell in row)
        for row in Blocks([["A"], ["B"]]).descriptor_table.rows
    ),
)


@register_variant
class BlocksArgs(Blocks):
    """An instance of ``on(X, Y)``: the start stacks and the goal's two blocks."""

    title = "stack block X on block Y, X and Y given as task arguments"
    section = "7.3.1"
    variants = ("args",)
    parameters = (
        "stacks: the start stacks left to right, bottom block first (2 or more blocks)",
        "goal: [X, Y], two distinct blocks of the stacks; the task is X directly on Y",
    )

    def __init__(
        self,
        stacks: list[list[str]] | tuple[tuple[str, ...], ...],
        goal: list[str] | tuple[str, ...],
        variant: str | None = None,
    ) -> None:
        if (
            not isinstance(goal, list | tuple)
            or len(goal) != 2
            or not all(isinstance(block, str) and block for block in goal)
            or goal[0] == goal[1]
        ):
            raise InvalidInstanceError(
                f"goal must be two distinct block names [X, Y], got {goal!r}"
            )
        self._goal = (goal[0], goal[1])
        super().__init__(stacks, variant)

    @property
    def goal(self) -> tuple[str, str]:
        """The task arguments ``(X, Y)``: the goal is ``X`` directly on ``Y``."""
        return self._goal

    # ------------------------------------------------------------ perception
    @property
    def descriptor_table(self) -> DescriptorTable:
        """Table 5.9's descriptors with the argument labels ``X`` and ``Y``."""
        return _TABLE

    def features(self, config: BlocksConfig) -> tuple[Any, ...]:
        """FocusBlock, OnFocusBlk, VSinUse, labelled by the task arguments.

        * FocusBlock: ``"X"`` or ``"Y"`` when the focus block is the first or second
          argument of the task, ``"O"`` for another block.
        * OnFocusBlk: the same label of the block resting on the focus block,
          ``"None"`` when nothing rests on it.
        * VSinUse: whether the robot's virtual sticker is on some block.
        """
        index, height = locate(config.stacks, config.focus)
        stack = config.stacks[index]
        above = self._label(stack[height + 1]) if height + 1 < len(stack) else "None"
        return (self._label(config.focus), above, config.sticker is not None)

    def _label(self, block: str) -> str:
        top, bottom = self._goal
        return "X" if block == top else ("Y" if block == bottom else "O")

    # ---------------------------------------------------------- the domain
    @classmethod
    def training_examples(cls, variant: str | None = None) -> list[Self]:
        """Figure 5.4's eleven layouts, each with ``(A, B)`` and with reversed names.

        The second copy renames the blocks in reverse alphabetical order (``A`` of a
        ten-block example becomes ``J``), so the goal blocks come last, not first, in
        the order ``NEXT`` visits the stacks; a policy must not depend on where the
        arguments stand in that order.
        """
        examples = [cls(stacks, ("A", "B"), variant) for stacks in FIGURE_5_4]
        for stacks in FIGURE_5_4:
            names = sorted(block for stack in stacks for block in stack)
            rename = dict(zip(names, reversed(names), strict=True))
            renamed = [[rename[block] for block in stack] for stack in stacks]
            examples.append(cls(renamed, (rename["A"], rename["B"]), variant))
        return examples

    @classmethod
    def random(cls, rng: np.random.Generator, size: int, variant: str | None = None) -> Self:
        """A random blocks instance of ``size`` blocks and a uniform ordered pair ``(X, Y)``."""
        stacks = Blocks.random(rng, size).stacks
        blocks = sorted(block for stack in stacks for block in stack)
        first, second = (blocks[int(i)] for i in rng.choice(size, size=2, replace=False))
        return cls(stacks, (first, second), variant)

    @classmethod
    def all_starts(cls, size: int, variant: str | None = None) -> list[Self]:
        """Every start of ``size`` blocks with every ordered pair of goal blocks."""
        return [
            cls(start.stacks, (first, second), variant)
            for start in Blocks.all_starts(size)
            for first in start.blocks
            for second in start.blocks
            if first != second
        ]

    def to_json(self) -> dict[str, Any]:
        """``{"stacks": [[...], ...], "goal": [X, Y]}``."""
        return {"stacks": [list(stack) for stack in self.stacks], "goal": list(self._goal)}

    @classmethod
    def from_json(cls, document: dict[str, Any], variant: str | None = None) -> Self:
        """Inverse of :meth:`to_json`."""
        return cls(require(document, "stacks", list), require(document, "goal", list), variant)

    def relabelled(self, rng: np.random.Generator) -> tuple[Self, Callable[[Any], Any]]:
        """Rename every block, goal blocks included, keeping their alphabetical order.

        The new names are random but sorted like the old ones, so ``NEXT`` visits the
        stacks in the same order; the goal names the renamed blocks.
        """
        fresh = sorted({f"b{int(k):06d}" for k in rng.choice(10**6, len(self.blocks), False)})
        rename = dict(zip(self.blocks, fresh, strict=True))

        def mapping(config: BlocksConfig) -> BlocksConfig:
            return BlocksConfig(
                stacks=canonical([tuple(rename[b] for b in s) for s in config.stacks]),
                focus=rename[config.focus],
                sticker=None if config.sticker is None else rename[config.sticker],
            )

        stacks = [[rename[b] for b in stack] for stack in self.stacks]
        goal = (rename[self._goal[0]], rename[self._goal[1]])
        return type(self)(stacks, goal, self.variant), mapping
