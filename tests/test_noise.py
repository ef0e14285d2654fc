"""robot_model.noise: seeded sensor noise of the stated magnitudes, in force only when asked."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from robot_model.noise import (
    NoiseError,
    NoiseSpec,
    SensorNoise,
    active,
    joint_readings,
    sensing,
    slide_reading,
    touch_readings,
)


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


def test_one_joint_encoder_sample_reads_whole_counts_with_the_stated_output_noise() -> None:
    noise = SensorNoise(np.random.default_rng(5), NoiseSpec(joint_encoder_samples=1))
    count = 2 * math.pi / 16384
    hinges = noise.joint_encoder(np.full(4000, 0.5), np.zeros(4000, dtype=bool))
    np.testing.assert_allclose(hinges / count, np.rint(hinges / count), atol=1e-9)
    assert hinges.std() == pytest.approx(math.hypot(math.radians(0.06), count / 12**0.5), rel=0.1)
    assert abs(hinges.mean() - 0.5) < 1e-4


def test_a_joint_reading_averages_its_samples() -> None:
    noise = SensorNoise(np.random.default_rng(10))
    hinges = noise.joint_encoder(np.full(4000, 0.5), np.zeros(4000, dtype=bool))
    single = math.hypot(math.radians(0.06), 2 * math.pi / 16384 / 12**0.5)
    assert hinges.std() == pytest.approx(single / 10, rel=0.1)
    assert abs(hinges.mean() - 0.5) < 1e-5


def test_a_sliding_joint_reads_the_counts_of_its_drive_screw() -> None:
    spec = NoiseSpec(joint_encoder_sigma=0.0)
    noise = SensorNoise(np.random.default_rng(6), spec)
    step = spec.screw_lead / spec.joint_encoder_counts
    reading = noise.joint_encoder(np.array([10.4 * step, 0.2]), np.array([True, False]))
    assert reading[0] == pytest.approx(10 * step)
    assert reading[1] == pytest.approx(round(0.2 / (2 * math.pi / 16384)) * 2 * math.pi / 16384)


def test_a_slide_reading_is_the_joint_reading_of_one_slide_bit_for_bit() -> None:
    spec = NoiseSpec()
    values = np.random.default_rng(11).uniform(-0.05, 0.1, 300)
    counts = np.arange(-150, 150) * (spec.screw_lead / spec.joint_encoder_counts)
    vector, scalar = SensorNoise(np.random.default_rng(12)), SensorNoise(np.random.default_rng(12))
    for position in (*values, *counts):
        expected = vector.joint_encoder(np.array([position]), np.ones(1, dtype=bool))
        reading = scalar.slide_encoder(float(position))
        assert type(reading) is float
        assert expected.tobytes() == np.array([reading]).tobytes()
    assert vector.rng.bit_generator.state == scalar.rng.bit_generator.state
    assert slide_reading(0.25) == 0.25
    with sensing(SensorNoise(np.random.default_rng(13))):
        assert slide_reading(0.25) != 0.25


def test_fingertip_forces_get_the_stated_noise_and_never_read_below_zero() -> None:
    noise = SensorNoise(np.random.default_rng(8))
    pressed = noise.touch(np.full(4000, 2.0))
    assert pressed.std() == pytest.approx(1 / 320, rel=0.1)
    assert noise.touch(np.zeros(4000)).min() == 0.0


def test_joint_and_touch_readings_are_exact_without_noise_and_noisy_inside_sensing() -> None:
    position, forces = np.array([0.3, 0.01]), np.array([0.0, 1.5])
    prismatic = np.array([False, True])
    assert joint_readings(position, prismatic) is position
    assert touch_readings(forces) is forces
    with sensing(SensorNoise(np.random.default_rng(9))):
        noisy = joint_readings(position, prismatic)
        pressed = touch_readings(forces)
    assert not np.array_equal(noisy, position)
    np.testing.assert_allclose(noisy, position, atol=0.005)
    assert pressed[1] != 1.5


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


def test_a_pixel_is_its_ideal_value_plus_the_next_normal_draws_of_the_generator() -> None:
    noise = SensorNoise(np.random.default_rng(4))
    draws = copy.deepcopy(noise.rng)
    image = np.random.default_rng(5).integers(0, 256, (30, 40, 3)).astype(np.uint8)
    depth = np.linspace(0.0, 6.0, 30 * 40, dtype=np.float32).reshape(30, 40)
    rgb, noisy_depth = noise.rgb(image), noise.depth(depth)
    expected_rgb = np.clip(np.rint(image + draws.normal(0.0, 2.0, image.shape)), 0, 255)
    sigma = np.float32(0.017) + np.float32(0.001) * depth
    expected_depth = depth + sigma * draws.standard_normal(depth.shape, dtype=np.float32)
    assert np.array_equal(rgb, expected_rgb.astype(np.uint8))  # 0 and 255 clipped too
    assert np.array_equal(noisy_depth, np.maximum(expected_depth, 0.0))
    assert noise.rng.bit_generator.state == draws.bit_generator.state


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
    with pytest.raises(NoiseError, match="joint_encoder_counts"):
        NoiseSpec(joint_encoder_counts=0)
    with pytest.raises(NoiseError, match="joint_encoder_samples"):
        NoiseSpec(joint_encoder_samples=0)
    with pytest.raises(NoiseError, match="screw_lead"):
        NoiseSpec(screw_lead=0.0)
