"""A run's output files as one set: checked before any work, written all or nothing.

:class:`OutputSet` is made from ``--out`` before a command does any work, and checks
then that the files can be written: the path is not empty, not too long, not under a
file, in a folder that accepts new files (not read-only, not ``/proc``), and holds no
previous run unless ``--force`` was given. Each file is then written to a hidden
temporary file (``.NAME.<random>.tmp.SUFFIX``, in the output folder or its nearest
existing parent) and :meth:`OutputSet.commit` renames them all into place with
SIGINT and SIGTERM held back (:func:`deictic.interrupts.deferred`); a rename that
fails puts the earlier files back. So a failed or interrupted run leaves the folder
as it was, and a finished one leaves every file. Files get the permissions the
umask gives.
"""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from pathlib import Path
from types import TracebackType
from typing import Any, Self

from deictic.interrupts import deferred
from learner.errors import UsageError
from learner.text_files import create_exclusive

#: Every :class:`OutputSet` made in this process, for the interrupt message.
CREATED: list[OutputSet] = []


class OutputSet:
    """The files a command writes into one folder.

    Args:
        folder: The output folder (created at commit time with its parents).
        names: The file names the run writes into it.
        shown: The value of the option, as the user gave it, for messages.
        force: Replace files of a previous run instead of refusing.
        flag: The option's name, for messages.

    Raises:
        UsageError: If the files cannot be written there (naming the value and the
            reason), or a previous run's files are there and ``force`` is false.
    """

    def __init__(
        self,
        folder: Path | str,
        names: Sequence[str],
        *,
        shown: str | None = None,
        force: bool = False,
        flag: str = "--out",
    ) -> None:
        self.shown = str(folder) if shown is None else shown
        self.flag = flag
        if not self.shown.strip():
            raise UsageError(f"{flag} {self.shown!r} is empty; give a path to write to")
        self.folder = Path(os.path.abspath(folder))
        self.names = tuple(names)
        self.committed = False
        self._staged: dict[str, Path] = {}
        self.staging = self._writable_ancestor()
        previous = [n for n in self.names if os.path.lexists(self.folder / n)]
        if previous and not force:
            raise UsageError(
                f"{flag} {self.shown!r} holds a previous run ({', '.join(previous)}); "
                "pass --force to replace it, or choose another path"
            )
        CREATED.append(self)

    @classmethod
    def single_file(cls, path: Path | str, *, force: bool = False, flag: str = "--out") -> Self:
        """The set of one file at ``path`` (``render --out run.mp4``)."""
        if not str(path).strip():
            raise UsageError(f"{flag} {str(path)!r} is empty; give a file to write")
        full = Path(os.path.abspath(path))
        return cls(full.parent, [full.name], shown=str(path), force=force, flag=flag)

    # ------------------------------------------------------------ checking
    def _fail(self, reason: str) -> UsageError:
        return UsageError(f"cannot write {self.flag} {self.shown!r}: {reason}")

    def _writable_ancestor(self) -> Path:
        """Return the nearest existing folder of the outputs, after checking it."""
        for name in (*self.folder.parts, *self.names):
            if len(os.fsencode(name)) > 255:
                raise self._fail("file name too long (more than 255 bytes)")
        if len(os.fsencode(str(self.folder))) > 4000:
            raise self._fail("path too long (more than 4000 bytes)")
        ancestor = self.folder
        while not os.path.lexists(ancestor):
            ancestor = ancestor.parent
        if not ancestor.is_dir():
            raise self._fail(f"{str(ancestor)!r} is not a directory")
        for name in self.names:
            if (self.folder / name).is_dir():
                raise self._fail(f"{str(self.folder / name)!r} is a directory")
        try:
            handle, probe = create_exclusive(ancestor, "probe")
            os.close(handle)
            probe.unlink()
        except OSError as error:
            raise self._fail(f"{error.strerror or error} in {str(ancestor)!r}") from None
        return ancestor

    # ------------------------------------------------------------- writing
    def temporary(self, name: str) -> Path:
        """Return the temporary file that stands for ``name`` until :meth:`commit`."""
        if name not in self.names:
            raise ValueError(f"{name!r} is not one of the outputs {self.names}")
        if name not in self._staged:
            try:
                handle, path = create_exclusive(self.staging, name)
            except OSError as error:
                raise self._fail(error.strerror or str(error)) from None
            os.close(handle)
            self._staged[name] = path
        return self._staged[name]

    def write_text(self, name: str, text: str) -> None:
        """Stage ``text`` as the file ``name``."""
        try:
            self.temporary(name).write_text(text, encoding="utf-8")
        except OSError as error:
            raise self._fail(error.strerror or str(error)) from None

    def write_json(self, name: str, document: Any) -> None:
        """Stage ``document`` as indented JSON (no ``NaN``: strict JSON only)."""
        self.write_text(name, json_text(document))

    def commit(self) -> None:
        """Rename every staged file into place, all or none.

        Raises:
            UsageError: If a file was not staged or a rename fails (the earlier
                files are then back in place).
        """
        missing = [n for n in self.names if n not in self._staged]
        if missing:
            raise ValueError(f"outputs {missing} were never written")
        with deferred():
            created = self._make_folder()
            backups: dict[str, Path] = {}
            placed: list[str] = []
            try:
                for name in self.names:
                    final = self.folder / name
                    if os.path.lexists(final):
                        backups[name] = create_exclusive(self.folder, f"{name}.old")[1]
                        os.replace(final, backups[name])
                    os.replace(self._staged[name], final)
                    placed.append(name)
            except OSError as error:
                for name in placed:
                    (self.folder / name).unlink(missing_ok=True)
                for name, backup in backups.items():
                    os.replace(backup, self.folder / name)
                for folder in reversed(created):
                    folder.rmdir()
                raise self._fail(error.strerror or str(error)) from None
            for backup in backups.values():
                backup.unlink(missing_ok=True)
            self._staged.clear()
            self.committed = True

    def _make_folder(self) -> list[Path]:
        """Create the output folder and missing parents; return those created."""
        created = []
        for folder in (*reversed(self.folder.parents), self.folder):
            if not os.path.lexists(folder):
                try:
                    folder.mkdir()
                except OSError as error:
                    for made in reversed(created):
                        made.rmdir()
                    raise self._fail(error.strerror or str(error)) from None
                created.append(folder)
        return created

    def discard(self) -> None:
        """Remove the staged files (the outputs stay as they were)."""
        for path in self._staged.values():
            path.unlink(missing_ok=True)
        self._staged.clear()

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.discard()

    def state(self) -> str:
        """``"DIR unchanged"`` or ``"DIR complete"``, for the interrupt message."""
        return f"{self.shown} {'complete' if self.committed else 'unchanged'}"


def json_text(document: Any) -> str:
    """Return ``document`` as indented, strict JSON with a final newline.

    Raises:
        ValueError: If it holds ``NaN`` or an infinity (not JSON).
    """
    return json.dumps(document, indent=2, allow_nan=False) + "\n"
