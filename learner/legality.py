"""Legality learned from the descriptor: which actions to try again, and when.

An action that left the configuration unchanged was illegal there. The learner
cannot see the configuration's hidden parts, only the descriptor it perceived, so
it *presumes* the action illegal under that descriptor: candidate entries that would
try it in an unknown transition under the same descriptor are deferred (not
dropped) by the best-first scheduler (:mod:`learner.best_first`). The presumption
is lifted as soon as the action is seen to change the configuration anywhere under
that descriptor (name tags' ``L``/``R`` are legal in some configurations of a
descriptor and not in others), and the scheduler releases deferred trials before
it concludes that larger policies are needed (:attr:`LearnOptions.legality`).

Only experience enters here: the descriptor perceived before an action, the action,
and whether the perceived state changed.
"""

from __future__ import annotations

from dataclasses import dataclass, field

#: A ``(descriptor, action)`` pair.
Pair = tuple[int, str]


@dataclass
class LearnedLegality:
    """What the robot's own attempts taught about legality under each descriptor.

    Attributes:
        failed: Pairs tried at least once without changing anything.
        succeeded: Pairs seen to change the configuration at least once.
        newly_legal: Pairs that were presumed illegal and have since been seen
            legal, not yet collected by :meth:`take_newly_legal`.
    """

    failed: set[Pair] = field(default_factory=set)
    succeeded: set[Pair] = field(default_factory=set)
    newly_legal: list[Pair] = field(default_factory=list)

    def observe(self, descriptor: int, action: str, changed: bool) -> None:
        """Record one performed transition.

        Args:
            descriptor: The descriptor perceived before the action.
            action: The action's name.
            changed: Whether the perceived state changed.
        """
        pair = (descriptor, action)
        if not changed:
            self.failed.add(pair)
        elif pair not in self.succeeded:
            self.succeeded.add(pair)
            if pair in self.failed:
                self.newly_legal.append(pair)

    def presumed_illegal(self, descriptor: int, action: str) -> bool:
        """Whether ``action`` has only ever failed under ``descriptor``."""
        pair = (descriptor, action)
        return pair in self.failed and pair not in self.succeeded

    def take_newly_legal(self) -> list[Pair]:
        """Return and forget the pairs whose presumption was lifted since the last call."""
        taken, self.newly_legal = self.newly_legal, []
        return taken
