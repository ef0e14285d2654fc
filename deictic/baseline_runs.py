"""Run a baseline by the seed's protocol and write ``stats.json`` like ``deictic learn``.

``stats.json`` has the deictic learner's keys: ``world``, ``variant``, ``algo``,
``backend`` (always ``"symbolic"``: the baselines need millions of actions),
``physical_actions``, ``mental_actions`` (focus actions; the baselines take no policy
actions), ``episodes``, ``metric_minutes`` (1 s per physical action and 10 s per
episode, section 5.1), ``wall_seconds``, ``policy_entries`` (the number of
(state, action) values learned: Q-values updated at least once, or known R-max model
pairs) and ``tied_policies`` (``null``: a value-based learner has no ties of policies),
plus ``converged``, ``seed``, ``starts``, ``states_visited``, ``actions_per_second``
and the per-part figures. ``baseline_summary.json`` holds the parts and the options.
"""

from __future__ import annotations

import time
from dataclasses import asdict
from typing import Any

import numpy as np

from deictic.outputs import OutputSet
from learner.baselines import BASELINES
from learner.baselines.protocol import Budget, BudgetExhaustedError, TrainingResult, train
from learner.baselines.qlearning import QLearner, QLearningOptions
from learner.baselines.rmax import RMaxLearner, RMaxOptions
from learner.baselines.starts import baseline_variants, start_sets
from learner.baselines.tabular import TabularTask
from learner.errors import UsageError
from learner.metric import metric_minutes
from worlds.base import World

#: The files a run writes into its output folder.
OUTPUTS = ("stats.json", "baseline_summary.json")


def make_learner(
    algo: str,
    task: TabularTask,
    rng: np.random.Generator,
    qlearning: QLearningOptions | None = None,
    rmax: RMaxOptions | None = None,
) -> QLearner | RMaxLearner:
    """Return a fresh ``algo`` learner on ``task``.

    Raises:
        UsageError: For an unknown algorithm.
    """
    if algo == "qlearning":
        return QLearner(task, qlearning or QLearningOptions(), rng)
    if algo == "rmax":
        return RMaxLearner(task, rmax or RMaxOptions(), rng)
    raise UsageError(f"unknown baseline algorithm {algo!r}; valid: {', '.join(BASELINES)}")


def run_baseline(
    world: type[World[Any]],
    algo: str,
    variant: str | None = None,
    seed: int = 0,
    budget: Budget | None = None,
    outputs: OutputSet | None = None,
    quick: bool = False,
    qlearning: QLearningOptions | None = None,
    rmax: RMaxOptions | None = None,
) -> dict[str, Any]:
    """Train ``algo`` on every part of ``world``'s baseline ``variant``; return the stats.

    Args:
        world: The world class.
        algo: ``"qlearning"`` or ``"rmax"``.
        variant: A baseline variant (:func:`learner.baselines.starts.baseline_variants`).
        seed: Seeds the one :class:`numpy.random.Generator` of the run.
        budget: Action and episode limits over all parts together, and the episode cap.
        outputs: Where to write :data:`OUTPUTS` (nothing if ``None``), only when
            every part converged: a failed run leaves the folder as it was, and the
            budget error carries its figures.
        quick: The reduced start sets.
        qlearning: Q-learning's tuning (defaults documented in its class).
        rmax: R-max's tuning.

    Returns:
        The ``stats.json`` document.

    Raises:
        BudgetExhaustedError: If the budget runs out before every part converged.
        UsageError: On a bad algorithm, variant or budget.
        NotLearnableError: For ``inspect``.
    """
    if algo not in BASELINES:
        raise UsageError(f"unknown baseline algorithm {algo!r}; valid: {', '.join(BASELINES)}")
    budget = budget or Budget()
    parts = start_sets(world.name, variant, quick)
    chosen = variant or baseline_variants(world.name)[0]
    rng = np.random.default_rng(seed)
    began = time.perf_counter()
    results: list[tuple[str, TrainingResult]] = []
    for part in parts:
        remaining = _remaining(budget, results)
        if remaining is None:
            break
        task = TabularTask(part.build())
        learner = make_learner(algo, task, rng, qlearning, rmax)
        result = train(learner, remaining, rng)
        results.append((part.label, result))
        if not result.converged:
            break
    stats = _stats(world.name, chosen, algo, seed, results, time.perf_counter() - began)
    stats["converged"] = len(results) == len(parts) and stats["converged"]
    if outputs is not None and stats["converged"]:
        options = (
            asdict(qlearning or QLearningOptions())
            if algo == "qlearning"
            else asdict(rmax or RMaxOptions())
        )
        outputs.write_json("stats.json", stats)
        outputs.write_json(
            "baseline_summary.json",
            {**stats, "options": options, "budget": asdict(budget), "quick": quick},
        )
        outputs.commit()
    if not stats["converged"]:
        unsolved = f"{len(parts) - len(results)} of {len(parts)} parts not started"
        if results and not results[-1][1].converged:
            label, last = results[-1]
            unsolved = f"{last.unsolved_starts} of {last.starts} starts of {label} unsolved"
        raise BudgetExhaustedError(
            f"{algo} on {world.name} ran out of its budget ({_describe(budget)}) after "
            f"{stats['physical_actions'] + stats['mental_actions']:,} actions and "
            f"{stats['episodes']:,} episodes with {unsolved}; raise --max-actions or "
            f"--max-episodes"
        )
    return stats


def _remaining(budget: Budget, done: list[tuple[str, TrainingResult]]) -> Budget | None:
    """The budget left after the parts ``done``, or ``None`` when nothing is left."""
    actions = budget.max_actions
    if actions is not None:
        actions -= sum(r.actions for _, r in done)
    episodes = budget.max_episodes
    if episodes is not None:
        episodes -= sum(r.episodes for _, r in done)
    if (actions is not None and actions < 1) or (episodes is not None and episodes < 1):
        return None
    return Budget(actions, episodes, budget.episode_step_limit)


def _describe(budget: Budget) -> str:
    limits = []
    if budget.max_actions is not None:
        limits.append(f"--max-actions {budget.max_actions:,}")
    if budget.max_episodes is not None:
        limits.append(f"--max-episodes {budget.max_episodes:,}")
    return ", ".join(limits)


def _stats(
    world: str,
    variant: str,
    algo: str,
    seed: int,
    results: list[tuple[str, TrainingResult]],
    wall: float,
) -> dict[str, Any]:
    physical = sum(r.physical_actions for _, r in results)
    mental = sum(r.mental_actions for _, r in results)
    episodes = sum(r.episodes for _, r in results)
    learning = sum(r.learning_seconds for _, r in results)
    return {
        "world": world,
        "variant": variant,
        "algo": algo,
        "backend": "symbolic",
        "physical_actions": physical,
        "mental_actions": mental,
        "episodes": episodes,
        "metric_minutes": round(metric_minutes(physical, episodes), 4),
        "wall_seconds": round(wall, 3),
        "policy_entries": sum(r.values_learned for _, r in results),
        "tied_policies": None,
        "converged": all(r.converged for _, r in results),
        "seed": seed,
        "starts": sum(r.starts for _, r in results),
        "states_visited": sum(r.states_visited for _, r in results),
        "actions_per_second": round((physical + mental) / learning) if learning > 0 else None,
        "parts": [
            {"label": label, **asdict(r), "actions_per_second": round(r.actions_per_second)}
            for label, r in results
        ],
    }
