"""Manufacturing world: inspect box contents (seed section 5.8).

``N`` lidded boxes arrive on an incoming conveyor belt; the first stands at the
inspection position (incoming position 0), the others queue behind it (positions 1,
2...). Each box's contents are ``ok`` or ``nok`` and can be seen only through its open
lid. The robot opens (``O``) and closes (``C``) the lid of the box at the inspection
position, moves that box, closed, onto position 0 of the outgoing Ok or NotOk belt
(``MOV_OK``, ``MOV_NOK``) and presses a button (``NEXT``) that moves the outgoing belts
(the box at an outgoing position 0 goes down the line) and brings the next box to the
empty inspection position. The task is complete when every box is on the belt that
matches its contents and the belts have moved on (no box at the inspection position or
at an outgoing position 0); a box put on the wrong belt can never be taken back.

Outgoing positions count boxes down the line: the most recently sent-on box is at
position 1, the one before it at 2, and so on (the belt carries them away packed).

Instance JSON: ``{"contents": ["ok", "nok", ...]}`` (the boxes' hidden contents in
arrival order, the first at the inspection position), optionally with ``"names"``:
distinct box names (default ``"1".."N"``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any, Self

import numpy as np

from worlds.base import Action, DescriptorTable, World, as_names, check_size, require
from worlds.errors import InvalidInstanceError
from worlds.registry import register

CONTENTS = ("ok", "nok")
UNKNOWN = "unknown"

_ACTIONS = tuple(Action(name, "physical") for name in ("O", "C", "MOV_OK", "MOV_NOK", "NEXT"))
# Boxes never leave an outgoing belt and belts never run backwards in the task, so
# undoing MOV_x and NEXT needs these (section 6.4).
_REVERSAL_ACTIONS = tuple(
    Action(name, "physical") for name in ("RETURN_OK", "RETURN_NOK", "REWIND_OK", "REWIND_NOK")
)
_BELT_OF = {"MOV_OK": "ok", "MOV_NOK": "nok", "RETURN_OK": "ok", "RETURN_NOK": "nok"}
_REWOUND = {"REWIND_OK": "ok", "REWIND_NOK": "nok"}
_INVERSE = {
    "O": "C",
    "C": "O",
    "MOV_OK": "RETURN_OK",
    "MOV_NOK": "RETURN_NOK",
    "RETURN_OK": "MOV_OK",
    "RETURN_NOK": "MOV_NOK",
    "REWIND_OK": "NEXT",
    "REWIND_NOK": "NEXT",
}

_TABLE = DescriptorTable(
    features=("InEmpty", "OutBox", "BoxOpen", "ContentOk"),
    rows=(
        (False, False, False, UNKNOWN),
        (False, False, True, "nok"),
        (False, False, True, "ok"),
        (True, True, False, UNKNOWN),
        (True, False, False, UNKNOWN),
    ),
)


@dataclass(frozen=True, slots=True)
class InspectConfig:
    """A conveyor configuration, hidden contents included (the X-ray camera's view).

    Attributes:
        inspection: The box at the inspection position, or ``None``.
        lid_open: Whether that box's lid is open (every other box is closed).
        queue: The boxes waiting on the incoming belt, position 1 first.
        ok_belt: The Ok belt: the box at position 0 (or ``None``), then the boxes at
            positions 1, 2, ... down the line.
        nok_belt: The NotOk belt, same format.
        ok_boxes: The boxes whose contents are ``ok`` (the others are ``nok``).
    """

    inspection: str | None
    lid_open: bool
    queue: tuple[str, ...]
    ok_belt: tuple[str | None, ...]
    nok_belt: tuple[str | None, ...]
    ok_boxes: frozenset[str]

    def belt(self, which: str) -> tuple[str | None, ...]:
        """The ``"ok"`` or ``"nok"`` outgoing belt."""
        return self.ok_belt if which == "ok" else self.nok_belt

    def with_belt(self, which: str, belt: tuple[str | None, ...], **changes: Any) -> InspectConfig:
        """A copy with the ``which`` belt replaced (and other fields changed)."""
        return replace(self, **{f"{which}_belt": belt}, **changes)


@register
class Inspect(World[InspectConfig]):
    """An instance of the manufacturing world: the boxes and their hidden contents."""

    name = "inspect"
    title = "inspect box contents"
    section = "5.8"
    size_name = "boxes"
    size_limits = (1, 100)
    parameters = (
        "contents: each box's contents, ok or nok, in arrival order (1 or more boxes)",
        "names: distinct box names (default 1..N)",
    )

    def __init__(
        self,
        contents: tuple[str, ...] | list[str],
        names: tuple[str, ...] | list[str] | None = None,
        variant: str | None = None,
    ) -> None:
        super().__init__(variant)
        contents = tuple(contents)
        if not contents or any(c not in CONTENTS for c in contents):
            raise InvalidInstanceError(
                f"contents must be a non-empty list of 'ok'/'nok', got {list(contents)}"
            )
        names = tuple(str(i) for i in range(1, len(contents) + 1)) if names is None else names
        self.names = as_names(list(names), "names")
        if len(self.names) != len(contents):
            raise InvalidInstanceError(
                f"names must name the {len(contents)} boxes, got {list(self.names)}"
            )
        self.contents = contents

    # ----------------------------------------------------------------- actions
    @property
    def actions(self) -> tuple[Action, ...]:
        """``O``, ``C``, ``MOV_OK``, ``MOV_NOK``, ``NEXT``, physical, cost 1 (5.8.1)."""
        return _ACTIONS

    @property
    def reversal_actions(self) -> tuple[Action, ...]:
        """``RETURN_OK``/``RETURN_NOK`` (take the box at that belt's position 0 back to
        the empty inspection position) and ``REWIND_OK``/``REWIND_NOK`` (run that belt
        and the incoming belt one step backwards)."""
        return _REVERSAL_ACTIONS

    def start(self) -> InspectConfig:
        """The first box, closed, at the inspection position; outgoing belts empty."""
        return InspectConfig(
            inspection=self.names[0],
            lid_open=False,
            queue=self.names[1:],
            ok_belt=(None,),
            nok_belt=(None,),
            ok_boxes=frozenset(
                n for n, c in zip(self.names, self.contents, strict=True) if c == "ok"
            ),
        )

    def step(self, config: InspectConfig, action: str) -> InspectConfig:
        """Apply one action; an illegal one returns ``config`` unchanged.

        ``O``/``C`` need a closed/open box at the inspection position, ``MOV_x`` a
        closed one; ``NEXT`` moves each outgoing position-0 box down the line and, if
        the inspection position is empty, brings the next box there (a box at the
        inspection position holds the incoming belt).
        """
        box, closed = config.inspection, not config.lid_open
        if action in ("O", "C"):
            if box is None or closed != (action == "O"):
                return config
            return replace(config, lid_open=action == "O")
        if action in ("MOV_OK", "MOV_NOK"):
            if box is None or not closed:
                return config
            which = _BELT_OF[action]
            return config.with_belt(which, (box, *config.belt(which)[1:]), inspection=None)
        if action in ("RETURN_OK", "RETURN_NOK"):
            which = _BELT_OF[action]
            belt = config.belt(which)
            if box is not None or belt[0] is None:
                return config
            return config.with_belt(which, (None, *belt[1:]), inspection=belt[0])
        if action == "NEXT":
            return _next(config)
        if action in _REWOUND:
            return _rewind(config, _REWOUND[action])
        self.action(action)  # raises UnknownActionError
        return config

    def is_goal(self, config: InspectConfig) -> bool:
        """No box left to inspect, both outgoing position 0s empty, every box on the
        belt of its contents."""
        nok_boxes = set(self.names) - config.ok_boxes
        return (
            config.ok_belt[0] is None
            and config.nok_belt[0] is None
            and set(config.ok_belt[1:]) == config.ok_boxes
            and set(config.nok_belt[1:]) == nok_boxes
        )

    def undo(self, before: InspectConfig, action: str, after: InspectConfig) -> tuple[str, ...]:
        """``O``/``C`` undo each other, ``MOV_x``/``RETURN_x`` too; ``NEXT`` is undone by
        rewinding the belt whose box it sent on, ``REWIND_x`` by ``NEXT``."""
        if before == after:
            return ()
        if action == "NEXT":
            return ("REWIND_OK",) if before.ok_belt[0] is not None else ("REWIND_NOK",)
        return (_INVERSE[action],)

    # ------------------------------------------------------------ perception
    @property
    def descriptor_table(self) -> DescriptorTable:
        """Table 5.34's five descriptors."""
        return _TABLE

    def features(self, config: InspectConfig) -> tuple[Any, ...]:
        """InEmpty, OutBox, BoxOpen, ContentOk (5.8.3), from the robot's cameras.

        * ``InEmpty``: no box is seen at the inspection position.
        * ``OutBox``: a box is seen at position 0 of either outgoing belt.
        * ``BoxOpen``: the box at the inspection position has its lid open.
        * ``ContentOk``: what is seen inside that box through its open lid (``"ok"`` or
          ``"nok"``); ``"unknown"`` whenever no open box is there. The contents of a
          closed box are never read (see :func:`_seen_contents`).
        """
        box_open = config.inspection is not None and config.lid_open
        return inspect_features(
            config.inspection is not None,
            config.ok_belt[0] is not None or config.nok_belt[0] is not None,
            box_open,
            _seen_contents(config) if box_open else None,
        )

    def propositional(self, config: InspectConfig) -> tuple[tuple[str, Any], ...]:
        """Box<i>Loc, Box<i>Lid, Box<i>Content for every box (5.8.2).

        ``Loc`` is ``(belt, position)`` with belt ``inbelt``, ``okbelt`` or ``nokbelt``.
        """
        location: dict[str, tuple[str, int]] = {}
        if config.inspection is not None:
            location[config.inspection] = ("inbelt", 0)
        for position, box in enumerate(config.queue, start=1):
            location[box] = ("inbelt", position)
        for belt, boxes in (("okbelt", config.ok_belt), ("nokbelt", config.nok_belt)):
            for position, box in enumerate(boxes):
                if box is not None:
                    location[box] = (belt, position)
        features: list[tuple[str, Any]] = []
        for box in self.names:
            is_open = box == config.inspection and config.lid_open
            features += [
                (f"Box{box}Loc", location[box]),
                (f"Box{box}Lid", "open" if is_open else "closed"),
                (f"Box{box}Content", "ok" if box in config.ok_boxes else "nok"),
            ]
        return tuple(features)

    # ---------------------------------------------------------- the domain
    @classmethod
    def training_examples(cls, variant: str | None = None) -> list[Self]:
        """One ``ok`` box, one ``nok`` box, then an ``ok`` and a ``nok`` box (5.8.4)."""
        return [cls(contents, variant=variant) for contents in (["ok"], ["nok"], ["ok", "nok"])]

    @classmethod
    def random(cls, rng: np.random.Generator, size: int, variant: str | None = None) -> Self:
        """``size`` boxes, each ``ok`` or ``nok`` with probability 1/2."""
        check_size(cls, size)
        return cls([CONTENTS[int(k)] for k in rng.integers(0, 2, size=size)], variant=variant)

    def size(self) -> int:
        """The size parameter: the number of boxes on the belt."""
        return len(self.contents)

    def to_json(self) -> dict[str, Any]:
        """``{"contents": [...], "names": [...]}``."""
        return {"contents": list(self.contents), "names": list(self.names)}

    @classmethod
    def from_json(cls, document: dict[str, Any], variant: str | None = None) -> Self:
        """Inverse of :meth:`to_json`; ``names`` may be left out."""
        contents = require(document, "contents", list)
        names = require(document, "names", list) if "names" in document else None
        return cls(contents, names, variant)

    def relabelled(self, rng: np.random.Generator) -> tuple[Self, Callable[[Any], Any]]:
        """Other box names (random, distinct)."""
        picks = rng.choice(10 * len(self.names), size=len(self.names), replace=False)
        rename = dict(zip(self.names, (f"b{int(k)}" for k in picks), strict=True))

        def mapping(config: InspectConfig) -> InspectConfig:
            def belt(boxes: tuple[str | None, ...]) -> tuple[str | None, ...]:
                return tuple(None if b is None else rename[b] for b in boxes)

            return InspectConfig(
                inspection=None if config.inspection is None else rename[config.inspection],
                lid_open=config.lid_open,
                queue=tuple(rename[b] for b in config.queue),
                ok_belt=belt(config.ok_belt),
                nok_belt=belt(config.nok_belt),
                ok_boxes=frozenset(rename[b] for b in config.ok_boxes),
            )

        other = type(self)(self.contents, [rename[n] for n in self.names], self.variant)
        return other, mapping

    # ---------------------------------------------------------------- counts
    @classmethod
    def count(cls, size: int = 2, **options: Any) -> dict[str, int]:
        """Configurations of ``size`` boxes.

        Returns:
            ``initial``: the ``2**N`` content assignments; ``configurations``: those
            reachable with the five task actions from every start,
            ``2**N * (5 * 2**N - 4)``; ``complete``: one goal per assignment.

        Per assignment, with ``k`` boxes already sent on to either belt (``2**k``
        ways): box ``k + 1`` at the inspection position, open or closed
        (``k < N``); or box ``k`` at an outgoing position 0 (``k >= 1``); or all
        ``N`` sent on.
        """
        n = check_size(cls, size)
        per_assignment = 2 * (2**n - 1) + (2 ** (n + 1) - 2) + 2**n
        return {"initial": 2**n, "configurations": 2**n * per_assignment, "complete": 2**n}


def inspect_features(
    box_at_inspection: bool, box_at_outgoing: bool, lid_seen_open: bool, contents_seen: str | None
) -> tuple[bool, bool, bool, str]:
    """InEmpty, OutBox, BoxOpen, ContentOk from what the cameras see (5.8.3).

    Args:
        box_at_inspection: A box is seen at the inspection position.
        box_at_outgoing: A box is seen at position 0 of either outgoing belt.
        lid_seen_open: The lid of the box at the inspection position is seen open.
        contents_seen: The contents seen through that open lid (``"ok"``/``"nok"``), or
            ``None`` when none are seen.

    Returns:
        The four feature values; ``ContentOk`` is ``"unknown"`` unless an open box's
        contents are seen.
    """
    box_open = box_at_inspection and lid_seen_open
    seen = contents_seen if box_open and contents_seen is not None else UNKNOWN
    return (not box_at_inspection, box_at_outgoing, box_open, seen)


def _seen_contents(config: InspectConfig) -> str:
    """The contents seen through the open lid of the box at the inspection position.

    Only called while that lid is open: this is the one place contents are read.
    """
    return "ok" if config.inspection in config.ok_boxes else "nok"


def _next(config: InspectConfig) -> InspectConfig:
    """Move the outgoing belts on and, if the inspection position is empty, bring the
    next box there."""
    ok_belt, nok_belt = _moved_on(config.ok_belt), _moved_on(config.nok_belt)
    inspection, queue = config.inspection, config.queue
    if inspection is None and queue:
        inspection, queue = queue[0], queue[1:]
    after = replace(config, inspection=inspection, queue=queue, ok_belt=ok_belt, nok_belt=nok_belt)
    return config if after == config else after


def _moved_on(belt: tuple[str | None, ...]) -> tuple[str | None, ...]:
    return belt if belt[0] is None else (None, *belt)


def _rewind(config: InspectConfig, which: str) -> InspectConfig:
    """Undo a ``NEXT`` that sent the ``which`` belt's position-0 box down the line.

    Legal when both outgoing position 0s are empty, that belt has a box at position 1,
    and the inspection position is empty or holds a closed box (which goes back to the
    head of the queue).
    """
    belt = config.belt(which)
    outgoing_busy = config.ok_belt[0] is not None or config.nok_belt[0] is not None
    if outgoing_busy or len(belt) < 2 or config.lid_open:
        return config
    queue = config.queue if config.inspection is None else (config.inspection, *config.queue)
    return config.with_belt(which, belt[1:], inspection=None, queue=queue)
