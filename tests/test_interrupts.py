"""SIGINT and SIGTERM: one line, exit 130/143, outputs as they were."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from deictic import interrupts

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize(("signum", "status"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_inside_the_block_raises_interrupted_with_the_shells_status(
    signum: int, status: int
) -> None:
    with pytest.raises(interrupts.Interrupted) as caught, interrupts.installed():
        os.kill(os.getpid(), signum)
        time.sleep(1)
    assert caught.value.exit_status == status


def test_the_previous_handlers_come_back_after_the_block() -> None:
    before = signal.getsignal(signal.SIGTERM)
    with interrupts.installed():
        assert signal.getsignal(signal.SIGTERM) is not before
    assert signal.getsignal(signal.SIGTERM) is before


def test_a_deferred_signal_arrives_when_the_block_ends() -> None:
    done = []
    with pytest.raises(interrupts.Interrupted), interrupts.installed():
        with interrupts.deferred():
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)
            done.append("renamed")
        done.append("after")
    assert done == ["renamed"]


def test_an_error_raised_while_cleaning_up_after_a_signal_is_traced_to_it() -> None:
    try:
        try:
            raise interrupts.Interrupted(signal.SIGTERM)
        except interrupts.Interrupted:
            raise BrokenPipeError(32, "Broken pipe") from None
    except BrokenPipeError as error:
        assert interrupts.interruption(error) is error.__context__
    assert interrupts.interruption(BrokenPipeError(32, "Broken pipe")) is None


def test_a_killed_learn_says_so_in_one_line_and_leaves_no_output(tmp_path: Path) -> None:
    out = tmp_path / "run"
    process = subprocess.Popen(
        [sys.executable, "-m", "deictic.cli", "learn", "blocks", "--out", str(out)],
        cwd=ROOT,
        stderr=subprocess.PIPE,
        text=True,
    )
    first = process.stderr.read(1)  # the progress bar: learning has begun
    time.sleep(0.3)
    process.send_signal(signal.SIGTERM)
    _, err = process.communicate(timeout=60)
    err = first + err
    assert process.returncode == 143, err
    assert err.rstrip().endswith(f"deictic: interrupted; {out} unchanged")
    assert "Traceback" not in err and list(tmp_path.iterdir()) == []
