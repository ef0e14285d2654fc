"""The green-box stage: the aisle perceived, refusals that move nothing, mental focus,
drives and one-handed moves as the world predicts, bit-identical trajectories."""

import itertools

import numpy as np
import pytest

from scenes.errors import PerceptionMismatchError
from scenes.green_box_scene import BOX_EDGE, DECK_TOP, box_name, pallet_xy
from scenes.green_box_stage import SCENES_KEPT, GreenBoxStage, Refusal, closing_yaw
from scenes.physical_env import PhysicalEnv
from skills.result import SkillStatus
from tests.physics_checks import knock_to
from worlds.green_box import GreenBox, GreenBoxConfig


@pytest.fixture(scope="module")
def env():
    physical = PhysicalEnv(GreenBoxStage())
    yield physical
    physical.close()


def _box_positions(stage: GreenBoxStage) -> np.ndarray:
    data = stage.scene.data
    return np.array([data.body(box_name(i)).xpos for i in range(len("".join(stage.world.pallets)))])


def test_the_start_is_perceived_with_the_robot_at_the_first_stack(env):
    env.reset(GreenBox(["", "GR"], 3))
    assert env.state() == GreenBoxConfig(("", "GR"), robot=1)


def test_a_box_knocked_off_a_pallet_while_an_action_is_refused_is_seen_by_the_cross_check(env):
    env.reset(GreenBox(["RG", ""], 3))
    scene = env.stage.scene
    beyond = np.add(pallet_xy(0), (0.4, 0.0))  # farther from the aisle than the deck
    knock_to(scene.model, scene.data, box_name(1), np.array([*beyond, BOX_EDGE / 2]))
    with pytest.raises(PerceptionMismatchError):
        env.act("PS")  # refused (nothing held), then cross-checked


def test_illegal_actions_are_refused_with_their_reason_and_nothing_moves(env):
    env.reset(GreenBox(["RG", ""], 3))
    stage = env.stage
    before = _box_positions(stage)
    results = {action: stage.act(action) for action in ("PS", "PP", "NXT")}
    assert results["PS"].reason.startswith(Refusal.NOT_HOLDING.name)
    assert results["PP"].reason.startswith(Refusal.NOT_HOLDING.name)
    assert results["NXT"].reason.startswith(Refusal.NO_OTHER_STACK.name)
    assert all(r.status is SkillStatus.REFUSED and r.steps == 0 for r in results.values())
    np.testing.assert_array_equal(_box_positions(stage), before)


def test_focus_actions_are_mental(env):
    env.reset(GreenBox(["RG", ""], 3))
    physical = env.counters.physical_actions
    for _ in range(3):
        env.act("U")
    assert env.state().focus == 3
    assert env.counters.physical_actions == physical


def test_g_and_pp_carry_the_top_box_to_the_empty_pallet_as_predicted(env):
    env.reset(GreenBox(["GR", ""], 3))
    env.act("G")  # PhysicalEnv checks every action against the prediction
    assert env.act("G").changed is False  # holding: refused from the hand's tag
    env.act("PP")
    assert env.state() == GreenBoxConfig(("G", "R"), robot=1, focus=1)
    red = env.stage.scene.data.body(box_name(1)).xpos
    np.testing.assert_allclose(red, [*pallet_xy(1), DECK_TOP + BOX_EDGE / 2], atol=0.01)


def test_the_same_actions_from_the_same_start_give_bit_identical_trajectories(env):
    stage = env.stage
    trajectories = []
    for _ in range(2):
        recorded: list[np.ndarray] = []
        stage.reset(GreenBox(["GR", ""], 3))
        stage.observer = lambda data, into=recorded: into.append(data.qpos.copy())
        assert stage.act("G").done
        assert stage.act("RIGHT").done
        stage.observer = None
        trajectories.append(np.array(recorded))
    assert trajectories[0].shape == trajectories[1].shape
    np.testing.assert_array_equal(trajectories[0], trajectories[1])


def test_the_left_hand_closes_just_above_zero_on_a_square_box():
    assert closing_yaw(0.0) == pytest.approx(0.01)
    assert closing_yaw(-0.05) == pytest.approx(0.01)
    assert closing_yaw(0.2) == pytest.approx(0.2)
    assert closing_yaw(-0.4) == pytest.approx(-0.4 + np.pi / 2)


def test_a_colour_that_recurs_higher_up_a_stack_is_read_run_by_run(env):
    env.reset(GreenBox(["RYRRG", "", "", "", ""], 5))  # PhysicalEnv checks the reset
    assert env.state().pallets[0] == "RYRRG"


def test_the_stage_keeps_only_the_most_recently_used_scenes():
    stage = GreenBoxStage()
    try:
        tops = list(itertools.product("RBY", repeat=2))[: SCENES_KEPT + 1]
        worlds = [GreenBox(["G" + "".join(top), "", ""], 5) for top in tops]
        for world in worlds:
            stage.reset(world)
        assert len(stage._built) == SCENES_KEPT
        assert worlds[0].pallets not in stage._built  # the least recently used was freed
        stage.reset(worlds[-1])
        assert stage.perceive().config.pallets == worlds[-1].pallets
    finally:
        stage.close()
