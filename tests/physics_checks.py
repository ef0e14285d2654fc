"""Shared checks of the physics tests: the state trajectory of an episode on a PhysicalEnv."""

from scenes.physical_env import PhysicalEnv
from worlds.base import World


def trajectory(env: PhysicalEnv, world: World, actions: tuple[str, ...] | str) -> list[bytes]:
    """Reset ``env`` to ``world``, perform ``actions``; return ``qpos`` and ``qvel`` after each."""
    env.reset(world)
    states = []
    for action in actions:
        env.act(action)
        data = env.stage.scene.data
        states.append(data.qpos.tobytes() + data.qvel.tobytes())
    return states
