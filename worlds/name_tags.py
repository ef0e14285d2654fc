"""Name tags world: alphabetize name tags on a table (seed section 5.2).

A small robot stands at one of ``n`` table positions, each holding a name tag. It
moves left and right (``L``, ``R``), picks up the tag it faces (``G``, left hand
first: a left-handed robot) and puts a tag down from its left or right hand
(``PL``, ``PR``) on an empty position it faces. The task is complete when the tags
read in alphabetical order and the robot faces the right-most position.

Instance JSON: ``{"names": ["Dan", "Ann", ...]}`` (the start order, left to right;
the robot starts at the left-most tag with both hands empty).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from math import factorial
from typing import Any, Self

import numpy as np

from worlds.base import Action, DescriptorTable, World, as_names, check_size, draw, require
from worlds.errors import InvalidInstanceError
from worlds.registry import register

_ACTIONS = (
    Action("R", "physical"),
    Action("L", "physical"),
    Action("G", "physical"),
    Action("PL", "physical"),
    Action("PR", "physical"),
)
# Picking up with a named hand is needed only to undo PR/PL exactly (section 6.4).
_REVERSAL_ACTIONS = (Action("GL", "physical"), Action("GR", "physical"))

_TABLE = DescriptorTable(
    features=("Holding", "LeftNotOk", "RightNotOk", "Compare", "PosRight"),
    rows=(
        (0, False, False, None, False),
        (0, False, True, None, False),
        (0, True, False, None, False),
        (0, True, True, None, False),
        (0, False, None, None, True),
        (0, True, None, None, True),
        (1, None, None, "Ok", None),
        (1, None, None, "NotOk", None),
        (1, None, None, "None", None),
        (2, None, None, None, None),
    ),
)

#: A pool of distinct first names for random instances (any distinct strings work).
NAME_POOL = tuple(
    [
        "Ann",
        "Bob",
        "Cal",
        "Dan",
        "Eve",
        "Fay",
        "Gus",
        "Hal",
        "Ivy",
        "Jan",
        "Kim",
        "Lea",
        "Max",
        "Ned",
        "Oda",
        "Pam",
        "Quy",
        "Rex",
        "Sam",
        "Tia",
        "Uma",
        "Val",
        "Wes",
        "Xia",
        "Yul",
        "Zoe",
    ]
)


@dataclass(frozen=True, slots=True)
class NameTagsConfig:
    """A name-tags configuration.

    Attributes:
        table: The tag at each table position, left to right (``None`` = empty).
        robot: The position the robot faces, 0 = left-most.
        left: The tag in the left hand, or ``None``.
        right: The tag in the right hand, or ``None``.
    """

    table: tuple[str | None, ...]
    robot: int
    left: str | None = None
    right: str | None = None


@register
class NameTags(World[NameTagsConfig]):
    """An instance of the name-tags world: the start order of the tags."""

    name = "name_tags"
    title = "alphabetize name tags"
    section = "5.2"
    size_name = "tags"
    size_limits = (2, 26)
    parameters = ("names: the tags' start order, left to right (2 or more distinct names)",)

    def __init__(self, names: tuple[str, ...] | list[str], variant: str | None = None) -> None:
        super().__init__(variant)
        self.names = as_names(list(names), "names")
        if len(self.names) < 2:
            raise InvalidInstanceError(f"name_tags needs at least 2 names, got {len(self.names)}")

    # ----------------------------------------------------------------- actions
    @property
    def actions(self) -> tuple[Action, ...]:
        """``R``, ``L``, ``G``, ``PL``, ``PR``, all physical, cost 1 (5.2.2)."""
        return _ACTIONS

    @property
    def reversal_actions(self) -> tuple[Action, ...]:
        """``GL``, ``GR``: pick up with a named hand (used only to undo puts)."""
        return _REVERSAL_ACTIONS

    def start(self) -> NameTagsConfig:
        """All tags on the table in the instance's order, robot at the left end."""
        return NameTagsConfig(table=self.names, robot=0)

    def step(self, config: NameTagsConfig, action: str) -> NameTagsConfig:
        """Apply one action; an illegal one returns ``config`` unchanged."""
        last = len(config.table) - 1
        facing = config.table[config.robot]
        if action == "R":
            return replace(config, robot=config.robot + 1) if config.robot < last else config
        if action == "L":
            return replace(config, robot=config.robot - 1) if config.robot > 0 else config
        if action in ("G", "GL", "GR"):
            if facing is None:
                return config
            hand = action[1:] if action != "G" else ("L" if config.left is None else "R")
            if getattr(config, "left" if hand == "L" else "right") is not None:
                return config
            table = _put(config.table, config.robot, None)
            if hand == "L":
                return replace(config, table=table, left=facing)
            return replace(config, table=table, right=facing)
        if action in ("PL", "PR"):
            held = config.left if action == "PL" else config.right
            if held is None or facing is not None:
                return config
            table = _put(config.table, config.robot, held)
            if action == "PL":
                return replace(config, table=table, left=None)
            return replace(config, table=table, right=None)
        self.action(action)  # raises UnknownActionError
        return config

    def is_goal(self, config: NameTagsConfig) -> bool:
        """Tags alphabetical on the table and the robot at the right-most position."""
        return (
            config.robot == len(config.table) - 1
            and config.left is None
            and config.right is None
            and list(config.table) == sorted(self.names)
        )

    def undo(self, before: NameTagsConfig, action: str, after: NameTagsConfig) -> tuple[str, ...]:
        """``R``/``L`` undo each other; a pick-up is undone by putting from that hand,
        a put by picking up with that same hand (``GL``/``GR``)."""
        if before == after:
            return ()
        if action in ("R", "L"):
            return ("L",) if action == "R" else ("R",)
        if action in ("G", "GL", "GR"):
            return ("PL",) if before.left is None and after.left is not None else ("PR",)
        return ("GL",) if action == "PL" else ("GR",)

    def event(self, config: NameTagsConfig, rng: np.random.Generator) -> NameTagsConfig | None:
        """Someone swaps two tags the robot has not reached yet: both lie on the table
        beyond its right neighbour (a pair drawn uniformly).

        The published policy sorts from the left; a swap among the tags it has
        already passed would leave a configuration no run from a start reaches.
        """
        beyond = config.robot + 1
        lying = [i for i, tag in enumerate(config.table) if tag is not None and i > beyond]
        pairs = [(i, j) for i in lying for j in lying if i < j]
        if not pairs:
            return None
        i, j = draw(rng, pairs)
        table = _put(_put(config.table, i, config.table[j]), j, config.table[i])
        return replace(config, table=table)

    # ------------------------------------------------------------ perception
    @property
    def descriptor_table(self) -> DescriptorTable:
        """Table 5.3's ten descriptors."""
        return _TABLE

    def features(self, config: NameTagsConfig) -> tuple[Any, ...]:
        """Holding, LeftNotOk, RightNotOk, Compare, PosRight (5.2.4).

        With empty hands the robot compares the facing tag with its neighbours; with
        one tag in hand it compares that tag with the facing one (``Ok`` when the
        held name comes first alphabetically, ``None`` when facing an empty place).
        """
        held = tuple(tag for tag in (config.left, config.right) if tag is not None)
        table, robot = config.table, config.robot
        left = table[robot - 1] if robot > 0 else None
        right = table[robot + 1] if robot < len(table) - 1 else None
        return tag_features(held, table[robot], left, right, robot == len(table) - 1)

    def propositional(self, config: NameTagsConfig) -> tuple[tuple[str, Any], ...]:
        """RobotPos (1-based), LHolding, RHolding, NtagP1..NtagPn (Table 5.2)."""
        return (
            ("RobotPos", config.robot + 1),
            ("LHolding", config.left),
            ("RHolding", config.right),
            *((f"NtagP{i}", tag) for i, tag in enumerate(config.table, start=1)),
        )

    # ---------------------------------------------------------- the domain
    @classmethod
    def training_examples(cls, variant: str | None = None) -> list[Self]:
        """The three start orders of 5.2.5."""
        orders = (["Bob", "Ann"], ["Bob", "Cal", "Ann"], ["Dan", "Cal", "Bob", "Ann"])
        return [cls(order, variant) for order in orders]

    @classmethod
    def figure_5_1(cls) -> Self:
        """The six-tag instance of Figure 5.1 and Table 5.5."""
        return cls(["Dan", "Ann", "Bob", "Fay", "Cal", "Eve"])

    @classmethod
    def random(cls, rng: np.random.Generator, size: int, variant: str | None = None) -> Self:
        """``size`` distinct names from :data:`NAME_POOL` in a random order."""
        check_size(cls, size)
        picks = rng.choice(len(NAME_POOL), size=size, replace=False)
        return cls([NAME_POOL[i] for i in picks], variant)

    def size(self) -> int:
        """The size parameter: the number of tags."""
        return len(self.names)

    def to_json(self) -> dict[str, Any]:
        """``{"names": [...]}``."""
        return {"names": list(self.names)}

    @classmethod
    def from_json(cls, document: dict[str, Any], variant: str | None = None) -> Self:
        """Inverse of :meth:`to_json`."""
        return cls(require(document, "names", list), variant)

    def relabelled(self, rng: np.random.Generator) -> tuple[Self, Callable[[Any], Any]]:
        """Rename every tag, keeping the alphabetical order of the names."""
        fresh = sorted(
            f"{chr(97 + int(k))}{i:03d}"
            for i, k in enumerate(rng.integers(0, 26, size=len(self.names)))
        )
        rename = dict(zip(sorted(self.names), fresh, strict=True))

        def mapping(config: NameTagsConfig) -> NameTagsConfig:
            return NameTagsConfig(
                table=tuple(None if t is None else rename[t] for t in config.table),
                robot=config.robot,
                left=None if config.left is None else rename[config.left],
                right=None if config.right is None else rename[config.right],
            )

        return type(self)([rename[n] for n in self.names], self.variant), mapping

    # ---------------------------------------------------------------- counts
    @classmethod
    def count(cls, size: int = 6, **options: Any) -> dict[str, int]:
        """Table 5.1: ``initial`` and all ``configurations`` of ``size`` tags.

        Every tag is on the table or in a hand (each hand holds at most one), and
        the robot faces one of the ``size`` positions. ``complete`` is the number of
        task-complete configurations.
        """
        n = check_size(cls, size)
        tables = factorial(n)  # hands empty: the n tags fill the n places
        one_in_hand = n * factorial(n)  # which tag, then n-1 tags in n places
        both_hands = n * (n - 1) * factorial(n) // 2
        return {
            "initial": factorial(n),
            "configurations": n * (tables + 2 * one_in_hand + both_hands),
            "complete": 1,
        }


def tag_features(
    held: tuple[str, ...],
    facing: str | None,
    left: str | None,
    right: str | None,
    at_right_end: bool,
) -> tuple[Any, ...]:
    """Holding, LeftNotOk, RightNotOk, Compare, PosRight (5.2.4) from sensed names.

    Args:
        held: The names of the tags in the robot's hands (left hand first).
        facing: The name on the facing place, ``None`` if it is empty.
        left: The name on the place left of it (``None``: empty or no place).
        right: The name on the place right of it (``None``: empty or no place).
        at_right_end: The facing place is the row's right-most.

    Returns:
        The descriptor's five features; names compare alphabetically.
    """
    if not held:
        left_not_ok = left is not None and left > facing
        right_not_ok = (not at_right_end) and right is not None and facing > right
        return (0, left_not_ok, right_not_ok, None, at_right_end)
    if len(held) == 2:
        return (2, None, None, None, None)
    compare = "None" if facing is None else ("Ok" if held[0] < facing else "NotOk")
    return (1, None, None, compare, None)


def _put(table: tuple[str | None, ...], index: int, tag: str | None) -> tuple[str | None, ...]:
    return (*table[:index], tag, *table[index + 1 :])
