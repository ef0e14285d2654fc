"""The domain contract every task world implements.

A *world* module defines one environment domain of the dissertation (chapter 5): a
frozen, hashable configuration type and a :class:`World` subclass whose instances are
*instance environments* (the domain's specification parameters plus the start
configuration). The class itself carries what is common to the whole domain: the
descriptor table, the training examples, the random instance generator and the
configuration counts.

Terms follow sections 2.5 to 2.7 of the seed:

* a *configuration* is the complete physical and mental arrangement (robot pose,
  objects, focus pointer, sticker, hands);
* an *action* is physical (moves the robot or objects) or a focus action (moves the
  mental focus pointer); the learner's own policy actions ``x1..xk``, ``q`` and ``Q``
  are not world actions;
* the *deictic descriptor* is computed from what the robot may perceive and numbered
  ``D1..Dn`` as in the seed's tables.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Hashable, Sequence
from dataclasses import dataclass, field
from typing import Any, ClassVar, Generic, Literal, Self, TypeVar

import numpy as np

from worlds.errors import (
    InvalidInstanceError,
    SizeOutOfRangeError,
    UnknownActionError,
    UnknownVariantError,
    WorldError,
)

Config = TypeVar("Config", bound=Hashable)

ActionKind = Literal["physical", "focus"]
PolicySwitch = Literal["sub", "main"]

#: :meth:`World.action_cap`'s actions per squared (size + 1).
ACTIONS_PER_SIZE_SQUARED = 100
#: The smallest action cap of a run.
MIN_ACTION_CAP = 1_000
#: The largest action cap of any run (about 20 s of the symbolic executor).
MAX_ACTION_CAP = 2_000_000

#: The feature value of a descriptor-table cell that matches anything ("don't care").
DONT_CARE = None


@dataclass(frozen=True, slots=True)
class Action:
    """One world action.

    Attributes:
        name: The seed's name of the action, e.g. ``"F"`` or ``"MOVS"``.
        kind: ``"physical"`` (costs energy, moves things) or ``"focus"`` (a mental
            focus-pointer action).
        cost: Energy units debited when the action is attempted (legal or not).
        switch: For the compound actions of binary addition (5.5.3): after the
            physical part, switch to the sub-policy (``"sub"``) or back to the main
            policy (``"main"``). ``None`` for ordinary actions.
        physical_part: The action whose physical part this one performs, when it is
            another action plus a policy switch (binary addition's ``W0.s`` and
            ``W0.q`` write as ``W0`` does): one performed outcome of any of them
            tells the outcome of all. ``None``: its own physical part.
    """

    name: str
    kind: ActionKind
    cost: float = 1.0
    switch: PolicySwitch | None = None
    physical_part: str | None = None

    def __post_init__(self) -> None:
        if self.kind not in ("physical", "focus"):
            raise ValueError(f"action kind {self.kind!r} is not 'physical' or 'focus'")
        if self.cost < 0:
            raise ValueError(f"action {self.name} has a negative cost {self.cost}")


@dataclass(frozen=True)
class DescriptorTable:
    """The numbered deictic descriptors of a task, as in the seed's tables.

    Attributes:
        features: Feature names, in the seed's column order.
        rows: One tuple per descriptor ``D1..Dn``; a cell equal to :data:`DONT_CARE`
            matches any value.
    """

    features: tuple[str, ...]
    rows: tuple[tuple[Any, ...], ...]
    _cache: dict[tuple[Any, ...], int] = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self) -> None:
        for number, row in enumerate(self.rows, start=1):
            if len(row) != len(self.features):
                raise ValueError(
                    f"descriptor D{number} has {len(row)} cells, expected {len(self.features)}"
                )

    def __len__(self) -> int:
        return len(self.rows)

    def index(self, values: tuple[Any, ...]) -> int:
        """Return the descriptor number (1-based) that the feature values fall under.

        Args:
            values: Feature values in :attr:`features` order.

        Returns:
            The number ``n`` of the first row ``Dn`` that matches.

        Raises:
            ValueError: If no row matches (a bug in the world's feature function).
        """
        cached = self._cache.get(values)
        if cached is not None:
            return cached
        for number, row in enumerate(self.rows, start=1):
            if all(
                cell is DONT_CARE or cell == value for cell, value in zip(row, values, strict=True)
            ):
                self._cache[values] = number
                return number
        raise ValueError(f"feature values {values} match no descriptor of {self.features}")

    @staticmethod
    def label(number: int) -> str:
        """Return the seed's name ``"Dn"`` of descriptor number ``n``."""
        return f"D{number}"


class World(ABC, Generic[Config]):
    """An instance environment of one task domain.

    Subclasses set the class attributes, implement the abstract methods and register
    themselves with :func:`worlds.registry.register`.

    Class attributes:
        name: Registry key, e.g. ``"name_tags"``.
        title: The task in a few words.
        section: Where the seed describes it, e.g. ``"5.2"``.
        variants: Names of the action sets; the first is the default.
        size_name: What ``--size`` counts for this world (``"tags"``, ``"blocks"``...).
        size_limits: The inclusive range of sizes the generator accepts.
        parameters: One line per specification parameter, for ``deictic worlds``.
    """

    name: ClassVar[str]
    title: ClassVar[str]
    section: ClassVar[str]
    variants: ClassVar[tuple[str, ...]] = ("default",)
    size_name: ClassVar[str]
    size_limits: ClassVar[tuple[int, int]]
    parameters: ClassVar[tuple[str, ...]]

    def __init__(self, variant: str | None = None) -> None:
        self.variant = self.check_variant(variant)

    @classmethod
    def check_variant(cls, variant: str | None) -> str:
        """Return ``variant`` (or the default one) after checking it exists."""
        if variant is None:
            return cls.variants[0]
        if variant not in cls.variants:
            raise UnknownVariantError(cls.name, variant, cls.variants)
        return variant

    # ----------------------------------------------------------------- actions
    @property
    @abstractmethod
    def actions(self) -> tuple[Action, ...]:
        """The task's action set for this instance's variant, in the seed's order."""

    @property
    def reversal_actions(self) -> tuple[Action, ...]:
        """Extra actions used only to undo transitions while learning (section 6.4)."""
        return ()

    def action(self, name: str) -> Action:
        """Return the action (task or reversal) called ``name``.

        Raises:
            UnknownActionError: If the world has no such action.
        """
        for action in (*self.actions, *self.reversal_actions):
            if action.name == name:
                return action
        raise UnknownActionError(name, [a.name for a in (*self.actions, *self.reversal_actions)])

    # ------------------------------------------------------------ transitions
    @abstractmethod
    def start(self) -> Config:
        """Return the instance's start configuration."""

    @abstractmethod
    def step(self, config: Config, action: str) -> Config:
        """Return the configuration after attempting ``action``.

        An action that is illegal in ``config`` returns ``config`` itself, unchanged.
        Reversal actions are accepted as well as task actions.
        """

    @abstractmethod
    def is_goal(self, config: Config) -> bool:
        """Return whether ``config`` is a task-complete configuration."""

    @abstractmethod
    def undo(self, before: Config, action: str, after: Config) -> tuple[str, ...]:
        """Return the actions that take ``after`` back to ``before`` (section 6.4).

        Args:
            before: The configuration the action was attempted in.
            action: The action attempted.
            after: ``step(before, action)``.

        Returns:
            A sequence of task or reversal action names; empty when the action
            changed nothing.
        """

    # ---------------------------------------------------------------- events
    def event(self, config: Config, rng: np.random.Generator) -> Config | None:
        """Return the configuration after an event of the world moved an object.

        An event happens while the robot is away on an errand (seed 7.3.3): someone
        else moves one object, and the result is a legal configuration of the
        instance. The robot's own state (where it stands, what it holds) and its
        mental state stay as they were. Worlds declare their events by overriding
        this; the default is a world in which nothing but the robot moves.

        Args:
            config: The configuration the robot left.
            rng: Draws the event among those possible in ``config``.

        Returns:
            The changed configuration, or ``None`` when no event can happen here.
        """
        return None

    def refocused(self, config: Config) -> Config:
        """Return ``config`` with its mental part (focus pointer, sticker) as at a start.

        After an event changed the world the robot starts anew from what it sees: the
        physical part of ``config`` is kept, the focus goes where a start puts it. The
        default is ``config`` itself (a world without a focus pointer).
        """
        return config

    # ------------------------------------------------------------ perception
    @property
    @abstractmethod
    def descriptor_table(self) -> DescriptorTable:
        """The numbered descriptors of this task (and variant)."""

    @abstractmethod
    def features(self, config: Config) -> tuple[Any, ...]:
        """Return the deictic feature values the robot perceives in ``config``.

        Only what the robot can sense may enter here (section 2.6.4; in ``inspect``,
        never the contents of a closed box). Values are in
        ``descriptor_table.features`` order; a feature that is not perceived in this
        mode may be ``None``.
        """

    def descriptor(self, config: Config) -> int:
        """Return the descriptor number ``n`` (of ``Dn``) of ``config``."""
        return self.descriptor_table.index(self.features(config))

    @abstractmethod
    def propositional(self, config: Config) -> tuple[tuple[str, Any], ...]:
        """Return the seed's propositional features as ``(name, value)`` pairs."""

    # ---------------------------------------------------------- the domain
    @classmethod
    @abstractmethod
    def training_examples(cls, variant: str | None = None) -> list[Self]:
        """Return the seed's training examples for this task, in the seed's order."""

    @classmethod
    @abstractmethod
    def random(cls, rng: np.random.Generator, size: int, variant: str | None = None) -> Self:
        """Draw a random instance whose size parameter is ``size``.

        Every other specification parameter is drawn from ``rng`` within the seed's
        ranges.

        Raises:
            SizeOutOfRangeError: If ``size`` is outside :attr:`size_limits`.
        """

    @abstractmethod
    def to_json(self) -> dict[str, Any]:
        """Return the instance as a JSON-ready dictionary (documented per world)."""

    @classmethod
    @abstractmethod
    def from_json(cls, document: dict[str, Any], variant: str | None = None) -> Self:
        """Build an instance from :meth:`to_json`'s format.

        Raises:
            InvalidInstanceError: If the document is malformed or describes an
                illegal instance; the message names the bad value.
        """

    @classmethod
    def parse(cls, document: Any, variant: str | None = None) -> Self:
        """Build an instance from a user's JSON document, within :meth:`check_limits`.

        :meth:`from_json` for documents from outside (files, Gymnasium reset options):
        a document that is not an object, or whose values are of a shape the world's
        parser trips over, is refused like any other invalid instance.

        Raises:
            InvalidInstanceError: Naming the bad value (or the size and its limits).
        """
        if not isinstance(document, dict):
            raise InvalidInstanceError(
                f"a {cls.name} instance must be a JSON object, got {type(document).__name__}"
            )
        try:
            instance = cls.from_json(document, variant)
        except (TypeError, KeyError, IndexError, AttributeError, ValueError) as error:
            if isinstance(error, WorldError):
                raise
            raise InvalidInstanceError(
                f"not a valid {cls.name} instance ({type(error).__name__}: {error})"
            ) from None
        return instance.check_limits()

    @abstractmethod
    def relabelled(self, rng: np.random.Generator) -> tuple[Self, Callable[[Config], Config]]:
        """Return an equivalent instance with other object names, and the config map.

        Used to check that descriptors do not depend on names: for every
        configuration ``c`` of ``self``, ``descriptor(c)`` equals
        ``other.descriptor(mapping(c))``.
        """

    #: The options ``deictic count`` accepts for this world (``size``, ``colours``,
    #: ``room``); the CLI rejects the others.
    count_options: ClassVar[frozenset[str]] = frozenset({"size"})

    @classmethod
    @abstractmethod
    def count(cls, **options: Any) -> dict[str, int]:
        """Count configurations for ``deictic count`` (keys documented per world).

        Args:
            **options: A subset of :attr:`count_options`: ``size`` (int), ``colours``
                (int) or ``room`` (``(columns, rows)``); missing ones take the
                seed's default instance.

        Raises:
            InvalidInstanceError: On an option value the world cannot count.
        """

    @abstractmethod
    def size(self) -> int:
        """Return the instance's size parameter, in :attr:`size_name` units.

        It is the ``size`` that :meth:`random` would need to draw an instance this
        large, so :meth:`check_limits` holds instances read from files to the same
        limits as random ones.
        """

    def check_limits(self) -> Self:
        """Return the instance after checking its size lies in :attr:`size_limits`.

        Raises:
            SizeOutOfRangeError: Naming the parameter, its value and the limits.
        """
        check_size(type(self), self.size())
        return self

    def action_cap(self) -> int:
        """Return the most actions (physical plus focus) a policy run may take here.

        ``ACTIONS_PER_SIZE_SQUARED * (size + 1) ** 2``, at least
        :data:`MIN_ACTION_CAP` and at most :data:`MAX_ACTION_CAP`: thirty times what
        the published policies need on random instances of every world (at most
        ``3.2 * (size + 1) ** 2``). Worlds whose solutions grow faster override it.
        """
        return bounded_cap(ACTIONS_PER_SIZE_SQUARED * (self.size() + 1) ** 2)

    def optimum(self) -> int | None:
        """Return the least number of physical actions that solves the instance.

        ``None`` where the world has no closed-form optimum (the evaluator then
        reports no optimality ratio).
        """
        return None

    def describe(self) -> str:
        """Return a one-line human description of the instance."""
        return f"{self.name} {self.to_json()}"


def draw(rng: np.random.Generator, options: Sequence[Any]) -> Any:
    """Return one of ``options`` drawn uniformly, or ``None`` when there are none."""
    return options[int(rng.integers(len(options)))] if options else None


def bounded_cap(actions: int) -> int:
    """Clip an action cap to ``[MIN_ACTION_CAP, MAX_ACTION_CAP]``."""
    return max(MIN_ACTION_CAP, min(MAX_ACTION_CAP, actions))


def check_size(cls: type[World[Any]], size: int) -> int:
    """Return ``size`` after checking it lies in ``cls.size_limits``.

    Raises:
        SizeOutOfRangeError: If it does not.
    """
    low, high = cls.size_limits
    if not low <= size <= high:
        raise SizeOutOfRangeError(cls.name, cls.size_name, size, low, high)
    return size


def require(document: dict[str, Any], key: str, kind: type | tuple[type, ...]) -> Any:
    """Return ``document[key]`` after checking it exists and has the expected type.

    Raises:
        InvalidInstanceError: Naming the missing or mistyped key.
    """
    if not isinstance(document, dict):
        raise InvalidInstanceError(f"instance must be a JSON object, got {type(document).__name__}")
    if key not in document:
        raise InvalidInstanceError(f"instance is missing the key {key!r}")
    value = document[key]
    if not isinstance(value, kind) or (kind is int and isinstance(value, bool)):
        names = kind.__name__ if isinstance(kind, type) else "/".join(k.__name__ for k in kind)
        raise InvalidInstanceError(f"instance key {key!r} must be {names}, got {value!r}")
    return value


def as_names(values: Sequence[Any], key: str) -> tuple[str, ...]:
    """Return ``values`` as a tuple of distinct non-empty strings.

    Raises:
        InvalidInstanceError: If an element is not a string or names repeat.
    """
    if not all(isinstance(v, str) and v for v in values):
        raise InvalidInstanceError(f"{key} must be a list of non-empty strings, got {values!r}")
    if len(set(values)) != len(values):
        raise InvalidInstanceError(f"{key} must not repeat names, got {values!r}")
    return tuple(values)
