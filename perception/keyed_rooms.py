"""Perception of the keyed-rooms quantities from the robot's sensors (seed 5.6).

* tile: the base RFID reader over the floor tags;
* heading: the IMU yaw, quantised to the 90-degree grid;
* paints: every head camera's pixels whose saturation and value are high enough are
  classified by hue to the nearest paint of a palette (within :data:`HUE_TOLERANCE`),
  back-projected with the median depth of their patch (the connected pixels of their
  paint: a key's faces, a plate), carried into the base frame by the head encoders
  and levelled by the IMU (:class:`perception.head_views.HeadViews`);
* keys: painted points between :data:`KEY_SPAN` heights, clustered
  (:data:`KEY_CLUSTER`; a lone point near a larger cluster of its paint is a stray of it,
  :data:`STRAY_REACH`); a key's tile is its position rounded to whole tiles;
* doors: painted points above :data:`PLATE_MIN_HEIGHT`, two plates of one colour
  flanking an opening (:mod:`perception.keyed_rooms_doors`);
* a key in the robot's bin: a connected patch of the bin camera's pixels of its paint is
  its top face, back-projected into the base frame at the patch's median depth; its centre
  and turn (a minimum-area rectangle) are the key's (:class:`BinKey`), the nearest patch
  the highest key; the bin camera's depth (its median over a spot) also gives the height
  of what lies on each of the bin's spots.

Offsets are in tile units ``(columns east, rows south)`` from the robot's tile centre,
as :mod:`worlds.grid` counts them.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import cv2
import mujoco
import numpy as np

from perception.camera import camera_points, pixel_points
from perception.errors import FeatureNotSeenError
from perception.head_views import MIN_RANGE, HeadViews
from perception.rfid import RfidReader

HEADING_TOLERANCE = 15.0
"""Largest IMU yaw error from the 90-degree grid that still reads as a heading, degrees."""
HUE_TOLERANCE = 5
"""Largest distance (OpenCV hue units, 0..179) from a paint's hue that reads as it."""
MIN_SATURATION = 128
"""Least saturation (0..255) of a painted pixel."""
MIN_VALUE = 40
"""Least value (0..255) of a painted pixel."""
KEY_SPAN = (0.15, 0.28)
"""Heights between which painted points belong to keys, metres."""
PLATE_MIN_HEIGHT = 0.3
"""Least height of painted points that belong to door plates, metres."""
KEY_DEPTH = 0.015
"""How far a key's centre lies behind the median of its visible faces, metres."""
KEY_CLUSTER = 0.12
"""Largest distance between a key's nearest point and its others, metres."""
PLATE_CLUSTER = 0.3
"""Largest distance between a plate's nearest point and its others, metres."""
MIN_POINTS = 1
"""Least points of a cluster that count as a key or a plate."""
STRAY_REACH = 0.25
"""Distance within which a cluster of one point beside a larger cluster of its paint is a
stray of that one (a one-pixel patch, in a camera that sees the key or plate small, whose
depth is some sigmas off: 10 cm along the ray at 4 m was seen), not a key or a plate of its
own, metres. Two keys of one colour stand at least 0.28 m apart (neighbouring tiles'
adjacent corners); a door's two plates 0.7 m."""
MIN_TOP_POINTS = 12
"""Least pixels of a key's top face in the bin camera's image that locate it."""


@dataclass(frozen=True)
class BinKey:
    """A key seen in the robot's bin, base frame.

    Attributes:
        top: ``(x, y, z)`` of its top face's centre, metres.
        yaw: Direction of one of its faces' normals about +z, radians.
    """

    top: tuple[float, float, float]
    yaw: float


@dataclass(frozen=True)
class Seen:
    """One painted thing the cameras see.

    Attributes:
        colour: Its paint's name.
        east: Offset of its centre east of the base origin, metres.
        north: Offset north, metres.
    """

    colour: str
    east: float
    north: float

    def tile_offset(self, tile_size: float) -> tuple[float, float]:
        """Its offset in tile units ``(columns east, rows south)``."""
        return (self.east / tile_size, -self.north / tile_size)


@dataclass(frozen=True)
class Look:
    """What the cameras see at one moment.

    Attributes:
        keys: The keys on pedestals.
        plates: The door plates.
    """

    keys: tuple[Seen, ...]
    plates: tuple[Seen, ...]


class KeyedRoomsPerception:
    """Reads the tile tag, the heading and the painted keys and plates.

    Args:
        model: The compiled scene.
        prefix: Name prefix of the robot's elements.
        cameras: Groups of camera names (without the prefix) with the ``(width, height)``
            of their sensors, pixels, and the ``(first_row, rows)`` read out of them (or
            ``None``: all); together they see all round.
        paints: OpenCV hue (0..179) of each paint name.
        tag_prefix: Site-name prefix of the floor tags.
        bin_camera: Name (without the prefix) and image ``(width, height)`` of the camera
            looking into the key bin.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        prefix: str,
        cameras: tuple[tuple[tuple[str, ...], tuple[int, int], tuple[int, int] | None], ...],
        paints: Mapping[str, int],
        tag_prefix: str,
        bin_camera: tuple[str, tuple[int, int]],
    ) -> None:
        self.views = tuple(
            HeadViews(model, prefix, names, *size, window) for names, size, window in cameras
        )
        self.bin_view = HeadViews(model, prefix, (bin_camera[0],), *bin_camera[1])
        self.tile_reader = RfidReader(model, prefix + "base_rfid_reader", prefix=tag_prefix)
        self.names = tuple(paints)
        self.hues = np.array([paints[name] for name in self.names], dtype=int)

    def close(self) -> None:
        """Free the rendering contexts."""
        for views in (*self.views, self.bin_view):
            views.close()

    def tag(self, data: mujoco.MjData) -> str:
        """Return the floor tag under the robot.

        Raises:
            FeatureNotSeenError: If no tag is within the reader's range.
        """
        tag = self.tile_reader.read(data)
        if tag is None:
            raise FeatureNotSeenError("no floor RFID tag within the base reader's range")
        return tag

    def yaw(self, data: mujoco.MjData) -> float:
        """Return the IMU yaw, radians counter-clockwise from east."""
        level = self.views[0].level(data)
        return math.atan2(level[1, 0], level[0, 0])

    def heading(self, data: mujoco.MjData) -> int:
        """Return the heading 0 N, 2 E, 4 S or 6 W from the IMU yaw.

        Raises:
            FeatureNotSeenError: If the yaw is off the 90-degree grid.
        """
        degrees = math.degrees(self.yaw(data))
        step = round(degrees / 90.0)
        if abs(degrees - 90.0 * step) > HEADING_TOLERANCE:
            raise FeatureNotSeenError(f"IMU yaw {degrees:.1f} deg is off the 90-degree grid")
        return (2 - 2 * step) % 8

    def painted(self, rgb: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The painted pixels of an image: their ``(n,)`` flat indices and paint indices."""
        hsv = cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2HSV).reshape(-1, 3)
        strong = np.flatnonzero((hsv[:, 1] >= MIN_SATURATION) & (hsv[:, 2] >= MIN_VALUE))
        distance = np.abs(hsv[strong, :1].astype(int) - self.hues)
        distance = np.minimum(distance, 180 - distance)
        labels = np.argmin(distance, axis=1)
        near = distance[np.arange(len(strong)), labels] <= HUE_TOLERANCE
        return strong[near], labels[near]

    def look(self, data: mujoco.MjData) -> Look:
        """Render every camera and return the keys and plates seen."""
        level = self.views[0].level(data)
        clouds: list[np.ndarray] = []
        labels: list[np.ndarray] = []
        for views in self.views:
            for camera in views.cameras:
                rgb, depth = views.renderer.render_rgbd(data, camera, noisy=True)
                pixels, paint = self.painted(rgb)
                if not len(pixels):
                    continue
                robust = _patch_depths(depth, pixels, paint)
                intrinsics = views.renderer.intrinsics(camera)
                cloud = pixel_points(robust, pixels, depth.shape[1], intrinsics)
                points = views.camera_pose(data, camera).apply(cloud.astype(float))
                clouds.append(points @ level.T)
                labels.append(paint)
        if not clouds:
            return Look((), ())
        points, label = np.concatenate(clouds), np.concatenate(labels)
        far = np.hypot(points[:, 0], points[:, 1]) > MIN_RANGE
        points, label = points[far], label[far]
        height = points[:, 2]
        in_keys = (height >= KEY_SPAN[0]) & (height <= KEY_SPAN[1])
        in_plates = height >= PLATE_MIN_HEIGHT
        keys, plates = [], []
        for index, name in enumerate(self.names):
            mine = label == index
            keys += _clusters(points[mine & in_keys, :2], name, KEY_CLUSTER, KEY_DEPTH)
            plates += _clusters(points[mine & in_plates, :2], name, PLATE_CLUSTER, 0.0)
        return Look(tuple(keys), tuple(plates))

    def bin_key(
        self,
        data: mujoco.MjData,
        colour: str,
        region: tuple[tuple[float, float], tuple[float, float]],
        near: tuple[float, float] | None = None,
    ) -> BinKey | None:
        """Return the key of ``colour`` the bin camera sees nearest ``near``, or the highest
        one without ``near``; ``None`` if it sees none.

        The camera looks straight down, so a key shows its top face: each connected patch
        of the paint's pixels is one key's top, back-projected at the patch's median depth
        (a depth camera's per-pixel error averages out; the outline stays sharp). The
        patch nearest the camera is the highest key.

        Args:
            data: The simulation state.
            colour: The key's paint.
            region: ``((x_low, x_high), (y_low, y_high))`` of the bin's inside, base frame,
                metres (painted points elsewhere, the robot's own, do not count).
            near: ``(x, y)`` base frame, metres: where the wanted key was set down (two
                keys of one colour tell apart by where they lie).
        """
        views = self.bin_view
        camera = views.cameras[0]
        rgb, depth = views.renderer.render_rgbd(data, camera, noisy=True)
        pixels, paint = self.painted(rgb)
        mine = pixels[paint == self.names.index(colour)]
        count, patch = _patches(depth.shape, mine)
        robust = _patch_depths(depth, mine, np.zeros(len(mine), int))
        cloud = pixel_points(robust, mine, depth.shape[1], views.renderer.intrinsics(camera))
        points = views.camera_pose(data, camera).apply(cloud.astype(float))
        (x_low, x_high), (y_low, y_high) = region
        inside = (points[:, 0] >= x_low) & (points[:, 0] <= x_high)
        inside &= (points[:, 1] >= y_low) & (points[:, 1] <= y_high)
        tops = [points[inside & (patch == k)] for k in range(1, count)]
        tops = [top for top in tops if len(top) >= MIN_TOP_POINTS]
        if not tops:
            return None
        if near is None:
            top = max(tops, key=lambda points: points[0, 2])
        else:
            top = min(tops, key=lambda points: float(np.hypot(*(points[:, :2].mean(0) - near))))
        (x, y), _, angle = cv2.minAreaRect(top[:, :2].astype(np.float32))
        return BinKey((float(x), float(y), float(top[0, 2])), math.radians(angle))

    def bin_surface(
        self, data: mujoco.MjData, spots: tuple[tuple[float, float], ...], half: float
    ) -> list[float]:
        """Return the height of what the bin camera sees over each spot (the median over
        the spot's square: the bin's floor, or the top of a key lying there), metres.

        Args:
            data: The simulation state.
            spots: ``(x, y)`` of each spot, base frame, metres.
            half: Half side of each spot's square, metres.
        """
        views = self.bin_view
        camera = views.cameras[0]
        _, depth = views.renderer.render_rgbd(data, camera, noisy=True)
        cloud = camera_points(depth, views.renderer.intrinsics(camera)).reshape(-1, 3)
        points = views.camera_pose(data, camera).apply(cloud.astype(float))
        heights = []
        for x, y in spots:
            over = (np.abs(points[:, 0] - x) <= half) & (np.abs(points[:, 1] - y) <= half)
            heights.append(float(np.median(points[over, 2])) if over.any() else -math.inf)
        return heights


def _patches(shape: tuple[int, int], pixels: np.ndarray) -> tuple[int, np.ndarray]:
    """Connected patches (8-neighbours) of ``pixels`` (flat indices into an image of
    ``shape``): their count plus one and each pixel's patch number (from 1), shape (n,)."""
    mask = np.zeros(shape[0] * shape[1], np.uint8)
    mask[pixels] = 1
    count, patches = cv2.connectedComponents(mask.reshape(shape), connectivity=8)
    return count, patches.reshape(-1)[pixels]


def _patch_depths(depth: np.ndarray, pixels: np.ndarray, paint: np.ndarray) -> np.ndarray:
    """The median depth (metres) of each painted pixel's patch (its connected pixels of its
    paint), shape (n,): a depth camera's per-pixel error averages out over a key's or a
    plate's patch, whose outline in the image stays sharp."""
    values = depth.reshape(-1)[pixels]
    robust = np.empty(len(pixels), np.float32)
    for index in np.unique(paint):
        mine = paint == index
        count, patch = _patches(depth.shape, pixels[mine])
        medians = np.zeros(count, np.float32)
        for k in range(1, count):
            medians[k] = np.median(values[mine][patch == k])
        robust[mine] = medians[patch]
    return robust


def _clusters(flat: np.ndarray, colour: str, radius: float, depth: float) -> list[Seen]:
    """Group ``(n, 2)`` points into clusters around the nearest point left: each at its
    median moved ``depth`` metres away from the robot (the visible faces face it); a
    cluster of one point within :data:`STRAY_REACH` of a larger one is left out."""
    flat = flat[np.argsort(np.hypot(flat[:, 0], flat[:, 1]), kind="stable")]
    middles, sizes = [], []
    while len(flat):
        close = np.hypot(*(flat - flat[0]).T) < radius
        if close.sum() >= MIN_POINTS:
            middles.append(np.median(flat[close], axis=0))
            sizes.append(int(close.sum()))
        flat = flat[~close]
    found = []
    for middle, size in zip(middles, sizes, strict=True):
        larger = [other for other, count in zip(middles, sizes, strict=True) if count > size]
        if size == 1 and any(math.dist(middle, other) < STRAY_REACH for other in larger):
            continue
        middle = middle + depth * middle / np.linalg.norm(middle)
        found.append(Seen(colour, float(middle[0]), float(middle[1])))
    return found
