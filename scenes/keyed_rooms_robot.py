"""The robot's equipment in the keyed-rooms world: a key bin on its base and four cameras
on the base rim (:data:`CORNER_CAMERAS`) looking out at the corners of its own tile, where
that tile's keys stand. The torso is lifted :data:`TORSO_LIFT` so the hands reach the
pedestal tops.
"""

from __future__ import annotations

import math

from dm_control import mjcf

from scenes.keyed_rooms_keys import KEY_HALF

TORSO_LIFT = 0.1
"""Torso lift of the robot in this world, metres: the hands reach the pedestal tops."""
CORNER_CAMERAS = tuple(f"base_corner_{name}_rgbd" for name in ("fl", "bl", "br", "fr"))
"""Cameras on the base rim looking out at the four corners of the robot's tile (names
without the prefix), at bearings 45, 135, 225 and 315 degrees."""
CORNER_DEPRESSION = 0.17
"""How far below the horizon the corner cameras look, radians."""
CORNER_MOUNT = (0.25, 0.3)
"""Distance of the corner cameras from the base axis and their height, metres."""
CORNER_FOVY = 60.0
"""Vertical field of view of the corner cameras, degrees."""
BIN_CENTRE = (0.19, 0.0, 0.235)
"""Centre of the key bin's floor on the robot's base, base frame, metres."""
BIN_HALF = (0.07, 0.11, 0.04)
"""Inner half sizes of the key bin, metres (the height is that of its side walls)."""
END_WALL_HEIGHT = 0.15
"""Height of the bin's front and back walls over its floor, metres: above a pile of four
keys (the base's starts and stops push a pile's upper keys along the bin, onto these walls,
not over them); the side walls, where the arms reach in, stay :data:`BIN_HALF` ``[2]``
twice as high as a key."""
BIN_WALL = 0.005
"""Half thickness of the key bin's floor and walls, metres."""
BIN_SPOTS = ((-0.028, 0.05), (0.028, 0.05))
"""Where a hand sets its keys down, ``(x, |y|)`` from the bin's centre, metres (the left
hand on the left half, the right hand on the right), each key square to the bin: 1.6 cm
between neighbours and 1.7 cm from the walls along the bin (a key is set down within about
6 mm of its spot), and room for an open finger on either side across the bin (from the
wall, and from a key on the other half's spot)."""
POCKET_SLACK = 0.006
"""Room a key has in its pocket along and across the bin, metres: the pocket around each
spot is :data:`POCKET_SLACK` wider than a key on its inner sides (towards the base's axis
and the bin's middle), and a hand sets a key down at the pocket's centre
(:func:`pocket_centres`), within about 6 mm. The base's turns carry a loose key outward
(about 1.3 mm a quarter turn, whatever the friction: the contacts hold velocities, not
positions), until it rests on the pocket's outer ribs: on its spot."""
RIB_HEIGHT = 0.003
"""Height of the ribs around the pockets over the bin's floor, metres: below the open
fingertips (6 mm over the floor at the least) and below a key being let go (5 mm)."""
BIN_READER = "key_bin_rfid_reader"
"""RFID reader site at the centre of the key bin's floor (name without the prefix): its
antenna reads every key tag in the bin, up to :data:`END_WALL_HEIGHT` over the floor."""
BIN_CAMERA = "key_bin_rgbd"
"""Camera on the base looking straight down into the key bin (name without the prefix)."""
BIN_CAMERA_HEIGHT = 0.42
"""Height of the bin camera above the bin's floor, metres."""
BIN_CAMERA_FOVY = 45.0
"""Vertical field of view of the bin camera, degrees."""


def add_corner_cameras(robot: mjcf.RootElement) -> None:
    """Add the four base cameras looking out at the corners of the robot's tile."""
    base = robot.find("body", "base")
    for index, name in enumerate(CORNER_CAMERAS):
        bearing = math.radians(45.0 + 90.0 * index)
        cos_d, sin_d = math.cos(CORNER_DEPRESSION), math.sin(CORNER_DEPRESSION)
        view = (math.cos(bearing) * cos_d, math.sin(bearing) * cos_d, -sin_d)
        right = (math.sin(bearing), -math.cos(bearing), 0.0)
        # image up = (-view) x right
        up = (
            -(view[1] * right[2] - view[2] * right[1]),
            -(view[2] * right[0] - view[0] * right[2]),
            -(view[0] * right[1] - view[1] * right[0]),
        )
        radius, height = CORNER_MOUNT
        pos = (radius * math.cos(bearing), radius * math.sin(bearing), height)
        base.add("camera", name=name, pos=pos, xyaxes=(*right, *up), fovy=CORNER_FOVY)


def add_key_bin(robot: mjcf.RootElement) -> None:
    """Add the key bin on the robot's base (a floor and four low walls), the RFID reader
    under its floor and the camera looking down into it (image up is the base's forward
    direction)."""
    base = robot.find("body", "base")
    (hx, hy, hz), t = BIN_HALF, BIN_WALL
    holder = base.add("body", name="key_bin", pos=BIN_CENTRE)
    parts = (
        ("floor", (0, 0, 0), (hx, hy, t)),
        ("front", (hx, 0, 0.5 * END_WALL_HEIGHT), (t, hy, 0.5 * END_WALL_HEIGHT)),
        ("back", (-hx, 0, 0.5 * END_WALL_HEIGHT), (t, hy, 0.5 * END_WALL_HEIGHT)),
        ("left", (0, hy, hz), (hx, t, hz)),
        ("right", (0, -hy, hz), (hx, t, hz)),
    )
    parts += _ribs(t)
    for name, pos, size in parts:
        holder.add(
            "geom",
            name=f"key_bin_{name}",
            type="box",
            pos=pos,
            size=size,
            mass=0.05,
            rgba=(0.3, 0.3, 0.32, 1),
            contype=2,
            conaffinity=1,
        )
    holder.add("site", name=BIN_READER, pos=(0.0, 0.0, t), size=(0.005,), group=4)
    x, y, z = BIN_CENTRE
    base.add(
        "camera",
        name=BIN_CAMERA,
        pos=(x, y, z + BIN_CAMERA_HEIGHT),
        xyaxes=(0, -1, 0, 1, 0, 0),
        fovy=BIN_CAMERA_FOVY,
    )


def _ribs(floor: float) -> tuple[tuple[str, tuple, tuple], ...]:
    """The low ribs on the bin's floor (its top at ``floor`` over the bin's centre, metres)
    that leave a square pocket around each spot (:data:`POCKET_SLACK`): each rib spans the
    bin's inside, across the strips between and beyond the pockets. Returns
    ``(name, centre, half sizes)`` of each rib, bin frame, metres."""
    inside = (BIN_HALF[0] - BIN_WALL, BIN_HALF[1] - BIN_WALL)
    centres = pocket_centres()
    spots = (sorted({x for x, _ in centres}), sorted({y for _, y in centres}))
    pocket = KEY_HALF[0] + POCKET_SLACK
    half_z, z = 0.5 * RIB_HEIGHT, floor + 0.5 * RIB_HEIGHT
    ribs = []
    for axis, (limit, lines) in enumerate(zip(inside, spots, strict=True)):
        edges = [-limit, *(c + s * pocket for c in lines for s in (-1.0, 1.0)), limit]
        for index in range(0, len(edges), 2):
            low, high = edges[index], edges[index + 1]
            if high - low < 1e-4:
                continue
            centre, half = [0.0, 0.0], [inside[0], inside[1]]
            centre[axis], half[axis] = 0.5 * (low + high), 0.5 * (high - low)
            ribs.append((f"rib_{'xy'[axis]}{index // 2}", (*centre, z), (*half, half_z)))
    return tuple(ribs)


def pocket_centres() -> tuple[tuple[float, float], ...]:
    """The centres ``(x, y)`` of the bin's four pockets from the bin's centre, metres: each
    spot of :data:`BIN_SPOTS` (left half, then right) moved :data:`POCKET_SLACK` towards the
    base's axis and the bin's middle."""
    return tuple(
        (dx - POCKET_SLACK, sign * (dy - POCKET_SLACK))
        for sign in (1.0, -1.0)
        for dx, dy in BIN_SPOTS
    )
