"""Shared checks of the physics tests: the state trajectory of an episode on a PhysicalEnv."""

import mujoco
import numpy as np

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


def knock_to(model: mujoco.MjModel, data: mujoco.MjData, body: str, where: np.ndarray) -> None:
    """Test set-up: the free ``body`` knocked to ``where`` (world frame, shape (3,),
    metres) by something other than the robot, at rest there one physics step later."""
    joint = model.body(body).jntadr[0]
    address, dof = model.jnt_qposadr[joint], model.jnt_dofadr[joint]
    data.qpos[address : address + 3] = where
    data.qvel[dof : dof + 6] = 0.0
    mujoco.mj_step(model, data)  # a knock takes time
