"""Every command that README.md and docs/*.md show in a code block runs as written.

The commands are extracted from the fenced code blocks, in document order, and run
from a fresh folder (for their relative paths) with the repository's code:

* ``deictic ...`` commands run through :func:`deictic.cli.main` and must exit 0,
  with ``--random N`` cut to at most 20 instances. The ones that take minutes
  (:data:`PARSE_ONLY`: the MuJoCo backend, rendering, the skill benchmark, the
  baselines beyond a few seconds) are parsed and checked instead: every option
  exists and every value is valid, as :func:`deictic.cli.main` checks them before any
  work.
* ``python -m benchmarks.X`` (wherever the docs mention one) must start from the
  repository root without ``PYTHONPATH``: ``--help`` runs in a subprocess.
* ``bash scripts/X`` must exist and pass ``bash -n``: ``scripts/test`` runs this
  very suite and ``scripts/main`` installs the project and runs for minutes.

A command of another kind fails the test, so a new one gets a rule here.
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from deictic.cli import build_parser, main
from deictic.inputs import check_arguments

ROOT = Path(__file__).resolve().parent.parent
DOCUMENTS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
FENCE = re.compile(r"^```(?:bash|sh)\n(.*?)^```", re.M | re.S)
"""Shell code blocks; other blocks (diagrams, JSON) are not commands."""
#: Commands that take minutes, checked by the parser only: (pattern, reason).
PARSE_ONLY = (
    (r"--backend mujoco", "learns on physics (minutes)"),
    (r"^deictic render ", "renders with MuJoCo (tens of seconds)"),
    (r"^deictic bench ", "benchmarks every skill (minutes)"),
    (r"^deictic reproduce", "learns every world (a minute)"),
    (r"--algo rmax --max-actions 2000000", "R-max on name_tags (minutes)"),
    (r"^deictic baseline blocks", "Q-learning on 3,486 block starts (seconds to minutes)"),
)
#: Files the commands read, created in the fresh folder first.
INPUT_FILES = {
    "my_orders.jsonl": '{"names": ["Dan", "Ann", "Bob"]}\n{"names": ["Bob", "Ann"]}\n',
    "rooms.json": '{"orientation": "east-west", "rooms": [[3, 3], [3, 3]], "doorway": 1, '
    '"charger": [5, 2], "start": [0, 0], "heading": "E"}\n',
}


def documented_commands() -> list[tuple[str, str]]:
    """``(document name, command line)`` of every code-block line, comments and leading
    environment assignments (``MUJOCO_GL=egl``, the default anyway) dropped."""
    commands = []
    for document in DOCUMENTS:
        for block in FENCE.findall(document.read_text()):
            for line in block.splitlines():
                words = shlex.split(line, comments=True)
                while words and re.fullmatch(r"[A-Z_]+=\S*", words[0]):
                    words = words[1:]
                if words:
                    commands.append((document.name, shlex.join(words)))
    return commands


def benchmark_modules() -> list[str]:
    """Every ``python -m benchmarks.X`` module the documents mention."""
    text = "\n".join(document.read_text() for document in DOCUMENTS)
    return sorted(set(re.findall(r"python -m (benchmarks\.[a-z_]+)", text)))


def shrunk(words: list[str]) -> list[str]:
    """The command with ``--random N`` cut to at most 20 instances."""
    words = list(words)
    for position, word in enumerate(words[:-1]):
        if word == "--random":
            words[position + 1] = str(min(int(words[position + 1]), 20))
    return words


def test_the_documents_show_commands_of_every_kind() -> None:
    kinds = {command.split()[0] for _, command in documented_commands()}
    assert kinds == {"deictic", "bash", "python"}
    assert "benchmarks.seed_tables" in benchmark_modules()


@pytest.mark.parametrize("document", [d.name for d in DOCUMENTS if FENCE.search(d.read_text())])
def test_every_deictic_command_of_a_document_runs_as_written(
    document: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    for name, text in INPUT_FILES.items():
        (tmp_path / name).write_text(text)
    for source, command in documented_commands():
        if source != document:
            continue
        words = shlex.split(command.replace("DIR", str(tmp_path / "DIR")))
        if words[0] == "bash":
            script = ROOT / words[1]
            assert subprocess.run(["bash", "-n", str(script)], check=False).returncode == 0
            continue
        if words[0] == "python":
            assert words[1] == "-m" and words[2] in benchmark_modules(), command
            continue
        assert words[0] == "deictic", f"{document}: no rule for {command!r}"
        if any(re.search(pattern, command) for pattern, _ in PARSE_ONLY):
            check_arguments(build_parser().parse_args(words[1:]))
            continue
        assert main(shrunk(words[1:])) == 0, f"{document}: {command}"


@pytest.mark.parametrize("module", benchmark_modules())
def test_every_documented_benchmark_starts_from_the_root_without_pythonpath(module: str) -> None:
    environment = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    run = subprocess.run(
        [sys.executable, "-m", module, "--help"],
        cwd=ROOT,
        env=environment,
        capture_output=True,
        text=True,
        check=False,
    )
    assert run.returncode == 0 and "usage" in run.stdout.lower(), run.stderr[-500:]
