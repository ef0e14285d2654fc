"""Perception of the two-rooms features from the robot's sensors (seed 1.1).

Each feature is the symbolic world's definition (:meth:`worlds.two_rooms.TwoRooms.features`)
computed from sensor readings:

* tile tag: the base RFID reader over the floor tags;
* heading: the IMU orientation, quantised to the 45-degree grid;
* the doorway: the two yellow door posts (head cameras + depth). Their axes stand on
  tile corners, so in tile units relative to the robot's tile centre both coordinates are
  half-integers; the wall runs along the axis where the posts differ, the doorway
  tiles lie half a tile either side of the posts' midpoint across it;
* "is it in my room?": a point is in the robot's room when it lies on the robot's side
  of the wall line through the posts (each room is a rectangle on one side of it);
* ChargeTileDir: ``Under`` when the base reader senses the charging pad's own tag, else
  the green lamp hanging over the charging tile, rounded to a tile, when it is in the
  robot's room (a lamp seen through the doorway is in the other room: ``None``);
* DoorwayDir: the doorway tile on the robot's side of the wall, or the one beyond when
  the robot stands on it;
* LED colour: the colour of the corner LED in the robot's room.

Bearings are classified by :func:`worlds.grid.cone_side` on the rounded integer tile
offsets, exactly as the symbolic features are.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco

from perception.errors import FeatureNotSeenError
from perception.head_views import HeadViews, Marker, MarkerSpec
from perception.rfid import RfidReader
from worlds.grid import cone_side

HEADING_TOLERANCE = 15.0
"""Largest IMU yaw error from the 45-degree grid that still reads as a heading, degrees."""


@dataclass(frozen=True)
class TwoRoomsLook:
    """What a scene shows the robot: marker appearance and sensor names.

    Attributes:
        door_post: The door posts.
        charger_lamp: The lamp over the charging tile.
        leds: The room LEDs, one spec per colour.
        tile_tag_prefix: Site-name prefix of the floor tags.
        charger_tag_prefix: Site-name prefix of the charging pad's tag.
        tile_size: Edge of a floor tile, metres.
    """

    door_post: MarkerSpec
    charger_lamp: MarkerSpec
    leds: tuple[MarkerSpec, ...]
    tile_tag_prefix: str
    charger_tag_prefix: str
    tile_size: float


@dataclass(frozen=True)
class TwoRoomsPercept:
    """The two-rooms features as perceived.

    Attributes:
        tag: Value of the floor tag under the robot.
        heading: Heading 0..7 clockwise from north.
        charge: ChargeTileDir: ``"None"``, ``"Front"``, ``"Left"``, ``"Right"`` or ``"Under"``.
        doorway: DoorwayDir: ``"Front"``, ``"Left"`` or ``"Right"``.
        led: Colour of the LED in the robot's room.
    """

    tag: str
    heading: int
    charge: str
    doorway: str
    led: str

    @property
    def features(self) -> tuple[str, str]:
        """``(ChargeTileDir, DoorwayDir)`` in the descriptor table's order."""
        return (self.charge, self.doorway)


class TwoRoomsPerception:
    """Computes :class:`TwoRoomsPercept` from the sensors of a robot in a two-rooms scene.

    Args:
        model: The compiled scene.
        prefix: Name prefix of the robot's elements.
        cameras: Head camera names (without the prefix) that together see all round.
        look: The scene's markers and tags.
        image_size: ``(width, height)`` of the camera images, pixels.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        prefix: str,
        cameras: tuple[str, ...],
        look: TwoRoomsLook,
        image_size: tuple[int, int] = (160, 120),
    ) -> None:
        self.look = look
        self.views = HeadViews(model, prefix, cameras, *image_size)
        reader = prefix + "base_rfid_reader"
        self.tile_reader = RfidReader(model, reader, prefix=look.tile_tag_prefix)
        self.charger_reader = RfidReader(model, reader, prefix=look.charger_tag_prefix)
        self._specs = (look.door_post, look.charger_lamp, *look.leds)

    def close(self) -> None:
        """Free the rendering context."""
        self.views.close()

    def heading(self, data: mujoco.MjData) -> int:
        """Return the heading 0..7 from the IMU yaw.

        Raises:
            FeatureNotSeenError: If the yaw is off the 45-degree grid.
        """
        level = self.views.level(data)
        degrees = math.degrees(math.atan2(level[1, 0], level[0, 0]))
        step = round(degrees / 45.0)
        if abs(degrees - 45.0 * step) > HEADING_TOLERANCE:
            raise FeatureNotSeenError(f"IMU yaw {degrees:.1f} deg is off the 45-degree grid")
        return (2 - step) % 8

    def perceive(self, data: mujoco.MjData) -> TwoRoomsPercept:
        """Read every two-rooms feature from the sensors.

        Raises:
            FeatureNotSeenError: Naming what could not be sensed (no tag under the
                robot, not two door posts, no LED in the room, ...).
        """
        tag = self.tile_reader.read(data)
        if tag is None:
            raise FeatureNotSeenError("no floor RFID tag within the base reader's range")
        heading = self.heading(data)
        markers = self.views.markers(data, self._specs)
        door = Doorway.from_posts(self._tiles(markers, self.look.door_post.colour))
        if self.charger_reader.read(data) is not None:
            charge = "Under"
        else:
            lamps = [t for t in self._tiles(markers, self.look.charger_lamp.colour) if door.mine(t)]
            if len(lamps) > 1:
                raise FeatureNotSeenError(f"{len(lamps)} charger lamps seen in the robot's room")
            charge = cone_side(heading, _tile(lamps[0])) if lamps else "None"
        leds = [
            spec.colour
            for spec in self.look.leds
            for t in self._tiles(markers, spec.colour)
            if door.mine(t)
        ]
        if len(leds) != 1:
            raise FeatureNotSeenError(f"expected one LED in the robot's room, saw {leds}")
        return TwoRoomsPercept(tag, heading, charge, cone_side(heading, door.target()), leds[0])

    def _tiles(self, markers: list[Marker], colour: str) -> list[tuple[float, float]]:
        """Marker axes of one colour in tile units ``(columns east, rows south)``."""
        size = self.look.tile_size
        return [(m.east / size, -m.north / size) for m in markers if m.colour == colour]


def _tile(offset: tuple[float, float]) -> tuple[int, int]:
    """Round a tile-unit offset to the tile it falls on; the robot's own tile is excluded.

    Raises:
        FeatureNotSeenError: If it rounds to the robot's tile.
    """
    tile = (round(offset[0]), round(offset[1]))
    if tile == (0, 0):
        raise FeatureNotSeenError(f"a lamp at {offset} is over the robot's own tile")
    return tile


@dataclass(frozen=True)
class Doorway:
    """The doorway as located from its two posts, in doubled tile units.

    Doubling keeps the half-integer post coordinates exact: post coordinates are odd.

    Attributes:
        across: Axis (0: columns, 1: rows) across the wall.
        wall: Doubled coordinate of the wall line on that axis (odd).
        along: Doubled coordinate of the doorway's centre along the wall (even).
    """

    across: int
    wall: int
    along: int

    @classmethod
    def from_posts(cls, posts: list[tuple[float, float]]) -> Doorway:
        """Locate the doorway from its post axes (tile units).

        Seen from far along the wall line (at least twice as far along it as across),
        the nearer post hides the farther one, which then stands one tile farther
        along the wall.

        Raises:
            FeatureNotSeenError: If no post is seen, one post is seen from an angle at
                which it cannot hide the other, or two posts are not one tile apart on
                a wall line.
        """
        doubled = [tuple(2 * math.floor(v) + 1 for v in post) for post in posts]
        if len(doubled) == 1:
            (a0, a1) = doubled[0]
            along = 0 if abs(a0) > abs(a1) else 1
            if abs(doubled[0][along]) < 2 * abs(doubled[0][1 - along]):
                raise FeatureNotSeenError(f"one door post at {posts[0]} hides no other")
            hidden = list(doubled[0])
            hidden[along] += 2 if hidden[along] > 0 else -2
            doubled.append((hidden[0], hidden[1]))
        if len(doubled) != 2:
            raise FeatureNotSeenError(f"expected the two door posts, saw {len(posts)}")
        (a0, a1), (b0, b1) = doubled
        if a0 == b0 and abs(a1 - b1) == 2:
            return cls(0, a0, (a1 + b1) // 2)
        if a1 == b1 and abs(a0 - b0) == 2:
            return cls(1, a1, (a0 + b0) // 2)
        raise FeatureNotSeenError(f"door posts at {posts} are not one tile apart on a wall")

    def mine(self, point: tuple[float, float]) -> bool:
        """Whether a point (tile units) is on the robot's side of the wall line."""
        return (2 * point[self.across] - self.wall) * -self.wall > 0

    def target(self) -> tuple[int, int]:
        """The doorway tile on the robot's side, or the one beyond when standing on it."""
        step = 1 if self.wall > 0 else -1
        for across in (self.wall - step, self.wall + step):
            doubled = [0, 0]
            doubled[self.across], doubled[1 - self.across] = across, self.along
            if doubled != [0, 0]:
                break
        return (doubled[0] // 2, doubled[1] // 2)
