"""The MuJoCo scene of a two-rooms instance (seed 1.1.2).

Layout, for any of the seven specification parameters (orientation, the two room sizes,
doorway position, charging tile, start tile and heading):

* floor tiles of ``TILE_SIZE`` metres, each carrying an RFID tag (a site named
  ``rfid_tag_<value>`` at the tile centre, ``<value>`` the instance's tag);
* walls of :data:`WALL_HEIGHT` around both rooms and between them, taller than the
  robot's head so its cameras see another room only through the doorway;
* the one-tile doorway in the shared wall, framed by two yellow door posts standing on
  its corners (they are the jambs, and how the cameras recognise the doorway);
* the charging tile: a green pad on the floor with a charger RFID tag
  (``rfid_charger_pad``) that the base reader senses when standing on it, and a green
  lamp hanging over it, above the robot's head;
* the blinking LED in each room's north-west corner, red in the first room, blue in the
  second;
* the robot (attached with ``dm_control.mjcf``) on the start tile with the start heading,
  with three more head cameras (:func:`add_surround_cameras`).

Coordinates: symbolic tile ``(column, row)`` (rows grow to the south, see
:mod:`worlds.grid`) stands at arena tile ``(column, rows - 1 - row)`` of
:mod:`robot_model.tiles` (world +x east, +y north), ``rows`` the height of the rooms'
bounding box. Headings turn from the symbolic clockwise-from-north numbers to the skills'
degrees counter-clockwise from +x.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
from dm_control import mjcf

from perception.head_views import MarkerSpec
from perception.two_rooms import TwoRoomsLook
from robot_model import TILE_SIZE, load_robot
from robot_model.home import ROBOT_PREFIX, reset_to_home
from robot_model.tiles import tile_centre
from scenes.arena import FloorLook, add_floor, add_tag, compile_arena, scene_root
from worlds.two_rooms import TwoRooms

WALL_HEIGHT = 2.0
"""Height of the walls, metres (the head cameras are 0.76 m up)."""
WALL_THICKNESS = 0.1
"""Thickness of the walls, metres."""
POST_RADIUS = 0.1
"""Radius of the two door posts, metres; their axes stand on the doorway's corners."""
POST_HEIGHT = 2.6
"""Height of the door posts, metres: their tops stand above the walls, so a post seen
along a wall that hides its foot still shows its top."""
LAMP_RADIUS = 0.2
"""Radius of the charger lamp, metres."""
LAMP_SPAN = (1.0, 1.6)
"""Bottom and top heights of the charger lamp, metres (the robot is 0.88 m tall)."""
LED_RADIUS = 0.1
"""Radius of each room's LED, metres."""
LED_SPAN = (0.6, 1.0)
"""Bottom and top heights of the LEDs, metres (in the corner, out of the robot's way)."""
LED_BLINK = (1.0, 0.8, 0.15)
"""Blink period (s), and the LEDs' emission when lit and when dark."""
LED_INSET = 0.15
"""Distance of an LED's axis from the two wall lines of its corner, metres."""
CHARGER_TAG = "rfid_charger_pad"
"""Site name of the charging tile's own RFID tag (prefix ``rfid_charger_``)."""
TAG_PREFIX = "rfid_tag_"
"""Site-name prefix of the floor tiles' RFID tags."""

#: The floor: a checker of two warm greys, two tiles a square.
FLOOR = FloorLook("checker", (0.74, 0.72, 0.68), (0.68, 0.66, 0.62), (0.35, 0.35, 0.35), 2)

#: Marker colours, as named by :data:`perception.colour.COLOUR_RANGES`.
DOOR_POST_COLOUR = "yellow"
CHARGER_COLOUR = "green"
LED_COLOURS = ("red", "blue")

#: How the robot's perception recognises this scene's markers and tags.
LOOK = TwoRoomsLook(
    door_post=MarkerSpec(DOOR_POST_COLOUR, POST_RADIUS, min_height=0.3),
    charger_lamp=MarkerSpec(CHARGER_COLOUR, LAMP_RADIUS, min_height=LAMP_SPAN[0] - 0.05),
    leds=tuple(
        MarkerSpec(colour, LED_RADIUS, min_height=LED_SPAN[0] - 0.1) for colour in LED_COLOURS
    ),
    tile_tag_prefix=TAG_PREFIX,
    charger_tag_prefix="rfid_charger_",
    tile_size=TILE_SIZE,
)

_RGB = {
    "yellow": (0.95, 0.85, 0.05),
    "green": (0.05, 0.80, 0.15),
    "red": (0.95, 0.05, 0.05),
    "blue": (0.05, 0.20, 0.95),
}

# Extra cameras on the head, see :func:`add_surround_cameras`.
SURROUND_FOVY = 96.0
"""Vertical field of view of the added head cameras, degrees (112 degrees across)."""
_SURROUND = (
    ("head_left_rgbd", (0.0, 0.105, 0.005), (1, 0, 0, 0, 0, 1)),
    ("head_rear_rgbd", (-0.065, 0.0, 0.005), (0, 1, 0, 0, 0, 1)),
    ("head_right_rgbd", (0.0, -0.105, 0.005), (-1, 0, 0, 0, 0, 1)),
)
PERCEPTION_IMAGE_SIZE = (320, 240)
"""Width and height of the perception images, pixels: a 0.2 m door post 20 m away is
still three pixels wide in the 112-degree cameras."""
#: Every head camera, the robot's own ``head_rgbd`` first (names without the prefix).
HEAD_CAMERAS = ("head_rgbd", *(name for name, _, _ in _SURROUND))


@dataclass(frozen=True)
class Placement:
    """Where a two-rooms instance's tiles and headings are in the MuJoCo world.

    Attributes:
        rows: Rows of the rooms' bounding box.
    """

    rows: int

    @classmethod
    def of(cls, world: TwoRooms) -> Placement:
        """Return the placement of ``world``'s rooms."""
        return cls(max(room.row + room.height for room in world.rooms))

    def arena_tile(self, tile: tuple[int, int]) -> tuple[int, int]:
        """Return the :mod:`scenes.arena` tile ``(col, row)`` of a symbolic tile."""
        return (tile[0], self.rows - 1 - tile[1])

    def centre(self, tile: tuple[int, int]) -> tuple[float, float]:
        """Return the world ``(x, y)`` of a symbolic tile's centre, metres."""
        return tile_centre(*self.arena_tile(tile))

    def corner(self, corner: tuple[int, int]) -> tuple[float, float]:
        """Return the world ``(x, y)`` of the north-west corner of symbolic tile ``corner``."""
        return (corner[0] * TILE_SIZE, (self.rows - corner[1]) * TILE_SIZE)


def heading_degrees(heading: int) -> float:
    """Return the skills' heading (degrees counter-clockwise from +x) of a symbolic one.

    Args:
        heading: 0..7 clockwise from north.
    """
    return float((90 - 45 * heading) % 360)


def wall_segments(world: TwoRooms) -> list[tuple[tuple[int, int], tuple[int, int]]]:
    """Return the walls as segments between tile corners (symbolic corner coordinates).

    Corner ``(i, j)`` is the north-west corner of tile ``(i, j)``. Every edge of either
    room's boundary is a wall, the shared edges once, except the doorway's edge;
    collinear neighbouring edges are merged into one segment.
    """
    edges: set[tuple[tuple[int, int], tuple[int, int]]] = set()
    for room in world.rooms:
        c0, r0, c1, r1 = room.column, room.row, room.column + room.width, room.row + room.height
        edges.update(((c, r0), (c + 1, r0)) for c in range(c0, c1))
        edges.update(((c, r1), (c + 1, r1)) for c in range(c0, c1))
        edges.update(((c0, r), (c0, r + 1)) for r in range(r0, r1))
        edges.update(((c1, r), (c1, r + 1)) for r in range(r0, r1))
    edges.discard(world.door_corners)
    segments: list[tuple[tuple[int, int], tuple[int, int]]] = []
    for along in (0, 1):  # 0: edges running east-west, 1: running north-south
        runs = sorted((a[1 - along], a[along]) for a, b in edges if a[1 - along] == b[1 - along])
        previous: tuple[int, int] | None = None
        for line, at in runs:
            if previous == (line, at - 1):
                segments[-1] = (segments[-1][0], _corner(along, line, at + 1))
            else:
                segments.append((_corner(along, line, at), _corner(along, line, at + 1)))
            previous = (line, at)
    return segments


def _corner(along: int, line: int, at: int) -> tuple[int, int]:
    return (at, line) if along == 0 else (line, at)


def _materials(root: mjcf.RootElement) -> None:
    root.asset.add("material", name="wall", rgba=(0.62, 0.64, 0.68, 1))
    root.asset.add("material", name="pad", rgba=(0.25, 0.45, 0.30, 1))
    for colour, rgb in _RGB.items():
        root.asset.add("material", name=colour, rgba=(*rgb, 1), emission=0.8, specular=0.0)


def _marker(
    body: mjcf.Element,
    name: str,
    xy: tuple[float, float],
    radius: float,
    span: tuple[float, float],
    colour: str,
    solid: bool,
) -> None:
    half = 0.5 * (span[1] - span[0])
    body.add(
        "geom",
        name=name,
        type="cylinder",
        pos=(xy[0], xy[1], span[0] + half),
        size=(radius, half),
        material=colour,
        contype=1 if solid else 0,
        conaffinity=1 if solid else 0,
    )


def add_surround_cameras(robot: mjcf.RootElement) -> None:
    """Add the left, rear and right head cameras the 360-degree view needs.

    With the robot's forward ``head_rgbd`` (58 degrees high, 73 across) they see all
    round. These belong in ``robot_model/robot.xml``; until they land there the scene
    adds them to the head body of the robot it attaches.
    """
    head = robot.find("body", "head")
    for name, pos, xyaxes in _SURROUND:
        head.add("camera", name=name, pos=pos, xyaxes=xyaxes, fovy=SURROUND_FOVY)


def build_scene(world: TwoRooms) -> mjcf.RootElement:
    """Return the MJCF scene of ``world`` with the robot at its start.

    Args:
        world: The two-rooms instance.

    Returns:
        The root element; compile it with :func:`compile_scene`.
    """
    place = Placement.of(world)
    cols = max(room.column + room.width for room in world.rooms)
    root = scene_root("two_rooms", ambient=0.45)
    root.visual.rgba.rangefinder = (1.0, 1.0, 0.1, 0.0)  # rays drawn invisible
    root.visual.quality.offsamples = 0  # one fragment a pixel: colour and depth agree
    add_floor(root, cols, place.rows, light_height=6.0, look=FLOOR)
    _materials(root)
    body = root.worldbody
    for tile, tag in zip(world.tiles, world.tags, strict=True):
        add_tag(body, f"{TAG_PREFIX}{tag}", place.centre(tile), group=4)
    for index, (start, end) in enumerate(wall_segments(world)):
        (x0, y0), (x1, y1) = place.corner(start), place.corner(end)
        half = 0.5 * math.hypot(x1 - x0, y1 - y0) + 0.5 * WALL_THICKNESS
        size = (half, 0.5 * WALL_THICKNESS) if y0 == y1 else (0.5 * WALL_THICKNESS, half)
        body.add(
            "geom",
            name=f"wall_{index}",
            type="box",
            material="wall",
            pos=(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * WALL_HEIGHT),
            size=(*size, 0.5 * WALL_HEIGHT),
        )
    for index, corner in enumerate(world.door_corners):
        _marker(
            body,
            f"door_post_{index}",
            place.corner(corner),
            POST_RADIUS,
            (0.0, POST_HEIGHT),
            DOOR_POST_COLOUR,
            solid=True,
        )
    x, y = place.centre(world.charger)
    body.add(
        "geom",
        name="charger_pad",
        type="box",
        pos=(x, y, 0.002),
        size=(0.45 * TILE_SIZE, 0.45 * TILE_SIZE, 0.002),
        material="pad",
        contype=0,
        conaffinity=0,
    )
    body.add(
        "site", name=CHARGER_TAG, type="cylinder", pos=(x, y, 0.001), size=(0.05, 0.001), group=4
    )
    _marker(body, "charger_lamp", (x, y), LAMP_RADIUS, LAMP_SPAN, CHARGER_COLOUR, solid=False)
    for index, ((column, row), colour) in enumerate(world.leds()):
        cx, cy = place.corner((column, row))
        led = (cx + LED_INSET, cy - LED_INSET)
        _marker(body, f"led_{index}", led, LED_RADIUS, LED_SPAN, colour, solid=False)
    robot = load_robot()
    add_surround_cameras(robot)
    frame = root.attach(robot)
    frame.add("freejoint")
    return root


@dataclass
class CompiledScene:
    """A compiled two-rooms scene.

    Attributes:
        world: The instance it was built for (its rooms; the start may change).
        placement: Tile and heading placement.
        model: The compiled model.
        data: Its simulation data.
    """

    world: TwoRooms
    placement: Placement
    model: mujoco.MjModel
    data: mujoco.MjData

    def blink(self) -> None:
        """Light or darken the LEDs for the simulated time: on for the first half of
        each :data:`LED_BLINK` period (a scene mechanism; perception reads the LED's
        hue, which holds both ways)."""
        period, lit, dark = LED_BLINK
        on = self.data.time % period < 0.5 * period
        for colour in LED_COLOURS:
            self.model.mat_emission[self.model.material(colour).id] = lit if on else dark

    def place_robot(self, tile: tuple[int, int], heading: int) -> None:
        """Reset the simulation with the robot at rest at home on ``tile`` facing ``heading``.

        Resetting is the only time poses are written directly (docs/design.md).
        """
        model, data = self.model, self.data
        mujoco.mj_resetData(model, data)
        x, y = self.placement.centre(tile)
        half_yaw = 0.5 * math.radians(heading_degrees(heading))
        address = model.jnt_qposadr[_free_joint(model)]
        data.qpos[address : address + 7] = (x, y, 0.0, math.cos(half_yaw), 0, 0, math.sin(half_yaw))
        reset_to_home(model, data, ROBOT_PREFIX)


def _free_joint(model: mujoco.MjModel) -> int:
    return int(list(model.jnt_type).index(mujoco.mjtJoint.mjJNT_FREE))


def compile_scene(world: TwoRooms) -> CompiledScene:
    """Build and compile the scene of ``world`` with the robot at its start."""
    model, data = compile_arena(build_scene(world))
    scene = CompiledScene(world, Placement.of(world), model, data)
    scene.place_robot(world.start_tile, world.heading)
    return scene


def same_rooms(first: TwoRooms, second: TwoRooms) -> bool:
    """Whether two instances have the same scene (they may differ in start and heading)."""
    ignore = ("start", "heading")
    one, two = first.to_json(), second.to_json()
    return all(one[key] == two[key] for key in one if key not in ignore)
