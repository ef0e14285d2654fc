"""Experience memory (section 6.2): transitions, online and offline modes, catching up.

The :class:`Explorer` is the only part of the learner that talks to the
environment. The search asks it for the outcome of an action in a state; it answers

* *offline*, from its :class:`TransitionMemory`, when the transition was experienced
  before (no physical action, no episode), or
* *online*, by really performing the action. The robot may physically be somewhere
  else (it stayed put while the search ran offline, or a new trial policy starts from
  an untried branch), so first it *catches up*: it travels to the state over known
  transitions (the cheapest route by the metric, which may be a reset followed by the
  known route from the start), or, with undo actions (:mod:`learner.reversing`),
  backs up without a reset.

Without memory (the basic algorithm) every outcome is online and a trial policy
starts with a reset, unless the robot already stands where the trial starts.
"""

from __future__ import annotations

import heapq
from collections.abc import Hashable
from dataclasses import dataclass, field, replace
from itertools import count
from typing import Any

from learner.errors import NondeterminismError
from learner.legality import LearnedLegality
from learner.options import LearnOptions
from learner.reversing import undo_route
from worlds.base import World
from worlds.env import Env, StepResult


@dataclass(frozen=True, slots=True)
class Outcome:
    """What an action led to.

    Attributes:
        state: The full Markov state after the action.
        descriptor: The descriptor perceived after it.
        cost: The energy the world debited.
        complete: Whether the task is complete after it.
    """

    state: Hashable
    descriptor: int
    cost: float
    complete: bool


@dataclass(frozen=True, slots=True)
class Route:
    """A known way from one state to another.

    Attributes:
        actions: The actions to perform, in order.
        target: The state they lead to.
        seconds: Their metric time (physical actions times the action time).
    """

    actions: tuple[str, ...]
    target: Hashable
    seconds: float


@dataclass
class TransitionMemory:
    """The transitions experienced in one training instance.

    Attributes:
        start: The instance's start state.
        outcomes: ``(state, action) -> Outcome`` for every action tried.
        routes: Known one-hop routes out of each state (changed transitions and,
            with undo actions, their reversals).
        from_start: For each known state, the cheapest route found so far from the
            start, as ``(seconds, previous state, actions)``.
        perceived: ``state -> (descriptor, task complete)`` for every state seen.
    """

    start: Hashable
    start_descriptor: int
    start_complete: bool
    outcomes: dict[tuple[Hashable, str], Outcome] = field(default_factory=dict)
    routes: dict[Hashable, list[Route]] = field(default_factory=dict)
    from_start: dict[Hashable, tuple[float, Hashable, tuple[str, ...]]] = field(
        default_factory=dict
    )

    perceived: dict[Hashable, tuple[int, bool]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.from_start[self.start] = (0.0, None, ())
        self.perceived[self.start] = (self.start_descriptor, self.start_complete)

    def __len__(self) -> int:
        return len(self.outcomes)

    def recall(self, state: Hashable, action: str) -> Outcome | None:
        """Return the remembered outcome of ``action`` in ``state``, or ``None``."""
        return self.outcomes.get((state, action))

    def record(self, state: Hashable, action: str, outcome: Outcome, seconds: float) -> None:
        """Remember a transition and, when it changed the state, the route it gives."""
        self.outcomes[(state, action)] = outcome
        self.perceived[outcome.state] = (outcome.descriptor, outcome.complete)
        if outcome.state != state:
            self.add_route(state, Route((action,), outcome.state, seconds))

    def add_route(self, source: Hashable, route: Route) -> None:
        """Add a known route out of ``source`` and update the routes from the start."""
        self.routes.setdefault(source, []).append(route)
        known = self.from_start.get(source)
        if known is None:
            return
        seconds = known[0] + route.seconds
        best = self.from_start.get(route.target)
        if best is None or seconds < best[0]:
            self.from_start[route.target] = (seconds, source, route.actions)

    def route_from_start(self, target: Hashable) -> tuple[float, list[str]]:
        """Return the metric time and actions of the known route from the start.

        Raises:
            NondeterminismError: If no known route leads there.
        """
        if target not in self.from_start:
            found = self.cheapest_route(self.start, target)
            if found is None:
                raise NondeterminismError("a remembered state has no known route from the start")
            return found
        seconds, actions = self.from_start[target][0], []
        state = target
        while state != self.start:
            _, previous, step = self.from_start[state]
            actions[:0] = step
            state = previous
        return seconds, actions

    def distances(
        self, source: Hashable, targets: set[Hashable], limit: float | None = None
    ) -> list[tuple[Hashable, float]]:
        """Return ``(target, seconds)`` for the targets reachable from ``source``.

        Dijkstra over the known routes, stopping once every target is settled or the
        distance passes ``limit``; targets are listed in the order they settle.
        """
        tie = count()
        frontier: list[tuple[float, int, Hashable]] = [(0.0, next(tie), source)]
        best = {source: 0.0}
        settled: list[tuple[Hashable, float]] = []
        remaining = set(targets)
        while frontier and remaining:
            seconds, _, state = heapq.heappop(frontier)
            if seconds > best[state]:
                continue
            if limit is not None and seconds > limit:
                break
            if state in remaining:
                remaining.discard(state)
                settled.append((state, seconds))
            for route in self.routes.get(state, ()):
                reached = seconds + route.seconds
                if route.target not in best or reached < best[route.target]:
                    best[route.target] = reached
                    heapq.heappush(frontier, (reached, next(tie), route.target))
        return settled

    def cheapest_route(
        self, source: Hashable, target: Hashable, limit: float | None = None
    ) -> tuple[float, list[str]] | None:
        """Return the cheapest known route (Dijkstra), or ``None`` if none within ``limit``."""
        tie = count()
        frontier: list[tuple[float, int, Hashable]] = [(0.0, next(tie), source)]
        back: dict[Hashable, tuple[Hashable, tuple[str, ...]] | None] = {source: None}
        best = {source: 0.0}
        while frontier:
            seconds, _, state = heapq.heappop(frontier)
            if seconds > best[state]:
                continue
            if limit is not None and seconds > limit:
                return None
            if state == target:
                actions: list[str] = []
                while back[state] is not None:
                    state, step = back[state]
                    actions[:0] = step
                return seconds, actions
            for route in self.routes.get(state, ()):
                reached = seconds + route.seconds
                if route.target not in best or reached < best[route.target]:
                    best[route.target] = reached
                    back[route.target] = (state, route.actions)
                    heapq.heappush(frontier, (reached, next(tie), route.target))
        return None


class Explorer:
    """The robot during learning: answers outcome queries online or from memory.

    The explorer keeps one memory per training example (by index), so a later pass
    over the same example (when ``max_size`` deepens) replays offline, and the robot
    is set up in an example again only when it must act there physically.

    Args:
        env: Any Env-protocol environment.
        options: The learner's options (algorithm and metric times).
        legality: Told about every transition performed, when given
            (:mod:`learner.legality`).
    """

    def __init__(
        self, env: Env, options: LearnOptions, legality: LearnedLegality | None = None
    ) -> None:
        self.env = env
        self.options = options
        self.legality = legality
        self._memories: dict[int, TransitionMemory] = {}
        self._starts: dict[int, Outcome] = {}
        self._instances: dict[int, World[Any]] = {}
        self._current = -1
        self._physical = -1  # the example the robot is set up in
        self._fresh = False
        self.failed_actions = 0

    # ------------------------------------------------------------ examples
    def begin_example(self, index: int, instance: World[Any]) -> Outcome:
        """Make example ``index`` the current one and return its start.

        The first time (or always, without memory) the robot is set up in it (one
        episode) and perceives the start; later, with memory, the start is recalled.
        """
        self._current = index
        self._instances[index] = instance
        if self.options.uses_memory and index in self._starts:
            return self._starts[index]
        self._reset()
        state = self.env.state()
        start = Outcome(state, self.env.descriptor(), 0.0, instance.is_goal(state))
        self._starts[index] = start
        if self.options.uses_memory:
            self._memories[index] = TransitionMemory(state, start.descriptor, start.complete)
        return start

    def restart(self) -> None:
        """Begin a trial run from the start state.

        Without memory the robot must be set up again (a new episode) unless it has
        not moved since the last set-up; with memory the run starts offline.
        """
        if not self.options.uses_memory and not (self._fresh and self._on_current):
            self._reset()

    def is_at(self, state: Hashable) -> bool:
        """Whether the robot physically stands in ``state`` of the current example."""
        return self._on_current and self.env.state() == state

    def recalled_start(self, index: int) -> Outcome | None:
        """The start of example ``index`` if it was perceived (with memory), else ``None``."""
        return self._starts.get(index) if self.options.uses_memory else None

    @property
    def memory(self) -> TransitionMemory | None:
        """The current example's memory (``None`` without memory)."""
        return self._memories.get(self._current)

    @property
    def world(self) -> World[Any]:
        """The current training instance."""
        return self._instances[self._current]

    # ------------------------------------------------------------ actions
    def recall(self, state: Hashable, action: str) -> Outcome | None:
        """Return the remembered outcome of ``action`` in ``state`` (offline), if any.

        With :attr:`LearnOptions.shares_physical_parts`, an action's outcome is also
        known from any action declaring the same physical part.
        """
        memory = self.memory
        if memory is None:
            return None
        known = memory.recall(state, action)
        if known is not None or not self.options.shares_physical_parts:
            return known
        spec = self.world.action(action)
        part = spec.physical_part or action
        for other in self.world.actions:
            if other.name != action and (other.physical_part or other.name) == part:
                shared = memory.recall(state, other.name)
                if shared is not None:
                    return replace(shared, cost=spec.cost)
        return None

    def nearest(self, needs: list[tuple[Hashable, str]]) -> tuple[Hashable, str]:
        """Return the transition in ``needs`` that the robot can reach most cheaply.

        Cost is the metric time of the known route from where the robot stands, or
        (without undo actions, or in another example) a reset plus the known route
        from the start. Ties go to the earliest in ``needs``.
        """
        memory = self.memory
        assert memory is not None, "nearest needs a memory"
        order = {}
        for position, (state, _) in enumerate(needs):
            order.setdefault(state, position)
        best: tuple[float, int] | None = None
        if self.options.resets_when_cheaper or not self._on_current:
            reset = self.options.episode_seconds
            for state, position in order.items():
                option = (reset + memory.route_from_start(state)[0], position)
                best = option if best is None or option < best else best
        if self._on_current:
            limit = None if best is None else best[0]
            for state, seconds in memory.distances(self.env.state(), set(order), limit):
                option = (seconds, order[state])
                best = option if best is None or option < best else best
        assert best is not None
        return needs[best[1]]

    def act(self, state: Hashable, action: str) -> Outcome:
        """Return the outcome of ``action`` in ``state``, acting online if need be.

        Raises:
            NondeterminismError: If the robot is not where a memory-less trial
                assumes, or catching up finds the world behaving differently from
                the memory.
        """
        memory = self.memory
        if memory is not None:
            known = self.recall(state, action)
            if known is not None:
                return known
            self._travel(memory, state)
        elif not self.is_at(state):
            raise NondeterminismError(f"the robot is not in the state where {action} was asked")
        return self._perform(memory, state, action)

    def seconds_of(self, actions: tuple[str, ...]) -> float:
        """The metric time of performing ``actions`` (physical ones only)."""
        return self.options.action_seconds * sum(
            self.world.action(name).kind == "physical" for name in actions
        )

    # ------------------------------------------------------------ internals
    @property
    def _on_current(self) -> bool:
        return self._physical == self._current

    def _reset(self) -> None:
        self.env.reset(self.world)
        self._physical = self._current
        self._fresh = True

    def _perform(self, memory: TransitionMemory | None, state: Hashable, action: str) -> Outcome:
        result = self.env.act(action)
        self._fresh = False
        outcome = self._perceive(result)
        if outcome.state == state and self.world.action(action).kind == "physical":
            self.failed_actions += 1
        if memory is not None:
            self._remember(memory, state, action, outcome)
        return outcome

    def _perceive(self, result: StepResult) -> Outcome:
        return Outcome(self.env.state(), self.env.descriptor(), result.cost, result.complete)

    def _remember(
        self, memory: TransitionMemory, state: Hashable, action: str, outcome: Outcome
    ) -> None:
        memory.record(state, action, outcome, self.seconds_of((action,)))
        perceived = memory.perceived.get(state)  # not between the steps of an undo route
        if self.legality is not None and perceived is not None:
            self.legality.observe(perceived[0], action, outcome.state != state)
        if self.options.uses_undo and outcome.state != state:
            self._learn_undo(memory, state, action, outcome.state)

    def _learn_undo(
        self, memory: TransitionMemory, before: Hashable, action: str, after: Hashable
    ) -> None:
        """Add the undo route of a transition; a one-action undo that is a task action
        also tells the outcome of that action in ``after`` without performing it."""
        undo = undo_route(self.world, before, action, after)
        memory.add_route(after, Route(undo, before, self.seconds_of(undo)))
        known = memory.perceived.get(before)
        implied = len(undo) == 1 and undo[0] in self._task_actions and known is not None
        if implied and memory.recall(after, undo[0]) is None:
            cost = self.world.action(undo[0]).cost
            memory.outcomes[(after, undo[0])] = Outcome(before, known[0], cost, known[1])

    @property
    def _task_actions(self) -> set[str]:
        return {a.name for a in self.world.actions}

    def _travel(self, memory: TransitionMemory, target: Hashable) -> None:
        """Catch up: move physically to ``target`` over known routes.

        The cheapest known route by the metric is taken: from where the robot
        stands, or (without undo actions) a reset and the known route from the
        start when that is cheaper. A robot set up in another example is reset.
        """
        via_start, from_start = memory.route_from_start(target)
        if self._on_current:
            here = self.env.state()
            if here == target:
                return
            limit = None
            if self.options.resets_when_cheaper:
                limit = self.options.episode_seconds + via_start
            direct = memory.cheapest_route(here, target, limit=limit)
            if direct is not None:
                self._follow(direct[1], target)
                return
            if not self.options.resets_when_cheaper:
                raise NondeterminismError("no known route back; the undo actions did not return")
        self._reset()
        self._follow(from_start, target)

    def _follow(self, actions: list[str], target: Hashable) -> None:
        """Perform a known route; what the robot sees on the way is remembered too."""
        memory = self.memory
        for action in actions:
            before = self.env.state()
            result = self.env.act(action)
            self._fresh = False
            task_action = action in self._task_actions
            if memory is not None and task_action and memory.recall(before, action) is None:
                self._remember(memory, before, action, self._perceive(result))
        if self.env.state() != target:
            raise NondeterminismError(
                f"known route {' '.join(actions)} did not reach the remembered state"
            )
