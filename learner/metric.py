"""The seed's learning-time metric (section 5.1): seconds per action and per episode."""

from __future__ import annotations

SECONDS_PER_MINUTE = 60.0


def metric_minutes(
    physical_actions: int,
    episodes: int,
    action_seconds: float = 1.0,
    episode_seconds: float = 10.0,
) -> float:
    """Return the learning time in minutes.

    Args:
        physical_actions: Physical actions the robot performed while learning.
        episodes: Environment set-ups (``Env.Init``).
        action_seconds: Seconds one physical action takes (the seed uses 1).
        episode_seconds: Seconds one set-up takes (the seed uses 10).

    Returns:
        ``(physical_actions * action_seconds + episodes * episode_seconds) / 60``.
    """
    return (physical_actions * action_seconds + episodes * episode_seconds) / SECONDS_PER_MINUTE
