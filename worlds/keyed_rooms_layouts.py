"""Room layouts of the keyed-rooms world: 2D placement, generation, counts, search.

:func:`place_rooms` lays a sequence of :class:`~worlds.keyed_rooms_room_specs.Room` out in
2D and checks it is physically realisable; :func:`random_rooms` draws one;
:func:`count_room_layouts` counts one room's partial environments (5.6.1);
:func:`fewest_actions` finds an instance's optimal solution length and
:func:`figure_5_9` rebuilds the seed's training environment.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Sequence
from math import comb
from typing import TYPE_CHECKING, Any

import numpy as np

from worlds.errors import InvalidInstanceError
from worlds.grid import HEADINGS, Rect, ahead
from worlds.keyed_rooms_room_specs import MAX_SIDE, OPPOSITE, WALLS, Door, Entry, Key, Room

if TYPE_CHECKING:
    from worlds.keyed_rooms import KeyedRooms

#: Colours of random doors and keys: 5.6.1's red, blue, green (the first three, used
#: for counting), Table 5.24's yellow and purple, Figure 5.9's teal, gold, violet, navy.
COLOURS = ("red", "blue", "green", "yellow", "purple", "teal", "gold", "violet", "navy")


#: The directions a door can be crossed in (the wall it is on, seen from inside).
def place_rooms(rooms: Sequence[Room]) -> tuple[tuple[int, int], ...]:
    """Lay the rooms out in 2D; return each room's offset.

    A room's tile ``(x, y)`` lies at global ``(column, row) = offset + (x - 1, y - 1)``.
    Room 1's offset is ``(0, 0)``; each next room's entry tile is the tile beyond its
    predecessor's exit door.

    Raises:
        InvalidInstanceError: If a room lacks or has a wrong entry, two rooms overlap,
            or the last exit does not lead outside.
    """
    offsets = [(0, 0)]
    rects = [Rect(0, 0, rooms[0].width, rooms[0].height)]
    if rooms[0].entry is not None:
        raise InvalidInstanceError("room 1 has no entry door; its entry must be null")
    for i in range(1, len(rooms) + 1):
        door = rooms[i - 1].exit
        beyond = ahead(_global(offsets[-1], door.tile), HEADINGS.index(door.heading))
        if i == len(rooms):
            if any(rect.contains(beyond) for rect in rects):
                raise InvalidInstanceError("the last room's exit door opens into another room")
            break
        entry = rooms[i].entry
        if entry is None or entry.heading != door.heading:
            raise InvalidInstanceError(
                f"room {i + 1}'s entry must be [x, y, {door.heading!r}], after room {i}'s exit"
            )
        offset = (beyond[0] - entry.tile[0] + 1, beyond[1] - entry.tile[1] + 1)
        rect = Rect(*offset, rooms[i].width, rooms[i].height)
        if any(rect.overlaps(other) for other in rects):
            raise InvalidInstanceError(f"room {i + 1} overlaps an earlier room")
        offsets.append(offset)
        rects.append(rect)
    return tuple(offsets)


def _global(offset: tuple[int, int], tile: tuple[int, int]) -> tuple[int, int]:
    return (offset[0] + tile[0] - 1, offset[1] + tile[1] - 1)


def _wall_tiles(width: int, height: int, wall: str) -> list[tuple[int, int]]:
    if wall in ("N", "S"):
        return [(x, 1 if wall == "N" else height) for x in range(1, width + 1)]
    return [(1 if wall == "W" else width, y) for y in range(1, height + 1)]


def door_positions(width: int, height: int) -> list[tuple[tuple[int, int], str]]:
    """Every door position of a room: a wall tile and the wall (N, E, S, W)."""
    return [(tile, wall) for wall in WALLS for tile in _wall_tiles(width, height, wall)]


def count_room_layouts(room: Any, colours: Sequence[str]) -> int:
    """Count one room's partial environments (5.6.1): doors by enumeration, keys in closed form.

    The rule that reproduces the seed's 884,520 for a 3 x 3 room with red, blue and
    green: an exit door at any wall tile of any wall (12 positions: a corner tile has
    one on each of its walls), an entry door at any wall tile of the three other walls
    (9), an exit colour (3), and a multiset of 1 to 3 keys, each a (tile, colour) pair
    (several keys, even of one colour, may share a tile), with at least one key of the
    exit colour (2,730 per colour): 12 * 9 * 3 * 2730.

    Args:
        room: ``(L, W)``, columns and rows, each 1 to 9.
        colours: The key and door colours.

    Raises:
        InvalidInstanceError: If ``room`` is not two sides of 1 to 9 tiles.
    """
    if not (
        isinstance(room, list | tuple)
        and len(room) == 2
        and all(isinstance(v, int) and 1 <= v <= MAX_SIDE for v in room)
    ):
        raise InvalidInstanceError(f"room {room!r} must be (L, W) with sides 1 to {MAX_SIDE}")
    width, height = room
    positions = door_positions(width, height)
    doors = sum(1 for _, exit_wall in positions for _, wall in positions if wall != exit_wall)
    # Multisets of ``number`` (tile, colour) pairs out of ``pairs``, less those without
    # the exit colour: C(n + k - 1, k) - C(n - tiles + k - 1, k), in closed form.
    tiles = width * height
    pairs = tiles * len(colours)
    key_sets = sum(
        comb(pairs + number - 1, number) - comb(pairs - tiles + number - 1, number)
        for _ in colours
        for number in (1, 2, 3)
    )
    return doors * key_sets


def random_rooms(rng: np.random.Generator, number: int) -> tuple[Room, ...]:
    """Draw ``number`` rooms laid out without overlap (sides 3..5, 1..3 keys).

    Exit doors are drawn uniformly over the allowed wall tiles, entry tiles uniformly
    along the wall the robot comes through; a draw that would overlap an earlier room
    (or, for the last room, open into one) is drawn again.
    """
    while True:
        rooms = _try_rooms(rng, number)
        if rooms is not None:
            return rooms


def _try_rooms(rng: np.random.Generator, number: int) -> tuple[Room, ...] | None:
    sizes = [(int(rng.integers(3, 6)), int(rng.integers(3, 6))) for _ in range(number)]
    entries: list[Entry | None] = [None]
    rects = [Rect(0, 0, *sizes[0])]
    doors: list[Door] = []
    for i in range(number):
        width, height = sizes[i]
        entry = entries[i]
        banned = None if entry is None else OPPOSITE[entry.heading]
        options = [p for p in door_positions(width, height) if p[1] != banned]
        for _ in range(20):
            tile, wall = options[int(rng.integers(len(options)))]
            offset = (rects[i].column, rects[i].row)
            beyond = ahead(_global(offset, tile), HEADINGS.index(wall))
            if i == number - 1:
                if not any(rect.contains(beyond) for rect in rects):
                    break
                continue
            next_width, next_height = sizes[i + 1]
            arrival = _wall_tiles(next_width, next_height, OPPOSITE[wall])
            landing = arrival[int(rng.integers(len(arrival)))]
            rect = Rect(beyond[0] - landing[0] + 1, beyond[1] - landing[1] + 1, *sizes[i + 1])
            if not any(rect.overlaps(other) for other in rects):
                entries.append(Entry(landing, wall))
                rects.append(rect)
                break
        else:
            return None
        doors.append(Door(tile, wall, COLOURS[int(rng.integers(len(COLOURS)))]))
    return tuple(
        Room(*sizes[i], doors[i], entries[i], _random_keys(rng, sizes[i], doors[i].colour))
        for i in range(number)
    )


def _random_keys(
    rng: np.random.Generator, size: tuple[int, int], exit_colour: str
) -> tuple[Key, ...]:
    count = int(rng.integers(1, 4))
    colours = [COLOURS[int(rng.integers(len(COLOURS)))] for _ in range(count)]
    if exit_colour not in colours:
        colours[int(rng.integers(count))] = exit_colour
    return tuple(
        Key((int(rng.integers(1, size[0] + 1)), int(rng.integers(1, size[1] + 1))), colour)
        for colour in colours
    )


def fewest_actions(world: KeyedRooms) -> int | None:
    """The least number of physical actions that takes the robot outside.

    Breadth-first search over ``F``, ``L``, ``R``, ``P``; the focus pointer does not
    change physical transitions and is left out, and keys carried from earlier rooms
    count only by colour (rooms are never re-entered).
    """
    start = world.start()
    key_room = [room for room, _ in world.keys]

    def summary(config: Any) -> tuple[Any, ...]:
        here = tuple(k for k in config.held if key_room[k] == config.room)
        earlier = frozenset(
            world.keys[k][1].colour for k in config.held if key_room[k] < config.room
        )
        return (config.room, config.tile, config.heading, here, earlier)

    seen = {summary(start)}
    frontier: deque[tuple[Any, int]] = deque([(start, 0)])
    while frontier:
        config, depth = frontier.popleft()
        if world.is_goal(config):
            return depth
        for action in ("F", "L", "R", "P"):
            after = world.step(config, action)
            label = summary(after)
            if label not in seen:
                seen.add(label)
                frontier.append((after, depth + 1))
    return None


def figure_5_9() -> tuple[tuple[Room, ...], tuple[int, int, str]]:
    """The rebuilt training environment of Figure 5.9 (the figure is lost).

    Five rooms: the north room (3 x 3, the robot in its centre facing west), a 4 x 4,
    a 3 x 3, a 5 x 5 and a 3 x 3, linked by teal, gold, yellow, violet and navy doors,
    with 14 keys of distinct colours. An optimal solution takes 48 physical actions,
    as 5.6.5 says, and Table 5.26's policy takes exactly those 48. The key order (the
    focus pointer starts on a room's first key) is chosen so that following Table 5.26
    meets all twelve descriptors, so the whole policy can be learned from this one
    environment.

    Returns:
        The rooms and the start ``(x, y, heading)``.
    """
    layout = (
        ((3, 3), (1, 3, "S", "teal"), None, ((2, 1, "teal"), (2, 3, "blue"))),
        (
            (4, 4),
            (4, 2, "E", "gold"),
            (1, 1, "S"),
            ((1, 1, "black"), (4, 1, "gold"), (3, 3, "orange")),
        ),
        (
            (3, 3),
            (3, 3, "S", "yellow"),
            (1, 1, "E"),
            ((2, 3, "yellow"), (3, 1, "white"), (1, 2, "purple")),
        ),
        (
            (5, 5),
            (1, 2, "W", "violet"),
            (2, 1, "S"),
            ((5, 5, "brown"), (1, 1, "green"), (2, 5, "violet")),
        ),
        (
            (3, 3),
            (2, 1, "N", "navy"),
            (3, 1, "W"),
            ((2, 2, "pink"), (3, 3, "red"), (1, 1, "navy")),
        ),
    )
    rooms = tuple(
        Room(
            *size,
            Door((door[0], door[1]), door[2], door[3]),
            None if entry is None else Entry((entry[0], entry[1]), entry[2]),
            tuple(Key((x, y), colour) for x, y, colour in keys),
        )
        for size, door, entry, keys in layout
    )
    return rooms, (2, 2, "W")
