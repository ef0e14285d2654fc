"""The exit doors of a keyed-rooms scene, as built (their lock is
:mod:`scenes.keyed_rooms_doors`).

Each exit door is a pocket door: a sliding panel (a slide joint with its own position
actuator) :data:`PANEL_THICKNESS` thick that runs in a pocket inside the wall, its outer
face flush with the wall's far face (:data:`PANEL_RECESS` behind it), covering an opening
of :data:`OPENING` between two jambs; shut, it is a stretch of wall to the range finders
of a robot beyond it. There is an RFID lock reader (site ``door_reader_<i>``) in the
door frame on the near side; two painted plates of the door's colour standing out of the
jambs (:data:`PLATE_DEPTH`) flank the opening on the near face only, so a door's colour is
seen from the room it leads out of, even looking along its wall. Beyond the door, an
overhead reader (site ``door_far_reader_<i>``, looking down) reads the keys in the bin of a
robot that came through and stands on the tile there facing on, so the door opens for it to
back through (``B``); a light beam across the opening (a range finder ``door_beam_<i>``)
keeps the door open while anything is in the doorway.
"""

from __future__ import annotations

from dataclasses import dataclass

from dm_control import mjcf

from robot_model import TILE_SIZE
from scenes.keyed_rooms_layout import WALL_HEIGHT, WALL_THICKNESS, Placement
from scenes.keyed_rooms_robot import BIN_CENTRE
from worlds.grid import HEADINGS, STEPS
from worlds.keyed_rooms import KeyedRooms

PLATE_SPAN = (0.3, 1.6)
"""Bottom and top heights of a door's colour plates, metres."""
OPENING = 0.7
"""Width of a door's opening, metres (the robot is 0.56 m across its bumper)."""
DOOR_TRAVEL = 0.8
"""Slide of a door panel from shut to open, metres."""
PLATE_WIDTH = 0.1
"""Width of each colour plate along the wall, metres."""
PLATE_INSET = 0.075
"""Distance of a plate's centre from its edge of the opening, metres (on the jamb)."""
PLATE_DEPTH = 0.05
"""How far a plate stands out of the wall face into the room, metres: a robot looking
along the wall from a few tiles away sees the plates' sides, not just their fronts edge-on
(a 0.1 m front 4 m away along the wall is a fraction of a pixel wide)."""
DOOR_HEIGHT = 1.2
"""Height of a door panel, metres."""
PANEL_THICKNESS = 0.04
"""Thickness of a door panel, metres: it fills the far part of the wall's thickness, and
the doorway beam runs clear of it along the wall's centre line."""
PANEL_RECESS = 0.001
"""How far the panel's outer face stands back from the wall's far face, metres (so the
jambs' faces, not the panel, are drawn where they overlap)."""
READER_INSET = 0.1
"""Distance of a door's lock reader from the wall face into the room, metres."""
READER_HEIGHT = BIN_CENTRE[2] + 0.03
"""Height of the lock readers above the floor, metres (that of the keys in the bin)."""
FAR_READER_REACH = 0.5 * TILE_SIZE + BIN_CENTRE[0]
"""Horizontal distance of the overhead reader beyond the wall line, metres: above the bin of
a robot on the tile there facing away from the door."""
BEAM_HEIGHT = 0.15
"""Height of the doorway beam above the floor, metres (through the robot's base)."""


@dataclass(frozen=True)
class DoorSite:
    """Where one exit door is.

    Attributes:
        index: The room it leads out of, 0-based.
        colour: Its colour.
        centre: World ``(x, y)`` of the opening's centre on the wall line, metres.
        inward: World unit vector ``(x, y)`` from the door into its room.
    """

    index: int
    colour: str
    centre: tuple[float, float]
    inward: tuple[float, float]


def door_sites(world: KeyedRooms, place: Placement) -> list[DoorSite]:
    """Return every exit door's site, room by room."""
    sites = []
    for index, room in enumerate(world.rooms):
        cell = place.global_tile(index, room.exit.tile)
        dc, dr = STEPS[HEADINGS.index(room.exit.heading)]
        x, y = place.centre(cell)
        # symbolic rows grow south, world y north
        outward = (float(dc), float(-dr))
        centre = (x + 0.5 * TILE_SIZE * outward[0], y + 0.5 * TILE_SIZE * outward[1])
        sites.append(DoorSite(index, room.exit.colour, centre, (-outward[0], -outward[1])))
    return sites


def add_door(root: mjcf.RootElement, site: DoorSite) -> None:
    """Add the jambs, the sliding panel and its actuator, the plates and the lock reader."""
    body = root.worldbody
    (cx, cy), (ix, iy) = site.centre, site.inward
    along = (-iy, ix)  # along the wall
    face = 0.5 * WALL_THICKNESS
    horizontal = abs(ix) < 0.5  # the wall runs east-west

    def flat(half_along: float, half_across: float) -> tuple[float, float]:
        return (half_along, half_across) if horizontal else (half_across, half_along)

    def at(distance: float, inward: float) -> tuple[float, float]:
        return (cx + along[0] * distance + ix * inward, cy + along[1] * distance + iy * inward)

    jamb = 0.5 * (TILE_SIZE - OPENING + WALL_THICKNESS)  # each jamb meets the corner walls
    for number, sign in enumerate((-1.0, 1.0)):
        body.add(
            "geom",
            name=f"door_jamb_{site.index}_{number}",
            type="box",
            material="wall",
            pos=(*at(sign * (0.5 * OPENING + 0.5 * jamb), 0.0), 0.5 * WALL_HEIGHT),
            size=(*flat(0.5 * jamb, face), 0.5 * WALL_HEIGHT),
        )
        body.add(
            "geom",
            name=f"door_plate_{site.index}_{number}",
            type="box",
            pos=(
                *at(sign * (0.5 * OPENING + PLATE_INSET), face + 0.5 * PLATE_DEPTH),
                0.5 * sum(PLATE_SPAN),
            ),
            size=(
                *flat(0.5 * PLATE_WIDTH, 0.5 * PLATE_DEPTH),
                0.5 * (PLATE_SPAN[1] - PLATE_SPAN[0]),
            ),
            material=f"paint_{site.colour}",
        )
    panel_inward = -face + PANEL_RECESS + 0.5 * PANEL_THICKNESS
    panel = body.add("body", name=f"door_{site.index}", pos=(*at(0.0, panel_inward), 0.0))
    panel.add(
        "joint",
        name=f"door_{site.index}",
        type="slide",
        axis=(*along, 0.0),
        range=(0.0, DOOR_TRAVEL),
        damping=50.0,
    )
    panel.add(
        "geom",
        name=f"door_{site.index}",
        type="box",
        pos=(0, 0, 0.5 * DOOR_HEIGHT + 0.005),
        size=(*flat(0.5 * OPENING + 0.05, 0.5 * PANEL_THICKNESS), 0.5 * DOOR_HEIGHT),
        material="door",
        mass=5.0,
        contype=8,
        conaffinity=2,
    )
    root.actuator.add(
        "position",
        name=f"door_{site.index}",
        joint=f"door_{site.index}",
        kp=4000.0,
        kv=300.0,
        ctrlrange=(0.0, DOOR_TRAVEL),
    )
    body.add(
        "site",
        name=f"door_reader_{site.index}",
        pos=(*at(0.0, face + READER_INSET), READER_HEIGHT),
        size=(0.01,),
        group=4,
    )
    body.add(
        "site",
        name=f"door_far_reader_{site.index}",
        pos=(*at(0.0, -FAR_READER_REACH), WALL_HEIGHT),
        size=(0.01,),
        group=4,
    )
    # the beam's site looks along +z: turn z onto the wall's direction
    beam = body.add(
        "site",
        name=f"door_beam_{site.index}",
        pos=(*at(-0.5 * OPENING, 0.0), BEAM_HEIGHT),
        zaxis=(*along, 0.0),
        size=(0.005,),
        group=4,
    )
    root.sensor.add("rangefinder", name=f"door_beam_{site.index}", site=beam, cutoff=OPENING)
