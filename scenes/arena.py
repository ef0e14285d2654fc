"""A tiled floor arena with RFID tags, optional walls, and the robot attached on a tile.

Grid convention: tile ``(col, row)`` covers ``[col, col + 1] x [row, row + 1]`` tiles of
``TILE_SIZE`` metres, so its centre is at ``((col + 0.5) * TILE_SIZE, (row + 0.5) * TILE_SIZE)``
in the world frame. Headings are in degrees, counter-clockwise from the world +x axis. Walls
stand on tile edges, centred on the edge line; a wall endpoint is a tile corner ``(x, y)`` given
in tile units (integers).
"""

import dataclasses
import math

import mujoco
from dm_control import mjcf

from robot_model import TILE_SIZE, load_robot
from robot_model.home import ROBOT_PREFIX, reset_to_home
from robot_model.tiles import tile_centre

WALL_THICKNESS: float = 0.1
"""Thickness of every wall, in metres; a wall face is half of it away from its tile edge."""

WALL_HEIGHT: float = 0.5
"""Height of every wall, in metres."""


class ArenaError(ValueError):
    """Raised for an arena specification that cannot be built."""


@dataclasses.dataclass(frozen=True)
class WallSegment:
    """An axis-aligned wall along tile edges, between two tile corners.

    Attributes:
        start: First corner ``(x, y)``, in tile units.
        end: Second corner ``(x, y)``, in tile units; shares ``x`` or ``y`` with ``start``.
    """

    start: tuple[int, int]
    end: tuple[int, int]

    def __post_init__(self) -> None:
        (x0, y0), (x1, y1) = self.start, self.end
        if (x0 != x1) == (y0 != y1):
            raise ArenaError(f"wall {self} must be axis-aligned and of non-zero length")


def _add_wall(worldbody: mjcf.Element, name: str, wall: WallSegment) -> None:
    (x0, y0), (x1, y1) = wall.start, wall.end
    half_length = 0.5 * TILE_SIZE * (abs(x1 - x0) + abs(y1 - y0)) + 0.5 * WALL_THICKNESS
    horizontal = y0 == y1
    worldbody.add(
        "geom",
        name=name,
        type="box",
        pos=(0.5 * TILE_SIZE * (x0 + x1), 0.5 * TILE_SIZE * (y0 + y1), 0.5 * WALL_HEIGHT),
        size=(half_length, 0.5 * WALL_THICKNESS, 0.5 * WALL_HEIGHT)
        if horizontal
        else (0.5 * WALL_THICKNESS, half_length, 0.5 * WALL_HEIGHT),
        material="wall",
    )


def scene_root(model: str, ambient: float) -> mjcf.RootElement:
    """Return an empty scene with the physics every scene of the robot uses.

    Angles in radians; 2 ms steps of the implicit-fast integrator; elliptic friction
    cones with an impedance ratio of 10 (grasps hold without slip); a headlight of
    grey ``ambient`` (0 to 1).
    """
    root = mjcf.RootElement(model=model)
    root.compiler.angle = "radian"
    root.option.timestep = 0.002
    root.option.integrator = "implicitfast"
    root.option.cone = "elliptic"
    root.option.impratio = 10
    root.visual.headlight.ambient = (ambient, ambient, ambient)
    return root


@dataclasses.dataclass(frozen=True)
class FloorLook:
    """How the floor's tile texture looks.

    Attributes:
        builtin: MuJoCo's built-in texture, ``"flat"`` or ``"checker"``.
        rgb1: First colour, 0 to 1 each.
        rgb2: Second colour (checker only); ``None`` for MuJoCo's default.
        mark_rgb: Colour of the tile edges.
        tiles_per_texture: Floor tiles one texture image spans along each axis.
    """

    builtin: str
    rgb1: tuple[float, float, float]
    rgb2: tuple[float, float, float] | None
    mark_rgb: tuple[float, float, float]
    tiles_per_texture: int = 1


#: The arena's floor: plain tiles with dark edges.
ARENA_FLOOR = FloorLook("flat", (0.76, 0.74, 0.70), None, (0.3, 0.3, 0.3))


def add_floor(
    root: mjcf.RootElement, cols: int, rows: int, light_height: float, look: FloorLook
) -> None:
    """Add the tiled floor plane over ``cols x rows`` tiles from the origin (texture
    ``tiles``, material ``floor``) and a light ``light_height`` metres above its centre."""
    colours = {"rgb1": look.rgb1} if look.rgb2 is None else {"rgb1": look.rgb1, "rgb2": look.rgb2}
    root.asset.add(
        "texture",
        name="tiles",
        type="2d",
        builtin=look.builtin,
        width=256,
        height=256,
        **colours,
        mark="edge",
        markrgb=look.mark_rgb,
    )
    repeat = (cols / look.tiles_per_texture, rows / look.tiles_per_texture)
    root.asset.add("material", name="floor", texture="tiles", texrepeat=repeat)
    width, depth = cols * TILE_SIZE, rows * TILE_SIZE
    root.worldbody.add("light", pos=(0.5 * width, 0.5 * depth, light_height), dir=(0, 0, -1))
    root.worldbody.add(
        "geom",
        name="floor",
        type="plane",
        pos=(0.5 * width, 0.5 * depth, 0),
        size=(0.5 * width, 0.5 * depth, 0.1),
        material="floor",
    )


def add_tag(body: mjcf.Element, name: str, xy: tuple[float, float], **style: object) -> None:
    """Add an RFID tag: a thin disc site named ``name`` on the floor at ``xy`` (metres);
    ``style`` holds site attributes such as ``material`` or ``group``."""
    body.add("site", name=name, type="cylinder", pos=(*xy, 0.001), size=(0.03, 0.001), **style)


def build_arena(
    cols: int,
    rows: int,
    robot_tile: tuple[int, int] = (0, 0),
    robot_heading_deg: float = 0.0,
    outer_walls: bool = True,
    interior_walls: tuple[WallSegment, ...] = (),
) -> mjcf.RootElement:
    """Builds a ``cols x rows`` tiled arena with the robot standing on one tile.

    Every tile carries an RFID tag, a site named ``tag_<col>_<row>`` lying on the floor at the
    tile centre. The robot is attached through a frame with a free joint, so its elements are
    named with the prefix ``ROBOT_PREFIX``.

    Args:
        cols: Number of tile columns (along world x), at least 1.
        rows: Number of tile rows (along world y), at least 1.
        robot_tile: ``(col, row)`` of the tile the robot starts on.
        robot_heading_deg: Initial robot heading, in degrees counter-clockwise from world +x.
        outer_walls: Whether to surround the arena with walls.
        interior_walls: Extra wall segments on tile edges inside the arena.

    Returns:
        The arena's MJCF root element, with the robot attached.

    Raises:
        ArenaError: If the size is not positive or the robot tile lies outside the arena.
    """
    if cols < 1 or rows < 1:
        raise ArenaError(f"arena size must be positive, got {cols} x {rows}")
    if not (0 <= robot_tile[0] < cols and 0 <= robot_tile[1] < rows):
        raise ArenaError(f"robot tile {robot_tile} lies outside the {cols} x {rows} arena")

    arena = scene_root("arena", ambient=0.4)
    add_floor(arena, cols, rows, light_height=4.0, look=ARENA_FLOOR)
    arena.asset.add("material", name="wall", rgba=(0.55, 0.60, 0.66, 1))
    arena.asset.add("material", name="tag", rgba=(0.9, 0.9, 0.2, 1))
    for col in range(cols):
        for row in range(rows):
            add_tag(arena.worldbody, f"tag_{col}_{row}", tile_centre(col, row), material="tag")

    walls = list(interior_walls)
    if outer_walls:
        walls += [
            WallSegment((0, 0), (cols, 0)),
            WallSegment((0, rows), (cols, rows)),
            WallSegment((0, 0), (0, rows)),
            WallSegment((cols, 0), (cols, rows)),
        ]
    for index, wall in enumerate(walls):
        _add_wall(arena.worldbody, f"wall_{index}", wall)

    x, y = tile_centre(*robot_tile)
    half_yaw = 0.5 * math.radians(robot_heading_deg)
    frame = arena.attach(load_robot())
    frame.pos = (x, y, 0.0)
    frame.quat = (math.cos(half_yaw), 0.0, 0.0, math.sin(half_yaw))
    frame.add("freejoint")
    return arena


def compile_arena(arena: mjcf.RootElement) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """Compiles an arena and puts its robot at the home pose (see ``robot_model.home``).

    Args:
        arena: An arena built by ``build_arena`` (possibly extended).

    Returns:
        The compiled model and its data, forwarded, with the robot at rest.
    """
    model = mujoco.MjModel.from_xml_string(arena.to_xml_string(), arena.get_assets())
    data = mujoco.MjData(model)
    reset_to_home(model, data, ROBOT_PREFIX)
    return model, data


def ground_truth_base_pose(
    model: mujoco.MjModel, data: mujoco.MjData
) -> tuple[float, float, float]:
    """Returns the simulator's true planar pose of the robot base.

    For tests, benchmarks and rendering only: controllers and skills must never use it.

    Args:
        model: Compiled model containing the robot (attached with ``ROBOT_PREFIX``).
        data: Its data, after ``mj_forward`` or ``mj_step``.

    Returns:
        ``(x, y, yaw)`` of the base frame in the world, in metres and radians.
    """
    body_id = model.body(f"{ROBOT_PREFIX}base").id
    x, y, _ = data.xpos[body_id]
    rotation = data.xmat[body_id]
    return float(x), float(y), math.atan2(rotation[3], rotation[0])
