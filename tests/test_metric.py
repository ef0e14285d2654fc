"""The seed's learning-time metric."""

from __future__ import annotations

from learner.metric import metric_minutes


def test_one_second_an_action_and_ten_an_episode_by_default() -> None:
    assert metric_minutes(50, 1) == 1.0  # 50 s + 10 s
    assert metric_minutes(12474, 2094) == (12474 + 20940) / 60  # Table 5.6's deictic column


def test_the_times_are_configurable() -> None:
    assert metric_minutes(30, 3, action_seconds=2.0, episode_seconds=100.0) == 6.0
