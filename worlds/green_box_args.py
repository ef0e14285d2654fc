"""Warehouse world with a task argument: pick up the box of colour C (seed 7.3.1).

The variant ``args`` of :mod:`worlds.green_box`: the same pallets, robot, focus and
actions, but the colour of the box to pick up is an argument of the instance instead
of the fixed green. The descriptor's features refer to the argument: a box the robot
sees or holds is ``"Target"`` when its colour is the instance's target colour and
``"notTarget"`` otherwise, so one policy serves every target colour.

Instance JSON: ``{"pallets": ["GR", "", "B"], "colours": 3, "target": "R"}``: the
pallets and colours as in :mod:`worlds.green_box`, and ``target``, a colour code of
the first ``colours`` codes held by exactly one box (other colours may repeat, green
included).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import Any, Self

import numpy as np

from worlds.base import DescriptorTable, require
from worlds.errors import InvalidInstanceError
from worlds.green_box import COLOURS, FIGURE_5_6, GREEN, GreenBox, GreenBoxConfig
from worlds.registry import register_variant

#: The default task's colour classes, and the argument classes replacing them.
_ARGUMENT_CLASSES = {"Green": "Target", "notGreen": "notTarget"}

#: Table 5.16's eighteen descriptors over the target-colour classes.
_TABLE = DescriptorTable(
    features=("FocusObj", "Holding", "OneStack"),
    rows=tuple(
        tuple(_ARGUMENT_CLASSES.get(cell, cell) if isinstance(cell, str) else cell for cell in row)
        for row in GreenBox(["G", "R"]).descriptor_table.rows
    ),
)


def swap_colours(pallets: tuple[str, ...], first: str, second: str) -> tuple[str, ...]:
    """Return ``pallets`` with the colour codes ``first`` and ``second`` exchanged."""
    swap = {first: second, second: first}
    return tuple("".join(swap.get(code, code) for code in stack) for stack in pallets)


@register_variant
class GreenBoxArgs(GreenBox):
    """An instance of "pick up the box of colour C": the pallets and the target colour."""

    title = "pick up the box of colour C, C given as a task argument"
    section = "7.3.1"
    variants = ("args",)
    parameters = (
        "pallets: N strings of colour codes, bottom box first (N boxes, one of the target)",
        "colours: M, the number of colours boxes are drawn from (2 to 8)",
        "target: the colour code C of the box to pick up, one of the first M codes",
    )

    def __init__(
        self,
        pallets: list[str] | tuple[str, ...],
        target: str,
        colours: int | None = None,
        variant: str | None = None,
    ) -> None:
        if target not in COLOURS:
            raise InvalidInstanceError(
                f"target colour {target!r} is not valid; valid: {', '.join(COLOURS)}"
            )
        self._target = target
        super().__init__(pallets, colours, variant)

    @property
    def target(self) -> str:
        """The colour code of the box to pick up (the task argument)."""
        return self._target

    # ------------------------------------------------------------ perception
    @property
    def descriptor_table(self) -> DescriptorTable:
        """Table 5.16's descriptors with the classes ``Target`` and ``notTarget``."""
        return _TABLE

    def features(self, config: GreenBoxConfig) -> tuple[Any, ...]:
        """FocusObj, Holding, OneStack, with colours classed against the target.

        The robot sees the target colour as the default task sees green: the
        default features of the configuration with the two colours exchanged, their
        classes renamed.

        * FocusObj: ``"Pallet"``, ``"AboveStack"``, or the class (``"Target"`` or
          ``"notTarget"``) of the box the focus is on, seen or held.
        * Holding: the class of the held box, ``"None"`` with empty hands.
        * OneStack: the robot sees boxes on exactly one pallet of the row.
        """
        swap = {GREEN: self._target, self._target: GREEN}
        holding = None if config.holding is None else swap.get(config.holding, config.holding)
        seen_as_green = replace(
            config, pallets=swap_colours(config.pallets, GREEN, self._target), holding=holding
        )
        focused, held, one_stack = super().features(seen_as_green)
        return (
            _ARGUMENT_CLASSES.get(focused, focused),
            _ARGUMENT_CLASSES.get(held, held),
            one_stack,
        )

    # ---------------------------------------------------------- the domain
    @classmethod
    def training_examples(cls, variant: str | None = None) -> list[Self]:
        """Figure 5.6's four tasks with each of their three colours as the target.

        For target ``C`` the green and ``C`` boxes trade colours, so the layouts stay
        the seed's and the box to pick up is where the green one was.
        """
        return [
            cls(swap_colours(pallets, GREEN, target), target, 3, variant)
            for target in COLOURS[:3]
            for pallets in FIGURE_5_6
        ]

    @classmethod
    def random(
        cls,
        rng: np.random.Generator,
        size: int,
        variant: str | None = None,
        *,
        colours: int = 5,
    ) -> Self:
        """A random warehouse of :meth:`GreenBox.random` and a uniform target colour.

        The target ``C`` is uniform among the ``colours`` codes; the green box and the
        ``C`` boxes then trade colours, so exactly one box has colour ``C`` and every
        other box a uniform colour among the other ``colours - 1``.
        """
        pallets = GreenBox.random(rng, size, colours=colours).pallets
        target = COLOURS[int(rng.integers(colours))]
        return cls(swap_colours(pallets, GREEN, target), target, colours, variant)

    @classmethod
    def all_starts(cls, size: int, colours: int, variant: str | None = None) -> list[Self]:
        """Every start of ``size`` boxes in ``colours`` colours, with every target colour."""
        return [
            cls(swap_colours(start.pallets, GREEN, target), target, colours, variant)
            for start in GreenBox.all_starts(size, colours)
            for target in COLOURS[:colours]
        ]

    def to_json(self) -> dict[str, Any]:
        """``{"pallets": [...], "colours": M, "target": C}``."""
        return {**super().to_json(), "target": self._target}

    @classmethod
    def from_json(cls, document: dict[str, Any], variant: str | None = None) -> Self:
        """Inverse of :meth:`to_json` (``colours`` may be left out)."""
        pallets = require(document, "pallets", list)
        target = require(document, "target", str)
        colours = require(document, "colours", int) if "colours" in document else None
        return cls(pallets, target, colours, variant)

    def relabelled(self, rng: np.random.Generator) -> tuple[Self, Callable[[Any], Any]]:
        """Permute every colour among the instance's ``colours``, the target included."""
        codes = COLOURS[: self.colours]
        recolour = dict(zip(codes, (codes[i] for i in rng.permutation(len(codes))), strict=True))

        def paint(stack: str) -> str:
            return "".join(recolour[c] for c in stack)

        def mapping(config: GreenBoxConfig) -> GreenBoxConfig:
            holding = None if config.holding is None else recolour[config.holding]
            return replace(config, pallets=tuple(paint(p) for p in config.pallets), holding=holding)

        pallets = [paint(p) for p in self.pallets]
        return type(self)(pallets, recolour[self._target], self.colours, self.variant), mapping
