"""Tabular one-step Q-learning with epsilon-greedy exploration (Watkins; seed 2.1, 5.2.6).

The update after each action ``a`` from state ``s`` to ``s'`` with reward ``r`` is
``Q[s][a] += learning_rate * (r + discount * max Q[s'] - Q[s][a])``, without the
bootstrap term when ``s'`` completes the task. Q-values start at ``initial_value``
(0 by default, which is optimistic against the -1-per-action reward and so drives
exploration); greedy ties go to the first action in the world's order. Random numbers
are drawn from a seeded :class:`numpy.random.Generator` in blocks, one uniform and one
action index per step whatever the branch taken, so a seed fixes the whole run.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from learner.baselines.protocol import greedy_path
from learner.baselines.tabular import UNVISITED, TabularTask
from learner.errors import UsageError

#: Random numbers drawn per block (uniforms for epsilon, indices for random actions).
RANDOM_BLOCK = 1 << 14


@dataclass(frozen=True)
class QLearningOptions:
    """Q-learning's tuning: "a typical setup and tuning" (seed 1.1.6).

    Attributes:
        learning_rate: Step size alpha of the update, in (0, 1] (default 0.5:
            the worlds are deterministic, and 0.1 needs about five times the actions).
        discount: Discount factor gamma, in (0, 1] (default 0.95).
        epsilon: Probability of a uniformly random action, in [0, 1) (default 0.1).
        initial_value: Initial Q-value of every pair (default 0.0).
    """

    learning_rate: float = 0.5
    discount: float = 0.95
    epsilon: float = 0.1
    initial_value: float = 0.0

    def __post_init__(self) -> None:
        if not 0.0 < self.learning_rate <= 1.0:
            raise UsageError(f"learning rate {self.learning_rate} is outside (0, 1]")
        if not 0.0 < self.discount <= 1.0:
            raise UsageError(f"discount {self.discount} is outside (0, 1]")
        if not 0.0 <= self.epsilon < 1.0:
            raise UsageError(f"epsilon {self.epsilon} is outside [0, 1)")


class QLearner:
    """Q-learning on a :class:`TabularTask`.

    Attributes:
        task: The compiled world.
        options: The tuning.
        q: ``q[s][a]``, the Q-value of action index ``a`` in state id ``s``.
        action_counts: Actions attempted so far, per action index.
    """

    name = "qlearning"

    def __init__(self, task: TabularTask, options: QLearningOptions, rng: np.random.Generator):
        self.task = task
        self.options = options
        self.rng = rng
        self.q: list[list[float]] = []
        self.action_counts = [0] * task.action_count
        self._grow()
        self._uniforms: list[float] = []
        self._random_actions: list[int] = []
        self._next_draw = 0

    def _grow(self) -> None:
        row = [self.options.initial_value] * self.task.action_count
        self.q.extend(list(row) for _ in range(self.task.state_count - len(self.q)))

    def _draw_block(self) -> None:
        self._uniforms = self.rng.random(RANDOM_BLOCK).tolist()
        self._random_actions = self.rng.integers(0, self.task.action_count, RANDOM_BLOCK).tolist()
        self._next_draw = 0

    def run_episode(self, start: int, max_steps: int) -> int:
        """Run one learning episode from state id ``start``.

        The episode ends when the task is complete or after ``max_steps`` actions.

        Returns:
            The number of actions attempted.
        """
        task, q, counts = self.task, self.q, self.action_counts
        next_state, reward, is_goal = task.next_state, task.reward, task.is_goal
        width = task.action_count
        alpha, gamma, epsilon = (
            self.options.learning_rate,
            self.options.discount,
            self.options.epsilon,
        )
        uniforms, random_actions, draw = self._uniforms, self._random_actions, self._next_draw
        state, steps = start, 0
        while steps < max_steps:
            if draw == len(uniforms):
                self._draw_block()
                uniforms, random_actions, draw = self._uniforms, self._random_actions, 0
            row = q[state]
            action = random_actions[draw] if uniforms[draw] < epsilon else row.index(max(row))
            draw += 1
            index = state * width + action
            reached = next_state[index]
            if reached == UNVISITED:
                reached = task.expand(state, action)
                self._grow()
            counts[action] += 1
            steps += 1
            if is_goal[reached]:
                row[action] += alpha * (reward[index] - row[action])
                break
            row[action] += alpha * (reward[index] + gamma * max(q[reached]) - row[action])
            state = reached
        self._next_draw = draw
        return steps

    def greedy_action(self, state: int) -> int:
        """Return the greedy action index in ``state`` (first of the tied maxima)."""
        row = self.q[state]
        return row.index(max(row))

    def unsolved(self, starts: Sequence[int], step_limit: int) -> list[int]:
        """Return the starts from which the greedy policy does not reach the goal.

        Checked offline with :func:`learner.baselines.protocol.greedy_path`.
        """
        return [start for start in starts if greedy_path(self, start, step_limit) is None]

    def values_learned(self) -> int:
        """Return the number of (state, action) Q-values updated at least once."""
        return sum(1 for reached in self.task.next_state if reached != UNVISITED)
