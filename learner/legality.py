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

With the descriptors' feature values (``rows``; :attr:`LearnOptions.feature_legality`)
a presumption also carries over a feature that experience showed not to matter for
the action:

* a feature is *irrelevant to* an action once the action had the same legality
  (only failed, or only succeeded) under two descriptors that differ in that
  feature alone, and never opposite legality under two such descriptors (one seen
  contradiction makes the feature relevant to the action for good);
* the action is then presumed illegal under a descriptor where it was never seen
  legal if it only failed under a descriptor that differs from it in features
  irrelevant to it alone (hanoi: ``IsEven`` is the only difference between a 3-box
  and a 4-box warehouse's descriptors, and it never decides which moves are legal).

Only experience enters here: the descriptor perceived before an action (with its
feature values), the action, and whether the perceived state changed.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

#: A ``(descriptor, action)`` pair.
Pair = tuple[int, str]


@dataclass
class LearnedLegality:
    """What the robot's own attempts taught about legality under each descriptor.

    Attributes:
        rows: The feature values of descriptor ``n`` at ``rows[n - 1]`` (the
            descriptor table's rows); empty: presumptions stay with their descriptor.
        failed: Pairs tried at least once without changing anything.
        succeeded: Pairs seen to change the configuration at least once.
        irrelevant: ``(action, feature index)`` pairs: the feature was shown not to
            matter for the action's legality (module docstring).
        relevant: ``(action, feature index)`` pairs shown to matter (never
            irrelevant again).
    """

    rows: Sequence[tuple[Any, ...]] = ()
    failed: set[Pair] = field(default_factory=set)
    succeeded: set[Pair] = field(default_factory=set)
    irrelevant: set[tuple[str, int]] = field(default_factory=set)
    relevant: set[tuple[str, int]] = field(default_factory=set)

    def observe(self, descriptor: int, action: str, changed: bool) -> None:
        """Record one performed transition.

        Args:
            descriptor: The descriptor perceived before the action.
            action: The action's name.
            changed: Whether the perceived state changed.
        """
        pair = (descriptor, action)
        known = self._status(pair)
        (self.succeeded if changed else self.failed).add(pair)
        if self.rows and self._status(pair) != known:
            self._compare(descriptor, action)

    def presumed_illegal(self, descriptor: int, action: str) -> bool:
        """Whether ``action`` is presumed illegal under ``descriptor``: it only ever
        failed there, or (never tried there) it only failed under a descriptor that
        differs in irrelevant features alone."""
        pair = (descriptor, action)
        if pair in self.succeeded:
            return False
        ignored = {f for a, f in self.irrelevant if a == action}
        if pair in self.failed or not ignored:
            return pair in self.failed
        return any(
            self._status((other, action)) == "illegal"
            and self._differing(descriptor, other) <= ignored
            for other in range(1, len(self.rows) + 1)
            if other != descriptor
        )

    # ------------------------------------------------------------ internals
    def _status(self, pair: Pair) -> str | None:
        """``"illegal"`` (only failed), ``"legal"`` (only succeeded), ``"mixed"`` or ``None``."""
        failed, succeeded = pair in self.failed, pair in self.succeeded
        if failed and succeeded:
            return "mixed"
        return "illegal" if failed else "legal" if succeeded else None

    def _differing(self, first: int, second: int) -> set[int]:
        """The indices of the features in which two descriptors' rows differ."""
        rows = self.rows
        return {
            index
            for index, (a, b) in enumerate(zip(rows[first - 1], rows[second - 1], strict=True))
            if a != b
        }

    def _compare(self, descriptor: int, action: str) -> None:
        """Update the feature verdicts from ``action`` under descriptors one feature apart."""
        status = self._status((descriptor, action))
        for other in range(1, len(self.rows) + 1):
            other_status = self._status((other, action))
            differing = self._differing(descriptor, other)
            if len(differing) != 1 or other_status in (None, "mixed") or status == "mixed":
                continue
            verdict = {(action, index) for index in differing}
            if other_status == status:
                self.irrelevant |= verdict - self.relevant
            else:
                self.relevant |= verdict
                self.irrelevant -= verdict
