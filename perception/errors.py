"""Exceptions of the ``perception`` package; all derive from :class:`PerceptionError`."""

from __future__ import annotations


class PerceptionError(Exception):
    """Root of every error raised on purpose by ``perception``."""


class UnknownSensorError(PerceptionError, KeyError):
    """A camera, site or colour name the model or classifier does not have."""

    def __str__(self) -> str:
        return str(self.args[0])
