"""The Env protocol on MuJoCo for any stage, with the action-by-action cross-check.

``reset`` builds (or resets) the stage's scene in the start configuration; ``act`` runs
a physical action through the stage's skills, or a focus action through its gaze;
``state`` and ``descriptor`` come from perception. After every reset and every action
the perceived configuration, quantities and features are compared with the symbolic
world's prediction (a stage that keeps its last look while its skills move nothing is
asked to look afresh first: ``look_afresh``); a difference stops the run with a
:class:`~scenes.errors.PerceptionMismatchError` naming each differing quantity. Given a
generator, the env's robot has noisy sensors (:mod:`robot_model.noise`) in everything it
runs.
"""

from __future__ import annotations

from collections.abc import Hashable
from typing import Any

import numpy as np

from perception.errors import PerceptionError
from robot_model.noise import SensorNoise, sensing
from scenes.errors import PerceptionMismatchError, SkillFailedError
from scenes.stage import Percept, Stage
from skills.result import SkillStatus
from worlds.base import World
from worlds.env import Counters, StepResult


class PhysicalEnv:
    """The Env protocol on a stage's MuJoCo scenes (see :class:`worlds.env.Env`).

    Args:
        stage: The world's stage (:func:`scenes.registry.make_stage`).
        noise: The generator of the sensor noise; ``None`` for ideal sensors.
    """

    def __init__(self, stage: Stage[Any], noise: np.random.Generator | None = None) -> None:
        self.counters = Counters()
        self.stage = stage
        self.noise = None if noise is None else SensorNoise(noise)
        """The robot's sensor noise, ``None`` for ideal sensors."""
        self._world: World[Any] | None = None
        self._percept: Percept[Any] | None = None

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
        if self.noise is not None:
            self.noise.restart()
        with sensing(self.noise):
            self.stage.reset(instance)
            self._world = instance
            self.counters.episodes += 1
            self._check("reset", instance.start())

    def state(self) -> Hashable:
        """Return the perceived configuration."""
        self.world  # noqa: B018 - raises before reset
        return self._percept.config

    def descriptor(self) -> int:
        """Return the descriptor number of the perceived features."""
        return self.world.descriptor_table.index(self._percept.features)

    def act(self, action: str) -> StepResult:
        """Perform ``action``, perceive, and check against the symbolic prediction.

        A physical action runs the stage's skills and counts as physical; a focus
        action moves only the robot's attention (its head or gaze) and counts as
        mental.

        Raises:
            SkillFailedError: If the skill fails instead of succeeding or refusing.
            PerceptionMismatchError: If the perceived outcome differs from the
                prediction, or a feature cannot be perceived (after the action, or
                by the skill during it).
        """
        with sensing(self.noise):
            return self._act(action)

    def _act(self, action: str) -> StepResult:
        world = self.world
        spec = world.action(action)
        before = self._percept.config
        predicted = world.step(before, action)
        try:  # a skill that reads its sensors may find a feature it cannot settle
            result = (self.stage.act if spec.kind == "physical" else self.stage.focus)(action)
        except PerceptionError as error:
            raise PerceptionMismatchError(f"during {action} from {before}: {error}") from error
        if spec.kind == "physical":
            self.counters.physical_actions += 1
        else:
            self.counters.mental_actions += 1
        self.counters.cost += spec.cost
        self.counters.sim_seconds += result.sim_seconds
        if result.status is SkillStatus.FAILED:
            raise SkillFailedError(f"{action} from {before} failed: {result.reason}")
        self._check(f"{action} from {before}", predicted)
        after = self._percept.config
        return StepResult(cost=spec.cost, changed=after != before, complete=world.is_goal(after))

    def _check(self, what: str, predicted: Hashable) -> None:
        look_afresh = getattr(self.stage, "look_afresh", None)
        if look_afresh is not None:
            look_afresh()  # the cross-check sees the scene as it is now
        try:
            perceived = self.stage.perceive()
        except PerceptionError as error:
            raise PerceptionMismatchError(f"after {what}: {error}") from error
        differing = differences(perceived, self.stage.expected(predicted))
        if differing:
            raise PerceptionMismatchError(f"after {what}: " + "; ".join(differing))
        self._percept = perceived


def differences(perceived: Percept[Any], expected: Percept[Any]) -> list[str]:
    """Name every quantity, the features and the configuration where two percepts differ.

    Returns:
        One ``"<name> perceived <value>, predicted <value>"`` string per difference,
        quantities first (they say why), in the expected percept's order.
    """
    found = [
        f"{name} perceived {perceived.quantities.get(name)!r}, predicted {value!r}"
        for name, value in expected.quantities.items()
        if perceived.quantities.get(name) != value
    ]
    if perceived.features != expected.features:
        found.append(f"features perceived {perceived.features!r}, predicted {expected.features!r}")
    if perceived.config != expected.config:
        found.append(f"configuration perceived {perceived.config!r}, predicted {expected.config!r}")
    return found
