"""PhysicalEnv: the Env protocol on MuJoCo agrees with SymbolicEnv, deterministically."""

import numpy as np
import pytest

from learner.executor import execute
from learner.reference import reference_policy
from perception.errors import FeatureNotSeenError
from scenes.errors import BeyondSceneError, PerceptionMismatchError, UnknownSceneError
from scenes.physical_env import PhysicalEnv
from scenes.registry import make_env, make_stage
from scenes.stage import Percept
from skills.result import SkillResult, SkillStatus
from tests.physics_checks import trajectory
from worlds.blocks import Blocks
from worlds.env import SymbolicEnv
from worlds.two_rooms import TwoRooms


def test_physical_env_agrees_with_symbolic_env_on_300_random_actions_in_three_instances():
    rng = np.random.default_rng(2026)
    physical, symbolic = make_env("two_rooms"), SymbolicEnv()
    blocked = 0
    for _ in range(3):
        world = TwoRooms.random(rng, 5)
        physical.reset(world)
        symbolic.reset(world)
        for _ in range(100):
            action = "FLR"[int(rng.choice(3, p=[0.6, 0.2, 0.2]))]
            outcome = physical.act(action)
            assert outcome == symbolic.act(action)
            assert physical.state() == symbolic.state()
            assert physical.descriptor() == symbolic.descriptor()
            blocked += action == "F" and not outcome.changed
    physical.close()
    assert blocked > 10  # walls were really driven at, and the robot really refused
    assert physical.counters.physical_actions == 300
    assert physical.counters.sim_seconds > 0


def test_an_episode_run_twice_is_bit_identical_in_the_same_and_in_a_new_scene():
    world = TwoRooms("east-west", ((3, 3), (2, 3)), 1, (4, 2), (0, 0), "SE")
    actions = "FFLFRFF"
    first = make_env("two_rooms")
    once = trajectory(first, world, actions)
    assert trajectory(first, world, actions) == once
    second = make_env("two_rooms")
    assert trajectory(second, world, actions) == once
    first.close()
    second.close()


def test_a_perception_that_contradicts_the_prediction_stops_the_run_naming_the_feature():
    world = TwoRooms("east-west", ((3, 3), (2, 3)), 1, (4, 2), (0, 0), "E")
    env = make_env("two_rooms")
    env.reset(world)
    moved = TwoRooms("east-west", ((3, 3), (2, 3)), 1, (1, 0), (0, 0), "E")
    env.stage.world = moved  # the symbolic model now expects the charger beside the robot
    with pytest.raises(
        PerceptionMismatchError, match="charger perceived 'other room', predicted \\(1, 0\\)"
    ):
        env.act("L")
    env.close()


@pytest.mark.usefixtures("inspect_unstaged")
def test_a_world_without_a_scene_is_refused_naming_the_worlds_with_scenes():
    with pytest.raises(UnknownSceneError, match="worlds with scenes: two_rooms"):
        make_stage("inspect")


def test_a_feature_the_cameras_cannot_see_stops_the_run_saying_what_is_missing():
    world = TwoRooms("east-west", ((3, 3), (2, 3)), 1, (4, 2), (0, 0), "E")
    env = make_env("two_rooms")
    env.reset(world)
    model = env.stage.scene.model
    model.mat_rgba[model.material("yellow").id] = (0.6, 0.6, 0.6, 1.0)  # paint the posts grey
    model.mat_emission[model.material("yellow").id] = 0.0
    with pytest.raises(PerceptionMismatchError, match="expected the two door posts, saw 0"):
        env.act("R")
    env.close()


def test_table_1_1_run_on_physics_reaches_the_charger_in_random_instances():
    rng = np.random.default_rng(7)
    env = make_env("two_rooms")
    for _ in range(3):
        world = TwoRooms.random(rng, 4)
        run = execute(reference_policy(world), env, world)
        assert run.solved, (world.to_json(), run.reason)
        assert (
            run.physical_actions
            == execute(reference_policy(world), SymbolicEnv(), world).physical_actions
        )
    env.close()


class _RecordingStage:
    """A stage stand-in that 'perceives' a blocks world by following its model, and
    records which of its methods PhysicalEnv called for each action."""

    observer = None
    see_through = ()
    video_cameras = ()

    def __init__(self) -> None:
        self.calls: list[str] = []
        self.world: Blocks | None = None
        self.config = None

    def reset(self, instance: Blocks) -> None:
        self.world, self.config = instance, instance.start()

    def act(self, action: str) -> SkillResult:
        self.calls.append(f"act {action}")
        self.config = self.world.step(self.config, action)
        return SkillResult(SkillStatus.DONE, "", 2.0, 200)

    def focus(self, action: str) -> SkillResult:
        self.calls.append(f"focus {action}")
        self.config = self.world.step(self.config, action)
        return SkillResult(SkillStatus.DONE, "", 0.5, 50)

    def perceive(self) -> Percept:
        return self.expected(self.config)

    def expected(self, config) -> Percept:
        return Percept(config, {}, self.world.features(config))

    def close(self) -> None:
        self.calls.append("close")


def test_focus_actions_go_to_the_stage_gaze_and_count_as_mental_not_physical():
    stage = _RecordingStage()
    env = PhysicalEnv(stage)
    world = Blocks.training_examples()[0]
    env.reset(world)
    for action in ("NEXT", "UP", "MOVS", "PUT"):
        env.act(action)
    assert stage.calls == ["focus NEXT", "focus UP", "act MOVS", "focus PUT"]
    assert (env.counters.physical_actions, env.counters.mental_actions) == (1, 3)
    assert env.counters.sim_seconds == 2.0 + 3 * 0.5
    assert env.state() == _symbolic_state_after(world, ("NEXT", "UP", "MOVS", "PUT"))


def _symbolic_state_after(world: Blocks, actions: tuple[str, ...]):
    env = SymbolicEnv()
    env.reset(world)
    for action in actions:
        env.act(action)
    return env.state()


def test_the_led_beside_the_robot_is_seen_in_rooms_of_any_perceived_size() -> None:
    # The near clip plane once scaled with the arena and cut this LED away at 11 tiles.
    rooms = TwoRooms("east-west", ((16, 16), (16, 16)), 0, (31, 15), (0, 0), "E")
    env = make_env("two_rooms")
    env.reset(rooms)
    assert env.descriptor() == rooms.descriptor(rooms.start())
    env.close()


def test_rooms_beyond_what_the_cameras_resolve_are_refused_naming_the_limit() -> None:
    rooms = TwoRooms("east-west", ((29, 3), (3, 3)), 0, (30, 0), (0, 0), "E")
    with pytest.raises(BeyondSceneError, match=r"side of 29 tiles .* valid: sides up to 28 tiles"):
        make_env("two_rooms").reset(rooms)


def test_a_stage_that_keeps_its_last_look_is_asked_to_look_afresh_before_every_check():
    class _CachingStage(_RecordingStage):
        def look_afresh(self) -> None:
            self.calls.append("look afresh")

    stage = _CachingStage()
    env = PhysicalEnv(stage)
    env.reset(Blocks.training_examples()[0])
    env.act("NEXT")
    env.act("MOVS")
    assert stage.calls == ["look afresh", "focus NEXT", "look afresh", "act MOVS", "look afresh"]


def test_a_feature_a_skill_cannot_settle_during_its_action_stops_the_run_as_a_mismatch():
    class _BlindStage(_RecordingStage):
        def act(self, action: str) -> SkillResult:
            raise FeatureNotSeenError("tag Gus seen on place 5")

    env = PhysicalEnv(_BlindStage())
    env.reset(Blocks.training_examples()[0])
    with pytest.raises(
        PerceptionMismatchError, match=r"during MOVS from .*: tag Gus seen on place"
    ):
        env.act("MOVS")
    assert env.counters.physical_actions == 0
