"""The task worlds of the seed as exact symbolic models.

Importing the package registers every world's Gymnasium environment
(``deictic/<Name>-v0``, see :mod:`worlds.gym_env`).
"""

from worlds.gym_env import register_all as _register_gym_envs

_register_gym_envs()
