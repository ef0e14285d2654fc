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
        self.colours = colours
        self.tag_sites = np.array(tags, dtype=int)
        self.tag_colours = [names[i][len(KEY_TAG_PREFIX) :].rsplit("_", 1)[0] for i in tags]
        self.readers = [model.site(f"door_reader_{i}").id for i in range(len(colours))]
        self.far_readers = [model.site(f"door_far_reader_{i}").id for i in range(len(colours))]
        self.beams = [model.sensor(f"door_beam_{i}").adr[0] for i in range(len(colours))]
        self.actuators = [model.actuator(f"door_{i}").id for i in range(len(colours))]
        self.last_sensed = [-math.inf] * len(colours)
        """Simulated time each reader last sensed a key of its door's colour, seconds."""

    def reset(self) -> None:
        """Forget every sensing (the scene was reset with the doors shut)."""
        self.last_sensed = [-math.inf] * len(self.colours)

    def sensed(self, data: mujoco.MjData, door: int) -> list[str]:
        """Return the colours of the key tags door ``door``'s two readers sense."""
        tags = data.site_xpos[self.tag_sites]
        offsets = tags - data.site_xpos[self.readers[door]]
        near = np.einsum("ij,ij->i", offsets, offsets) <= READ_RANGE**2
        below = (tags - data.site_xpos[self.far_readers[door]])[:, :2]
        far = np.einsum("ij,ij->i", below, below) <= FAR_READ_RADIUS**2
        hits = near | far
        return [colour for colour, hit in zip(self.tag_colours, hits, strict=True) if hit]

    def doorway_clear(self, data: mujoco.MjData, door: int) -> bool:
        """Whether door ``door``'s beam crosses the opening unbroken."""
        return bool(data.sensordata[self.beams[door]] < 0.0)

    def update(self, data: mujoco.MjData) -> None:
        """Command each door open or shut from what its readers and beam sense."""
        for door, colour in enumerate(self.colours):
            if colour in self.sensed(data, door):
                self.last_sensed[door] = data.time
            recent = data.time - self.last_sensed[door] <= CLOSE_DELAY
            keep = recent or not self.doorway_clear(data, door)
            data.ctrl[self.actuators[door]] = DOOR_TRAVEL if keep else 0.0
