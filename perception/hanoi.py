"""What the robot senses in the warehouse of the hanoi world.

* **The faced stack** (head camera, :class:`perception.objects.ObjectDetector` on the
  faced pallet's deck): the boxes grouped into one stack by height and footprint overlap
  (:func:`perception.objects.build_stacks`), each box's size read from its measured
  height, the rise of its top above the top below it (the boxes are cubes; the tops are
  measured to a fraction of a millimetre, the footprints a few millimetres wide), taken
  as the nearest of the warehouse's box edges within :data:`EDGE_TOLERANCE`
  (:func:`size_rank`). The printed colours only separate touching boxes; they are never
  read as sizes.
* **The loads** (one load cell in each pallet's deck): how many boxes stand on each
  pallet, the load over one box's weight (every box has the same mass).
* **The held box** (the left hand's RFID reader): the edge on the tag of the box in the
  hand, in millimetres, or ``None``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from itertools import pairwise

import mujoco
import numpy as np

from perception.errors import FeatureNotSeenError
from perception.objects import ObjectDetector, SeenObject, build_stacks
from perception.rfid import RfidReader

EDGE_TOLERANCE = 0.003
"""Largest difference between a box's measured edge and the box edge it is read as,
metres (the edges differ by 7 mm)."""


def measured_edges(stack: Sequence[SeenObject], deck_top: float) -> list[float]:
    """The edges of the cubes of a stack seen bottom first: how far each box's top rises
    above the top below it (the deck's for the bottom box), metres."""
    tops = [deck_top, *(item.top for item in stack)]
    return [float(high - low) for low, high in pairwise(tops)]


def size_rank(edge: float, edges: Sequence[float]) -> int:
    """Return the size rank (0: smallest) of a cube whose edge measures ``edge`` metres.

    Args:
        edge: The measured edge, metres.
        edges: The warehouse's box edges, smallest first, metres.

    Raises:
        FeatureNotSeenError: If ``edge`` is not within :data:`EDGE_TOLERANCE` of a box edge.
    """
    rank = int(np.argmin([abs(edge - e) for e in edges]))
    if abs(edge - edges[rank]) > EDGE_TOLERANCE:
        raise FeatureNotSeenError(
            f"a box measures {1000 * edge:.1f} mm high, no box edge "
            f"({', '.join(f'{1000 * e:.0f}' for e in edges)} mm) within "
            f"{1000 * EDGE_TOLERANCE:.0f} mm"
        )
    return rank


def faced_stack(
    objects: Sequence[SeenObject], deck_top: float, edges: Sequence[float], holding: bool
) -> tuple[tuple[SeenObject, ...], tuple[int, ...]]:
    """Return the boxes of the one stack on a deck and their size ranks, bottom first.

    Args:
        objects: The boxes the camera sees over the deck.
        deck_top: Height of the deck, metres.
        edges: The warehouse's box edges, smallest first, metres.
        holding: Whether the hand holds a box: one box standing on nothing (the held
            box, hanging in view above the deck's edge) is then left out.

    Raises:
        FeatureNotSeenError: If the boxes do not form one stack on the deck (beside the
            held box), or a box's size is not one of the warehouse's.
    """
    stacks = build_stacks(objects, deck_top)
    if len(stacks.loose) > holding or len(stacks.stacks) > 1:
        raise FeatureNotSeenError(
            f"the faced pallet holds stacks {stacks.names()} and loose boxes "
            f"{[item.name for item in stacks.loose]}, not one stack"
        )
    stack = stacks.stacks[0] if stacks.stacks else ()
    return stack, tuple(size_rank(edge, edges) for edge in measured_edges(stack, deck_top))


@dataclass(frozen=True)
class WarehouseSighting:
    """One reading of the warehouse's sensors.

    Attributes:
        stack: The faced stack's boxes, bottom first (in camera sighting).
        ranks: Their size ranks (0: smallest), bottom first.
        loads: Boxes weighed on each pallet, Source first.
        held: The edge on the tag in the hand, millimetres, or ``None``.
    """

    stack: tuple[SeenObject, ...]
    ranks: tuple[int, ...]
    loads: tuple[int, ...]
    held: int | None


class WarehousePerception:
    """The robot's sensors in the warehouse.

    Args:
        model: The compiled model.
        detector: The head camera's detector over the faced pallet's deck.
        hand_reader: The left hand's reader of the box tags (values ``box<i>:<mm>``).
        load_cells: Names of the pallets' load cell (touch) sensors, Source first.
        box_weight: Weight of one box, newtons.
        deck_top: Height of the decks, metres.
        edges: The box edges, smallest first, metres.

    Raises:
        ValueError: If ``box_weight`` is not positive or ``edges`` do not increase.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        detector: ObjectDetector,
        hand_reader: RfidReader,
        load_cells: Sequence[str],
        box_weight: float,
        deck_top: float,
        edges: Sequence[float],
    ) -> None:
        if box_weight <= 0:
            raise ValueError(f"box_weight must be positive, got {box_weight}")
        if any(b - a <= 2 * EDGE_TOLERANCE for a, b in pairwise(edges)):
            raise ValueError(f"box edges must increase by over {2 * EDGE_TOLERANCE} m: {edges}")
        self.detector = detector
        self.hand_reader = hand_reader
        self._loads = [int(model.sensor(name).adr[0]) for name in load_cells]
        self.box_weight = box_weight
        self.deck_top = deck_top
        self.edges = tuple(edges)

    def close(self) -> None:
        """Free the camera's rendering context."""
        self.detector.close()

    def sight(self, data: mujoco.MjData) -> WarehouseSighting:
        """Read every sensor of the warehouse."""
        stack, ranks = self.faced(data)
        return WarehouseSighting(stack, ranks, self.loads(data), self.held(data))

    def faced(
        self, data: mujoco.MjData, holding: bool = False
    ) -> tuple[tuple[SeenObject, ...], tuple[int, ...]]:
        """The faced stack's boxes and their size ranks, bottom first (see
        :func:`faced_stack`; ``holding``: the hand holds a box, which may hang in view)."""
        return faced_stack(self.detector.detect(data), self.deck_top, self.edges, holding)

    def loads(self, data: mujoco.MjData) -> tuple[int, ...]:
        """Boxes weighed on each pallet (the load over one box's weight, rounded)."""
        return tuple(round(float(data.sensordata[a]) / self.box_weight) for a in self._loads)

    def held(self, data: mujoco.MjData) -> int | None:
        """The edge on the tag in the hand, millimetres, or ``None``."""
        tag = self.hand_reader.read(data)
        return None if tag is None else int(tag.split(":")[-1])
