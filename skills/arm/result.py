"""Typed outcomes of the arm skills: the base ``SkillResult`` plus a failure kind.

``skills.result.SkillResult`` carries a status and a free-text reason; the arm skills also
report *which* failure happened, so the world scenes can map, say, closing on nothing onto the
illegal-action case. ``ArmResult`` wraps a ``SkillResult`` with an ``ArmFailure``.
"""

import dataclasses
import enum

from skills.result import SkillResult, SkillStatus


class ArmFailure(enum.Enum):
    """Why an arm skill did not reach its goal."""

    UNREACHABLE = "unreachable"
    """No arm configuration reaches a target pose; refused before the arm moved."""
    NOTHING_GRASPED = "nothing grasped"
    """The gripper closed fully without both fingertips touching an object."""
    OBJECT_LOST = "object lost"
    """A held object left the hand (or hands) while it was being carried."""
    NO_CONTACT = "no contact"
    """A guarded move ended without touching the surface, button or board it expected."""
    NOT_HOLDING = "not holding"
    """The skill needs an object in the hand and the hand holds none."""
    STUCK = "stuck"
    """The hand did not release, or the object came back with it."""
    BUDGET = "budget"
    """The simulated-time budget was spent."""


@dataclasses.dataclass(frozen=True)
class ArmResult:
    """The result of one arm skill.

    Attributes:
        result: Status, reason, simulated time and steps, as for every skill.
        failure: The failure kind, or None when the skill is done.
    """

    result: SkillResult
    failure: ArmFailure | None = None

    @property
    def done(self) -> bool:
        """Whether the skill reached its goal."""
        return self.result.done

    @property
    def status(self) -> SkillStatus:
        """How the skill ended."""
        return self.result.status


def refused(failure: ArmFailure, reason: str) -> ArmResult:
    """Returns the result of a skill refused before anything moved (zero time, zero steps)."""
    return ArmResult(SkillResult(SkillStatus.REFUSED, reason, 0.0, 0), failure)
