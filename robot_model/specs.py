"""Physical parameters of the robot, in one place (SI units: m, kg, s, rad, N, N m).

The MJCF file ``robot.xml`` is the source the simulator reads; the constants here are the values
the controllers rely on, and ``tests/test_robot_model.py`` checks that both agree.
"""

TILE_SIZE: float = 1.0
"""Edge length of one square floor tile, in metres."""

WHEEL_RADIUS: float = 0.09
"""Radius of each drive wheel, in metres."""

ROLLING_RADIUS: float = 0.089987
"""Loaded rolling radius of the wheels (centre travel per radian), in metres.

Measured with ``skills.base.calibration.calibrate_rolling_radius`` (range finder against a wall); it
is 13 micrometres less than ``WHEEL_RADIUS`` because the tyres sink into the floor under load.
"""

WHEEL_TRACK: float = 0.36
"""Distance between the two drive wheel contact points, in metres."""

FOOTPRINT_RADIUS: float = 0.28
"""Radius of the circle containing the base and its bumper ring seen from above, in metres."""

RANGEFINDER_RADIUS: float = 0.245
"""Distance from the base centre to each range finder along its ray, in metres."""

RANGEFINDER_NAMES: tuple[str, ...] = (
    "range_front",
    "range_front_left",
    "range_left",
    "range_back_left",
    "range_back",
    "range_back_right",
    "range_right",
    "range_front_right",
)
"""Range finder sensor names, counter-clockwise from the front, 45 degrees apart."""

FRONT_RANGEFINDER: int = 0
"""Index in ``RANGEFINDER_NAMES`` of the range finder looking straight ahead."""

BACK_RANGEFINDER: int = 4
"""Index in ``RANGEFINDER_NAMES`` of the range finder looking straight back."""

BUMPER_NAMES: tuple[str, ...] = tuple(name.replace("range", "bumper") for name in RANGEFINDER_NAMES)
"""Bumper touch sensor names, counter-clockwise from the front, 45 degrees apart."""

FINGERTIP_NAMES: tuple[str, ...] = (
    "left_fingertip_a",
    "left_fingertip_b",
    "right_fingertip_a",
    "right_fingertip_b",
)
"""Fingertip touch sensor names."""

TOTAL_MASS: float = 52.1
"""Mass of the whole robot, in kilograms."""

MAX_WHEEL_SPEED: float = 17.0
"""Wheel velocity command limit, in rad/s (1.53 m/s at the rim)."""

MAX_WHEEL_TORQUE: float = 15.0
"""Wheel actuator torque limit, in N m."""

TORSO_LIFT_RANGE: tuple[float, float] = (0.0, 0.7)
"""Travel of the torso lift joint, in metres; the shoulders sit 0.55 m above the floor at 0."""

ARM_JOINT_SUFFIXES: tuple[str, ...] = (
    "shoulder_pitch",
    "shoulder_roll",
    "shoulder_yaw",
    "elbow",
    "forearm_roll",
    "wrist_pitch",
    "wrist_roll",
)
"""Joint names of one arm, from the shoulder outward, without the ``left_``/``right_`` prefix."""

ARM_TUCKED_POSE: tuple[float, ...] = (0.7, 0.0, 0.0, -2.3, 0.0, -1.5, 0.0)
"""Arm joint angles, in radians, that fold each hand inside the footprint while driving."""

GRIPPER_OPEN: float = 0.04
"""Finger travel of an open gripper (each finger), in metres."""

DRIVE_MAX_SPEED: float = 1.5
"""Cruise speed limit of the drive skill, in m/s."""

DRIVE_MAX_ACCELERATION: float = 2.5
"""Acceleration limit of the drive skill, in m/s^2."""

DRIVE_MAX_JERK: float = 15.0
"""Jerk limit of the drive skill, in m/s^3."""

TURN_MAX_RATE: float = 3.0
"""Yaw rate limit of the turn skill, in rad/s."""

TURN_MAX_ACCELERATION: float = 6.0
"""Yaw acceleration limit of the turn skill, in rad/s^2."""

TURN_MAX_JERK: float = 40.0
"""Yaw jerk limit of the turn skill, in rad/s^3."""

ACCENT_RGB: tuple[float, float, float] = (0.15, 0.45, 0.80)
"""Colour of the robot's ``accent`` paint (shoulder, elbow and wrist spheres), RGB 0..1: a
scene's colour code keeps clear of its hue, since the head camera sees the hands."""
