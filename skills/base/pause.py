"""A base skill that holds the wheels still for a while (scene mechanisms keep running)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from skills.result import SkillOutcome, SkillStatus

if TYPE_CHECKING:
    from skills.base.mobile_base import MobileBase


class Pause:
    """A skill that holds the base still for ``seconds`` of simulated time.

    Args:
        base: The mobile base.
        seconds: How long to hold still, seconds.
    """

    def __init__(self, base: MobileBase, seconds: float) -> None:
        self._base, self._seconds = base, seconds

    def start(self) -> None:
        """Stop the wheels."""
        self._base.base_io.command_wheels(0.0, 0.0)

    def control(self, time: float) -> SkillOutcome | None:
        """Done once the time is up."""
        return SkillOutcome(SkillStatus.DONE) if time >= self._seconds else None

    def stop(self) -> None:
        """Stop the wheels."""
        self._base.base_io.command_wheels(0.0, 0.0)
