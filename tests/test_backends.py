"""Env backends by name: symbolic, and the MuJoCo physics of the worlds with scenes."""

import pytest

from deictic.backends import make_env
from learner.errors import UsageError
from learner.learn import learn
from learner.options import LearnOptions
from scenes.physical_env import PhysicalEnv
from worlds.env import SymbolicEnv
from worlds.two_rooms import TwoRooms


def test_each_backend_name_gives_its_env():
    assert isinstance(make_env("symbolic", "hanoi"), SymbolicEnv)
    env = make_env("mujoco", "two_rooms")
    assert isinstance(env, PhysicalEnv)
    env.close()


@pytest.mark.usefixtures("inspect_unstaged")
def test_unknown_backends_and_worlds_without_scenes_are_usage_errors():
    with pytest.raises(UsageError, match="unknown backend 'unity'; valid: symbolic, mujoco"):
        make_env("unity", "two_rooms")
    with pytest.raises(UsageError, match="world 'inspect' has no MuJoCo scene"):
        make_env("mujoco", "inspect")


def test_learning_two_rooms_on_physics_gives_the_symbolic_policy_and_counts():
    options = LearnOptions(algo="memory")
    symbolic = learn(TwoRooms, None, options)
    env = make_env("mujoco", "two_rooms")
    physics = learn(TwoRooms, None, options, env=env)
    env.close()
    assert physics.policy.to_json() == symbolic.policy.to_json()
    assert (physics.physical_actions, physics.episodes) == (
        symbolic.physical_actions,
        symbolic.episodes,
    )
    assert env.counters.sim_seconds > 0
