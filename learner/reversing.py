"""Reversing actions (section 6.4): backing up by undo actions instead of resetting.

After every action that changed the configuration, the learner asks the world's undo
function ``U(before, action, after)`` for the actions that take ``after`` back to
``before`` and adds them to the experience memory as a known route. Catching up then
always finds a route without a reset (every state the robot reached lies on a path
of reversible steps from the start), so each training example needs one episode. On
a physical backend the robot really performs those undo actions.
"""

from __future__ import annotations

from collections.abc import Hashable
from typing import Any

from learner.errors import LearnerError
from worlds.base import World


class IrreversibleActionError(LearnerError):
    """The world gave no undo actions for a transition that changed its configuration."""


def undo_route(
    world: World[Any], before: Hashable, action: str, after: Hashable
) -> tuple[str, ...]:
    """Return the undo actions of a changing transition.

    Args:
        world: The training instance (its ``undo`` is static knowledge).
        before: The state the action was performed in.
        action: The action performed.
        after: The state it led to (different from ``before``).

    Returns:
        The world's undo actions, in order.

    Raises:
        IrreversibleActionError: If the world returns no undo actions.
    """
    undo = tuple(world.undo(before, action, after))
    if not undo:
        raise IrreversibleActionError(
            f"{world.name} gives no undo for {action}, which changed the configuration"
        )
    return undo
