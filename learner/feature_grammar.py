"""The stated grammar of candidate descriptor features over percepts (seed 7.3.2).

From a world's typed percepts (:mod:`worlds.percepts`) the grammar builds every
candidate feature, simplest first:

1. ``p`` for a flag percept;
2. ``p is None`` for an entity or vector percept (is there such a thing?);
3. ``p == 'K'`` for an entity ``p`` and a named constant ``K`` of the task;
4. ``cmp(p, 0)``, ``p == 1`` and ``even(p)`` for a number;
5. ``cone(p)`` for a vector: ``Front`` within 22.5 degrees of the heading, else
   ``Left`` or ``Right`` (:func:`worlds.grid.cone_side`); ``half(p)``: ``forward``
   anywhere in the half-plane ahead, else ``left`` or ``right``
   (:func:`worlds.grid.half_plane_side`); both ``Zero`` on the robot's own tile,
   ``None`` unseen; ``approach(p)`` for a portal: the way to drive onto the door's
   line and through it (:func:`worlds.grid.approach_side`), ``None`` when there is
   none;
6. relations of two percepts: ``p == q`` for entities, ``cmp(p, q)`` (``<``, ``=``,
   ``>``) for numbers, ``p in S`` for an entity and a set.

Every value is a bool or one of a few strings, so a descriptor of a few candidates has
few values. A candidate is named by its text (``"focus == 'A'"``), which is how a
learned descriptor is written to JSON and found again.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from itertools import combinations
from typing import Any

from learner.errors import PolicyFormatError
from worlds.base import World
from worlds.grid import approach_side, cone_side, half_plane_side
from worlds.percepts import (
    CONSTANTS,
    ENTITY,
    FLAG,
    NUMBER,
    PERCEPTS,
    PORTAL,
    SET,
    VECTOR,
    Percepts,
)


@dataclass(frozen=True)
class Candidate:
    """One candidate feature.

    Attributes:
        name: Its text in the grammar, e.g. ``"cmp(front_top, right_top)"``.
        depth: Its grammar rule (1 to 6 above): lower is simpler.
        value: The feature value of a configuration's percepts.
    """

    name: str
    depth: int
    value: Callable[[Percepts], Any]


def _compare(first: Any, second: Any) -> str:
    return "<" if first < second else ("=" if first == second else ">")


def _side(vector: Any, side: Callable[[int, tuple[int, int]], str]) -> str:
    if vector is None:
        return "None"
    heading, delta = vector
    return "Zero" if delta == (0, 0) else side(heading, delta)


def _approach(portal: Any) -> str:
    return "None" if portal is None else approach_side(*portal)


def percepts_of(world: World[Any], config: Any) -> Percepts:
    """Return ``config``'s percepts in ``world``.

    Raises:
        PolicyFormatError: If the world offers no percepts (it cannot imitate).
    """
    function = PERCEPTS.get(world.name)
    if function is None:
        raise PolicyFormatError(
            f"world {world.name!r} offers no percepts to learn descriptors from; "
            f"valid: {', '.join(PERCEPTS)}"
        )
    return function(world, config)


def candidates(world: World[Any]) -> list[Candidate]:
    """Return the grammar's candidate features for ``world``'s percepts, simplest first."""
    kinds = {name: kind for name, (kind, _) in percepts_of(world, world.start()).items()}
    constants = CONSTANTS.get(world.name, ())
    found: list[Candidate] = []

    def add(name: str, depth: int, value: Callable[[Percepts], Any]) -> None:
        found.append(Candidate(name, depth, value))

    for p, kind in kinds.items():
        if kind == FLAG:
            add(p, 1, lambda s, p=p: bool(s[p][1]))
        if kind in (ENTITY, VECTOR, PORTAL):
            add(f"{p} is None", 2, lambda s, p=p: s[p][1] is None)
        if kind == ENTITY:
            for k in constants:
                add(f"{p} == {k!r}", 3, lambda s, p=p, k=k: s[p][1] == k)
        if kind == NUMBER:
            add(f"cmp({p}, 0)", 4, lambda s, p=p: _compare(s[p][1], 0))
            add(f"{p} == 1", 4, lambda s, p=p: s[p][1] == 1)
            add(f"even({p})", 4, lambda s, p=p: s[p][1] % 2 == 0)
        if kind == VECTOR:
            add(f"cone({p})", 5, lambda s, p=p: _side(s[p][1], cone_side))
            add(f"half({p})", 5, lambda s, p=p: _side(s[p][1], half_plane_side))
        if kind == PORTAL:
            add(f"approach({p})", 5, lambda s, p=p: _approach(s[p][1]))
    for p, q in combinations(kinds, 2):
        if kinds[p] == kinds[q] == ENTITY:
            add(f"{p} == {q}", 6, lambda s, p=p, q=q: s[p][1] == s[q][1])
        if kinds[p] == kinds[q] == NUMBER:
            add(f"cmp({p}, {q})", 6, lambda s, p=p, q=q: _compare(s[p][1], s[q][1]))
        for entity, group in ((p, q), (q, p)):
            if kinds[entity] == ENTITY and kinds[group] == SET:
                add(f"{entity} in {group}", 6, lambda s, e=entity, g=group: s[e][1] in s[g][1])
    return found


def named(world: World[Any], names: list[str]) -> list[Candidate]:
    """Return the candidates called ``names``, in that order.

    Raises:
        PolicyFormatError: Naming an unknown candidate and the valid ones.
    """
    by_name = {candidate.name: candidate for candidate in candidates(world)}
    for name in names:
        if name not in by_name:
            raise PolicyFormatError(
                f"unknown grammar feature {name!r} for {world.name}; valid: {', '.join(by_name)}"
            )
    return [by_name[name] for name in names]
