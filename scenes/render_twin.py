"""A scene's render model: its physics model plus geoms that only cameras see.

Geoms that neither collide nor weigh anything but are many (the ink board's pixels,
:mod:`scenes.ink_board`) still cost every physics step their poses, a place in the
collision broadphase and the range finders' rays. The physics model leaves them out;
cameras and videos draw a twin model that has them. :meth:`RenderTwin.data` copies, before
a frame, everything a render reads from the physics state into the twin's own data: the
frames of bodies, geoms, sites, cameras and lights as the last physics step computed them,
the joint state and the sensor data. The render-only geoms are world geoms, so their poses
never change; the twin computes them once.

Leaving non-colliding world geoms out changes no number of the physics (no body, joint or
colliding geom moves in the model's order), and the twin's frames are copies of the
physics data's, so every image is the one the model with the pixels in its physics gave.
"""

from __future__ import annotations

from collections.abc import Callable

import mujoco
import numpy as np

_SHARED = (
    "qpos",
    "qvel",
    "act",
    "ctrl",
    "mocap_pos",
    "mocap_quat",
    "sensordata",
    "xpos",
    "xquat",
    "xmat",
    "xipos",
    "ximat",
    "xanchor",
    "xaxis",
    "subtree_com",
    "site_xpos",
    "site_xmat",
    "cam_xpos",
    "cam_xmat",
    "light_xpos",
    "light_xdir",
)
"""The arrays of ``mjData`` a render reads that have the same shape in both models."""


class RenderTwin:
    """The render model of a physics model that leaves out render-only world geoms.

    Args:
        physics: The physics model (the render model without the render-only geoms).
        render: The model with them, in the same order otherwise.
        render_only: Whether a geom of ``render`` is render-only, by its name.

    Raises:
        ValueError: If the models differ in more than the render-only world geoms.
    """

    def __init__(
        self, physics: mujoco.MjModel, render: mujoco.MjModel, render_only: Callable[[str], bool]
    ) -> None:
        kept = [index for index in range(render.ngeom) if not render_only(render.geom(index).name)]
        dropped = np.setdiff1d(np.arange(render.ngeom), kept)
        if (
            len(kept) != physics.ngeom
            or physics.nbody != render.nbody
            or np.any(render.geom_bodyid[dropped] != 0)
        ):
            raise ValueError("the models must differ only in render-only world geoms")
        self.model = render
        """The render model (cameras and videos draw it)."""
        self._kept = np.array(kept)
        self._data = mujoco.MjData(render)
        mujoco.mj_kinematics(render, self._data)  # the render-only geoms' fixed poses

    def data(self, physics: mujoco.MjData) -> mujoco.MjData:
        """Return the twin's data showing the state of ``physics`` (the physics model's data).

        The returned object is the twin's own, overwritten at the next call.
        """
        twin = self._data
        for name in _SHARED:
            getattr(twin, name)[:] = getattr(physics, name)
        twin.time = physics.time
        twin.geom_xpos[self._kept] = physics.geom_xpos
        twin.geom_xmat[self._kept] = physics.geom_xmat
        return twin
