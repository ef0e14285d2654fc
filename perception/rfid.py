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


class AreaReader:
    """Reads every RFID tag inside a box over one reader site, as a reader whose antenna
    lies under a bin's floor reports each tag in the bin (anti-collision reading).

    Args:
        model: The compiled model.
        reader_site: Name of the reader's site (the box's floor centre; its z axis up).
        half_extents: ``(x, y)`` half sizes of the box's floor in the site's frame, metres.
        height: How high over the site the box reaches, metres.
        prefix: Site-name prefix that marks the tags it reads.

    Raises:
        UnknownSensorError: If the model has no site ``reader_site``.
        ValueError: If a size is not positive.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        reader_site: str,
        half_extents: tuple[float, float],
        height: float,
        prefix: str = TAG_PREFIX,
    ) -> None:
        if min(*half_extents, height) <= 0:
            raise ValueError(f"the box's sizes must be positive, got {half_extents}, {height}")
        self.reader = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, reader_site)
        if self.reader < 0:
            raise UnknownSensorError(f"no reader site {reader_site!r} in the model")
        names = [model.site(i).name for i in range(model.nsite)]
        self.tag_sites = np.array([i for i, n in enumerate(names) if n.startswith(prefix)], int)
        self.tag_values = [names[i][len(prefix) :] for i in self.tag_sites]
        self.half_extents, self.height = np.asarray(half_extents, float), height

    def read(self, data: mujoco.MjData) -> tuple[str, ...]:
        """Return the values of the tags inside the box, sorted (each report through a
        misread fault of the sensor noise in force, if any)."""
        offsets = data.site_xpos[self.tag_sites] - data.site_xpos[self.reader]
        local = offsets @ data.site_xmat[self.reader].reshape(3, 3)  # world to site axes
        inside = np.all(np.abs(local[:, :2]) <= self.half_extents, axis=1)
        inside &= (local[:, 2] >= 0.0) & (local[:, 2] <= self.height)
        values = [self.tag_values[i] for i in np.flatnonzero(inside)]
        model = noise.active()
        if model is not None:
            values = [model.rfid(value, self.tag_values) for value in values]
        return tuple(sorted(value for value in values if value is not None))
