"""The MuJoCo scene of a keyed-rooms instance (seed 5.6).

Layout (one-metre floor tiles, rooms placed by :func:`worlds.keyed_rooms_layouts.place_rooms`,
symbolic rows growing south as in :mod:`worlds.grid`):

* every floor tile carries an RFID tag (a site ``rfid_tag_k<room>_<x>_<y>`` at its
  centre); the tile beyond the last exit is the outside tile ``rfid_tag_outside``, walled
  on its three other sides;
* walls of :data:`WALL_HEIGHT` around every room, one box per tile edge, open where a
  door is;
* each exit door is a sliding panel (a slide joint with its own position actuator,
  :mod:`scenes.keyed_rooms_doors`) on the far face of the wall, covering an opening of
  :data:`OPENING` between two jambs, and an RFID lock reader (site ``door_reader_<i>``)
  in the door frame on the near side; two painted plates of the door's colour on the
  jambs flank the opening on the near face only, so a door's colour is seen from the
  room it leads out of;
* each key is a small free body of its colour standing on a grey pedestal in a corner of
  its tile (the k-th key of a tile in corner :data:`KEY_CORNERS` ``[k]``), with an RFID tag
  ``rfid_key_<colour>_<index>`` the door readers sense;
* the robot, with a key bin on its base (the keys it picks up go there), the torso lifted
  :data:`TORSO_LIFT`, and four cameras on the base rim (:data:`CORNER_CAMERAS`) looking
  out at the corners of its own tile, where that tile's keys stand.

Colours are paints: each colour name of an instance is painted with its own hue
(:data:`PAINT_HUES`), which is how the cameras tell colours apart.
"""

from __future__ import annotations

import colorsys
import math
from dataclasses import dataclass

import mujoco
from dm_control import mjcf

from robot_model import TILE_SIZE, load_robot
from robot_model.home import ROBOT_PREFIX, reset_to_home
from robot_model.tiles import tile_centre
from scenes.arena import compile_arena
from scenes.errors import SceneError
from scenes.two_rooms import add_surround_cameras, heading_degrees
from skills.arm.grasp_assist import add_assist_welds
from worlds.grid import HEADINGS, STEPS
from worlds.keyed_rooms import KeyedRooms

WALL_HEIGHT = 2.0
"""Height of the walls, metres (the head cameras are about 0.86 m up)."""
WALL_THICKNESS = 0.1
"""Thickness of the walls, metres."""
TAG_PREFIX = "rfid_tag_"
"""Site-name prefix of the floor tags."""
KEY_TAG_PREFIX = "rfid_key_"
"""Site-name prefix of the keys' tags: ``rfid_key_<colour>_<index>``."""
OUTSIDE_TAG = "outside"
"""Tag value of the tile beyond the last exit."""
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
BIN_CENTRE = (0.19, 0.0, 0.235)
"""Centre of the key bin's floor on the robot's base, base frame, metres."""
BIN_HALF = (0.07, 0.11, 0.04)
"""Inner half sizes of the key bin, metres."""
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
DOOR_HEIGHT = 1.2
"""Height of a door panel, metres."""
READER_INSET = 0.1
"""Distance of a door's lock reader from the wall face into the room, metres."""
READER_HEIGHT = BIN_CENTRE[2] + 0.03
"""Height of the lock readers above the floor, metres (that of the keys in the bin)."""
#: OpenCV hues (0..179) the scene paints each colour name with; the cameras classify
#: a pixel's hue to the nearest of these.
PAINT_HUES: dict[str, int] = {
    "red": 0,
    "orange": 13,
    "gold": 26,
    "yellow": 39,
    "brown": 52,
    "green": 65,
    "teal": 78,
    "white": 91,
    "blue": 104,
    "navy": 117,
    "purple": 130,
    "violet": 143,
    "pink": 156,
    "black": 169,
}
PAINT_SATURATION = 0.85
PAINT_VALUE = 0.75


def paint_rgb(colour: str) -> tuple[float, float, float]:
    """Return the RGB (0..1) a colour name is painted with.

    Raises:
        SceneError: For a colour name the scene has no paint for.
    """
    if colour not in PAINT_HUES:
        raise SceneError(
            f"keyed_rooms scene has no paint for colour {colour!r}; "
            f"valid colours: {', '.join(PAINT_HUES)}"
        )
    return colorsys.hsv_to_rgb(PAINT_HUES[colour] / 180.0, PAINT_SATURATION, PAINT_VALUE)


@dataclass(frozen=True)
class Placement:
    """Where an instance's tiles are in the MuJoCo world.

    Attributes:
        offsets: Each room's global ``(column, row)`` offset.
        rows: Rows of the bounding box of the rooms and the outside tile.
        columns: Its columns.
        column0: Global column of the bounding box's west edge.
        row0: Global row of its north edge.
    """

    offsets: tuple[tuple[int, int], ...]
    rows: int
    columns: int
    column0: int
    row0: int

    @classmethod
    def of(cls, world: KeyedRooms) -> Placement:
        """Return the placement of ``world``'s rooms and outside tile."""
        cells = [_outside(world)]
        for room, (c, r) in zip(world.rooms, world.offsets, strict=True):
            cells += [(c, r), (c + room.width - 1, r + room.height - 1)]
        column0, row0 = min(c for c, _ in cells), min(r for _, r in cells)
        rows = max(r for _, r in cells) - row0 + 1
        columns = max(c for c, _ in cells) - column0 + 1
        return cls(world.offsets, rows, columns, column0, row0)

    def global_tile(self, room: int, tile: tuple[int, int]) -> tuple[int, int]:
        """Return the global ``(column, row)`` of a room's 1-based tile."""
        c, r = self.offsets[room]
        return (c + tile[0] - 1, r + tile[1] - 1)

    def arena_tile(self, cell: tuple[int, int]) -> tuple[int, int]:
        """Return the :mod:`scenes.arena` tile of a global cell."""
        return (cell[0] - self.column0, self.rows - 1 - (cell[1] - self.row0))

    def centre(self, cell: tuple[int, int]) -> tuple[float, float]:
        """Return the world ``(x, y)`` of a global cell's centre, metres."""
        return tile_centre(*self.arena_tile(cell))


def _outside(world: KeyedRooms) -> tuple[int, int]:
    """The global cell beyond the last room's exit door."""
    door = world.rooms[-1].exit
    c, r = world.offsets[-1]
    dc, dr = STEPS[HEADINGS.index(door.heading)]
    return (c + door.tile[0] - 1 + dc, r + door.tile[1] - 1 + dr)


def outside_cell(world: KeyedRooms) -> tuple[int, int]:
    """Return the global cell of the outside tile."""
    return _outside(world)


def _materials(root: mjcf.RootElement, colours: set[str]) -> None:
    root.asset.add(
        "texture",
        name="tiles",
        type="2d",
        builtin="checker",
        width=256,
        height=256,
        rgb1=(0.74, 0.72, 0.68),
        rgb2=(0.68, 0.66, 0.62),
        mark="edge",
        markrgb=(0.35, 0.35, 0.35),
    )
    root.asset.add("material", name="floor", texture="tiles", texrepeat=(0.5, 0.5), texuniform=True)
    root.asset.add("material", name="wall", rgba=(0.62, 0.64, 0.68, 1))
    root.asset.add("material", name="door", rgba=(0.50, 0.48, 0.46, 1))
    root.asset.add("material", name="pedestal", rgba=(0.80, 0.80, 0.80, 1))
    for colour in sorted(colours):
        root.asset.add(
            "material", name=f"paint_{colour}", rgba=(*paint_rgb(colour), 1), specular=0.0
        )


def _edge(cell: tuple[int, int], heading: str) -> tuple[tuple[float, float], str]:
    """The midpoint (global cell units, corner coordinates) and axis of a cell's edge."""
    dc, dr = STEPS[HEADINGS.index(heading)]
    x, y = cell[0] + 0.5 + 0.5 * dc, cell[1] + 0.5 + 0.5 * dr
    return (x, y), ("ns" if dc else "ew")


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


def _walls(body: mjcf.Element, world: KeyedRooms, place: Placement) -> None:
    """One wall box per room (and outside tile) edge, except the door edges."""
    openings = set()
    for index, room in enumerate(world.rooms):
        openings.add(_edge(place.global_tile(index, room.exit.tile), room.exit.heading)[0])
    cells = [
        place.global_tile(i, (x, y))
        for i, room in enumerate(world.rooms)
        for x in range(1, room.width + 1)
        for y in range(1, room.height + 1)
    ]
    cells.append(_outside(world))
    occupied = set(cells)
    edges = {}
    for cell in cells:
        for heading in ("N", "E", "S", "W"):
            dc, dr = STEPS[HEADINGS.index(heading)]
            middle, axis = _edge(cell, heading)
            neighbour = (cell[0] + dc, cell[1] + dr)
            same_room = neighbour in occupied and _room_of(world, place, cell) == _room_of(
                world, place, neighbour
            )
            if middle not in openings and not same_room:
                edges[middle] = axis
    for number, (middle, axis) in enumerate(sorted(edges.items())):
        x = (middle[0] - place.column0) * TILE_SIZE
        y = (place.rows - (middle[1] - place.row0)) * TILE_SIZE
        half = 0.5 * TILE_SIZE + 0.5 * WALL_THICKNESS
        size = (0.5 * WALL_THICKNESS, half) if axis == "ns" else (half, 0.5 * WALL_THICKNESS)
        body.add(
            "geom",
            name=f"wall_{number}",
            type="box",
            material="wall",
            pos=(x, y, 0.5 * WALL_HEIGHT),
            size=(*size, 0.5 * WALL_HEIGHT),
        )


def _room_of(world: KeyedRooms, place: Placement, cell: tuple[int, int]) -> int:
    """The room containing a global cell; ``len(rooms)`` for the outside tile."""
    for index, room in enumerate(world.rooms):
        c, r = place.offsets[index]
        if room.contains((cell[0] - c + 1, cell[1] - r + 1)):
            return index
    return len(world.rooms)


def _door(root: mjcf.RootElement, site: DoorSite) -> None:
    """The jambs, the sliding panel and its actuator, the plates and the lock reader."""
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
            pos=(*at(sign * (0.5 * OPENING + PLATE_INSET), face + 0.005), 0.5 * sum(PLATE_SPAN)),
            size=(*flat(0.5 * PLATE_WIDTH, 0.005), 0.5 * (PLATE_SPAN[1] - PLATE_SPAN[0])),
            material=f"paint_{site.colour}",
            contype=0,
            conaffinity=0,
        )
    panel = body.add("body", name=f"door_{site.index}", pos=(*at(0.0, -face - 0.025), 0.0))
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
        size=(*flat(0.5 * OPENING + 0.05, 0.02), 0.5 * DOOR_HEIGHT),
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


def _keys(root: mjcf.RootElement, world: KeyedRooms, place: Placement) -> list[str]:
    """The pedestals and keys; return the key bodies' names."""
    body = root.worldbody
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


def _corner_cameras(robot: mjcf.RootElement) -> None:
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


def _bin(robot: mjcf.RootElement) -> None:
    """The key bin on the robot's base: a floor and four low walls."""
    base = robot.find("body", "base")
    (hx, hy, hz), t = BIN_HALF, 0.005
    holder = base.add("body", name="key_bin", pos=BIN_CENTRE)
    parts = (
        ("floor", (0, 0, 0), (hx, hy, t)),
        ("front", (hx, 0, hz), (t, hy, hz)),
        ("back", (-hx, 0, hz), (t, hy, hz)),
        ("left", (0, hy, hz), (hx, t, hz)),
        ("right", (0, -hy, hz), (hx, t, hz)),
    )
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


def build_scene(world: KeyedRooms) -> mjcf.RootElement:
    """Return the MJCF scene of ``world`` with the robot attached (pose set on reset).

    Raises:
        SceneError: If a colour of the instance has no paint.
    """
    place = Placement.of(world)
    colours = {room.exit.colour for room in world.rooms} | {k.colour for _, k in world.keys}
    root = mjcf.RootElement(model="keyed_rooms")
    root.compiler.angle = "radian"
    root.option.timestep = 0.002
    root.option.integrator = "implicitfast"
    root.option.cone = "elliptic"
    root.option.impratio = 10
    root.size.nconmax = 400
    root.visual.headlight.ambient = (0.45, 0.45, 0.45)
    root.visual.rgba.rangefinder = (1.0, 1.0, 0.1, 0.0)
    root.visual.quality.offsamples = 0
    root.visual.__getattr__("global").offwidth = 1280
    root.visual.__getattr__("global").offheight = 960
    _materials(root, colours)
    body = root.worldbody
    width, depth = place.columns * TILE_SIZE, place.rows * TILE_SIZE
    body.add(
        "geom",
        name="floor",
        type="plane",
        pos=(0.5 * width, 0.5 * depth, 0),
        size=(0.5 * width, 0.5 * depth, 0.1),
        material="floor",
    )
    body.add("light", pos=(0.5 * width, 0.5 * depth, 6.0), dir=(0, 0, -1), castshadow=False)
    for index, room in enumerate(world.rooms):
        for x in range(1, room.width + 1):
            for y in range(1, room.height + 1):
                cx, cy = place.centre(place.global_tile(index, (x, y)))
                body.add(
                    "site",
                    name=f"{TAG_PREFIX}k{index}_{x}_{y}",
                    type="cylinder",
                    pos=(cx, cy, 0.001),
                    size=(0.03, 0.001),
                    group=4,
                )
    ox, oy = place.centre(_outside(world))
    body.add(
        "site",
        name=f"{TAG_PREFIX}{OUTSIDE_TAG}",
        type="cylinder",
        pos=(ox, oy, 0.001),
        size=(0.03, 0.001),
        group=4,
    )
    _walls(body, world, place)
    for site in door_sites(world, place):
        _door(root, site)
    keys = _keys(root, world, place)
    robot = load_robot()
    add_surround_cameras(robot)
    _corner_cameras(robot)
    _bin(robot)
    frame = root.attach(robot)
    frame.add("freejoint")
    add_assist_welds(root, robot, keys)
    return root


@dataclass
class CompiledScene:
    """A compiled keyed-rooms scene.

    Attributes:
        world: The instance it was built for.
        placement: Tile placement.
        model: The compiled model.
        data: Its simulation data.
    """

    world: KeyedRooms
    placement: Placement
    model: mujoco.MjModel
    data: mujoco.MjData

    def reset(self, tile: tuple[int, int], heading: int, room: int = 0) -> None:
        """Reset the simulation: keys on their pedestals, doors shut, the robot at rest on
        ``room``'s ``tile`` facing ``heading`` (0 N, 2 E, 4 S, 6 W), torso lifted.

        Resetting is the only time poses are written directly (docs/design.md).
        """
        model, data = self.model, self.data
        mujoco.mj_resetData(model, data)
        x, y = self.placement.centre(self.placement.global_tile(room, tile))
        half_yaw = 0.5 * math.radians(heading_degrees(heading))
        address = model.jnt_qposadr[_robot_joint(model)]
        data.qpos[address : address + 7] = (x, y, 0.0, math.cos(half_yaw), 0, 0, math.sin(half_yaw))
        reset_to_home(model, data, ROBOT_PREFIX)
        data.qpos[model.joint(ROBOT_PREFIX + "torso_lift").qposadr[0]] = TORSO_LIFT
        data.ctrl[model.actuator(ROBOT_PREFIX + "torso_lift").id] = TORSO_LIFT
        mujoco.mj_forward(model, data)


def _robot_joint(model: mujoco.MjModel) -> int:
    """The robot's free joint (dm_control names it with the robot's prefix)."""
    return model.joint(ROBOT_PREFIX).id


def compile_scene(world: KeyedRooms) -> CompiledScene:
    """Build and compile the scene of ``world`` with the robot at its start."""
    model, data = compile_arena(build_scene(world))
    scene = CompiledScene(world, Placement.of(world), model, data)
    x, y, heading = world.start_pose
    scene.reset((x, y), HEADINGS.index(heading))
    return scene
