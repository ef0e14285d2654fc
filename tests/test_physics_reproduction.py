"""deictic.physics_reproduction: backends side by side, the verdict, the report and its errors."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from deictic import physics_reproduction
from deictic.cli import main
from deictic.jobs import LearnedRun, evaluate_job, learn_job
from deictic.physics_reproduction import (
    Settings,
    evaluate_on_physics,
    film_job,
    format_report,
    held_out_sample,
    learning_row,
    succeeded,
    untimed,
)
from deictic.runner import start_order
from scenes.inspect_layout import MAX_BOXES
from tests.conftest import staged_but_inspect
from worlds.box_inspection import Inspect
from worlds.two_rooms import TwoRooms


@pytest.fixture(scope="module")
def symbolic_run() -> LearnedRun:
    return learn_job("two_rooms", "default", "memory")


def test_two_equal_runs_agree_and_a_different_count_or_a_stopped_run_does_not(
    symbolic_run: LearnedRun,
) -> None:
    assert learning_row(symbolic_run, symbolic_run)["agree"]
    more = dataclasses.replace(symbolic_run.result, episodes=symbolic_run.result.episodes + 1)
    row = learning_row(symbolic_run, dataclasses.replace(symbolic_run, result=more))
    assert row["same_policy"] and not row["agree"]
    stopped = LearnedRun(None, "mujoco", 1.0, 1.0, "after F: LED perceived 'red'")
    assert not learning_row(symbolic_run, stopped)["agree"]


def test_the_report_shows_both_backends_and_the_verdict_needs_every_instance_solved(
    symbolic_run: LearnedRun,
) -> None:
    row = learning_row(symbolic_run, symbolic_run)
    evaluation = {
        "world": "two_rooms",
        "variant": "default",
        "policy": "learned on physics (memory)",
        "instances": 4,
        "solved": 4,
        "mean_actions": 7.0,
        "physical_actions": 28,
        "sim_seconds": 30.0,
        "job_wall_seconds": 9.0,
        "wall_per_action": 0.3,
    }
    document = {"learning": [row], "evaluation": [evaluation], "films": [], "noise": True}
    document["wall_seconds"] = 12.0
    document["reference_step_us"] = 95.0
    text = format_report(document)
    assert "| two_rooms | default | memory | 237 | 237 | 12 | 12 |" in text
    assert "| 4/4 |" in text and "Sensor noise on" in text
    assert "raw mj_step of two_rooms' scene 95 us" in text
    assert succeeded(document)
    assert not succeeded({**document, "evaluation": [{**evaluation, "solved": 3}]})
    assert "reference_step_us" not in untimed(document)
    assert untimed(document)["evaluation"][0].keys() == evaluation.keys() - {
        "job_wall_seconds",
        "wall_per_action",
    }


def test_a_policy_both_learners_found_runs_once_and_its_row_names_both(
    monkeypatch: pytest.MonkeyPatch, symbolic_run: LearnedRun
) -> None:
    keys = []

    def on_the_model(policy, chunk, backend, noise, seed, key):
        keys.append(key)
        return evaluate_job(policy, chunk, "symbolic", noise, seed, key)

    monkeypatch.setattr(physics_reproduction, "evaluate_job", on_the_model)
    policy = symbolic_run.result.policy
    other = policy.with_entry(0, 99, "F")  # a descriptor the runs never meet
    settings = Settings(("two_rooms",), instances=6, noise=False)
    rows = evaluate_on_physics(
        settings,
        [
            (policy, "memory"),
            (other, "basic"),
            (policy.with_source("learned (reversing)"), "reversing"),
        ],
    )
    assert [row["policy"] for row in rows] == [
        "learned on physics (memory, reversing)",
        "learned on physics (basic)",
    ]
    assert keys == [
        f"two_rooms default {algo} {start}" for algo in ("memory", "basic") for start in (0, 4)
    ]
    assert [row["instances"] for row in rows] == [6, 6]


def test_the_held_out_sample_is_drawn_by_the_seed_without_repeats() -> None:
    def documents(seed: int) -> list[str]:
        return [repr(i.to_json()) for i in held_out_sample(TwoRooms, "default", 6, seed)]

    first = documents(0)
    assert first == documents(0) and len(set(first)) == 6
    assert first != documents(1)


def test_the_held_out_sample_takes_only_instances_the_scene_can_hold() -> None:
    sample = held_out_sample(Inspect, "default", 200, 0)  # belts of 1 to 33 boxes
    assert 0 < len(sample) < 200 and max(instance.size() for instance in sample) == MAX_BOXES


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--noise", "maybe"], "--noise 'maybe' is unknown; valid: on, off"),
        (
            ["--worlds", "inspect"],
            f"--worlds 'inspect' has no MuJoCo scene; valid: {staged_but_inspect()}",
        ),
        (["--engine", "spark"], "--engine 'spark' is unknown; valid: process, ray"),
        (["--instances", "0"], "--instances 0 must be a positive number"),
    ],
)
@pytest.mark.usefixtures("inspect_unstaged")
def test_bad_physics_arguments_are_one_line_errors(argv, message, capsys) -> None:
    assert main(["reproduce", "--backend", "mujoco", *argv]) == 2
    assert capsys.readouterr().err == f"deictic: error: {message}\n"


class _FakeRun:
    solved = True


def test_a_film_is_written_beside_its_place_and_renamed_only_when_complete(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, symbolic_run: LearnedRun
) -> None:
    out = tmp_path / "two_rooms.mp4"
    out.write_bytes(b"earlier film")
    written = []

    def fake_film(policy, instance, path, size, noise, shadows):
        assert not shadows and path != out and path.parent == tmp_path
        assert out.read_bytes() == b"earlier film"
        path.write_bytes(b"new film")
        written.append(path)
        return _FakeRun(), 3

    monkeypatch.setattr(physics_reproduction, "film", fake_film)
    instance = held_out_sample(TwoRooms, "default", 1, 0)[0]
    policy = symbolic_run.result.policy
    row = film_job(policy, instance, out, noise=False, seed=0)
    assert row == {"world": "two_rooms", "file": str(out), "frames": 3, "solved": True}
    assert out.read_bytes() == b"new film"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["two_rooms.mp4"]

    def failing_film(policy, instance, path, size, noise, shadows):
        path.write_bytes(b"half a film")
        raise RuntimeError("the robot stopped")

    monkeypatch.setattr(physics_reproduction, "film", failing_film)
    with pytest.raises(RuntimeError, match="stopped"):
        film_job(policy, instance, out, noise=False, seed=0)
    assert out.read_bytes() == b"new film"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["two_rooms.mp4"]


def test_films_start_longest_first_by_their_worlds_held_out_simulated_time(
    monkeypatch: pytest.MonkeyPatch, symbolic_run: LearnedRun, tmp_path: Path
) -> None:
    started = []

    def record(settings, jobs, what):  # the jobs as the runner would start them
        started.extend(jobs[index].label for index in start_order(jobs))
        return [None] * len(jobs)

    monkeypatch.setattr(physics_reproduction, "_run", record)
    green_box = learn_job("green_box", "default", "memory").result.policy
    policies = [(symbolic_run.result.policy, "memory"), (green_box, "memory")]
    evaluation = [
        {"world": "two_rooms", "variant": "default", "sim_seconds": 30.0},
        {"world": "green_box", "variant": "default", "sim_seconds": 90.0},
    ]
    settings = Settings(("two_rooms", "green_box"), noise=False, out=tmp_path)
    physics_reproduction.film_runs(settings, policies, evaluation)
    assert started == ["film green_box", "film two_rooms"]
