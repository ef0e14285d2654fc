"""Binary addition world: add two binary numbers on a whiteboard (seed section 5.5).

Two addends are written one above the other; below them is a result line of blank
cells, exactly as long as the sum (``0 + 0`` has a one-digit result), and the addends
are shown with leading zeros to that length. The robot's marker hand starts over the
right-most result cell; the focus pointer is always at the hand. ``L`` and ``R`` move
the hand one column (``L`` fails once the hand is left of the sum, ``R`` at the
right-most column); writes overwrite the result cell under the hand.

Two action sets (variants) of 5.5.3:

* ``compound``: ``W0``, ``W1``, the compound writes ``W0.s``, ``W1.s`` (write, then
  switch to the sub-policy) and ``W0.q``, ``W1.q`` (write, then return to the main
  policy), ``L``, ``R``;
* ``carry``: ``W0``, ``W1``, ``W0C``, ``W1C`` (write, then make a carry mark above the
  next column to the left, in one perception cycle), ``L``, ``R``.

The task is complete when the result line holds the sum and the hand is left of it.

Instance JSON: ``{"addends": ["0011", "1011"]}`` (two strings of ``0``/``1`` of the
same length, the number of bits, most significant digit first).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any, Self

import numpy as np

from worlds.base import Action, DescriptorTable, World, check_size, require
from worlds.errors import InvalidInstanceError
from worlds.registry import register

_MOVES = (Action("L", "physical"), Action("R", "physical"))
_WRITES = (Action("W0", "physical"), Action("W1", "physical"))
_COMPOUND_ACTIONS = (
    *_WRITES,
    Action("W0.s", "physical", switch="sub", physical_part="W0"),
    Action("W1.s", "physical", switch="sub", physical_part="W1"),
    Action("W0.q", "physical", switch="main", physical_part="W0"),
    Action("W1.q", "physical", switch="main", physical_part="W1"),
    *_MOVES,
)
#: A carry write is two physical actions (write, then mark) in one perception cycle,
#: so it costs two units: "cost the robot more than the single action situation".
CARRY_WRITE_COST = 2.0
_CARRY_ACTIONS = (
    *_WRITES,
    Action("W0C", "physical", cost=CARRY_WRITE_COST),
    Action("W1C", "physical", cost=CARRY_WRITE_COST),
    *_MOVES,
)
# Writes overwrite, so only a blank result cell (``E``) or a carry mark (``EC``, and
# ``MC`` to undo ``EC``) needs an action the task does not have (section 6.4).
_ERASE = Action("E", "physical")
_CARRY_REVERSALS = (_ERASE, Action("EC", "physical"), Action("MC", "physical"))

#: The six values of the ``AddInfo`` feature, in the seed's descriptor order.
ADD_INFO = ("00", "01", "10", "11", " ", "Written")

_COMPOUND_TABLE = DescriptorTable(features=("AddInfo",), rows=tuple((value,) for value in ADD_INFO))
_CARRY_TABLE = DescriptorTable(
    features=("AddInfo", "Carry"),
    rows=tuple((value, carry) for carry in (False, True) for value in ADD_INFO),
)


@dataclass(frozen=True, slots=True)
class BinaryAddConfig:
    """A whiteboard configuration.

    Columns are numbered from the right: column 0 is the least significant digit,
    column ``width - 1`` the left-most result cell and column ``width`` is left of the
    sum, where ``width`` is the number of digits of the sum.

    Attributes:
        addend1: The upper addend, ``width`` digits, most significant first.
        addend2: The lower addend, same format.
        result: The result cell of each column ``0..width-1``: ``"0"``, ``"1"`` or
            ``None`` (blank).
        hand: The column of the marker hand (and focus pointer), ``0..width``.
        carries: Whether a carry mark is above each column ``0..width`` (column 0
            never has one; all ``False`` in the compound variant).
    """

    addend1: str
    addend2: str
    result: tuple[str | None, ...]
    hand: int
    carries: tuple[bool, ...]

    @property
    def width(self) -> int:
        """The number of result cells (the digits of the sum)."""
        return len(self.result)

    def digits(self, column: int) -> str:
        """The two addend digits of ``column`` (upper first), ``" "`` left of the sum."""
        if column >= self.width:
            return " "
        index = self.width - 1 - column
        return self.addend1[index] + self.addend2[index]


@register
class BinaryAdd(World[BinaryAddConfig]):
    """An instance of the binary addition world: the two addends."""

    name = "binary_add"
    title = "add binary numbers"
    section = "5.5"
    variants = ("compound", "carry")
    size_name = "bits"
    size_limits = (1, 128)
    parameters = ("addends: two binary strings of the same length (the number of bits)",)

    def __init__(self, addend1: str, addend2: str, variant: str | None = None) -> None:
        super().__init__(variant)
        for key, value in (("addend1", addend1), ("addend2", addend2)):
            if not isinstance(value, str) or not value or set(value) - {"0", "1"}:
                raise InvalidInstanceError(
                    f"{key} must be a non-empty string of 0 and 1, got {value!r}"
                )
        if len(addend1) != len(addend2):
            raise InvalidInstanceError(
                f"addends must have the same number of bits, got {addend1!r} and {addend2!r}"
            )
        self.addend1 = addend1
        self.addend2 = addend2
        self.total = int(addend1, 2) + int(addend2, 2)
        self.sum_digits = format(self.total, "b")

    @property
    def bits(self) -> int:
        """The number of bits of the addends (the size parameter)."""
        return len(self.addend1)

    # ----------------------------------------------------------------- actions
    @property
    def actions(self) -> tuple[Action, ...]:
        """Compound: W0, W1, W0.s, W1.s, W0.q, W1.q, L, R; carry: W0, W1, W0C, W1C, L, R."""
        return _COMPOUND_ACTIONS if self.variant == "compound" else _CARRY_ACTIONS

    @property
    def reversal_actions(self) -> tuple[Action, ...]:
        """``E`` (erase the result cell under the hand); carry variant also ``EC`` and
        ``MC`` (erase / make the carry mark above the next column to the left)."""
        return (_ERASE,) if self.variant == "compound" else _CARRY_REVERSALS

    def start(self) -> BinaryAddConfig:
        """Addends shown at the sum's length (leading zeros added or dropped), a blank
        result line, the hand over column 0."""
        width = len(self.sum_digits)
        return BinaryAddConfig(
            addend1=format(int(self.addend1, 2), f"0{width}b"),
            addend2=format(int(self.addend2, 2), f"0{width}b"),
            result=(None,) * width,
            hand=0,
            carries=(False,) * (width + 1),
        )

    def step(self, config: BinaryAddConfig, action: str) -> BinaryAddConfig:
        """Apply one action; an illegal one returns ``config`` unchanged.

        Writes and erasures need the hand over a result cell; ``L`` fails left of the
        sum, ``R`` at column 0.
        """
        self.action(action)  # raises UnknownActionError
        hand, over_cell = config.hand, config.hand < config.width
        if action == "L":
            return replace(config, hand=hand + 1) if over_cell else config
        if action == "R":
            return replace(config, hand=hand - 1) if hand > 0 else config
        if action in ("EC", "MC"):
            mark = action == "MC"
            if not over_cell or config.carries[hand + 1] == mark:
                return config
            return replace(config, carries=_set(config.carries, hand + 1, mark))
        if not over_cell:
            return config
        digit = None if action == "E" else action[1]  # W0, W1.s, W0C... write action[1]
        marks = _set(config.carries, hand + 1, True) if action in ("W0C", "W1C") else config.carries
        after = replace(config, result=_set(config.result, hand, digit), carries=marks)
        return config if after == config else after

    def is_goal(self, config: BinaryAddConfig) -> bool:
        """The result line reads the sum and the hand is left of it (carry marks ignored)."""
        return config.hand == config.width and _line(config.result) == self.sum_digits

    def undo(self, before: BinaryAddConfig, action: str, after: BinaryAddConfig) -> tuple[str, ...]:
        """``L``/``R`` undo each other; a changed result cell is restored by writing its
        old digit (``E`` if it was blank), a new carry mark is erased with ``EC``, an
        erased one remade with ``MC``."""
        if before == after:
            return ()
        if action in ("L", "R"):
            return ("R",) if action == "L" else ("L",)
        reverse: list[str] = []
        column = before.hand
        if before.result[column] != after.result[column]:
            old = before.result[column]
            reverse.append("E" if old is None else f"W{old}")
        if before.carries != after.carries:
            reverse.append("EC" if after.carries[column + 1] else "MC")
        return tuple(reverse)

    # ------------------------------------------------------------ perception
    @property
    def descriptor_table(self) -> DescriptorTable:
        """Table 5.21's six descriptors (compound) or Table 5.22's twelve (carry)."""
        return _COMPOUND_TABLE if self.variant == "compound" else _CARRY_TABLE

    def features(self, config: BinaryAddConfig) -> tuple[Any, ...]:
        """AddInfo (and Carry in the carry variant) of the column under the hand (5.5.4).

        * ``AddInfo``: ``"Written"`` if the result cell under the hand holds a symbol;
          otherwise the two addend symbols seen in the hand's column, upper first
          (``"00"``, ``"01"``, ``"10"``, ``"11"``), or ``" "`` when the hand is left of
          the sum, where the robot sees no addend digits and no result cell.
        * ``Carry``: a carry mark is seen above the hand's column.
        """
        hand = config.hand
        written = hand < config.width and config.result[hand] is not None
        info = add_info(written, config.digits(hand))
        if self.variant == "compound":
            return (info,)
        return (info, config.carries[hand])

    def propositional(self, config: BinaryAddConfig) -> tuple[tuple[str, Any], ...]:
        """HandPos, Addend1, Addend2, Sum (5.5.2, Table 5.20), plus Carry marks.

        Strings are written most significant column first; blank cells are spaces.
        ``Carry`` (carry variant only) covers columns ``width..0`` with ``"c"`` for a
        mark.
        """
        features: tuple[tuple[str, Any], ...] = (
            ("HandPos", config.hand),
            ("Addend1", config.addend1),
            ("Addend2", config.addend2),
            ("Sum", _line(config.result)),
        )
        if self.variant == "compound":
            return features
        marks = "".join("c" if mark else " " for mark in reversed(config.carries))
        return (*features, ("Carry", marks))

    # ---------------------------------------------------------- the domain
    @classmethod
    def training_examples(cls, variant: str | None = None) -> list[Self]:
        """The seven problems of 5.5.5."""
        problems = ("0+0", "0+1", "1+0", "01+01", "001+011", "011+001", "0011+1011")
        return [cls(*problem.split("+"), variant) for problem in problems]

    @classmethod
    def random(cls, rng: np.random.Generator, size: int, variant: str | None = None) -> Self:
        """Two uniformly random ``size``-bit addends (leading zeros allowed)."""
        check_size(cls, size)
        digits = rng.integers(0, 2, size=(2, size))
        return cls(*("".join(str(int(d)) for d in row) for row in digits), variant)

    def size(self) -> int:
        """The size parameter: the number of bits of each addend."""
        return len(self.addend1)

    def to_json(self) -> dict[str, Any]:
        """``{"addends": [addend1, addend2]}``."""
        return {"addends": [self.addend1, self.addend2]}

    @classmethod
    def from_json(cls, document: dict[str, Any], variant: str | None = None) -> Self:
        """Inverse of :meth:`to_json`."""
        addends = require(document, "addends", list)
        if len(addends) != 2:
            raise InvalidInstanceError(
                f"instance key 'addends' must list exactly 2 addends, got {addends!r}"
            )
        return cls(addends[0], addends[1], variant)

    def relabelled(self, rng: np.random.Generator) -> tuple[Self, Callable[[Any], Any]]:
        """The same problem written with 1 to 3 more leading zeros (more bits).

        The board shows the addends at the sum's length, so every configuration maps
        to itself.
        """
        pad = "0" * int(rng.integers(1, 4))
        other = type(self)(pad + self.addend1, pad + self.addend2, self.variant)
        return other, _identity

    # ---------------------------------------------------------------- counts
    @classmethod
    def count(cls, size: int = 4, **options: Any) -> dict[str, int]:
        """Table 5.19 for ``size``-bit addends.

        Returns:
            ``initial``: the ``4**size`` problems; ``configurations``: every hand
            position (``width + 1``) and every result line of blanks, 0s and 1s
            (``3**width``), summed over the problems, where ``width`` is the number of
            digits of the sum; ``complete``: one goal configuration per problem.
        """
        bits = check_size(cls, size)
        configurations = 0
        for width in range(1, bits + 2):
            low = 0 if width == 1 else 2 ** (width - 1)
            problems = _pairs_with_sum_at_most(2**width - 1, bits) - _pairs_with_sum_at_most(
                low - 1, bits
            )
            configurations += problems * (width + 1) * 3**width
        return {"initial": 4**bits, "configurations": configurations, "complete": 4**bits}

    def optimum(self) -> int:
        """One write per result cell and one ``L`` per column: ``2 * width`` actions."""
        return 2 * len(self.sum_digits)


def add_info(written: bool, column_digits: str) -> str:
    """The ``AddInfo`` feature (5.5.4) from what is seen in the hand's column.

    Args:
        written: The result cell under the hand holds a symbol.
        column_digits: The two addend digits seen in the hand's column, upper first
            (``"01"``), or ``" "`` when no addend digits are seen there (left of the sum).

    Returns:
        ``"Written"`` or ``column_digits``.
    """
    return "Written" if written else column_digits


def _pairs_with_sum_at_most(total: int, bits: int) -> int:
    """The number of pairs of ``bits``-bit numbers whose sum is at most ``total``.

    Inclusion-exclusion over the pairs of non-negative integers with that bound.
    """
    limit = 2**bits

    def unbounded(bound: int) -> int:
        return (bound + 1) * (bound + 2) // 2 if bound >= 0 else 0

    return unbounded(total) - 2 * unbounded(total - limit) + unbounded(total - 2 * limit)


def _set(cells: tuple[Any, ...], index: int, value: Any) -> tuple[Any, ...]:
    return (*cells[:index], value, *cells[index + 1 :])


def _line(result: tuple[str | None, ...]) -> str:
    """The result cells as written on the board, left to right, blanks as spaces."""
    return "".join(digit or " " for digit in reversed(result))


def _identity(config: BinaryAddConfig) -> BinaryAddConfig:
    return config
