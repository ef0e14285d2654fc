"""Deictic descriptor policies: a main policy and sub-policies, as JSON and tables.

A policy maps ``(sub-policy, descriptor)`` to an action. Sub-policy 0 is the main
policy; ``1..k`` are the sub-policies that the mental action ``xk`` switches to
(switching is not recursive) and ``q`` returns from. ``Q`` declares the task
complete. Entries are written in JSON, never pickled::

    {"world": "name_tags", "variant": "default", "source": "Table 5.4",
     "policies": {"main": {"D1": "R", "D2": "x1"}, "x1": {"D2": "G"}}}
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from learner.errors import PolicyFormatError
from learner.text_files import create_exclusive, parse_json, read_text
from worlds.base import World

MAIN = 0
QUIT = "Q"
RETURN = "q"
_SWITCH = re.compile(r"^x([1-9][0-9]*)$")


def switch_target(action: str) -> int | None:
    """Return ``k`` for the mental switch action ``xk``, else ``None``."""
    match = _SWITCH.match(action)
    return int(match.group(1)) if match else None


def is_policy_action(action: str) -> bool:
    """Whether ``action`` is one of the learner's mental actions ``xk``, ``q``, ``Q``."""
    return action in (QUIT, RETURN) or switch_target(action) is not None


def policy_column(index: int) -> str:
    """The JSON key of sub-policy ``index``: ``"main"`` or ``"xk"``."""
    return "main" if index == MAIN else f"x{index}"


@dataclass(frozen=True)
class Policy:
    """An immutable deictic policy.

    Attributes:
        world: Registry name of the world it is for.
        variant: The world's action-set variant.
        entries: ``(sub-policy index, descriptor number) -> action name``.
        source: Where the policy came from (a seed table, a learning run...).
    """

    world: str
    variant: str
    entries: Mapping[tuple[int, int], str] = field(default_factory=dict)
    source: str = ""

    def action(self, subpolicy: int, descriptor: int) -> str | None:
        """Return the entry for ``descriptor`` in ``subpolicy``, or ``None``."""
        return self.entries.get((subpolicy, descriptor))

    def with_entry(self, subpolicy: int, descriptor: int, action: str) -> Policy:
        """Return a copy with one entry added or replaced."""
        entries = dict(self.entries)
        entries[(subpolicy, descriptor)] = action
        return Policy(self.world, self.variant, entries, self.source)

    def with_source(self, source: str) -> Policy:
        """Return a copy whose :attr:`source` is ``source``."""
        return Policy(self.world, self.variant, dict(self.entries), source)

    def __len__(self) -> int:
        return len(self.entries)

    def __iter__(self) -> Iterator[tuple[tuple[int, int], str]]:
        return iter(sorted(self.entries.items()))

    @property
    def subpolicies(self) -> int:
        """The number of sub-policies used (besides the main policy)."""
        used = {m for m, _ in self.entries} | {
            k for a in self.entries.values() if (k := switch_target(a)) is not None
        }
        return max(used, default=MAIN)

    # ------------------------------------------------------------------- JSON
    def to_json(self) -> dict[str, Any]:
        """Return the JSON document of the module docstring."""
        policies: dict[str, dict[str, str]] = {}
        for index in range(self.subpolicies + 1):
            policies[policy_column(index)] = {
                f"D{d}": a for (m, d), a in sorted(self.entries.items()) if m == index
            }
        return {
            "world": self.world,
            "variant": self.variant,
            "source": self.source,
            "policies": policies,
        }

    @classmethod
    def from_json(cls, document: Any, world: World[Any] | None = None) -> Policy:
        """Parse a policy document, checking it against ``world`` when given.

        Raises:
            PolicyFormatError: On a malformed document, an unknown descriptor or
                action, or a policy for another world; the message names the value.
        """
        if not isinstance(document, dict):
            raise PolicyFormatError("policy JSON must be an object")
        for key in ("world", "policies"):
            if key not in document:
                raise PolicyFormatError(f"policy JSON is missing the key {key!r}")
        name, policies = document["world"], document["policies"]
        variant = document.get("variant", "default")
        if not isinstance(policies, dict):
            raise PolicyFormatError("policy key 'policies' must be an object")
        entries: dict[tuple[int, int], str] = {}
        for column, table in policies.items():
            index = MAIN if column == "main" else switch_target(column)
            if index is None:
                raise PolicyFormatError(
                    f"unknown sub-policy {column!r}; valid: 'main', 'x1', 'x2', ..."
                )
            if not isinstance(table, dict):
                raise PolicyFormatError(f"sub-policy {column!r} must be an object")
            for label, action in table.items():
                if not (isinstance(label, str) and re.fullmatch(r"D[1-9][0-9]*", label)):
                    raise PolicyFormatError(f"bad descriptor {label!r}; expected D1, D2, ...")
                if not isinstance(action, str):
                    raise PolicyFormatError(f"action for {label} must be a string")
                entries[(index, int(label[1:]))] = action
        _check_columns(entries, len(policies))
        policy = cls(str(name), str(variant), entries, str(document.get("source", "")))
        if world is not None:
            policy.check(world)
        return policy

    def check(self, world: World[Any]) -> None:
        """Check that every descriptor and action exists in ``world``.

        Raises:
            PolicyFormatError: Naming the first bad value and the valid choices.
        """
        if self.world != world.name:
            raise PolicyFormatError(f"policy is for world {self.world!r}, not {world.name!r}")
        if self.variant != world.variant:
            raise PolicyFormatError(
                f"policy is for variant {self.variant!r} of {world.name}, not "
                f"{world.variant!r}; valid variants: {', '.join(type(world).variants)}"
            )
        valid = [a.name for a in world.actions]
        size = len(world.descriptor_table)
        for (_, descriptor), action in self.entries.items():
            if not 1 <= descriptor <= size:
                raise PolicyFormatError(
                    f"descriptor D{descriptor} does not exist; valid: D1 to D{size}"
                )
            if action not in valid and not is_policy_action(action):
                raise PolicyFormatError(
                    f"unknown action {action!r}; valid: {', '.join(valid)}, x1..xk, q, Q"
                )

    def save(self, path: Path) -> None:
        """Write the policy as JSON atomically (temporary file, then rename)."""
        write_atomically(path, json.dumps(self.to_json(), indent=2) + "\n")

    @classmethod
    def load(cls, path: Path, world: World[Any] | None = None) -> Policy:
        """Read a policy written by :meth:`save` (:mod:`learner.text_files`'s limits).

        Raises:
            PolicyFormatError: If the file cannot be read, is not UTF-8 JSON, or is
                malformed.
        """
        text = read_text(path, "policy file", PolicyFormatError)
        document = parse_json(text, f"policy file {str(path)!r}", PolicyFormatError)
        return cls.from_json(document, world)

    # ------------------------------------------------------------------ table
    def format_table(self, world: World[Any]) -> str:
        """Return the policy as a markdown table in the seed's layout.

        One row per descriptor ``D1..Dn`` with its feature values (blank for don't
        care) and one action column per policy: ``Main policy``, then ``Sub-policy``
        (or ``Sub1``, ``Sub2``... when there are several).
        """
        table = world.descriptor_table
        count = self.subpolicies
        names = ["Main policy"] + (
            ["Sub-policy"] if count == 1 else [f"Sub{k}" for k in range(1, count + 1)]
        )
        header = ["Deictic descriptor", *table.features, *names]
        lines = [_row(header), _row(["---"] * len(header))]
        for number, cells in enumerate(table.rows, start=1):
            actions = [self.action(m, number) or "" for m in range(count + 1)]
            values = ["" if cell is None else str(cell) for cell in cells]
            lines.append(_row([f"D{number}", *values, *actions]))
        return "\n".join(lines) + "\n"


def _check_columns(entries: Mapping[tuple[int, int], str], columns: int) -> None:
    """Check that the sub-policy columns are ``x1..xK`` without gaps and that every
    switch ``xk`` names one of them (so a policy's size is bounded by its file's).

    Raises:
        PolicyFormatError: Naming the missing column or the bad switch target.
    """
    last = columns - 1
    used = {index for index, _ in entries}
    if used and max(used) > last:
        raise PolicyFormatError(
            f"sub-policy {policy_column(max(used))!r} needs the columns x1 to "
            f"{policy_column(max(used))}; the policy has {columns} columns"
        )
    for action in entries.values():
        target = switch_target(action)
        if target is not None and target > last:
            valid = ", ".join(policy_column(k) for k in range(1, last + 1)) or "none"
            raise PolicyFormatError(
                f"switch {action!r} names no sub-policy of the policy; valid targets: {valid}"
            )


def format_descriptor_table(world: World[Any]) -> str:
    """Return a world's descriptor table as markdown (blank = don't care)."""
    table = world.descriptor_table
    header = ["Deictic descriptor", *table.features]
    lines = [_row(header), _row(["---"] * len(header))]
    for number, cells in enumerate(table.rows, start=1):
        lines.append(_row([f"D{number}", *("" if c is None else str(c) for c in cells)]))
    return "\n".join(lines) + "\n"


def _row(cells: list[str]) -> str:
    return "| " + " | ".join(cells) + " |"


def write_atomically(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file and a rename.

    A crash or an error leaves any earlier file at ``path`` intact; the file gets
    the permissions the umask gives.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = create_exclusive(path.parent, path.name)
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            stream.write(text)
        os.replace(temporary, path)
    except BaseException:
        temporary.unlink(missing_ok=True)
        raise
