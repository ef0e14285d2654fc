"""The seed's training protocol for the value-based learners (sections 1.1.6, 5.2.6).

Train on one fixed instance environment until the greedy policy solves every start
configuration of it. The schedule follows chapter 1: "the robot was started in all
792 initial states and then allowed to concentrate on the ones it was having trouble
with":

1. a *round* runs one episode from each start of a list, in an order shuffled by the
   seeded generator; the first round takes every start;
2. after a round its starts are checked; those the greedy policy does not solve form
   the next round;
3. when a round's starts are all solved, every start is checked again (learning may
   have broken earlier ones); the failing ones form the next round, and training
   stops when none fails.

An episode ends at the goal or after ``episode_step_limit`` actions. Checks follow
the greedy policy on the transitions the robot has already experienced and take no
robot action, so they are not counted: the counts are the training actions and
episodes only, as the seed's robot counts them. The budget bounds every attempted
world action (physical and focus) and the episodes.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from learner.baselines.tabular import UNVISITED, TabularTask
from learner.errors import LearnerError, UsageError

#: Default cap on the actions of one episode.
EPISODE_STEP_LIMIT = 1000


class BudgetExhaustedError(LearnerError):
    """The action or episode budget ran out before the greedy policy solved every start."""


class Learner(Protocol):
    """What the protocol needs of a learner (Q-learning, R-max)."""

    name: str
    task: TabularTask
    action_counts: list[int]

    def run_episode(self, start: int, max_steps: int) -> int:
        """Run one episode; return the actions attempted."""
        ...

    def greedy_action(self, state: int) -> int:
        """Return the learned policy's action index in ``state``."""
        ...

    def unsolved(self, starts: list[int], step_limit: int) -> list[int]:
        """Return the starts the learned policy does not solve, checked offline."""
        ...

    def values_learned(self) -> int:
        """Return the number of (state, action) values or model entries learned."""
        ...


@dataclass(frozen=True)
class Budget:
    """Limits of one training run; ``None`` means unlimited.

    Attributes:
        max_actions: World actions (physical and focus) the robot may attempt.
        max_episodes: Episodes (environment set-ups) it may use.
        episode_step_limit: Actions after which an episode is cut off.
    """

    max_actions: int | None = None
    max_episodes: int | None = None
    episode_step_limit: int = EPISODE_STEP_LIMIT

    def __post_init__(self) -> None:
        for name in ("max_actions", "max_episodes", "episode_step_limit"):
            value = getattr(self, name)
            if value is not None and value < 1:
                raise UsageError(f"{name.replace('_', '-')} {value} is not a positive integer")


@dataclass
class TrainingResult:
    """The counts of one training run.

    Attributes:
        converged: Whether the greedy policy solves every start.
        physical_actions: Physical actions attempted while training.
        mental_actions: Focus actions attempted while training.
        episodes: Training episodes (environment set-ups).
        rounds: Rounds of the schedule.
        starts: Start configurations.
        unsolved_starts: Starts still unsolved at the end (0 when converged).
        states_visited: Distinct propositional states met.
        values_learned: (State, action) values (Q-learning) or known model pairs
            (R-max) learned.
        learning_seconds: Wall time inside the learning episodes (checks excluded).
        wall_seconds: Wall time of the whole run.
    """

    converged: bool
    physical_actions: int
    mental_actions: int
    episodes: int
    rounds: int
    starts: int
    unsolved_starts: int
    states_visited: int
    values_learned: int
    learning_seconds: float
    wall_seconds: float

    @property
    def actions(self) -> int:
        """Every action attempted (physical and focus)."""
        return self.physical_actions + self.mental_actions

    @property
    def actions_per_second(self) -> float:
        """Actions attempted per second of the learning loop."""
        return self.actions / self.learning_seconds if self.learning_seconds > 0 else 0.0


def greedy_path(learner: Learner, start: int, step_limit: int) -> list[int] | None:
    """Return the learned policy's actions from ``start`` to the goal, or ``None``.

    The policy is followed on the transitions the robot has experienced, offline (no
    robot action): it fails on a pair never attempted, on revisiting a state, or after
    ``step_limit`` actions.
    """
    task, width = learner.task, learner.task.action_count
    state, seen, path = start, {start}, []
    while not task.is_goal[state]:
        action = learner.greedy_action(state)
        state = task.next_state[state * width + action]
        path.append(action)
        if state == UNVISITED or state in seen or len(path) > step_limit:
            return None
        seen.add(state)
    return path


def train(learner: Learner, budget: Budget, rng: np.random.Generator) -> TrainingResult:
    """Train ``learner`` on its task's starts until its greedy policy solves all.

    Args:
        learner: A Q-learning or R-max learner on a :class:`TabularTask`.
        budget: The limits.
        rng: Shuffles the rounds.

    Returns:
        The counts; ``converged`` is ``False`` when the budget ran out first.
    """
    began = time.perf_counter()
    starts = list(dict.fromkeys(learner.task.start_ids))
    limit = budget.episode_step_limit
    actions, episodes, rounds, learning = 0, 0, 0, 0.0
    pending = starts
    while pending:
        rounds += 1
        for start in rng.permutation(len(pending)).tolist():
            if _spent(budget, actions, episodes):
                unsolved = learner.unsolved(starts, limit)
                return _result(learner, False, episodes, rounds, starts, unsolved, learning, began)
            room = limit if budget.max_actions is None else min(limit, budget.max_actions - actions)
            tick = time.perf_counter()
            actions += learner.run_episode(pending[start], room)
            learning += time.perf_counter() - tick
            episodes += 1
        pending = learner.unsolved(pending, limit)
        if not pending:
            pending = learner.unsolved(starts, limit)
    return _result(learner, True, episodes, rounds, starts, [], learning, began)


def _spent(budget: Budget, actions: int, episodes: int) -> bool:
    return (budget.max_actions is not None and actions >= budget.max_actions) or (
        budget.max_episodes is not None and episodes >= budget.max_episodes
    )


def _result(
    learner: Learner,
    converged: bool,
    episodes: int,
    rounds: int,
    starts: list[int],
    unsolved: list[int],
    learning: float,
    began: float,
) -> TrainingResult:
    task = learner.task
    counts = zip(learner.action_counts, task.action_is_physical, strict=True)
    physical = sum(n for n, is_physical in counts if is_physical)
    return TrainingResult(
        converged=converged,
        physical_actions=physical,
        mental_actions=sum(learner.action_counts) - physical,
        episodes=episodes,
        rounds=rounds,
        starts=len(starts),
        unsolved_starts=len(unsolved),
        states_visited=task.state_count,
        values_learned=learner.values_learned(),
        learning_seconds=learning,
        wall_seconds=time.perf_counter() - began,
    )
