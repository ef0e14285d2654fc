"""deictic.speed_reference: the raw MuJoCo step that a run's timings are compared by."""

from __future__ import annotations

import pytest

from deictic.speed_reference import raw_step_microseconds


def test_the_raw_step_takes_between_a_microsecond_and_a_hundredth_of_a_second() -> None:
    assert 1.0 < raw_step_microseconds(batches=3, steps=50) < 10_000.0


@pytest.mark.parametrize(("batches", "steps"), [(0, 10), (3, 0)])
def test_no_batches_or_no_steps_is_an_error_naming_both(batches: int, steps: int) -> None:
    with pytest.raises(ValueError, match=f"got {batches} and {steps}"):
        raw_step_microseconds(batches, steps)
