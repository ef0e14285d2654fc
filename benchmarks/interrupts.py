"""Kill ``learn``, ``baseline``, ``evaluate`` and ``render`` at random moments.

Usage: ``python -m benchmarks.interrupts [--kills-per-command N] [--seed S] [--out FILE]``.

Each command first runs once uninterrupted (its duration ``T``, and proof that it
completes). Then each trial prepares the output folder (every other trial holds a
previous run, replaced with ``--force``; the others have no folder yet), starts the
command as ``python -m deictic.cli ...`` from the repository root, sends SIGINT or
SIGTERM (alternately) after a delay drawn uniformly in ``[0, 1.2 T]`` and waits. A
trial is *unchanged* when the folder is byte for byte as before, *complete* when it
holds every output file of this run (JSON files parse) and nothing of the previous
run, and *broken* otherwise (a mix, a missing file, a temporary file left). It also
checks the exit status (130 or 143 with one ``deictic: interrupted; ...`` line, or
0 if the command finished first) and that no traceback was printed; a signal that
comes during the interpreter's start-up, before the CLI has set its handlers, takes
its default action (the table says so). ``evaluate``
writes no files: its trials check the status, the message and that ``--json``
output is either absent or complete.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
#: ``name -> (argv with OUT for the output folder, the files written into OUT)``.
COMMANDS: dict[str, tuple[list[str], tuple[str, ...]]] = {
    "learn": (
        ["learn", "blocks", "--algo", "memory", "--out", "OUT", "--force"],
        ("policy.json", "policy.md", "stats.json"),
    ),
    "baseline": (
        ["baseline", "two_rooms", "--algo", "qlearning", "--out", "OUT", "--force"],
        ("stats.json", "baseline_summary.json"),
    ),
    "evaluate": (
        [
            *("evaluate", "blocks", "--policy", "reference"),
            *("--random", "300", "--size", "2:30", "--json"),
        ],
        (),
    ),
    "render": (
        [
            *("render", "robot", "--out", "OUT/robot.png"),
            *("--width", "160", "--height", "120", "--force"),
        ],
        ("robot.png",),
    ),
}
SIGNALS = (signal.SIGINT, signal.SIGTERM)


def snapshot(folder: Path) -> dict[str, bytes] | None:
    """The files of ``folder`` (hidden ones included) and their bytes, or ``None``."""
    if not folder.exists():
        return None
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def launch(argv: list[str], out: Path) -> subprocess.Popen[str]:
    """Start ``python -m deictic.cli`` with ``OUT`` replaced by ``out``."""
    words = [w.replace("OUT", str(out)) for w in argv]
    environment = {**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
    return subprocess.Popen(
        [sys.executable, "-m", "deictic.cli", *words],
        cwd=ROOT,
        env=environment,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def judge(
    names: tuple[str, ...], before: dict[str, bytes] | None, after: dict[str, bytes] | None
) -> str:
    """``"unchanged"``, ``"complete"`` or ``"broken: why"`` for one output folder."""
    if after == before:
        return "unchanged"
    if after is None or set(after) != set(names):
        return f"broken: files {sorted(after or {})}"
    for name, data in after.items():
        if before is not None and before.get(name) == data:
            return f"broken: {name} of the previous run beside new files"
        if name.endswith(".json"):
            try:
                json.loads(data)
            except ValueError:
                return f"broken: {name} is not JSON"
    return "complete"


def trial(name: str, delay: float, signum: int, previous: bool, work: Path) -> dict[str, str]:
    """Run one command, kill it after ``delay`` seconds, and judge what it left."""
    argv, names = COMMANDS[name]
    out = work / "out"
    shutil.rmtree(out, ignore_errors=True)
    if previous and names:
        out.mkdir()
        for file in names:
            (out / file).write_text(f"previous run's {file}\n")
    before = snapshot(out)
    process = launch(argv, out)
    time.sleep(delay)
    process.send_signal(signum)
    stdout, stderr = process.communicate()
    lines = stderr.strip().splitlines()
    status = process.returncode
    if status == 0:
        exit_ok = True
    else:
        exit_ok = status == 128 + signum and bool(lines) and lines[-1].startswith("deictic: in")
    if "Traceback" in stderr:
        exit_ok = False
    if names:
        folder = judge(names, before, snapshot(out))
    else:
        complete = status == 0 and json.loads(stdout)["instances"] == 300
        folder = "complete" if complete else ("unchanged" if not stdout else "broken: stdout")
    if status == -signum and not stderr:
        exit_ok, shown = False, f"killed at {delay:.2f} s, before the CLI's handlers"
    else:
        shown = "ok" if exit_ok else f"bad ({status}: {lines[-1:] if lines else ''})"
    return {
        "command": name,
        "signal": signal.Signals(signum).name,
        "delay": f"{delay:.3f}",
        "exit": shown,
        "folder": folder,
        "finished_first": str(status == 0),
    }


def main() -> None:
    """Run the trials and print the counts as a markdown table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--kills-per-command", type=int, default=12)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, help="also write the table to this file")
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        work = Path(scratch)
        for name, (argv, _) in COMMANDS.items():
            shutil.rmtree(work / "out", ignore_errors=True)
            began = time.perf_counter()
            full = launch(argv, work / "out")
            full.communicate()
            duration = time.perf_counter() - began
            assert full.returncode == 0, f"{name} did not complete uninterrupted"
            for index in range(args.kills_per_command):
                delay = float(rng.uniform(0.0, 1.2 * duration))
                signum = SIGNALS[index % 2]
                rows.append(trial(name, delay, signum, index % 4 < 2, work))
                print(rows[-1], file=sys.stderr)
    counts = Counter(
        (r["command"], r["signal"], r["folder"], r["exit"].split(" at ")[0]) for r in rows
    )
    lines = [
        f"{len(rows)} kills ({args.kills_per_command} per command, seed {args.seed}).",
        "",
        "| command | signal | output folder | exit status and message | trials |",
        "| --- | --- | --- | --- | --- |",
    ]
    for (command, signum, folder, exit_ok), count in sorted(counts.items()):
        lines.append(f"| {command} | {signum} | {folder} | {exit_ok} | {count} |")
    finished = sum(r["finished_first"] == "True" for r in rows)
    broken = sum(r["folder"].startswith("broken") for r in rows)
    bad = [r for r in rows if r["exit"] != "ok"]
    lines += [
        "",
        f"finished before the signal: {finished}; broken folders: {broken}; "
        f"other exits: {len(bad)}",
        *(f"- {r['command']} {r['signal']}: {r['exit']}" for r in bad),
    ]
    table = "\n".join(lines) + "\n"
    print(table, end="")
    if args.out is not None:
        args.out.write_text(table)


if __name__ == "__main__":
    main()
