"""``deictic baseline``: output files, one-line errors with exit status 2."""

from __future__ import annotations

import json

from deictic.cli import main


def run(capsys, *argv: str) -> tuple[int, str, str]:
    try:
        status = main(list(argv))
    except SystemExit as stop:
        status = int(stop.code)
    captured = capsys.readouterr()
    return status, captured.out, captured.err


def test_baseline_writes_stats_and_prints_a_summary(capsys, tmp_path) -> None:
    status, out, _ = run(
        capsys, "baseline", "hanoi", "--algo", "rmax", "--variant", "3", "--out", str(tmp_path)
    )
    assert status == 0 and "solved all 1 starts" in out
    assert json.loads((tmp_path / "stats.json").read_text())["algo"] == "rmax"


def test_a_spent_budget_is_one_line_and_exit_2(capsys, tmp_path) -> None:
    status, _, err = run(
        capsys,
        "baseline",
        "name_tags",
        "--algo",
        "qlearning",
        "--quick",
        "--max-episodes",
        "2",
        "--out",
        str(tmp_path),
    )
    assert status == 2 and err.count("\n") == 1 and "--max-episodes 2" in err


def test_inspect_is_refused_with_the_reason(capsys, tmp_path) -> None:
    status, _, err = run(capsys, "baseline", "inspect", "--algo", "rmax", "--out", str(tmp_path))
    assert status == 2 and "partially observable" in err


def test_bad_arguments_name_the_valid_choices(capsys, tmp_path) -> None:
    status, _, err = run(capsys, "baseline", "name_tags", "--algo", "sarsa", "--out", "x")
    assert status == 2 and "choose from 'qlearning', 'rmax'" in err
    status, _, err = run(capsys, "baseline", "chess", "--algo", "rmax", "--out", str(tmp_path))
    assert status == 2 and "unknown world 'chess'" in err
    status, _, err = run(
        capsys, "baseline", "hanoi", "--algo", "rmax", "--variant", "9", "--out", str(tmp_path)
    )
    assert status == 2 and "valid: 3-6, 3, 4, 5, 6" in err
