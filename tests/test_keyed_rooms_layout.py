"""Where a keyed-rooms instance's tiles, tags and walls are."""

from dm_control import mjcf

from scenes.keyed_rooms_layout import (
    OUTSIDE_TAG,
    TAG_PREFIX,
    WALL_THICKNESS,
    Placement,
    add_floor_tags,
    add_walls,
    outside_cell,
)
from worlds.keyed_rooms import KeyedRooms

ROOM = {
    "rooms": [{"size": [3, 4], "exit": [3, 2, "E", "red"], "entry": None, "keys": [[1, 1, "red"]]}],
    "start": [1, 1, "S"],
}


def test_the_outside_tile_lies_beyond_the_exit_door_and_inside_the_bounding_box() -> None:
    world = KeyedRooms.from_json(ROOM)
    place = Placement.of(world)
    exit_cell = place.global_tile(0, (3, 2))
    assert outside_cell(world) == (exit_cell[0] + 1, exit_cell[1])
    assert (place.columns, place.rows) == (4, 4)


def test_tags_cover_every_tile_and_walls_close_the_room_but_for_the_door_and_outside() -> None:
    world = KeyedRooms.from_json(ROOM)
    root = mjcf.RootElement()
    add_floor_tags(root.worldbody, world, Placement.of(world))
    add_walls(root.worldbody, world, Placement.of(world))
    tags = [s.name for s in root.worldbody.find_all("site") if s.name.startswith(TAG_PREFIX)]
    assert len(tags) == 12 + 1 and f"{TAG_PREFIX}{OUTSIDE_TAG}" in tags
    walls = root.worldbody.find_all("geom")
    # 14 room edges less the door edge, plus the outside tile's three other sides
    assert len(walls) == 14 - 1 + 3
    assert all(min(w.size[:2]) == 0.5 * WALL_THICKNESS for w in walls)
