"""Output sets: checked before any work, written all or nothing, umask honoured."""

from __future__ import annotations

import os
import signal
from pathlib import Path

import pytest

from deictic import interrupts, outputs
from deictic.outputs import OutputSet, json_text
from learner.errors import UsageError

NAMES = ("policy.json", "stats.json")


def listing(folder: Path) -> dict[str, str]:
    return {p.name: p.read_text() for p in sorted(folder.iterdir())}


def test_a_committed_set_holds_every_file_and_no_temporary_one(tmp_path: Path) -> None:
    with OutputSet(tmp_path / "runs" / "a", NAMES) as written:
        written.write_json("policy.json", {"world": "name_tags"})
        written.write_text("stats.json", "{}\n")
        written.commit()
    assert listing(tmp_path / "runs" / "a") == {
        "policy.json": '{\n  "world": "name_tags"\n}\n',
        "stats.json": "{}\n",
    }
    assert [p.name for p in (tmp_path / "runs").iterdir()] == ["a"]
    assert written.state() == f"{tmp_path / 'runs' / 'a'} complete"


def test_files_get_the_permissions_the_umask_gives(tmp_path: Path) -> None:
    previous = os.umask(0o027)
    try:
        with OutputSet(tmp_path, ["a.txt"]) as written:
            written.write_text("a.txt", "x")
            written.commit()
    finally:
        os.umask(previous)
    assert (tmp_path / "a.txt").stat().st_mode & 0o777 == 0o640


def test_a_run_that_fails_before_commit_leaves_the_folder_as_it_was(tmp_path: Path) -> None:
    (tmp_path / "stats.json").write_text("earlier\n")
    with pytest.raises(RuntimeError), OutputSet(tmp_path, NAMES, force=True) as written:
        written.write_text("policy.json", "new\n")
        raise RuntimeError("the learner failed")
    assert listing(tmp_path) == {"stats.json": "earlier\n"}
    assert written.state() == f"{tmp_path} unchanged"


def test_a_previous_run_is_refused_without_force_and_replaced_with_it(tmp_path: Path) -> None:
    (tmp_path / "stats.json").write_text("earlier\n")
    with pytest.raises(UsageError, match=r"holds a previous run \(stats.json\); pass --force"):
        OutputSet(tmp_path, NAMES)
    with OutputSet(tmp_path, NAMES, force=True) as written:
        for name in NAMES:
            written.write_text(name, f"new {name}\n")
        written.commit()
    assert listing(tmp_path) == {name: f"new {name}\n" for name in NAMES}


def test_a_rename_that_fails_puts_the_earlier_files_back(tmp_path: Path, monkeypatch) -> None:
    for name in NAMES:
        (tmp_path / name).write_text(f"earlier {name}\n")
    real = os.replace

    def failing(source, target) -> None:
        staged = ".stats.json." in Path(source).name and ".old." not in Path(source).name
        if Path(target).name == "stats.json" and staged:
            raise OSError(28, "No space left on device")
        real(source, target)

    with OutputSet(tmp_path, NAMES, force=True) as written:
        for name in NAMES:
            written.write_text(name, "new\n")
        monkeypatch.setattr(outputs.os, "replace", failing)
        with pytest.raises(UsageError, match="No space left on device"):
            written.commit()
        monkeypatch.setattr(outputs.os, "replace", real)
    assert listing(tmp_path) == {name: f"earlier {name}\n" for name in NAMES}


def test_a_signal_during_commit_arrives_after_every_file_is_in_place(
    tmp_path: Path, monkeypatch
) -> None:
    real = os.replace

    def signalling(source, target) -> None:
        os.kill(os.getpid(), signal.SIGTERM)
        real(source, target)

    with interrupts.installed(), OutputSet(tmp_path / "out", NAMES) as written:
        for name in NAMES:
            written.write_text(name, "new\n")
        monkeypatch.setattr(outputs.os, "replace", signalling)
        with pytest.raises(interrupts.Interrupted):
            written.commit()
    assert listing(tmp_path / "out") == {name: "new\n" for name in NAMES}
    assert written.committed


@pytest.mark.parametrize(
    ("path", "message"),
    [
        ("", "--out '' is empty"),
        ("a_file/run", "a_file' is not a directory"),
        ("n" * 256, "file name too long"),
        ("/proc/deictic", "cannot write --out '/proc/deictic'"),
    ],
)
def test_an_unwritable_folder_is_refused_before_any_work(
    path: str, message: str, tmp_path: Path, monkeypatch
) -> None:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "a_file").write_text("x")
    with pytest.raises(UsageError, match=message):
        OutputSet(path, NAMES)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file"]


def test_a_single_file_set_checks_its_folder_and_names_the_file(tmp_path: Path) -> None:
    (tmp_path / "run.mp4").write_bytes(b"earlier")
    with pytest.raises(UsageError, match=r"--out '.*run.mp4' holds a previous run \(run.mp4\)"):
        OutputSet.single_file(tmp_path / "run.mp4")
    written = OutputSet.single_file(tmp_path / "new" / "run.mp4")
    assert written.temporary("run.mp4").name.endswith(".tmp.mp4")
    written.discard()
    assert not (tmp_path / "new").exists()


def test_json_text_refuses_nan_which_is_not_json() -> None:
    with pytest.raises(ValueError, match="Out of range float values are not JSON compliant"):
        json_text({"metric_minutes": float("nan")})
