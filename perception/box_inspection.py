"""What the head camera sees of the inspection cell, from the object detector's objects.

The detector (:mod:`perception.objects`) names each object by its printed colour:
boxes (``box``), lids (``lid``) and contents (``ok``, ``nok``). :func:`read_cell`
places them: a box is *at* a place when its centre lies within
:attr:`CellLook.match_radius` of it; the lid of the box at the inspection position is
*open* when its top stands :attr:`CellLook.open_rise` above a closed lid's top
(:attr:`CellLook.closed_top`: a closed lid lies flat on its box), or when no lid is seen
over the box at all (a lid opened to about 0.65 rad stands edge-on to the head camera; a
closed one lies flat, face up, and is always seen); contents are *seen*
when a contents object lies inside that box's footprint, which only an open lid
allows. The features come from the world's own feature function,
:func:`worlds.box_inspection.inspect_features`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from perception.objects import SeenObject
from worlds.box_inspection import CONTENTS, inspect_features


@dataclass(frozen=True)
class CellLook:
    """Where the cell's places are and how its objects look.

    Attributes:
        inspection: ``(x, y)`` of the inspection position, levelled base frame, metres.
        outgoing: ``(x, y)`` of each outgoing belt's position 0, metres.
        closed_top: Height of a closed lid's top, metres.
        match_radius: Largest distance of a box's centre from a place it is at, metres.
        open_rise: Least height of an open lid's top above its box's top, metres.
    """

    inspection: tuple[float, float]
    outgoing: tuple[tuple[float, float], ...]
    closed_top: float
    match_radius: float = 0.03
    open_rise: float = 0.04


@dataclass(frozen=True)
class CellView:
    """The cell as seen: the four feature inputs.

    Attributes:
        box_at_inspection: A box is seen at the inspection position.
        box_at_outgoing: A box is seen at some outgoing position 0.
        lid_open: The inspection box's lid is seen open.
        contents: The contents seen inside the inspection box, or ``None``.
        inspection_box: The box seen at the inspection position, or ``None``.
        lid: That box's lid as seen (the highest lid over it), or ``None``.
        outgoing_boxes: The box seen at each outgoing position 0 (in
            :attr:`CellLook.outgoing`'s order), or ``None`` where none is seen.
        outgoing_lids: The lid seen over each of those boxes (the highest), or ``None``.
    """

    box_at_inspection: bool
    box_at_outgoing: bool
    lid_open: bool
    contents: str | None
    inspection_box: SeenObject | None
    lid: SeenObject | None
    outgoing_boxes: tuple[SeenObject | None, ...] = ()
    outgoing_lids: tuple[SeenObject | None, ...] = ()

    @property
    def lid_top(self) -> float | None:
        """Height of the top of the inspection box's lid, metres, or ``None``."""
        return None if self.lid is None else self.lid.top

    @property
    def features(self) -> tuple[bool, bool, bool, str]:
        """InEmpty, OutBox, BoxOpen, ContentOk by the world's feature function."""
        return inspect_features(
            self.box_at_inspection, self.box_at_outgoing, self.lid_open, self.contents
        )


def _near(item: SeenObject, place: Sequence[float], radius: float) -> bool:
    return bool(np.linalg.norm(item.position[:2] - np.asarray(place, dtype=float)) <= radius)


def read_cell(objects: Sequence[SeenObject], look: CellLook) -> CellView:
    """Place the detector's objects in the cell (see module doc)."""
    boxes = [item for item in objects if item.name == "box"]
    at_inspection = [b for b in boxes if _near(b, look.inspection, look.match_radius)]
    box = at_inspection[0] if at_inspection else None
    outgoing = tuple(
        next((b for b in boxes if _near(b, place, look.match_radius)), None)
        for place in look.outgoing
    )
    lid, contents = _lid_over(objects, box), None
    if box is not None:
        inside = [
            item.name for item in objects if item.name in CONTENTS and box.covers(item.position)
        ]
        contents = inside[0] if len(inside) == 1 else None
    lid_open = box is not None and (lid is None or lid.top >= look.closed_top + look.open_rise)
    at_outgoing = any(b is not None for b in outgoing)
    lids = tuple(_lid_over(objects, seen) for seen in outgoing)
    return CellView(box is not None, at_outgoing, lid_open, contents, box, lid, outgoing, lids)


def _lid_over(objects: Sequence[SeenObject], box: SeenObject | None) -> SeenObject | None:
    """The highest lid seen over ``box``, or ``None`` (also when there is no box)."""
    if box is None:
        return None
    lids = [item for item in objects if item.name == "lid" and box.covers(item.position)]
    return max(lids, key=lambda item: item.top) if lids else None
