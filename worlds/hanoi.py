"""Warehouse world: move a size-ordered stack of boxes (seed section 5.7).

Three pallets stand in clockwise order Source, Temporary, Destination; ``N`` boxes of
different sizes start stacked on Source, smallest on top, and the robot faces
Destination. The robot names the stacks from its own point of view: the one it faces
(F), the one to its left (counter-clockwise, L) and to its right (clockwise, R). Each
of its six macro actions ``MLR``, ``MRL``, ``MLF``, ``MRF``, ``MFL``, ``MFR`` moves the
top box of the first stack onto the second, after which the robot faces the stack it
put the box on; moving a box onto a smaller box (or from an empty pallet) fails and
nothing moves. The task is complete when every box is on Destination, which the robot
faces (it put the last box there). It is the Tower of Hanoi.

Instance JSON: ``{"boxes": 3}`` or ``{"boxes": 3, "sizes": [10, 20, 30]}`` (the box
sizes, smallest first, strictly increasing positive integers; default ``1..N``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from itertools import pairwise
from typing import Any, Self

import numpy as np

from worlds.base import Action, DescriptorTable, World, bounded_cap, check_size, require
from worlds.errors import InvalidInstanceError
from worlds.registry import register

#: Pallet letters in clockwise order; a configuration's pallet index is into this.
PALLETS = ("S", "T", "D")
SOURCE, TEMPORARY, DESTINATION = range(3)

#: Relative stack offsets from the facing pallet, clockwise: F, R (clockwise), L.
_OFFSET = {"F": 0, "R": 1, "L": 2}

#: ``name -> (from, to, facing afterwards)`` as offsets from the facing pallet.
_MOVES = {
    "MLR": ("L", "R", "R"),
    "MRL": ("R", "L", "L"),
    "MLF": ("L", "F", "F"),
    "MRF": ("R", "F", "F"),
    "MFL": ("F", "L", "L"),
    "MFR": ("F", "R", "R"),
}
# After any move the robot faces the box it moved, so the inverse moves it back from
# F; MFL and MFR undo each other, the other four need a move that ends facing the
# stack the robot faced before (section 6.4).
_REVERSALS = {
    "UNDO_MLR": ("F", "R", "L"),
    "UNDO_MRL": ("F", "L", "R"),
    "UNDO_MLF": ("F", "L", "F"),
    "UNDO_MRF": ("F", "R", "F"),
}
_INVERSE = {
    "MFL": "MFR",
    "MFR": "MFL",
    **{name.removeprefix("UNDO_"): name for name in _REVERSALS},
    **{name: name.removeprefix("UNDO_") for name in _REVERSALS},
}
_GEOMETRY = {**_MOVES, **_REVERSALS}

_ACTIONS = tuple(Action(name, "physical") for name in _MOVES)
_REVERSAL_ACTIONS = tuple(Action(name, "physical") for name in _REVERSALS)

_TABLE = DescriptorTable(
    features=("IsEven", "F>R", "F>L", "R>L", "EmptyRL"),
    rows=tuple(
        (even, *case, empty)
        for even in (False, True)
        for case, empty in (
            ((False, False, False), False),
            ((True, False, False), False),
            ((False, False, True), False),
            ((False, True, True), False),
            ((False, False, False), True),
        )
    ),
)


@dataclass(frozen=True, slots=True)
class HanoiConfig:
    """A warehouse configuration.

    Attributes:
        stacks: The box sizes on Source, Temporary and Destination, each bottom
            (largest) first.
        facing: The index into :data:`PALLETS` of the pallet the robot faces.
    """

    stacks: tuple[tuple[int, ...], tuple[int, ...], tuple[int, ...]]
    facing: int


@register
class Hanoi(World[HanoiConfig]):
    """An instance of the warehouse world: the box sizes."""

    name = "hanoi"
    title = "move a size-ordered stack of boxes"
    section = "5.7"
    size_name = "boxes"
    size_limits = (1, 30)
    parameters = (
        "boxes: the number of boxes N (1 or more)",
        "sizes: the box sizes, smallest first (default 1..N)",
    )

    def __init__(
        self,
        boxes: int,
        sizes: tuple[int, ...] | list[int] | None = None,
        variant: str | None = None,
    ) -> None:
        super().__init__(variant)
        if isinstance(boxes, bool) or not isinstance(boxes, int) or boxes < 1:
            raise InvalidInstanceError(f"boxes must be a positive integer, got {boxes!r}")
        sizes = tuple(range(1, boxes + 1)) if sizes is None else tuple(sizes)
        if len(sizes) != boxes:
            raise InvalidInstanceError(f"sizes must list {boxes} box sizes, got {list(sizes)}")
        positive = all(isinstance(s, int) and not isinstance(s, bool) and s > 0 for s in sizes)
        if not positive or any(a >= b for a, b in pairwise(sizes)):
            raise InvalidInstanceError(
                f"sizes must be strictly increasing positive integers, got {list(sizes)}"
            )
        self.boxes = boxes
        self.sizes = sizes

    # ----------------------------------------------------------------- actions
    @property
    def actions(self) -> tuple[Action, ...]:
        """``MLR``, ``MRL``, ``MLF``, ``MRF``, ``MFL``, ``MFR``, physical, cost 1 (5.7.1)."""
        return _ACTIONS

    @property
    def reversal_actions(self) -> tuple[Action, ...]:
        """``UNDO_MLR``, ``UNDO_MRL``, ``UNDO_MLF``, ``UNDO_MRF``: move the facing top box
        back where it came from and face the stack faced before that move."""
        return _REVERSAL_ACTIONS

    def start(self) -> HanoiConfig:
        """All boxes on Source, smallest on top; the robot faces Destination."""
        return HanoiConfig(stacks=(tuple(reversed(self.sizes)), (), ()), facing=DESTINATION)

    def step(self, config: HanoiConfig, action: str) -> HanoiConfig:
        """Apply one move; moving from an empty pallet or onto a smaller box fails."""
        if action not in _GEOMETRY:
            self.action(action)  # raises UnknownActionError
        origin, target, face = move_pallets(config.facing, action)
        source, destination = config.stacks[origin], config.stacks[target]
        if move_blocker(source, destination) is not None:
            return config
        stacks = list(config.stacks)
        stacks[origin] = source[:-1]
        stacks[target] = (*destination, source[-1])
        return HanoiConfig(stacks=(stacks[0], stacks[1], stacks[2]), facing=face)

    def is_goal(self, config: HanoiConfig) -> bool:
        """Every box on Destination and the robot facing it."""
        return config.facing == DESTINATION and len(config.stacks[DESTINATION]) == self.boxes

    def undo(self, before: HanoiConfig, action: str, after: HanoiConfig) -> tuple[str, ...]:
        """``MFL``/``MFR`` undo each other; ``MLR``, ``MRL``, ``MLF``, ``MRF`` are undone
        by their ``UNDO_`` reversal, which undoes itself with the original move."""
        if before == after:
            return ()
        return (_INVERSE[action],)

    # ------------------------------------------------------------ perception
    @property
    def descriptor_table(self) -> DescriptorTable:
        """Table 5.31's ten descriptors."""
        return _TABLE

    def features(self, config: HanoiConfig) -> tuple[Any, ...]:
        """IsEven, F>R, F>L, R>L, EmptyRL (5.7.4).

        * ``IsEven``: the robot counts an even number of boxes on the three pallets.
        * ``F>R``, ``F>L``, ``R>L``: the top box seen on the facing (F), right (R) or
          left (L) stack is larger than the other one's top box; an empty pallet is
          larger than any box and no empty pallet is larger than another.
        * ``EmptyRL``: the pallets to the robot's left and right are both empty.
        """
        facing = config.facing
        front, right, left = (config.stacks[(facing + k) % 3] for k in range(3))
        return (
            self.boxes % 2 == 0,
            _larger(front, right),
            _larger(front, left),
            _larger(right, left),
            not right and not left,
        )

    def propositional(self, config: HanoiConfig) -> tuple[tuple[str, Any], ...]:
        """RobotPos (``S``/``T``/``D``), PalletS, PalletT, PalletD (Table 5.29).

        Pallets list their boxes' numbers by size (``1`` = smallest), largest first.
        """
        number = {size: rank for rank, size in enumerate(self.sizes, start=1)}
        return (
            ("RobotPos", PALLETS[config.facing]),
            *(
                (f"Pallet{pallet}", tuple(number[size] for size in stack))
                for pallet, stack in zip(PALLETS, config.stacks, strict=True)
            ),
        )

    # ---------------------------------------------------------- the domain
    @classmethod
    def training_examples(cls, variant: str | None = None) -> list[Self]:
        """A 3-box and a 4-box warehouse (5.7.5)."""
        return [cls(3, variant=variant), cls(4, variant=variant)]

    @classmethod
    def random(cls, rng: np.random.Generator, size: int, variant: str | None = None) -> Self:
        """``size`` boxes with sizes ``1..size`` (the size of each box is immaterial)."""
        return cls(check_size(cls, size), variant=variant)

    def size(self) -> int:
        """The size parameter: the number of boxes."""
        return self.boxes

    def to_json(self) -> dict[str, Any]:
        """``{"boxes": N, "sizes": [...]}``."""
        return {"boxes": self.boxes, "sizes": list(self.sizes)}

    @classmethod
    def from_json(cls, document: dict[str, Any], variant: str | None = None) -> Self:
        """Inverse of :meth:`to_json`; ``sizes`` may be left out."""
        boxes = require(document, "boxes", int)
        sizes = require(document, "sizes", list) if "sizes" in document else None
        return cls(boxes, sizes, variant)

    def relabelled(self, rng: np.random.Generator) -> tuple[Self, Callable[[Any], Any]]:
        """Other box sizes in the same order (random increasing integers)."""
        steps = rng.integers(1, 100, size=self.boxes)
        fresh = tuple(int(s) for s in np.cumsum(steps))
        resize = dict(zip(self.sizes, fresh, strict=True))

        def mapping(config: HanoiConfig) -> HanoiConfig:
            stacks = tuple(tuple(resize[size] for size in stack) for stack in config.stacks)
            return HanoiConfig(stacks=(stacks[0], stacks[1], stacks[2]), facing=config.facing)

        return type(self)(self.boxes, fresh, self.variant), mapping

    # ---------------------------------------------------------------- counts
    @classmethod
    def count(cls, size: int = 5, **options: Any) -> dict[str, int]:
        """Table 5.28 for ``size`` boxes.

        Returns:
            ``configurations``: every legal stacking (``3**N``) times the three pallets
            the robot may face; ``reachable``: those reachable from the start with the
            six moves, ``2 * (3**N - 1)`` (the start, plus every stacking with the
            robot facing a stack whose top box is not the largest top box, an empty
            pallet counting as larger); ``minimum``: ``2**N - 1`` moves.
        """
        n = check_size(cls, size)
        return {"configurations": 3 ** (n + 1), "reachable": 2 * (3**n - 1), "minimum": 2**n - 1}

    def optimum(self) -> int:
        """The Tower of Hanoi's ``2**N - 1`` moves."""
        return 2**self.boxes - 1

    def action_cap(self) -> int:
        """Four actions per optimal move (a move and a turn take two; twice that),
        within :data:`worlds.base.MAX_ACTION_CAP` (so 20 boxes or more exceed it)."""
        return bounded_cap(4 * 2**self.boxes)


def move_pallets(facing: int, action: str) -> tuple[int, int, int]:
    """The pallets of a move or reversal ``action`` made facing pallet ``facing``.

    Returns:
        Indices into :data:`PALLETS` of the pallet the box comes from, the pallet it goes
        to, and the pallet the robot faces afterwards.

    Raises:
        KeyError: If ``action`` is not a move or a reversal.
    """
    origin, target, face = ((facing + _OFFSET[side]) % 3 for side in _GEOMETRY[action])
    return origin, target, face


def move_blocker(source: tuple[int, ...], destination: tuple[int, ...]) -> str | None:
    """Why the top box of ``source`` cannot go onto ``destination`` (stacks of box
    sizes, bottom first): ``"empty"`` (no box on ``source``), ``"smaller"`` (the top box
    of ``destination`` is smaller), or ``None`` (the move is legal)."""
    if not source:
        return "empty"
    if destination and destination[-1] < source[-1]:
        return "smaller"
    return None


def _larger(first: tuple[int, ...], second: tuple[int, ...]) -> bool:
    """Whether the top of ``first`` is larger; an empty pallet beats any box only."""
    if not first:
        return bool(second)
    return bool(second) and first[-1] > second[-1]
