"""MuJoCo scenes of the task worlds, the physics Env and its Gymnasium environments.

Importing the package registers ``deictic/<Name>-MuJoCo-v0`` for every world that has a
scene (see :mod:`scenes.registry`); nothing heavy is imported until ``gymnasium.make``.
"""

from scenes.registry import register_gym_envs as _register_gym_envs

_register_gym_envs()
