"""``deictic learn``: the three output files, errors, and evaluating the result."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from deictic.cli import main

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


def test_learn_writes_the_policy_its_table_and_the_stats(tmp_path: Path) -> None:
    out = tmp_path / "run"
    assert main(["learn", "name_tags", "--algo", "reversing", "--out", str(out)]) == 0
    stats = json.loads((out / "stats.json").read_text())
    assert set(stats) >= STATS_KEYS
    assert (stats["world"], stats["algo"], stats["backend"]) == (
        "name_tags",
        "reversing",
        "symbolic",
    )
    assert stats["policy_entries"] == 11 and stats["tied_policies"] == 3
    assert json.loads((out / "policy.json").read_text())["world"] == "name_tags"
    assert (out / "policy.md").read_text().startswith("| Deictic descriptor | Holding |")
    policy = str(out / "policy.json")
    assert (
        main(["evaluate", "name_tags", "--policy", policy, "--random", "20", "--size", "2:9"]) == 0
    )


def test_without_algo_learn_runs_fast_with_its_default_options(tmp_path: Path) -> None:
    assert main(["learn", "hanoi", "--out", str(tmp_path)]) == 0
    stats = json.loads((tmp_path / "stats.json").read_text())
    assert (stats["algo"], stats["anytime"], stats["feature_legality"]) == (
        "fast",
        "calibrated",
        True,
    )
    exact = tmp_path / "exact"
    args = ["learn", "hanoi", "--anytime", "off", "--descriptor-legality", "--out", str(exact)]
    assert main(args) == 0
    by_descriptor = json.loads((exact / "stats.json").read_text())
    assert (by_descriptor["anytime"], by_descriptor["feature_legality"]) == ("off", False)
    assert by_descriptor["physical_actions"] > stats["physical_actions"]
    assert (exact / "policy.json").read_text() == (tmp_path / "policy.json").read_text()


def test_a_variant_and_a_fixed_max_size_are_passed_on(tmp_path: Path) -> None:
    args = ["learn", "binary_add", "--variant", "carry", "--max-size", "11", "--no-deepen"]
    assert main([*args, "--out", str(tmp_path)]) == 0
    stats = json.loads((tmp_path / "stats.json").read_text())
    assert (stats["variant"], stats["max_size"]) == ("carry", 11)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["--algo", "greedy"],
            "unknown --algo 'greedy'; valid: basic, memory, reversing, fast, qlearning, rmax",
        ),
        (["--backend", "unity"], "unknown backend 'unity'; valid: symbolic, mujoco"),
        (["--max-size", "0"], "--max-size 0 must be 1 or more"),
        (["--variant", "fast"], "unknown variant 'fast' for name_tags"),
    ],
)
def test_bad_arguments_are_one_line_errors_with_exit_status_2(
    args: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["learn", "name_tags", *args, "--out", str(tmp_path / "x")]) == 2
    error = capsys.readouterr().err.strip().splitlines()[-1]
    assert error.startswith("deictic: error: ") and message in error
    assert not (tmp_path / "x").exists()


@pytest.mark.usefixtures("inspect_unstaged")
def test_learning_on_mujoco_a_world_without_a_scene_is_a_one_line_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["learn", "inspect", "--backend", "mujoco", "--out", str(tmp_path / "x")]) == 2
    error = capsys.readouterr().err.strip().splitlines()[-1]
    assert error.startswith("deictic: error: ") and "world 'inspect' has no MuJoCo scene" in error
    assert not (tmp_path / "x").exists()


def test_nothing_is_overwritten_when_learning_fails(tmp_path: Path) -> None:
    (tmp_path / "policy.json").write_text("{}")
    args = ["learn", "name_tags", "--max-size", "3", "--out", str(tmp_path)]
    assert main(args) == 2
    assert (tmp_path / "policy.json").read_text() == "{}"
