import mujoco
import numpy as np
import pytest

from scenes.errors import BeyondSceneError, NoFocusActionsError, PerceptionMismatchError
from scenes.inspect_stage import InspectStage
from scenes.physical_env import PhysicalEnv
from skills.result import SkillStatus
from tests.inspect_helpers import clear_inspection, place
from worlds.box_inspection import Inspect


@pytest.fixture(scope="module")
def env():
    physical = PhysicalEnv(InspectStage(), np.random.default_rng(0))
    yield physical
    physical.close()


def test_the_start_is_perceived_with_the_closed_boxs_contents_unseen(env):
    env.reset(Inspect(["nok", "ok"]))
    percept = env.stage.perceive()
    assert percept.quantities["contents seen"] is None
    assert percept.features == (False, False, False, "unknown")
    assert env.state() == Inspect(["nok", "ok"]).start()


def test_opening_the_lid_shows_the_contents_and_closing_hides_them(env):
    env.reset(Inspect(["nok", "ok"]))
    env.act("O")
    assert env.stage.perceive().features == (False, False, True, "nok")
    env.act("C")
    assert env.stage.perceive().features == (False, False, False, "unknown")


@pytest.mark.parametrize(
    ("before", "action", "reason"),
    [
        ((), "C", "LID_CLOSED"),
        (("O",), "MOV_OK", "LID_OPEN"),
        ((), "REWIND_OK", "NOTHING_DOWN_THE_LINE"),
        ((), "RETURN_NOK", "NO_OUTGOING_BOX"),
    ],
)
def test_an_illegal_action_is_refused_from_what_the_sensors_say(env, before, action, reason):
    env.reset(Inspect(["ok"]))
    for step in before:
        env.act(step)
    result = env.stage.act(action)
    assert result.status is SkillStatus.REFUSED
    assert result.reason.startswith(reason)


def test_a_box_knocked_off_the_belt_while_an_action_is_refused_is_seen_by_the_cross_check(env):
    env.reset(Inspect(["ok"]))
    clear_inspection(env.stage.scene)  # box 0 knocked off, by something other than the robot
    mujoco.mj_step(env.stage.scene.model, env.stage.scene.data)  # a knock takes time
    with pytest.raises(PerceptionMismatchError):
        env.act("C")  # refused (the lid is closed), then cross-checked


def test_a_box_knocked_off_down_the_line_out_of_the_cameras_view_is_missed_by_its_barrier(env):
    env.reset(Inspect(["ok", "nok"]))
    assert env.stage.perceive().quantities["barriers broken down the incoming belt"][:2] == (
        True,
        False,
    )
    place(env.stage.scene, "box_1", np.array([0.0, 1.0, 0.1]))  # the queue's box knocked off
    mujoco.mj_step(env.stage.scene.model, env.stage.scene.data)  # a knock takes time
    with pytest.raises(PerceptionMismatchError, match="down the incoming belt"):
        env.act("C")  # refused (the lid is closed), then cross-checked


def test_a_box_carried_to_its_belt_and_sent_on_solves_the_instance_every_action_checked(env):
    env.reset(Inspect(["ok"]))
    assert env.act("MOV_OK").changed
    assert env.stage.perceive().features == (True, True, False, "unknown")
    assert env.act("NEXT").complete


EVERY_SKILL = ("O", "C", "MOV_NOK", "NEXT", "REWIND_NOK", "RETURN_NOK")
"""An episode of one box that runs every skill of the stage once, each checked."""


def test_every_skill_and_the_belts_run_bit_identically_from_the_same_reset_and_noise_seed():
    runs = []
    for _ in range(2):
        physical = PhysicalEnv(InspectStage(), np.random.default_rng(0))
        physical.reset(Inspect(["nok"]))
        states = []
        for action in EVERY_SKILL:
            assert physical.act(action).changed, action
            states.append(np.array(physical.stage.scene.data.qpos))
        runs.append(np.array(states))
        physical.close()
    assert np.array_equal(runs[0], runs[1])


def test_more_boxes_than_the_incoming_belt_holds_are_beyond_the_scene(env):
    with pytest.raises(BeyondSceneError, match="valid: 1 to 6 boxes"):
        env.check(Inspect(["ok"] * 7))


def test_inspect_has_no_focus_actions(env):
    with pytest.raises(NoFocusActionsError):
        env.stage.focus("NEXT")
