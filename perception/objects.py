"""The manipulation object detector: boxes on a work surface, their stacks and free places.

One head RGB-D frame (:class:`perception.levelled_camera.LevelledCamera`: encoders,
forward kinematics, IMU levelling) is segmented with OpenCV:

* **foreground by depth**: a pixel belongs to an object when its point stands more
  than :data:`SURFACE_CLEARANCE` above the work surface inside the work region;
* **identity by colour**: each object has a printed colour of the scene's legend (a
  saturated hue, :class:`ColourLegend`); a foreground pixel takes the legend colour
  of the nearest hue within :data:`HUE_TOLERANCE`; each colour mask is opened
  morphologically (blended edge pixels drop out); the regions of one colour are one
  object (``one_per_colour``) or each region is one (objects of one colour must then
  not touch).

Each object is measured as an upright box: its top is the highest point, its bottom
the lowest visible point; its footprint (centre, size, yaw) is the minimum-area
rectangle (``cv2.minAreaRect``) of its top face's points, or, for an object whose top
is covered, of all its visible points, completed away from the camera to a square.
:func:`build_stacks` groups objects by height and footprint overlap, and
:func:`free_places` says which candidate places no object covers.

Tolerances (noise-free renders of 320 x 240 pixels at about 0.6 m; stated once here):
position :data:`POSITION_TOLERANCE`, size :data:`SIZE_TOLERANCE`, yaw
:data:`YAW_TOLERANCE`, stacking gap :data:`SUPPORT_GAP`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

import cv2
import mujoco
import numpy as np

from perception.levelled_camera import Capture, LevelledCamera

POSITION_TOLERANCE = 0.008
"""Largest error of a perceived object centre (top visible), metres."""
SIZE_TOLERANCE = 0.008
"""Largest error of a perceived full extent of an object, metres."""
YAW_TOLERANCE = np.deg2rad(8.0)
"""Largest error of a perceived yaw (top visible), radians."""
SUPPORT_GAP = 0.012
"""Largest gap between an object's bottom and its support's top, metres."""
COVERED_TOP_SLACK = 0.006
"""Further gap allowed under a support whose top is covered, metres: its top is then
its highest side pixels, below the blended boundary line the colour masks' opening
drops (a block 12.1 mm above a covered block it stood on was seen loose)."""
SURFACE_CLEARANCE = 0.004
"""Points less than this above the work surface are the surface, metres."""
TOP_BAND = 0.005
"""Points within this of an object's top (its highest points but the stray ones) are its top
face, metres."""
HUE_TOLERANCE = 6
"""Largest distance of a pixel's hue from a legend hue (OpenCV units, 0..179)."""
MIN_SATURATION = 150
"""Least saturation of an object's pixel (OpenCV units, 0..255)."""
LEVEL_NORMAL = np.deg2rad(15.0)
"""Largest tilt of a surface normal from vertical on a top face, radians."""
STRAY_PIXELS = 3
"""Highest points of an object's pixels passed over in finding its top: at an occluder's
edge a pixel blends the object's colour with the occluder's (a dark red on the black
fingertip in front of a red tag) and, with the occluder's depth, would lift the top."""
MIN_PIXELS = 6
"""Fewest pixels of a region that make an object."""
_OPENING = np.ones((3, 3), np.uint8)
"""Morphological opening of each colour mask: it removes the one-pixel lines where the
edge between two objects blends their colours into a third legend hue."""
MIN_TOP_PIXELS = 6
"""Fewest top-face pixels that measure the footprint from the top."""


@dataclass(frozen=True)
class ColourLegend:
    """The printed colours that name the objects: name -> RGB in ``[0, 1]``.

    Args:
        colours: Object name -> ``(r, g, b)``; every colour must be saturated and the
            hues at least ``2 * HUE_TOLERANCE`` apart.

    Raises:
        ValueError: If a colour is too pale or two hues are too close.
    """

    colours: Mapping[str, tuple[float, float, float]]

    def __post_init__(self) -> None:
        hues = self.hues
        for name, (_, saturation) in hues.items():
            if saturation < MIN_SATURATION + 20:
                raise ValueError(f"colour of {name!r} is too pale (saturation {saturation})")
        names = list(hues)
        for i, first in enumerate(names):
            for second in names[i + 1 :]:
                if hue_distance(hues[first][0], hues[second][0]) < 2 * HUE_TOLERANCE:
                    raise ValueError(f"colours of {first!r} and {second!r} are too alike")

    @property
    def hues(self) -> dict[str, tuple[int, int]]:
        """Name -> ``(hue, saturation)`` in OpenCV units."""
        return {name: hue_and_saturation(rgb) for name, rgb in self.colours.items()}


def hue_and_saturation(rgb: Sequence[float]) -> tuple[int, int]:
    """Return the ``(hue, saturation)`` of an RGB colour (0..1) in OpenCV units."""
    pixel = np.array([[[round(255 * c) for c in rgb[:3]]]], dtype=np.uint8)
    hue, saturation, _ = cv2.cvtColor(pixel, cv2.COLOR_RGB2HSV)[0, 0]
    return int(hue), int(saturation)


def hue_distance(first: np.ndarray | int, second: np.ndarray | int) -> np.ndarray | int:
    """Return the circular distance between OpenCV hues (period 180)."""
    difference = np.abs(np.asarray(first, dtype=int) - np.asarray(second, dtype=int)) % 180
    return np.minimum(difference, 180 - difference)


def spread_colours(
    count: int, avoid: Sequence[float] | None = None
) -> list[tuple[float, float, float]]:
    """Return ``count`` fully saturated RGB colours with evenly spread hues.

    Args:
        count: How many colours.
        avoid: An RGB colour (0..1) the camera also sees near the objects (the robot's
            own paint): the spread is turned so that its hue lies midway between two of
            the colours, as far from both as the spread allows. ``None``: hue 0 first.

    Raises:
        ValueError: If more colours are asked for than :data:`HUE_TOLERANCE` separates.
    """
    if count > 180 // (2 * HUE_TOLERANCE + 2):
        raise ValueError(f"at most {180 // (2 * HUE_TOLERANCE + 2)} colours, asked for {count}")
    start = 0.0 if avoid is None else hue_and_saturation(avoid)[0] + 90 / count
    colours = []
    for index in range(count):
        hue = round(start + 180 * index / count) % 180
        hsv = np.array([[[hue, 255, 230]]], dtype=np.uint8)
        rgb = cv2.cvtColor(hsv, cv2.COLOR_HSV2RGB)[0, 0] / 255.0
        colours.append(tuple(float(c) for c in rgb))
    return colours


@dataclass(frozen=True)
class SeenObject:
    """One object as the camera sees it, in the levelled base frame.

    Attributes:
        name: The legend name of its colour.
        position: ``(3,)`` centre of its box, metres.
        half_size: ``(3,)`` half extents: along ``yaw``, across it, and up, metres.
        yaw: Direction of its narrower horizontal axis, radians in ``[-pi/2, pi/2)``.
        top_visible: Whether its top face was seen (else the footprint is completed).
        pixels: Pixels it covers.
        clipped: Whether its pixels reach the image's left or right edge (part of it may
            lie outside the view, so its measure may be short).
    """

    name: str
    position: np.ndarray
    half_size: np.ndarray
    yaw: float
    top_visible: bool
    pixels: int
    clipped: bool = False

    @property
    def top(self) -> float:
        """Height of its top, metres."""
        return float(self.position[2] + self.half_size[2])

    @property
    def bottom(self) -> float:
        """Height of its bottom, metres."""
        return float(self.position[2] - self.half_size[2])

    def covers(self, point: np.ndarray, margin: float = 0.0) -> bool:
        """Whether the horizontal ``point`` lies in its footprint grown by ``margin`` m."""
        offset = np.asarray(point, dtype=float)[:2] - self.position[:2]
        cos, sin = np.cos(self.yaw), np.sin(self.yaw)
        along, across = cos * offset[0] + sin * offset[1], -sin * offset[0] + cos * offset[1]
        return bool(
            abs(along) <= self.half_size[0] + margin and abs(across) <= self.half_size[1] + margin
        )


@dataclass(frozen=True)
class WorkRegion:
    """The work surface in the levelled base frame.

    Attributes:
        height: Height of the surface, metres.
        x_range: ``(near, far)`` extent along +x, metres.
        y_range: ``(right, left)`` extent along +y, metres.
    """

    height: float
    x_range: tuple[float, float]
    y_range: tuple[float, float]


class ObjectDetector:
    """Finds the legend's objects on a work surface in one camera's frame.

    Args:
        camera: The levelled camera (the robot's head RGB-D camera).
        legend: The objects' colours.
        region: The work surface.
        one_per_colour: Each legend colour names one object (its regions are merged);
            else each connected region of a colour is an object.
    """

    def __init__(
        self,
        camera: LevelledCamera,
        legend: ColourLegend,
        region: WorkRegion,
        one_per_colour: bool = True,
    ) -> None:
        self.camera = camera
        self.one_per_colour = one_per_colour
        self.legend = legend
        self.region = region
        hues = legend.hues
        self._names = list(hues)
        distances = hue_distance(
            np.arange(180)[:, None], np.array([hues[name][0] for name in self._names])[None]
        )
        nearest = np.argmin(distances, axis=1)
        close = distances[np.arange(180), nearest] <= HUE_TOLERANCE
        self._hue_labels = np.where(close, nearest, -1)
        """Legend index of each OpenCV hue 0..179 (``-1``: no legend colour)."""

    def close(self) -> None:
        """Free the camera's rendering context."""
        self.camera.close()

    def detect(self, data: mujoco.MjData) -> list[SeenObject]:
        """Render the camera and return every legend object it sees, by name order."""
        return self.measure(self.camera.capture(data))

    def measure(self, capture: Capture) -> list[SeenObject]:
        """Return every legend object in ``capture``, by name order.

        Only the bounding box of the foreground is segmented further.
        """
        foreground = self._foreground(capture)
        rows, columns = np.nonzero(foreground.any(axis=1))[0], np.nonzero(foreground.any(axis=0))[0]
        if not len(rows):
            return []
        box = (slice(rows[0], rows[-1] + 2), slice(columns[0], columns[-1] + 2))
        points = capture.points[box]
        labels = self._label_pixels(capture.rgb[box], foreground[box])
        normals = surface_normals(points)
        found = []
        for index, name in enumerate(self._names):
            mask = (labels == index).astype(np.uint8)
            if not mask.any():
                continue
            mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, _OPENING)  # no blended edge lines
            count, regions, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
            parts = [r for r in range(1, count) if stats[r, cv2.CC_STAT_AREA] >= MIN_PIXELS]
            if self.one_per_colour and parts:
                parts = [parts]  # an occluder may cut the one object of a colour in two
            for part in parts:
                pixels = np.isin(regions, part)
                seen = self._measure_object(name, points[pixels], normals[pixels], capture)
                columns = box[1].start + np.nonzero(pixels.any(axis=0))[0]
                edge = columns[0] == 0 or columns[-1] == capture.rgb.shape[1] - 1
                found.append(replace(seen, clipped=bool(edge)))
        return found

    def _foreground(self, capture: Capture) -> np.ndarray:
        region = self.region
        points = capture.points
        return (
            capture.seen
            & (points[..., 2] > region.height + SURFACE_CLEARANCE)
            & (points[..., 0] >= region.x_range[0])
            & (points[..., 0] <= region.x_range[1])
            & (points[..., 1] >= region.y_range[0])
            & (points[..., 1] <= region.y_range[1])
        )

    def _label_pixels(self, rgb: np.ndarray, foreground: np.ndarray) -> np.ndarray:
        """Legend index of each foreground pixel by its hue (``-1``: none)."""
        hsv = cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2HSV)
        keep = foreground & (hsv[..., 1] >= MIN_SATURATION)
        return np.where(keep, self._hue_labels[hsv[..., 0]], -1)

    def _measure_object(
        self, name: str, points: np.ndarray, normals: np.ndarray, capture: Capture
    ) -> SeenObject:
        heights = np.sort(points[:, 2])
        top = float(heights[-1 - min(STRAY_PIXELS, len(heights) - 1)])
        bottom = float(heights[0])
        distance = float(np.median(np.linalg.norm(points - capture.camera_position, axis=1)))
        pixel = distance * capture.pixel_size
        if bottom <= self.region.height + SURFACE_CLEARANCE + 2 * pixel:
            bottom = self.region.height  # the foreground cut hides the lowest rows
        band = np.abs(points[:, 2] - top) <= TOP_BAND
        upward = np.abs(normals[:, 2]) >= np.cos(LEVEL_NORMAL)
        top_visible = int((band & upward).sum()) >= MIN_TOP_PIXELS
        if top_visible:
            centre, extents, yaw = _top_footprint(points[band])
        else:
            centre, extents, yaw = _side_footprint(points, normals, capture.camera_position)
        width, length = extents + pixel
        if width > length:
            width, length, yaw = length, width, yaw + np.pi / 2
        yaw = float((yaw + np.pi / 2) % np.pi - np.pi / 2)
        height = top - bottom
        return SeenObject(
            name=name,
            position=np.array([centre[0], centre[1], top - height / 2]),
            half_size=np.array([width / 2, length / 2, height / 2]),
            yaw=yaw,
            top_visible=top_visible,
            pixels=len(points),
        )


def _top_footprint(face: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """Centre, ``(2,)`` extents along and across the yaw, and yaw of a top face."""
    (cx, cy), (width, length), angle = cv2.minAreaRect(face[:, :2].astype(np.float32))
    return np.array([cx, cy]), np.array([width, length]), float(np.deg2rad(angle))


def _side_footprint(
    points: np.ndarray, normals: np.ndarray, camera: np.ndarray
) -> tuple[np.ndarray, np.ndarray, float]:
    """The footprint of a box whose top is covered, from its visible sides.

    The yaw is the mean direction of the sides' horizontal normals modulo a quarter
    turn; the extents are the visible points' spans along and across it, each
    completed away from the camera to the larger span (a square footprint).
    """
    sideways = np.abs(normals[:, 2]) <= np.sin(LEVEL_NORMAL)
    angles = np.arctan2(normals[sideways, 1], normals[sideways, 0])
    yaw = float(np.angle(np.exp(4j * angles).sum()) / 4) if len(angles) else 0.0
    axes = np.array([[np.cos(yaw), np.sin(yaw)], [-np.sin(yaw), np.cos(yaw)]])
    local = points[:, :2] @ axes.T
    low, high = local.min(axis=0), local.max(axis=0)
    span = (high - low).max()
    away = np.sign(axes @ (0.5 * (low + high) @ axes - camera[:2]))
    low = np.where(away > 0, low, high - span)
    high = np.where(away > 0, low + span, high)
    return 0.5 * (low + high) @ axes, high - low, yaw


def surface_normals(points: np.ndarray) -> np.ndarray:
    """Return the ``(height, width, 3)`` unit surface normals of a point image.

    Each normal is the cross product of the point image's gradients along the columns
    and rows (depth edges give wild normals, which no test below accepts).
    """
    normals = np.cross(np.gradient(points, axis=1), np.gradient(points, axis=0))
    lengths = np.linalg.norm(normals, axis=-1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.nan_to_num(normals / lengths)


def masked_normals(points: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """Return :func:`surface_normals` of ``points`` ``(height, width, 3)`` where ``mask``
    ``(height, width)`` is set, zero elsewhere.

    Only the mask's bounding box grown by a pixel (within the image) is differentiated:
    each masked pixel gets the same differences as in the whole image (central inside,
    one-sided at the image's edges).
    """
    normals = np.zeros_like(points)
    rows, columns = np.nonzero(mask.any(axis=1))[0], np.nonzero(mask.any(axis=0))[0]
    if len(rows):
        box = (
            slice(max(rows[0] - 1, 0), rows[-1] + 2),
            slice(max(columns[0] - 1, 0), columns[-1] + 2),
        )
        normals[box] = surface_normals(points[box])
    return normals


@dataclass(frozen=True)
class Stacks:
    """Objects grouped by what stands on what.

    Attributes:
        stacks: Each stack bottom object first; stacks by name of their bottom object.
        loose: Objects neither on the surface nor on another object (held, say).
    """

    stacks: tuple[tuple[SeenObject, ...], ...]
    loose: tuple[SeenObject, ...]

    def names(self) -> tuple[tuple[str, ...], ...]:
        """The stacks as names, bottom first."""
        return tuple(tuple(item.name for item in stack) for stack in self.stacks)

    def find(self, name: str) -> tuple[int, int] | None:
        """Return ``(stack index, height)`` of the object called ``name``, or ``None``."""
        for index, stack in enumerate(self.stacks):
            for height, item in enumerate(stack):
                if item.name == name:
                    return index, height
        return None


def build_stacks(objects: Sequence[SeenObject], surface_height: float) -> Stacks:
    """Group objects into stacks by height and footprint overlap.

    An object stands on the surface when its bottom is within :data:`SUPPORT_GAP` of
    it, and on another object when its bottom is within :data:`SUPPORT_GAP` of that
    object's top (and :data:`COVERED_TOP_SLACK` more when that top is covered) and its
    centre lies in that object's footprint (grown by :data:`POSITION_TOLERANCE`).
    """
    stacks: list[list[SeenObject]] = []
    loose = []
    for item in sorted(objects, key=lambda seen: (seen.bottom, seen.name)):
        if abs(item.bottom - surface_height) <= SUPPORT_GAP:
            stacks.append([item])
            continue
        for stack in stacks:
            below = stack[-1]
            gap = SUPPORT_GAP + (0.0 if below.top_visible else COVERED_TOP_SLACK)
            if abs(item.bottom - below.top) <= gap and below.covers(
                item.position, POSITION_TOLERANCE
            ):
                stack.append(item)
                break
        else:
            loose.append(item)
    ordered = sorted(stacks, key=lambda stack: stack[0].name)
    return Stacks(tuple(tuple(stack) for stack in ordered), tuple(loose))


def free_places(
    candidates: Sequence[np.ndarray], objects: Sequence[SeenObject], half_size: float
) -> list[int]:
    """Return the indices of the candidate places no object's footprint comes near.

    Args:
        candidates: Horizontal ``(x, y)`` centres of places, metres.
        objects: The objects seen.
        half_size: Half the footprint of what is to be put there, metres.
    """
    return [
        index
        for index, place in enumerate(candidates)
        if not any(item.covers(place, half_size + POSITION_TOLERANCE) for item in objects)
    ]
