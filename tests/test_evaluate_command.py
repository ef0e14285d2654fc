"""``deictic evaluate``: a policy on held-out instances, on either backend."""

from __future__ import annotations

import json
from pathlib import Path

from deictic.cli import main

SMALL_ROOMS = [
    {"orientation": "east-west", "rooms": [[2, 2], [2, 3]], "doorway": 1,
     "charger": [3, 2], "start": [0, 0], "heading": "S"},
    {"orientation": "north-south", "rooms": [[3, 2], [2, 2]], "doorway": 0,
     "charger": [2, 0], "start": [1, 3], "heading": "E"},
]  # fmt: skip


def evaluate(capsys, *argv: str) -> tuple[int, dict]:
    status = main(["evaluate", "two_rooms", "--policy", "reference", *argv, "--json"])
    return status, json.loads(capsys.readouterr().out)


def test_on_mujoco_the_report_has_the_symbolic_keys_and_counts_plus_the_timings(
    capsys, tmp_path: Path
) -> None:
    path = tmp_path / "rooms.jsonl"
    path.write_text("".join(json.dumps(rooms) + "\n" for rooms in SMALL_ROOMS))
    symbolic_status, symbolic = evaluate(capsys, "--instances", str(path))
    status, physics = evaluate(capsys, "--instances", str(path), "--backend", "mujoco")
    assert (status, symbolic_status) == (0, 0)
    timings = {key: physics.pop(key) for key in ("sim_seconds", "wall_seconds", "wall_per_action")}
    assert physics == symbolic and physics["solved"] == 2
    actions = 2 * physics["mean_actions"]
    assert timings["sim_seconds"] > actions * 0.5  # each F/L/R takes simulated time
    assert timings["wall_per_action"] == timings["wall_seconds"] / actions


def test_the_symbolic_report_has_no_timings(capsys) -> None:
    status, report = evaluate(capsys, "--random", "3", "--size", "3:7")
    assert status == 0 and report["solved"] == 3 and "wall_seconds" not in report


def test_a_world_without_a_scene_is_refused_in_one_line(capsys) -> None:
    status = main(["evaluate", "inspect", "--policy", "reference", "--random", "1",
                   "--backend", "mujoco"])  # fmt: skip
    error = capsys.readouterr().err
    assert status == 2 and len(error.splitlines()) == 1
    assert error.startswith("deictic: error: world 'inspect' has no MuJoCo scene")
