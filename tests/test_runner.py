"""deictic.runner: jobs on one core, a process pool or Ray give the same results in order."""

from __future__ import annotations

import importlib.util
import os

import pytest

from deictic.jobs import learn_job
from deictic.runner import Job, run_jobs, start_order
from learner.errors import UsageError

#: Small symbolic learning jobs: (world, variant, algorithm).
SMALL = (
    ("two_rooms", "default", "memory"),
    ("hanoi", "default", "reversing"),
    ("inspect", "default", "memory"),
)
TIMINGS = {"wall_seconds", "job_wall_seconds", "wall_per_action"}


def learning_jobs() -> list[Job]:
    return [Job(learn_job, spec, " ".join(spec)) for spec in SMALL]


def untimed(runs: list) -> list:
    return [
        ({k: v for k, v in run.stats().items() if k not in TIMINGS}, run.result.policy.to_json())
        for run in runs
    ]


def fails(value: int) -> int:
    if value == 2:
        raise UsageError("job 2 fails")
    return value * 10


def test_two_workers_give_the_same_results_as_one_in_job_order() -> None:
    one = untimed(run_jobs(learning_jobs(), workers=1))
    two = untimed(run_jobs(learning_jobs(), workers=2))
    assert one == two
    assert [stats["world"] for stats, _ in two] == ["two_rooms", "hanoi", "inspect"]


def test_the_costliest_jobs_start_first_and_results_keep_the_jobs_order() -> None:
    jobs = [Job(fails, (value,), cost=cost) for value, cost in ((1, 1.0), (3, 5.0), (4, 3.0))]
    assert start_order([*jobs, Job(fails, (5,))]) == [1, 2, 0, 3]
    assert run_jobs(jobs, workers=2) == [10, 30, 40]


def test_a_job_exception_reaches_the_caller_from_a_pool_worker() -> None:
    with pytest.raises(UsageError, match="job 2 fails"):
        run_jobs([Job(fails, (value,)) for value in range(4)], workers=2)


def test_an_unknown_engine_or_no_workers_is_a_usage_error_naming_the_choices() -> None:
    with pytest.raises(UsageError, match="'spark' is unknown; valid: process, ray"):
        run_jobs([], engine="spark")
    with pytest.raises(UsageError, match="--workers 0"):
        run_jobs([], workers=0)


ray_missing = importlib.util.find_spec("ray") is None and os.environ.get("CI") != "true"


@pytest.mark.skipif(ray_missing, reason="Ray is not installed (pip install '.[ray]'); CI has it")
def test_a_local_ray_gives_the_same_results_as_one_process() -> None:
    import ray

    try:
        on_ray = untimed(run_jobs(learning_jobs(), engine="ray"))
    finally:
        ray.shutdown()
    assert on_ray == untimed(run_jobs(learning_jobs(), workers=1))
