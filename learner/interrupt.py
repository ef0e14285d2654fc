"""Interruptible policies (seed 7.3.3): an errand in the middle of a run, then resume.

A running policy is interrupted by an event (the battery falls low, a request of
higher priority arrives). The robot saves its situation (its configuration; the
executor keeps the mental one, the active sub-policy, untouched), runs the errand,
comes back by undoing the errand's transitions (each world's :meth:`World.undo`,
section 6.4), re-perceives and resumes where it stopped.

:class:`InterruptingEnv` does all this as an Env-protocol wrapper, so the executor
and the evaluator run unchanged, on any backend: before each run it runs the policy
once uninterrupted (the baseline), draws the ``K`` interruption moments uniformly
(with replacement) among the baseline's perception cycles, and then interrupts the
real run at the start of those cycles. It sums the interruptions and the *extra
actions*: the actions of the interrupted run (errands, returns and the policy's own)
minus those of the same run uninterrupted.

With ``changes``, an event of the world (:meth:`World.event`) moves an object while
the robot is away; back, the robot finds the changed configuration with its focus as
at a start (:meth:`World.refocused`), and the executor goes on from it as from a new
start (``counters.restarts``).
"""

from __future__ import annotations

from collections.abc import Hashable
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from learner.errors import UsageError
from learner.executor import execute
from learner.policy import MAIN, QUIT, Policy
from worlds.base import World, draw
from worlds.env import ChangeableEnv, Env, ForwardingEnv, StepResult

#: One performed transition: (state before, action, state after).
Transition = tuple[Hashable, str, Hashable]


class Errand(Protocol):
    """What the robot does when interrupted, before it comes back."""

    def run(self, env: Env, rng: np.random.Generator) -> list[Transition]:
        """Perform the errand on ``env`` and return the transitions that changed it."""
        ...


def perform(env: Env, action: str, done: list[Transition]) -> StepResult:
    """Perform ``action`` on ``env`` and append the transition to ``done`` if it changed."""
    before = env.state()
    outcome = env.act(action)
    if outcome.changed:
        done.append((before, action, env.state()))
    return outcome


@dataclass(frozen=True)
class RandomErrand:
    """A request that makes the robot perform a few random task actions.

    Attributes:
        lengths: Inclusive range of the number of actions (drawn uniformly).
        excursion: Draw only actions that are legal where the robot is (by the
            world's model of the perceived configuration): a short excursion in
            which every action changes something. Otherwise any task action, illegal
            ones included (an illegal one is attempted and refused).
        without_reversal_skills: With ``excursion``, draw only actions whose undo
            needs no physical reversal action, for a stage that has no skills for
            them or fails in them (keyed_rooms: turns and the focus move; blocks:
            focus moves).
    """

    lengths: tuple[int, int] = (1, 4)
    excursion: bool = False
    without_reversal_skills: bool = False

    def __post_init__(self) -> None:
        low, high = self.lengths
        if not 1 <= low <= high:
            raise UsageError(f"errand lengths {self.lengths} must satisfy 1 <= low <= high")

    def run(self, env: Env, rng: np.random.Generator) -> list[Transition]:
        """Perform the random actions; return the transitions that changed the world."""
        world = env.world
        names = [action.name for action in world.actions]
        done: list[Transition] = []
        for _ in range(int(rng.integers(self.lengths[0], self.lengths[1] + 1))):
            if self.excursion:
                state = env.state()
                legal = [name for name in names if self._undoable(world, state, name)]
                if not legal:
                    break
                perform(env, draw(rng, legal), done)
            else:
                perform(env, names[int(rng.integers(len(names)))], done)
        return done

    def _undoable(self, world: World[Any], state: Hashable, name: str) -> bool:
        after = world.step(state, name)
        if after == state:
            return False
        if not self.without_reversal_skills:
            return True
        undo = world.undo(state, name, after)
        reversals = {action.name for action in world.reversal_actions if action.kind == "physical"}
        return not reversals.intersection(undo)


@dataclass(frozen=True)
class PolicyErrand:
    """Another learned task run from where the robot stands (two_rooms: go to the charger).

    Attributes:
        policy: A main-policy-only policy for the same world; it runs until ``Q``.
        max_actions: Bound on the errand's actions.
    """

    policy: Policy
    max_actions: int = 10_000

    def __post_init__(self) -> None:
        if self.policy.subpolicies:
            raise UsageError("an errand policy must have a main policy only (no x1..xk)")

    def run(self, env: Env, rng: np.random.Generator) -> list[Transition]:
        """Run the errand policy until it declares ``Q`` (or stops on a missing entry)."""
        done: list[Transition] = []
        for _ in range(self.max_actions):
            action = self.policy.action(MAIN, env.descriptor())
            if action is None or action == QUIT:
                break
            perform(env, action, done)
        return done


@dataclass
class InterruptionTally:
    """Sums over the runs of an :class:`InterruptingEnv`.

    Attributes:
        interruptions: Interruptions performed.
        extra_actions: Physical and mental actions beyond the uninterrupted runs.
        extra_physical_actions: The physical ones among them.
        changed_returns: Interruptions after which the robot, back by undo, found a
            configuration other than the one it saved (before any world event).
        world_changes: Interruptions during which an event of the world moved an
            object (:meth:`~worlds.base.World.event`).
    """

    interruptions: int = 0
    extra_actions: int = 0
    extra_physical_actions: int = 0
    changed_returns: int = 0
    world_changes: int = 0

    def to_json(self) -> dict[str, int]:
        """The tally as the JSON keys ``deictic evaluate --interrupt`` adds."""
        return {
            "interruptions": self.interruptions,
            "extra_actions": self.extra_actions,
            "extra_physical_actions": self.extra_physical_actions,
            "changed_returns": self.changed_returns,
            "world_changes": self.world_changes,
        }


@dataclass
class InterruptingEnv(ForwardingEnv):
    """An Env wrapper that interrupts every run of ``policy`` at ``count`` random moments.

    Attributes:
        env: The wrapped environment (symbolic or physical).
        policy: The policy the executor runs (for the uninterrupted baseline).
        count: Interruptions per run, ``K``.
        rng: Draws the moments and the errands.
        errand: What an interruption makes the robot do.
        changes: Whether an event of the world moves an object during each
            interruption (where the world declares one); the run then starts anew
            from the changed configuration, its focus as at a start.
        tally: The sums so far.
    """

    env: Env
    policy: Policy
    count: int
    rng: np.random.Generator
    errand: Errand = field(default_factory=RandomErrand)
    changes: bool = False
    tally: InterruptionTally = field(default_factory=InterruptionTally)

    def __post_init__(self) -> None:
        if self.count < 1:
            raise UsageError(f"--interrupt {self.count} must be a positive number of moments")
        if self.changes and not isinstance(self.env, ChangeableEnv):
            raise UsageError("world changes need an env an event can change (the symbolic backend)")
        self._moments: list[int] = []
        self._cycle = 0
        self._baseline = (0, 0)
        self._start: tuple[int, int] | None = None
        self._in_baseline = False

    def reset(self, instance: World[Any]) -> None:
        """Run the baseline, draw the moments, then set ``instance`` up for the real run.

        The baseline runs through this wrapper with no moment drawn yet, so
        :meth:`state` only counts its perception cycles.
        """
        if self._in_baseline:
            self.env.reset(instance)
            return
        self._close_run()
        self._moments, self._cycle = [], 0
        self._in_baseline = True
        try:
            baseline = execute(self.policy, self, instance)
        finally:
            self._in_baseline = False
        self._baseline = (baseline.physical_actions, baseline.mental_actions)
        cycles = max(self._cycle, 1)
        self._moments = sorted(int(m) for m in self.rng.integers(0, cycles, size=self.count))
        self._cycle = 0
        self._start = self._snapshot()
        self.env.reset(instance)

    def state(self) -> Hashable:
        """Interrupt first if this perception cycle is a drawn moment; then the state."""
        while self._moments and self._moments[0] == self._cycle:
            self._moments.pop(0)
            self._interrupt()
        self._cycle += 1
        return self.env.state()

    def finish(self) -> InterruptionTally:
        """Close the last run's sums and return the tally."""
        self._close_run()
        return self.tally

    def _interrupt(self) -> None:
        saved = self.env.state()
        done = self.errand.run(self.env, self.rng)
        world = self.env.world
        for before, action, after in reversed(done):
            for reverse in world.undo(before, action, after):
                self.env.act(reverse)
        self.tally.interruptions += 1
        back = self.env.state()
        if back != saved:
            self.tally.changed_returns += 1
        changed = world.event(back, self.rng) if self.changes else None
        if changed is not None and isinstance(self.env, ChangeableEnv):
            self.env.change(world.refocused(changed))
            self.tally.world_changes += 1

    def _snapshot(self) -> tuple[int, int]:
        return self.env.counters.physical_actions, self.env.counters.mental_actions

    def _close_run(self) -> None:
        if self._start is None:
            return
        physical, mental = self._snapshot()
        physical -= self._start[0] + self._baseline[0]
        mental -= self._start[1] + self._baseline[1]
        self.tally.extra_actions += physical + mental
        self.tally.extra_physical_actions += physical
        self._start = None
