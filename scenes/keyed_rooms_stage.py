"""The keyed-rooms world acted out by the robot: F/L/R/B by the base, P/D by an arm, NK mental.

``F`` (``B``) facing (backing towards) something within a tile pauses :data:`DOOR_WAIT`
seconds at rest (a door whose readers sense a key of its colour slides open meanwhile), then
drives one tile unless the front (rear) range finder sees a wall or a shut door. ``P`` picks
up every key the cameras see on the robot's tile: for each, a quarter turn first if it
stands behind the robot, a one-hand top-down grasp on its pedestal (GraspAssist), a drop
into the key bin on the base, the arms back to their tucked posture and the turn undone.
``D`` puts back every key lifted from the robot's tile (the robot's record of where it
picked each, and of its colour as seen): the same quarter turn if its pedestal is behind,
the bin camera locates the key of that colour in the bin, a grasp there, a lift clear of
the bin's walls, a put on its pedestal, the arms tucked, the turn undone. ``NK`` moves the
robot's attention to the next key on the floor of its room; nothing moves. Outside the last
room only ``B`` moves the robot (the task is over: ``L`` and ``R`` are refused).

The held keys are sensed, not remembered: an RFID reader under the bin's floor reads every
key tag in the bin (its colour and index), so a key lost from the bin is missed at once.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator, Mapping
from types import MappingProxyType
from typing import Any, ClassVar

import mujoco
import numpy as np

from perception.keyed_rooms import KeyedRoomsPerception, Look, Seen
from perception.keyed_rooms_doors import exit_door
from perception.rfid import AreaReader, RfidReader
from robot_model import TILE_SIZE
from robot_model.home import ROBOT_PREFIX
from robot_model.specs import (
    BACK_RANGEFINDER,
    FOOTPRINT_RADIUS,
    FRONT_RANGEFINDER,
    RANGEFINDER_RADIUS,
)
from scenes.errors import SceneError
from scenes.keyed_rooms import CompiledScene, compile_scene
from scenes.keyed_rooms_doors import DoorLocks
from scenes.keyed_rooms_hands import BinnedKey, KeyHands, then
from scenes.keyed_rooms_keys import KEY_TAG_PREFIX, pedestal_spot
from scenes.keyed_rooms_layout import OUTSIDE_TAG, TAG_PREFIX
from scenes.keyed_rooms_paint import PAINT_HUES
from scenes.keyed_rooms_recentre import recentre
from scenes.keyed_rooms_robot import (
    BIN_CAMERA,
    BIN_HALF,
    BIN_READER,
    BIN_WALL,
    CORNER_CAMERAS,
    END_WALL_HEIGHT,
)
from scenes.stage import Percept
from scenes.two_rooms import HEAD_CAMERAS, heading_degrees
from skills.arm.arms import Arms
from skills.arm.ik import SIDES, HandTarget, top_down_rotation
from skills.base.actions import CLEARANCE_MARGIN
from skills.base.mobile_base import MobileBase, make_mobile_base
from skills.base.pause import Pause
from skills.result import SkillResult, SkillStatus
from worlds.grid import HEADINGS
from worlds.keyed_rooms import OUTSIDE_FEATURES, KeyedRooms, KeyedRoomsConfig, room_features

ACTIONS = ("F", "L", "R", "P", "B", "D")
"""The physical actions the stage has skills for (``B`` and ``D`` reverse ``F`` and ``P``)."""
TURN_STEP = 90.0
"""Turn of one L or R, degrees."""
BASE_TIMESTEP = 0.005
"""Physics timestep while only the base moves (F, L, R, B), seconds: 2.5 times the scene's,
for the same 10 ms control period (:data:`BASE_CONTROL_STEPS`); the arms stay tucked."""
BASE_CONTROL_STEPS = 2
"""Physics steps per control period at :data:`BASE_TIMESTEP`."""
DOOR_WAIT = 0.5
"""Time F waits at rest before sensing ahead when the front range finder sees something
within a tile, seconds (a door opens in about 0.3 s)."""
HEAD_IMAGE_SIZE = (480, 360)
"""Width and height of the head cameras' sensors, pixels: a key 6 m away is still a few
pixels across in the 112-degree cameras."""
HEAD_WINDOW = (150, 210)
"""First row and rows of the head sensors read out (a region of interest): from 29.5 rows
above the horizon (row 179.5: 10 degrees in the 96-degree cameras, 5 in the forward
58-degree one) to the bottom, 58% of the pixels. The cameras look level from 0.855 m, so
keys (0.15 to 0.28 m) lie wholly below the horizon, and door plates (0.3 to 1.6 m) are
seen at any distance over at least their lower 0.55 m; above, nothing the robot looks for
stands."""
CORNER_IMAGE_SIZE = (160, 120)
"""Width and height of the corner cameras' images, pixels (they look 0.3 m away)."""
BIN_IMAGE_SIZE = (160, 120)
"""Width and height of the bin camera's images, pixels (a key's top face is about 15 pixels
across)."""
READY_HAND = (0.36, 0.36, 0.3)
"""Hand position (base frame, y mirrored) of the nominal posture IK retries from, metres."""
HAND_TAG_RANGE = 0.05
"""Read range of a hand's RFID reader: only the tag of the key in the hand, metres."""


class KeyedRoomsStage:
    """The robot in the MuJoCo scene of a keyed-rooms instance."""

    see_through: tuple[str, ...] = ("wall",)
    """Videos draw the walls translucent: the robot, its keys and the door stay in view."""
    video_cameras: tuple[str, ...] = ()
    """No fixed scene camera: videos follow the robot's base."""
    video_view: ClassVar[Mapping[str, float]] = MappingProxyType(
        {"distance": 3.6, "elevation": -68.0, "azimuth": -120.0}
    )
    """The video camera's distance (m), elevation and azimuth (degrees): close behind and
    above the robot, its tile's pedestals and the tiles around it in the frame."""

    every_step: bool = False
    """As a scene mechanism of its arms (:meth:`update`): once per control period."""

    def __init__(self) -> None:
        self.scene: CompiledScene | None = None
        self.perception: KeyedRoomsPerception | None = None
        self.world: KeyedRooms | None = None
        self.locks: DoorLocks | None = None
        self.bin_reader: AreaReader | None = None
        self.observer: Callable[[mujoco.MjData], None] | None = None
        self._base: MobileBase | None = None
        self.hands: KeyHands | None = None
        self._ready: np.ndarray | None = None
        self._tag_readers: dict[str, RfidReader] = {}
        self._held: dict[int, BinnedKey] = {}
        """The robot's record of each key it holds, by index, in the order picked: where
        it stood is the pedestal of the corner where the cameras saw it (a key put back
        where it was seen from a robot a little off its tile's centre could miss the
        pedestal's 6 cm top)."""
        self._focus: int | None = None
        self._room = 0
        self._look: Look | None = None

    # ----------------------------------------------------------------- life
    def close(self) -> None:
        """Free the rendering context."""
        if self.perception is not None:
            self.perception.close()
            self.perception = None

    def reset(self, world: KeyedRooms) -> None:
        """Set the scene up in ``world``'s start configuration (rebuilt for new rooms)."""
        if self.scene is None or _layout(self.scene.world) != _layout(world):
            self.close()
            self.scene = compile_scene(world)
            self.perception = KeyedRoomsPerception(
                self.scene.model,
                ROBOT_PREFIX,
                (
                    (HEAD_CAMERAS, HEAD_IMAGE_SIZE, HEAD_WINDOW),
                    (CORNER_CAMERAS, CORNER_IMAGE_SIZE, None),
                ),
                PAINT_HUES,
                TAG_PREFIX,
                (BIN_CAMERA, BIN_IMAGE_SIZE),
            )
            self.locks = DoorLocks(self.scene.model, tuple(r.exit.colour for r in world.rooms))
            inside = (BIN_HALF[0] - BIN_WALL, BIN_HALF[1] - BIN_WALL)
            self.bin_reader = AreaReader(
                self.scene.model, ROBOT_PREFIX + BIN_READER, inside, END_WALL_HEIGHT, KEY_TAG_PREFIX
            )
            model = self.scene.model
            self._tag_readers = {
                side: RfidReader(model, _hand_reader(side), HAND_TAG_RANGE, KEY_TAG_PREFIX)
                for side in SIDES
            }
            self._ready = None
        self.world = world
        x, y, heading = world.start_pose
        self.place(0, (x, y), HEADINGS.index(heading))

    def place(self, room: int, tile: tuple[int, int], heading: int) -> None:
        """Reset the scene with the robot at rest on ``room``'s ``tile`` facing ``heading``,
        holding nothing, attending to the room's first floor key.

        :meth:`reset` places the robot at the start; the static-placement benchmark
        places it anywhere.

        Args:
            room: 0-based room.
            tile: 1-based ``(x, y)`` tile of the room.
            heading: 0 N, 2 E, 4 S or 6 W.
        """
        scene = self.scene
        scene.reset(tile, heading, room)
        self.locks.reset()
        cell = scene.placement.global_tile(room, tile)
        self._base = make_mobile_base(
            scene.model,
            scene.data,
            scene.placement.arena_tile(cell),
            heading_degrees(heading),
            TURN_STEP,
            observer=self.update,
        )
        arms = Arms(scene.model, scene.data, ROBOT_PREFIX, (self,))
        tucked = arms.io.joint_positions().copy()
        if self._ready is None:
            seed = np.array([-0.5, 0.0, 0.0, -1.2, 0.0, 1.7, 0.0] * 2)
            hx, hy, hz = READY_HAND
            targets = {
                side: HandTarget(np.array([hx, sign * hy, hz]), top_down_rotation(np.pi / 2))
                for side, sign in zip(SIDES, (1.0, -1.0), strict=True)
            }
            self._ready = arms.kinematics.solve(targets, seed)
        arms.nominal_posture = self._ready
        self.hands = KeyHands(
            arms, self._base, self.perception, scene.data, tucked, self._ready, self._tag_readers
        )
        self._held, self._room = {}, room
        self._look = None
        floor = self._floor_keys()
        self._focus = floor[0] if floor else None

    def update(self, data: mujoco.MjData) -> None:
        """The scene mechanisms of one control period (the arms call it too)."""
        self.locks.update(data)
        if self.observer is not None:
            self.observer(data)

    # -------------------------------------------------------------- actions
    def act(self, action: str) -> SkillResult:
        """Run the skill of ``action`` (one of :data:`ACTIONS`).

        Raises:
            SceneError: For an unknown action.
        """
        self._look = None
        if action not in ACTIONS:
            raise SceneError(
                f"keyed_rooms stage has no skill for {action!r}; valid: {', '.join(ACTIONS)}"
            )
        if action in ("L", "R") and self._perceived_room() == len(self.world.rooms):
            return SkillResult(SkillStatus.REFUSED, "outside: the task is over", 0.0, 0)
        if action in ("L", "R"):
            with self._coarse_steps():
                return self._base.actions.act(action)
        if action in ("F", "B"):
            with self._coarse_steps():
                return self._move(action)
        if action == "P":
            return self._pick()
        return self._put_down()

    @contextlib.contextmanager
    def _coarse_steps(self) -> Iterator[None]:
        """Step the physics at :data:`BASE_TIMESTEP` (the same control period) while only the
        base moves; the arm skills keep the scene's finer timestep."""
        model, runner = self.scene.model, self._base.runner
        fine = (model.opt.timestep, runner.control_steps)
        model.opt.timestep, runner.control_steps = BASE_TIMESTEP, BASE_CONTROL_STEPS
        try:
            yield
        finally:
            model.opt.timestep, runner.control_steps = fine

    def _move(self, action: str) -> SkillResult:
        """F or B: wait for a door if something is within a tile that way, then drive."""
        waited = SkillResult(SkillStatus.DONE, "", 0.0, 0)
        sensor = FRONT_RANGEFINDER if action == "F" else BACK_RANGEFINDER
        reading = self._base.base_io.range(sensor)
        blocked = TILE_SIZE + FOOTPRINT_RADIUS + CLEARANCE_MARGIN - RANGEFINDER_RADIUS
        if 0.0 <= reading < blocked:  # the move would refuse: give a door time to open
            waited = self._base.runner.run(Pause(self._base, DOOR_WAIT))
        result = self._base.actions.act(action)
        room = self._perceived_room()
        if result.done and room != self._room:
            self._room = room
            floor = self._floor_keys()
            self._focus = floor[0] if floor else None
        return then(waited, result)

    def _pick(self) -> SkillResult:
        if self._perceived_room() == len(self.world.rooms):
            return SkillResult(SkillStatus.REFUSED, "no key outside", 0.0, 0)
        here = self._tile_keys_seen()
        if not here:
            return SkillResult(SkillStatus.REFUSED, "no key seen on the robot's tile", 0.0, 0)
        total = self._recentre(here)
        if not total.done:
            return total
        if total.steps:
            here = self._tile_keys_seen()
            if not here:
                lost = SkillResult(SkillStatus.FAILED, "no key seen after re-centring", 0.0, 0)
                return then(total, lost)
        for index, seen in here:
            result = self.hands.pick(seen.east, seen.north)
            total = then(total, result)
            if not result.done:
                return total
            tag = f"{seen.colour}_{index}"
            stood = pedestal_spot(seen.east, seen.north)
            self._held[index] = BinnedKey(seen.colour, tag, stood, self.hands.dropped_at)
        self._look = None
        if self._focus in {index for index, _ in here}:
            self._focus = self._next_floor_key(self._focus)
        return total

    def _tile_keys_seen(self) -> list[tuple[int, Seen]]:
        """The keys seen on the pedestals of the robot's tile, with their indices."""
        return [(index, seen) for index, seen in self._floor_seen() if _offset(seen) == (0, 0)]

    def _recentre(self, here: list[tuple[int, Seen]]) -> SkillResult:
        """Drive back to the tile's centre if its keys ``here`` put the robot off it
        (:mod:`scenes.keyed_rooms_recentre`); the last look is dropped if the base moved."""
        moved = recentre(self._base, [(seen.east, seen.north) for _, seen in here])
        if moved is None:
            return SkillResult(SkillStatus.DONE, "", 0.0, 0)
        self._look = None
        return moved

    def _put_down(self) -> SkillResult:
        """D: put every key lifted from the robot's tile back on its pedestal."""
        room = self._perceived_room()
        if room == len(self.world.rooms):
            return SkillResult(SkillStatus.REFUSED, "no pedestal outside", 0.0, 0)
        tile = self._tile()
        here = [k for k in sorted(self._held) if self.world.keys[k][0] == room]
        here = [k for k in here if self.world.keys[k][1].tile == tile]
        if not here:
            return SkillResult(SkillStatus.REFUSED, "no key lifted from this tile held", 0.0, 0)
        total = self._recentre(self._tile_keys_seen())
        if not total.done:
            return total
        for index in reversed(here):  # the last picked first: it lies on top of a pile
            result = self.hands.put_back(self._held[index])
            total = then(total, result)
            if not result.done:
                return total
            del self._held[index]
        self._look = None
        if self._focus is None:
            self._focus = here[0]
        return total

    def focus(self, action: str) -> SkillResult:
        """``NK``: attend to the next key on the room's floor (nothing moves).

        Raises:
            SceneError: For any other action.
        """
        if action != "NK":
            raise SceneError(f"keyed_rooms has no focus action {action!r}; valid: NK")
        self._focus = self._next_floor_key(self._focus)
        return SkillResult(SkillStatus.DONE, "", 0.0, 0)

    # ----------------------------------------------------------- perception
    def _seen(self) -> Look:
        if self._look is None:
            self._look = self.perception.look(self.scene.data)
        return self._look

    def _perceived_room(self) -> int:
        tag = self.perception.tag(self.scene.data)
        return len(self.world.rooms) if tag == OUTSIDE_TAG else int(tag[1:].split("_")[0])

    def _tile(self) -> tuple[int, int]:
        tag = self.perception.tag(self.scene.data)
        if tag == OUTSIDE_TAG:
            return (0, 0)
        _, x, y = tag[1:].split("_")
        return (int(x), int(y))

    def _floor_seen(self) -> list[tuple[int, Any]]:
        """The keys seen on the floor of the robot's room, matched to the instance's keys
        by room, tile and colour (the robot's map of where its keys stood)."""
        room = self._perceived_room()
        if room == len(self.world.rooms):
            return []
        tile = self._tile()
        free = [k for k, (r, _) in enumerate(self.world.keys) if r == room and k not in self._held]
        matched = []
        for seen in self._seen().keys:
            if not self._in_room(room, tile, seen):
                continue  # seen through an open door
            dx, dy = _offset(seen)
            where = (tile[0] + dx, tile[1] + dy)
            for k in free:
                key = self.world.keys[k][1]
                if key.tile == where and key.colour == seen.colour:
                    matched.append((k, seen))
                    free.remove(k)
                    break
            else:
                matched.append((-1, seen))
        return sorted(matched, key=lambda item: item[0])

    def _in_room(self, room: int, tile: tuple[int, int], seen: Any) -> bool:
        """Whether a thing seen from ``tile`` stands on a tile of ``room``."""
        dx, dy = _offset(seen)
        return self.world.rooms[room].contains((tile[0] + dx, tile[1] + dy))

    def _floor_keys(self) -> list[int]:
        return [k for k, _ in self._floor_seen() if k >= 0]

    def _next_floor_key(self, after: int | None) -> int | None:
        floor = self._floor_keys()
        if not floor:
            return None
        later = [k for k in floor if after is not None and k > after]
        return later[0] if later else floor[0]

    def _door(self) -> tuple[tuple[int, int], int, str] | None:
        """The exit door of the robot's room, from the plates seen and the robot's map of
        the room: its size and its entry (:func:`perception.keyed_rooms_doors.exit_door`)."""
        layout = self.world.rooms[self._perceived_room()]
        entry = layout.entry
        back = None if entry is None else (entry.tile, (HEADINGS.index(entry.heading) + 4) % 8)
        size = (layout.width, layout.height)
        return exit_door(self._seen().plates, size, self._tile(), back)

    def perceive(self) -> Percept[KeyedRoomsConfig]:
        """Return the perceived configuration, quantities and features."""
        data = self.scene.data
        room = self._perceived_room()
        tags = [value.rsplit("_", 1) for value in self.bin_reader.read(data)]
        held = tuple(sorted(int(index) for _, index in tags))
        colours = frozenset(colour for colour, _ in tags)
        if room == len(self.world.rooms):
            config = KeyedRoomsConfig(room, (0, 0), 0, held, None)
            quantities = {"tile": OUTSIDE_TAG, "held": tuple(sorted(colours))}
            return Percept(config, quantities, OUTSIDE_FEATURES)
        tile, heading = self._tile(), self.perception.heading(data)
        floor = self._floor_seen()
        door = self._door()
        focused = None
        for k, seen in floor:
            if k == self._focus:
                focused = (_offset(seen), seen.colour)
        config = KeyedRoomsConfig(room, tile, heading, held, self._focus)
        quantities = {
            "tile": f"k{room}_{tile[0]}_{tile[1]}",
            "heading": HEADINGS[heading],
            "door": door,
            "floor keys": tuple(sorted((_offset(seen), seen.colour) for _, seen in floor)),
            "held": tuple(sorted(colours)),
            "focused": focused,
        }
        features = room_features(heading, door, colours, focused) if door else ()
        return Percept(config, quantities, features)

    def expected(self, config: KeyedRoomsConfig) -> Percept[KeyedRoomsConfig]:
        """Return what the robot should perceive in ``config``, shaped as :meth:`perceive`."""
        world = self.world
        colours = tuple(sorted(world.held_colours(config)))
        if world.is_goal(config):
            return Percept(config, {"tile": OUTSIDE_TAG, "held": colours}, OUTSIDE_FEATURES)
        room = world.rooms[config.room]
        x, y = config.tile
        floor = [
            (world.keys[k][1].tile, world.keys[k][1].colour)
            for k, (r, _) in enumerate(world.keys)
            if r == config.room and k not in config.held
        ]
        focused = None
        if config.focus is not None:
            key = world.keys[config.focus][1]
            focused = ((key.tile[0] - x, key.tile[1] - y), key.colour)
        door = (
            (room.exit.tile[0] - x, room.exit.tile[1] - y),
            HEADINGS.index(room.exit.heading),
            room.exit.colour,
        )
        quantities = {
            "tile": f"k{config.room}_{x}_{y}",
            "heading": HEADINGS[config.heading],
            "door": door,
            "floor keys": tuple(sorted(((t[0] - x, t[1] - y), c) for t, c in floor)),
            "held": colours,
            "focused": focused,
        }
        return Percept(config, quantities, world.features(config))


def _layout(world: KeyedRooms) -> list[Any]:
    """What the scene depends on: the rooms (not the start)."""
    return world.to_json()["rooms"]


def _offset(seen: Any) -> tuple[int, int]:
    """A seen key's tile, as a whole-tile vector from the robot's tile."""
    east, south = seen.tile_offset(TILE_SIZE)
    return (round(east), round(south))


def _hand_reader(side: str) -> str:
    """Name of the RFID reader site in ``side``'s hand."""
    return f"{ROBOT_PREFIX}{side}_hand_rfid_reader"
