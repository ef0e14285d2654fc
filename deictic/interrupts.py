"""Ctrl-C and SIGTERM: one line and exit 130/143, outputs as they were or complete.

:func:`installed` makes SIGINT and SIGTERM raise :class:`Interrupted` in the main
thread, so every ``finally`` and context manager on the way out runs (temporary
files are removed, video writers closed). :func:`deferred` holds both signals back
while a set of outputs is renamed into place (:mod:`deictic.outputs`), so a run
stopped at any moment leaves its output folder either unchanged or complete.
"""

from __future__ import annotations

import functools
import signal
import sys
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from types import FrameType
from typing import Any

#: The signals that end a run.
SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Interrupted(BaseException):
    """SIGINT or SIGTERM arrived; a ``BaseException`` so no ``except Exception`` eats it.

    Attributes:
        signum: The signal number.
        exit_status: The shell's convention, ``128 + signum`` (130, 143).
    """

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum
        self.exit_status = 128 + signum


def interruption(error: BaseException | None) -> Interrupted | None:
    """Return the :class:`Interrupted` that ``error`` is or was raised while handling.

    Cleaning up after a signal can fail in turn (a video encoder that got the same
    Ctrl-C closes its pipe); the run still ended because of the signal.
    """
    seen: set[int] = set()
    while error is not None and id(error) not in seen:
        if isinstance(error, Interrupted):
            return error
        seen.add(id(error))
        error = error.__cause__ or error.__context__
    return None


#: The signals received inside :func:`installed`, in order.
RECEIVED: list[Interrupted] = []


def _raise(signum: int, frame: FrameType | None) -> None:
    stop = Interrupted(signum)
    RECEIVED.append(stop)
    raise stop


def _swallow_interrupted(unraisable: Any, fallback: Callable[[Any], None]) -> None:
    """An :class:`Interrupted` raised inside a finaliser (``__del__``) is noted in
    :data:`RECEIVED`, not printed; anything else goes to ``fallback``."""
    if not isinstance(unraisable.exc_value, Interrupted):
        fallback(unraisable)


def received() -> Interrupted | None:
    """The first signal received inside :func:`installed`, even one that Python could
    not raise (it arrived in a finaliser and was swallowed), or ``None``."""
    return RECEIVED[0] if RECEIVED else None


@contextmanager
def installed() -> Iterator[None]:
    """Make SIGINT and SIGTERM raise :class:`Interrupted` inside the block.

    The previous handlers come back when it ends. A signal that arrives while a
    finaliser runs cannot unwind the run (Python ignores exceptions there); it is
    noted all the same (:func:`received`). Outside the main thread (where Python
    cannot set handlers) the block runs with the handlers as they are.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    RECEIVED.clear()
    previous = {number: signal.signal(number, _raise) for number in SIGNALS}
    hook = sys.unraisablehook
    sys.unraisablehook = functools.partial(_swallow_interrupted, fallback=hook)
    try:
        yield
    finally:
        sys.unraisablehook = hook
        for number, handler in previous.items():
            signal.signal(number, handler)


@contextmanager
def deferred() -> Iterator[None]:
    """Hold SIGINT and SIGTERM back inside the block; they arrive when it ends.

    In the main thread the handlers are swapped for ones that only note the signal
    (a signal blocked in one thread would still reach Python through any other
    thread), and a noted signal is raised again once the handlers are back.
    Elsewhere the block runs with the signals blocked in its thread.
    """
    if threading.current_thread() is not threading.main_thread():
        previous_mask = signal.pthread_sigmask(signal.SIG_BLOCK, SIGNALS)
        try:
            yield
        finally:
            signal.pthread_sigmask(signal.SIG_SETMASK, previous_mask)
        return
    noted: list[int] = []
    previous = {number: signal.signal(number, lambda s, _: noted.append(s)) for number in SIGNALS}
    try:
        yield
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)
        for number in dict.fromkeys(noted):
            signal.raise_signal(number)
