"""deictic/__init__.py: one OpenBLAS thread per process unless the user set another count."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from deictic.runner import Job, run_jobs

ROOT = Path(__file__).resolve().parent.parent
REPORT = "import os, sys; print(os.environ['OPENBLAS_NUM_THREADS'], 'numpy' in sys.modules)"
SET_BY_US = ("OPENBLAS_NUM_THREADS", "MUJOCO_GL", "DISPLAY", "WAYLAND_DISPLAY")


def _fresh(package: str, report: str = REPORT, **environment: str) -> str:
    env = {k: v for k, v in os.environ.items() if k not in SET_BY_US}
    env.update(environment)
    command = [sys.executable, "-c", f"import {package}; {report}"]
    return subprocess.run(command, cwd=ROOT, env=env, capture_output=True, text=True).stdout


def test_importing_the_app_or_the_benchmarks_sets_one_blas_thread_before_numpy_is_loaded():
    assert _fresh("deictic") == "1 False\n"
    assert _fresh("benchmarks") == "1 False\n"


def test_a_thread_count_the_user_set_is_kept():
    assert _fresh("deictic", OPENBLAS_NUM_THREADS="2") == "2 False\n"


def test_the_pool_workers_inherit_the_setting():
    jobs = [Job(os.getenv, ("OPENBLAS_NUM_THREADS",), f"job {i}") for i in range(2)]
    assert run_jobs(jobs, workers=2) == [os.environ["OPENBLAS_NUM_THREADS"]] * 2


GL_REPORT = "import os; print(os.environ.get('MUJOCO_GL'))"


def test_a_machine_without_a_display_renders_through_egl_unless_the_user_chose():
    assert _fresh("deictic", GL_REPORT) == "egl\n"
    assert _fresh("deictic", GL_REPORT, MUJOCO_GL="osmesa") == "osmesa\n"
    assert _fresh("deictic", GL_REPORT, DISPLAY=":0") == "None\n"
