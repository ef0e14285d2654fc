"""BinaryAddStage: the robot adds on the whiteboard as the symbolic world predicts."""

import pytest

from scenes.binary_add_stage import Refusal
from scenes.errors import BeyondSceneError
from scenes.registry import make_env
from skills.arm import write
from skills.result import SkillStatus
from tests.physics_checks import trajectory
from worlds.binary_add import BinaryAdd
from worlds.env import SymbolicEnv


@pytest.fixture(scope="module")
def env():
    env = make_env("binary_add")
    yield env
    env.close()


def test_writing_a_sum_with_carry_marks_and_refusals_agrees_with_the_symbolic_world(env):
    world = BinaryAdd("1", "1", "carry")  # 1 + 1 = 10
    symbolic = SymbolicEnv()
    env.reset(world)
    symbolic.reset(world)
    for action in ("R", "W0C", "W0C", "L", "E", "W1", "L", "W1", "L"):
        assert env.act(action) == symbolic.act(action), action
        assert env.state() == symbolic.state()
        assert env.descriptor() == symbolic.descriptor()
    assert world.is_goal(env.state())
    assert min(env.stage.margins.values()) > 0.3


def test_a_carry_mark_is_pressed_on_hard_enough_to_be_felt_through_noisy_encoders(env, monkeypatch):
    """The hand lags its reference by 2.5 times the contact threshold when the tip presses
    on the carry row (a soft tip contact once left 0.37 mm, which encoder noise pushed under
    the 0.3 mm threshold: "no contact in phase 3")."""
    monkeypatch.setattr(write, "CONTACT_LAG", 2.5 * write.CONTACT_LAG)
    env.reset(BinaryAdd("10", "00", "carry"))
    env.act("W1C")
    assert env.state().result == ("1", None)
    assert env.state().carries == (False, True, False)


def test_an_illegal_action_is_refused_with_the_reason_the_robot_saw(env):
    env.reset(BinaryAdd("1", "0"))
    assert env.stage.act("R").reason.startswith(Refusal.RIGHT_END.value)
    env.act("L")
    refused = env.stage.act("W1")
    assert refused.status is SkillStatus.REFUSED
    assert refused.reason.startswith(Refusal.LEFT_OF_SUM.value)


def test_an_episode_run_twice_is_bit_identical_in_the_same_and_in_a_new_stage(env):
    world, actions = BinaryAdd("1", "0"), ("W1", "L")
    once = trajectory(env, world, actions)
    assert trajectory(env, world, actions) == once
    other = make_env("binary_add")
    assert trajectory(other, world, actions) == once
    other.close()


def test_a_sum_wider_than_the_board_holds_is_refused_before_any_physics(env):
    env.check(BinaryAdd("1" * 11, "0" * 10 + "1"))  # 12 digits: the widest the board holds
    with pytest.raises(BeyondSceneError, match=r"sums of 13 digits .* valid: sums of 1 to 12"):
        env.check(BinaryAdd("1" * 12, "0" * 11 + "1"))
    with pytest.raises(BeyondSceneError, match="sums of 19 digits"):
        env.reset(BinaryAdd("1" * 18, "1" * 18))


def test_a_sum_wider_than_the_hand_reaches_moves_the_base_along_the_board_to_write_its_far_digit(
    env,
):
    """From column 6 (the last the hand writes at from the first stance, the carry cell one
    further left) ``L`` drives the base along the board; the far digit and its carry mark
    are written there; ``R`` to column 6 stays (both stances reach it) and on to column 5
    drives back, every action cross-checked."""
    world = BinaryAdd("1000000", "1000000", "carry")  # 8 digits: 1000000 + 1000000 = 10000000
    symbolic = SymbolicEnv()
    env.reset(world)
    symbolic.reset(world)
    base = env.stage.scene.model.body(env.stage.scene.base_body).id
    start = env.stage.scene.data.xpos[base].copy()  # the test's view, not the robot's
    for action in ("L",) * 6 + ("W0C", "L", "W1", "R", "R"):
        assert env.act(action) == symbolic.act(action), action
        assert env.state() == symbolic.state()
        if action == "W0C":
            assert env.stage.scene.data.xpos[base][1] == pytest.approx(start[1], abs=0.01)
        if action == "W1":  # at the second stance: six columns (0.24 m) to the left
            assert env.stage.scene.data.xpos[base][1] - start[1] == pytest.approx(0.24, abs=0.01)
    assert env.state().result[6:] == ("0", "1")
    assert env.stage.scene.data.xpos[base][1] == pytest.approx(start[1], abs=0.01)


def test_an_episode_with_a_base_move_run_twice_is_bit_identical_in_a_new_stage(env):
    world, actions = BinaryAdd("1000000", "0000000"), ("L",) * 7 + ("W1", "R")
    other = make_env("binary_add")
    assert trajectory(other, world, actions) == trajectory(env, world, actions)
    other.close()
