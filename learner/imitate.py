"""Learning the descriptor and the policy from demonstrations (seed 7.3.2).

The robot watches demonstrated runs (:mod:`learner.demonstrations`): in each step a
configuration, perceived as percepts (:mod:`worlds.percepts`), and the action the
demonstrator took. It never sees the hand-written descriptor table. It chooses
descriptor features from the stated grammar (:mod:`learner.feature_grammar`): greedily,
the candidate that leaves the fewest steps whose action disagrees with the majority
action of their descriptor (simplest candidate on ties), until every descriptor seen
has one action; then it drops every feature that is not needed for that. The
descriptors are the leaves of a decision tree over the chosen features (a feature a
branch does not test is a don't-care cell there), numbered in the tree's order, and
the policy maps each to its action; one more descriptor, matching anything else, has
no entry (the policy stops there, as on any missing entry).

The learned descriptor travels with the policy: ``policy.json`` is the usual policy
document plus a ``"descriptor"`` object, and :func:`read_learned_descriptor` lets
``deictic evaluate`` run it on any instance through :class:`ImitatedWorld`.
"""

from __future__ import annotations

import json
import time
from collections import Counter, defaultdict
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from learner.demonstrations import Demonstration
from learner.errors import LearningFailedError, PolicyFormatError
from learner.feature_grammar import Candidate, candidates, named, percepts_of
from learner.policy import MAIN, Policy
from worlds.base import DONT_CARE, DescriptorTable, World

#: The most features a learned descriptor may have.
MAX_FEATURES = 8


@dataclass(frozen=True)
class LearnedDescriptor:
    """A descriptor learned from demonstrations.

    Attributes:
        world: The world's registry name.
        features: Grammar names of the chosen candidates, in column order.
        rows: The descriptors ``D1..Dn`` (``None``: don't care); ``D(n+1)`` is any other.
    """

    world: str
    features: tuple[str, ...]
    rows: tuple[tuple[Any, ...], ...]

    @property
    def table(self) -> DescriptorTable:
        """The descriptor table: the rows seen, then the catch-all row ``D(n+1)``."""
        return DescriptorTable(self.features, (*self.rows, (DONT_CARE,) * len(self.features)))

    def to_json(self) -> dict[str, Any]:
        """``{"grammar": "percepts", "features": [...], "rows": [[...], ...]}``."""
        return {
            "grammar": "percepts",
            "features": list(self.features),
            "rows": [list(row) for row in self.rows],
        }

    @classmethod
    def from_json(cls, world: str, document: Any) -> LearnedDescriptor:
        """Inverse of :meth:`to_json`.

        Raises:
            PolicyFormatError: On a malformed descriptor document.
        """
        if not isinstance(document, dict) or document.get("grammar") != "percepts":
            raise PolicyFormatError("policy key 'descriptor' must be a percepts-grammar object")
        features, rows = document.get("features"), document.get("rows")
        if not isinstance(features, list) or not isinstance(rows, list):
            raise PolicyFormatError("a learned descriptor needs the lists 'features' and 'rows'")
        if any(not isinstance(r, list) or len(r) != len(features) for r in rows):
            raise PolicyFormatError(f"every descriptor row must have {len(features)} values")
        return cls(world, tuple(features), tuple(tuple(r) for r in rows))

    def wrap(self, instance: World[Any]) -> ImitatedWorld:
        """Return ``instance`` perceived through this descriptor."""
        return ImitatedWorld(instance, self)


class ImitatedWorld:
    """An instance whose descriptor is a learned one; everything else is the instance's.

    Args:
        inner: The instance environment.
        learned: The learned descriptor.
    """

    def __init__(self, inner: World[Any], learned: LearnedDescriptor) -> None:
        self.inner = inner
        self.learned = learned
        self._candidates = named(inner, list(learned.features))
        self._table = learned.table

    def __getattr__(self, name: str) -> Any:
        return getattr(self.inner, name)

    @property
    def descriptor_table(self) -> DescriptorTable:
        """The learned descriptor table."""
        return self._table

    def features(self, config: Any) -> tuple[Any, ...]:
        """The learned features' values in ``config``."""
        percepts = percepts_of(self.inner, config)
        return tuple(candidate.value(percepts) for candidate in self._candidates)

    def descriptor(self, config: Any) -> int:
        """The learned descriptor number of ``config``."""
        return self._table.index(self.features(config))


@dataclass(frozen=True)
class ImitationResult:
    """The outcome of learning from demonstrations.

    Attributes:
        policy: The learned policy (main policy only).
        descriptor: The learned descriptor.
        demonstrations: Demonstrations watched.
        steps: Steps watched.
        candidates: Candidate features the grammar offered.
        seconds: Wall-clock learning time.
    """

    policy: Policy
    descriptor: LearnedDescriptor
    demonstrations: int
    steps: int
    candidates: int
    seconds: float

    def policy_document(self) -> dict[str, Any]:
        """``policy.json``: the policy document plus the learned descriptor."""
        return {**self.policy.to_json(), "descriptor": self.descriptor.to_json()}

    def stats(self) -> dict[str, Any]:
        """``stats.json`` of ``deictic imitate``."""
        return {
            "world": self.policy.world,
            "variant": self.policy.variant,
            "demonstrations": self.demonstrations,
            "steps": self.steps,
            "candidates": self.candidates,
            "features": list(self.descriptor.features),
            "descriptors": len(self.descriptor.rows),
            "policy_entries": len(self.policy),
            "wall_seconds": round(self.seconds, 3),
        }


def _disagreements(columns: Sequence[Sequence[Any]], actions: Sequence[str]) -> int:
    """Steps whose action is not the majority action of their feature-value tuple."""
    groups: dict[tuple[Any, ...], Counter[str]] = defaultdict(Counter)
    for index, action in enumerate(actions):
        groups[tuple(column[index] for column in columns)][action] += 1
    return sum(sum(c.values()) - max(c.values()) for c in groups.values())


def _choose(grammar: list[Candidate], columns: list[list[Any]], actions: list[str]) -> list[int]:
    chosen: list[int] = []
    error = _disagreements([], actions)
    while error:
        if len(chosen) == MAX_FEATURES:
            raise LearningFailedError(
                f"no {MAX_FEATURES} grammar features tell the demonstrated actions apart "
                f"({error} steps disagree)"
            )
        scored = [
            (
                _disagreements([*(columns[i] for i in chosen), columns[c]], actions),
                grammar[c].depth,
                c,
            )
            for c in range(len(grammar))
            if c not in chosen
        ]
        error, _, best = min(scored)
        chosen.append(best)
    for feature in reversed(list(chosen)):
        rest = [i for i in chosen if i != feature]
        if _disagreements([columns[i] for i in rest], actions) == 0:
            chosen = rest
    return chosen


def _tree_rows(
    table: list[list[Any]], actions: list[str], steps: list[int], path: list[Any]
) -> list[tuple[tuple[Any, ...], str]]:
    """Return the leaves of a decision tree over the chosen features, as table rows.

    A node whose steps all took one action is a leaf: a row with the values on the
    path to it and don't-care cells elsewhere, so a configuration whose other values
    were never demonstrated still gets that action. Otherwise the node splits on the
    feature leaving the fewest disagreements (first in column order on ties); the
    chosen features separate every action, so the recursion ends.
    """
    taken = {actions[i] for i in steps}
    if len(taken) == 1:
        return [(tuple(path), taken.pop())]
    free = [f for f in range(len(table)) if path[f] is None]
    split = min(
        free,
        key=lambda f: (
            _disagreements([[table[f][i] for i in steps]], [actions[i] for i in steps]),
            f,
        ),
    )
    branches: dict[Any, list[int]] = {}
    for i in steps:
        branches.setdefault(table[split][i], []).append(i)
    rows = []
    for value, subset in branches.items():
        rows += _tree_rows(table, actions, subset, [*path[:split], value, *path[split + 1 :]])
    return rows


def imitate(demos: Sequence[Demonstration]) -> ImitationResult:
    """Learn the descriptor features and the policy from ``demos``.

    Raises:
        LearningFailedError: If there is no demonstration, or no few grammar
            features separate the demonstrated actions.
    """
    if not demos:
        raise LearningFailedError("there are no demonstrations to learn from")
    began = time.perf_counter()
    first = demos[0].instance
    grammar = candidates(first)
    percepts = [percepts_of(d.instance, c) for d in demos for c in d.configs]
    actions = [a for d in demos for a in d.actions]
    columns = [[candidate.value(p) for p in percepts] for candidate in grammar]
    chosen = _choose(grammar, columns, actions)
    table = [columns[c] for c in chosen]
    rows = _tree_rows(table, actions, list(range(len(actions))), [None] * len(chosen))
    entries = {(MAIN, number): action for number, (_, action) in enumerate(rows, start=1)}
    names = tuple(grammar[c].name for c in chosen)
    descriptor = LearnedDescriptor(first.name, names, tuple(row for row, _ in rows))
    source = f"imitation ({len(demos)} demonstrations)"
    policy = Policy(first.name, first.variant, entries, source)
    return ImitationResult(
        policy, descriptor, len(demos), len(actions), len(grammar), time.perf_counter() - began
    )


def read_learned_descriptor(path: Path, world: str) -> LearnedDescriptor | None:
    """Return the learned descriptor a policy file carries, or ``None`` if it has none.

    A file that cannot be read or is not JSON also gives ``None``: loading the policy
    then reports the problem.

    Raises:
        PolicyFormatError: On a malformed ``"descriptor"`` object.
    """
    try:
        document = json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError):
        return None
    if not isinstance(document, dict) or "descriptor" not in document:
        return None
    return LearnedDescriptor.from_json(world, document["descriptor"])
