"""Tests of the rolling-radius calibration against a wall."""

import pytest

from robot_model.specs import ROLLING_RADIUS, WHEEL_RADIUS
from skills.base.calibration import CalibrationError, calibrate_rolling_radius
from tests.conftest import make_base


@pytest.mark.parametrize(("tile", "distance"), [((0, 0), 3.0), ((0, 4), -3.0)])
def test_calibration_against_a_wall_reproduces_the_documented_rolling_radius(
    tile: tuple[int, int], distance: float
) -> None:
    base = make_base(cols=1, rows=6, tile=tile, heading_deg=90.0, outer_walls=True)
    radius = calibrate_rolling_radius(base.runner, base.odometry, distance)
    assert radius == pytest.approx(ROLLING_RADIUS, abs=2e-6)
    assert radius < WHEEL_RADIUS


def test_calibration_without_a_wall_in_front_raises() -> None:
    base = make_base(cols=1, rows=3, tile=(0, 0), heading_deg=90.0)
    with pytest.raises(CalibrationError):
        calibrate_rolling_radius(base.runner, base.odometry, 1.0)
