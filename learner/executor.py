"""Running a deictic policy in an environment (section 1.1.4's perceive-act cycle).

The executor keeps the mental environment of section 2.7: the active sub-policy and
whether a switch is in force. Each perception cycle reads the descriptor, looks the
action up in the active policy, and performs it; a mental switch (``xk`` or ``q``)
is followed in the same cycle by the new policy's action for the same descriptor,
as in Table 5.5 (``x1, G``). The run ends when the policy says ``Q``.
"""

from __future__ import annotations

from collections.abc import Hashable
from dataclasses import dataclass, field
from typing import Any

from learner.policy import MAIN, QUIT, RETURN, Policy, policy_column, switch_target
from worlds.base import World
from worlds.env import Env


@dataclass(frozen=True)
class Cycle:
    """One perception cycle of an execution trace.

    Attributes:
        descriptor: The descriptor number perceived at the start of the cycle.
        subpolicy: The sub-policy active at the start of the cycle.
        actions: The actions taken in the cycle, mental switch first.
        state: The full configuration at the start of the cycle.
    """

    descriptor: int
    subpolicy: int
    actions: tuple[str, ...]
    state: Hashable


@dataclass
class Execution:
    """The outcome of running a policy once.

    Attributes:
        solved: ``Q`` was declared in a task-complete configuration.
        reason: ``"complete"`` or why the run stopped.
        physical_actions: Physical actions attempted.
        mental_actions: Focus and policy actions taken.
        cost: Energy debited.
        trace: The perception cycles, when requested.
    """

    solved: bool = False
    reason: str = ""
    physical_actions: int = 0
    mental_actions: int = 0
    cost: float = 0.0
    trace: list[Cycle] = field(default_factory=list)


def execute(
    policy: Policy,
    env: Env,
    instance: World[Any],
    *,
    max_actions: int | None = None,
    trace: bool = False,
) -> Execution:
    """Reset ``env`` to ``instance`` and run ``policy`` until ``Q`` or a failure.

    Failures are: no entry for the perceived descriptor, a repeated
    (configuration, sub-policy) pair (the policy loops), a recursive switch, ``Q``
    outside a task-complete configuration, or more actions than the run's cap.

    When an event changed the world during the run (``env.counters.restarts``
    grew), the run goes on from the perceived configuration as from a new start:
    the loop check forgets the configurations seen before the change (they may
    rightly come again); the active sub-policy is kept (docs/beyond-the-seed.md).

    Args:
        policy: The policy to run.
        env: Any Env-protocol environment.
        instance: The instance environment to reset to.
        max_actions: A bound on physical plus mental actions below the instance's
            :meth:`~worlds.base.World.action_cap`, which every run has.
        trace: Record every perception cycle.

    Returns:
        The :class:`Execution` record.
    """
    cap = instance.action_cap()
    limit = cap if max_actions is None else min(max_actions, cap)
    env.reset(instance)
    world = env.world
    result = Execution()
    subpolicy = MAIN
    seen: set[tuple[Hashable, int]] = set()
    restarts = env.counters.restarts
    while True:
        state, descriptor = env.state(), env.descriptor()
        if env.counters.restarts != restarts:  # the world changed: forget what was seen
            restarts = env.counters.restarts
            seen.clear()
        if (state, subpolicy) in seen:
            result.reason = "loop: a configuration repeated under the same sub-policy"
            return result
        seen.add((state, subpolicy))
        taken: list[str] = []
        active = subpolicy
        action = policy.action(subpolicy, descriptor)
        if action is not None and (switch_target(action) is not None or action == RETURN):
            target = MAIN if action == RETURN else switch_target(action)
            if (action == RETURN) == (subpolicy == MAIN):
                result.reason = f"illegal switch {action} in {policy_column(subpolicy)}"
                return result
            _record_mental(result, env, taken, action)
            subpolicy = target
            action = policy.action(subpolicy, descriptor)
        if trace:
            result.trace.append(Cycle(descriptor, active, (*taken, action or "?"), state))
        if action is None:
            result.reason = f"no entry for D{descriptor} in {policy_column(subpolicy)}"
            return result
        if action == QUIT:
            _record_mental(result, env, taken, action)
            complete = world.is_goal(state)  # Q is declared on this cycle's perception
            result.solved = complete
            result.reason = "complete" if complete else "Q declared before the task was complete"
            return result
        if switch_target(action) is not None or action == RETURN:
            result.reason = f"two switches in one cycle at D{descriptor}"
            return result
        spec = world.action(action)
        if spec.switch is not None and (spec.switch == "sub") != (subpolicy == MAIN):
            result.reason = f"illegal compound action {action} in {policy_column(subpolicy)}"
            return result
        outcome = env.act(action)
        result.cost += outcome.cost
        if spec.kind == "physical":
            result.physical_actions += 1
        else:
            result.mental_actions += 1
        if spec.switch is not None:
            subpolicy = 1 if spec.switch == "sub" else MAIN
        if result.physical_actions + result.mental_actions > limit:
            whose = "the instance's action cap" if limit == cap else "max_actions"
            result.reason = f"more than {limit:,} actions ({whose})"
            return result


def _record_mental(result: Execution, env: Env, taken: list[str], action: str) -> None:
    taken.append(action)
    result.mental_actions += 1
    env.counters.mental_actions += 1
