"""Gymnasium environments for every registered world (symbolic backend).

``import worlds`` registers ``deictic/<Name>-v0`` for each world's default variant
and ``deictic/<Name><Variant>-v0`` for the others (``deictic/BinaryAddCarry-v0``).
The observation is the deictic descriptor as an index into the world's descriptor
table (``D1`` is 0); ``info`` carries the propositional state and the descriptor's
name. Rewards follow section 5.2.6: minus the action's cost, plus 10 on completion.
"""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium
import numpy as np
from gymnasium import spaces

from worlds.base import World
from worlds.env import Env, SymbolicEnv
from worlds.registry import all_worlds, get_world

#: Reward on task completion (section 5.2.6).
COMPLETION_REWARD = 10.0
#: Steps before an episode is truncated.
MAX_EPISODE_STEPS = 1000


def env_id(world: type[World[Any]], variant: str, backend: str = "") -> str:
    """Return the Gymnasium id of ``world``'s ``variant`` (``backend`` e.g. ``"MuJoCo"``)."""
    name = "".join(part.capitalize() for part in world.name.split("_"))
    if variant != world.variants[0]:
        name += variant.capitalize()
    suffix = f"-{backend}" if backend else ""
    return f"deictic/{name}{suffix}-v0"


class DeicticEnv(gymnasium.Env[np.int64, np.int64]):
    """A world as a Gymnasium environment over the Env protocol.

    Args:
        world: Registry name of the world.
        variant: Its action-set variant (default: the first).
        size: Size parameter of the random instance drawn at each reset; ``None``
            runs the seed's first training example instead.
        render_mode: ``"ansi"`` (the propositional state as text) or ``None``.

    ``reset(options={"instance": world_instance})`` runs a given instance.
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["ansi"], "render_fps": 4}

    def __init__(
        self,
        world: str,
        variant: str | None = None,
        size: int | None = None,
        render_mode: str | None = None,
    ) -> None:
        self.world_class = get_world(world)
        self.variant = self.world_class.check_variant(variant)
        self.size = size
        self.render_mode = render_mode
        self._example = self.world_class.training_examples(self.variant)[0]
        self.action_names = [a.name for a in self._example.actions]
        self.action_space = spaces.Discrete(len(self.action_names))
        self.observation_space = spaces.Discrete(len(self._example.descriptor_table))
        self.backend: Env = self.make_backend()

    def make_backend(self) -> Env:
        """Return the Env-protocol backend (symbolic here; MuJoCo in ``scenes``)."""
        return SymbolicEnv()

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.int64, dict[str, Any]]:
        """Set up an instance and return the first observation."""
        super().reset(seed=seed)
        instance = (options or {}).get("instance")
        if instance is None:
            instance = (
                self._example
                if self.size is None
                else self.world_class.random(self.np_random, self.size, self.variant)
            )
        self.backend.reset(instance)
        return self._observation(), self._info()

    def step(self, action: np.int64) -> tuple[np.int64, float, bool, bool, dict[str, Any]]:
        """Perform one world action; reward is minus its cost, plus 10 on completion."""
        outcome = self.backend.act(self.action_names[int(action)])
        reward = -outcome.cost + (COMPLETION_REWARD if outcome.complete else 0.0)
        return self._observation(), reward, outcome.complete, False, self._info()

    def render(self) -> str | None:
        """Return the propositional state as text in ``"ansi"`` mode."""
        if self.render_mode != "ansi":
            return None
        pairs = self.backend.world.propositional(self.backend.state())
        return ", ".join(f"{name}={value}" for name, value in pairs) + "\n"

    def _observation(self) -> np.int64:
        return np.int64(self.backend.descriptor() - 1)

    def _info(self) -> dict[str, Any]:
        world, state = self.backend.world, self.backend.state()
        return {
            "propositional": dict(world.propositional(state)),
            "descriptor": f"D{self.backend.descriptor()}",
        }


def register_all() -> None:
    """Register ``deictic/<Name>-v0`` for every world and variant (idempotent)."""
    for world in all_worlds():
        for variant in world.variants:
            identifier = env_id(world, variant)
            if identifier in gymnasium.registry:
                continue
            gymnasium.register(
                id=identifier,
                entry_point="worlds.gym_env:DeicticEnv",
                kwargs={"world": world.name, "variant": variant},
                max_episode_steps=MAX_EPISODE_STEPS,
            )
