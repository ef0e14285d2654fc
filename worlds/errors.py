"""Exceptions of the ``worlds`` package.

Every error raised on purpose by this package derives from :class:`WorldError`, so
callers (the CLI above all) can turn them into one-line messages.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable


def did_you_mean(name: object, valid: Iterable[str]) -> str:
    """Return ``"; did you mean 'x'?"`` for the closest valid name, or ``""``.

    Closeness is :func:`difflib.get_close_matches`'s (ratio at least 0.6), as in
    Gymnasium's own "did you mean" for environment ids.
    """
    close = difflib.get_close_matches(str(name), list(valid), n=1)
    return f"; did you mean {close[0]!r}?" if close else ""


class WorldError(Exception):
    """Root of every error raised by ``worlds``."""


class UnknownWorldError(WorldError, KeyError):
    """A world name that is not in the registry."""

    def __init__(self, name: str, valid: Iterable[str]) -> None:
        valid = list(valid)
        super().__init__(
            f"unknown world {name!r}; valid worlds: {', '.join(valid)}{did_you_mean(name, valid)}"
        )

    def __str__(self) -> str:
        return str(self.args[0])


class UnknownActionError(WorldError, KeyError):
    """An action name that the world does not define."""

    def __init__(self, name: str, valid: Iterable[str]) -> None:
        valid = list(valid)
        super().__init__(
            f"unknown action {name!r}; valid actions: {', '.join(valid)}{did_you_mean(name, valid)}"
        )

    def __str__(self) -> str:
        return str(self.args[0])


class UnknownVariantError(WorldError, ValueError):
    """A variant (action set) name that the world does not define."""

    def __init__(self, world: str, name: str, valid: Iterable[str]) -> None:
        valid = list(valid)
        super().__init__(
            f"unknown variant {name!r} for {world}; valid variants: {', '.join(valid)}"
            f"{did_you_mean(name, valid)}"
        )


class InvalidInstanceError(WorldError, ValueError):
    """Instance parameters or an instance JSON document that do not describe a legal world."""


class SizeOutOfRangeError(InvalidInstanceError):
    """A size parameter outside the range the world supports."""

    def __init__(self, world: str, parameter: str, value: int, low: int, high: int) -> None:
        super().__init__(f"{parameter}={value} is out of range for {world}; valid: {low} to {high}")


class GymArgumentError(WorldError, ValueError):
    """A bad argument to a Gymnasium environment of :mod:`worlds.gym_env` (an action
    outside the action space, an unknown render mode, an unusable reset option)."""
