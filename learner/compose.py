"""A learned task used as a high-level action of another task (seed 2.5, 7.3.1).

A :class:`LearnedTask` is a learned policy for a task with arguments (the variant
``args`` of :mod:`worlds.blocks_args`) that another task calls like one action: the
call binds the arguments, sets the sub-task's instance up from the caller's current
configuration, runs the policy to its ``Q`` and hands the final configuration back.
:func:`composed_tower` makes the tower task of :mod:`worlds.blocks_tower` whose
high-level action ``ON`` is the learned ``on(X, Y)``: the tower policy itself is
learned by the ordinary learner over that world, and evaluated like any other.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from dataclasses import dataclass
from typing import Any

from learner.errors import SubtaskFailedError
from learner.executor import execute
from learner.policy import Policy
from worlds.base import World
from worlds.blocks_args import BlocksArgs
from worlds.blocks_layouts import Layout
from worlds.blocks_tower import BlocksTower
from worlds.env import Env, SymbolicEnv


@dataclass
class LearnedTask:
    """A learned policy callable as one high-level action.

    Attributes:
        policy: The sub-task's learned policy.
        env_factory: Makes the environment the sub-task runs in.
        max_actions: Bound on the actions of one call (``None``: the executor's loop
            check only).
        calls: Calls so far.
        physical_actions: Physical actions the calls performed, in total.
        mental_actions: Focus and policy actions the calls took, in total.
    """

    policy: Policy
    env_factory: Callable[[], Env] = SymbolicEnv
    max_actions: int | None = None
    calls: int = 0
    physical_actions: int = 0
    mental_actions: int = 0

    def __post_init__(self) -> None:
        self._env = self.env_factory()

    def run(self, instance: World[Any]) -> Hashable:
        """Run the policy on ``instance`` (the bound arguments) and return the final state.

        Raises:
            SubtaskFailedError: If the policy does not complete the sub-task; the
                message names the instance and the reason.
        """
        outcome = execute(self.policy, self._env, instance, max_actions=self.max_actions)
        self.calls += 1
        self.physical_actions += outcome.physical_actions
        self.mental_actions += outcome.mental_actions
        if not outcome.solved:
            raise SubtaskFailedError(
                f"learned task {self.policy.world}/{self.policy.variant} failed on "
                f"{instance.to_json()}: {outcome.reason}"
            )
        return self._env.state()


def composed_tower(on_task: LearnedTask) -> type[BlocksTower]:
    """Return the tower task whose action ``ON`` calls the learned ``on(X, Y)``.

    ``ON`` on the focus pair ``(Ti, Ti+1)`` binds ``X = Ti+1`` and ``Y = Ti``, sets up
    the blocks instance of the current stacks with that goal (focus on the left-most
    stack's bottom block, no sticker: a fresh start of the sub-task) and takes the
    stacks the learned policy leaves behind.

    Args:
        on_task: A learned policy of the blocks variant ``args``.

    Returns:
        A :class:`~worlds.blocks_tower.BlocksTower` subclass; its instances are built
        as usual (``random``, ``from_json``, ``training_examples``).
    """

    class ComposedTower(BlocksTower):
        """The tower task with ``ON`` = the learned ``on(X, Y)``."""

        subtask = on_task

        def place(self, stacks: Layout, block: str, target: str) -> Layout:
            """Run the learned ``on(block, target)`` from a fresh start on ``stacks``."""
            final = self.subtask.run(BlocksArgs(stacks, (block, target)))
            return final.stacks

    return ComposedTower
