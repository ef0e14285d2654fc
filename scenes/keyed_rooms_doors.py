"""The keyed doors' mechanism: each lock opens for a key of its colour held in front of it.

Every control period, for each exit door: its lock reader (a site in the door frame)
senses the RFID tags of the keys within :data:`READ_RANGE`, and its overhead reader beyond
the door those within :data:`FAR_READ_RADIUS` of the vertical line below it; a tag carries
its key's colour. When one of them is the door's colour, the door's own actuator slides the
panel open; once neither reader has sensed it for :data:`CLOSE_DELAY` seconds and the beam
across the opening is clear, the door slides shut. Nothing else moves a door: the panel is a
slide joint driven by its position actuator.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from scenes.keyed_rooms_door_frame import DOOR_TRAVEL
from scenes.keyed_rooms_keys import KEY_TAG_PREFIX

READ_RANGE = 0.3
"""Largest reader-to-tag distance that reads, metres: a key in the bin of a robot facing
the door on the tile in front of it (0.21 m), not a key on a pedestal (0.36 m or more),
nor one in the bin of a robot standing there sideways (0.44 m)."""
FAR_READ_RADIUS = 0.3
"""Largest horizontal tag distance from the overhead reader's axis that reads, metres: the
bin of a robot facing on (0 m) or turned a quarter (0.27 m) on the tile beyond the door, not
that of one facing the door (0.38 m), nor a key on a pedestal there (0.4 m or more)."""
CLOSE_DELAY = 0.2
"""Time a door stays open after its readers last sensed a key of its colour, seconds (the
beam keeps it open while the robot is in the doorway)."""


class DoorLocks:
    """The lock and reader of every door of a compiled keyed-rooms scene.

    Args:
        model: The compiled scene.
        colours: Each door's colour, in door (room) order.
    """

    def __init__(self, model: mujoco.MjModel, colours: tuple[str, ...]) -> None:
        names = [model.site(i).name for i in range(model.nsite)]
        tags = [i for i, name in enumerate(names) if name.startswith(KEY_TAG_PREFIX)]
        tag_colours = [names[i][len(KEY_TAG_PREFIX) :].rsplit("_", 1)[0] for i in tags]
        self.colours = colours
        doors = range(len(colours))
        readers = [model.site(f"door_reader_{i}").id for i in doors]
        far_readers = [model.site(f"door_far_reader_{i}").id for i in doors]
        pairs = [
            (d, t) for d in doors for t, c in zip(tags, tag_colours, strict=True) if c == colours[d]
        ]
        self.pair_doors = np.array([d for d, _ in pairs], dtype=int)
        """``(pairs,)``: the door of each (door, tag of its colour) pair: only a tag of
        its colour can open a door, so a reader's reads of other tags are not needed."""
        self.pair_tags = np.array([t for _, t in pairs], dtype=int)
        self.pair_readers = np.array([readers[d] for d, _ in pairs], dtype=int)
        self.pair_far_readers = np.array([far_readers[d] for d, _ in pairs], dtype=int)
        self.beams = np.array([model.sensor(f"door_beam_{i}").adr[0] for i in doors], dtype=int)
        self.actuators = np.array([model.actuator(f"door_{i}").id for i in doors], dtype=int)
        self.last_sensed = np.full(len(colours), -math.inf)
        """Simulated time each door's readers last sensed a key of its colour, seconds."""

    def reset(self) -> None:
        """Forget every sensing (the scene was reset with the doors shut)."""
        self.last_sensed = np.full(len(self.colours), -math.inf)

    def _keyed(self, data: mujoco.MjData) -> np.ndarray:
        """``(doors,)``: whether either reader of a door reads a tag of its colour."""
        tags = data.site_xpos[self.pair_tags]
        near = tags - data.site_xpos[self.pair_readers]
        below = (tags - data.site_xpos[self.pair_far_readers])[:, :2]
        reads = (np.einsum("pk,pk->p", near, near) <= READ_RANGE**2) | (
            np.einsum("pk,pk->p", below, below) <= FAR_READ_RADIUS**2
        )
        return np.bincount(self.pair_doors[reads], minlength=len(self.colours)) > 0

    def doorway_clear(self, data: mujoco.MjData, door: int) -> bool:
        """Whether door ``door``'s beam crosses the opening unbroken."""
        return bool(data.sensordata[self.beams[door]] < 0.0)

    def update(self, data: mujoco.MjData) -> None:
        """Command each door open or shut from what its readers and beam sense."""
        keyed = self._keyed(data)
        self.last_sensed[keyed] = data.time
        recent = data.time - self.last_sensed <= CLOSE_DELAY
        keep = recent | (data.sensordata[self.beams] >= 0.0)
        data.ctrl[self.actuators] = np.where(keep, DOOR_TRAVEL, 0.0)
