"""The MuJoCo scene of a keyed-rooms instance (seed 5.6), assembled from its parts.

* floor tiles with their RFID tags and the walls: :mod:`scenes.keyed_rooms_layout`;
* the exit doors (sliding panels, colour plates, lock readers):
  :mod:`scenes.keyed_rooms_door_frame`, their locks :mod:`scenes.keyed_rooms_doors`;
* the keys on their pedestals: :mod:`scenes.keyed_rooms_keys`;
* the robot's key bin and corner cameras: :mod:`scenes.keyed_rooms_robot`;
* the paints that tell colours apart: :mod:`scenes.keyed_rooms_paint`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
from dm_control import mjcf

from robot_model import TILE_SIZE, load_robot
from robot_model.home import ROBOT_PREFIX, reset_to_home
from scenes.arena import compile_arena
from scenes.keyed_rooms_door_frame import add_door, door_sites
from scenes.keyed_rooms_keys import add_keys
from scenes.keyed_rooms_layout import Placement, add_floor_tags, add_walls
from scenes.keyed_rooms_paint import add_materials
from scenes.keyed_rooms_robot import TORSO_LIFT, add_corner_cameras, add_key_bin
from scenes.two_rooms import add_surround_cameras, heading_degrees
from skills.arm.grasp_assist import add_assist_welds
from worlds.grid import HEADINGS
from worlds.keyed_rooms import KeyedRooms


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
    add_materials(root, colours)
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
    add_floor_tags(body, world, place)
    add_walls(body, world, place)
    for site in door_sites(world, place):
        add_door(root, site)
    keys = add_keys(body, world, place)
    robot = load_robot()
    add_surround_cameras(robot)
    add_corner_cameras(robot)
    add_key_bin(robot)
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
    """Build and compile the scene of ``world`` with the robot at its start.

    Bodies at rest sleep (MuJoCo's sleeping islands): the keys on their pedestals cost
    no contact solving until a hand or another body touches them.
    """
    model, data = compile_arena(build_scene(world))
    model.opt.enableflags |= int(mujoco.mjtEnableBit.mjENBL_SLEEP)
    scene = CompiledScene(world, Placement.of(world), model, data)
    x, y, heading = world.start_pose
    scene.reset((x, y), HEADINGS.index(heading))
    return scene
