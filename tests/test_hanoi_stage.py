"""The hanoi stage: the start perceived, a legal move carried out as the world predicts,
moves onto a smaller box or from an empty pallet refused with nothing moved,
bit-identical trajectories."""

import numpy as np
import pytest

from scenes.errors import BeyondSceneError, PerceptionMismatchError
from scenes.green_box_scene import DECK_TOP, box_name
from scenes.hanoi_scene import CENTRE, EDGES, pallet_xy
from scenes.hanoi_stage import HanoiStage, Refusal
from scenes.physical_env import PhysicalEnv
from skills.result import SkillStatus
from tests.physics_checks import knock_to
from worlds.hanoi import DESTINATION, SOURCE, TEMPORARY, Hanoi, HanoiConfig


@pytest.fixture(scope="module")
def env():
    physical = PhysicalEnv(HanoiStage())
    yield physical
    physical.close()


def _box_positions(stage: HanoiStage) -> np.ndarray:
    data = stage.scene.data
    return np.array([data.body(box_name(i)).xpos for i in range(stage.world.boxes)])


def test_the_start_is_perceived_with_every_box_on_source_facing_destination(env):
    env.reset(Hanoi(3, [10, 20, 30]))
    assert env.state() == HanoiConfig(((30, 20, 10), (), ()), facing=DESTINATION)
    assert env.stage.perceive().quantities["loads"] == (3, 0, 0)


def test_a_legal_move_carries_the_top_box_and_faces_where_it_went(env):
    env.reset(Hanoi(3))
    env.act("MRL")  # PhysicalEnv checks the move against the world's prediction
    assert env.state() == HanoiConfig(((3, 2), (1,), ()), facing=TEMPORARY)
    smallest = env.stage.scene.data.body(box_name(0)).xpos
    np.testing.assert_allclose(
        smallest, [*pallet_xy(TEMPORARY), DECK_TOP + EDGES[0] / 2], atol=0.01
    )


def test_moves_from_an_empty_pallet_or_onto_a_smaller_box_are_refused_and_nothing_moves(env):
    env.reset(Hanoi(3))
    assert env.act("MRL").changed  # the smallest box onto Temporary, facing it
    stage = env.stage
    before = _box_positions(stage)
    onto_smaller = stage.act("MLF")  # Source's top box onto the smallest one
    from_empty = stage.act("MRL")  # from Destination, which is empty
    assert onto_smaller.reason.startswith(Refusal.ONTO_SMALLER.value)
    assert "29 mm box onto a 22 mm box" in onto_smaller.reason
    assert from_empty.reason.startswith(Refusal.EMPTY_PALLET.name)
    assert all(r.status is SkillStatus.REFUSED and r.steps == 0 for r in (onto_smaller, from_empty))
    np.testing.assert_array_equal(_box_positions(stage), before)


def test_a_box_knocked_off_a_pallet_while_a_move_is_refused_is_seen_by_the_cross_check(env):
    env.reset(Hanoi(3))
    scene = env.stage.scene
    deck, centre = np.array(pallet_xy(SOURCE)), np.array(CENTRE)
    beyond = deck + 0.3 * (deck - centre) / np.linalg.norm(deck - centre)
    knock_to(scene.model, scene.data, box_name(0), np.array([*beyond, EDGES[0] / 2]))
    with pytest.raises(PerceptionMismatchError, match="loads perceived"):
        env.act("MFL")  # refused (Destination, faced, is empty), then cross-checked


def test_more_than_five_boxes_are_beyond_the_scene(env):
    env.check(Hanoi(5))
    with pytest.raises(BeyondSceneError, match="valid: 1 to 5 boxes"):
        env.check(Hanoi(6))


def test_the_same_move_from_the_same_start_gives_bit_identical_trajectories(env):
    stage = env.stage
    trajectories = []
    for _ in range(2):
        recorded: list[np.ndarray] = []
        stage.reset(Hanoi(3))  # the scene the other tests built
        stage.observer = lambda data, into=recorded: into.append(data.qpos.copy())
        assert stage.act("MRF").done
        stage.observer = None
        trajectories.append(np.array(recorded))
    assert trajectories[0].shape == trajectories[1].shape
    np.testing.assert_array_equal(trajectories[0], trajectories[1])


def test_the_widest_box_is_carried_one_handed_from_source_onto_the_empty_destination(env):
    env.reset(Hanoi(5))
    stage = env.stage
    widest = len(EDGES) - 1
    others = tuple(range(widest - 1, -1, -1))
    stage.scene.reset([(widest,), others, ()], DESTINATION)  # the 50 mm box alone on Source
    stage.record = [(widest,), others, ()]
    stage._reading.drop()
    assert stage.act("MRF").done  # from the right (Source) onto the faced Destination
    assert stage.perceive().config == HanoiConfig(((), (4, 3, 2, 1), (5,)), DESTINATION)
    box = stage.scene.data.body(box_name(widest)).xpos
    np.testing.assert_allclose(
        box, [*pallet_xy(DESTINATION), DECK_TOP + EDGES[widest] / 2], atol=0.01
    )
