"""Thin adapters giving the value-based learners the action sets the seed compares.

* :class:`BlocksMoves`: the blocks world with the propositionalised relational moves
  ``MOV.X.Y`` (move clear block ``X`` onto clear block ``Y`` or the table) instead of
  the focus pointer and virtual sticker (5.3.6). No focus, no sticker: the
  configuration is the layout alone, the state the ``On<X>`` features.
* :class:`GreenBoxWithoutFocus`: the warehouse without the ``FocusPos`` feature and
  the focus action ``U`` (5.4.5): actions ``NXT``, ``G``, ``PP``, ``PS`` with their
  costs; the focus is not part of the configuration.
* :class:`ActionSubset`: a world restricted to some of its actions; binary addition's
  baselines use ``W0``, ``W1``, ``L``, ``R`` (the compound writes only add a policy
  switch, which a tabular learner does not have, to the same physical write).

Each adapter implements :class:`learner.baselines.tabular.TabularWorld` over the
wrapped world's own configuration type and transition function.
"""

from __future__ import annotations

from typing import Any

from learner.baselines.tabular import TabularWorld
from learner.errors import LearnerError
from worlds.base import Action
from worlds.blocks import Blocks, BlocksConfig
from worlds.blocks_layouts import TABLE, Layout
from worlds.green_box import GreenBox, GreenBoxConfig


class _Adapter:
    """Shared plumbing: the wrapped world's name, variant label and description."""

    variant: str

    def __init__(self, inner: Any) -> None:
        self.inner = inner
        self.name = inner.name

    def describe(self) -> str:
        """The wrapped instance's description and the adapter's variant."""
        return f"{self.inner.describe()} ({self.variant})"


class BlocksMoves(_Adapter):
    """The blocks world with ``MOV.X.Y`` actions; configurations are layouts."""

    variant = "MOV.X.Y"

    def __init__(self, inner: Blocks) -> None:
        super().__init__(inner)
        self.actions: tuple[Action, ...] = tuple(
            Action(f"MOV.{block}.{target}", "physical")
            for block in inner.blocks
            for target in (*inner.blocks, TABLE)
            if target != block
        )

    def _config(self, layout: Layout) -> BlocksConfig:
        return BlocksConfig(stacks=layout, focus=layout[0][0])

    def start(self) -> Layout:
        """The start layout."""
        return self.inner.start().stacks

    def step(self, config: Layout, action: str) -> Layout:
        """The layout after ``MOV.X.Y`` (unchanged when ``X`` or ``Y`` is not clear)."""
        return self.inner.step(self._config(config), action).stacks

    def is_goal(self, config: Layout) -> bool:
        """Block A directly on block B."""
        return self.inner.is_goal(self._config(config))

    def propositional(self, config: Layout) -> tuple[tuple[str, Any], ...]:
        """``On<X>`` for every block (5.3.3 without Stack, Position and Stickered)."""
        return tuple(
            item for item in self.inner.propositional(self._config(config)) if item[0][:2] == "On"
        )


class GreenBoxWithoutFocus(_Adapter):
    """The warehouse without ``FocusPos`` and ``U``; the focus is always on the pallet."""

    variant = "without FocusPos and U"

    def __init__(self, inner: GreenBox) -> None:
        super().__init__(inner)
        self.actions = tuple(a for a in inner.actions if a.kind == "physical")

    def start(self) -> GreenBoxConfig:
        """The start configuration (focus on the faced pallet)."""
        return self.inner.start()

    def step(self, config: GreenBoxConfig, action: str) -> GreenBoxConfig:
        """The wrapped step, with the focus reset (it is no part of this state)."""
        after = self.inner.step(config, action)
        return (
            after if after.focus == 0 else GreenBoxConfig(after.pallets, after.robot, after.holding)
        )

    def is_goal(self, config: GreenBoxConfig) -> bool:
        """The robot holds the green box."""
        return self.inner.is_goal(config)

    def propositional(self, config: GreenBoxConfig) -> tuple[tuple[str, Any], ...]:
        """RobotPos, HoldingBox, Pallet1..PalletN (Table 5.15 without FocusPos)."""
        return tuple(item for item in self.inner.propositional(config) if item[0] != "FocusPos")


class ActionSubset(_Adapter):
    """A world restricted to the named actions, in the world's order."""

    def __init__(self, inner: TabularWorld, names: tuple[str, ...]) -> None:
        super().__init__(inner)
        known = [a.name for a in inner.actions]
        missing = [n for n in names if n not in known]
        if missing:
            raise LearnerError(
                f"action {missing[0]!r} is not one of {inner.name}'s: {', '.join(known)}"
            )
        self.actions = tuple(a for a in inner.actions if a.name in names)
        self.variant = "actions " + " ".join(a.name for a in self.actions)

    def start(self) -> Any:
        """The wrapped start configuration."""
        return self.inner.start()

    def step(self, config: Any, action: str) -> Any:
        """The wrapped step."""
        return self.inner.step(config, action)

    def is_goal(self, config: Any) -> bool:
        """The wrapped goal test."""
        return self.inner.is_goal(config)

    def propositional(self, config: Any) -> tuple[tuple[str, Any], ...]:
        """The wrapped propositional features."""
        return self.inner.propositional(config)
