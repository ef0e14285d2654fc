"""The best-first trial scheduler of ``--algo fast``: the smallest policies first.

ExtendPolicy (:mod:`learner.extend`) searches depth-first and exhaustively, and
LearnPolicy deepens ``maxSize`` by restarting from the first example. Here the trials
of one training example are ordered by their *level* (fewest sub-policies, then
fewest entries beyond one a descriptor, :attr:`LearnOptions.deepen_from`) and,
within a level, by the cost so far:

* trials that only replay remembered transitions run first (they are free);
* when only trials waiting on a new transition remain in the lowest level, the
  robot performs the one cheapest to reach (travel over known routes, undo routes,
  or an episode plus the route from the start; :meth:`Explorer.nearest`);
* once some trial of a level succeeds, that level is finished and the search stops:
  the example's successes are the policies of the smallest level that solve it, and
  the next example extends them; no earlier example is searched again (the
  ``grow`` order of :attr:`LearnOptions.deepening`, without its ``maxSize``);
* a candidate entry that would try an action presumed illegal under its descriptor
  (:mod:`learner.legality`) in an unknown transition is deferred; it comes back when
  the presumption is lifted (the action seen legal under that descriptor, or a
  feature it was carried over seen to matter), or when its level is exhausted
  without a success (``"defer"``), or only when the search would otherwise fail
  (``"defer-until-failure"``).

The search is not exact: a policy that needed more entries on an earlier example
than the smallest solving level is never tried. ``docs/learner.md`` gives the
measured costs and the held-out checks.
"""

from __future__ import annotations

import heapq
from collections import Counter
from collections.abc import Callable, Hashable, Sequence
from dataclasses import dataclass, field
from functools import partial
from typing import Any

from learner.anytime import Calibration, ReplayCheck
from learner.errors import LearningFailedError
from learner.extend import (
    Blocked,
    Ending,
    Entries,
    PolicySearch,
    SearchCounts,
    Snapshot,
    used_subpolicies,
)
from learner.legality import LearnedLegality, Pair
from learner.memory import Explorer, Outcome
from learner.options import LearnOptions
from worlds.base import World

#: A trial's level: (sub-policies, entries beyond the free ones). Smaller levels first.
Level = tuple[int, int]


@dataclass(order=True)
class Queued:
    """One trial waiting in the scheduler.

    Attributes:
        level: (sub-policies, entries beyond the free ones) of its policy.
        cost: Its total cost so far (earlier examples plus this run).
        key: Its place in depth-first order (unique; the final order of successes).
        entries: The policy.
        resume: Where its run resumes: a learning situation, a pause before an
            unknown transition, or ``None`` (the start).
    """

    level: Level
    cost: float
    key: tuple[int, ...]
    entries: Entries = field(compare=False)
    resume: Snapshot | Blocked | None = field(compare=False)


class BestFirstSearch(PolicySearch):
    """ExtendPolicy for one example with the best-first schedule (module docstring).

    Args:
        explorer: The robot, set up in the example (``begin_example``).
        start: The start state's outcome.
        options: The learner's options (``algo="fast"``).
        counts: Accumulates statistics across calls.
        legality: The learned legality shared by all examples.
        seeds: ``(total cost on the earlier examples, seed policy)`` pairs.
        last: Whether this is the last training example (branch and bound).
        accept: The anytime check (:mod:`learner.anytime`): given a success, the
            ``(cost on the later examples, completed policy)`` that ends the whole
            search with it, or ``None`` to go on. ``None``: no anytime stop.
        offline_finish: After the first success, go on with the trials the memory
            can run without acting only (the anytime mode's last example).
    """

    def __init__(
        self,
        explorer: Explorer,
        start: Outcome,
        options: LearnOptions,
        counts: SearchCounts,
        legality: LearnedLegality,
        seeds: Sequence[tuple[float, Entries]],
        last: bool = False,
        accept: Callable[[Entries], tuple[float, Entries] | None] | None = None,
        offline_finish: bool = False,
    ) -> None:
        super().__init__(explorer, start, options, counts, last)
        self.legality = legality
        descriptors = len(explorer.world.descriptor_table)
        self.free_entries = options.deepen_from if options.deepen_from is not None else descriptors
        self._runnable: list[Queued] = []
        self._parked: dict[tuple[Hashable, str], list[Queued]] = {}
        self._parked_levels: Counter[Level] = Counter()
        self._deferred: dict[Pair, list[Queued]] = {}
        self._deferred_levels: Counter[Level] = Counter()
        self._found_level: Level | None = None
        self._seeds = seeds
        self._found: list[tuple[tuple[int, ...], float, Entries]] = []
        self.accept = accept
        self.offline_finish = offline_finish
        #: Whether the anytime check accepted a policy (then the only success).
        self.accepted = False
        #: After :meth:`next_level`: whether the first success it found (in time)
        #: was a cheapest of the level's successes; ``None`` if it found none.
        self.first_was_cheapest: bool | None = None
        for index, (cost, seed) in enumerate(seeds):
            self._queue(Queued(self._level(seed), cost, (index,), seed, None))

    def next_level(self) -> list[tuple[float, Entries]]:
        """Return the extensions that solve the example at the next smallest level.

        The first call gives the smallest level's successes; a later call (when a
        later example found no extension of them) resumes the search where it
        stopped and gives the next level's. Empty when the search is exhausted.

        Returns:
            ``(total cost, policy)`` pairs in depth-first order.
        """
        while self._step():
            pass
        first = self._found[0][1] if self._found else None
        self.first_was_cheapest = None
        if first is not None:
            self.first_was_cheapest = all(first <= cost for _, cost, _ in self._found)
        found = sorted(self._found, key=lambda item: item[0])
        self._found, self._found_level = [], None
        return [(cost, entries) for _, cost, entries in found]

    # ------------------------------------------------------------ scheduling
    def _step(self) -> bool:
        """Do the next piece of work; ``False`` when the example's search is over."""
        if self.accepted:
            return False
        normal = self._lowest_normal()
        deferred = self._lowest_deferred(normal)
        if self._found_level is not None:
            if normal is None or normal > self._found_level:
                return False
        elif deferred is not None and (normal is None or deferred < normal):
            self._release(deferred)
            return True
        if normal is None:
            return False
        if self._runnable and self._runnable[0].level == normal:
            self._run_trial(heapq.heappop(self._runnable))
        elif self.offline_finish and self._found_level is not None:
            return False
        else:
            self._perform_nearest(normal)
        return True

    def _lowest_normal(self) -> Level | None:
        levels = [self._runnable[0].level] if self._runnable else []
        levels += [level for level, n in self._parked_levels.items() if n]
        return min(levels, default=None)

    def _lowest_deferred(self, normal: Level | None) -> Level | None:
        if self.options.legality == "defer-until-failure" and normal is not None:
            return None
        return min((level for level, n in self._deferred_levels.items() if n), default=None)

    def _release(self, level: Level) -> None:
        """Put the deferred trials of ``level`` back among the trials to run."""
        for pair in list(self._deferred):
            keep = []
            for item in self._deferred.pop(pair):
                if item.level == level:
                    self._deferred_levels[level] -= 1
                    heapq.heappush(self._runnable, item)
                else:
                    keep.append(item)
            if keep:
                self._deferred[pair] = keep

    def _perform_nearest(self, level: Level) -> None:
        """Perform the cheapest-to-reach transition some trial of ``level`` waits on."""
        needs = [
            need for need, items in self._parked.items() if any(i.level == level for i in items)
        ]
        need = self.explorer.nearest(needs)
        self.explorer.act(*need)
        for item in self._parked.pop(need):
            self._parked_levels[item.level] -= 1
            heapq.heappush(self._runnable, item)
        for pair in [p for p in self._deferred if not self.legality.presumed_illegal(*p)]:
            for item in self._deferred.pop(pair):
                self._deferred_levels[item.level] -= 1
                heapq.heappush(self._runnable, item)

    def _level(self, entries: Entries) -> Level:
        """Return (sub-policies, entries beyond :attr:`free_entries`)."""
        free = self.free_entries
        return used_subpolicies(entries), max(len(entries), free) - free

    def _queue(self, item: Queued) -> None:
        heapq.heappush(self._runnable, item)

    # ------------------------------------------------------------ trials
    def _run_trial(self, item: Queued) -> None:
        resume = item.resume
        if isinstance(resume, Blocked):
            snapshot = resume.snapshot
        else:
            self.counts.trials += 1
            snapshot = resume if resume is not None else self._start_snapshot()
        base = self._seeds[item.key[0]][0]
        ending: Ending = self._run(item.entries, snapshot, base)
        if isinstance(ending, Blocked):
            item.resume = ending
            self._parked.setdefault(ending.need, []).append(item)
            self._parked_levels[item.level] += 1
        elif isinstance(ending, Snapshot):
            self._extend(item, ending, base)
        elif ending is not None:
            cost, policy = ending
            total = base + cost
            accepted = self.accept(policy) if self.accept is not None else None
            if accepted is not None:
                self._found = [(item.key, total + accepted[0], accepted[1])]
                self.accepted = True
                return
            self._found.append((item.key, total, policy))
            if self._found_level is None:
                self._found_level = item.level
            if self.bounded:
                self.bound = min(self.bound, total)

    def _extend(self, item: Queued, situation: Snapshot, base: float) -> None:
        """Queue (or defer) one extension per candidate entry of a learning situation."""
        limit = self.options.max_size
        if limit is not None and len(item.entries) >= limit:
            self.cut = True
            return
        cell = (situation.z.subpolicy, situation.descriptor)
        for i, action in enumerate(self.candidates(item.entries, situation)):
            entries = {**item.entries, cell: action}
            cost = base + situation.cost
            child = Queued(self._level(entries), cost, (*item.key, i), entries, situation)
            if self._defers(situation, action):
                self._deferred.setdefault((situation.descriptor, action), []).append(child)
                self._deferred_levels[child.level] += 1
            else:
                self._queue(child)

    def _defers(self, situation: Snapshot, action: str) -> bool:
        if self.options.legality == "trust" or action not in self.actions:
            return False
        if self.explorer.recall(situation.z.state, action) is not None:
            return False
        return self.legality.presumed_illegal(situation.descriptor, action)


def learn_best_first(
    explorer: Explorer,
    examples: Sequence[World[Any]],
    options: LearnOptions,
    counts: SearchCounts,
    legality: LearnedLegality,
    progress: Callable[[int, int, int], None] | None = None,
) -> tuple[list[tuple[float, Entries]], list[int]]:
    """Search the examples in order with :class:`BestFirstSearch`.

    Each example's search yields the successes of its smallest level. If a later
    example has no extension of them, the earlier example's search resumes for its
    next level (backtracking); so an example is searched again only when a later
    one forces it. The anytime modes (:mod:`learner.anytime`) may end the search
    early: ``replay`` at an accepted success, ``calibrated`` by finishing the last
    example offline after its first success when every level searched before had
    found a cheapest success first. ``progress`` is called after each example's
    level with ``(example index, number of examples, entries of the largest success)``.

    Returns:
        The successes of the last example (all at its smallest level) in
        depth-first order, and the number of successes after each example.

    Raises:
        LearningFailedError: If no extension solves some example (naming it).
    """
    successes: list[tuple[float, Entries]] = [(0.0, {})]
    searches: list[BestFirstSearch] = []
    calibration = Calibration()
    sizes: list[int] = []
    check = ReplayCheck(explorer, examples, options) if options.anytime == "replay" else None
    index = 0
    while index < len(examples):
        start = explorer.begin_example(index, examples[index])
        if len(searches) == index:
            last = index == len(examples) - 1
            accept = None if check is None or last else partial(check.passes, index=index)
            calibrated = options.anytime == "calibrated" and calibration.holds
            offline = last and (check is not None or calibrated)
            search = BestFirstSearch(
                explorer, start, options, counts, legality, successes, last, accept, offline
            )
            searches.append(search)
        successes = searches[index].next_level()
        if index < len(examples) - 1:
            calibration.record(searches[index].first_was_cheapest)
        if progress is not None:
            progress(index, len(examples), max((len(e) for _, e in successes), default=0))
        if searches[index].accepted:
            sizes[index:] = [len(successes)]
            break
        if successes:
            sizes[index:] = [len(successes)]
            index += 1
            continue
        searches.pop()
        if not searches:
            raise LearningFailedError(
                f"no policy solves training example {index + 1} "
                f"({examples[index].describe()}) with max_size={options.max_size}, "
                f"max_subpolicies={options.max_subpolicies}"
            )
        index -= 1
    return successes, sizes
