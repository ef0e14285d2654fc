"""Lazy integer compilation of a world's start set, the simulator cache of the baselines.

Each distinct propositional state gets an integer id on its first visit, and each
transition ``(state id, action index)`` is memoised in flat Python lists the first
time the robot attempts it, so that :meth:`World.step` runs once per transition and
the learning loops run over integers only. The memo is the *simulator's* cache, not
the learner's knowledge: every attempted action is still counted as a robot action by
the learners. Ids are given in first-visit order, so the same run gives the same ids.
"""

from __future__ import annotations

from collections.abc import Hashable, Sequence
from typing import Any, Protocol

from learner.errors import LearnerError
from worlds.base import Action

#: Reward on completing the task, on top of the action's cost (section 5.2.6).
GOAL_REWARD = 10.0

#: The least cost a baseline pays for an action: "each action costs the robot 1 unit"
#: (5.2.6). The worlds' free focus actions (blocks' UP/NEXT/PUT, keyed_rooms' NK) would
#: otherwise give zero-reward loops in which optimistic Q-values never fall, and Q-learning
#: cycles on them for ever; dearer actions (green_box's PP, 3) keep their cost.
LEAST_ACTION_COST = 1.0

#: Marks a transition of :attr:`TabularTask.next_state` that was never attempted.
UNVISITED = -1


class NonMarkovFeaturesError(LearnerError):
    """Two different configurations share one propositional state."""


class TabularWorld(Protocol):
    """What the baselines need of an instance environment.

    Every :class:`worlds.base.World` fits; so do the thin adapters of
    :mod:`learner.baselines.variants`.
    """

    name: str

    @property
    def actions(self) -> tuple[Action, ...]:
        """The action set, in the world's order."""
        ...

    def start(self) -> Any:
        """The start configuration."""
        ...

    def step(self, config: Any, action: str) -> Any:
        """The configuration after attempting ``action``."""
        ...

    def is_goal(self, config: Any) -> bool:
        """Whether ``config`` completes the task."""
        ...

    def propositional(self, config: Any) -> tuple[tuple[str, Any], ...]:
        """The seed's propositional features of ``config``."""
        ...

    def describe(self) -> str:
        """A one-line description of the instance."""
        ...


class TabularTask:
    """A world's start set as a lazily built deterministic integer MDP.

    States are keyed by ``world.propositional(config)``: the baselines' state is the
    seed's propositional description. The configuration behind each state is kept for
    stepping; if two configurations ever share a propositional state the features are
    not Markov and :class:`NonMarkovFeaturesError` is raised.

    Attributes:
        action_names: The world's task actions, in its order (reversal actions are
            never used by the baselines).
        action_costs: What each costs the learner: the world's cost, at least
            :data:`LEAST_ACTION_COST`.
        action_is_physical: Whether each action is physical (else a focus action).
        action_count: Number of actions, ``len(action_names)``.
        next_state: Flat list; ``next_state[s * action_count + a]`` is the id reached
            by action ``a`` in state ``s``, or :data:`UNVISITED`.
        reward: Flat list like :attr:`next_state`: ``-cost`` plus :data:`GOAL_REWARD`
            when the action completes the task (0 for unvisited transitions).
        is_goal: Per state id, whether it is task complete (episodes end there).
        start_ids: The state id of each start configuration, in the given order.
    """

    def __init__(self, starts: Sequence[TabularWorld], goal_reward: float = GOAL_REWARD) -> None:
        """Compile the start configurations of ``starts``.

        Args:
            starts: Instance environments whose start configurations are the start
                set; they must share one action set. Each state is stepped by the
                instance it was first reached from.
            goal_reward: Reward on completion, added to the last action's ``-cost``.

        Raises:
            LearnerError: If ``starts`` is empty or mixes action sets.
        """
        if not starts:
            raise LearnerError("a baseline needs at least one start configuration")
        actions: tuple[Action, ...] = starts[0].actions
        for instance in starts:
            if tuple(a.name for a in instance.actions) != tuple(a.name for a in actions):
                raise LearnerError(
                    f"start instances mix action sets: {instance.describe()} differs from "
                    f"{starts[0].describe()}"
                )
        self.goal_reward = goal_reward
        self.action_names = tuple(a.name for a in actions)
        self.action_costs = tuple(max(float(a.cost), LEAST_ACTION_COST) for a in actions)
        self.action_is_physical = tuple(a.kind == "physical" for a in actions)
        self.action_count = len(actions)
        self.next_state: list[int] = []
        self.reward: list[float] = []
        self.is_goal: list[bool] = []
        self._ids: dict[Hashable, int] = {}
        self._configs: list[Hashable] = []
        self._owners: list[TabularWorld] = []
        self.start_ids = [self._state_id(inst, inst.start()) for inst in starts]

    @property
    def state_count(self) -> int:
        """Number of distinct propositional states visited so far."""
        return len(self._configs)

    def config(self, state: int) -> Hashable:
        """Return the configuration behind state id ``state``."""
        return self._configs[state]

    def _state_id(self, owner: TabularWorld, config: Hashable) -> int:
        key = owner.propositional(config)
        state = self._ids.get(key)
        if state is not None:
            if self._configs[state] != config:
                raise NonMarkovFeaturesError(
                    f"{owner.name}: configurations {self._configs[state]!r} and {config!r} "
                    f"share the propositional state {key!r}"
                )
            return state
        state = len(self._configs)
        self._ids[key] = state
        self._configs.append(config)
        self._owners.append(owner)
        self.is_goal.append(bool(owner.is_goal(config)))
        self.next_state.extend([UNVISITED] * self.action_count)
        self.reward.extend([0.0] * self.action_count)
        return state

    def expand(self, state: int, action: int) -> int:
        """Simulate ``action`` in ``state`` for the first time and memoise the result.

        Args:
            state: A state id.
            action: An action index.

        Returns:
            The id of the state reached.
        """
        owner = self._owners[state]
        after = owner.step(self._configs[state], self.action_names[action])
        reached = self._state_id(owner, after)
        index = state * self.action_count + action
        self.next_state[index] = reached
        self.reward[index] = -self.action_costs[action] + (
            self.goal_reward if self.is_goal[reached] else 0.0
        )
        return reached

    def step(self, state: int, action: int) -> int:
        """Return the state reached by ``action`` in ``state`` (memoised)."""
        reached = self.next_state[state * self.action_count + action]
        return reached if reached != UNVISITED else self.expand(state, action)
