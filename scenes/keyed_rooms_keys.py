"""The keys of a keyed-rooms scene: each a small free body of its colour standing on a grey
pedestal in a corner of its tile (the k-th key of a tile in corner :data:`KEY_CORNERS`
``[k]``), with an RFID tag ``rfid_key_<colour>_<index>`` the door readers sense.
"""

from __future__ import annotations

import math

from dm_control import mjcf

from scenes.keyed_rooms_layout import Placement
from worlds.keyed_rooms import KeyedRooms

KEY_TAG_PREFIX = "rfid_key_"
"""Site-name prefix of the keys' tags: ``rfid_key_<colour>_<index>``."""
KEY_CORNERS = ((1, -1), (-1, -1), (-1, 1))
"""Corners (east, north signs) of a tile where its first, second and third key stand."""
KEY_SPOT = 0.36
"""Distance of a key's axis from its tile's centre lines, metres."""
PEDESTAL_HALF = (0.03, 0.03, 0.1)
"""Half sizes of a key pedestal, metres (0.2 m tall)."""
KEY_HALF = (0.02, 0.02, 0.02)
"""Half sizes of a key, metres."""
KEY_MASS = 0.03
"""Mass of a key, kg."""


def pedestal_spot(east: float, north: float) -> tuple[float, float]:
    """The pedestal nearest a levelled offset ``(east, north)`` from a tile's centre
    (metres): the corner of the tile on that side, :data:`KEY_SPOT` from both centre lines
    (the robot's map of where pedestals stand)."""
    return (math.copysign(KEY_SPOT, east), math.copysign(KEY_SPOT, north))


def add_keys(body: mjcf.Element, world: KeyedRooms, place: Placement) -> list[str]:
    """Add the pedestals and keys; return the key bodies' names."""
    names = []
    seen: dict[tuple[int, tuple[int, int]], int] = {}
    for index, (room, key) in enumerate(world.keys):
        slot = seen.get((room, key.tile), 0)
        seen[(room, key.tile)] = slot + 1
        x, y = place.centre(place.global_tile(room, key.tile))
        east, north = KEY_CORNERS[slot]
        kx, ky = x + east * KEY_SPOT, y + north * KEY_SPOT
        body.add(
            "geom",
            name=f"pedestal_{index}",
            type="box",
            pos=(kx, ky, PEDESTAL_HALF[2]),
            size=PEDESTAL_HALF,
            material="pedestal",
        )
        name = f"key_{index}"
        top = 2 * PEDESTAL_HALF[2] + KEY_HALF[2]
        key_body = body.add("body", name=name, pos=(kx, ky, top), euler=(0, 0, 0.25 * math.pi))
        key_body.add("freejoint", name=name)
        key_body.add(
            "geom",
            name=name,
            type="box",
            size=KEY_HALF,
            mass=KEY_MASS,
            material=f"paint_{key.colour}",
            friction=(1.0, 0.01, 0.001),
            condim=4,
        )
        key_body.add("site", name=f"{KEY_TAG_PREFIX}{key.colour}_{index}", size=(0.005,), group=4)
        names.append(name)
    return names
