"""The held-out test sets of every world, one builder per world.

Each builder returns named parts (a description and the instances). ``full=False``
gives the reduced sets that the main job and the tests run; ``full=True`` the sizes
the seed reports (run by ``benchmarks/reference_policies.py``).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np

from learner.evaluate import random_instances
from worlds.base import World
from worlds.binary_add import BinaryAdd
from worlds.blocks import Blocks
from worlds.green_box import GreenBox
from worlds.hanoi import Hanoi
from worlds.name_tags import NameTags
from worlds.two_rooms import TwoRooms


@dataclass(frozen=True)
class TestSetPart:
    """One part of a world's held-out test set.

    Attributes:
        description: What the part is, e.g. ``"all 720 orders of 6 tags"``.
        instances: The instance environments.
    """

    description: str
    instances: Iterable[World[Any]]

    __test__ = False  # not a pytest class


Builder = Callable[[type[World[Any]], str, bool, np.random.Generator], list[TestSetPart]]


def _random_part(
    cls: type[World[Any]],
    variant: str,
    rng: np.random.Generator,
    count: int,
    sizes: tuple[int, int],
    **options: Any,
) -> TestSetPart:
    low, high = sizes
    return TestSetPart(
        f"{count} random, {low}-{high} {cls.size_name}",
        list(random_instances(cls, count, sizes, rng, variant, **options)),
    )


def _two_rooms(cls: type[World[Any]], variant: str, full: bool, rng: np.random.Generator):
    rooms = list(random_instances(cls, 300 if full else 20, (2, 10), rng, variant))
    return [
        TestSetPart("all 792 starts of the default instance", list(TwoRooms.default().starts())),
        TestSetPart(
            f"all starts of {len(rooms)} random instances, sides 2-10",
            [start for room in rooms for start in room.starts()],
        ),
    ]


def _name_tags(cls: type[World[Any]], variant: str, full: bool, rng: np.random.Generator):
    names = NameTags.figure_5_1().names
    orders = [NameTags(list(order), variant) for order in itertools.permutations(names)]
    return [
        TestSetPart("all 720 orders of Figure 5.1's six tags", orders),
        _random_part(cls, variant, rng, 2000 if full else 200, (2, 15)),
    ]


def _blocks(cls: type[World[Any]], variant: str, full: bool, rng: np.random.Generator):
    starts = [*Blocks.all_starts(3, variant), *Blocks.all_starts(4, variant)]
    return [
        TestSetPart("every start of 3 and 4 blocks", starts),
        _random_part(cls, variant, rng, 100_000 if full else 500, (2, 25)),
    ]


def _green_box(cls: type[World[Any]], variant: str, full: bool, rng: np.random.Generator):
    return [
        TestSetPart("all 10080 five-box three-colour starts", GreenBox.all_starts(5, 3, variant)),
        _random_part(cls, variant, rng, 10_000 if full else 300, (6, 15), colours=5),
    ]


def _binary_add(cls: type[World[Any]], variant: str, full: bool, rng: np.random.Generator):
    exhaustive = [
        BinaryAdd(format(a, f"0{bits}b"), format(b, f"0{bits}b"), variant)
        for bits in (2, 3)
        for a in range(2**bits)
        for b in range(2**bits)
    ]
    return [
        TestSetPart("all 2- and 3-bit additions", exhaustive),
        _random_part(cls, variant, rng, 2000 if full else 200, (1, 64)),
    ]


def _keyed_rooms(cls: type[World[Any]], variant: str, full: bool, rng: np.random.Generator):
    return [_random_part(cls, variant, rng, 5000 if full else 300, (1, 5))]


def _hanoi(cls: type[World[Any]], variant: str, full: bool, rng: np.random.Generator):
    return [TestSetPart("1 to 12 boxes", [Hanoi(n, variant=variant) for n in range(1, 13)])]


def _inspect(cls: type[World[Any]], variant: str, full: bool, rng: np.random.Generator):
    return [_random_part(cls, variant, rng, 2000 if full else 200, (1, 50))]


BUILDERS: dict[str, Builder] = {
    "two_rooms": _two_rooms,
    "name_tags": _name_tags,
    "blocks": _blocks,
    "green_box": _green_box,
    "binary_add": _binary_add,
    "keyed_rooms": _keyed_rooms,
    "hanoi": _hanoi,
    "inspect": _inspect,
}


def held_out(
    cls: type[World[Any]], variant: str, full: bool = False, seed: int = 0
) -> list[TestSetPart]:
    """Return the held-out test set of ``cls`` (``variant``).

    Raises:
        KeyError: If the world has no test set builder (a registry test guards this).
    """
    return BUILDERS[cls.name](cls, variant, full, np.random.default_rng(seed))
