"""Demonstrated runs for learning from demonstration (seed 7.3.2): make, write, read.

A demonstration is one run on one instance: the sequence of configurations the robot
watched and the action taken in each, the last one ``Q``. As JSON lines::

    {"world": "blocks", "variant": "default", "instance": {"stacks": [["B", "A"]]},
     "steps": [{"config": {"stacks": [["B", "A"]], "focus": "B", "sticker": null},
                "action": "UP"}, ...]}

``config`` is the configuration's dataclass as JSON. Reading replays the actions from
the instance's start and checks every recorded configuration against the replay, so
a demonstration that does not follow the world's rules is refused.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from learner.errors import UsageError
from learner.evaluate import random_instances
from learner.executor import execute
from learner.policy import QUIT, Policy, is_policy_action, write_atomically
from worlds.base import World
from worlds.env import SymbolicEnv
from worlds.errors import WorldError

#: Sizes of the random small instances demonstrations are made on, per world
#: (others: the smallest four sizes).
DEMO_SIZES: dict[str, tuple[int, int]] = {
    "two_rooms": (2, 5),
    "blocks": (2, 6),
    "green_box": (2, 6),
    "hanoi": (1, 4),
    "binary_add": (1, 4),
}


def demo_sizes(world: type[World[Any]]) -> tuple[int, int]:
    """Return the default instance sizes of ``world``'s demonstrations."""
    low, high = world.size_limits
    return DEMO_SIZES.get(world.name, (low, min(low + 3, high)))


@dataclass(frozen=True)
class Demonstration:
    """One watched run.

    Attributes:
        instance: The instance environment.
        configs: The configuration at each step.
        actions: The action taken at each step (world actions, the last ``Q``).
    """

    instance: World[Any]
    configs: tuple[Any, ...]
    actions: tuple[str, ...]

    def to_json(self) -> dict[str, Any]:
        """The JSON line of the module docstring."""
        return {
            "world": self.instance.name,
            "variant": self.instance.variant,
            "instance": self.instance.to_json(),
            "steps": [
                {"config": _config_json(c), "action": a}
                for c, a in zip(self.configs, self.actions, strict=True)
            ],
        }


def _config_json(config: Any) -> Any:
    return json.loads(json.dumps(asdict(config)))


def demonstrate(policy: Policy, instance: World[Any]) -> Demonstration:
    """Run ``policy`` on ``instance`` and record the run as a demonstration.

    Raises:
        UsageError: If the policy does not solve the instance or switches
            sub-policies (a demonstration shows world actions only).
    """
    outcome = execute(policy, SymbolicEnv(), instance, trace=True)
    if not outcome.solved:
        raise UsageError(f"the demonstrating policy fails on {instance.to_json()}")
    actions = [cycle.actions for cycle in outcome.trace]
    if any(len(a) != 1 or (is_policy_action(a[0]) and a[0] != QUIT) for a in actions):
        raise UsageError("a demonstrating policy must not switch sub-policies")
    configs = tuple(cycle.state for cycle in outcome.trace)
    return Demonstration(instance, configs, tuple(a[0] for a in actions))


def make_demonstrations(
    policy: Policy,
    world: type[World[Any]],
    count: int,
    sizes: tuple[int, int],
    rng: np.random.Generator,
    variant: str | None = None,
) -> Iterator[Demonstration]:
    """Yield ``count`` demonstrations of ``policy`` on random instances of ``sizes``."""
    for instance in random_instances(world, count, sizes, rng, variant):
        yield demonstrate(policy, instance)


def read_demonstrations(
    path: Path, world: type[World[Any]], variant: str | None = None, limit: int | None = None
) -> list[Demonstration]:
    """Read (at most ``limit``) demonstrations of ``world`` from a JSON-lines file.

    Raises:
        UsageError: If the file cannot be read, or a line is not a demonstration
            of this world whose configurations follow from its actions (the message
            names the line and step).
    """
    try:
        lines = Path(path).read_text().splitlines()
    except OSError as error:
        raise UsageError(f"cannot read demonstrations {str(path)!r}: {error.strerror}") from None
    demos = []
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        if limit is not None and len(demos) == limit:
            break
        try:
            demos.append(_replay(json.loads(line), world, variant))
        except json.JSONDecodeError as error:
            raise UsageError(f"{path}:{number}: not JSON ({error.msg})") from None
        except (WorldError, KeyError, TypeError, ValueError) as error:
            raise UsageError(f"{path}:{number}: {error}") from None
    if not demos:
        raise UsageError(f"demonstrations file {str(path)!r} holds no demonstration")
    return demos


def _replay(document: Any, world: type[World[Any]], variant: str | None) -> Demonstration:
    if not isinstance(document, dict) or document.get("world") != world.name:
        raise ValueError(f"not a demonstration of {world.name}")
    instance = world.from_json(document["instance"], variant)
    config = instance.start()
    configs, actions = [], []
    for step, entry in enumerate(document["steps"], start=1):
        if _config_json(config) != entry["config"]:
            raise ValueError(f"step {step}: the configuration does not follow from the actions")
        action = entry["action"]
        configs.append(config)
        actions.append(action)
        if action != QUIT:
            config = instance.step(config, action)
    if not actions or actions[-1] != QUIT or not instance.is_goal(configs[-1]):
        raise ValueError("a demonstration must end with Q in a task-complete configuration")
    return Demonstration(instance, tuple(configs), tuple(actions))


def write_demonstrations(path: Path, demos: list[Demonstration]) -> None:
    """Write ``demos`` as JSON lines, atomically."""
    write_atomically(path, "".join(json.dumps(d.to_json()) + "\n" for d in demos))
