"""The blocks stage: moves from perception, refusals that move nothing, mental focus actions."""

import numpy as np
import pytest

from perception.objects import POSITION_TOLERANCE
from robot_model.home import ROBOT_PREFIX
from scenes.blocks_scene import HEAD_SETTLED, BlocksScene, look_posture
from scenes.blocks_stage import BlocksStage, Refusal
from scenes.errors import BeyondSceneError
from scenes.physical_env import PhysicalEnv
from skills.arm.grasp import grasp
from skills.result import SkillStatus
from worlds.blocks import Blocks, BlocksConfig


@pytest.fixture(scope="module")
def env():
    physical = PhysicalEnv(BlocksStage())
    yield physical
    physical.close()


def _block_poses(stage: BlocksStage) -> np.ndarray:
    return np.array([stage.scene.object_pose(name)[0] for name in stage.scene.names])


def test_the_start_is_perceived_and_the_focus_is_on_the_left_stacks_bottom(env):
    env.reset(Blocks([["B", "A"], ["C"]]))
    assert env.state() == BlocksConfig(stacks=(("B", "A"), ("C",)), focus="B")


def test_an_illegal_move_is_refused_with_its_reason_and_nothing_moves(env):
    env.reset(Blocks([["A"], ["B", "C"]]))
    stage = env.stage
    before = _block_poses(stage)
    single = stage.act("MOVT")  # the focus stack is the single block A
    no_sticker = stage.act("MOVS")
    assert single.status is SkillStatus.REFUSED and single.reason.startswith(
        Refusal.SINGLE_BLOCK.name
    )
    assert no_sticker.status is SkillStatus.REFUSED
    assert no_sticker.reason.startswith(Refusal.NO_STICKER.name)
    assert single.steps == no_sticker.steps == 0
    np.testing.assert_array_equal(_block_poses(stage), before)


def test_focus_actions_are_mental_and_follow_the_perceived_stacks(env):
    env.reset(Blocks([["A"], ["B", "C"]]))
    for action in ("NEXT", "UP", "PUT"):
        env.act(action)
    assert env.state() == BlocksConfig(stacks=(("A",), ("B", "C")), focus="C", sticker="C")
    assert env.counters.physical_actions == 0


def test_movt_carries_the_top_block_to_the_table_as_the_world_predicts(env):
    env.reset(Blocks([["A", "B"]]))
    outcome = env.act("MOVT")  # PhysicalEnv checks perception against the prediction
    assert outcome.changed
    assert env.state() == BlocksConfig(stacks=(("A",), ("B",)), focus="A")
    truth = {name: env.stage.scene.object_pose(name)[0] for name in "AB"}
    assert truth["B"][2] == pytest.approx(truth["A"][2], abs=0.003)


def test_the_same_move_from_the_same_start_gives_bit_identical_trajectories(env):
    stage = env.stage
    trajectories = []
    for _ in range(2):
        recorded: list[np.ndarray] = []
        stage.reset(Blocks([["B", "A"]]))
        stage.observer = lambda data, into=recorded: into.append(data.qpos.copy())
        stage.perceive()
        assert stage.act("MOVT").done
        stage.observer = None
        trajectories.append(np.array(recorded))
    assert trajectories[0].shape == trajectories[1].shape
    np.testing.assert_array_equal(trajectories[0], trajectories[1])


def test_a_right_hand_grasp_of_a_stacked_block_pinches_it_evenly(env):
    env.reset(Blocks([["A"], ["B", "C", "D"]]))
    stage = env.stage
    top = stage.seen.stacks[1][-1]
    arms = stage.scene.arms
    # the wrist turned half round: the grasp whose weld once locked in a 4.2 N / 1.0 N pinch
    result = grasp(arms, "right", top.position, np.pi - 0.01, top.half_size[0], top.half_size[2])
    assert result.done
    weaker, firmer = sorted(arms.io.fingertip_forces("right"))
    assert weaker > 0.5 * firmer


def test_a_right_hand_move_after_a_hand_over_comes_back_to_the_looking_posture_in_time(env):
    env.reset(Blocks([["A"], ["B"]]))  # A left of the middle, B right of it
    for action in ("PUT", "NEXT", "MOVS"):  # A goes onto B through the hand-over place
        env.act(action)
    # the right hand's rise after this put once flipped the wrist and spent the look's budget
    assert env.act("MOVT").changed
    assert env.state() == BlocksConfig(stacks=(("A",), ("B",)), focus="B")
    np.testing.assert_allclose(env.stage.scene.arms.reference, look_posture(), atol=1e-6)


def test_a_moved_block_is_put_square_on_its_free_place_as_the_wrist_camera_measured_it(env):
    env.reset(Blocks([["A", "B"]]))
    assert env.act("MOVT").changed
    stage = env.stage
    position, rotation = stage.scene.object_pose("B")
    places = stage.scene.places
    nearest = places[np.argmin(np.linalg.norm(places - position[:2], axis=1))]
    assert np.linalg.norm(position[:2] - nearest) < 0.003
    yaw = np.arctan2(rotation[1, 0], rotation[0, 0])
    assert abs((yaw + np.pi / 4) % (np.pi / 2) - np.pi / 4) < np.deg2rad(2.0)


def test_a_tall_stack_stays_standing_while_a_block_goes_through_the_hand_over_place(env):
    env.reset(Blocks([["D", "B"], ["E"], ["G", "F", "C", "A"]]))
    stage = env.stage
    stage.sticker, stage.focus_block = "A", "B"  # A (right, on a 4-stack) goes onto B (left)
    assert stage.act("MOVS").done
    # the right hand's swing back from the hand-over place once knocked G, F and C over
    assert stage.seen.names() == (("D", "B", "A"), ("E",), ("G", "F", "C"))


def test_a_block_handed_over_onto_a_five_high_stack_beside_the_middle_leaves_it_standing(env):
    env.reset(Blocks([["A"], ["D", "F", "B", "C", "E"]]))  # two places either side
    stage = env.stage
    stage.sticker, stage.focus_block = "A", "E"  # A (left) goes onto E through the hand-over
    assert stage.act("MOVS").done
    assert stage.seen.names() == (("D", "F", "B", "C", "E", "A"),)


def test_the_receiving_hand_comes_in_clear_of_a_five_high_stack_built_by_a_move(env):
    # D, F, B, C two places right of the middle, E outermost but one right, A innermost left
    env.reset(Blocks([["G"], ["H"], ["A"], ["D", "F", "B", "C"], ["E"]]))
    assert env.act("MOV.E.C").changed
    # A goes onto E through the hand-over place: the right hand's joint move in from the
    # looking posture sagged and its fingertip knocked E off (learning memory on physics
    # stopped there); the way in is now checked against the perceived stacks first
    assert env.act("MOV.A.E").changed
    assert env.state().stacks == (("D", "F", "B", "C", "E", "A"), ("G",), ("H",))


def test_the_receiving_forearm_passes_a_four_high_stack_on_the_innermost_place(env):
    env.reset(Blocks([["A"], ["C", "F", "H", "E"], ["B"]]))  # C-E innermost left, B right
    # B goes onto A (third place left) through the hand-over place: the left forearm
    # reaching down to B struck E (learning reversing on physics stopped there)
    assert env.act("MOV.B.A").changed
    assert env.state().stacks == (("A", "B"), ("C", "F", "H", "E"))


def test_the_cross_check_after_a_refused_move_looks_at_the_table_afresh(env, monkeypatch):
    env.reset(Blocks([["A"], ["B", "C"]]))
    detect = env.stage.detector.detect
    looks: list[float] = []

    def counted(data):
        looks.append(data.time)
        return detect(data)

    monkeypatch.setattr(env.stage.detector, "detect", counted)
    assert env.stage.look() is env.stage.look() and looks == []  # the reset's look is kept
    assert env.act("MOVT").changed is False  # the focus stack is the single block A
    assert len(looks) >= 1  # a knock meanwhile would have been seen


def test_more_blocks_than_the_table_holds_are_beyond_the_scene_before_any_physics():
    stage = BlocksStage()
    eleven = Blocks([[chr(ord("A") + i)] for i in range(11)])
    with pytest.raises(BeyondSceneError, match=r"11 blocks.*valid: 1 to 10 blocks"):
        PhysicalEnv(stage).check(eleven)
    with pytest.raises(BeyondSceneError, match="11 blocks"):
        stage.reset(eleven)
    assert stage.scene is None  # nothing was built
    with pytest.raises(BeyondSceneError, match="11 blocks"):
        BlocksScene([chr(ord("A") + i) for i in range(11)])


def test_a_tall_stack_on_the_outermost_place_is_measured_from_a_look_aside(env):
    env.reset(Blocks([["A", "B"], *[[name] for name in "CDEFGHIJ"]]))  # A, B outermost left
    for action in ("MOV.C.B", "MOV.D.C"):  # four high there: the centred view cuts C and D
        env.act(action)
    stage = env.stage
    tower = stage.seen.stacks[0]
    assert [item.name for item in tower] == ["A", "B", "C", "D"]
    for item in tower:  # from the centred view alone D was 20 mm off (a grasp of it missed)
        truth = stage.scene.object_pose(item.name)[0]
        assert np.linalg.norm(item.position - truth) < POSITION_TOLERANCE / 2, item.name
    head = stage.scene.data.joint(f"{ROBOT_PREFIX}head_pan").qpos[0]
    assert abs(head) < HEAD_SETTLED  # the head turned back to the middle


def test_a_block_goes_onto_a_tall_stack_just_across_the_middle_without_a_hand_over(env):
    env.reset(Blocks([["A"], ["B"], ["C", "D", "E", "F"], ["G"]]))  # C-F just right of the middle
    stage = env.stage
    stage.sticker, stage.focus_block = "B", "C"  # B (just left of the middle) goes onto F
    right_arm = np.array(stage.scene.arms.reference[7:])
    assert stage.act("MOVS").done
    # through the hand-over place the right forearm reaching down knocked C-F over
    assert stage.seen.names() == (("A",), ("C", "D", "E", "F", "B"), ("G",))
    np.testing.assert_array_equal(stage.scene.arms.reference[7:], right_arm)  # left hand only
