"""ExtendPolicy (Figure 4.4): depth-first search over extensions of seed policies.

One call searches one training example from every seed policy of the success list.
A *trial run* follows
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

A task already complete at the start is declared by ``Q`` (offered as a candidate
there) or left by an action, after which the completion rule above applies.

Each pushed extension carries the run's snapshot at the learning situation, so the
next trial resumes there instead of replaying the same prefix (the prefix is the
same: only the new entry differs). Whether that costs an episode is the
:class:`~learner.memory.Explorer`'s business.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Iterator, Sequence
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
        failed_actions: Physical actions performed that changed nothing.
    """

    trials: int = 0
    mental_actions: int = 0
    failed_actions: int = 0


@dataclass(frozen=True)
class Blocked:
    """A trial run paused before an action whose outcome the memory does not know.

    Attributes:
        snapshot: The run just before the action.
        need: The ``(state, action)`` transition the robot must perform online.
    """

    snapshot: Snapshot
    need: tuple[Hashable, str]


#: A trial in the search: its place in depth-first order, the policy, and where its
#: run resumes (``None``: from the start).
Trial = tuple[tuple[int, ...], Entries, Snapshot | None]

#: How a trial run ends: a learning situation, a pause for an unknown transition, a
#: success ``(cost, policy with Q)``, or ``None`` (the policy is discarded).
Ending = Snapshot | Blocked | tuple[float, Entries] | None


class PolicySearch:
    """ExtendPolicy for one training example, for every seed policy of the list.

    Without memory (``basic``) each seed's extensions are searched depth-first with a
    policy stack, exactly as Figure 4.4, the robot acting online all the time.

    With memory the same trials are run, but a trial that needs an unknown
    transition is parked on it while the stack is worked off offline; when only
    parked trials remain, the robot performs the parked transition nearest to where
    it stands (the cheapest by the metric) and the trials waiting on it go back on
    the stack. The set of trials, and so of policies found, is that of the
    depth-first search; the successes are returned in depth-first order. Only the
    order in which the robot visits the branches changes, to shorten its travel.

    Args:
        explorer: The robot, already set up in the example (``begin_example``).
        start: The start state's outcome returned by ``begin_example``.
        options: The learner's options.
        counts: Accumulates statistics across calls.
        last: Whether this is the last training example: there a trial whose total
            cost already exceeds the cheapest success found is abandoned (branch and
            bound; see :attr:`LearnOptions.bound_last_example`).
    """

    def __init__(
        self,
        explorer: Explorer,
        start: Outcome,
        options: LearnOptions,
        counts: SearchCounts,
        last: bool = False,
    ) -> None:
        self.explorer = explorer
        self.start = start
        self.options = options
        self.counts = counts
        self.bounded = last and options.bound_last_example
        self.bound = math.inf
        #: Whether some learning situation went unextended because of ``max_size``.
        self.cut = False
        self.actions: dict[str, Action] = {a.name: a for a in explorer.world.actions}

    def extend_all(self, seeds: Sequence[tuple[float, Entries]]) -> list[tuple[float, Entries]]:
        """Return every extension of every seed that solves the example, with its cost.

        Args:
            seeds: ``(total cost on the earlier examples, seed policy)`` pairs.

        Returns:
            ``(total cost, policy)`` pairs in depth-first order (seed by seed).
        """
        found: list[tuple[tuple[int, ...], float, Entries]] = []
        if self.options.uses_memory:
            self._scheduled(seeds, found)
        else:
            for index, (_, seed) in enumerate(seeds):
                self._depth_first([((index,), seed, None)], seeds, found)
        found.sort(key=lambda item: item[0])
        return [(cost, entries) for _, cost, entries in found]

    # ------------------------------------------------------------ drivers
    def _depth_first(
        self,
        stack: list[Trial],
        seeds: Sequence[tuple[float, Entries]],
        found: list[tuple[tuple[int, ...], float, Entries]],
    ) -> None:
        while stack:
            key, entries, snapshot = stack.pop()
            self.counts.trials += 1
            if snapshot is None or not (
                self.options.resume_at_gap and self.explorer.is_at(snapshot.z.state)
            ):
                self.explorer.restart()
                snapshot = self._start_snapshot()
            ending = self._run(entries, snapshot, seeds[key[0]][0])
            self._settle(key, entries, ending, stack, seeds, found)

    def _scheduled(
        self,
        seeds: Sequence[tuple[float, Entries]],
        found: list[tuple[tuple[int, ...], float, Entries]],
    ) -> None:
        stack: list[Trial] = [
            ((i,), seed, None) for i, (_, seed) in reversed(list(enumerate(seeds)))
        ]
        parked: dict[tuple[Hashable, str], list[Trial]] = {}
        while stack or parked:
            if not stack:
                need = self.explorer.nearest(list(parked))
                self.explorer.act(*need)
                stack.extend(sorted(parked.pop(need), key=lambda t: t[0], reverse=True))
                continue
            key, entries, snapshot = stack.pop()
            if snapshot is None:
                snapshot = self._start_snapshot()
            if not isinstance(snapshot, Blocked):
                self.counts.trials += 1
            else:
                snapshot = snapshot.snapshot
            ending = self._run(entries, snapshot, seeds[key[0]][0])
            if isinstance(ending, Blocked):
                parked.setdefault(ending.need, []).append((key, entries, ending))
            else:
                self._settle(key, entries, ending, stack, seeds, found)

    def _settle(
        self,
        key: tuple[int, ...],
        entries: Entries,
        ending: Ending,
        stack: list[Trial],
        seeds: Sequence[tuple[float, Entries]],
        found: list[tuple[tuple[int, ...], float, Entries]],
    ) -> None:
        """Record a success, or push the extensions of a learning situation."""
        if isinstance(ending, Snapshot):
            if self.options.max_size is None or len(entries) < self.options.max_size:
                cell = (ending.z.subpolicy, ending.descriptor)
                children = [
                    ((*key, i), {**entries, cell: action}, ending)
                    for i, action in enumerate(self.candidates(entries, ending))
                ]
                stack.extend(reversed(children))
            else:
                self.cut = True
        elif ending is not None:
            cost, policy = ending
            total = seeds[key[0]][0] + cost
            found.append((key, total, policy))
            if self.bounded:
                self.bound = min(self.bound, total)

    # ------------------------------------------------------------ the run
    def run_from_start(self, entries: Entries) -> Ending:
        """Follow ``entries`` from the example's start (one trial run, not counted)."""
        return self._run(entries, self._start_snapshot(), 0.0)

    def _start_snapshot(self) -> Snapshot:
        z = ZState(self.start.state)
        return Snapshot(z, self.start.descriptor, frozenset((z,)), 0.0, False)

    def _run(self, entries: Entries, snapshot: Snapshot, base: float) -> Ending:
        """Follow ``entries`` from ``snapshot`` until the run ends (see :data:`Ending`).

        ``base`` is the seed's cost on the earlier examples.
        """
        z, descriptor, cost = snapshot.z, snapshot.descriptor, snapshot.cost
        if base + cost > self.bound:
            return None
        history = set(snapshot.history)
        after_switch = snapshot.after_switch
        while True:
            action = entries.get((z.subpolicy, descriptor))
            if action is None:
                return Snapshot(z, descriptor, frozenset(history), cost, after_switch)
            if action == QUIT:
                self.counts.mental_actions += 1
                if self._complete_at_start(z.state):
                    return cost + self.options.mental_cost, entries
                return None  # Q before the task is complete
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
            if self.options.uses_memory:
                outcome = self.explorer.recall(z.state, action)
                if outcome is None:
                    paused = Snapshot(z, descriptor, frozenset(history), cost, after_switch)
                    return Blocked(paused, (z.state, action))
            else:
                outcome = self.explorer.act(z.state, action)
            spec = self.actions[action]
            subpolicy = z.subpolicy
            if spec.switch is not None:
                subpolicy = 1 if spec.switch == "sub" else MAIN
            z = ZState(outcome.state, subpolicy)
            if z in history:
                return None
            history.add(z)
            cost += outcome.cost
            if base + cost > self.bound:
                return None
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
    def candidates(self, entries: Entries, situation: Snapshot) -> list[str]:
        """``CreatePolicyExtensions``: the entries offered for a learning situation.

        ``Q`` when the task is already complete at the start (a learning situation
        in a complete configuration can arise nowhere else), world actions usable in
        the active policy (a compound action only where its switch is legal), then
        the mental switches: ``x1..xk`` in the main policy
        (see :attr:`LearnOptions.new_subpolicy_canonical`), ``q`` in a sub-policy.
        A switch is not offered right after another switch, nor where it would
        return to a z-state of the run (a loop known without acting).
        """
        subpolicy = situation.z.subpolicy
        world_actions = [
            name
            for name, spec in self.actions.items()
            if spec.switch is None
            or (spec.switch == "sub" and subpolicy == MAIN and self.options.max_subpolicies > 0)
            or (spec.switch == "main" and subpolicy != MAIN)
        ]
        compound = any(spec.switch is not None for spec in self.actions.values())
        plain = not compound or self.options.plain_switches_with_compound
        switches = list(self._switches(entries, situation)) if plain else []
        if situation.after_switch:
            switches = []
        quit_here = [QUIT] if self._complete_at_start(situation.z.state) else []
        if self.options.candidate_order == "switches-first":
            return quit_here + switches + world_actions
        return quit_here + world_actions + switches

    def _complete_at_start(self, state: Hashable) -> bool:
        """Whether ``state`` is the start and the task is complete there (the only
        complete state a trial can stand in without having just written ``Q``)."""
        return state == self.start.state and self.start.complete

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
