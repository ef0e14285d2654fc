"""Finding a keyed room's exit door from the plates seen: the plates' walls, a heading error,
the previous room's plates beyond the entry."""

import math

from perception.keyed_rooms import Seen
from perception.keyed_rooms_doors import door_from_plates, exit_door, walls_near


def test_two_plates_on_an_east_wall_locate_the_door_tile_and_its_heading() -> None:
    # plates 0.425 tiles either side of the opening, on the face 0.44 tiles from the robot
    assert door_from_plates((0.44, -0.425), (0.44, 0.425)) == ((0, 0), 2)
    assert door_from_plates((2.44, 0.575), (2.44, 1.425)) == ((2, 1), 2)


def test_plates_on_north_south_and_west_walls_give_those_headings() -> None:
    assert door_from_plates((-0.425, -1.44), (0.425, -1.44)) == ((0, -1), 0)
    assert door_from_plates((0.575, 0.44), (1.425, 0.44)) == ((1, 0), 4)
    assert door_from_plates((-3.44, -0.425), (-3.44, 0.425)) == ((-3, 0), 6)


def test_a_point_by_a_corner_is_in_the_bands_of_both_its_walls_and_the_middle_in_none() -> None:
    assert walls_near((0.6, 0.55), (3, 3)) == {0, 6}
    assert walls_near((3.45, 2.0), (3, 3)) == {2}
    assert walls_near((2.0, 2.0), (3, 3)) == frozenset()


def test_a_plate_pushed_past_its_walls_end_stays_in_its_band_as_past_its_start() -> None:
    # the plates of a door on a wall's last tile, one pushed 0.2 tiles along by a heading
    # error: past the wall's start or its end, it stays in the band of its own wall
    assert walls_near((0.3, 0.55), (3, 3)) == {0, 6}
    assert walls_near((3.7, 0.55), (3, 3)) == {0, 2}
    assert walls_near((0.55, 3.7), (3, 3)) == {4, 6}
    assert walls_near((3.9, 0.55), (3, 3)) == frozenset()  # past the band of either wall
    # from tile (2, 1), the door north of tile (3, 1), its far plate pushed 0.2 tiles east
    plates = [_plate("red", 0.575, -0.44), _plate("red", 1.625, -0.44)]
    assert exit_door(plates, (3, 3), (2, 1), None) == ((1, 0), 0, "red")


def _plate(colour: str, east: float, south: float, turn: float = 0.0) -> Seen:
    """A plate at ``(east, south)`` tiles from the robot (1 m tiles), seen with the IMU's
    heading ``turn`` radians off: the robot sees it turned by that angle about itself."""
    north = -south
    cos, sin = math.cos(turn), math.sin(turn)
    return Seen(colour, cos * east - sin * north, sin * east + cos * north)


ROOM = (5, 4)
"""The second room of a two-room instance: its exit south of tile (2, 4), its entry at tile
(2, 1) from the north (the previous room's exit, blue)."""
ENTRY = ((2, 1), 0)
TEAL = (_plate("teal", -2.575, 3.42), _plate("teal", -3.425, 3.42))
"""The exit door's plates seen from tile (5, 1): 4.6 m away, their faces 0.08 m inside the
south wall's line."""
BLUE = (_plate("blue", -2.575, -0.58), _plate("blue", -3.425, -0.58))
"""The previous room's exit plates, 0.08 m beyond the north wall's line by the entry."""


def test_the_exit_door_is_found_with_and_without_a_two_degree_heading_error() -> None:
    expected = ((-3, 3), 4, "teal")
    assert exit_door(TEAL, ROOM, (5, 1), ENTRY) == expected
    for degrees in (2.0, -2.0):
        turn = math.radians(degrees)
        turned = [_plate("teal", -2.575, 3.42, turn), _plate("teal", -3.425, 3.42, turn)]
        assert exit_door(turned, ROOM, (5, 1), ENTRY) == expected
    # turned by +2 degrees, the far plate is seen beyond the wall line, its tile outside
    assert -_plate("teal", -3.425, 3.42, math.radians(2.0)).north > 3.5


def test_the_previous_rooms_plates_beyond_the_entry_are_not_an_exit() -> None:
    assert exit_door((*TEAL, *BLUE), ROOM, (5, 1), ENTRY) == ((-3, 3), 4, "teal")
    assert exit_door(BLUE, ROOM, (5, 1), ENTRY) is None


def test_a_far_plate_seen_as_two_clusters_along_the_ray_still_gives_one_door() -> None:
    # the benchmark's second mismatch: from tile (1, 1) of a 4 x 5 room facing east, the
    # exit door south of tile (3, 5); its west plate seen twice, 0.15 m apart
    plates = (
        Seen("red", 1.5868, -4.3997),
        Seen("red", 1.5821, -4.5534),
        Seen("red", 2.4136, -4.3946),
    )
    assert exit_door(plates, (4, 5), (1, 1), None) == ((2, 4), 4, "red")


def test_plates_on_two_walls_or_away_from_any_wall_are_no_door() -> None:
    corner = (_plate("red", -4.4, 0.5), _plate("red", -3.6, -0.4))  # west wall, north wall
    assert exit_door(corner, ROOM, (5, 1), None) is None
    lifted = (_plate("red", -2.0, 1.0), _plate("red", -2.8, 1.0))  # a key held up mid-room
    assert exit_door(lifted, ROOM, (5, 1), None) is None
    assert exit_door((TEAL[0],), ROOM, (5, 1), ENTRY) is None
