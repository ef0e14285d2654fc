"""The Env protocol on MuJoCo, with the action-by-action cross-check.

``reset`` builds (or resets) the scene of the start configuration; ``act`` runs the
robot's skills; ``state`` and ``descriptor`` come from perception. After every reset
and physical action the perceived configuration and features are compared with the
symbolic world's prediction; a difference stops the run with a
:class:`~scenes.errors.PerceptionMismatchError` naming each differing quantity.
"""

from __future__ import annotations

from collections.abc import Hashable
from typing import Any

from perception.errors import PerceptionError
from scenes.errors import PerceptionMismatchError, SkillFailedError
from scenes.registry import make_stage
from skills.result import SkillStatus
from worlds.base import World
from worlds.env import Counters, StepResult


class PhysicalEnv:
    """The Env protocol on the MuJoCo scenes (see :class:`worlds.env.Env`).

    Args:
        world: Registry name of the world whose scenes to run.
    """

    def __init__(self, world: str) -> None:
        self.counters = Counters()
        self.stage = make_stage(world)
        self._world: World[Any] | None = None
        self._config: Hashable | None = None
        self._features: tuple[Any, ...] = ()

    @property
    def world(self) -> World[Any]:
        """The instance environment currently set up.

        Raises:
            RuntimeError: Before the first :meth:`reset`.
        """
        if self._world is None:
            raise RuntimeError("PhysicalEnv.reset must be called before use")
        return self._world

    def close(self) -> None:
        """Free the scene's rendering contexts."""
        self.stage.close()

    def check(self, instance: World[Any]) -> None:
        """Check, before any physics, that the robot can perceive ``instance`` in the
        scene (a stage without limits accepts every instance).

        Raises:
            BeyondSceneError: Naming the size, the reason and the limit.
        """
        check = getattr(self.stage, "check", None)
        if check is not None:
            check(instance)

    def reset(self, instance: World[Any]) -> None:
        """Set the scene up in ``instance``'s start configuration; counts one episode.

        Raises:
            PerceptionMismatchError: If the robot does not perceive the start, or
                cannot perceive it at all.
        """
        self.stage.reset(instance)
        self._world = instance
        self.counters.episodes += 1
        self._check("reset", instance.start())

    def state(self) -> Hashable:
        """Return the perceived configuration."""
        self.world  # noqa: B018 - raises before reset
        return self._config

    def descriptor(self) -> int:
        """Return the descriptor number of the perceived features."""
        return self.world.descriptor_table.index(self._features)

    def act(self, action: str) -> StepResult:
        """Run ``action``'s skill, perceive, and check against the symbolic prediction.

        Raises:
            SkillFailedError: If the skill fails instead of succeeding or refusing.
            PerceptionMismatchError: If the perceived outcome differs from the
                prediction, or a feature cannot be perceived.
        """
        world = self.world
        spec = world.action(action)
        before = self._config
        predicted = world.step(before, action)
        result = self.stage.act(action)
        self.counters.physical_actions += 1
        self.counters.cost += spec.cost
        self.counters.sim_seconds += result.sim_seconds
        if result.status is SkillStatus.FAILED:
            raise SkillFailedError(f"{action} from {before} failed: {result.reason}")
        self._check(f"{action} from {before}", predicted)
        return StepResult(
            cost=spec.cost, changed=self._config != before, complete=world.is_goal(self._config)
        )

    def _check(self, what: str, predicted: Hashable) -> None:
        try:
            config, perceived = self.stage.perceive()
        except PerceptionError as error:
            raise PerceptionMismatchError(f"after {what}: {error}") from error
        expected = self.stage.expected(predicted)
        differing = [
            f"{name} perceived {perceived[name]!r}, predicted {expected[name]!r}"
            for name in expected
            if perceived[name] != expected[name]
        ]
        if differing:
            raise PerceptionMismatchError(f"after {what}: " + "; ".join(differing))
        self._config, self._features = config, self.stage.features(perceived)
