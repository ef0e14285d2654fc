"""A tiny hand-built world for the learner's tests: a corridor of ``n`` cells.

The robot starts in the left-most cell and moves with ``R`` and ``L`` (an illegal
move at an end changes nothing). Two tasks (variants):

* ``reach``: end in the right-most cell;
* ``return``: touch the right-most cell, then end back in the left-most one. The
  middle cells look the same both ways, so this task needs a sub-policy. Undoing
  the ``R`` that touched needs the reversal action ``LU``.

Descriptors: D1 left end, D2 a middle cell, D3 right end. Counts in the tests are
derived by hand from these rules.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Self

import numpy as np

from worlds.base import Action, DescriptorTable, World

_TABLE = DescriptorTable(
    features=("AtLeft", "AtRight"),
    rows=((True, False), (False, False), (False, True)),
)


@dataclass(frozen=True, slots=True)
class Cell:
    """Where the robot is and whether it has touched the right end."""

    position: int
    touched: bool = False


class Corridor(World[Cell]):
    """A corridor of ``length`` cells (not registered: for tests only)."""

    name = "corridor"
    title = "walk a corridor"
    section = "test"
    variants = ("reach", "return")
    size_name = "cells"
    size_limits = (2, 50)
    parameters = ("length: the number of cells",)

    def __init__(self, length: int, variant: str | None = None) -> None:
        super().__init__(variant)
        self.length = length

    @property
    def actions(self) -> tuple[Action, ...]:
        return (Action("R", "physical"), Action("L", "physical"))

    @property
    def reversal_actions(self) -> tuple[Action, ...]:
        """``LU``: step left and forget the touch (undoes the ``R`` that touched)."""
        return (Action("LU", "physical"),)

    def start(self) -> Cell:
        return Cell(0)

    def step(self, config: Cell, action: str) -> Cell:
        if action == "R" and config.position < self.length - 1:
            position = config.position + 1
            touched = self.variant == "return" and position == self.length - 1
            return Cell(position, config.touched or touched)
        if action in ("L", "LU") and config.position > 0:
            return Cell(config.position - 1, config.touched and action == "L")
        return config

    def is_goal(self, config: Cell) -> bool:
        if self.variant == "reach":
            return config.position == self.length - 1
        return config.touched and config.position == 0

    def undo(self, before: Cell, action: str, after: Cell) -> tuple[str, ...]:
        if before == after:
            return ()
        if action == "R":
            return ("L",) if before.touched == after.touched else ("LU",)
        return ("R",)

    @property
    def descriptor_table(self) -> DescriptorTable:
        return _TABLE

    def features(self, config: Cell) -> tuple[Any, ...]:
        return (config.position == 0, config.position == self.length - 1)

    def propositional(self, config: Cell) -> tuple[tuple[str, Any], ...]:
        return (("Position", config.position), ("Touched", config.touched))

    @classmethod
    def training_examples(cls, variant: str | None = None) -> list[Self]:
        return [cls(2, variant), cls(3, variant)]

    @classmethod
    def random(cls, rng: np.random.Generator, size: int, variant: str | None = None) -> Self:
        return cls(size, variant)

    def size(self) -> int:
        """The number of cells."""
        return self.length

    def to_json(self) -> dict[str, Any]:
        return {"length": self.length}

    @classmethod
    def from_json(cls, document: dict[str, Any], variant: str | None = None) -> Self:
        return cls(document["length"], variant)

    def relabelled(self, rng: np.random.Generator) -> tuple[Self, Callable[[Cell], Cell]]:
        return type(self)(self.length, self.variant), lambda config: config

    @classmethod
    def count(cls, **options: Any) -> dict[str, int]:
        return {"configurations": 2 * options.get("size", 3)}
