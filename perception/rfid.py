"""An emulated RFID reader.

Tags are MuJoCo sites whose names start with a prefix (``rfid_tag_`` by default); the
tag's value is the rest of the name. A reader is a site too (under the robot's base or
in a hand). :meth:`RfidReader.read` returns the value of the tag inside the reader's
read range, as a real short-range reader would report the one tag it can energise. A
misread fault of the sensor noise in force (:mod:`robot_model.noise`) can change the report.
"""

from __future__ import annotations

import mujoco
import numpy as np

from perception.errors import UnknownSensorError
from robot_model import noise

TAG_PREFIX = "rfid_tag_"


class RfidReader:
    """Reads the RFID tag within range of one reader site.

    Args:
        model: The compiled model.
        reader_site: Name of the reader's site.
        read_range: Largest reader-to-tag distance that reads, metres.
        prefix: Site-name prefix that marks tags.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        reader_site: str,
        read_range: float = 0.2,
        prefix: str = TAG_PREFIX,
    ) -> None:
        if read_range <= 0:
            raise ValueError(f"read_range must be positive, got {read_range}")
        self.reader = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, reader_site)
        if self.reader < 0:
            raise UnknownSensorError(f"no reader site {reader_site!r} in the model")
        names = [model.site(i).name for i in range(model.nsite)]
        self.tag_sites = np.array([i for i, n in enumerate(names) if n.startswith(prefix)])
        self.tag_values = [names[i][len(prefix) :] for i in self.tag_sites]
        self.read_range = read_range

    def read(self, data: mujoco.MjData) -> str | None:
        """Return the value of the nearest tag within range, or ``None``."""
        value = self._nearest(data)
        model = noise.active()
        return value if model is None else model.rfid(value, self.tag_values)

    def _nearest(self, data: mujoco.MjData) -> str | None:
        if not len(self.tag_sites):
            return None
        offsets = data.site_xpos[self.tag_sites] - data.site_xpos[self.reader]
        distances = np.einsum("ij,ij->i", offsets, offsets)
        nearest = int(np.argmin(distances))
        if distances[nearest] > self.read_range**2:
            return None
        return self.tag_values[nearest]
