"""Running independent jobs on one core, a process pool, or a Ray cluster.

A :class:`Job` is a call of a module-level function with picklable arguments (learn
world W with algorithm A on backend B; evaluate a policy on a chunk of instances). Jobs
share nothing, so :func:`run_jobs` may run them in any order and on any machine; the
results come back in the jobs' order, so a run's output does not depend on ``workers``
or on the engine. A tqdm bar on stderr counts finished jobs either way.

Engines:

* ``process`` (default): ``workers == 1`` runs the jobs one after the other in this
  process; more workers run them on a :class:`concurrent.futures.ProcessPoolExecutor`
  whose workers are started fresh (``spawn``: no MuJoCo or EGL state is inherited).
* ``ray``: every job is a Ray task (one CPU each) on the cluster at ``address``
  (``ray.init(address=...)``), or on a local Ray started for the run when ``address``
  is ``None``. Ray is the optional extra ``pip install .[ray]``.
"""

from __future__ import annotations

import multiprocessing
import os
import sys
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from typing import Any

from tqdm import tqdm

from learner.errors import UsageError

ENGINES = ("process", "ray")
"""Engine names, the default first."""


@dataclass(frozen=True)
class Job:
    """One independent unit of work.

    Attributes:
        function: A module-level function (picklable by reference).
        arguments: Its positional arguments (picklable).
        label: What the job does, for the progress bar and errors.
        cost: Its expected cost, any unit shared by the jobs of one run: on a pool or a
            cluster the costlier jobs start first, so that no long job starts last (the
            results and their order do not depend on it).
    """

    function: Callable[..., Any]
    arguments: tuple[Any, ...] = field(default_factory=tuple)
    label: str = ""
    cost: float = 0.0

    def __call__(self) -> Any:
        """Run the job here and return its result."""
        return self.function(*self.arguments)


def default_workers() -> int:
    """Return the default worker count: the machine's cores."""
    return os.cpu_count() or 1


def check_engine(engine: str, workers: int) -> None:
    """Validate an engine name and a worker count.

    Raises:
        UsageError: Naming the bad value and the valid choices.
    """
    if engine not in ENGINES:
        raise UsageError(f"--engine {engine!r} is unknown; valid: {', '.join(ENGINES)}")
    if workers < 1:
        raise UsageError(f"--workers {workers} must be a positive number of processes")


def run_jobs(
    jobs: Sequence[Job],
    workers: int | None = None,
    engine: str = "process",
    address: str | None = None,
    description: str = "jobs",
) -> list[Any]:
    """Run ``jobs`` and return their results in the jobs' order.

    Args:
        jobs: The jobs.
        workers: Processes of the ``process`` engine (default :func:`default_workers`);
            ignored by ``ray``, which schedules on every CPU of its cluster.
        engine: ``"process"`` or ``"ray"``.
        address: The Ray cluster's address (``ray`` only; ``None``: a local Ray).
        description: The progress bar's title.

    Returns:
        ``[job() for job in jobs]``, however they were spread.

    Raises:
        UsageError: For a bad engine or worker count, or ``ray`` when it is not installed.
        Exception: The first job's exception, as the job raised it.
    """
    workers = default_workers() if workers is None else workers
    check_engine(engine, workers)
    with tqdm(total=len(jobs), desc=description, file=sys.stderr, leave=False) as bar:
        if engine == "ray":
            return _run_on_ray(jobs, address, bar)
        if workers == 1 or len(jobs) <= 1:
            results = []
            for job in jobs:
                results.append(job())
                bar.update(1)
            return results
        return _run_on_pool(jobs, workers, bar)


def _run_on_pool(jobs: Sequence[Job], workers: int, bar: tqdm) -> list[Any]:
    results: list[Any] = [None] * len(jobs)
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(min(workers, len(jobs)), mp_context=context) as pool:
        futures = {
            pool.submit(jobs[index].function, *jobs[index].arguments): index
            for index in start_order(jobs)
        }
        for future in as_completed(futures):
            results[futures[future]] = future.result()
            bar.update(1)
    return results


def _run_on_ray(jobs: Sequence[Job], address: str | None, bar: tqdm) -> list[Any]:
    try:
        import ray
    except ImportError:
        raise UsageError(
            "--engine ray needs Ray: pip install '.[ray]'; valid without it: process"
        ) from None
    if not ray.is_initialized():
        ray.init(
            address=address,
            runtime_env={"env_vars": {"PYTHONPATH": os.pathsep.join(_import_path())}},
            include_dashboard=False,
            log_to_driver=False,
        )
    task = ray.remote(num_cpus=1)(_call)
    pending = {
        task.remote(jobs[index].function, jobs[index].arguments): index
        for index in start_order(jobs)
    }
    results: list[Any] = [None] * len(jobs)
    while pending:
        done, _ = ray.wait(list(pending), num_returns=1)
        for reference in done:
            results[pending.pop(reference)] = ray.get(reference)
            bar.update(1)
    return results


def start_order(jobs: Sequence[Job]) -> list[int]:
    """The jobs' indices, costliest first (equal costs in the jobs' order)."""
    return sorted(range(len(jobs)), key=lambda index: -jobs[index].cost)


def _call(function: Callable[..., Any], arguments: tuple[Any, ...]) -> Any:
    """Run one job inside a Ray worker."""
    return function(*arguments)


def _import_path() -> list[str]:
    """This process's import path with the working directory first: a local Ray's
    workers import the same project code as the driver."""
    return [os.getcwd(), *(entry for entry in sys.path if entry)]
