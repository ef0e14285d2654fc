"""Every choice the seed's pseudocode leaves open, with its documented default.

Figures 4.3 and 4.4 do not say which candidate entries ``CreatePolicyExtensions``
offers, in which order they are tried, what ``maxSize`` is, how many sub-policies
there may be, or how the learning metric weighs actions and episodes. Each of those
is a field of :class:`LearnOptions`; ``docs/learner.md`` explains them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from learner.errors import UsageError

Algorithm = Literal["basic", "memory", "reversing", "fast"]
ALGORITHMS: tuple[Algorithm, ...] = ("basic", "memory", "reversing", "fast")

Legality = Literal["trust", "defer", "defer-until-failure"]
LEGALITIES: tuple[Legality, ...] = ("trust", "defer", "defer-until-failure")

Anytime = Literal["off", "replay", "calibrated"]
ANYTIMES: tuple[Anytime, ...] = ("off", "replay", "calibrated")

CandidateOrder = Literal["actions-first", "switches-first"]
CANDIDATE_ORDERS: tuple[CandidateOrder, ...] = ("actions-first", "switches-first")

Deepening = Literal["grow", "restart"]
DEEPENINGS: tuple[Deepening, ...] = ("grow", "restart")

TieRule = Literal["coverage", "smallest", "first-found"]
TIE_RULES: tuple[TieRule, ...] = ("coverage", "smallest", "first-found")


#: The options that only ``fast`` reads (``stats.json`` records them for ``fast``).
FAST_OPTIONS = (
    "legality",
    "feature_legality",
    "anytime",
    "share_physical_parts",
    "reset_when_cheaper",
)


@dataclass(frozen=True)
class LearnOptions:
    """The learner's open choices.

    Attributes:
        algo: ``"basic"`` (chapter 4: a new episode for every trial policy),
            ``"memory"`` (6.2: transition memory, offline replay, catching up) or
            ``"reversing"`` (6.4: memory, and backing up by undo actions instead of
            resetting, so one episode per training example) or ``"fast"`` (memory and
            undo actions with the best-first trial scheduler of
            :mod:`learner.best_first`, learned legality, shared physical parts and
            resets when cheaper; not exact: see ``docs/learner.md``).
        max_size: ``maxSize`` of Figure 4.4: the most entries a policy may have
            before a learning situation stops extending it. ``None`` (the default)
            is no limit: the number of ``(sub-policy, descriptor)`` cells, so every
            minimum-cost policy is found.
        deepen_max_size: Iterative deepening of ``maxSize`` (default ``True``):
            start at ``deepen_from`` and grow by one each time an example has no
            solving extension, up to ``max_size``.
        deepen_from: The first ``maxSize`` of the deepening. ``None`` (default) is
            the number of descriptors: the main policy's cell count, so a search
            without sub-policies is not limited at all, and with sub-policies the
            entries beyond one per descriptor are added only as the examples force
            them (the fewest sub-policy entries). ``1`` searches the smallest
            solving policies only (cheap on name tags, but on blocks the smallest
            policies are dearer than the cheapest and do not generalise). With
            ``fast`` it is the number of entries a policy has before its size
            raises its level (:mod:`learner.best_first`).
        deepening: With ``deepen_max_size``, what growing ``maxSize`` redoes.
            ``"restart"`` (default): LearnPolicy starts again from the first example with the larger
            ``maxSize`` (exact iterative deepening: all minimum-cost policies of the
            smallest size that solves every example). ``"grow"``: only the failed
            example is searched again, from the same success list, so the robot
            never returns to an earlier example (one episode per example with
            reversing actions), but policies whose part for an earlier example
            needed more entries than that example was allowed are never tried.
        max_subpolicies: How many sub-policies ``x1..xk`` the learner may create.
            Default 2 (the most any published policy uses, Table 5.34).
        subpolicy_deepening: Search with 0 sub-policies first, then 1, ... up to
            ``max_subpolicies``, stopping at the first count with which some policy
            solves every example (default ``True``: the fewest sub-policies the
            examples force; the memory carries over). ``False`` searches with
            ``max_subpolicies`` from the start.
        plain_switches_with_compound: Whether to offer the plain switches ``xk``
            and ``q`` in a variant whose actions include compound actions that
            switch (binary addition's ``W0.s``..., 5.5.3). Default ``False``: there
            the compound actions are the variant's way of switching, and the plain
            ones would only duplicate them.
        candidate_order: The order in which the extensions of one learning
            situation are tried: world actions in the seed's order, then the
            switches (``"actions-first"``, the default), or switches first.
            The search is exhaustive, so the order changes only which tied policy is
            found first and how far the robot walks between trials.
        new_subpolicy_canonical: Offer a switch only to a sub-policy already in use
            or to the next unused one (default ``True``). Sub-policies are
            interchangeable, so this loses no policy up to renaming; ``False`` offers
            ``x1..x<max_subpolicies>`` literally.
        bound_last_example: In the last training example, abandon a trial as soon
            as its total cost exceeds that of the cheapest success found so far
            (default ``True``). Costs are never negative and nothing follows the
            last example, so no minimum-cost policy is lost; earlier examples are
            searched exhaustively, since a policy dear there may still win overall.
        resume_at_gap: For ``basic``: when the first extension of a learning
            situation is tried, the robot is still standing in that situation, so it
            carries on in the same episode instead of resetting (default ``True``;
            ``False`` is the literal Figure 4.4: every trial policy is a new
            episode). ``memory`` and ``reversing`` always resume from the branch.
        bill_failed_actions: Count the physical actions that failed (illegal in
            their configuration, so nothing changed) in the metric (default
            ``True``: the robot really attempted them). Actions that closed a loop by
            moving the robot are always billed.
        mental_cost: Cost the policy actions ``x1..xk``, ``q`` and ``Q`` add to a
            policy's total cost in the success list (default 0: thinking is free,
            as in the seed's cost figures).
        tie_rule: How one policy is chosen among the minimum-cost ones:
            ``"coverage"`` (default; see :func:`learner.learn.coverage_key`),
            ``"smallest"`` (:func:`learner.learn.smallest_key`) or ``"first-found"``
            (the first in search order).
        action_seconds: Seconds per physical action in the seed's metric (1).
        episode_seconds: Seconds per episode set-up in the seed's metric (10).
        legality: ``fast`` only: what an action that changed nothing teaches
            (:mod:`learner.legality`). ``"defer"`` (default): it is presumed illegal
            under the descriptor it was tried in, and candidate entries that would
            try it again there are deferred until it is seen legal under that
            descriptor, or until the trials of their size are exhausted without a
            success; ``"defer-until-failure"``: deferred until the search would
            otherwise fail; ``"trust"``: every candidate is tried.
        feature_legality: ``fast`` only: carry a presumption of illegality over
            the descriptor features that experience showed not to matter for
            legality (:mod:`learner.legality`; default ``True``). ``False``: a
            presumption stays with the descriptor it was learned under.
        share_physical_parts: ``fast`` only: one performed outcome of an action
            tells the outcome of every action declaring the same physical part
            (:attr:`worlds.base.Action.physical_part`; default ``True``).
        reset_when_cheaper: ``fast`` only: to reach a state, a reset plus the known
            route from the start is taken when it is cheaper than the undo route
            (default ``True``; ``reversing`` always backs up by undo actions).
        anytime: ``fast`` only: ``"calibrated"`` (default) stops acting at the
            last example's first success when, in every level searched in the
            earlier examples, the first success found was a cheapest one;
            ``"off"`` searches the last example's level to the end; ``"replay"``
            stops at the first policy that also passes the replay check
            (:mod:`learner.anytime`).
    """

    algo: Algorithm = "memory"
    max_size: int | None = None
    deepen_max_size: bool = True
    deepen_from: int | None = None
    deepening: Deepening = "restart"
    max_subpolicies: int = 2
    subpolicy_deepening: bool = True
    plain_switches_with_compound: bool = False
    candidate_order: CandidateOrder = "actions-first"
    new_subpolicy_canonical: bool = True
    bound_last_example: bool = True
    resume_at_gap: bool = True
    bill_failed_actions: bool = True
    mental_cost: float = 0.0
    tie_rule: TieRule = "coverage"
    action_seconds: float = 1.0
    episode_seconds: float = 10.0
    legality: Legality = "defer-until-failure"
    feature_legality: bool = True
    share_physical_parts: bool = True
    reset_when_cheaper: bool = True
    anytime: Anytime = "calibrated"

    def __post_init__(self) -> None:
        if self.algo not in ALGORITHMS:
            raise UsageError(f"unknown algorithm {self.algo!r}; valid: {', '.join(ALGORITHMS)}")
        if self.max_size is not None and self.max_size < 1:
            raise UsageError(f"max_size {self.max_size} must be a positive number of entries")
        if self.deepening not in DEEPENINGS:
            raise UsageError(
                f"unknown deepening {self.deepening!r}; valid: {', '.join(DEEPENINGS)}"
            )
        if self.deepen_from is not None and self.deepen_from < 1:
            raise UsageError(f"deepen_from {self.deepen_from} must be a positive size")
        if self.max_subpolicies < 0:
            raise UsageError(f"max_subpolicies {self.max_subpolicies} must be 0 or more")
        if self.candidate_order not in CANDIDATE_ORDERS:
            raise UsageError(
                f"unknown candidate order {self.candidate_order!r}; "
                f"valid: {', '.join(CANDIDATE_ORDERS)}"
            )
        if self.tie_rule not in TIE_RULES:
            raise UsageError(f"unknown tie rule {self.tie_rule!r}; valid: {', '.join(TIE_RULES)}")
        if self.legality not in LEGALITIES:
            raise UsageError(
                f"unknown legality rule {self.legality!r}; valid: {', '.join(LEGALITIES)}"
            )
        if self.anytime not in ANYTIMES:
            raise UsageError(f"unknown anytime mode {self.anytime!r}; valid: {', '.join(ANYTIMES)}")
        for name in ("mental_cost", "action_seconds", "episode_seconds"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise UsageError(f"{name} {value} must be a finite number, 0 or more")

    @property
    def uses_memory(self) -> bool:
        """Whether the learner keeps a transition memory (``memory``, ``reversing``)."""
        return self.algo != "basic"

    @property
    def uses_undo(self) -> bool:
        """Whether the learner backs up by undo actions (``reversing``, ``fast``)."""
        return self.algo in ("reversing", "fast")

    @property
    def resets_when_cheaper(self) -> bool:
        """Whether a reset may replace travel when cheaper (``memory``; ``fast`` by option)."""
        return not self.uses_undo or (self.algo == "fast" and self.reset_when_cheaper)

    @property
    def shares_physical_parts(self) -> bool:
        """Whether outcomes are shared between actions of one physical part (``fast``)."""
        return self.algo == "fast" and self.share_physical_parts
