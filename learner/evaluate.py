"""Checking a policy on held-out instances: how many it solves and at what cost."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from learner.errors import UsageError
from learner.executor import execute
from learner.policy import Policy
from learner.text_files import parse_json, read_text
from worlds.base import World
from worlds.env import Env, SymbolicEnv
from worlds.errors import InvalidInstanceError

#: How many failing instances a report keeps.
FAILURES_KEPT = 5


@dataclass
class EvaluationReport:
    """The outcome of running one policy on many instances.

    Attributes:
        instances: Instances run.
        solved: Instances where the policy declared ``Q`` in a goal configuration.
        mean_actions: Mean physical actions over solved instances.
        max_actions: Largest physical action count over solved instances.
        optimal_ratio: Mean of (physical actions / known optimum) over solved
            instances whose world has a known optimum, else ``None``.
        failures: The first failing instances (JSON) with the reason.
    """

    instances: int = 0
    solved: int = 0
    mean_actions: float = 0.0
    max_actions: int = 0
    optimal_ratio: float | None = None
    failures: list[dict[str, Any]] = field(default_factory=list)

    def to_json(self) -> dict[str, Any]:
        """Return the report as a JSON-ready dictionary."""
        return asdict(self)


def evaluate(
    policy: Policy,
    instances: Iterable[World[Any]],
    env_factory: Callable[[], Env] = SymbolicEnv,
    progress: Callable[[int], None] | None = None,
) -> EvaluationReport:
    """Run ``policy`` once on every instance.

    Args:
        policy: The policy to check.
        instances: Held-out instance environments.
        env_factory: Makes the environment (symbolic by default).
        progress: Called with the number of instances done so far.

    Returns:
        The :class:`EvaluationReport`.
    """
    report = EvaluationReport()
    env = env_factory()
    total_actions = 0
    ratios: list[float] = []
    for instance in instances:
        outcome = execute(policy, env, instance)
        report.instances += 1
        if outcome.solved:
            report.solved += 1
            total_actions += outcome.physical_actions
            report.max_actions = max(report.max_actions, outcome.physical_actions)
            optimum = instance.optimum()
            if optimum:
                ratios.append(outcome.physical_actions / optimum)
        elif len(report.failures) < FAILURES_KEPT:
            report.failures.append({"instance": instance.to_json(), "reason": outcome.reason})
        if progress is not None:
            progress(report.instances)
    if report.solved:
        report.mean_actions = total_actions / report.solved
    if ratios:
        report.optimal_ratio = float(np.mean(ratios))
    return report


def random_instances(
    world: type[World[Any]],
    count: int,
    sizes: tuple[int, int],
    rng: np.random.Generator,
    variant: str | None = None,
    **options: Any,
) -> Iterator[World[Any]]:
    """Yield ``count`` random instances with sizes drawn uniformly in ``sizes``.

    Raises:
        UsageError: If ``count`` is not positive.
    """
    if count < 1:
        raise UsageError(f"--random {count} must be a positive number of instances")
    low, high = sizes
    for _ in range(count):
        size = int(rng.integers(low, high + 1))
        yield world.random(rng, size, variant, **options)


def read_instances(
    path: Path, world: type[World[Any]], variant: str | None = None
) -> list[World[Any]]:
    """Read a JSON-lines file of instances in ``world``'s documented format.

    Each instance is held to the limits :meth:`~worlds.base.World.check_limits`
    states (those of random instances), and the file to :mod:`learner.text_files`'s.

    Raises:
        UsageError: If the file cannot be read, or a line is not JSON or not a
            valid instance within the limits (the message names the line).
    """
    lines = read_text(path, "instances file", UsageError).splitlines()
    instances = []
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        document = parse_json(line, f"{path}:{number}", UsageError)
        try:
            instances.append(world.parse(document, variant))
        except InvalidInstanceError as error:
            raise UsageError(f"{path}:{number}: {error}") from None
    if not instances:
        raise UsageError(f"instances file {str(path)!r} holds no instance")
    return instances
