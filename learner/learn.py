"""LearnPolicy (Figure 4.3): learn a policy from the training examples in order.

The success list starts with the empty policy at cost 0. For each training example
in turn, every policy on the list is extended by :class:`~learner.extend.PolicySearch`
(ExtendPolicy) and the successful extensions, with their accumulated cost, form the
next list. After the last example the minimum-cost policies are returned, all of
them, and one is chosen by the documented tie rule (:func:`coverage_key`).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from learner.best_first import learn_best_first
from learner.errors import LearningFailedError
from learner.extend import Entries, PolicySearch, SearchCounts, used_subpolicies
from learner.legality import LearnedLegality
from learner.memory import Explorer
from learner.metric import metric_minutes
from learner.options import ALGORITHMS, FAST_OPTIONS, LearnOptions
from learner.policy import RETURN, Policy, switch_target
from worlds.base import World
from worlds.env import Env, SymbolicEnv
from worlds.registry import all_worlds

#: Called after each training example of each pass with
#: ``(example index, number of examples, maxSize of the pass)``.
Progress = Callable[[int, int, int], None]


@dataclass
class LearningResult:
    """The outcome of one learning run.

    Attributes:
        world: The world's registry name.
        variant: Its action-set variant.
        algo: The algorithm.
        policy: The chosen policy (by the tie rule).
        tied: Every minimum-cost policy, in search order.
        cost: Their total cost on the training examples.
        physical_actions: Physical actions the robot performed while learning.
        mental_actions: Focus actions performed plus policy actions taken in trials.
        episodes: Environment set-ups.
        trials: Trial runs (policies tried).
        failed_actions: Online physical actions that changed nothing (illegal ones).
        wall_seconds: Wall-clock time of the run.
        options: The options used.
        successes_per_example: Size of the success list after each example.
        max_size: The ``maxSize`` of the pass that succeeded.
    """

    world: str
    variant: str
    algo: str
    policy: Policy
    tied: list[Policy]
    cost: float
    physical_actions: int
    mental_actions: int
    episodes: int
    trials: int
    failed_actions: int
    wall_seconds: float
    options: LearnOptions
    successes_per_example: list[int] = field(default_factory=list)
    max_size: int = 0

    @property
    def billed_physical_actions(self) -> int:
        """Physical actions in the metric (see :attr:`LearnOptions.bill_failed_actions`)."""
        if self.options.bill_failed_actions:
            return self.physical_actions
        return self.physical_actions - self.failed_actions

    @property
    def metric_minutes(self) -> float:
        """The seed's learning-time metric in minutes."""
        return metric_minutes(
            self.billed_physical_actions,
            self.episodes,
            self.options.action_seconds,
            self.options.episode_seconds,
        )

    def stats(self, backend: str = "symbolic") -> dict[str, Any]:
        """Return the ``stats.json`` document of ``deictic learn``.

        ``fast`` adds the options only it reads (:data:`~learner.options.FAST_OPTIONS`).
        """
        document = {
            "world": self.world,
            "variant": self.variant,
            "algo": self.algo,
            "backend": backend,
            "physical_actions": self.physical_actions,
            "mental_actions": self.mental_actions,
            "episodes": self.episodes,
            "metric_minutes": round(self.metric_minutes, 4),
            "wall_seconds": round(self.wall_seconds, 3),
            "policy_entries": len(self.policy),
            "tied_policies": len(self.tied),
            "training_cost": self.cost,
            "trials": self.trials,
            "failed_actions": self.failed_actions,
            "max_size": self.max_size,
        }
        if self.algo == "fast":
            for name in FAST_OPTIONS:
                document[name] = getattr(self.options, name)
        return document


def coverage_key(entries: Entries) -> tuple[int, int, int, int]:
    """The ``"coverage"`` tie rule's sort key (smaller is preferred).

    Among policies of equal training cost, prefer (in this order) fewer sub-policies,
    fewer entries in sub-policies, *more* entries in the main policy, and fewer
    mental-switch entries (``xk``, ``q``); then (in :func:`choose`) fewer entries
    with a physical action, then search order. Sub-policies are the device for perceptual aliasing,
    so the rule uses them as little as the examples allow; every entry of a tied
    policy was visited on the examples, so more main entries mean more situations
    the policy has an answer for, and fewer holes where an unseen instance would
    stop it. The rule looks only at the policies, never at test instances.
    """
    switches, in_subpolicies = _switches_and_sub_entries(entries)
    main = len(entries) - in_subpolicies
    return (used_subpolicies(entries), in_subpolicies, -main, switches)


def smallest_key(entries: Entries) -> tuple[int, int, int, int]:
    """The ``"smallest"`` tie rule's key: fewer sub-policies, entries, sub-policy
    entries, switches (Occam's razor, blind to coverage)."""
    switches, in_subpolicies = _switches_and_sub_entries(entries)
    return (used_subpolicies(entries), len(entries), in_subpolicies, switches)


def _switches_and_sub_entries(entries: Entries) -> tuple[int, int]:
    switches = sum(1 for a in entries.values() if a == RETURN or switch_target(a) is not None)
    return switches, sum(1 for m, _ in entries if m != 0)


TIE_KEYS = {"coverage": coverage_key, "smallest": smallest_key}


def learn_policy(
    env: Env,
    examples: Sequence[World[Any]],
    options: LearnOptions,
    progress: Progress | None = None,
) -> tuple[list[tuple[float, Entries]], SearchCounts, list[int], int]:
    """Figure 4.3's LearnPolicy: every minimum-cost policy, in search order.

    ``maxSize`` is ``options.max_size`` or, if that is ``None``, the number of cells
    (no limit). With ``options.deepen_max_size`` (the default) ``maxSize`` starts at
    ``options.deepen_from`` (the number of descriptors) and grows by one whenever an
    example has no solving extension (see :attr:`LearnOptions.deepening`); the
    experience memory, when there is one, carries over, so searching again is
    mostly offline. Sub-policies are added one at a time the same way (see
    :attr:`LearnOptions.subpolicy_deepening`).

    Returns:
        The minimum-cost ``(cost, policy)`` pairs, the search counts, the size of
        the success list after each example, and the final ``maxSize``.

    Raises:
        LearningFailedError: If no policy solves some example (naming it).
    """
    if not examples:
        raise LearningFailedError("there are no training examples to learn from")
    counts = SearchCounts()
    if options.algo == "fast":
        rows = examples[0].descriptor_table.rows if options.feature_legality else ()
        legality = LearnedLegality(rows)
        explorer = Explorer(env, options, legality)
        successes, sizes = learn_best_first(explorer, examples, options, counts, legality, progress)
        counts.failed_actions = explorer.failed_actions
        least = min(cost for cost, _ in successes)
        size = max(len(entries) for _, entries in successes)
        return [(c, p) for c, p in successes if c == least], counts, sizes, size
    explorer = Explorer(env, options)
    fewest = 0 if options.subpolicy_deepening else options.max_subpolicies
    for subpolicies in range(fewest, options.max_subpolicies + 1):
        limited = replace(options, max_subpolicies=subpolicies)
        try:
            successes, sizes, size = _deepen(explorer, examples, limited, counts, progress)
        except LearningFailedError:
            if subpolicies == options.max_subpolicies:
                raise
            continue
        counts.failed_actions = explorer.failed_actions
        least = min(cost for cost, _ in successes)
        return [(c, p) for c, p in successes if c == least], counts, sizes, size
    raise AssertionError("unreachable: the last sub-policy count raises or returns")


def _deepen(
    explorer: Explorer,
    examples: Sequence[World[Any]],
    options: LearnOptions,
    counts: SearchCounts,
    progress: Progress | None,
) -> tuple[list[tuple[float, Entries]], list[int], int]:
    """LearnPolicy with ``options.max_subpolicies`` sub-policies, deepening ``maxSize``."""
    descriptors = len(examples[0].descriptor_table)
    cells = (1 + options.max_subpolicies) * descriptors
    limit = options.max_size if options.max_size is not None else cells
    first = options.deepen_from if options.deepen_from is not None else descriptors
    size = min(first, limit) if options.deepen_max_size else limit
    first_seeds: list[tuple[float, Entries]] = [(0.0, {})]
    successes = first_seeds
    sizes: list[int] = []
    # example index -> (seed list, its extensions), kept when no learning situation
    # was cut by maxSize: a larger maxSize would search exactly the same trials.
    uncut: dict[int, tuple[list[tuple[float, Entries]], list[tuple[float, Entries]]]] = {}
    index = 0
    while index < len(examples):
        example = examples[index]
        known = uncut.get(index)
        if known is not None and known[0] is successes:
            extended = known[1]
        else:
            start = explorer.begin_example(index, example)
            last = index == len(examples) - 1
            search = PolicySearch(explorer, start, replace(options, max_size=size), counts, last)
            extended = search.extend_all(successes)
            if not search.cut:
                uncut[index] = (successes, extended)
        if progress is not None:
            progress(index, len(examples), size)
        if extended:
            successes = extended
            sizes.append(len(successes))
            index += 1
            continue
        if size >= limit:
            raise LearningFailedError(
                f"no policy solves training example {index + 1} ({example.describe()}) "
                f"with max_size={size}, max_subpolicies={options.max_subpolicies}"
            )
        size += 1
        if options.deepening == "restart":
            successes, sizes, index = first_seeds, [], 0
    return successes, sizes, size


def learn(
    world: type[World[Any]],
    variant: str | None = None,
    options: LearnOptions | None = None,
    env: Env | None = None,
    examples: Iterable[World[Any]] | None = None,
    progress: Progress | None = None,
) -> LearningResult:
    """Learn a policy for ``world`` from its training examples (or ``examples``).

    Args:
        world: The world class.
        variant: Its action-set variant (default: the first).
        options: The learner's options (default :class:`LearnOptions`).
        env: The environment (default a fresh :class:`~worlds.env.SymbolicEnv`).
        examples: Training examples, default ``world.training_examples(variant)``.
        progress: Optional progress callback.

    Returns:
        The :class:`LearningResult`.

    Raises:
        LearningFailedError: If the search finds no policy.
    """
    options = options or LearnOptions()
    variant = world.check_variant(variant)
    env = env if env is not None else SymbolicEnv()
    training = list(examples) if examples is not None else world.training_examples(variant)
    before_physical, before_mental = env.counters.physical_actions, env.counters.mental_actions
    before_episodes = env.counters.episodes
    began = time.perf_counter()
    tied, counts, sizes, max_size = learn_policy(env, training, options, progress)
    wall = time.perf_counter() - began
    source = f"learned ({options.algo})"
    policies = [Policy(world.name, variant, entries, source) for _, entries in tied]
    physical = frozenset(a.name for a in training[0].actions if a.kind == "physical")
    chosen = policies[choose(tied, options, physical)]
    return LearningResult(
        world=world.name,
        variant=variant,
        algo=options.algo,
        policy=chosen,
        tied=policies,
        cost=tied[0][0],
        physical_actions=env.counters.physical_actions - before_physical,
        mental_actions=env.counters.mental_actions - before_mental + counts.mental_actions,
        episodes=env.counters.episodes - before_episodes,
        trials=counts.trials,
        failed_actions=counts.failed_actions,
        wall_seconds=wall,
        options=options,
        successes_per_example=sizes,
        max_size=max_size,
    )


def choose(
    tied: Sequence[tuple[float, Entries]], options: LearnOptions, physical: frozenset[str]
) -> int:
    """Return the index of the policy the tie rule picks among ``tied``.

    After the rule's key, fewer entries with a physical action (``physical`` names
    them) are preferred: where a focus action (free) did as well on the examples as
    moving, the policy thinks rather than moves. Then search order.
    """
    if options.tie_rule == "first-found":
        return 0
    key = TIE_KEYS[options.tie_rule]

    def rank(i: int) -> tuple[tuple[int, int, int, int], int, int]:
        moves = sum(1 for action in tied[i][1].values() if action in physical)
        return key(tied[i][1]), moves, i

    return min(range(len(tied)), key=rank)


def learn_all(
    algos: Sequence[str] = ALGORITHMS,
    options: LearnOptions | None = None,
) -> list[LearningResult]:
    """Learn every registered world (every variant) with every algorithm in ``algos``.

    Args:
        algos: Algorithm names.
        options: Base options; ``algo`` is replaced per run.

    Returns:
        One result per (world, variant, algorithm), in registry order.
    """
    base = options or LearnOptions()
    results = []
    for world in all_worlds():
        for variant in world.variants:
            for algo in algos:
                results.append(learn(world, variant, replace(base, algo=algo)))
    return results


def cost_table(results: Sequence[LearningResult]) -> str:
    """Return a markdown table of learning costs, one row per result."""
    lines = [
        "| world | variant | algo | physical actions | episodes | metric min | wall s | "
        "entries | tied |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for r in results:
        lines.append(
            f"| {r.world} | {r.variant} | {r.algo} | {r.physical_actions} | {r.episodes} | "
            f"{r.metric_minutes:.1f} | {r.wall_seconds:.2f} | {len(r.policy)} | {len(r.tied)} |"
        )
    return "\n".join(lines) + "\n"
