"""The MuJoCo scene of a name-tags instance (seed 5.2): tags in a row of places on a table.

The robot faces a long table; the places are spots in a row along the table's near edge,
``PLACE_SPACING`` apart, left to right as seen by the robot. Each name tag is a small
plate (5 x 3 x 2 cm, long across the row) printed in its name's colour of the scene's
legend (a colour code of the names, :class:`perception.objects.ColourLegend`) with an
RFID tag inside (a site ``rfid_tag_<name>``, read by the hand's reader once the tag is
held).

The robot stands at one *station* per place, facing it: the facing place lies straight in
front of the base (base y ``FACING_Y``), where both hands reach it. A floor RFID tag
``rfid_station_<k>`` under the base reader marks station ``k``. ``R`` and ``L`` drive the
base to the next station (turn a quarter, drive ``PLACE_SPACING``, turn back).

A reset starts the simulation afresh (``mj_resetData``): robot at station 0 in its ready
posture, the tags on their start places; scenes are rebuilt only for new names or a new
number of places.
"""

from __future__ import annotations

import mujoco
import numpy as np

from perception.objects import ColourLegend, WorkRegion, spread_colours
from robot_model.home import ROBOT_PREFIX
from robot_model.specs import ACCENT_RGB, FOOTPRINT_RADIUS
from scenes.workbench import (
    ROBOT_POSITION,
    TABLE_HEIGHT,
    TABLE_X,
    FreeObject,
    Workbench,
    add_video_camera,
    build_workbench_mjcf,
    ready_posture,
)
from skills.arm.ik import SIDES, ArmKinematics, HandTarget, top_down_rotation

PLACE_SPACING = 0.07
"""Distance between neighbouring places (and stations), metres."""
PLACE_X = 0.35
"""Base-frame x of the places' centres, metres."""
FACING_Y = 0.01
"""Base-frame y of the facing place's centre when the robot stands at its station, m."""
TAG_HALF_SIZE = (0.025, 0.015, 0.01)
"""Half extents of a tag, across the row (x), along it (y) and up, m: the fingers close
on its long faces, along the row, and open clear of the neighbours."""
STATION_TAG_PREFIX = "rfid_station_"
"""Site-name prefix of the stations' floor tags."""
TAG_PREFIX = "rfid_tag_"
"""Site-name prefix of the name tags' RFID tags."""
STRAIGHT_VIEW = 0.36
"""Farthest place from the facing one, along the row, that the head camera sees whole
looking straight ahead, metres."""
HEAD_TILT = 0.7
"""Head tilt at this table, radians down: the head camera sees the row of places."""
CARRY_HAND = (0.15, 0.3, 0.5)
"""Left hand position of the carry posture (the right one mirrored), base frame, metres:
behind and below every line of sight from the head camera to the row (at 0.3 m ahead and
0.3 m out, the right hand and the tag in it hid the far end of a seven-tag row; at 0.2 m
ahead, 0.4 m out and 0.55 m up the right arm hid places 9 to 11 of twelve from station 0;
at 0.1 m ahead, 0.25 m out and 0.45 m up, grasps of the twelve-tag row now and then lost
the tag on the way to the carry posture)."""
OVER_PLACE_HAND = (PLACE_X, FACING_Y, 0.55)
"""Hand position over the facing place where grasps and puts start, base frame, metres."""
VIDEO_CAMERA = "table_view"
"""The scene camera of videos: beyond the table's far left corner, looking down at the row
and at the robot behind it."""
TABLE_NEAR = FOOTPRINT_RADIUS + 0.02
"""Base-frame x of the table's near edge (its front face reaches the floor), metres: the
base turns in place at every station, and its footprint clears the table by 2 cm (with the
edge at the footprint's radius, 0.28 m, the left bumper, facing the table after the
quarter turn towards the next station, touched it once the base had drifted 1.2 mm
towards the table)."""
TABLE_MARGIN = 0.035
"""Table beyond the outermost places' centres, metres: it ends 2 cm past the end tags, so
the robot sees where the row ends."""


def legend(names: tuple[str, ...]) -> ColourLegend:
    """Return the colour code of ``names`` (alphabetical names, evenly spread hues, kept
    clear of the robot's accent paint: its wrists hang over the row, in the head camera's
    view, and a tag of their blue took them for part of itself)."""
    ordered = sorted(names)
    colours = spread_colours(len(ordered), avoid=ACCENT_RGB)
    return ColourLegend(dict(zip(ordered, colours, strict=True)))


def work_region(places: int) -> WorkRegion:
    """Return the table top in the base frame of a robot at station 0."""
    return WorkRegion(
        TABLE_HEIGHT,
        (TABLE_NEAR, TABLE_X[1]),
        (FACING_Y - (places - 1) * PLACE_SPACING - TABLE_MARGIN, FACING_Y + TABLE_MARGIN),
    )


def place_y(place: float) -> float:
    """Return the base-frame y of ``place`` for a robot at station 0, metres."""
    return FACING_Y - place * PLACE_SPACING


def head_pan(places: int, station: int) -> float:
    """The head pan (radians, + to the left) at ``station`` for a row of ``places``: straight
    ahead while the row's ends lie within ``STRAIGHT_VIEW`` of the facing place, else midway
    between the directions of the row's two ends, so the whole row stays in view (looking
    straight ahead, the far end tag of seven lay across the image's edge; looking at the
    row's middle from an end station of twelve, the neighbouring place lay across the
    other edge)."""
    if max(station, places - 1 - station) * PLACE_SPACING <= STRAIGHT_VIEW:
        return 0.0
    ends = (place_y(0), place_y(places - 1))
    return float(np.mean([np.arctan2(y - place_y(station) + FACING_Y, PLACE_X) for y in ends]))


def carry_posture(kinematics: ArmKinematics) -> np.ndarray:
    """The nominal posture: both hands pulled back and wide, pointing down, out of the head
    camera's view of the row (a held tag is carried there)."""
    x, y, z = CARRY_HAND
    seed = ready_posture(kinematics)
    targets = {
        side: HandTarget(np.array([x, sign * y, z]), top_down_rotation(np.pi / 2))
        for side, sign in zip(SIDES, (1.0, -1.0), strict=True)
    }
    return kinematics.solve(targets, seed)


class NameTagsScene:
    """The compiled table scene of one set of names.

    Args:
        names: The names of the tags; the table has one place per name.
    """

    def __init__(self, names: tuple[str, ...]) -> None:
        self.names = tuple(sorted(names))
        self.places = len(names)
        self.legend = legend(self.names)
        tags = tuple(
            FreeObject(
                f"tag_{name}",
                TAG_HALF_SIZE,
                (PLACE_X, place_y(index), TABLE_HEIGHT + TAG_HALF_SIZE[2]),
                mass=0.03,
                rgba=(*self.legend.colours[name], 1.0),
            )
            for index, name in enumerate(self.names)
        )
        arena = build_workbench_mjcf(tags, table=False)
        region = work_region(self.places)
        x0, x1 = region.x_range
        y0, y1 = region.y_range
        arena.worldbody.add(
            "geom",
            name="table",
            type="box",
            pos=ROBOT_POSITION + np.array([(x0 + x1) / 2, (y0 + y1) / 2, TABLE_HEIGHT / 2]),
            size=((x1 - x0) / 2, (y1 - y0) / 2, TABLE_HEIGHT / 2),
            rgba=(0.55, 0.42, 0.30, 1),
        )
        for name in self.names:
            arena.find("body", f"tag_{name}").add(
                "site", name=f"{TAG_PREFIX}{name}", size=(0.004,), rgba=(0, 0, 0, 0)
            )
        for station in range(self.places):
            arena.worldbody.add(
                "site",
                name=f"{STATION_TAG_PREFIX}{station}",
                type="cylinder",
                pos=ROBOT_POSITION + np.array([0.0, place_y(station) - FACING_Y, 0.001]),
                size=(0.01, 0.001),
                rgba=(0.9, 0.9, 0.2, 1),
            )
        middle = place_y((self.places - 1) / 2)
        add_video_camera(
            arena.worldbody,
            VIDEO_CAMERA,
            (TABLE_X[1] + 0.8, middle + 0.8, 1.35),
            (PLACE_X - 0.15, middle, TABLE_HEIGHT + 0.15),
        )
        self.workbench = Workbench(arena, posture=carry_posture)
        arms = self.workbench.arms
        self.over_place = {
            side: arms.solve(
                {side: HandTarget(np.array(OVER_PLACE_HAND), top_down_rotation(np.pi / 2))},
                seed=arms.nominal_posture,
            )
            for side in SIDES
        }
        """Per hand, joint positions (14,) with that hand pointing down over the facing
        place: grasps and puts start there (from the carry posture their inverse kinematics
        does not always converge)."""

    @property
    def model(self) -> mujoco.MjModel:
        """The compiled model."""
        return self.workbench.model

    @property
    def data(self) -> mujoco.MjData:
        """The simulation state."""
        return self.workbench.data

    def reset(self, order: tuple[str, ...]) -> None:
        """Start afresh with the tags on the places in ``order`` (left to right).

        Raises:
            ValueError: If ``order`` is not an order of this scene's names.
        """
        if tuple(sorted(order)) != self.names:
            raise ValueError(f"this scene holds the tags {self.names}, not {order}")
        self.workbench.reset()
        model, data = self.model, self.data
        for joint, angle in (("head_tilt", HEAD_TILT), ("head_pan", head_pan(self.places, 0))):
            data.qpos[model.joint(f"{ROBOT_PREFIX}{joint}").qposadr[0]] = angle
            data.ctrl[model.actuator(f"{ROBOT_PREFIX}{joint}").id] = angle
        for index, name in enumerate(order):
            address = model.joint(f"tag_{name}").qposadr[0]
            position = ROBOT_POSITION + np.array(
                [PLACE_X, place_y(index), TABLE_HEIGHT + TAG_HALF_SIZE[2]]
            )
            data.qpos[address : address + 3] = position
            data.qpos[address + 3 : address + 7] = (1.0, 0.0, 0.0, 0.0)
        mujoco.mj_forward(model, data)

    @property
    def prefix(self) -> str:
        """Name prefix of the robot's elements."""
        return ROBOT_PREFIX
