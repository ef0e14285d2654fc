"""``deictic evaluate --interrupt K [--errand ...]`` (deictic.interrupt_options)."""

from __future__ import annotations

import json

from tests.test_cli import run


def test_evaluate_with_interruptions_reports_them_and_the_extra_actions(capsys) -> None:
    argv = ("evaluate", "blocks", "--policy", "reference", "--random", "30", "--size", "2:8")
    status, out, _ = run(capsys, *argv, "--interrupt", "2", "--json")
    report = json.loads(out)
    assert status == 0 and report["solved"] == 30
    assert report["interruptions"] == 60 and report["extra_actions"] > 0
    status, plain, _ = run(capsys, *argv, "--json")
    assert json.loads(plain)["mean_actions"] == report["mean_actions"]


def test_a_two_rooms_errand_can_be_the_go_to_charger_policy(capsys) -> None:
    argv = ("evaluate", "two_rooms", "--policy", "reference", "--random", "10")
    status, out, _ = run(capsys, *argv, "--interrupt", "1", "--errand", "reference")
    assert status == 0 and "solved 10/10" in out and "10 interruptions" in out


def test_a_bad_interrupt_count_is_a_one_line_error(capsys) -> None:
    argv = ("evaluate", "hanoi", "--policy", "reference", "--random", "2", "--interrupt", "0")
    status, _, err = run(capsys, *argv)
    assert status == 2 and err.startswith("deictic: error: --interrupt 0")


def test_world_changes_are_reported_and_every_run_still_succeeds(capsys) -> None:
    argv = ("evaluate", "green_box", "--policy", "reference", "--random", "20", "--size", "3:9")
    status, out, _ = run(capsys, *argv, "--interrupt", "2", "--world-changes", "--json")
    report = json.loads(out)
    assert status == 0 and report["solved"] == 20 and report["world_changes"] > 0


def test_world_changes_without_interruptions_are_a_one_line_error(capsys) -> None:
    argv = ("evaluate", "blocks", "--policy", "reference", "--random", "2", "--world-changes")
    status, _, err = run(capsys, *argv)
    assert status == 2 and err.startswith("deictic: error: --world-changes needs --interrupt")


def test_an_excursion_errand_interrupts_every_run_and_every_run_succeeds(capsys) -> None:
    argv = ("evaluate", "name_tags", "--policy", "reference", "--random", "10", "--size", "3:6")
    status, out, _ = run(capsys, *argv, "--interrupt", "1", "--errand", "excursion", "--json")
    report = json.loads(out)
    assert status == 0 and report["solved"] == 10 and report["interruptions"] == 10
    assert report["extra_physical_actions"] > 0


def test_on_mujoco_an_interrupted_run_counts_as_on_the_symbolic_model(capsys, tmp_path) -> None:
    rooms = {"orientation": "east-west", "rooms": [[2, 2], [2, 2]], "doorway": 1,
             "charger": [3, 1], "start": [0, 0], "heading": "S"}  # fmt: skip
    path = tmp_path / "rooms.jsonl"
    path.write_text(json.dumps(rooms) + "\n")
    argv = ("evaluate", "two_rooms", "--policy", "reference", "--instances", str(path))
    options = ("--interrupt", "2", "--errand", "excursion", "--json")
    status, out, _ = run(capsys, *argv, *options)
    symbolic = json.loads(out)
    status_physics, out, _ = run(capsys, *argv, *options, "--backend", "mujoco")
    physics = json.loads(out)
    assert (status, status_physics) == (0, 0) and physics["interruptions"] == 2
    assert {k: physics[k] for k in symbolic} == symbolic and symbolic["extra_actions"] > 0


def test_world_changes_on_mujoco_are_a_one_line_error(capsys) -> None:
    argv = ("evaluate", "two_rooms", "--policy", "reference", "--random", "1", "--size", "2:3")
    options = ("--backend", "mujoco", "--interrupt", "1", "--world-changes")
    status, _, err = run(capsys, *argv, *options)
    assert status == 2 and err.startswith("deictic: error: world changes need")
