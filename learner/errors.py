"""Exceptions of the ``learner`` package; all derive from :class:`LearnerError`."""

from __future__ import annotations


class LearnerError(Exception):
    """Root of every error raised on purpose by ``learner``."""


class PolicyFormatError(LearnerError, ValueError):
    """A policy document or file that cannot be read or does not fit its world."""


class UsageError(LearnerError, ValueError):
    """A bad command-line argument; the message names the value and the valid choices."""


class LearningFailedError(LearnerError):
    """No policy solved every training example within the search's limits."""


class NondeterminismError(LearnerError):
    """The environment did not repeat a transition the learner had experienced."""


class SubtaskFailedError(LearnerError):
    """A learned task called as a high-level action did not complete its task."""
