"""The robot's record of which box is where in the inspection cell.

The boxes carry no tag the robot reads, and the head camera sees only the belts' near
ends (the inspection position and each outgoing position 0). Which box stands where is
therefore a record, like a warehouse's books: it starts from the instance's manifest
(the boxes in arrival order) and changes only when the camera sees a place fill or
empty after an action (:func:`track`). A change the action should have made but the
camera did not see is not recorded, so the perceived configuration then differs from
the prediction and the run stops.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

BELTS = ("ok", "nok")
"""The outgoing belts."""


@dataclass(frozen=True)
class Places:
    """Which of the seen places hold a box.

    Attributes:
        inspection: A box is seen at the inspection position.
        ok: A box is seen at the Ok belt's position 0.
        nok: A box is seen at the NotOk belt's position 0.
    """

    inspection: bool
    ok: bool
    nok: bool

    def zero(self, belt: str) -> bool:
        """Whether a box is seen at ``belt``'s position 0."""
        return self.ok if belt == "ok" else self.nok


@dataclass(frozen=True)
class Record:
    """Which box is where, by name.

    Attributes:
        inspection: The box at the inspection position, or ``None``.
        queue: The boxes waiting on the incoming belt, nearest first.
        zero: The box at each outgoing belt's position 0 (``None`` for none), by belt.
        line: The boxes down each outgoing belt, position 1 first, by belt.
    """

    inspection: str | None
    queue: tuple[str, ...]
    zero: tuple[tuple[str, str | None], ...]
    line: tuple[tuple[str, tuple[str, ...]], ...]

    @classmethod
    def manifest(cls, names: tuple[str, ...]) -> Record:
        """The record of the start: the first box at the inspection position, the others
        queued, the outgoing belts empty."""
        return cls(
            names[0], names[1:], tuple((b, None) for b in BELTS), tuple((b, ()) for b in BELTS)
        )

    def at_zero(self, belt: str) -> str | None:
        """The box at ``belt``'s position 0, or ``None``."""
        return dict(self.zero)[belt]

    def down_line(self, belt: str) -> tuple[str, ...]:
        """The boxes down ``belt``, position 1 first."""
        return dict(self.line)[belt]

    def belt(self, belt: str) -> tuple[str | None, ...]:
        """``belt`` in the world's format: position 0 (or ``None``), then down the line."""
        return (self.at_zero(belt), *self.down_line(belt))

    def with_belt(self, belt: str, zero: str | None, line: tuple[str, ...] | None = None) -> Record:
        """A copy with ``belt``'s position 0 (and, if given, its line) replaced."""
        zeros = {**dict(self.zero), belt: zero}
        lines = dict(self.line) if line is None else {**dict(self.line), belt: line}
        return replace(self, zero=tuple(zeros.items()), line=tuple(lines.items()))


def track(record: Record, action: str, before: Places, after: Places) -> Record:
    """The record after ``action``, from the places the camera saw fill or empty.

    * ``MOV_x``: the inspection position emptied and ``x``'s position 0 filled: the
      inspection box went there.
    * ``RETURN_x``: the reverse.
    * ``NEXT``: each outgoing position 0 that emptied sent its box down the line; an
      inspection position that filled took the first queued box.
    * ``REWIND_x``: ``x``'s position 0 that filled took the box from position 1; an
      inspection position that emptied sent its box back to the head of the queue.

    Args:
        record: The record before the action.
        action: The action performed.
        before: The places seen before it.
        after: The places seen after it.
    """
    emptied = before.inspection and not after.inspection
    filled = after.inspection and not before.inspection
    if action in ("MOV_OK", "MOV_NOK"):
        belt = action.removeprefix("MOV_").lower()
        if emptied and after.zero(belt) and not before.zero(belt):
            record = replace(record.with_belt(belt, record.inspection), inspection=None)
        return record
    if action in ("RETURN_OK", "RETURN_NOK"):
        belt = action.removeprefix("RETURN_").lower()
        if filled and before.zero(belt) and not after.zero(belt):
            record = replace(record.with_belt(belt, None), inspection=record.at_zero(belt))
        return record
    if action == "NEXT":
        for belt in BELTS:
            if before.zero(belt) and not after.zero(belt):
                line = (record.at_zero(belt), *record.down_line(belt))
                record = record.with_belt(belt, None, line)
        if filled and record.queue:
            record = replace(record, inspection=record.queue[0], queue=record.queue[1:])
        return record
    if action in ("REWIND_OK", "REWIND_NOK"):
        belt = action.removeprefix("REWIND_").lower()
        line = record.down_line(belt)
        if after.zero(belt) and not before.zero(belt) and line:
            record = record.with_belt(belt, line[0], line[1:])
        if emptied:
            record = replace(record, inspection=None, queue=(record.inspection, *record.queue))
        return record
    return record
