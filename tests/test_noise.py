"""robot_model.noise: seeded sensor noise of the stated magnitudes, in force only when asked."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robot_model.noise import NoiseError, NoiseSpec, SensorNoise, active, sensing


def test_encoders_read_whole_counts_of_the_stated_resolution() -> None:
    noise = SensorNoise(np.random.default_rng(0))
    count = 2 * math.pi / 4096
    assert noise.encoder(10.5 * count) == pytest.approx(10 * count)
    assert noise.encoder(-0.5 * count) == pytest.approx(-count)


def test_range_noise_has_the_stated_spread_and_a_miss_stays_a_miss() -> None:
    noise = SensorNoise(np.random.default_rng(1))
    readings = np.array([noise.range(2.0) for _ in range(4000)])
    assert abs(readings.mean() - 2.0) < 0.002
    assert readings.std() == pytest.approx(0.02, rel=0.05)
    assert noise.range(-1.0) == -1.0


def test_the_heading_error_drifts_with_simulated_time_until_corrected_or_restarted() -> None:
    spec = NoiseSpec(gyro_bias=0.01, gyro_noise_density=0.0)
    noise = SensorNoise(np.random.default_rng(2), spec)
    assert noise.imu_heading_error(5.0) == 0.0
    assert noise.imu_heading_error(105.0) == pytest.approx(100 * noise.gyro_bias)
    noise.correct_heading(noise.heading_error)
    assert noise.imu_heading_error(105.0) == pytest.approx(0.0)
    noise.imu_heading_error(205.0)
    noise.restart()
    assert noise.imu_heading_error(0.0) == 0.0


def test_images_get_pixel_noise_growing_with_depth() -> None:
    noise = SensorNoise(np.random.default_rng(3))
    grey = np.full((60, 80, 3), 128, np.uint8)
    assert noise.rgb(grey).astype(float).std() == pytest.approx(2.0, rel=0.1)
    near, far = (
        noise.depth(np.full((60, 80), 1.0, np.float32)),
        noise.depth(np.full((60, 80), 4.0, np.float32)),
    )
    assert near.dtype == np.float32
    assert near.std() == pytest.approx(0.018, rel=0.1)
    assert far.std() == pytest.approx(0.021, rel=0.1)


def test_the_same_seed_gives_bit_identical_readings() -> None:
    first, second = (SensorNoise(np.random.default_rng(7)) for _ in range(2))
    image = np.full((8, 8, 3), 200, np.uint8)
    assert np.array_equal(first.rgb(image), second.rgb(image))
    assert first.range(1.0) == second.range(1.0)


def test_noise_is_in_force_only_inside_sensing() -> None:
    noise = SensorNoise(np.random.default_rng(4))
    assert active() is None
    with sensing(noise):
        assert active() is noise
    assert active() is None


def test_a_negative_magnitude_is_refused() -> None:
    with pytest.raises(NoiseError, match="range_sigma"):
        NoiseSpec(range_sigma=-0.1)
