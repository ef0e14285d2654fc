"""Exceptions of the skills package."""


class SkillError(Exception):
    """Root of every error raised by the skills package."""


class SkillParameterError(SkillError, ValueError):
    """Raised when a skill, controller or runner is constructed with invalid parameters."""


class SimulationWarningError(SkillError):
    """Raised when MuJoCo reports a warning (instability, contact overflow...) during a skill."""


class UnreachableTargetError(SkillError):
    """Raised when no arm configuration puts a hand at a requested pose (IK did not converge)."""
