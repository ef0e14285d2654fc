"""The Stage contract: what one world adds to the physics backend.

A stage is the dm_control ``composer.Task`` idea in this project's terms. It owns the
MuJoCo scene of one world's instances, maps each of the world's actions onto the
robot's skills, and perceives the configuration back through the robot's sensors.
:class:`~scenes.physical_env.PhysicalEnv` drives any stage through this protocol and
holds every reset and action to the symbolic world's prediction; the stage registry
(:mod:`scenes.registry`) is the one place a stage is added.

The life of a stage::

    stage.reset(instance)           # build the scene, or reset it: the only pose writes
    stage.perceive()                # -> Percept: config, named quantities, features
    stage.act("F")                  # a physical action through skills -> SkillResult
    stage.focus("NEXT")             # a focus action: head or gaze at most -> SkillResult
    stage.expected(config)          # the symbolic prediction, in a Percept's shape
    stage.close()                   # free renderers

Rules (docs/design.md):

* :meth:`Stage.perceive` reads sensors only (rendered cameras, RFID, encoders, IMU,
  range finders, touch), never ``mjData`` poses of task objects.
* The descriptor features in a :class:`Percept` are computed by the world's own
  feature functions from the perceived quantities; no second copy of a feature's
  logic lives in ``scenes/`` or ``perception/``.
* :meth:`Stage.focus` may move the head or the gaze, never the base or an arm.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Generic, Protocol, TypeVar

from skills.result import SkillResult
from worlds.base import World

if TYPE_CHECKING:  # the contract imports nothing heavy: listing scenes stays cheap
    import mujoco

ConfigT = TypeVar("ConfigT", bound=Hashable)

#: A feature value of a descriptor row (a string such as ``"Front"``, a bool, or ``None``).
FeatureValue = Hashable


@dataclass(frozen=True)
class Percept(Generic[ConfigT]):
    """What the robot perceives of its world at one moment (or what it should).

    Attributes:
        config: The configuration, assembled from perceived quantities.
        quantities: Every perceived quantity by name (a tag id, a heading, the feature
            inputs, an LED colour, ...); :class:`~scenes.physical_env.PhysicalEnv`
            compares each with the prediction and names those that differ.
        features: The descriptor features, in the descriptor table's order, computed
            by the world's feature functions from ``quantities``.
    """

    config: ConfigT
    quantities: Mapping[str, Hashable] = field(default_factory=dict)
    features: tuple[FeatureValue, ...] = ()


class SceneHandle(Protocol):
    """The compiled scene a stage runs: what videos and Gymnasium renders need."""

    @property
    def model(self) -> mujoco.MjModel:
        """The compiled model."""
        ...

    @property
    def data(self) -> mujoco.MjData:
        """The simulation state."""
        ...


class Stage(Protocol[ConfigT]):
    """One world on the physics backend: scene, skills mapping and perception.

    Attributes:
        observer: Called after every control period of a skill with the simulation
            state (videos record through it); ``None`` when nobody films.
        see_through: Material names a video camera draws translucent (a lamp that
            would hide the robot, say).
        video_cameras: Names of the scene cameras a video may use, best first; an
            empty tuple means a camera following the robot's base.
    """

    observer: Callable[[mujoco.MjData], None] | None
    see_through: tuple[str, ...]
    video_cameras: tuple[str, ...]

    @property
    def scene(self) -> SceneHandle:
        """The compiled scene (valid after the first :meth:`reset`)."""
        ...

    def reset(self, instance: World[ConfigT]) -> None:
        """Build the scene of ``instance``, or reset it, in its start configuration.

        This is the only time a stage writes poses.
        """
        ...

    def act(self, action: str) -> SkillResult:
        """Perform one physical action of the world through the robot's skills.

        An action the world calls illegal here is really attempted and ends
        ``REFUSED`` (or ``DONE`` with nothing changed); ``FAILED`` means the skill
        broke, which stops the run.
        """
        ...

    def focus(self, action: str) -> SkillResult:
        """Perform one focus (mental) action: move the robot's attention.

        It may move the head or the gaze to the new focus object, never the base or
        an arm; the env counts it as a mental action.
        """
        ...

    def perceive(self) -> Percept[ConfigT]:
        """Perceive the configuration, its quantities and the features from sensors.

        A stage may keep what it saw while its own skills moved nothing (a refused
        action); it then should also have an optional ``look_afresh()`` method that
        drops such a look, which the physics env calls before every cross-check
        (:class:`~scenes.physical_env.PhysicalEnv`), since something else (a knock,
        a person) may have moved the scene meanwhile.

        Raises:
            perception.errors.PerceptionError: When a quantity cannot be sensed.
        """
        ...

    def expected(self, config: ConfigT) -> Percept[ConfigT]:
        """What the robot should perceive in ``config``, by the symbolic model."""
        ...

    def close(self) -> None:
        """Free the stage's renderers."""
        ...
