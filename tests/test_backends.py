"""Env backends by name: symbolic, and the MuJoCo physics of the worlds with scenes."""

import pytest

from learner.backends import make_env
from learner.errors import UsageError
from scenes.physical_env import PhysicalEnv
from worlds.env import SymbolicEnv


def test_each_backend_name_gives_its_env():
    assert isinstance(make_env("symbolic", "hanoi"), SymbolicEnv)
    env = make_env("mujoco", "two_rooms")
    assert isinstance(env, PhysicalEnv)
    env.close()


def test_unknown_backends_and_worlds_without_scenes_are_usage_errors():
    with pytest.raises(UsageError, match="unknown backend 'unity'; valid: symbolic, mujoco"):
        make_env("unity", "two_rooms")
    with pytest.raises(UsageError, match="world 'hanoi' has no MuJoCo scene"):
        make_env("mujoco", "hanoi")
