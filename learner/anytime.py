"""The anytime stops of ``--algo fast``: accept a policy early.

In an exact search most of the cost on some tasks is the proof that no cheaper
policy exists (hanoi finds its optimal policy long before its search ends).

``--anytime calibrated`` (the default, :class:`Calibration`) stops acting in the
last example at its first success, but only when the robot's own record says its
search order finds a cheapest policy first: in every level of every earlier
example (at least one), searched to the end, the first success found was a
cheapest success of that level. The trials the memory can still run without
acting are finished, and the tie rule chooses among the successes found. Where
the record shows a dearer first success once (blocks, green box, binary carry),
or there is no earlier example (keyed rooms), the last example is searched
exactly.

``--anytime replay`` stops early by two experience-only rules:

* in an example before the last, the search ends at the first success that,
  followed offline from the experience memory, solves every later training example
  (:class:`ReplayCheck`). A later example whose memory does not know a transition
  the policy needs is inconclusive, and the search goes on (so the rule can fire
  only where the search came back to an earlier example);
* in the last example, the robot stops acting at the first success: the trials the
  memory can still run without acting are finished, and the tie rule chooses among
  the successes found (``offline_finish`` of :class:`~learner.best_first.BestFirstSearch`).

All use only what the robot has perceived or its own search did; none acts or
looks at a world model. They can be wrong: the accepted policy is neither proven
cheapest nor known to generalise. ``benchmarks/learning_cost.py`` reports, per task,
whether each mode's policy solved its held-out set.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from learner.extend import Entries, PolicySearch, SearchCounts
from learner.memory import Explorer
from learner.options import LearnOptions
from worlds.base import World


class ReplayCheck:
    """The replay criterion for the examples after one example.

    Args:
        explorer: The robot, whose memories are read (offline only).
        examples: All training examples, in order.
        options: The learner's options.
    """

    def __init__(
        self, explorer: Explorer, examples: Sequence[World[Any]], options: LearnOptions
    ) -> None:
        self.explorer = explorer
        self.examples = examples
        self.options = options

    def passes(self, policy: Entries, index: int) -> tuple[float, Entries] | None:
        """Replay the policy found in example ``index`` on the later examples offline.

        Args:
            policy: The policy found in example ``index``.
            index: The example it was found in.

        Returns:
            ``(summed cost on the later examples, the policy with the Q entries those
            completions write)``, or ``None`` if some later example is not solved or
            needs a transition its memory does not know. The explorer is left in
            example ``index``.
        """
        total = 0.0
        try:
            for later in range(index + 1, len(self.examples)):
                start = self.explorer.recalled_start(later)
                if start is None:
                    return None
                self.explorer.begin_example(later, self.examples[later])
                search = PolicySearch(self.explorer, start, self.options, SearchCounts())
                ending = search.run_from_start(policy)
                if not isinstance(ending, tuple):
                    return None
                total, policy = total + ending[0], ending[1]
        finally:
            self.explorer.begin_example(index, self.examples[index])
        return total, policy


@dataclass
class Calibration:
    """The ``calibrated`` criterion: has the search's first success always been a cheapest one?

    Attributes:
        verdicts: One per level searched to the end in an example before the last
            that found successes: whether the first success found (in time) cost no
            more than every other success of that level.
    """

    verdicts: list[bool] = field(default_factory=list)

    def record(self, first_was_cheapest: bool | None) -> None:
        """Record one finished level (``None``: it found no success, no verdict)."""
        if first_was_cheapest is not None:
            self.verdicts.append(first_was_cheapest)

    @property
    def holds(self) -> bool:
        """Whether there is at least one verdict and every verdict was yes."""
        return bool(self.verdicts) and all(self.verdicts)
