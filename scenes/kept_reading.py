"""A stage's last reading of its sensors, kept while the scene has not moved.

A stage reads its camera and cell sensors once and uses that reading until its own skills
move something. The physics env asks it to look afresh before every cross-check
(:class:`~scenes.stage.Stage`), since a knock may have moved the scene meanwhile; a reading
taken since simulated time last passed still holds (a refused action runs no physics),
so it is kept, and the sensors' noise draws stay those of a run without the question.
"""

from __future__ import annotations

from typing import Generic, TypeVar

import mujoco

Reading = TypeVar("Reading")


class KeptReading(Generic[Reading]):
    """The last reading (``value``, ``None`` when there is none) and when it was taken."""

    def __init__(self) -> None:
        self.value: Reading | None = None
        self._taken_at = -1.0

    def keep(self, value: Reading, data: mujoco.MjData) -> Reading:
        """Keep ``value``, taken now (``data.time``, seconds); return it."""
        self.value, self._taken_at = value, float(data.time)
        return value

    def drop(self) -> None:
        """Forget the reading (the robot's own skills are about to move the scene)."""
        self.value = None

    def drop_if_stale(self, data: mujoco.MjData) -> None:
        """Forget the reading if simulated time has passed since it was taken."""
        if self._taken_at != data.time:
            self.value = None
