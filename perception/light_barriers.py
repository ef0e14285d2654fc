"""Light barriers: a beam across a place that a body standing there breaks.

A barrier is a site whose z axis shines across the place; it is *broken* when the ray
from the site along that axis meets a geom nearer than the barrier's reach (the geoms of
the site's own body left out, as a MuJoCo ``rangefinder`` does). The ray is cast when the
barrier is read (:func:`mujoco.mj_ray`), not at every physics step as a sensor would be.
Conveyor lines use them to tell which positions hold a box.
"""

from __future__ import annotations

from collections.abc import Sequence

import mujoco
import numpy as np

from perception.errors import UnknownSensorError


class LightBarriers:
    """A row of light barriers read together.

    Args:
        model: The compiled model holding the barriers' sites.
        sites: The sites' names, in the order :meth:`broken` reports them.
        reach: A ray meeting something nearer than this is broken, metres.

    Raises:
        UnknownSensorError: If the model has no site of one of the names.
    """

    def __init__(self, model: mujoco.MjModel, sites: Sequence[str], reach: float) -> None:
        ids = []
        for name in sites:
            site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, name)
            if site < 0:
                raise UnknownSensorError(f"the model has no light barrier {name!r}")
            ids.append(site)
        self._model = model
        self._sites = tuple(ids)
        self.reach = reach

    def broken(self, data: mujoco.MjData) -> tuple[bool, ...]:
        """Whether each barrier's beam is broken now, in the order of ``sites``."""
        hit = np.zeros(1, dtype=np.int32)
        readings = []
        for site in self._sites:
            axis = data.site_xmat[site].reshape(3, 3)[:, 2].copy()
            body = int(self._model.site_bodyid[site])
            distance = mujoco.mj_ray(
                self._model, data, data.site_xpos[site], axis, None, 1, body, hit
            )
            readings.append(0.0 <= distance < self.reach)
        return tuple(readings)
