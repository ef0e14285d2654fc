"""Clearance of an arm from perceived blocks through the robot's own arm model."""

import itertools

import mujoco
import numpy as np
import pytest

from perception.objects import SeenObject
from scenes.blocks_clearance import (
    ARM_PARTS,
    SAMPLE_STEP,
    ArmClearance,
    box_distances,
    boxes_distances,
    cover_spheres,
)
from scenes.blocks_scene import look_posture
from scenes.workbench import TABLE_HEIGHT
from skills.arm.ik import ArmKinematics


def _block(x: float, y: float, z: float, yaw: float = 0.0) -> SeenObject:
    return SeenObject("A", np.array([x, y, z]), np.full(3, 0.02), yaw, True, 99)


@pytest.fixture(scope="module")
def clearance():
    kinematics = ArmKinematics(0.2)
    return ArmClearance(kinematics)


def test_the_spheres_cover_every_corner_of_a_box_and_both_ends_of_a_capsule():
    size = np.array([0.025, 0.05, 0.02])
    centres, radius = cover_spheres(mujoco.mjtGeom.mjGEOM_BOX, size)
    for corner in itertools.product(*[(-s, s) for s in size]):
        assert np.linalg.norm(centres - corner, axis=1).min() <= radius + 1e-12
    centres, radius = cover_spheres(mujoco.mjtGeom.mjGEOM_CAPSULE, np.array([0.033, 0.11, 0.0]))
    assert radius == 0.033
    assert centres[:, 2].min() == -0.11 and centres[:, 2].max() == 0.11
    with pytest.raises(ValueError, match="no sphere cover"):
        cover_spheres(mujoco.mjtGeom.mjGEOM_MESH, size)


def test_a_point_inside_a_block_is_at_no_distance_and_one_above_at_its_height():
    block = _block(0.34, 0.0, 0.42, yaw=np.pi / 4)
    points = np.array([[0.34, 0.0, 0.42], [0.34, 0.0, 0.47], [0.34 + 0.02, 0.02, 0.42]])
    distances = box_distances(points, block)
    assert distances[0] == 0.0
    assert distances[1] == pytest.approx(0.03)
    # (0.02, 0.02) off the centre lies 0.0283 m out along the turned block's diagonal
    assert distances[2] == pytest.approx(np.hypot(0.02, 0.02) - 0.02)


def test_a_block_at_the_hand_overlaps_the_arm_and_one_on_the_table_stays_clear(clearance):
    q = look_posture()
    hand = clearance.kinematics.hand_pose("left", q)[0]
    on_table = _block(0.34, 0.0, TABLE_HEIGHT + 0.02)
    assert clearance.at("left", q, [on_table]) > 0.1
    at_hand = _block(*hand)
    assert clearance.at("left", q, [at_hand]) < 0.0
    # the hand's own parts are not checked against the stack it works on
    assert clearance.at("left", q, [], [at_hand]) > clearance.at("left", q, [at_hand])


def test_a_joint_move_through_a_block_is_caught_between_its_waypoints(clearance):
    start, end = look_posture(), look_posture()
    end[0] -= 0.8  # the left shoulder pitches forward and back through the block between
    middle = (start + end) / 2
    block = _block(*clearance.kinematics.hand_pose("left", middle)[0])
    assert clearance.at("left", start, [block]) > 0.0 < clearance.at("left", end, [block])
    assert clearance.along("left", start, end[None], [block]) < 0.0


def test_the_distances_from_several_boxes_are_each_box_s_own():
    rng = np.random.default_rng(3)
    points = rng.uniform([0.2, -0.3, 0.3], [0.5, 0.3, 0.6], (40, 3))
    boxes = [
        _block(*rng.uniform([0.3, -0.2, 0.4], [0.4, 0.2, 0.5]), rng.uniform(-1, 1))
        for _ in range(4)
    ]
    distances = boxes_distances(points, boxes)
    assert distances.shape == (4, 40)
    for row, box in zip(distances, boxes, strict=True):
        assert np.array_equal(row, box_distances(points, box))


def test_a_path_s_clearance_is_the_least_at_its_samples_exactly(clearance):
    start, end = look_posture(), look_posture()
    end[0] -= 0.3
    end[3] += 0.2
    path = np.vstack([(start + end) / 2, end])
    block = _block(*clearance.kinematics.hand_pose("left", path[0])[0])
    table = _block(0.34, 0.1, TABLE_HEIGHT + 0.02, yaw=0.3)
    samples, previous = [], start
    for waypoint in path:
        count = max(1, int(np.ceil(np.abs(waypoint - previous).max() / SAMPLE_STEP)))
        samples += [previous + k / count * (waypoint - previous) for k in range(1, count + 1)]
        previous = waypoint
    assert len(samples) > 2 * len(path)
    expected = min(clearance.at("left", q, [table], [block]) for q in samples)
    assert clearance.along("left", start, path, [table], [block]) == expected


def test_the_sphere_centres_follow_each_geom_s_pose_in_the_arm_model(clearance):
    model = clearance.kinematics.model
    data = mujoco.MjData(model)
    rng = np.random.default_rng(5)
    samples = [look_posture() + rng.normal(0.0, 0.3, 14) for _ in range(7)]
    centres, radii, hand = clearance.spheres("right", samples[0])
    assert len(radii) == len(hand) == len(centres)
    together = clearance._centres("right", samples)
    for q, placed in zip(samples, together, strict=True):
        data.qpos[:] = q
        mujoco.mj_kinematics(model, data)
        expected = []
        for part in ARM_PARTS:
            geom = model.geom(f"right_{part}")
            local, _ = cover_spheres(int(geom.type[0]), geom.size)
            rotation = data.geom_xmat[geom.id].reshape(3, 3)
            expected.append(data.geom_xpos[geom.id] + local @ rotation.T)
        assert np.array_equal(placed, np.vstack(expected))
    assert np.array_equal(centres, together[0])
