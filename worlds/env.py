"""The Env protocol (what the learner sees) and its symbolic implementation.

The learner talks to a world only through :class:`Env`, so the same learning code
runs on the exact symbolic model (:class:`SymbolicEnv`) and on the MuJoCo scenes.
"""

from __future__ import annotations

from collections.abc import Hashable
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

from worlds.base import World


@dataclass
class Counters:
    """What an environment has been asked to do so far.

    Attributes:
        physical_actions: Physical actions attempted (legal or not).
        mental_actions: Focus actions performed by the env, plus the policy actions
            (``x1..xk``, ``q``, ``Q``) that the executor or learner records.
        episodes: Calls to ``reset`` (the seed's ``Env.Init``).
        cost: Energy debited, in the world's cost units.
        sim_seconds: Simulated time spent (0 on the symbolic backend).
        restarts: Events that changed the world in the middle of a run, after which
            the run starts anew from the perceived configuration (the executor then
            forgets the configurations it saw and resets its mental state).
    """

    physical_actions: int = 0
    mental_actions: int = 0
    episodes: int = 0
    cost: float = 0.0
    sim_seconds: float = 0.0
    restarts: int = 0


@dataclass(frozen=True, slots=True)
class StepResult:
    """The outcome of one ``Env.act``.

    Attributes:
        cost: Energy debited for the attempt.
        changed: Whether the configuration changed (``False`` for an illegal action).
        complete: Whether the task is complete after the action.
    """

    cost: float
    changed: bool
    complete: bool


class Env(Protocol):
    """The environment interface (docs/design.md, "The Env contract").

    Implementations: :class:`SymbolicEnv` here, and the MuJoCo ``PhysicalEnv`` in
    ``scenes``.
    """

    counters: Counters

    @property
    def world(self) -> World[Any]:
        """The instance environment currently set up."""
        ...

    def reset(self, instance: World[Any]) -> None:
        """Set ``instance`` up in its start configuration; counts one episode."""
        ...

    def state(self) -> Hashable:
        """Return the full Markov state (hidden information included)."""
        ...

    def descriptor(self) -> int:
        """Return the deictic descriptor number from what the robot perceives."""
        ...

    def act(self, action: str) -> StepResult:
        """Attempt one physical or focus action (task or reversal action)."""
        ...


class ForwardingEnv:
    """An Env wrapper that hands every call of the protocol to the env it wraps.

    Wrappers (interruptions, filming) subclass it and override only what they add.

    Args:
        env: The wrapped environment.
    """

    def __init__(self, env: Env) -> None:
        self.env = env

    @property
    def counters(self) -> Counters:
        """The wrapped environment's counters."""
        return self.env.counters

    @property
    def world(self) -> World[Any]:
        """The instance environment currently set up."""
        return self.env.world

    def reset(self, instance: World[Any]) -> None:
        """Set ``instance`` up in the wrapped environment."""
        self.env.reset(instance)

    def state(self) -> Hashable:
        """The wrapped environment's (perceived) configuration."""
        return self.env.state()

    def descriptor(self) -> int:
        """The descriptor the robot perceives now."""
        return self.env.descriptor()

    def act(self, action: str) -> StepResult:
        """Perform ``action`` in the wrapped environment."""
        return self.env.act(action)


@runtime_checkable
class ChangeableEnv(Protocol):
    """An Env on which a world-declared event can change the configuration."""

    def change(self, config: Hashable) -> None:
        """Make ``config`` the current configuration; count one ``counters.restarts``."""
        ...


class SymbolicEnv:
    """The Env protocol on a world's exact transition model."""

    def __init__(self) -> None:
        self.counters = Counters()
        self._world: World[Any] | None = None
        self._config: Hashable | None = None

    @property
    def world(self) -> World[Any]:
        """The instance environment currently set up.

        Raises:
            RuntimeError: Before the first :meth:`reset`.
        """
        if self._world is None:
            raise RuntimeError("SymbolicEnv.reset must be called before use")
        return self._world

    def reset(self, instance: World[Any]) -> None:
        """Set ``instance`` up in its start configuration; counts one episode."""
        self._world = instance
        self._config = instance.start()
        self.counters.episodes += 1

    def state(self) -> Hashable:
        """Return the current configuration (it is the full Markov state)."""
        self.world  # noqa: B018 - raises before reset
        return self._config

    def change(self, config: Hashable) -> None:
        """An event of the world changed it: the configuration becomes ``config``.

        ``config`` comes from :meth:`~worlds.base.World.event` (then
        :meth:`~worlds.base.World.refocused`); the run starts anew from it, so
        ``counters.restarts`` counts one.
        """
        self.world  # noqa: B018 - raises before reset
        self._config = config
        self.counters.restarts += 1

    def descriptor(self) -> int:
        """Return the descriptor number of the current configuration."""
        return self.world.descriptor(self._config)

    def act(self, action: str) -> StepResult:
        """Attempt ``action`` on the current configuration."""
        world = self.world
        spec = world.action(action)
        after = world.step(self._config, action)
        changed = after != self._config
        self._config = after
        if spec.kind == "physical":
            self.counters.physical_actions += 1
        else:
            self.counters.mental_actions += 1
        self.counters.cost += spec.cost
        return StepResult(cost=spec.cost, changed=changed, complete=world.is_goal(after))
