"""The user's text files: reading them bounded, UTF-8 and JSON; creating new ones.

Every way a file can be unreadable (missing, a directory, a device or a pipe that
never ends, too large, not UTF-8, JSON nested too deeply or with an integer too long)
becomes one :class:`~learner.errors.LearnerError` naming the file and the reason,
never a traceback or a read that does not return. New files are created with the
permissions the umask gives (``0666 & ~umask``), never ``0600``.
"""

from __future__ import annotations

import json
import os
import secrets
import stat
from pathlib import Path
from typing import Any

from learner.errors import LearnerError

#: The largest file read, bytes (16 MiB: far above any policy or test set here).
MAX_INPUT_BYTES = 16 * 1024 * 1024


def read_text(path: Path | str, what: str, error: type[LearnerError]) -> str:
    """Return the UTF-8 text of the regular file at ``path``.

    Args:
        path: The file.
        what: What the file is, for the message (``"policy file"``).
        error: The exception class to raise.

    Raises:
        error: If the file cannot be opened, is not a regular file, is larger than
            :data:`MAX_INPUT_BYTES` or is not UTF-8; the message names the path.
    """
    shown = repr(str(path))
    try:
        # Non-blocking, so that opening a FIFO returns at once (and is then refused).
        handle = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
        with os.fdopen(handle, "rb") as stream:
            if not stat.S_ISREG(os.fstat(stream.fileno()).st_mode):
                raise error(f"cannot read {what} {shown}: not a regular file")
            data = stream.read(MAX_INPUT_BYTES + 1)
    except OSError as failure:
        raise error(f"cannot read {what} {shown}: {failure.strerror or failure}") from None
    if len(data) > MAX_INPUT_BYTES:
        raise error(f"cannot read {what} {shown}: larger than {MAX_INPUT_BYTES:,} bytes")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as failure:
        raise error(
            f"cannot read {what} {shown}: not UTF-8 text (byte {data[failure.start]:#04x} "
            f"at offset {failure.start})"
        ) from None


def parse_json(text: str, where: str, error: type[LearnerError]) -> Any:
    """Return the JSON document in ``text``.

    Args:
        text: The JSON text.
        where: The place for the message (``"policy file 'p.json'"``, ``"f.jsonl:3"``).
        error: The exception class to raise.

    Raises:
        error: If ``text`` is not JSON, is nested too deeply or holds a number
            Python will not convert.
    """
    try:
        return json.loads(text)
    except json.JSONDecodeError as failure:
        raise error(f"{where} is not JSON: {failure.msg} (line {failure.lineno})") from None
    except RecursionError:
        raise error(f"{where} is not usable JSON: nested too deeply") from None
    except ValueError as failure:
        raise error(f"{where} is not usable JSON: {failure}") from None


def create_exclusive(directory: Path, name: str) -> tuple[int, Path]:
    """Create a new hidden file ``.NAME.<random>.tmp.SUFFIX`` in ``directory``.

    It ends in ``name``'s own suffix, since video writers choose their format by it.

    Returns:
        The open file descriptor (write-only) and the path.

    Raises:
        OSError: If the file cannot be created.
    """
    suffix = Path(name).suffix
    while True:
        path = Path(directory) / f".{name}.{secrets.token_hex(4)}.tmp{suffix}"
        try:
            return os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666), path
        except FileExistsError:
            continue
