"""Re-centring the robot on its tile from the keys it sees on the tile's pedestals.

The pedestals stand at known spots of a tile's corners (:func:`scenes.keyed_rooms_keys.
pedestal_spot`, the robot's map), and a key stands at its pedestal's centre to within
a few millimetres, so a key the corner cameras see on the robot's own tile is a
landmark: where the key is seen, against its pedestal's spot, tells where the robot
stands on the tile. With noisy sensors the base's heading error, uncorrected between
wall fixes, lets it drift sideways as it drives (about 1 cm a tile at 0.7 degrees);
a robot more than :data:`RECENTRE_OFF` off its tile's centre first corrects its
odometry from the keys and drives back to the centre (:func:`scenes.row_stance.
drive_to_stance`), so its hands reach the pedestals as they do from the centre and put
its keys back where they stood.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from robot_model.tiles import tile_centre
from scenes.keyed_rooms_keys import pedestal_spot
from scenes.row_stance import Stance, drive_to_stance
from skills.base.mobile_base import MobileBase
from skills.result import SkillResult

RECENTRE_OFF = 0.02
"""Largest distance of the robot from its tile's centre, as its tile's keys tell it,
that it works from without re-centring, metres."""
BACK_OFF = 0.08
"""Distance the base backs away before it turns towards the centre, metres (clear of
the tile's pedestals and walls)."""


def offset_from_keys(seen: Sequence[tuple[float, float]]) -> np.ndarray:
    """The robot's ``(east, north)`` offset from its tile's centre, metres, from keys
    seen at levelled offsets ``seen`` from the base (on the tile's pedestals): the mean
    of each pedestal's spot minus where its key is seen."""
    return np.mean([np.subtract(pedestal_spot(*where), where) for where in seen], axis=0)


def recentre(base: MobileBase, seen: Sequence[tuple[float, float]]) -> SkillResult | None:
    """Re-centre the base on its nominal tile if the keys ``seen`` on the tile's pedestals
    (levelled offsets from the base, metres) put it more than :data:`RECENTRE_OFF` off.

    The odometry is corrected to the pose the keys tell, then the base drives to the
    tile's centre in its nominal heading.

    Returns:
        The drive's result, or ``None`` when no key was seen or the robot is near enough
        to the centre (nothing moved).
    """
    if not seen:
        return None
    offset = offset_from_keys(seen)
    if math.hypot(*offset) <= RECENTRE_OFF:
        return None
    actions, odometry = base.actions, base.odometry
    centre = tile_centre(*actions.tile)
    odometry.x, odometry.y = centre[0] + float(offset[0]), centre[1] + float(offset[1])
    target = Stance(centre[0], centre[1], math.radians(actions.heading_deg))
    return drive_to_stance(base, target, BACK_OFF)
