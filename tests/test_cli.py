"""The ``deictic`` command line: commands, JSON output and one-line errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from deictic.cli import main


def run(capsys, *argv: str) -> tuple[int, str, str]:
    try:
        status = main(list(argv))
    except SystemExit as stop:
        status = int(stop.code)
    captured = capsys.readouterr()
    return status, captured.out, captured.err


def test_help_lists_every_command(capsys) -> None:
    status, out, _ = run(capsys, "--help")
    assert status == 0
    for command in ("worlds", "show", "count", "evaluate", "reproduce"):
        assert command in out


def test_worlds_lists_the_registry_as_json(capsys) -> None:
    status, out, _ = run(capsys, "worlds", "--json")
    assert status == 0 and "name_tags" in [w["name"] for w in json.loads(out)]


def test_show_prints_the_published_policy_in_the_seed_layout(capsys) -> None:
    status, out, _ = run(capsys, "show", "name_tags", "--policy", "reference")
    assert status == 0 and "| D2 | 0 | False | True |  | False | x1 | G |" in out


def test_count_prints_table_5_1_as_json(capsys) -> None:
    status, out, _ = run(capsys, "count", "name_tags", "--size", "6", "--json")
    assert status == 0
    assert json.loads(out) == {"initial": 720, "configurations": 120960, "complete": 1}


def test_evaluate_reports_a_solved_random_test_set(capsys) -> None:
    status, out, _ = run(
        capsys, "evaluate", "name_tags", "--policy", "reference",
        "--random", "20", "--size", "2:8", "--seed", "3", "--json",
    )  # fmt: skip
    report = json.loads(out)
    assert status == 0 and (report["instances"], report["solved"]) == (20, 20)


def test_evaluate_reads_instances_from_a_json_lines_file(capsys, tmp_path: Path) -> None:
    path = tmp_path / "tags.jsonl"
    path.write_text('{"names": ["Bob", "Ann"]}\n{"names": ["Cal", "Bob", "Ann"]}\n')
    status, out, _ = run(
        capsys, "evaluate", "name_tags", "--policy", "reference", "--instances", str(path),
        "--json",
    )  # fmt: skip
    assert status == 0 and json.loads(out)["solved"] == 2


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (("show", "nowhere"), "unknown world 'nowhere'; valid worlds:"),
        (("count", "name_tags", "--colours", "3"), "--colours does not apply to name_tags"),
        (("count", "name_tags", "--size", "1"), "tags=1 is out of range for name_tags"),
        (("show", "name_tags", "--variant", "fast"), "unknown variant 'fast'"),
        (("evaluate", "name_tags", "--policy", "reference", "--random", "2", "--size", "9:3"),
         "--size '9:3' is not A:B"),
        (("evaluate", "name_tags", "--policy", "reference", "--random", "2", "--size", "1:3"),
         "out of range for name_tags"),
        (("evaluate", "name_tags", "--policy", "nofile.json", "--random", "2"), "cannot read"),
        (("frobnicate",), "invalid choice: 'frobnicate'"),
    ],
)  # fmt: skip
def test_bad_input_is_one_line_naming_the_value_with_exit_status_2(capsys, argv, message) -> None:
    status, out, err = run(capsys, *argv)
    assert status == 2 and out == ""
    assert err.startswith("deictic: error: ") and message in err
    assert len(err.strip().splitlines()) == 1


def test_a_malformed_instances_file_names_the_line(capsys, tmp_path: Path) -> None:
    path = tmp_path / "bad.jsonl"
    path.write_text('{"names": ["Bob", "Ann"]}\n{"names": ["Bob", "Bob"]}\n')
    status, _, err = run(
        capsys, "evaluate", "name_tags", "--policy", "reference", "--instances", str(path)
    )
    assert status == 2 and f"{path}:2:" in err and "must not repeat" in err


def test_render_robot_writes_the_png_and_nothing_else(capsys, tmp_path: Path) -> None:
    out = tmp_path / "pictures" / "robot.png"
    status, printed, _ = run(capsys, "render", "robot", "--out", str(out), "--width", "64",
                             "--height", "48")  # fmt: skip
    assert status == 0 and printed.strip() == str(out)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.name for p in out.parent.iterdir()] == ["robot.png"]


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (("render", "robot", "--out", "robot.jpg"), "must end in .png"),
        (("render", "table", "--out", "t.png"), "unknown render target 'table'"),
        (("render", "robot", "--skill", "dance", "--out", "d.mp4"), "unknown skill 'dance'"),
        (("render", "robot", "--skill", "write", "--out", "w.png"), "must end in .mp4"),
        (
            ("render", "robot", "--skill", "write", "--out", "w.mp4", "--width", "100"),
            "multiples of 16",
        ),
        (("bench", "arms"), "unknown benchmark 'arms'; valid: skills"),
        (("bench", "skills", "--repeats", "0"), "--repeats 0 must be 1 or more"),
    ],
)
def test_render_and_bench_reject_bad_arguments_in_one_line(capsys, argv, message) -> None:
    status, _, err = run(capsys, *argv)
    assert status == 2 and message in err and len(err.strip().splitlines()) == 1


def test_learn_runs_the_baselines_by_the_seeds_protocol(capsys, tmp_path: Path) -> None:
    status, out, _ = run(capsys, "learn", "two_rooms", "--algo", "qlearning", "--out",
                         str(tmp_path))  # fmt: skip
    stats = json.loads((tmp_path / "stats.json").read_text())
    assert status == 0 and "solved all 792 starts" in out
    assert (stats["algo"], stats["backend"], stats["converged"]) == ("qlearning", "symbolic", True)


def test_a_baseline_that_runs_out_of_budget_says_so_in_one_line(capsys, tmp_path: Path) -> None:
    status, _, err = run(capsys, "learn", "two_rooms", "--algo", "rmax", "--max-actions", "50",
                         "--out", str(tmp_path))  # fmt: skip
    assert status == 2 and "ran out of its budget (--max-actions 50)" in err
    assert len(err.strip().splitlines()) == 1
