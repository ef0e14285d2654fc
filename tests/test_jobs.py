"""deictic.jobs: learning and evaluation jobs, merged reports equal one evaluation."""

from __future__ import annotations

import numpy as np

from deictic.jobs import evaluate_job, learn_job, merge_reports
from deictic.runner import Job, run_jobs
from learner.evaluate import evaluate
from learner.reference import reference_policy
from worlds.hanoi import Hanoi
from worlds.two_rooms import TwoRooms


def test_merged_chunk_reports_equal_one_evaluation_of_every_instance() -> None:
    rng = np.random.default_rng(3)
    instances = [Hanoi.random(rng, int(rng.integers(2, 6))) for _ in range(9)]
    policy = reference_policy(instances[0])
    chunks = [evaluate_job(policy, instances[i : i + 4]) for i in range(0, 9, 4)]
    merged = merge_reports([report for chunk in chunks for report in chunk.reports])
    assert merged == evaluate(policy, instances)
    assert sum(chunk.physical_actions for chunk in chunks) > 0


def test_a_learning_job_reports_its_backend_and_times() -> None:
    run = learn_job("two_rooms", "default", "memory")
    stats = run.stats()
    assert (stats["backend"], stats["physical_actions"], stats["episodes"]) == ("symbolic", 237, 12)
    assert stats["sim_seconds"] == 0.0 and stats["wall_per_action"] > 0.0


def test_noisy_physics_chunks_are_bit_identical_in_a_pool_and_in_process() -> None:
    rooms = TwoRooms.random(np.random.default_rng(5), 3)
    starts = [start for start in rooms.starts() if not rooms.is_goal(start.start())][:2]
    policy = reference_policy(starts[0])
    jobs = [
        Job(evaluate_job, (policy, [start], "mujoco", True, 7, f"c{i}"))
        for i, start in enumerate(starts)
    ]
    inline = run_jobs(jobs, workers=1)
    pooled = run_jobs(jobs, workers=2)
    assert [(c.reports, c.sim_seconds) for c in inline] == [
        (c.reports, c.sim_seconds) for c in pooled
    ]
    assert all(report.solved for chunk in inline for report in chunk.reports)
