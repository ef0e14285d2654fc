"""The two-rooms world acted out by the robot: skills for F/L/R, perception for state.

A :class:`TwoRoomsStage` owns the compiled scene of one set of rooms, the robot's base
skill stack and its perception. :class:`scenes.physical_env.PhysicalEnv` drives it and
compares what it perceives with the symbolic prediction.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import mujoco

from perception.two_rooms import TwoRoomsPercept, TwoRoomsPerception
from robot_model.home import ROBOT_PREFIX
from scenes.errors import BeyondSceneError, NoFocusActionsError
from scenes.stage import Percept
from scenes.two_rooms import (
    CHARGER_COLOUR,
    HEAD_CAMERAS,
    LOOK,
    PERCEPTION_IMAGE_SIZE,
    CompiledScene,
    compile_scene,
    heading_degrees,
    same_rooms,
)
from skills.base.mobile_base import MobileBase, make_mobile_base
from skills.base.tag_fix import FloorTags
from skills.result import SkillResult
from worlds.grid import HEADINGS
from worlds.two_rooms import TwoRooms, TwoRoomsConfig

#: Turn of one L or R, degrees.
TURN_STEP = 45.0
#: The longest room side, tiles, whose scene the robot perceives everywhere: from the far
#: corner of 29-tile rooms the head cameras no longer resolve the two door posts along
#: the wall (measured; the symbolic model takes up to 30).
MAX_PERCEIVED_SIDE = 28


class TwoRoomsStage:
    """The robot in the MuJoCo scene of a two-rooms instance.

    Scenes are rebuilt only when the rooms change; a new start in the same rooms resets
    the simulation and writes the robot's start pose.
    """

    see_through: tuple[str, ...] = (CHARGER_COLOUR,)
    """Materials videos draw translucent: the lamp over the charger would hide the robot."""
    video_cameras: tuple[str, ...] = ()
    """No fixed scene camera: videos follow the robot's base."""

    def __init__(self) -> None:
        self.scene: CompiledScene | None = None
        self.perception: TwoRoomsPerception | None = None
        self.world: TwoRooms | None = None
        self._tags: dict[str, tuple[int, int]] = {}
        self._base: MobileBase | None = None
        self.observer: Callable[[mujoco.MjData], None] | None = None
        """Called after every control period of a skill (videos record through it)."""

    def close(self) -> None:
        """Free the rendering context."""
        if self.perception is not None:
            self.perception.close()
            self.perception = None

    def check(self, world: TwoRooms) -> None:
        """Check that the robot can perceive ``world`` in its scene.

        Raises:
            BeyondSceneError: If a room side exceeds :data:`MAX_PERCEIVED_SIDE`.
        """
        if world.size() > MAX_PERCEIVED_SIDE:
            raise BeyondSceneError(
                f"two_rooms rooms with a side of {world.size()} tiles are beyond what the "
                "robot's head cameras resolve in the MuJoCo scene (the door posts, from "
                f"the far corner); valid: sides up to {MAX_PERCEIVED_SIDE} tiles"
            )

    def reset(self, world: TwoRooms) -> None:
        """Set the robot down at ``world``'s start tile and heading.

        Raises:
            BeyondSceneError: If a room side exceeds :data:`MAX_PERCEIVED_SIDE`.
        """
        self.check(world)
        if self.scene is None or not same_rooms(self.scene.world, world):
            self.close()
            self.scene = compile_scene(world)
            self.perception = TwoRoomsPerception(
                self.scene.model, ROBOT_PREFIX, HEAD_CAMERAS, LOOK, PERCEPTION_IMAGE_SIZE
            )
        else:
            self.scene.place_robot(world.start_tile, world.heading)
        self.world = world
        self._tags = dict(zip(world.tags, world.tiles, strict=True))
        self._base = make_mobile_base(
            self.scene.model,
            self.scene.data,
            self.scene.placement.arena_tile(world.start_tile),
            heading_degrees(world.heading),
            TURN_STEP,
            observer=self._observe,
            tags=FloorTags(self._read_tile, self._tag_radius()),
        )

    def _read_tile(self) -> tuple[int, int] | None:
        """The arena tile whose tag the base's reader reads, or ``None``."""
        tile = self._tags.get(self.perception.tile_reader.read(self.scene.data))
        return None if tile is None else self.scene.placement.arena_tile(tile)

    def _tag_radius(self) -> float:
        """The base reader's read range on the floor around a tile tag, metres (from the
        reader's range and its height above the tags, the robot's and the floor's design)."""
        reader = self.perception.tile_reader
        model = self.scene.model
        height = model.site_pos[reader.reader][2] - model.site_pos[reader.tag_sites[0]][2]
        return math.sqrt(reader.read_range**2 - height**2)

    def _observe(self, data: mujoco.MjData) -> None:
        if self.observer is not None:
            self.scene.blink()
            self.observer(data)

    def act(self, action: str) -> SkillResult:
        """Run the skill of ``action`` (``F``, ``L`` or ``R``)."""
        return self._base.actions.act(action)

    def focus(self, action: str) -> SkillResult:
        """two_rooms has no focus actions.

        Raises:
            NoFocusActionsError: Always.
        """
        raise NoFocusActionsError(f"two_rooms has no focus action {action!r}")

    def perceive(self) -> Percept[TwoRoomsConfig]:
        """Return the perceived configuration, feature inputs and features."""
        self.scene.blink()
        seen = self.perception.perceive(self.scene.data)
        return _percept(self._tags.get(seen.tag), seen)

    def expected(self, config: TwoRoomsConfig) -> Percept[TwoRoomsConfig]:
        """Return what the robot should perceive in ``config``, shaped as :meth:`perceive`."""
        world = self.world
        posts = world.door_posts(config.tile)
        should = TwoRoomsPercept(
            tag=dict(world.propositional(config))["Tile"],
            heading=config.heading,
            charger=world.charger_sighting(config.tile, posts),
            posts=posts,
            led=world.leds()[world.room_of(config.tile)][1],
        )
        return _percept(config.tile, should)


def _percept(tile: tuple[int, int] | None, seen: TwoRoomsPercept) -> Percept[TwoRoomsConfig]:
    """The stage's percept of the robot on ``tile`` that senses ``seen``; its features
    come from the world's feature functions (:attr:`TwoRoomsPercept.features`)."""
    quantities = {
        "tile": f"{seen.tag} {tile}",
        "heading": HEADINGS[seen.heading],
        "charger": seen.charger,
        "door posts": seen.posts,
        "LED": seen.led,
    }
    return Percept(TwoRoomsConfig(tile, seen.heading), quantities, seen.features)
