"""Colour classification with OpenCV: named colours as HSV ranges, and blobs."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from perception.errors import UnknownSensorError

#: Named colours as OpenCV HSV ranges ``((h, s, v) low, (h, s, v) high)``; OpenCV's hue
#: runs 0..179. Red wraps around 0, so it has two ranges.
COLOUR_RANGES: dict[str, tuple[tuple[tuple[int, int, int], tuple[int, int, int]], ...]] = {
    "red": (((0, 120, 70), (8, 255, 255)), ((172, 120, 70), (179, 255, 255))),
    "orange": (((9, 120, 70), (20, 255, 255)),),
    "yellow": (((21, 120, 70), (34, 255, 255)),),
    "green": (((35, 100, 50), (85, 255, 255)),),
    "cyan": (((86, 100, 50), (100, 255, 255)),),
    "blue": (((101, 120, 50), (130, 255, 255)),),
    "violet": (((131, 80, 50), (160, 255, 255)),),
    "magenta": (((161, 120, 70), (171, 255, 255)),),
}


@dataclass(frozen=True)
class Blob:
    """A connected region of one colour in an image.

    Attributes:
        area: Pixels in the region.
        centroid: ``(column, row)`` of the region's centre, pixels.
        box: ``(column, row, width, height)`` bounding box, pixels.
        mask: ``(height, width)`` bool mask of the region.
    """

    area: int
    centroid: tuple[float, float]
    box: tuple[int, int, int, int]
    mask: np.ndarray


def colour_mask(rgb: np.ndarray, colour: str) -> np.ndarray:
    """Return the ``(height, width)`` bool mask of pixels of the named colour.

    Raises:
        UnknownSensorError: For a colour not in :data:`COLOUR_RANGES`.
    """
    if colour not in COLOUR_RANGES:
        raise UnknownSensorError(
            f"unknown colour {colour!r}; valid colours: {', '.join(COLOUR_RANGES)}"
        )
    hsv = cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2HSV)
    mask = np.zeros(rgb.shape[:2], dtype=np.uint8)
    for low, high in COLOUR_RANGES[colour]:
        mask |= cv2.inRange(hsv, np.array(low, np.uint8), np.array(high, np.uint8))
    return mask.astype(bool)


def find_blobs(rgb: np.ndarray, colour: str, min_area: int = 4) -> list[Blob]:
    """Return the connected regions of ``colour`` with at least ``min_area`` pixels.

    Largest first.
    """
    mask = colour_mask(rgb, colour).astype(np.uint8)
    count, labels, stats, centroids = cv2.connectedComponentsWithStats(mask, connectivity=8)
    blobs = [
        Blob(
            area=int(stats[i, cv2.CC_STAT_AREA]),
            centroid=(float(centroids[i, 0]), float(centroids[i, 1])),
            box=tuple(int(v) for v in stats[i, :4]),
            mask=labels == i,
        )
        for i in range(1, count)
        if stats[i, cv2.CC_STAT_AREA] >= min_area
    ]
    return sorted(blobs, key=lambda blob: -blob.area)


def classify_colour(rgb: np.ndarray) -> str | None:
    """Return the named colour covering most pixels of ``rgb``, or ``None``.

    Args:
        rgb: ``(..., 3)`` uint8 pixels (an image or a patch).
    """
    pixels = np.ascontiguousarray(rgb.reshape(-1, 1, 3))
    counts = {name: int(colour_mask(pixels, name).sum()) for name in COLOUR_RANGES}
    best = max(counts, key=counts.get)
    return best if counts[best] > 0 else None
