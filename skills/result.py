"""Typed outcomes of skills."""

import dataclasses
import enum


class SkillStatus(enum.Enum):
    """How a skill ended."""

    DONE = "done"
    """The skill reached its goal."""
    REFUSED = "refused"
    """The skill was attempted, judged illegal from what the robot senses, and not carried out."""
    FAILED = "failed"
    """The skill started but could not reach its goal (bumper contact, budget, tipping...)."""


@dataclasses.dataclass(frozen=True)
class SkillOutcome:
    """What a skill reports when it ends, before the runner adds the time it took.

    Attributes:
        status: How the skill ended.
        reason: Human-readable explanation, empty when done.
    """

    status: SkillStatus
    reason: str = ""


@dataclasses.dataclass(frozen=True)
class SkillResult:
    """The full result of running one skill.

    Attributes:
        status: How the skill ended.
        reason: Human-readable explanation, empty when done.
        sim_seconds: Simulated time the skill took, in seconds.
        steps: Number of physics steps (``mj_step`` calls' worth) the skill took.
    """

    status: SkillStatus
    reason: str
    sim_seconds: float
    steps: int

    @property
    def done(self) -> bool:
        """Whether the skill reached its goal."""
        return self.status is SkillStatus.DONE


def refused_as(kind: enum.Enum, detail: str) -> SkillResult:
    """Return the result of an action refused before anything moved, for a typed reason.

    Args:
        kind: The reason's kind (an enum member whose value is a short phrase).
        detail: What was sensed.

    Returns:
        ``REFUSED``, reason ``"<kind value>: <detail>"``, zero time and steps.
    """
    return SkillResult(SkillStatus.REFUSED, f"{kind.value}: {detail}", 0.0, 0)


def refused_for(kind: enum.Enum) -> SkillResult:
    """Return the result of an action refused before anything moved, named by its kind.

    Args:
        kind: The reason (an enum member whose value is a short phrase).

    Returns:
        ``REFUSED``, reason ``"<KIND NAME>: <kind value>"``, zero time and steps.
    """
    return SkillResult(SkillStatus.REFUSED, f"{kind.name}: {kind.value}", 0.0, 0)


def combined(results: list[SkillResult], failed: str | None = None) -> SkillResult:
    """Return one result for a sequence of skills run one after another.

    Args:
        results: The skills' results, in order.
        failed: Why the sequence failed although its parts may be done (a check of
            what was sensed afterwards), or ``None``.

    Returns:
        ``DONE`` if every part is done and ``failed`` is ``None``, else ``FAILED`` with
        ``failed`` or the first failed part's reason; the time and steps summed.
    """
    seconds = sum(r.sim_seconds for r in results)
    steps = sum(r.steps for r in results)
    if failed is None and all(r.done for r in results):
        return SkillResult(SkillStatus.DONE, "", seconds, steps)
    reason = failed or next(r.reason for r in results if not r.done)
    return SkillResult(SkillStatus.FAILED, reason, seconds, steps)
