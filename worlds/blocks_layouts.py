"""Stacks of named blocks: layouts, their enumeration and their counts (seed 5.3).

A *layout* is the physical configuration of the blocks world: a set of stacks, each
stack a tuple of block names from the bottom up. Positions on the table do not count
(5.3), so a layout is kept in canonical form, its stacks sorted by bottom block name,
which is also the order in which the focus pointer's ``NEXT`` visits them (5.3.3).
"""

from __future__ import annotations

from collections.abc import Iterator
from math import comb, factorial

Stack = tuple[str, ...]
Layout = tuple[Stack, ...]

#: The name a move action uses for the table (``MOV.X.Table``), never a block name.
TABLE = "Table"


def canonical(stacks: tuple[Stack, ...] | list[Stack]) -> Layout:
    """Return ``stacks`` sorted by bottom block name, dropping empty stacks."""
    return tuple(sorted((s for s in stacks if s), key=lambda s: s[0]))


def locate(layout: Layout, block: str) -> tuple[int, int]:
    """Return ``(stack index, height index)`` of ``block`` (0 = bottom).

    Raises:
        KeyError: If no stack holds ``block``.
    """
    for index, stack in enumerate(layout):
        if block in stack:
            return index, stack.index(block)
    raise KeyError(block)


def support(layout: Layout, block: str) -> str:
    """Return the block under ``block``, or :data:`TABLE` for a bottom block."""
    index, height = locate(layout, block)
    return layout[index][height - 1] if height else TABLE


def move(layout: Layout, block: str, target: str) -> Layout:
    """Return the layout after moving the clear ``block`` onto ``target`` (or the table).

    The caller has checked that the move is legal.
    """
    stacks = [tuple(b for b in stack if b != block) for stack in layout]
    if target == TABLE:
        stacks.append((block,))
    else:
        index, _ = locate(layout, target)
        stacks[index] = (*stacks[index], block)
    return canonical(stacks)


def block_names(count: int) -> tuple[str, ...]:
    """Return ``count`` block names ``A, B, ..., Z, AA, AB, ...`` (spreadsheet style)."""
    names = []
    for number in range(1, count + 1):
        name = ""
        while number:
            number, digit = divmod(number - 1, 26)
            name = chr(65 + digit) + name
        names.append(name)
    return tuple(names)


def layouts(blocks: tuple[str, ...]) -> Iterator[Layout]:
    """Yield every layout of ``blocks`` exactly once (canonical form).

    Each block in turn either starts a new stack or goes into an existing stack at
    any height, which builds every set of non-empty sequences once.
    """

    def build(index: int, stacks: tuple[Stack, ...]) -> Iterator[Layout]:
        if index == len(blocks):
            yield canonical(stacks)
            return
        block = blocks[index]
        yield from build(index + 1, (*stacks, (block,)))
        for s, stack in enumerate(stacks):
            for height in range(len(stack) + 1):
                grown = (*stack[:height], block, *stack[height:])
                yield from build(index + 1, (*stacks[:s], grown, *stacks[s + 1 :]))

    yield from build(0, ())


def count_layouts(blocks: int) -> int:
    """Return the number of layouts of ``blocks`` named blocks (Table 5.7, column 2).

    A layout with ``k`` stacks orders the blocks (``n!`` ways), cuts the order into
    ``k`` non-empty runs (``C(n-1, k-1)`` ways) and forgets the order of the runs
    (``/ k!``): the sum over ``k`` of the Lah numbers ``L(n, k)``.
    """
    return sum(
        comb(blocks - 1, k - 1) * factorial(blocks) // factorial(k) for k in range(1, blocks + 1)
    )


def focus_path(stacks: Layout, source: str, target: str) -> tuple[str, ...]:
    """Return the focus actions that take the pointer from block ``source`` to ``target``.

    Within a stack ``UP`` or ``DOWN``; to another stack ``NEXT`` round to it, then
    ``UP`` from its bottom block.
    """
    index, height = locate(stacks, source)
    target_index, target_height = locate(stacks, target)
    if index == target_index:
        step = "UP" if target_height > height else "DOWN"
        return (step,) * abs(target_height - height)
    return ("NEXT",) * ((target_index - index) % len(stacks)) + ("UP",) * target_height
