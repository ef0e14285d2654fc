"""Warehouse world: pick up the green box (seed section 5.4, after Whitehead and Ballard).

``N`` coloured boxes stand in stacks on ``N`` pallets in a row; exactly one box is
green. The robot faces one pallet; its focus pointer is on that pallet, on one of its
boxes, above its stack, or on the box the robot holds. Physical actions: ``NXT``
drives to the next stack (the next non-empty pallet to the right, cyclic), ``G``
picks up the top box of the faced stack, ``PS`` puts the held box on the faced stack
and ``PP`` carries it to an empty pallet (the first one at or to the right of the
robot, cyclic) and puts it there. The focus action ``U`` moves the focus up one place
(not while holding a box). The focus follows the robot (``NXT``: on the new pallet)
and tracks a box that is picked up or put down. The task is complete when the robot
holds the green box.

Instance JSON: ``{"pallets": ["GR", "", ...], "colours": 3}``: one string per pallet,
bottom box first, one colour code per box (:data:`COLOURS`; ``G`` is green);
``colours`` (optional) is the number ``M`` of colours the instance draws from, the
first ``M`` codes. The robot starts facing the left-most stack, focus on its pallet,
hands empty.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, replace
from itertools import combinations, product
from math import comb
from typing import Any, Self

import numpy as np

from worlds.base import DONT_CARE, Action, DescriptorTable, World, check_size, draw, require
from worlds.errors import InvalidInstanceError, SizeOutOfRangeError
from worlds.registry import register

#: Colour codes: green, red, blue (Whitehead and Ballard's), yellow (5.4.1), then more.
COLOURS = ("G", "R", "B", "Y", "O", "P", "W", "K")
GREEN = "G"
COLOUR_LIMITS = (2, len(COLOURS))

_ACTIONS = (
    Action("NXT", "physical"),
    Action("U", "focus", 0.0),
    Action("G", "physical"),
    # Carrying a box to an empty pallet (PP) must cost more than driving on (NXT) and
    # putting it on that stack (PS) together (5.4.5): PP costs 3, NXT + PS cost 2.
    Action("PP", "physical", 3.0),
    Action("PS", "physical"),
)
# Used only to undo transitions exactly (section 6.4): drive one pallet left or
# right, look at the held box, look back at the faced pallet.
_REVERSAL_ACTIONS = (
    Action("LEFT", "physical"),
    Action("RIGHT", "physical"),
    Action("LOOK", "focus", 0.0),
    Action("PALLET", "focus", 0.0),
)

_TABLE = DescriptorTable(
    features=("FocusObj", "Holding", "OneStack"),
    rows=tuple(
        row
        for one_stack in (False, True)
        for row in (
            ("Pallet", "None", one_stack),
            ("AboveStack", "None", one_stack),
            ("notGreen", "None", one_stack),
            ("Green", "None", one_stack),
            ("Pallet", "notGreen", one_stack),
            ("AboveStack", "notGreen", one_stack),
            ("notGreen", "notGreen", one_stack),
            ("Green", "notGreen", one_stack),
            # The seed prints Green; the focus does not matter once the green box is
            # held (Table 2.2's D9), and NXT can take the focus to a pallet.
            (DONT_CARE, "Green", one_stack),
        )
    ),
)

#: Figure 5.6's four training examples (reconstructed: see docs/notes-green_box.md).
FIGURE_5_6: tuple[tuple[str, ...], ...] = (
    ("GR", ""),
    ("GR", "B", ""),
    ("GRB", "R", "", ""),
    ("BGRB", "RB", "B", "", "", "", ""),
)


@dataclass(frozen=True, slots=True)
class GreenBoxConfig:
    """A warehouse configuration.

    Attributes:
        pallets: One string per pallet, bottom box first, a colour code per box.
        robot: The pallet the robot faces, 0 = left-most.
        holding: The colour code of the held box, or ``None``.
        focus: ``-1`` on the held box, ``0`` on the faced pallet, ``1..h`` on box
            ``i`` of the faced stack (1 = bottom), ``h + 1`` above the stack.
    """

    pallets: tuple[str, ...]
    robot: int
    holding: str | None = None
    focus: int = 0


@register
class GreenBox(World[GreenBoxConfig]):
    """An instance of the warehouse world: the boxes on the pallets at the start."""

    name = "green_box"
    title = "pick up the green box"
    section = "5.4"
    size_name = "boxes"
    size_limits = (2, 40)
    parameters = (
        "pallets: N strings of colour codes, bottom box first (N boxes, one green)",
        "colours: M, the number of colours boxes are drawn from (2 to 8)",
    )
    count_options = frozenset({"size", "colours"})

    def __init__(
        self,
        pallets: list[str] | tuple[str, ...],
        colours: int | None = None,
        variant: str | None = None,
    ) -> None:
        super().__init__(variant)
        if not isinstance(pallets, list | tuple) or not all(isinstance(p, str) for p in pallets):
            raise InvalidInstanceError(f"pallets must be a list of strings, got {pallets!r}")
        self.pallets = tuple(pallets)
        boxes = "".join(self.pallets)
        if len(boxes) != len(self.pallets) or len(boxes) < 2:
            raise InvalidInstanceError(
                f"pallets must hold as many boxes as there are pallets (2 or more), got "
                f"{len(boxes)} boxes on {len(self.pallets)} pallets"
            )
        target = self.target
        if boxes.count(target) != 1:
            raise InvalidInstanceError(
                f"pallets must hold exactly one {'green' if target == GREEN else 'target'} "
                f"box {target!r}, got {boxes.count(target)}"
            )
        unknown = [c for c in boxes if c not in COLOURS]
        if unknown:
            raise InvalidInstanceError(
                f"unknown colour code {unknown[0]!r} in pallets; valid: {', '.join(COLOURS)}"
            )
        used = 1 + max(COLOURS.index(c) for c in boxes)
        self.colours = _check_colours(max(used, COLOUR_LIMITS[0]) if colours is None else colours)
        if used > self.colours:
            raise InvalidInstanceError(
                f"colours={self.colours} allows only {', '.join(COLOURS[: self.colours])}, "
                f"but the pallets use {COLOURS[used - 1]!r}"
            )

    @property
    def target(self) -> str:
        """The colour code of the box to pick up: green, ``G`` (5.4)."""
        return GREEN

    # ----------------------------------------------------------------- actions
    @property
    def actions(self) -> tuple[Action, ...]:
        """``NXT``, ``U`` (focus, cost 0), ``G``, ``PP`` (cost 3), ``PS`` (5.4.2)."""
        return _ACTIONS

    @property
    def reversal_actions(self) -> tuple[Action, ...]:
        """``LEFT``, ``RIGHT`` (drive one pallet), ``LOOK`` and ``PALLET`` (focus)."""
        return _REVERSAL_ACTIONS

    def start(self) -> GreenBoxConfig:
        """The instance's pallets, the robot facing the left-most stack's pallet."""
        first = next(i for i, stack in enumerate(self.pallets) if stack)
        return GreenBoxConfig(pallets=self.pallets, robot=first)

    def step(self, config: GreenBoxConfig, action: str) -> GreenBoxConfig:
        """Apply one action; an illegal one returns ``config`` unchanged."""
        pallets, robot, holding = config.pallets, config.robot, config.holding
        height = len(pallets[robot])
        count = len(pallets)
        if action == "NXT":
            ahead = [(robot + k) % count for k in range(1, count)]
            target = next((i for i in ahead if pallets[i]), None)
            return config if target is None else replace(config, robot=target, focus=0)
        if action in ("LEFT", "RIGHT"):
            target = (robot + (1 if action == "RIGHT" else -1)) % count
            return replace(config, robot=target, focus=0)
        if action == "U":
            if holding is not None or config.focus > height:
                return config
            return replace(config, focus=config.focus + 1)
        if action == "LOOK":
            return config if holding is None or config.focus == -1 else replace(config, focus=-1)
        if action == "PALLET":
            return config if config.focus == 0 else replace(config, focus=0)
        if action == "G":
            if holding is not None or not height:
                return config
            stack = pallets[robot]
            return GreenBoxConfig(_put(pallets, robot, stack[:-1]), robot, stack[-1], -1)
        if action == "PS":
            if holding is None or not height:
                return config
            return GreenBoxConfig(
                _put(pallets, robot, pallets[robot] + holding), robot, None, height + 1
            )
        if action == "PP":
            if holding is None:
                return config
            target = next(
                i for i in ((robot + k) % count for k in range(count)) if not pallets[i]
            )  # exists: N-1 boxes on N pallets
            return GreenBoxConfig(_put(pallets, target, holding), target, None, 1)
        self.action(action)  # raises UnknownActionError
        return config

    def is_goal(self, config: GreenBoxConfig) -> bool:
        """The robot holds the green box."""
        return config.holding == self.target

    def undo(self, before: GreenBoxConfig, action: str, after: GreenBoxConfig) -> tuple[str, ...]:
        """Return the actions that restore ``before`` exactly, focus included.

        A drive is undone by driving back pallet by pallet (``LEFT``/``RIGHT``), ``G``
        by putting the box back (``PS``, or ``PP`` when the pallet became empty: the
        first empty pallet from the robot is its own), ``PS`` by ``G``, ``PP`` by
        ``G`` and driving back; then the focus is put back with ``PALLET``, ``U``
        and ``LOOK``.
        """
        if before == after:
            return ()
        count = len(before.pallets)
        if action in ("NXT", "RIGHT"):
            back = ("LEFT",) * ((after.robot - before.robot) % count)
            return (*back, *_refocus(0, before))
        if action == "LEFT":
            return ("RIGHT", *_refocus(0, before))
        if action in ("U", "LOOK", "PALLET"):
            return _refocus(after.focus, before)
        if action == "G":
            put = "PS" if after.pallets[after.robot] else "PP"
            return (put, *_refocus(len(before.pallets[before.robot]), before))
        if action == "PS":
            return ("G", *_refocus(-1, before))
        back = ("LEFT",) * ((after.robot - before.robot) % count)
        return ("G", *back, *_refocus(0 if back else -1, before))

    def event(self, config: GreenBoxConfig, rng: np.random.Generator) -> GreenBoxConfig | None:
        """Someone moves the top box of a stack the robot does not face onto another
        pallet it does not face (onto that stack, or onto an empty pallet); drawn
        uniformly among the (box, pallet) pairs. The held box stays in the hand."""
        pallets, robot = config.pallets, config.robot
        moves = [
            (origin, target)
            for origin in range(len(pallets))
            for target in range(len(pallets))
            if pallets[origin] and robot not in (origin, target) and target != origin
        ]
        if not moves:
            return None
        origin, target = draw(rng, moves)
        box = pallets[origin][-1]
        moved = _put(_put(pallets, origin, pallets[origin][:-1]), target, pallets[target] + box)
        return replace(config, pallets=moved)

    def refocused(self, config: GreenBoxConfig) -> GreenBoxConfig:
        """The focus on the faced pallet, as at a start."""
        return replace(config, focus=0)

    # ------------------------------------------------------------ perception
    @property
    def descriptor_table(self) -> DescriptorTable:
        """Table 5.16's eighteen descriptors."""
        return _TABLE

    def features(self, config: GreenBoxConfig) -> tuple[Any, ...]:
        """FocusObj, Holding, OneStack (5.4.4), as the robot perceives them.

        * FocusObj: what the focus pointer is on: the deck of the faced pallet
          (``"Pallet"``), the empty space above the faced stack's top box
          (``"AboveStack"``), or a box, seen in the faced stack or held in the hands,
          whose colour is green (``"Green"``) or not (``"notGreen"``).
        * Holding: the colour class of the box in the robot's hands: ``"Green"``,
          ``"notGreen"``, or ``"None"`` with empty hands.
        * OneStack: the robot sees boxes on exactly one pallet of the row.
        """
        return (
            focus_object(config.focus, config.pallets[config.robot], config.holding),
            holding_class(config.holding),
            one_stack([len(p) for p in config.pallets]),
        )

    def propositional(self, config: GreenBoxConfig) -> tuple[tuple[str, Any], ...]:
        """RobotPos (1-based), HoldingBox, Pallet1..PalletN, FocusPos (Table 5.15)."""
        return (
            ("RobotPos", config.robot + 1),
            ("HoldingBox", config.holding),
            *((f"Pallet{i}", stack) for i, stack in enumerate(config.pallets, start=1)),
            ("FocusPos", config.focus),
        )

    # ---------------------------------------------------------- the domain
    @classmethod
    def training_examples(cls, variant: str | None = None) -> list[Self]:
        """Figure 5.6's 2-, 3-, 4- and 7-box tasks (5.4.5), in red, green and blue."""
        return [cls(pallets, 3, variant) for pallets in FIGURE_5_6]

    @classmethod
    def random(
        cls,
        rng: np.random.Generator,
        size: int,
        variant: str | None = None,
        *,
        colours: int = 5,
    ) -> Self:
        """``size`` boxes on ``size`` pallets, uniform over the configurations counted.

        The stack heights are a uniform composition of ``size`` into ``size`` parts
        (stars and bars), the green box takes a uniform place among the boxes and
        every other box a uniform colour among the ``colours - 1`` non-green ones.
        """
        check_size(cls, size)
        _check_colours(colours)
        bars = sorted(int(b) for b in rng.choice(2 * size - 1, size=size - 1, replace=False))
        heights = np.diff([-1, *bars, 2 * size - 1]) - 1
        boxes = [COLOURS[int(c)] for c in rng.integers(1, colours, size=size)]
        boxes[int(rng.integers(size))] = GREEN
        return cls(_stack_up(heights, boxes), colours, variant)

    @classmethod
    def all_starts(cls, size: int, colours: int, variant: str | None = None) -> list[Self]:
        """Return every start of ``size`` boxes in ``colours`` colours (5.4.6's test set)."""
        return [cls(pallets, colours, variant) for pallets in _arrangements(size, colours)]

    def size(self) -> int:
        """The size parameter: the number of pallets (or of boxes, if more)."""
        return max(len(self.pallets), sum(len(p) for p in self.pallets))

    def to_json(self) -> dict[str, Any]:
        """``{"pallets": [...], "colours": M}``."""
        return {"pallets": list(self.pallets), "colours": self.colours}

    @classmethod
    def from_json(cls, document: dict[str, Any], variant: str | None = None) -> Self:
        """Inverse of :meth:`to_json` (``colours`` may be left out)."""
        pallets = require(document, "pallets", list)
        colours = require(document, "colours", int) if "colours" in document else None
        return cls(pallets, colours, variant)

    def relabelled(self, rng: np.random.Generator) -> tuple[Self, Callable[[Any], Any]]:
        """Permute the non-green colours among the instance's ``colours``."""
        others = COLOURS[1 : self.colours]
        recolour = dict(zip(others, (others[i] for i in rng.permutation(len(others))), strict=True))
        recolour[GREEN] = GREEN

        def paint(stack: str) -> str:
            return "".join(recolour[c] for c in stack)

        def mapping(config: GreenBoxConfig) -> GreenBoxConfig:
            holding = None if config.holding is None else recolour[config.holding]
            return replace(config, pallets=tuple(paint(p) for p in config.pallets), holding=holding)

        return type(self)([paint(p) for p in self.pallets], self.colours, self.variant), mapping

    # ---------------------------------------------------------------- counts
    @classmethod
    def count(cls, size: int = 5, colours: int = 3, **options: Any) -> dict[str, int]:
        """5.4.1: the ``physical`` arrangements of ``size`` boxes in ``colours`` colours.

        The stack heights on the ``N`` pallets are a composition of ``N`` into ``N``
        parts (``C(2N - 1, N - 1)``), the green box is one of the ``N`` boxes and the
        others take any of ``M - 1`` colours.
        """
        n = check_size(cls, size)
        m = _check_colours(colours)
        return {"physical": comb(2 * n - 1, n - 1) * n * (m - 1) ** (n - 1)}


def _check_colours(colours: Any) -> int:
    low, high = COLOUR_LIMITS
    if isinstance(colours, bool) or not isinstance(colours, int):
        raise InvalidInstanceError(f"colours must be an int from {low} to {high}, got {colours!r}")
    if not low <= colours <= high:
        raise SizeOutOfRangeError(GreenBox.name, "colours", colours, low, high)
    return colours


def focus_object(focus: int, stack: str, holding: str | None) -> str:
    """FocusObj from the focus place, the faced stack's colours and the held colour.

    Args:
        focus: ``-1`` on the held box, ``0`` on the pallet, ``i`` on box ``i`` (1 = bottom).
        stack: The faced stack's colour codes, bottom first (as the camera sees them).
        holding: The held box's colour code, or ``None``.
    """
    if focus == -1:
        return _colour_class(holding)
    if focus == 0:
        return "Pallet"
    if focus > len(stack):
        return "AboveStack"
    return _colour_class(stack[focus - 1])


def holding_class(holding: str | None) -> str:
    """Holding from the held box's colour code (``None``: empty hands)."""
    return "None" if holding is None else _colour_class(holding)


def one_stack(boxes_per_pallet: Sequence[int]) -> bool:
    """OneStack from the number of boxes on each pallet (as weighed or counted)."""
    return sum(1 for boxes in boxes_per_pallet if boxes) == 1


def _colour_class(colour: str | None) -> str:
    return "Green" if colour == GREEN else "notGreen"


def _put(pallets: tuple[str, ...], index: int, stack: str) -> tuple[str, ...]:
    return (*pallets[:index], stack, *pallets[index + 1 :])


def _refocus(current: int, before: GreenBoxConfig) -> tuple[str, ...]:
    """Return focus actions from focus ``current`` back to ``before.focus``.

    The robot faces ``before``'s pallet and holds what it held in ``before``.
    """
    target = before.focus
    if current == target:
        return ()
    if target == -1:
        return ("LOOK",)
    if 0 <= current < target:
        return ("U",) * (target - current)
    return ("PALLET", *("U",) * target)


def _arrangements(size: int, colours: int) -> Iterator[tuple[str, ...]]:
    """Yield every arrangement of ``size`` boxes (one green) on ``size`` pallets."""
    others = COLOURS[1:colours]
    for bars in combinations(range(2 * size - 1), size - 1):
        heights = [b - a - 1 for a, b in zip((-1, *bars), (*bars, 2 * size - 1), strict=True)]
        for green in range(size):
            for paint in product(others, repeat=size - 1):
                yield _stack_up(heights, [*paint[:green], GREEN, *paint[green:]])


def _stack_up(heights: Any, boxes: list[str]) -> tuple[str, ...]:
    """Return the pallets holding ``boxes`` in order, ``heights[i]`` on pallet ``i``."""
    pallets, used = [], 0
    for height in heights:
        pallets.append("".join(boxes[used : used + int(height)]))
        used += int(height)
    return tuple(pallets)
