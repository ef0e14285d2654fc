"""Exceptions of the ``scenes`` package; all derive from :class:`SceneError`."""

from __future__ import annotations


class SceneError(Exception):
    """Root of every error raised on purpose by ``scenes``."""


class UnknownSceneError(SceneError, KeyError):
    """A world that has no MuJoCo scene."""

    def __str__(self) -> str:
        return str(self.args[0])


class SkillFailedError(SceneError):
    """A skill that should have ended in success or a sensed refusal failed."""


class PerceptionMismatchError(SceneError):
    """What the robot perceived after an action differs from the symbolic prediction.

    The message names the action, the differing quantities and both values.
    """


class NoFocusActionsError(SceneError):
    """A focus action asked of a stage whose world has none."""


class BeyondSceneError(SceneError, ValueError):
    """An instance larger than what the robot can perceive in the world's scene.

    The message names the size, the reason and the largest size that works.
    """
