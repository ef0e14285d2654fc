"""The wrist camera's measurement of a held block: centre and yaw in the hand frame."""

import numpy as np
import pytest

from perception.errors import FeatureNotSeenError
from perception.in_hand import HEIGHT_TOLERANCE, POSITION_TOLERANCE, YAW_TOLERANCE, WristCamera
from robot_model.home import ROBOT_PREFIX
from scenes.blocks_hands import first_reachable, wrist_sides
from scenes.blocks_stage import BlocksStage
from scenes.workbench import ROBOT_POSITION
from skills.arm.grasp import grasp
from worlds.blocks import Blocks


@pytest.fixture(scope="module")
def stage():
    blocks = BlocksStage()
    yield blocks
    blocks.close()


def _truth_in_hand(stage: BlocksStage, side: str, name: str) -> tuple[np.ndarray, float]:
    """Ground truth (tests only): the block's centre in the hand frame and its yaw there."""
    data = stage.scene.data
    site = stage.scene.model.site(f"{ROBOT_PREFIX}{side}_hand").id
    rotation = data.site_xmat[site].reshape(3, 3)
    position, axes = stage.scene.object_pose(name)
    centre = rotation.T @ (position + ROBOT_POSITION - data.site_xpos[site])
    in_hand = rotation.T @ axes
    yaw = np.arctan2(in_hand[1, 0], in_hand[0, 0])
    return centre, float((yaw + np.pi / 4) % (np.pi / 2) - np.pi / 4)


@pytest.mark.parametrize(
    ("stacks", "side"), [([["A", "B"], ["C"]], "left"), ([["A"], ["B", "C"]], "right")]
)
def test_the_wrist_camera_measures_a_held_block_within_its_tolerances(stage, stacks, side):
    stage.reset(Blocks(stacks))
    index = 0 if side == "left" else 1
    block = stage.seen.stacks[index][-1]
    arms = stage.scene.arms
    result = first_reachable(
        lambda yaw: grasp(arms, side, block.position, yaw, block.half_size[0], block.half_size[2]),
        wrist_sides(block.yaw),
    )
    assert result.done
    camera = WristCamera(stage.scene.model, ROBOT_PREFIX, side, stage.scene.legend)
    measured = camera.measure(stage.scene.data, block.name, block.half_size)
    centre, yaw = _truth_in_hand(stage, side, block.name)
    assert np.abs(measured.centre[:2] - centre[:2]).max() < POSITION_TOLERANCE
    assert abs(measured.centre[2] - centre[2]) < HEIGHT_TOLERANCE
    assert abs(measured.yaw - yaw) < YAW_TOLERANCE
    with pytest.raises(FeatureNotSeenError, match="pixels of 'A'"):
        camera.measure(stage.scene.data, "A", block.half_size)  # A is not in the hand
    camera.close()
