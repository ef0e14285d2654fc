"""Perception of the two-rooms feature inputs from the robot's sensors (seed 1.1).

The features themselves are defined once, in :mod:`worlds.two_rooms`
(:func:`~worlds.two_rooms.charge_tile_dir`, :func:`~worlds.two_rooms.doorway_dir`, the
room test :func:`~worlds.two_rooms.in_robot_room`); this module measures their inputs
and calls those functions:

* tile tag: the base RFID reader over the floor tags;
* heading: the IMU orientation, quantised to the 45-degree grid;
* the door posts: the two yellow posts (head cameras + depth). Their axes stand on tile
  corners, so their offsets from the robot's tile centre are odd in half tiles; a post
  hidden behind the other, seen along the wall line, is inferred one tile farther on;
* the charger: ``"under"`` when the base reader senses the charging pad's own tag, else
  the green lamp hanging over the charging tile, rounded to a tile, when the room test
  puts it in the robot's room (a lamp seen through the doorway is in the other room);
* LED colour: the colour of the corner LED in the robot's room (the same room test).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco

from perception.errors import FeatureNotSeenError
from perception.head_views import HeadViews, Marker, MarkerSpec
from perception.rfid import RfidReader
from worlds.two_rooms import (
    ChargerSighting,
    NotADoorwayError,
    PostOffset,
    WallLine,
    charge_tile_dir,
    doorway_dir,
    in_robot_room,
    wall_line,
)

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
    """The two-rooms feature inputs as perceived.

    Attributes:
        tag: Value of the floor tag under the robot.
        heading: Heading 0..7 clockwise from north.
        charger: The charging tile as sensed (:data:`worlds.two_rooms.ChargerSighting`).
        posts: The door posts' offsets, half tiles, sorted.
        led: Colour of the LED in the robot's room.
    """

    tag: str
    heading: int
    charger: ChargerSighting
    posts: tuple[PostOffset, PostOffset]
    led: str

    @property
    def features(self) -> tuple[str, str]:
        """``(ChargeTileDir, DoorwayDir)`` by the world's feature functions."""
        return (charge_tile_dir(self.heading, self.charger), doorway_dir(self.heading, self.posts))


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
        posts = door_posts(self._tiles(markers, self.look.door_post.colour))
        try:
            wall = wall_line(posts)
        except NotADoorwayError as error:
            raise FeatureNotSeenError(str(error)) from None
        return TwoRoomsPercept(
            tag,
            heading,
            self._charger(data, markers, wall),
            posts,
            self._led(markers, wall),
        )

    def _charger(
        self, data: mujoco.MjData, markers: list[Marker], wall: WallLine
    ) -> ChargerSighting:
        """``"under"`` by the pad's tag, else the lamp's tile when it is in the robot's room."""
        if self.charger_reader.read(data) is not None:
            return "under"
        return lamp_tile(self._tiles(markers, self.look.charger_lamp.colour), wall)

    def _led(self, markers: list[Marker], wall: WallLine) -> str:
        """The colour of the one LED in the robot's room."""
        leds = [
            spec.colour
            for spec in self.look.leds
            for t in self._tiles(markers, spec.colour)
            if in_robot_room(wall, t)
        ]
        if len(leds) != 1:
            raise FeatureNotSeenError(f"expected one LED in the robot's room, saw {leds}")
        return leds[0]

    def _tiles(self, markers: list[Marker], colour: str) -> list[tuple[float, float]]:
        """Marker axes of one colour in tile units ``(columns east, rows south)``."""
        size = self.look.tile_size
        return [(m.east / size, -m.north / size) for m in markers if m.colour == colour]


def lamp_tile(sightings: list[tuple[float, float]], wall: WallLine) -> ChargerSighting:
    """The tile of the charger lamp in the robot's room, or ``"other room"``.

    Sightings that fall on one tile are one lamp: a few edge pixels of the lamp, coloured
    like it but with the depth of the wall behind (more often with RGB noise), form a
    cluster of their own.

    Args:
        sightings: Lamp axes seen, tile units ``(columns east, rows south)``.
        wall: The wall line through the door posts.

    Raises:
        FeatureNotSeenError: If lamps are seen on two tiles of the robot's room, or over
            the robot's own tile.
    """
    lamps = {_tile(t) for t in sightings if in_robot_room(wall, t)}
    if len(lamps) > 1:
        raise FeatureNotSeenError(
            f"charger lamps seen on {len(lamps)} tiles of the robot's room: {sorted(lamps)}"
        )
    return lamps.pop() if lamps else "other room"


def _tile(offset: tuple[float, float]) -> tuple[int, int]:
    """Round a tile-unit offset to the tile it falls on; the robot's own tile is excluded.

    Raises:
        FeatureNotSeenError: If it rounds to the robot's tile.
    """
    tile = (round(offset[0]), round(offset[1]))
    if tile == (0, 0):
        raise FeatureNotSeenError(f"a lamp at {offset} is over the robot's own tile")
    return tile


def door_posts(seen: list[tuple[float, float]]) -> tuple[PostOffset, PostOffset]:
    """The two door posts' offsets in half tiles, sorted, from the post axes seen (tiles).

    Seen from far along the wall line (at least twice as far along it as across), the
    nearer post hides the farther one, which then stands one tile farther along the wall.

    Raises:
        FeatureNotSeenError: If no post is seen, more than two are, or one post is seen
            from an angle at which it cannot hide the other.
    """
    doubled = [tuple(2 * math.floor(v) + 1 for v in post) for post in seen]
    if len(doubled) == 1:
        post = doubled[0]
        along = 0 if abs(post[0]) > abs(post[1]) else 1
        if abs(post[along]) < 2 * abs(post[1 - along]):
            raise FeatureNotSeenError(f"one door post at {seen[0]} hides no other")
        hidden = list(post)
        hidden[along] += 2 if hidden[along] > 0 else -2
        doubled.append((hidden[0], hidden[1]))
    if len(doubled) != 2:
        raise FeatureNotSeenError(f"expected the two door posts, saw {len(seen)}")
    first, second = sorted(doubled)
    return ((first[0], first[1]), (second[0], second[1]))
