"""Gymnasium environments for every registered world (symbolic backend).

``import worlds`` registers ``deictic/<Name>-v0`` for each world's default variant
and ``deictic/<Name><Variant>-v0`` for the others (``deictic/BinaryAddCarry-v0``).
The observation is the deictic descriptor as an index into the world's descriptor
table (``D1`` is 0); ``info`` carries the propositional state and the descriptor's
name. Rewards follow section 5.2.6: minus the action's cost, plus 10 on completion.
"""

from __future__ import annotations

from typing import Any, ClassVar, NoReturn

import gymnasium
import numpy as np
from gymnasium import spaces

from worlds.base import World, check_size
from worlds.env import Env
from worlds.errors import GymArgumentError
from worlds.registry import all_worlds, get_world
from worlds.transition_cache import TransitionCache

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
    """A world as a Gymnasium environment, strict about its arguments.

    Args:
        world: Registry name of the world.
        variant: Its action-set variant (default: the first).
        size: Size parameter of the random instance drawn at each reset (an integer
            within the world's ``size_limits``); ``None`` runs the seed's first
            training example instead.
        render_mode: ``"ansi"`` (the propositional state as text) or ``None``.

    ``reset(options={"instance": ...})`` runs a given instance: an instance of the
    same world and variant, or its JSON document (a plain dict, held to the same
    limits as files, :meth:`worlds.base.World.parse`). ``step`` takes an integer
    action in ``0..n-1`` (Python or NumPy). Anything else raises
    :class:`~worlds.errors.GymArgumentError` (or the world's own error) naming the
    bad value and the valid ones. On the symbolic backend each transition is
    computed once per instance and replayed afterwards
    (:class:`worlds.transition_cache.TransitionCache`).

    Raises:
        GymArgumentError: For a bad ``size`` type or ``render_mode``.
        SizeOutOfRangeError: For a ``size`` outside the world's limits.
        UnknownWorldError, UnknownVariantError: For unknown names.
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
        if size is not None:
            if isinstance(size, bool) or not isinstance(size, int | np.integer):
                raise GymArgumentError(f"size {size!r} must be an integer or None")
            size = check_size(self.world_class, int(size))
        self.size = size
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            valid = ", ".join(repr(m) for m in (None, *self.metadata["render_modes"]))
            raise GymArgumentError(f"render_mode {render_mode!r} is not supported; valid: {valid}")
        self.render_mode = render_mode
        self._example = self.world_class.training_examples(self.variant)[0]
        self.action_names = [a.name for a in self._example.actions]
        self.action_space = spaces.Discrete(len(self.action_names))
        self.observation_space = spaces.Discrete(len(self._example.descriptor_table))
        self.backend: Env | None = self.make_backend()
        self._cache: TransitionCache | None = None
        self._state = 0

    def make_backend(self) -> Env | None:
        """Return the Env-protocol backend; ``None`` (here) is the memoised symbolic
        model. ``scenes.gym_env`` returns the MuJoCo one."""
        return None

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.int64, dict[str, Any]]:
        """Set up an instance and return the first observation."""
        super().reset(seed=seed)
        instance = self._chosen_instance(options or {})
        if self.backend is not None:
            self.backend.reset(instance)
            return self._observation(), self._info()
        if self._cache is None or self._cache.instance is not instance:
            self._cache = TransitionCache(instance, COMPLETION_REWARD)
        self._state = self._cache.start()
        observation, info = self._cache.view(self._state)
        return observation, dict(info)

    def _chosen_instance(self, options: dict[str, Any]) -> World[Any]:
        """The instance ``reset`` runs: ``options["instance"]``, random or the example."""
        unknown = sorted(set(options) - {"instance"}, key=str)
        if unknown:
            raise GymArgumentError(f"unknown reset option {unknown[0]!r}; valid: 'instance'")
        instance = options.get("instance")
        if instance is None:
            if self.size is None:
                return self._example
            return self.world_class.random(self.np_random, self.size, self.variant)
        if isinstance(instance, dict):
            return self.world_class.parse(instance, self.variant)
        if not isinstance(instance, self.world_class):
            raise GymArgumentError(
                f"reset option 'instance' must be a {self.world_class.name} instance or its "
                f"JSON dict, got {type(instance).__name__}"
            )
        if instance.variant != self.variant:
            raise GymArgumentError(
                f"reset option 'instance' is of variant {instance.variant!r}; this env runs "
                f"{self.variant!r}"
            )
        return instance.check_limits()

    def step(self, action: Any) -> tuple[np.int64, float, bool, bool, dict[str, Any]]:
        """Perform one world action; reward is minus its cost, plus 10 on completion.

        Raises:
            GymArgumentError: If ``action`` is not an integer in ``0..n-1``.
        """
        index = action if type(action) is int else self._index(action)
        if not 0 <= index < len(self.action_names):
            self._refuse(action)
        if self._cache is not None:
            self._state, observation, reward, terminated, info = self._cache.step(
                self._state, index
            )
            return observation, reward, terminated, False, dict(info)
        if self.backend is None:
            raise gymnasium.error.ResetNeeded("call reset before step")
        outcome = self.backend.act(self.action_names[index])
        reward = -outcome.cost + (COMPLETION_REWARD if outcome.complete else 0.0)
        return self._observation(), reward, outcome.complete, False, self._info()

    def _index(self, action: Any) -> int:
        """The action index of a NumPy integer (or 0-d integer array)."""
        if isinstance(action, np.ndarray) and action.shape == ():
            action = action[()]
        if isinstance(action, np.integer):
            return int(action)
        self._refuse(action)

    def _refuse(self, action: Any) -> NoReturn:
        names = ", ".join(f"{i}={name}" for i, name in enumerate(self.action_names))
        shown = str(action) if isinstance(action, np.generic | np.ndarray) else repr(action)
        raise GymArgumentError(
            f"action {shown} is not in the action space; valid: an integer 0 to "
            f"{len(self.action_names) - 1} ({names})"
        )

    def render(self) -> str | None:
        """Return the propositional state as text in ``"ansi"`` mode."""
        if self.render_mode != "ansi":
            return None
        if self.backend is None:
            world, state = self._cache.instance, self._cache.config(self._state)
        else:
            world, state = self.backend.world, self.backend.state()
        pairs = world.propositional(state)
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
