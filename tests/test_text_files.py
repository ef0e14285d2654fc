"""Reading the user's files bounded, UTF-8 and JSON; creating files by the umask."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from learner import text_files
from learner.errors import UsageError
from learner.text_files import create_exclusive, parse_json, read_text


def test_a_utf8_file_is_read_as_text(tmp_path: Path) -> None:
    (tmp_path / "a.json").write_bytes('{"names": ["Zoë"]}'.encode())
    assert read_text(tmp_path / "a.json", "policy file", UsageError) == '{"names": ["Zoë"]}'


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda p: p.write_bytes(b"caf\xe9"), r"not UTF-8 text \(byte 0xe9 at offset 3\)"),
        (lambda p: p.mkdir(), "Is a directory"),
        (lambda p: None, "No such file or directory"),
        (lambda p: os.mkfifo(p), "not a regular file"),
    ],
)
def test_an_unreadable_file_is_one_error_naming_it(make, message: str, tmp_path: Path) -> None:
    path = tmp_path / "input"
    make(path)
    with pytest.raises(UsageError, match=rf"cannot read instances file '{path}': {message}"):
        read_text(path, "instances file", UsageError)


def test_a_file_larger_than_the_limit_is_refused(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setattr(text_files, "MAX_INPUT_BYTES", 10)
    (tmp_path / "big").write_text("x" * 11)
    with pytest.raises(UsageError, match="larger than 10 bytes"):
        read_text(tmp_path / "big", "policy file", UsageError)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ('{"a": ', r"f.json is not JSON: Expecting value \(line 1\)"),
        ("[" * 100_000, "nested too deeply"),
        ("9" * 5000, "not usable JSON: Exceeds the limit"),
    ],
)
def test_text_that_is_not_usable_json_is_one_error(text: str, message: str) -> None:
    with pytest.raises(UsageError, match=message):
        parse_json(text, "f.json", UsageError)


def test_new_files_are_hidden_keep_their_suffix_and_follow_the_umask(tmp_path: Path) -> None:
    previous = os.umask(0o022)
    try:
        handle, path = create_exclusive(tmp_path, "run.mp4")
        os.close(handle)
    finally:
        os.umask(previous)
    assert path.name.startswith(".run.mp4.") and path.name.endswith(".tmp.mp4")
    assert path.stat().st_mode & 0o777 == 0o644
