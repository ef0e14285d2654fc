"""Gymnasium environments over the world registry."""

from __future__ import annotations

import gymnasium
import pytest
from gymnasium.utils.env_checker import check_env

import worlds  # noqa: F401 - registers the environments
from worlds.gym_env import env_id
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
