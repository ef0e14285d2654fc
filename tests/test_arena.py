"""Tests of the tiled arena builder."""

import math

import mujoco
import pytest

from robot_model import TILE_SIZE
from scenes.arena import (
    WALL_THICKNESS,
    ArenaError,
    WallSegment,
    build_arena,
    compile_arena,
    ground_truth_base_pose,
    tile_centre,
)


def test_every_tile_carries_an_rfid_tag_site_at_its_centre() -> None:
    model, data = compile_arena(build_arena(4, 3, robot_tile=(0, 0)))
    for col in range(4):
        for row in range(3):
            x, y, z = data.site(f"tag_{col}_{row}").xpos
            assert (x, y) == pytest.approx(tile_centre(col, row))
            assert 0.0 < z < 0.005
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "tag_4_0") == -1


def test_outer_walls_stand_on_the_arena_edges() -> None:
    model, _ = compile_arena(build_arena(4, 3, robot_tile=(0, 0)))
    walls = [model.geom(f"wall_{index}") for index in range(4)]
    south, north, west, east = walls
    assert south.pos[1] == 0.0 and north.pos[1] == 3 * TILE_SIZE
    assert west.pos[0] == 0.0 and east.pos[0] == 4 * TILE_SIZE
    assert south.size[0] == pytest.approx(2 * TILE_SIZE + WALL_THICKNESS / 2)
    assert west.size[0] == pytest.approx(WALL_THICKNESS / 2)


def test_an_open_arena_has_no_walls() -> None:
    model, _ = compile_arena(build_arena(2, 2, outer_walls=False))
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "wall_0") == -1


def test_an_interior_wall_spans_the_tile_edges_between_its_corners() -> None:
    wall = WallSegment((2, 0), (2, 2))
    model, _ = compile_arena(build_arena(4, 3, outer_walls=False, interior_walls=(wall,)))
    geom = model.geom("wall_0")
    assert tuple(geom.pos[:2]) == (2 * TILE_SIZE, TILE_SIZE)
    assert geom.size[1] == pytest.approx(TILE_SIZE + WALL_THICKNESS / 2)


def test_a_diagonal_wall_segment_is_rejected() -> None:
    with pytest.raises(ArenaError):
        WallSegment((0, 0), (1, 1))


def test_a_robot_tile_outside_the_arena_is_rejected() -> None:
    with pytest.raises(ArenaError):
        build_arena(2, 2, robot_tile=(2, 0))


def test_a_non_positive_arena_size_is_rejected() -> None:
    with pytest.raises(ArenaError):
        build_arena(0, 2)


def test_the_robot_stands_on_its_tile_with_its_heading_on_a_free_joint() -> None:
    model, data = compile_arena(build_arena(3, 3, robot_tile=(2, 1), robot_heading_deg=135.0))
    x, y, yaw = ground_truth_base_pose(model, data)
    assert (x, y) == pytest.approx(tile_centre(2, 1))
    assert yaw == pytest.approx(math.radians(135.0))
    assert model.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
