"""run_baseline: the stats.json of deictic learn, and a budget error that writes nothing."""

from __future__ import annotations

import json

import pytest

from deictic.baseline_runs import OUTPUTS, run_baseline
from deictic.outputs import OutputSet
from learner.baselines.protocol import Budget, BudgetExhaustedError
from learner.errors import UsageError
from learner.metric import metric_minutes
from worlds.hanoi import Hanoi
from worlds.name_tags import NameTags

STATS_KEYS = {
    "world",
    "algo",
    "backend",
    "physical_actions",
    "mental_actions",
    "episodes",
    "metric_minutes",
    "wall_seconds",
    "policy_entries",
    "tied_policies",
}


def test_stats_json_has_the_deictic_learners_keys(tmp_path) -> None:
    stats = run_baseline(Hanoi, "rmax", variant="3", outputs=OutputSet(tmp_path, OUTPUTS))
    written = json.loads((tmp_path / "stats.json").read_text())
    assert set(written) >= STATS_KEYS and written["converged"] is True
    assert written["tied_policies"] is None and written["policy_entries"] > 0
    assert written["metric_minutes"] == round(
        metric_minutes(stats["physical_actions"], stats["episodes"]), 4
    )
    summary = json.loads((tmp_path / "baseline_summary.json").read_text())
    assert summary["options"] == {"known_threshold": 1} and len(summary["parts"]) == 1


def test_the_same_seed_gives_the_same_stats() -> None:
    first, second = (run_baseline(NameTags, "qlearning", seed=5, quick=True) for _ in range(2))
    assert first["physical_actions"] == second["physical_actions"]
    assert first["episodes"] == second["episodes"]


def test_an_exhausted_budget_raises_and_leaves_the_output_folder_as_it_was(tmp_path) -> None:
    (tmp_path / "stats.json").write_text("earlier\n")
    outputs = OutputSet(tmp_path, OUTPUTS, force=True)
    with pytest.raises(BudgetExhaustedError, match=r"ran out of its budget \(--max-actions 200\)"):
        run_baseline(NameTags, "qlearning", budget=Budget(max_actions=200), outputs=outputs)
    outputs.discard()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["stats.json"]
    assert (tmp_path / "stats.json").read_text() == "earlier\n"


def test_an_unknown_algorithm_names_the_valid_ones() -> None:
    with pytest.raises(UsageError, match="valid: qlearning, rmax"):
        run_baseline(NameTags, "sarsa")
