"""R-max (Brafman and Tennenholtz 2002; seed 2.1) for deterministic episodic tasks.

The model starts optimistic: a (state, action) pair attempted fewer than
``known_threshold`` times is *unknown* and is taken to lead to a fictitious absorbing
state worth ``V_max``, more than any real return. Known pairs use their observed
transition and reward. The robot always follows the optimal policy of this model,
planned on the known transitions. Episodes are undiscounted here (the tasks end at the
goal), so with ``V_max`` above every real return that optimal policy is exactly:
take the cheapest known path (least total action cost) to the nearest state with an
unknown action and try that action (the first unknown one in the world's order); once
no unknown pair is reachable, take the cheapest known path to the goal. The planner
is an A* search of the known transitions from the current state (see
:meth:`RMaxLearner._nearest_guided`), and the plan is followed to its end, since the
model cannot change on known transitions. The
learned policy solves a start once no unknown pair is reachable from it (the policy
then only exploits), which makes it optimal on the instance.
"""

from __future__ import annotations

import heapq
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from learner.baselines.tabular import TabularTask
from learner.errors import LearnerError, UsageError


@dataclass(frozen=True)
class RMaxOptions:
    """R-max's tuning.

    Attributes:
        known_threshold: Attempts after which a pair is known (``m`` of the paper).
            The worlds are deterministic, so 1 (the default) already gives the true
            model; larger values only repeat attempts.
    """

    known_threshold: int = 1

    def __post_init__(self) -> None:
        if self.known_threshold < 1:
            raise UsageError(f"known-count threshold {self.known_threshold} is not 1 or more")


class RMaxLearner:
    """R-max on a :class:`TabularTask`.

    Attributes:
        task: The compiled world.
        options: The tuning.
        attempts: Flat per pair like ``task.next_state``: times attempted.
        unknown_left: Per state id: actions still unknown (0 in goal states).
        action_counts: Actions attempted so far, per action index.
    """

    name = "rmax"

    def __init__(self, task: TabularTask, options: RMaxOptions, rng: np.random.Generator):
        del rng  # R-max is deterministic given the schedule of starts
        self.task = task
        self.options = options
        self.attempts: list[int] = []
        self.unknown_left: list[int] = []
        self.action_counts = [0] * task.action_count
        self._uniform_cost = len(set(task.action_costs)) == 1
        self._costs = tuple(int(cost) for cost in task.action_costs)
        if self._costs != task.action_costs:
            raise LearnerError(
                f"R-max plans with whole action costs; got {', '.join(map(str, task.action_costs))}"
            )
        self._stamp: list[int] = []
        self._parent_node: list[int] = []
        self._parent_action: list[int] = []
        self._best: list[int] = []
        self._closed: list[bool] = []
        self._bound: list[int] = []
        self._unreachable = -1
        self._work = 0
        self._mark = 0
        self._grow()

    def _grow(self) -> None:
        task = self.task
        for state in range(len(self.unknown_left), task.state_count):
            self.attempts.extend([0] * task.action_count)
            self.unknown_left.append(0 if task.is_goal[state] else task.action_count)
            self._stamp.append(0)
            self._parent_node.append(-1)
            self._parent_action.append(-1)
            self._best.append(0)
            self._closed.append(False)
            self._bound.append(0)

    def run_episode(self, start: int, max_steps: int) -> int:
        """Run one learning episode from state id ``start``.

        Returns:
            The number of actions attempted (at most ``max_steps``).
        """
        task, attempts, counts = self.task, self.attempts, self.action_counts
        threshold, width = self.options.known_threshold, task.action_count
        state, steps, plan = start, 0, []
        while steps < max_steps:
            if not plan:
                plan = self.plan(state)
            action = plan.pop()
            index = state * width + action
            reached = task.step(state, action)
            if reached >= len(self.unknown_left):
                self._grow()
            counts[action] += 1
            steps += 1
            if attempts[index] < threshold:
                attempts[index] += 1
                if attempts[index] == threshold:
                    self.unknown_left[state] -= 1
            if task.is_goal[reached]:
                break
            state = reached
        return steps

    def plan(self, state: int) -> list[int]:
        """Return the optimistic model's plan from ``state``, last action first.

        Raises:
            LearnerError: If no unknown pair and no goal is reachable on known
                transitions (the start cannot be solved).
        """
        target, _ = self._nearest(state)
        if target < 0:
            raise LearnerError(f"R-max: no known path to the goal from {self.task.config(state)!r}")
        path = []
        # Only the first unknown action of a state is ever tried until it is known, so
        # a state's known actions are always a prefix of the action order.
        if not self.task.is_goal[target]:
            path.append(self.task.action_count - self.unknown_left[target])
        while self._parent_node[target] != -1:
            path.append(self._parent_action[target])
            target = self._parent_node[target]
        return path

    def _nearest(self, state: int) -> tuple[int, int]:
        """Search the known model from ``state`` for the nearest open state, else a goal.

        An *open* state has an unknown action. The search tree is left in the parent
        lists. From a *closed* state (one from which no open state is reachable any
        more) the search stops at the cheapest goal.

        Returns:
            The state found (``-1`` if neither is reachable) and the states searched.
        """
        if not self._closed[state]:
            target, searched = self._nearest_guided(state)
            if target >= 0:
                return target, searched
        self._mark += 1
        self._stamp[state] = self._mark
        self._parent_node[state] = -1
        closed = self._closed[state]
        search = self._nearest_by_breadth if self._uniform_cost else self._nearest_by_cost
        target, visited = search(state, closed)
        if not closed and (target < 0 or self.task.is_goal[target]):
            # Nothing open is reachable: the whole region searched is fully known, and
            # stays so (its transitions all lead back into it), so later searches from
            # it may stop at the cheapest goal.
            for node in visited:
                self._closed[node] = True
        return target, len(visited)

    def _nearest_guided(self, state: int) -> tuple[int, int]:
        """A* search for the cheapest open state, guided by :attr:`_bound`.

        ``_bound[s]`` is the cost from ``s`` to its nearest open state when the bounds
        were last computed. That cost never falls as learning goes on (states only
        close; new transitions leave open states, which were at cost 0), so the old
        values are a consistent heuristic. They are recomputed once the searches since
        have handled twice as many states as the model has.

        Returns:
            The open state (``-1`` if none is reachable) and the states pushed.
        """
        if self._work > 2 * len(self._bound):
            self._refresh_bounds()
        bound, unreachable = self._bound, self._unreachable
        if bound[state] == unreachable:
            return -1, 0
        width, unknown_left, next_state = (
            self.task.action_count,
            self.unknown_left,
            self.task.next_state,
        )
        is_goal, stamp, best, costs = self.task.is_goal, self._stamp, self._best, self._costs
        parent_node, parent_action = self._parent_node, self._parent_action
        self._mark += 1
        mark = self._mark
        stamp[state], best[state], parent_node[state] = mark, 0, -1
        heap = [(bound[state], state)]
        pushed = 1
        while heap:
            estimate, node = heapq.heappop(heap)
            cost = best[node]
            if estimate != cost + bound[node]:
                continue  # reached more cheaply since
            if unknown_left[node]:
                self._work += pushed
                return node, pushed
            if is_goal[node]:
                continue
            base = node * width
            for action, reached in enumerate(next_state[base : base + width]):
                ahead = bound[reached]
                total = cost + costs[action]
                if ahead != unreachable and (stamp[reached] != mark or total < best[reached]):
                    stamp[reached], best[reached] = mark, total
                    parent_node[reached], parent_action[reached] = node, action
                    heapq.heappush(heap, (total + ahead, reached))
                    pushed += 1
        self._work += pushed
        return -1, pushed

    def _refresh_bounds(self) -> None:
        """Recompute :attr:`_bound`: a backward search from every open state."""
        task, width, costs = self.task, self.task.action_count, self._costs
        next_state, unknown_left = task.next_state, self.unknown_left
        count = task.state_count
        self._unreachable = unreachable = 1 + count * max(costs)
        predecessors: list[list[tuple[int, int]]] = [[] for _ in range(count)]
        for node in range(count):
            if not task.is_goal[node]:
                base = node * width
                for action in range(width - unknown_left[node]):  # the known prefix
                    predecessors[next_state[base + action]].append((node, costs[action]))
        bound = [unreachable] * count
        heap = [(0, node) for node in range(count) if unknown_left[node]]
        for _, node in heap:
            bound[node] = 0
        while heap:
            cost, node = heapq.heappop(heap)
            if cost != bound[node]:
                continue
            for before, step in predecessors[node]:
                if cost + step < bound[before]:
                    bound[before] = cost + step
                    heapq.heappush(heap, (cost + step, before))
        self._bound, self._work = bound, 0

    def _nearest_by_breadth(self, state: int, closed: bool) -> tuple[int, list[int]]:
        """Breadth-first search for equal action costs; returns the target and the
        states searched."""
        width, unknown_left, next_state = (
            self.task.action_count,
            self.unknown_left,
            self.task.next_state,
        )
        is_goal, stamp, mark = self.task.is_goal, self._stamp, self._mark
        parent_node, parent_action = self._parent_node, self._parent_action
        queue, head, goal = [state], 0, -1
        while head < len(queue):
            node = queue[head]
            head += 1
            if is_goal[node]:
                if closed:
                    return node, queue
                goal = node if goal < 0 else goal
                continue
            if unknown_left[node]:
                return node, queue
            base = node * width
            for action, reached in enumerate(next_state[base : base + width]):
                if stamp[reached] != mark:
                    stamp[reached] = mark
                    parent_node[reached] = node
                    parent_action[reached] = action
                    queue.append(reached)
        return goal, queue

    def _nearest_by_cost(self, state: int, closed: bool) -> tuple[int, list[int]]:
        """Dial's bucketed Dijkstra search for unequal whole action costs (0 allowed);
        returns the target and the states searched."""
        width, unknown_left, next_state = (
            self.task.action_count,
            self.unknown_left,
            self.task.next_state,
        )
        is_goal, stamp, mark, best = self.task.is_goal, self._stamp, self._mark, self._best
        parent_node, parent_action, costs = self._parent_node, self._parent_action, self._costs
        best[state] = 0
        # Buckets by path cost; a new entry lies at most the largest action cost ahead.
        buckets: list[list[int]] = [[state], *([] for _ in range(max(costs)))]
        level, visited, goal = 0, [state], -1
        while level < len(buckets):
            bucket = buckets[level]
            head = 0
            while head < len(bucket):  # zero-cost moves append to the bucket being read
                node = bucket[head]
                head += 1
                if best[node] != level:
                    continue  # reached more cheaply since
                if is_goal[node]:
                    if closed:
                        return node, visited
                    goal = node if goal < 0 else goal
                    continue
                if unknown_left[node]:
                    return node, visited
                base = node * width
                for action, reached in enumerate(next_state[base : base + width]):
                    total = level + costs[action]
                    if stamp[reached] != mark or total < best[reached]:
                        if stamp[reached] != mark:
                            visited.append(reached)
                        stamp[reached] = mark
                        best[reached] = total
                        parent_node[reached] = node
                        parent_action[reached] = action
                        buckets[total].append(reached)
            level += 1
            if any(buckets[level:]):
                buckets.append([])
        return goal, visited

    def greedy_action(self, state: int) -> int:
        """Return the learned policy's action in ``state`` (the plan's first action)."""
        return self.plan(state)[-1]

    def unsolved(self, starts: Sequence[int], step_limit: int) -> list[int]:
        """Return the starts from which an unknown pair is still reachable.

        From the others the optimistic policy only exploits known transitions, so it
        reaches the goal along a cheapest path (``step_limit`` is not needed: such
        paths never loop). Checked on the model, offline: no robot action is taken.
        Each start is searched alone (a failing one stops at its nearest open
        state) until the searches have covered as many states as the model has; the
        rest are then settled by one search from all of them together.
        """
        del step_limit
        failing, searched = [], 0
        for index, start in enumerate(starts):
            if searched > self.task.state_count:
                return failing + self._unsolved_together(starts[index:])
            target, size = self._nearest(start)
            searched += size
            if target < 0 or not self.task.is_goal[target]:
                failing.append(start)
        return failing

    def _unsolved_together(self, starts: Sequence[int]) -> list[int]:
        """:meth:`unsolved` by one forward search and one backward one over its region."""
        width, next_state = self.task.action_count, self.task.next_state
        is_goal, unknown_left = self.task.is_goal, self.unknown_left
        order = list(dict.fromkeys(starts))
        seen = set(order)
        predecessors: dict[int, list[int]] = {}
        open_states = []
        head = 0
        while head < len(order):
            node = order[head]
            head += 1
            if is_goal[node]:
                continue
            left = unknown_left[node]
            if left:
                open_states.append(node)
            base = node * width
            for reached in next_state[base : base + width - left]:  # the known prefix
                if reached in predecessors:
                    predecessors[reached].append(node)
                else:
                    predecessors[reached] = [node]
                if reached not in seen:
                    seen.add(reached)
                    order.append(reached)
        exploring = set(open_states)
        head = 0
        while head < len(open_states):
            for before in predecessors.get(open_states[head], ()):
                if before not in exploring:
                    exploring.add(before)
                    open_states.append(before)
            head += 1
        return [start for start in starts if start in exploring]

    def values_learned(self) -> int:
        """Return the number of known (state, action) pairs of the model."""
        threshold = self.options.known_threshold
        return sum(1 for attempts in self.attempts if attempts >= threshold)
