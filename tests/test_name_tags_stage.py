"""NameTagsStage: the robot sorts name tags by hand as the symbolic world predicts."""

import mujoco
import pytest

from perception.errors import FeatureNotSeenError
from scenes.errors import BeyondSceneError
from scenes.name_tags import PLACE_SPACING
from scenes.name_tags_stage import SCENES_KEPT, Refusal
from scenes.registry import make_env, make_stage
from skills.arm.grasp_assist import TOUCH_THRESHOLD
from skills.result import SkillStatus
from tests.physics_checks import trajectory
from worlds.env import SymbolicEnv
from worlds.name_tags import NameTags


@pytest.fixture(scope="module")
def env():
    env = make_env("name_tags")
    yield env
    env.close()


def test_sorting_two_tags_with_refusals_agrees_with_the_symbolic_world(env):
    world = NameTags(["Bob", "Ann"])
    symbolic = SymbolicEnv()
    env.reset(world)
    symbolic.reset(world)
    for action in ("L", "G", "PR", "R", "G", "G", "PL", "L", "PR", "R"):
        assert env.act(action) == symbolic.act(action), action
        assert env.state() == symbolic.state()
        assert env.descriptor() == symbolic.descriptor()
    assert world.is_goal(env.state())


def test_an_illegal_action_is_refused_with_the_reason_the_robot_sensed(env):
    env.reset(NameTags(["Bob", "Ann"]))
    for action, refusal in (("L", Refusal.ROW_END), ("PL", Refusal.HAND_EMPTY)):
        result = env.stage.act(action)
        assert result.status is SkillStatus.REFUSED
        assert result.reason.startswith(refusal.value)


def test_an_episode_run_twice_is_bit_identical_in_the_same_and_in_a_new_stage(env):
    world, actions = NameTags(["Bob", "Ann"]), ("R", "G")
    once = trajectory(env, world, actions)
    assert trajectory(env, world, actions) == once
    other = make_env("name_tags")
    assert trajectory(other, world, actions) == once
    other.close()


def test_both_fingertips_stay_pressed_on_carried_tags_while_the_base_drives(env):
    env.reset(NameTags(["Dan", "Cal", "Bob", "Ann"]))
    stage = env.stage
    arms = stage.scene.workbench.arms
    for action in ("G", "R", "G"):
        assert env.act(action).changed
    weakest = dict.fromkeys(("left", "right"), float("inf"))

    def press(data):
        for side in weakest:
            weakest[side] = min(weakest[side], *arms.io.fingertip_forces(side))

    stage.observer = press
    try:
        for action in ("R", "L", "L"):
            assert env.act(action).changed, action
    finally:
        stage.observer = None
    assert min(weakest.values()) >= TOUCH_THRESHOLD, weakest


NAMES = ("Lea", "Kim", "Jan", "Ivy", "Hal", "Gus", "Fay", "Eve", "Dan", "Cal", "Bob", "Ann")


@pytest.mark.parametrize("count", [5, 7, 12])
def test_a_row_of_five_seven_or_twelve_tags_is_seen_whole_beside_the_robots_blue_wrists(env, count):
    world = NameTags(NAMES[-count:])
    env.reset(world)
    assert env.stage.perceive().config.table == tuple(world.names)


def test_the_base_drives_along_a_row_longer_than_the_arms_reach_and_grasps_at_its_far_end(env):
    """Nine tags (0.56 m from the first place to the last, where the hands reach only the
    facing place): ``R`` drives the base eight stations along the table, and there ``G``
    and ``PL`` work, every action cross-checked with the whole row in view."""
    world = NameTags(NAMES[-9:])
    symbolic = SymbolicEnv()
    env.reset(world)
    symbolic.reset(world)
    scene = env.stage.scene
    base = scene.model.body(f"{scene.prefix}base").id
    start = scene.data.xpos[base].copy()  # the test's view, not the robot's
    for action in ("R",) * 8 + ("R", "G", "PL"):
        assert env.act(action) == symbolic.act(action), action
        assert env.state() == symbolic.state()
    assert start[1] - scene.data.xpos[base][1] == pytest.approx(8 * PLACE_SPACING, abs=0.005)
    assert env.state().robot == 8


def test_a_row_longer_than_the_head_camera_sees_whole_is_refused_before_any_physics(env):
    names = ("Mia", *NAMES)
    env.check(NameTags(names[1:]))
    with pytest.raises(BeyondSceneError, match=r"rows of 13 tags .* valid: 2 to 12 tags"):
        env.reset(NameTags(names))


def test_a_stage_keeps_a_few_scenes_and_rebuilds_one_it_closed_as_it_was():
    stage = make_stage("name_tags")
    rows = [NameTags([first, "Zed"]) for first in ("Ann", "Bob", "Cal", "Dan", "Eve")]
    try:
        for world in rows:
            stage.reset(world)
            assert stage.perceive().config == world.start()
        assert len(stage._scenes) == SCENES_KEPT
        stage.reset(rows[0])  # its scene was closed: built afresh
        assert stage.perceive().config == rows[0].start()
    finally:
        stage.close()


def test_a_tag_knocked_off_the_table_is_a_perception_error_naming_it_not_a_type_error(env):
    env.reset(NameTags(["Bob", "Ann"]))
    scene = env.stage.scene
    address = scene.model.joint("tag_Ann").qposadr[0]
    scene.data.qpos[address : address + 3] = (2.0, 2.0, 0.05)  # the fault: thrown to the floor
    mujoco.mj_forward(scene.model, scene.data)
    with pytest.raises(FeatureNotSeenError, match="Ann"):
        env.stage.perceive()


def test_an_episode_on_a_long_row_run_twice_is_bit_identical_in_a_new_stage(env):
    world, actions = NameTags(NAMES[-9:]), ("R", "G", "R")
    other = make_env("name_tags")
    assert trajectory(other, world, actions) == trajectory(env, world, actions)
    other.close()
