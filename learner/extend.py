"""ExtendPolicy (Figure 4.4): depth-first search over extensions of a seed policy.

One call searches one training example from one seed policy. A *trial run* follows
the current policy from the start z-state until one of Figure 4.4's four endings:

* the task completes and the policy says ``Q`` or nothing: ``Q`` is written and the
  policy joins the success list with its cost;
* the task completes but the policy says something else: the policy is discarded;
* a z-state repeats (a loop), or the policy breaks a rule of execution (``Q`` before
  completion, two switches in one perception cycle, a compound action in the wrong
  policy): discarded;
* the policy has no entry for the active sub-policy and descriptor (a *learning
  situation*): one extension per candidate entry is pushed on the policy stack,
  unless the policy already has ``max_size`` entries.

Each pushed extension carries the run's snapshot at the learning situation, so the
next trial resumes there instead of replaying the same prefix (the prefix is the
same: only the new entry differs). Whether that costs an episode is the
:class:`~learner.memory.Explorer`'s business.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

from learner.memory import Explorer, Outcome
from learner.options import LearnOptions
from learner.policy import MAIN, QUIT, RETURN, switch_target
from learner.zstate import ZState
from worlds.base import Action

#: A policy while it is being searched: ``(sub-policy, descriptor) -> action``.
Entries = dict[tuple[int, int], str]


@dataclass(frozen=True)
class Snapshot:
    """A trial run paused at a learning situation (part of the path list).

    Attributes:
        z: The z-state where the policy had no entry.
        descriptor: The descriptor perceived there.
        history: Every z-state of the run so far (for loop detection).
        cost: The cost debited so far in this run.
        after_switch: Whether the last action was a mental switch (a second one in
            the same perception cycle is not allowed).
    """

    z: ZState
    descriptor: int
    history: frozenset[ZState]
    cost: float
    after_switch: bool


@dataclass
class SearchCounts:
    """What one or more searches did, for the learning statistics.

    Attributes:
        trials: Trial runs (policies tried).
        mental_actions: Policy actions ``x1..xk``, ``q``, ``Q`` taken in trial runs.
        loop_closing_online: Physical actions performed online whose outcome closed a
            loop (or changed nothing).
    """

    trials: int = 0
    mental_actions: int = 0
    loop_closing_online: int = 0


class PolicySearch:
    """ExtendPolicy for one training example.

    Args:
        explorer: The robot, already set up in the example (``begin_example``).
        start: The start state's outcome returned by ``begin_example``.
        options: The learner's options.
        counts: Accumulates statistics across calls.
    """

    def __init__(
        self, explorer: Explorer, start: Outcome, options: LearnOptions, counts: SearchCounts
    ) -> None:
        self.explorer = explorer
        self.start = start
        self.options = options
        self.counts = counts
        world = explorer.world
        self.actions: dict[str, Action] = {a.name: a for a in world.actions}

    def extend(self, seed: Entries, total_cost: float) -> list[tuple[float, Entries]]:
        """Return every extension of ``seed`` that solves the example, with its cost.

        Args:
            seed: The seed policy (not modified).
            total_cost: The seed's cost on the earlier examples.

        Returns:
            ``(total cost, policy)`` pairs in the order found.
        """
        successes: list[tuple[float, Entries]] = []
        stack: list[tuple[Entries, Snapshot | None]] = [(seed, None)]
        while stack:
            entries, snapshot = stack.pop()
            self.counts.trials += 1
            if snapshot is None or not (
                self.options.uses_memory
                or (self.options.resume_at_gap and self.explorer.is_at(snapshot.z.state))
            ):
                self.explorer.restart()
                snapshot = self._start_snapshot()
            ending = self._run(entries, snapshot)
            if isinstance(ending, Snapshot):
                if self.options.max_size is None or len(entries) < self.options.max_size:
                    children = [
                        ({**entries, (ending.z.subpolicy, ending.descriptor): action}, ending)
                        for action in self._candidates(entries, ending)
                    ]
                    stack.extend(reversed(children))
            elif ending is not None:
                successes.append((total_cost + ending[0], ending[1]))
        return successes

    # ------------------------------------------------------------ the run
    def _start_snapshot(self) -> Snapshot:
        z = ZState(self.start.state)
        return Snapshot(z, self.start.descriptor, frozenset((z,)), 0.0, False)

    def _run(self, entries: Entries, snapshot: Snapshot) -> Snapshot | tuple[float, Entries] | None:
        """Follow ``entries`` from ``snapshot``; return a learning situation, a
        success ``(cost, policy with Q)``, or ``None`` for a discarded policy."""
        z, descriptor, cost = snapshot.z, snapshot.descriptor, snapshot.cost
        history = set(snapshot.history)
        after_switch = snapshot.after_switch
        complete = z.state == self.start.state and self.start.complete
        if complete:
            return self._complete(entries, z, descriptor, cost)
        while True:
            action = entries.get((z.subpolicy, descriptor))
            if action is None:
                return Snapshot(z, descriptor, frozenset(history), cost, after_switch)
            if action == QUIT:  # Q before the task is complete
                self.counts.mental_actions += 1
                return None
            target = MAIN if action == RETURN else switch_target(action)
            if target is not None:
                self.counts.mental_actions += 1
                if after_switch:
                    return None
                z = z.switched(target)
                cost += self.options.mental_cost
                if z in history:
                    return None
                history.add(z)
                after_switch = True
                continue
            spec = self.actions[action]
            outcome, online = self.explorer.act(z.state, action)
            subpolicy = z.subpolicy
            if spec.switch is not None:
                subpolicy = 1 if spec.switch == "sub" else MAIN
            z = ZState(outcome.state, subpolicy)
            if z in history:
                if online and spec.kind == "physical":
                    self.counts.loop_closing_online += 1
                return None
            history.add(z)
            cost += outcome.cost
            descriptor = outcome.descriptor
            after_switch = False
            if outcome.complete:
                return self._complete(entries, z, descriptor, cost)

    def _complete(
        self, entries: Entries, z: ZState, descriptor: int, cost: float
    ) -> tuple[float, Entries] | None:
        key = (z.subpolicy, descriptor)
        existing = entries.get(key)
        if existing is not None and existing != QUIT:
            return None
        self.counts.mental_actions += 1
        return cost + self.options.mental_cost, {**entries, key: QUIT}

    # ------------------------------------------------------------ candidates
    def _candidates(self, entries: Entries, situation: Snapshot) -> list[str]:
        """``CreatePolicyExtensions``: the entries offered for a learning situation.

        World actions usable in the active policy (a compound action only where its
        switch is legal), then the mental switches: ``x1..xk`` in the main policy
        (see :attr:`LearnOptions.new_subpolicy_canonical`), ``q`` in a sub-policy.
        A switch is not offered right after another switch, nor where it would
        return to a z-state of the run (a loop known without acting).
        """
        subpolicy = situation.z.subpolicy
        world_actions = [
            name
            for name, spec in self.actions.items()
            if spec.switch is None or (spec.switch == "sub") == (subpolicy == MAIN)
        ]
        switches = [] if situation.after_switch else list(self._switches(entries, situation))
        if self.options.candidate_order == "switches-first":
            return switches + world_actions
        return world_actions + switches

    def _switches(self, entries: Entries, situation: Snapshot) -> Iterator[str]:
        subpolicy = situation.z.subpolicy
        if subpolicy != MAIN:
            targets = [MAIN]
        else:
            highest = self.options.max_subpolicies
            if self.options.new_subpolicy_canonical:
                highest = min(highest, used_subpolicies(entries) + 1)
            targets = list(range(1, highest + 1))
        for target in targets:
            if situation.z.switched(target) not in situation.history:
                yield RETURN if target == MAIN else f"x{target}"


def used_subpolicies(entries: Entries) -> int:
    """The highest sub-policy index an (internal) policy uses or switches to."""
    used = [m for m, _ in entries]
    used += [k for a in entries.values() if (k := switch_target(a)) is not None]
    return max(used, default=MAIN)
