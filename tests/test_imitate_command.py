"""``deictic imitate`` and evaluating its policy with ``deictic evaluate``."""

from __future__ import annotations

import json

from benchmarks.make_demos import main as make_demos
from tests.test_cli import run


def test_imitate_writes_a_policy_with_its_descriptor_that_evaluate_runs(capsys, tmp_path) -> None:
    out = tmp_path / "run"
    status, text, _ = run(capsys, "imitate", "hanoi", "--demos", "2", "--out", str(out))
    assert status == 0 and "2 demonstrations" in text
    document = json.loads((out / "policy.json").read_text())
    assert document["descriptor"]["grammar"] == "percepts"
    assert json.loads((out / "stats.json").read_text())["demonstrations"] == 2
    assert "| D1 |" in (out / "policy.md").read_text()
    argv = ("evaluate", "hanoi", "--policy", str(out / "policy.json"), "--random", "20")
    status, text, _ = run(capsys, *argv, "--size", "1:9")
    assert status == 0 and "solved 20/20" in text


def test_imitate_reads_demonstrations_made_by_the_script(capsys, tmp_path) -> None:
    demos = tmp_path / "demos.jsonl"
    make_demos(["two_rooms", "--count", "8", "--out", str(demos)])
    out = tmp_path / "run"
    argv = ("imitate", "two_rooms", "--demos", "8", "--from", str(demos), "--out", str(out))
    status, text, _ = run(capsys, *argv)
    assert status == 0 and "cone(charger), cone(doorway)" in text


def test_bad_imitation_input_is_a_one_line_error(capsys, tmp_path) -> None:
    out = str(tmp_path / "x")
    status, _, err = run(capsys, "imitate", "hanoi", "--demos", "0", "--out", out)
    assert status == 2 and err.startswith("deictic: error: --demos 0")
    demo = tmp_path / "tags.jsonl"  # a run without sub-policies: R, then Q
    steps = [
        {"config": {"table": ["Ann", "Bob"], "robot": robot, "left": None, "right": None},
         "action": action}
        for robot, action in ((0, "R"), (1, "Q"))
    ]  # fmt: skip
    line = {"world": "name_tags", "variant": "default", "instance": {"names": ["Ann", "Bob"]}}
    demo.write_text(json.dumps({**line, "steps": steps}) + "\n")
    argv = ("imitate", "name_tags", "--demos", "1", "--from", str(demo), "--out", out)
    status, _, err = run(capsys, *argv)
    assert status == 2 and "offers no percepts" in err
