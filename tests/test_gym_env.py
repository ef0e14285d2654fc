"""Gymnasium environments over the world registry."""

from __future__ import annotations

import re

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import worlds  # noqa: F401 - registers the environments
from worlds.binary_add import BinaryAdd
from worlds.errors import (
    GymArgumentError,
    InvalidInstanceError,
    SizeOutOfRangeError,
    UnknownVariantError,
)
from worlds.gym_env import env_id
from worlds.hanoi import Hanoi
from worlds.registry import all_worlds

IDS = [env_id(cls, variant) for cls in all_worlds() for variant in cls.variants]


@pytest.mark.parametrize("identifier", IDS)
def test_every_world_and_variant_passes_the_gymnasium_checker(identifier: str) -> None:
    env = gymnasium.make(identifier)
    check_env(env.unwrapped, skip_render_check=True)


def test_names_are_camel_case_with_the_variant_appended() -> None:
    assert "deictic/NameTags-v0" in IDS


def test_observations_are_descriptor_indices_and_info_has_the_propositional_state() -> None:
    env = gymnasium.make("deictic/NameTags-v0", render_mode="ansi")
    observation, info = env.reset(seed=0)
    # Without a size the first training example, [Bob, Ann], is run: D2 (RightNotOk).
    assert observation == 1 and info["descriptor"] == "D2"
    assert info["propositional"]["RobotPos"] == 1
    assert "NtagP1=Bob" in env.render()


def test_random_instances_are_reproducible_from_the_reset_seed() -> None:
    env = gymnasium.make("deictic/NameTags-v0", size=6)
    _, first = env.reset(seed=11)
    _, again = env.reset(seed=11)
    assert first == again


def test_completing_the_task_pays_ten_minus_the_action_cost() -> None:
    env = gymnasium.make("deictic/NameTags-v0")
    env.reset(seed=0)
    names = env.unwrapped.action_names
    rewards = [env.step(names.index(a))[1:3] for a in ("G", "R", "G", "PL", "L", "PR", "R")]
    assert rewards[-1] == (9.0, True) and all(r == (-1.0, False) for r in rewards[:-1])


@pytest.mark.parametrize("identifier", IDS)
def test_the_same_seed_and_actions_give_the_same_observations_in_every_env(
    identifier: str,
) -> None:
    def rollout() -> list[tuple]:
        env = gymnasium.make(identifier)
        observation, _ = env.reset(seed=3)
        actions = np.random.default_rng(3).integers(0, env.action_space.n, 300)
        trace = [observation]
        for action in actions:
            observation, reward, terminated, _, info = env.step(int(action))
            trace.append((observation, reward, terminated, info["descriptor"]))
            if terminated:
                trace.append(env.reset()[0])
        return trace

    assert rollout() == rollout()


@pytest.mark.parametrize("identifier", IDS)
def test_every_env_runs_as_a_synchronous_vector_env(identifier: str) -> None:
    envs = gymnasium.make_vec(identifier, num_envs=2, vectorization_mode="sync")
    observations, _ = envs.reset(seed=0)
    assert observations.shape == (2,) and envs.single_observation_space.contains(observations[0])
    observations, rewards, terminated, _, _ = envs.step(np.array([0, 1]))
    assert observations.shape == rewards.shape == terminated.shape == (2,)
    envs.close()


def test_the_cached_steps_match_the_world_model_step_by_step() -> None:
    env = gymnasium.make("deictic/Blocks-v0").unwrapped
    env.reset(seed=0)
    world = env.world_class.training_examples()[0]
    config = world.start()
    for action in np.random.default_rng(1).integers(0, env.action_space.n, 500).tolist():
        observation, _, terminated, _, info = env.step(action)
        config = world.step(config, env.action_names[action])
        assert observation == world.descriptor(config) - 1
        assert dict(info["propositional"]) == dict(world.propositional(config))
        assert terminated == world.is_goal(config)
        if terminated:
            env.reset()
            config = world.start()


@pytest.mark.parametrize(
    ("action", "message"),
    [
        (7, "action 7 is not in the action space; valid: an integer 0 to 4 (0=R, 1=L, 2=G"),
        (-1, "action -1 is not in the action space"),
        (1.0, "action 1.0 is not in the action space"),
        ("G", "action 'G' is not in the action space"),
        (True, "action True is not in the action space"),
        (np.array([0, 1]), "is not in the action space"),
        (np.int64(9), "action 9 is not in the action space"),
    ],
)
def test_an_action_outside_the_space_is_refused_naming_the_valid_ones(action, message) -> None:
    env = gymnasium.make("deictic/NameTags-v0")
    env.reset(seed=0)
    with pytest.raises(GymArgumentError, match=re.escape(message)):
        env.step(action)


def test_numpy_integers_and_zero_dimensional_arrays_are_accepted_as_actions() -> None:
    env = gymnasium.make("deictic/NameTags-v0")
    env.reset(seed=0)
    assert env.step(np.int32(1))[1] == -1.0 and env.step(np.array(2))[1] == -1.0


def test_a_plain_dict_instance_in_the_reset_options_is_parsed() -> None:
    env = gymnasium.make("deictic/NameTags-v0")
    observation, info = env.reset(options={"instance": {"names": ["Ann", "Bob", "Cal"]}})
    assert observation == 0 and info["propositional"]["NtagP1"] == "Ann"


@pytest.mark.parametrize(
    ("options", "error", "message"),
    [
        ({"instance": Hanoi(3)}, GymArgumentError, "must be a name_tags instance"),
        ({"instance": {"stacks": [["A"]]}}, InvalidInstanceError, "missing the key 'names'"),
        ({"instance": {"names": [f"n{i}" for i in range(40)]}}, InvalidInstanceError,
         "tags=40 is out of range for name_tags; valid: 2 to 26"),
        ({"instance": [1, 2]}, GymArgumentError, "must be a name_tags instance or its JSON"),
        ({"level": 3}, GymArgumentError, "unknown reset option 'level'; valid: 'instance'"),
    ],
)  # fmt: skip
def test_a_reset_option_the_env_cannot_run_is_refused(options, error, message) -> None:
    env = gymnasium.make("deictic/NameTags-v0")
    with pytest.raises(error, match=re.escape(message)):
        env.reset(options=options)


def test_an_instance_of_another_variant_is_refused() -> None:
    env = gymnasium.make("deictic/BinaryAddCarry-v0")
    other = BinaryAdd("01", "11")
    with pytest.raises(GymArgumentError, match="of variant 'compound'; this env runs 'carry'"):
        env.reset(options={"instance": other})


@pytest.mark.parametrize(
    ("kwargs", "error", "message"),
    [
        ({"size": -1}, SizeOutOfRangeError, "tags=-1 is out of range for name_tags; valid: 2"),
        ({"size": 2.5}, GymArgumentError, "size 2.5 must be an integer or None"),
        ({"size": "6"}, GymArgumentError, "size '6' must be an integer or None"),
        ({"variant": "fast"}, UnknownVariantError, "unknown variant 'fast' for name_tags"),
    ],
)  # fmt: skip
def test_a_bad_make_argument_is_refused_naming_the_valid_values(kwargs, error, message) -> None:
    with pytest.raises(error, match=re.escape(message)):
        gymnasium.make("deictic/NameTags-v0", **kwargs)


def test_an_unsupported_render_mode_is_refused_after_gymnasium_warns_of_it() -> None:
    message = "render_mode 'human' is not supported; valid: None, 'ansi'"
    with (
        pytest.warns(UserWarning, match="render_mode='human' that is not in the possible"),
        pytest.raises(GymArgumentError, match=re.escape(message)),
    ):
        gymnasium.make("deictic/NameTags-v0", render_mode="human")
