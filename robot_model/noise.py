"""The robot's sensor noise: one seeded model applied where sensors are read.

MuJoCo's sensors are ideal. A :class:`SensorNoise` turns each reading into what a real
sensor of the stated datasheet magnitudes (:class:`NoiseSpec`, docs/noise.md) would
report: wheel encoders quantised to their counts, an IMU whose heading drifts with its
gyro's bias and white noise, range finders with Gaussian error, RGB and depth images
with pixel noise, joint encoders of the arms, head, torso and grippers with output
noise and quantisation, and fingertip touch sensors with Gaussian force noise. Every
draw comes from the model's own :class:`numpy.random.Generator`, in reading order, so a
run is bit-identical for a given seed.

The sensor-read layer (``skills.base.io.BaseIO``, ``skills.arm.io.ArmIO``,
``perception.camera.CameraRenderer``, the camera chains' encoders
(``perception.kinematics.encoder_readings``) and the head views' IMU levelling) asks
:func:`active` for the model in force; the physics env makes its model active with
:func:`sensing` while it runs a reset, an action or a perception, and ``None`` (ideal
sensors) is the default everywhere else.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass

import numpy as np


class NoiseError(ValueError):
    """A noise magnitude out of range."""


@dataclass(frozen=True)
class NoiseSpec:
    """Noise magnitudes of the robot's sensors (sources in docs/noise.md).

    Attributes:
        encoder_counts: Wheel encoder counts per revolution.
        gyro_bias: Standard deviation of the gyro's yaw-rate bias left after start-up
            calibration, rad/s (drawn once per run).
        gyro_noise_density: Yaw-rate white noise density, rad/s/sqrt(Hz); integrated
            it is the heading's angle random walk.
        range_sigma: Standard deviation of a range finder reading, metres.
        rgb_sigma: Standard deviation of an RGB pixel value, 8-bit digital numbers.
        depth_sigma: Standard deviation of a depth pixel, metres (a time-of-flight
            depth camera's random error).
        depth_sigma_relative: Further standard deviation per metre of depth, a fraction.
        joint_encoder_counts: Counts per revolution of a joint's absolute encoder (arms,
            head, and the drive screws of the torso lift and the grippers).
        joint_encoder_sigma: Standard deviation of a joint encoder's output noise, rad.
        joint_encoder_samples: Encoder samples averaged into one reading (the encoder's
            sampling rate over a control period).
        screw_lead: Travel per turn of the screws driving the torso lift and the
            gripper fingers, metres (their encoders turn with the screw).
        touch_sigma: Standard deviation of a fingertip force reading, newtons.
    """

    encoder_counts: int = 4096
    gyro_bias: float = math.radians(2.0 / 3600.0)
    gyro_noise_density: float = math.radians(0.014)
    range_sigma: float = 0.02
    rgb_sigma: float = 2.0
    depth_sigma: float = 0.017
    depth_sigma_relative: float = 0.001
    joint_encoder_counts: int = 16384
    joint_encoder_sigma: float = math.radians(0.06)
    joint_encoder_samples: int = 100
    screw_lead: float = 0.004
    touch_sigma: float = 1.0 / 320.0

    def __post_init__(self) -> None:
        for name in ("encoder_counts", "joint_encoder_counts", "joint_encoder_samples"):
            if getattr(self, name) < 1:
                raise NoiseError(f"{name} must be positive, got {getattr(self, name)}")
        if self.screw_lead <= 0:
            raise NoiseError(f"screw_lead must be positive, got {self.screw_lead}")
        for name in (
            "gyro_bias",
            "gyro_noise_density",
            "range_sigma",
            "rgb_sigma",
            "depth_sigma",
            "depth_sigma_relative",
            "joint_encoder_sigma",
            "touch_sigma",
        ):
            if getattr(self, name) < 0:
                raise NoiseError(f"{name} must not be negative, got {getattr(self, name)}")


DATASHEET = NoiseSpec()
"""The default magnitudes, close to the datasheets cited in docs/noise.md."""


class SensorNoise:
    """The noise of one robot's sensors over one run.

    The IMU's heading error integrates the gyro's yaw-rate error over simulated time:
    a constant bias (drawn once) plus white noise. :meth:`correct_heading` is the
    IMU's heading reset, by which the robot's localisation removes an error it has
    measured against landmarks; :meth:`restart` starts the heading reference afresh
    when the robot is put down at a known pose (an episode's reset).

    Args:
        rng: The run's generator.
        spec: The magnitudes.
    """

    def __init__(self, rng: np.random.Generator, spec: NoiseSpec = DATASHEET) -> None:
        self.rng = rng
        self.spec = spec
        self.gyro_bias = float(rng.normal(0.0, spec.gyro_bias))
        self.heading_error = 0.0
        """The IMU's heading error now, radians (true heading + error is reported)."""
        self._time: float | None = None
        self._blind_in: int | None = None
        self._misread = False

    def blind(self, frames_ahead: int = 0) -> None:
        """Fault: the camera frame ``frames_ahead`` frames from now comes out black
        (a covered lens); its depth reads nothing (0 m)."""
        self._blind_in = frames_ahead

    def misread_next_tag(self) -> None:
        """Fault: the next RFID read that finds a tag reports another tag of the reader
        (or no tag, if the reader knows no other)."""
        self._misread = True

    def fault_pending(self) -> bool:
        """Whether an armed sensor fault has not struck yet."""
        return self._blind_in is not None or self._misread

    def clear_faults(self) -> None:
        """Disarm the sensor faults that have not struck."""
        self._blind_in, self._misread = None, False

    def rfid(self, value: str | None, values: list[str]) -> str | None:
        """Return what an RFID reader reports when it reads ``value`` among ``values``."""
        if value is None or not self._misread:
            return value
        self._misread = False
        others = [v for v in values if v != value]
        return others[int(self.rng.integers(len(others)))] if others else None

    def frame(self, rgb: np.ndarray, depth: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Return one camera frame's noisy ``(rgb, depth)`` (or a blinded frame)."""
        if self._blind_in is not None:
            self._blind_in -= 1
            if self._blind_in < 0:
                self._blind_in = None
                return np.zeros_like(rgb), np.zeros_like(depth)
        return self.rgb(rgb), self.depth(depth)

    def restart(self) -> None:
        """Start the heading reference afresh (the robot was put down at a known pose)."""
        self.heading_error = 0.0
        self._time = None

    def encoder(self, angle: float) -> float:
        """Return an encoder angle quantised to whole counts, radians."""
        count = 2.0 * math.pi / self.spec.encoder_counts
        return math.floor(angle / count) * count

    def joint_encoder(self, position: np.ndarray, prismatic: np.ndarray) -> np.ndarray:
        """Return joint encoder readings: the mean of ``spec.joint_encoder_samples``
        samples, each with output noise and quantised to whole counts.

        Args:
            position: True joint positions, shape (n,): radians for a hinge, metres for
                a slide.
            prismatic: Shape (n,) booleans, True where the joint slides; a slide's encoder
                turns with its drive screw (``spec.screw_lead`` per turn).

        Returns:
            The readings, shape (n,), in the joints' units.
        """
        spec = self.spec
        scale = np.where(prismatic, spec.screw_lead / (2.0 * math.pi), 1.0)
        count = 2.0 * math.pi / spec.joint_encoder_counts
        samples = spec.joint_encoder_samples
        noise = self.rng.normal(0.0, spec.joint_encoder_sigma / count, (*position.shape, samples))
        counts = np.rint((position / scale / count)[..., None] + noise)
        return np.add.reduce(counts, -1) / samples * count * scale  # mean()'s arithmetic

    def slide_encoder(self, position: float) -> float:
        """Return one slide joint's encoder reading: :meth:`joint_encoder` of ``[position]``
        with ``prismatic`` True, in the same arithmetic and draws, without the arrays.

        Args:
            position: The true slide position, metres.

        Returns:
            The reading, metres.
        """
        spec = self.spec
        scale = spec.screw_lead / (2.0 * math.pi)
        count = 2.0 * math.pi / spec.joint_encoder_counts
        samples = spec.joint_encoder_samples
        noise = self.rng.normal(0.0, spec.joint_encoder_sigma / count, samples)
        counts = np.rint(position / scale / count + noise)
        return float(np.add.reduce(counts)) / samples * count * scale

    def touch(self, forces: np.ndarray) -> np.ndarray:
        """Return fingertip force readings of ``forces`` (shape (n,), newtons), each with
        Gaussian noise, never below 0."""
        noise = self.rng.normal(0.0, self.spec.touch_sigma, forces.shape)
        return np.maximum(forces + noise, 0.0)

    def imu_heading_error(self, time: float) -> float:
        """Advance the heading error to simulated ``time`` (seconds) and return it, radians."""
        elapsed = 0.0 if self._time is None else max(0.0, time - self._time)
        self._time = time
        if elapsed > 0.0:
            walk = self.spec.gyro_noise_density * math.sqrt(elapsed)
            self.heading_error += self.gyro_bias * elapsed + walk * float(self.rng.normal())
        return self.heading_error

    def correct_heading(self, error: float) -> None:
        """Remove a measured heading error (radians) from the IMU's output."""
        self.heading_error -= error

    def range(self, reading: float) -> float:
        """Return a noisy range finder reading, metres; ``-1`` (no hit) stays ``-1``."""
        if reading < 0.0:
            return reading
        return max(0.0, reading + float(self.rng.normal(0.0, self.spec.range_sigma)))

    def rgb(self, image: np.ndarray) -> np.ndarray:
        """Return a ``(h, w, 3)`` uint8 image with Gaussian pixel noise, clipped to 0..255."""
        noisy = self.rng.standard_normal(image.shape)  # in place: a frame is 0.5 M pixels
        noisy *= self.spec.rgb_sigma
        noisy += image
        np.rint(noisy, out=noisy)
        np.clip(noisy, 0, 255, out=noisy)
        return noisy.astype(np.uint8)

    def depth(self, image: np.ndarray) -> np.ndarray:
        """Return a ``(h, w)`` float32 depth image (metres) with pixel noise growing with depth."""
        sigma = self.spec.depth_sigma_relative * image
        sigma += self.spec.depth_sigma
        noisy = self.rng.standard_normal(image.shape, dtype=np.float32)
        noisy *= sigma
        noisy += image
        return np.maximum(noisy, 0.0, out=noisy)


_ACTIVE: ContextVar[SensorNoise | None] = ContextVar("sensor_noise", default=None)


def active() -> SensorNoise | None:
    """Return the noise model in force (``None``: ideal sensors)."""
    return _ACTIVE.get()


@contextmanager
def sensing(noise: SensorNoise | None) -> Iterator[None]:
    """Make ``noise`` the model in force while the block runs."""
    token = _ACTIVE.set(noise)
    try:
        yield
    finally:
        _ACTIVE.reset(token)


def joint_readings(position: np.ndarray, prismatic: np.ndarray) -> np.ndarray:
    """Return joint encoder readings of ``position`` (shape (n,); radians for a hinge,
    metres where ``prismatic``) as the sensors in force report them."""
    model = active()
    return position if model is None else model.joint_encoder(position, prismatic)


def slide_reading(position: float) -> float:
    """Return a slide joint's encoder reading of ``position`` (metres) as the sensors in
    force report it."""
    model = active()
    return position if model is None else model.slide_encoder(position)


def touch_readings(forces: np.ndarray) -> np.ndarray:
    """Return fingertip force readings of ``forces`` (shape (n,), newtons) as the
    sensors in force report them."""
    model = active()
    return forces if model is None else model.touch(forces)


def yaw_rotation(angle: float) -> np.ndarray:
    """Return the ``(3, 3)`` rotation about the vertical by ``angle`` radians."""
    cos, sin = math.cos(angle), math.sin(angle)
    return np.array([[cos, -sin, 0.0], [sin, cos, 0.0], [0.0, 0.0, 1.0]])
