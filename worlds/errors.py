"""Exceptions of the ``worlds`` package.

Every error raised on purpose by this package derives from :class:`WorldError`, so
callers (the CLI above all) can turn them into one-line messages.
"""

from __future__ import annotations

from collections.abc import Iterable


class WorldError(Exception):
    """Root of every error raised by ``worlds``."""


class UnknownWorldError(WorldError, KeyError):
    """A world name that is not in the registry."""

    def __init__(self, name: str, valid: Iterable[str]) -> None:
        super().__init__(f"unknown world {name!r}; valid worlds: {', '.join(sorted(valid))}")

    def __str__(self) -> str:
        return str(self.args[0])


class UnknownActionError(WorldError, KeyError):
    """An action name that the world does not define."""

    def __init__(self, name: str, valid: Iterable[str]) -> None:
        super().__init__(f"unknown action {name!r}; valid actions: {', '.join(valid)}")

    def __str__(self) -> str:
        return str(self.args[0])


class UnknownVariantError(WorldError, ValueError):
    """A variant (action set) name that the world does not define."""

    def __init__(self, world: str, name: str, valid: Iterable[str]) -> None:
        super().__init__(
            f"unknown variant {name!r} for {world}; valid variants: {', '.join(valid)}"
        )


class InvalidInstanceError(WorldError, ValueError):
    """Instance parameters or an instance JSON document that do not describe a legal world."""


class SizeOutOfRangeError(InvalidInstanceError):
    """A size parameter outside the range the world supports."""

    def __init__(self, world: str, parameter: str, value: int, low: int, high: int) -> None:
        super().__init__(f"{parameter}={value} is out of range for {world}; valid: {low} to {high}")
