"""The start sets of the seed's value-based comparisons, per world and variant.

A baseline *variant* is a list of *parts*; each part is one training run on one fixed
instance environment with its set of start configurations, and a variant's figures
are the sums over its parts (the seed reports one figure per column):

* ``name_tags``: the six tags of Figure 5.1, all 720 start orders (5.2.6);
* ``blocks``: all 5-block starts, then all 6-block starts (5.3.6), with the sticker
  moves (``sticker``) or with ``MOV.X.Y`` (``mov``); starts where A is already on B
  are left out (nothing to learn);
* ``green_box``: the 10080 five-box three-colour starts (5.4.6), without ``FocusPos``
  and ``U`` (``without-focus``, the seed's) or with them (``with-focus``);
* ``binary_add``: the 256 four-bit problems (``4-bit``) or the 16 two-bit ones
  (``2-bit``, the seed's R-max column), actions ``W0 W1 L R``;
* ``keyed_rooms``: the five-room training environment of Figure 5.9 (5.6.6);
* ``hanoi``: the 3-, 4-, 5- and 6-box stacks, one run each (``3-6``, 5.7.6), or one
  size alone;
* ``two_rooms``: all 792 starts of chapter 1's rooms (1.1.6).

``inspect`` has hidden state and is not learnable by either baseline
(:class:`NotLearnableError`). ``quick=True`` gives reduced start sets for tests.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from itertools import permutations, product

from learner.baselines.tabular import TabularWorld
from learner.baselines.variants import ActionSubset, BlocksMoves, GreenBoxWithoutFocus
from learner.errors import LearnerError, UsageError
from worlds.registry import get_world

#: Why the hidden-state world is out of reach of the propositional learners (5.8.5).
INSPECT_REASON = (
    "inspect is partially observable: with the lid closed the box contents are hidden, "
    "so no Markov propositional state exists for Q-learning or R-max (seed 5.8.5)"
)

FIGURE_5_1_NAMES = ("Dan", "Ann", "Bob", "Fay", "Cal", "Eve")


class NotLearnableError(LearnerError):
    """A world the value-based learners cannot learn (hidden state)."""


@dataclass(frozen=True)
class StartSet:
    """One training run's instance environment and start configurations.

    Attributes:
        label: What the part is, e.g. ``"6 tags of Figure 5.1, all 720 orders"``.
        build: Returns the start instances (built on demand: some sets are large).
    """

    label: str
    build: Callable[[], list[TabularWorld]]


def _name_tags(size: int) -> StartSet:
    cls = get_world("name_tags")
    names = FIGURE_5_1_NAMES[:size]
    return StartSet(
        f"{size} tags of Figure 5.1, all orders",
        lambda: [cls(list(order)) for order in permutations(names)],
    )


def _blocks(size: int, moves: bool) -> StartSet:
    cls = get_world("blocks")

    def build() -> list[TabularWorld]:
        starts = [s for s in cls.all_starts(size) if not s.is_goal(s.start())]
        return [BlocksMoves(s) for s in starts] if moves else list(starts)

    kind = "MOV.X.Y" if moves else "sticker moves"
    return StartSet(f"all {size}-block starts, {kind}", build)


def _green_box(size: int, colours: int, focus: bool) -> StartSet:
    cls = get_world("green_box")

    def build() -> list[TabularWorld]:
        starts = cls.all_starts(size, colours)
        return list(starts) if focus else [GreenBoxWithoutFocus(s) for s in starts]

    kind = "with" if focus else "without"
    return StartSet(f"all {size}-box {colours}-colour starts, {kind} FocusPos and U", build)


def _binary_add(bits: int) -> StartSet:
    cls = get_world("binary_add")
    numbers = ["".join(d) for d in product("01", repeat=bits)]
    return StartSet(
        f"all {len(numbers) ** 2} {bits}-bit problems, actions W0 W1 L R",
        lambda: [
            ActionSubset(cls(a, b, "compound"), ("W0", "W1", "L", "R"))
            for a, b in product(numbers, repeat=2)
        ],
    )


def _hanoi(boxes: int) -> StartSet:
    cls = get_world("hanoi")
    return StartSet(f"{boxes} boxes", lambda: [cls(boxes)])


def _two_rooms() -> StartSet:
    cls = get_world("two_rooms")
    return StartSet("Figure 1.1's rooms, all starts", lambda: list(cls.default().starts()))


def _keyed_rooms() -> StartSet:
    cls = get_world("keyed_rooms")
    return StartSet("the five-room environment of Figure 5.9", lambda: cls.training_examples()[:1])


#: world -> variant -> (full parts, quick parts); the first variant is the default.
_VARIANTS: dict[str, dict[str, Callable[[bool], list[StartSet]]]] = {
    "name_tags": {"figure-5.1": lambda quick: [_name_tags(4 if quick else 6)]},
    "blocks": {
        "sticker": lambda quick: [_blocks(n, False) for n in ((3, 4) if quick else (5, 6))],
        "mov": lambda quick: [_blocks(n, True) for n in ((3, 4) if quick else (5, 6))],
    },
    "green_box": {
        "without-focus": lambda quick: [_green_box(3 if quick else 5, 3, False)],
        "with-focus": lambda quick: [_green_box(3 if quick else 5, 3, True)],
    },
    "binary_add": {
        "4-bit": lambda quick: [_binary_add(2 if quick else 4)],
        "2-bit": lambda quick: [_binary_add(1 if quick else 2)],
    },
    "keyed_rooms": {"figure-5.9": lambda quick: [_keyed_rooms()]},
    "hanoi": {
        "3-6": lambda quick: [_hanoi(n) for n in ((3, 4) if quick else (3, 4, 5, 6))],
        **{str(n): (lambda quick, n=n: [_hanoi(n)]) for n in (3, 4, 5, 6)},
    },
    "two_rooms": {"figure-1.1": lambda quick: [_two_rooms()]},
}


def baseline_variants(world: str) -> tuple[str, ...]:
    """Return the baseline variants of ``world``, the default first.

    Raises:
        NotLearnableError: For ``inspect``.
        UsageError: For a world without a baseline protocol.
    """
    if world == "inspect":
        raise NotLearnableError(INSPECT_REASON)
    if world not in _VARIANTS:
        raise UsageError(
            f"no baseline protocol for world {world!r}; valid worlds: "
            f"{', '.join(_VARIANTS)} (inspect is not learnable by value-based methods)"
        )
    return tuple(_VARIANTS[world])


def start_sets(world: str, variant: str | None = None, quick: bool = False) -> list[StartSet]:
    """Return the parts of ``world``'s baseline ``variant`` (default: the first).

    Args:
        world: A registry name.
        variant: A baseline variant of :func:`baseline_variants`.
        quick: Reduced start sets (smaller sizes) for tests and ``--quick``.

    Raises:
        NotLearnableError: For ``inspect``.
        UsageError: For an unknown world or variant.
        UnknownWorldError: If the world is not registered (yet).
    """
    variants = baseline_variants(world)
    chosen = variants[0] if variant is None else variant
    if chosen not in variants:
        raise UsageError(
            f"unknown baseline variant {chosen!r} for {world}; valid: {', '.join(variants)}"
        )
    return _VARIANTS[world][chosen](quick)
