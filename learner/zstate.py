"""Z-states (section 4.1): the physical Markov state joined with the mental state.

The mental state is the active sub-policy and the call stack of the policies that
switched to it. Switching is not recursive, so the stack is empty in the main policy
and holds the main policy (0) in a sub-policy.
"""

from __future__ import annotations

from collections.abc import Hashable
from dataclasses import dataclass

from learner.policy import MAIN


@dataclass(frozen=True, slots=True)
class ZState:
    """A physical state with the learner's mental state.

    Attributes:
        state: The full Markov state the environment reports.
        subpolicy: The active policy, 0 for the main policy.
    """

    state: Hashable
    subpolicy: int = MAIN

    @property
    def stack(self) -> tuple[int, ...]:
        """The call stack: the policies to return to (``q``)."""
        return () if self.subpolicy == MAIN else (MAIN,)

    def switched(self, subpolicy: int) -> ZState:
        """Return the z-state after a mental switch to ``subpolicy``."""
        return ZState(self.state, subpolicy)
