"""What the robot senses in the warehouse aisle of the green-box world.

* **The faced stack** (head camera, :class:`perception.objects.ObjectDetector` on the
  faced pallet's deck): the colour of every box, bottom first. Boxes of one colour that
  stand on each other form one colour region; a region ends at its top, and the tops of
  the regions, counted in box edges above the deck, say how many boxes each region holds
  (:func:`stack_colours`).
* **The loads** (one load cell in each pallet's deck): how many boxes stand on each
  pallet, the load over one box's weight.
* **The held box** (the working hand's RFID reader): the colour code on the tag of the box
  in the hand, or ``None``.
* **The place** (the base's RFID reader): the tag on the floor at the aisle stop.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import mujoco

from perception.errors import FeatureNotSeenError
from perception.objects import ObjectDetector, SeenObject
from perception.rfid import RfidReader

TOP_TOLERANCE = 0.4
"""Largest distance of a region's top from a whole number of box edges above the deck,
in box edges (a top seen edge-on reads a few millimetres low)."""


@dataclass(frozen=True)
class AisleSighting:
    """One reading of the aisle's sensors.

    Attributes:
        place: The pallet index on the floor tag under the base, or ``None``.
        stack: The faced stack's colour codes, bottom first.
        loads: Boxes weighed on each pallet.
        held: The colour code read from the tag in the working hand, or ``None``.
        regions: The colour regions the camera saw on the faced deck (none when
            predicted, not sensed).
    """

    place: int | None
    stack: str
    loads: tuple[int, ...]
    held: str | None
    regions: tuple[SeenObject, ...] = ()


def stack_colours(objects: Sequence[SeenObject], deck_top: float, edge: float) -> str:
    """Return the colour codes of a stack seen as colour regions, bottom first.

    Args:
        objects: The regions seen on the deck (one per run of same-coloured boxes).
        deck_top: Height of the deck, metres.
        edge: Edge of a box, metres.

    Raises:
        FeatureNotSeenError: If a region's top is not a whole number of edges above the
            deck (within :data:`TOP_TOLERANCE`), or two regions end at the same box.
    """
    colours = ""
    for item in sorted(objects, key=lambda seen: seen.top):
        boxes = (item.top - deck_top) / edge
        count = round(boxes) - len(colours)
        if abs(boxes - round(boxes)) > TOP_TOLERANCE or count < 1:
            raise FeatureNotSeenError(
                f"a {item.name} region ends {item.top - deck_top:.3f} m above the deck, "
                f"not on a box top above the {len(colours)} boxes below it"
            )
        colours += item.name * count
    return colours


class AislePerception:
    """The robot's sensors in the aisle.

    Args:
        model: The compiled model.
        detector: The head camera's detector over the faced pallet's deck.
        place_reader: The base's reader of the floor tags (values are pallet indices).
        hand_reader: The working hand's reader of the box tags (values ``box<i>:<code>``).
        load_cells: Names of the pallets' load cell (touch) sensors, first pallet first.
        box_weight: Weight of one box, newtons.
        deck_top: Height of the decks, metres.
        edge: Edge of a box, metres.

    Raises:
        ValueError: If ``box_weight`` or ``edge`` is not positive.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        detector: ObjectDetector,
        place_reader: RfidReader,
        hand_reader: RfidReader,
        load_cells: Sequence[str],
        box_weight: float,
        deck_top: float,
        edge: float,
    ) -> None:
        if box_weight <= 0 or edge <= 0:
            raise ValueError(f"box_weight and edge must be positive, got {box_weight}, {edge}")
        self.detector = detector
        self.place_reader = place_reader
        self.hand_reader = hand_reader
        self._loads = [int(model.sensor(name).adr[0]) for name in load_cells]
        self.box_weight = box_weight
        self.deck_top = deck_top
        self.edge = edge

    def sight(self, data: mujoco.MjData) -> AisleSighting:
        """Read every sensor of the aisle."""
        stack, regions = self.faced(data)
        return AisleSighting(self.place(data), stack, self.loads(data), self.held(data), regions)

    def loads(self, data: mujoco.MjData) -> tuple[int, ...]:
        """Boxes weighed on each pallet (the load over one box's weight, rounded)."""
        return tuple(round(float(data.sensordata[a]) / self.box_weight) for a in self._loads)

    def close(self) -> None:
        """Free the camera's rendering context."""
        self.detector.close()

    def faced(self, data: mujoco.MjData) -> tuple[str, tuple[SeenObject, ...]]:
        """The faced stack's colours, bottom first, and the regions seen."""
        objects = tuple(self.detector.detect(data))
        return stack_colours(objects, self.deck_top, self.edge), objects

    def held(self, data: mujoco.MjData) -> str | None:
        """The colour code on the tag in the working hand, or ``None``."""
        tag = self.hand_reader.read(data)
        return None if tag is None else tag.split(":")[-1]

    def place(self, data: mujoco.MjData) -> int | None:
        """The pallet index of the floor tag under the base, or ``None``."""
        tag = self.place_reader.read(data)
        return None if tag is None else int(tag)
