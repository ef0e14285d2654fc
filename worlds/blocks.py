"""Blocks world: stack block A on block B (seed section 5.3).

Named blocks stand in stacks on a table; where a stack stands does not matter, only
which block is on which (5.3). The robot's vision system carries a focus pointer on
one block (its stack is the *focus stack*) and one virtual sticker. Focus actions
(mental, free): ``UP`` moves the pointer one block up, ``NEXT`` to the bottom block of
the next stack in alphabetical order of the stacks' bottom blocks (cyclic), ``PUT``
stickers the focus block. Physical actions: ``MOVS`` moves the stickered block onto
the focus stack (and frees the sticker), ``MOVT`` moves the focus stack's top block to
the table. The task is complete when block A is directly on block B.

Instance JSON: ``{"stacks": [["B", "C"], ["A", "D"]]}`` (the stacks left to right,
each bottom block first; the blocks must include ``A`` and ``B``). The focus pointer
starts at the bottom block of the left-most stack, with no block stickered (5.3.5).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import cached_property
from itertools import pairwise
from typing import Any, Self

import numpy as np

from worlds.base import Action, DescriptorTable, World, as_names, check_size, draw, require
from worlds.blocks_layouts import (
    TABLE,
    Layout,
    block_names,
    canonical,
    count_layouts,
    focus_path,
    layouts,
    locate,
    move,
    support,
)
from worlds.errors import InvalidInstanceError
from worlds.registry import register

_ACTIONS = (
    Action("UP", "focus", 0.0),
    Action("NEXT", "focus", 0.0),
    Action("PUT", "focus", 0.0),
    Action("MOVS", "physical"),
    Action("MOVT", "physical"),
)
# Focus actions that exist only to undo UP, NEXT and PUT exactly (section 6.4).
_REVERSAL_FOCUS = (
    Action("DOWN", "focus", 0.0),
    Action("PREV", "focus", 0.0),
    Action("UNPUT", "focus", 0.0),
)

_TABLE = DescriptorTable(
    features=("FocusBlock", "OnFocusBlk", "VSinUse"),
    rows=(
        ("O", "A", False),
        ("O", "B", False),
        ("O", "O", False),
        ("O", "None", False),
        ("O", "A", True),
        ("O", "B", True),
        ("O", "O", True),
        ("O", "None", True),
        ("A", "B", False),
        ("A", "O", False),
        ("A", "None", False),
        ("A", "B", True),
        ("A", "O", True),
        ("A", "None", True),
        ("B", "A", False),
        ("B", "O", False),
        ("B", "None", False),
        ("B", "A", True),
        ("B", "O", True),
        ("B", "None", True),
    ),
)

#: The stacks of the eleven training examples of Figure 5.4, left to right, bottom
#: first (reconstructed: see docs/notes-blocks.md).
FIGURE_5_4: tuple[tuple[tuple[str, ...], ...], ...] = (
    (("A",), ("B",)),
    (("A", "B"),),
    (("B", "C"), ("A", "D")),
    (("C", "B", "A"), ("D",)),
    (("D", "A", "C"), ("B",)),
    (("A", "D", "B", "C"),),
    (("D", "C", "E"), ("A", "B")),
    (("C", "E", "A"), ("D", "F", "B")),
    (("A", "C"), ("B", "D"), ("E",)),
    (("B", "F"), ("D", "E"), ("G", "C"), ("A",)),
    (("J", "B", "I", "G", "D"), ("C", "F", "H", "E"), ("A",)),
)

#: The most stacks a random instance starts with (5.3.6: "1 to 5").
MAX_RANDOM_STACKS = 5


@dataclass(frozen=True, slots=True)
class BlocksConfig:
    """A blocks-world configuration: the layout plus the mental part.

    Attributes:
        stacks: The layout, stacks bottom block first, sorted by bottom block name.
        focus: The block the focus pointer is on.
        sticker: The block carrying the virtual sticker, or ``None``.
    """

    stacks: Layout
    focus: str
    sticker: str | None = None


@register
class Blocks(World[BlocksConfig]):
    """An instance of the blocks world: the start stacks, left to right."""

    name = "blocks"
    title = "stack block A on block B"
    section = "5.3"
    size_name = "blocks"
    size_limits = (2, 100)
    parameters = (
        "stacks: the start stacks left to right, bottom block first "
        "(2 or more distinct blocks, including A and B)",
    )

    def __init__(
        self,
        stacks: list[list[str]] | tuple[tuple[str, ...], ...],
        variant: str | None = None,
    ) -> None:
        super().__init__(variant)
        if not isinstance(stacks, list | tuple) or not all(
            isinstance(s, list | tuple) and s for s in stacks
        ):
            raise InvalidInstanceError(f"stacks must be a list of non-empty lists, got {stacks!r}")
        self.stacks = tuple(tuple(s) for s in stacks)
        blocks = as_names([b for s in self.stacks for b in s], "stacks")
        for block in blocks:
            if "." in block or block == TABLE:
                raise InvalidInstanceError(
                    f"block name {block!r} is not valid; names must not contain '.' or be {TABLE!r}"
                )
        if any(block not in blocks for block in self.goal):
            names = " and ".join(repr(block) for block in self.goal)
            raise InvalidInstanceError(f"stacks must include blocks {names}, got {blocks!r}")
        self.blocks = tuple(sorted(blocks))

    @property
    def goal(self) -> tuple[str, str]:
        """The blocks ``(X, Y)`` of the goal ``on(X, Y)``: ``("A", "B")`` (5.3)."""
        return ("A", "B")

    # ----------------------------------------------------------------- actions
    @property
    def actions(self) -> tuple[Action, ...]:
        """``UP``, ``NEXT``, ``PUT`` (focus, cost 0) and ``MOVS``, ``MOVT`` (cost 1)."""
        return _ACTIONS

    @cached_property
    def reversal_actions(self) -> tuple[Action, ...]:
        """``DOWN``, ``PREV``, ``UNPUT`` (focus) and ``MOV.X.Y``, ``MOV.X.Table``.

        ``MOV.X.Y`` is the seed's propositional move (5.3.1): it moves the clear block
        ``X`` onto the clear block ``Y`` (or the table) and leaves the focus pointer
        and the sticker where they are. Only :meth:`undo` uses these actions.
        """
        moves = tuple(
            Action(f"MOV.{block}.{target}", "physical")
            for block in self.blocks
            for target in (*self.blocks, TABLE)
            if target != block
        )
        return (*_REVERSAL_FOCUS, *moves)

    def start(self) -> BlocksConfig:
        """The instance's stacks, focus on the left-most stack's bottom block."""
        return BlocksConfig(stacks=canonical(self.stacks), focus=self.stacks[0][0])

    def step(self, config: BlocksConfig, action: str) -> BlocksConfig:
        """Apply one action; an illegal one returns ``config`` unchanged."""
        stacks = config.stacks
        index, height = locate(stacks, config.focus)
        stack = stacks[index]
        if action in ("UP", "DOWN"):
            target = height + (1 if action == "UP" else -1)
            return replace(config, focus=stack[target]) if 0 <= target < len(stack) else config
        if action in ("NEXT", "PREV"):
            if len(stacks) == 1:
                return config
            target = (index + (1 if action == "NEXT" else -1)) % len(stacks)
            return replace(config, focus=stacks[target][0])
        if action == "PUT":
            return replace(config, sticker=config.focus) if config.sticker is None else config
        if action == "UNPUT":
            return replace(config, sticker=None) if config.sticker is not None else config
        if action == "MOVT":
            if len(stack) == 1:
                return config
            focus = stack[-2] if config.focus == stack[-1] else config.focus
            return replace(config, stacks=move(stacks, stack[-1], TABLE), focus=focus)
        if action == "MOVS":
            sticker = config.sticker
            if sticker is None:
                return config
            sticker_index, sticker_height = locate(stacks, sticker)
            if sticker_index == index or sticker_height != len(stacks[sticker_index]) - 1:
                return config  # not clear, or the focus stack's own top block
            return BlocksConfig(move(stacks, sticker, stack[-1]), config.focus, None)
        self.action(action)  # raises UnknownActionError
        return self._named_move(config, action)

    def _named_move(self, config: BlocksConfig, action: str) -> BlocksConfig:
        _, block, target = action.split(".")
        stacks = config.stacks
        index, height = locate(stacks, block)
        if height != len(stacks[index]) - 1:
            return config
        if target == TABLE:
            legal = height > 0
        else:
            target_index, target_height = locate(stacks, target)
            legal = target_height == len(stacks[target_index]) - 1
        return replace(config, stacks=move(stacks, block, target)) if legal else config

    def is_goal(self, config: BlocksConfig) -> bool:
        """Block A directly on block B (focus and sticker anywhere)."""
        top, bottom = self.goal
        return support(config.stacks, top) == bottom

    def undo(self, before: BlocksConfig, action: str, after: BlocksConfig) -> tuple[str, ...]:
        """Return the actions that restore ``before`` exactly, focus and sticker included.

        ``UP``/``DOWN`` and ``PUT``/``UNPUT`` undo each other; ``NEXT`` is undone by
        ``PREV`` and ``UP`` back to the old height; a move is undone by the named
        move ``MOV.X.Y`` of the block back onto its old support, after (for ``MOVS``)
        stickering it again, and before (for ``MOVT`` of the focus block) moving the
        focus back up onto it.
        """
        if before == after:
            return ()
        if action in ("UP", "DOWN"):
            return ("DOWN",) if action == "UP" else ("UP",)
        if action in ("NEXT", "PREV"):
            back = "PREV" if action == "NEXT" else "NEXT"
            return (back, *("UP",) * locate(before.stacks, before.focus)[1])
        if action == "PUT":
            return ("UNPUT",)
        if action == "UNPUT":
            sticker = before.sticker
            return (
                *focus_path(after.stacks, after.focus, sticker),
                "PUT",
                *focus_path(after.stacks, sticker, after.focus),
            )
        if action == "MOVT":
            top = locate(before.stacks, before.focus)[0]
            block = before.stacks[top][-1]
            back = (f"MOV.{block}.{support(before.stacks, block)}",)
            return (*back, "UP") if before.focus == block else back
        if action == "MOVS":
            sticker = before.sticker
            return (
                *focus_path(after.stacks, after.focus, sticker),
                "PUT",
                *focus_path(after.stacks, sticker, after.focus),
                f"MOV.{sticker}.{support(before.stacks, sticker)}",
            )
        block = action.split(".")[1]
        return (f"MOV.{block}.{support(before.stacks, block)}",)

    def event(self, config: BlocksConfig, rng: np.random.Generator) -> BlocksConfig | None:
        """Someone moves one clear block onto another clear block or onto the table
        (the propositional ``MOV.X.Y``, drawn uniformly among the legal ones)."""
        tops = [stack[-1] for stack in config.stacks]
        moves = [
            f"MOV.{block}.{target}"
            for block, stack in zip(tops, config.stacks, strict=True)
            for target in (*tops, TABLE)
            if target != block and (target != TABLE or len(stack) > 1)
        ]
        return None if not moves else self.step(config, draw(rng, moves))

    def refocused(self, config: BlocksConfig) -> BlocksConfig:
        """The focus on the left-most stack's bottom block, no sticker (5.3.5)."""
        return BlocksConfig(config.stacks, config.stacks[0][0])

    # ------------------------------------------------------------ perception
    @property
    def descriptor_table(self) -> DescriptorTable:
        """Table 5.9's twenty descriptors (``O`` = a block other than A and B)."""
        return _TABLE

    def features(self, config: BlocksConfig) -> tuple[Any, ...]:
        """FocusBlock, OnFocusBlk, VSinUse (5.3.4), as the robot perceives them.

        * FocusBlock: the label read off the block under the focus pointer: ``"A"``,
          ``"B"``, or ``"O"`` for any other label.
        * OnFocusBlk: the label class (``"A"``, ``"B"``, ``"O"``) of the block resting
          directly on the focus block, ``"None"`` when nothing rests on it.
        * VSinUse: whether the robot's own virtual sticker is on some block (the
          robot knows its mental state).
        """
        index, height = locate(config.stacks, config.focus)
        stack = config.stacks[index]
        above = _label(stack[height + 1]) if height + 1 < len(stack) else "None"
        return (_label(config.focus), above, config.sticker is not None)

    def propositional(self, config: BlocksConfig) -> tuple[tuple[str, Any], ...]:
        """Stack, Position (1-based), Stickered, then On<X> for every block (5.3.3).

        ``On<X>`` names the block directly on ``X``, ``None`` when ``X`` is clear.
        """
        index, height = locate(config.stacks, config.focus)
        above: dict[str, str | None] = {}
        for stack in config.stacks:
            for lower, upper in zip(stack, (*stack[1:], None), strict=True):
                above[lower] = upper
        return (
            ("Stack", config.stacks[index][0]),
            ("Position", height + 1),
            ("Stickered", config.sticker),
            *((f"On{block}", above[block]) for block in self.blocks),
        )

    # ---------------------------------------------------------- the domain
    @classmethod
    def training_examples(cls, variant: str | None = None) -> list[Self]:
        """The eleven start configurations of Figure 5.4 (5.3.5)."""
        return [cls(stacks, variant) for stacks in FIGURE_5_4]

    @classmethod
    def figure_5_3(cls) -> tuple[Self, BlocksConfig]:
        """The eight-block configuration of Figure 5.3 / Table 5.8 (focus on A, D stickered)."""
        world = cls([["E", "A", "G"], ["B", "H"], ["C", "D"], ["F"]])
        return world, BlocksConfig(canonical(world.stacks), focus="A", sticker="D")

    @classmethod
    def random(cls, rng: np.random.Generator, size: int, variant: str | None = None) -> Self:
        """``size`` blocks ``A, B, C, ...`` in 1 to 5 stacks (never more than blocks).

        The number of stacks ``k`` is uniform; given ``k``, every left-to-right row of
        ``k`` non-empty stacks is equally likely (a uniform order of the blocks cut
        at ``k - 1`` uniformly chosen places of the ``size - 1`` gaps).
        """
        check_size(cls, size)
        count = int(rng.integers(1, min(MAX_RANDOM_STACKS, size) + 1))
        order = [block_names(size)[i] for i in rng.permutation(size)]
        cuts = sorted(int(c) + 1 for c in rng.choice(size - 1, size=count - 1, replace=False))
        bounds = [0, *cuts, size]
        return cls([order[a:b] for a, b in pairwise(bounds)], variant)

    @classmethod
    def all_starts(cls, size: int, variant: str | None = None) -> list[Self]:
        """Every start of ``size`` blocks: each layout, with each stack as left-most.

        The start configuration depends only on the layout and on which stack stands
        left-most (its bottom block takes the focus), so this is every distinct start.
        """
        check_size(cls, size)
        starts = []
        for layout in layouts(block_names(size)):
            for first in range(len(layout)):
                stacks = (layout[first], *layout[:first], *layout[first + 1 :])
                starts.append(cls(stacks, variant))
        return starts

    def size(self) -> int:
        """The size parameter: the number of blocks."""
        return len(self.blocks)

    def to_json(self) -> dict[str, Any]:
        """``{"stacks": [[...], ...]}``, left to right, bottom block first."""
        return {"stacks": [list(stack) for stack in self.stacks]}

    @classmethod
    def from_json(cls, document: dict[str, Any], variant: str | None = None) -> Self:
        """Inverse of :meth:`to_json`."""
        return cls(require(document, "stacks", list), variant)

    def relabelled(self, rng: np.random.Generator) -> tuple[Self, Callable[[Any], Any]]:
        """Rename every block except A and B, keeping the alphabetical order of all.

        Names sorting before ``A`` get a ``0`` prefix, names between ``A`` and ``B``
        an ``A`` prefix and names after ``B`` a ``B`` prefix, so ``NEXT`` visits the
        stacks in the same order and every transition maps onto the other instance.
        """
        others = [b for b in self.blocks if b not in ("A", "B")]
        suffixes = sorted(
            f"{chr(97 + int(k))}{i:03d}" for i, k in enumerate(rng.integers(0, 26, len(others)))
        )
        rename = {"A": "A", "B": "B"}
        for block, suffix in zip(others, suffixes, strict=True):
            prefix = "0" if block < "A" else ("A" if block < "B" else "B")
            rename[block] = prefix + suffix

        def mapping(config: BlocksConfig) -> BlocksConfig:
            return BlocksConfig(
                stacks=canonical([tuple(rename[b] for b in s) for s in config.stacks]),
                focus=rename[config.focus],
                sticker=None if config.sticker is None else rename[config.sticker],
            )

        stacks = [[rename[b] for b in stack] for stack in self.stacks]
        return type(self)(stacks, self.variant), mapping

    # ---------------------------------------------------------------- counts
    @classmethod
    def count(cls, size: int = 5, **options: Any) -> dict[str, int]:
        """Table 5.7: ``physical`` layouts and mental-and-physical ``configurations``.

        A configuration is a layout, a focus block (``size`` choices) and a stickered
        block or none (``size + 1`` choices).
        """
        n = check_size(cls, size)
        physical = count_layouts(n)
        return {"physical": physical, "configurations": physical * n * (n + 1)}

    def optimum(self) -> int:
        """The least number of block moves that puts A on B from the start.

        Every block above A or above B, except A itself, must move off at least once,
        and A must move onto B; when A lies above B in B's stack, not directly on it,
        A must first move off the blocks between them too. Moving the blocks in the
        way to the table, then A onto B, achieves this bound.
        """
        stacks = canonical(self.stacks)
        top, bottom = self.goal
        if support(stacks, top) == bottom:
            return 0
        above: dict[str, set[str]] = {}
        for block in (top, bottom):
            index, height = locate(stacks, block)
            above[block] = set(stacks[index][height + 1 :])
        twice = top in above[bottom]
        return len((above[top] | above[bottom]) - {top}) + 1 + twice


def _label(block: str) -> str:
    return block if block in ("A", "B") else "O"
