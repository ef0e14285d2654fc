"""``deictic evaluate``: a policy on held-out instances, on either backend."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from deictic.cli import main
from deictic.commands import evaluate as evaluate_command
from deictic.commands import learn as learn_command
from deictic.jobs import job_seed
from scenes.errors import PerceptionMismatchError
from worlds.env import StepResult, SymbolicEnv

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


@pytest.mark.usefixtures("inspect_unstaged")
def test_a_world_without_a_scene_is_refused_in_one_line(capsys) -> None:
    status = main(["evaluate", "inspect", "--policy", "reference", "--random", "1",
                   "--backend", "mujoco"])  # fmt: skip
    error = capsys.readouterr().err
    assert status == 2 and len(error.splitlines()) == 1
    assert error.startswith("deictic: error: world 'inspect' has no MuJoCo scene")


class StoppingEnv(SymbolicEnv):
    """A symbolic Env whose robot stops (a perception mismatch) on its fifth action."""

    def __init__(self) -> None:
        super().__init__()
        self.actions = 0

    def act(self, action: str) -> StepResult:
        self.actions += 1
        if self.actions == 5:
            raise PerceptionMismatchError("after F: RobotTile perceived (1, 0), predicted (0, 0)")
        return super().act(action)


def test_a_run_the_robot_stops_is_a_failure_naming_why_and_the_next_runs_go_on(
    capsys, monkeypatch
) -> None:
    monkeypatch.setattr(evaluate_command, "make_env", lambda backend, world, noise: StoppingEnv())
    status, report = evaluate(capsys, "--random", "3", "--size", "3:7")
    assert status == 1 and report["instances"] == 3 and report["solved"] == 2
    assert "RobotTile perceived (1, 0)" in report["failures"][0]["reason"]


def test_a_learning_run_the_robot_stops_ends_in_one_line_with_exit_status_1(
    capsys, monkeypatch, tmp_path: Path
) -> None:
    monkeypatch.setattr(learn_command, "make_env", lambda backend, world, noise: StoppingEnv())
    status = main(["learn", "two_rooms", "--out", str(tmp_path / "run")])
    error = capsys.readouterr().err.rsplit("\r", 1)[-1]  # after the progress bar
    assert status == 1 and error.count("\n") == 1
    assert error.startswith("deictic: error: the robot stopped: after F: RobotTile perceived")
    assert not (tmp_path / "run").exists()


@pytest.mark.parametrize(
    ("argv", "key"),
    [
        (("evaluate", "two_rooms", "--policy", "reference", "--random", "1"), "evaluate two_rooms"),
        (
            ("learn", "two_rooms", "--algo", "memory", "--out", "{tmp}"),
            "learn two_rooms default memory",
        ),
    ],
)
def test_the_sensor_noise_is_on_unless_turned_off_and_seeded_as_in_reproduce(
    monkeypatch, tmp_path: Path, argv: tuple[str, ...], key: str
) -> None:
    generators: list[np.random.Generator | None] = []

    def symbolic(backend: str, world: str, noise: np.random.Generator | None) -> SymbolicEnv:
        generators.append(noise)
        return SymbolicEnv()

    command = evaluate_command if argv[0] == "evaluate" else learn_command
    monkeypatch.setattr(command, "make_env", symbolic)
    for run, noise in enumerate(("on", "off")):
        out = str(tmp_path / f"run{run}")
        assert (
            main([*(arg.replace("{tmp}", out) for arg in argv), "--seed", "3", "--noise", noise])
            == 0
        )
    same = np.random.default_rng(job_seed(3, key))
    assert generators[0].integers(2**32) == same.integers(2**32) and generators[1] is None
