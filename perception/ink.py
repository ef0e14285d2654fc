"""Reads the whiteboard's cells from a rendered camera image: blank, 0, 1 or carry mark.

Each cell's four corners (known board geometry, in the world frame) are projected into the
image with the camera's pose and pinhole intrinsics; the cell is warped to a canonical
``CELL_PIXELS`` patch, thresholded for dark ink, and classified by OpenCV contour analysis:

* too little ink: blank;
* an ink contour enclosing a hole: 0 (an oval);
* otherwise, the ink's bounding box: taller than wide is a 1 (vertical bar), wider than tall a
  carry mark (horizontal dash).
"""

import enum
from collections.abc import Sequence

import cv2
import mujoco
import numpy as np

from perception.camera import CameraRenderer, Intrinsics

CELL_PIXELS: tuple[int, int] = (40, 50)
"""Size ``(width, height)`` of the canonical cell patch, in pixels."""

INK_GREY_LEVEL: int = 110
"""Grey level below which a patch pixel counts as ink (the board is near 245)."""

BORDER_PIXELS: int = 2
"""Patch margin ignored, against neighbouring cells bleeding in, in pixels."""

MIN_INK_FRACTION: float = 0.02
"""Fraction of the patch that must be ink for the cell to count as written."""

MIN_HOLE_FRACTION: float = 0.01
"""Smallest hole, as a fraction of the patch, that makes a contour a 0."""


class InkSymbol(enum.Enum):
    """What a cell holds."""

    BLANK = "blank"
    ZERO = "0"
    ONE = "1"
    CARRY = "carry"


def project_points(
    points: np.ndarray, position: np.ndarray, rotation: np.ndarray, intrinsics: Intrinsics
) -> np.ndarray:
    """Projects world points into a MuJoCo camera's image.

    Args:
        points: World points, shape (N, 3), in metres.
        position: Camera position in the world, shape (3,), in metres.
        rotation: Camera orientation, shape (3, 3) (columns: camera x right, y up, z back).
        intrinsics: The camera's pinhole intrinsics at the image resolution.

    Returns:
        Pixel coordinates ``(column, row)``, shape (N, 2).
    """
    local = (np.asarray(points, dtype=float) - position) @ rotation
    depth = -local[:, 2]
    columns = intrinsics.centre_x + intrinsics.focal * local[:, 0] / depth
    rows = intrinsics.centre_y - intrinsics.focal * local[:, 1] / depth
    return np.stack([columns, rows], axis=-1)


def classify_patch(patch: np.ndarray) -> InkSymbol:
    """Classifies a canonical cell patch.

    Args:
        patch: RGB image of one cell, shape ``(CELL_PIXELS[1], CELL_PIXELS[0], 3)``, uint8.

    Returns:
        The symbol in the cell.
    """
    grey = cv2.cvtColor(patch, cv2.COLOR_RGB2GRAY)
    ink = (grey < INK_GREY_LEVEL).astype(np.uint8)
    ink[:BORDER_PIXELS, :] = ink[-BORDER_PIXELS:, :] = 0
    ink[:, :BORDER_PIXELS] = ink[:, -BORDER_PIXELS:] = 0
    ink = cv2.morphologyEx(ink, cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8))
    area = ink.shape[0] * ink.shape[1]
    if ink.sum() < MIN_INK_FRACTION * area:
        return InkSymbol.BLANK
    contours, hierarchy = cv2.findContours(ink, cv2.RETR_CCOMP, cv2.CHAIN_APPROX_SIMPLE)
    for contour, (_, _, _, parent) in zip(contours, hierarchy[0], strict=True):
        if parent >= 0 and cv2.contourArea(contour) >= MIN_HOLE_FRACTION * area:
            return InkSymbol.ZERO
    _, _, width, height = cv2.boundingRect(cv2.findNonZero(ink))
    return InkSymbol.ONE if height >= width else InkSymbol.CARRY


class InkReader:
    """Reads board cells through one of the model's cameras.

    Args:
        renderer: Offscreen renderer of the model (no shadows for perception).
        camera: Name of the camera to look through (the robot's head camera in the scenes).
    """

    def __init__(self, renderer: CameraRenderer, camera: str) -> None:
        self.renderer = renderer
        self.camera = camera
        self._camera_id = renderer.camera_id(camera)
        self._intrinsics = renderer.intrinsics(camera)

    def read(self, data: mujoco.MjData, cells: Sequence[np.ndarray]) -> list[InkSymbol]:
        """Renders the camera and classifies each cell.

        Args:
            data: Simulation data to render (the camera pose is the robot's head pose).
            cells: Each cell's corners in the world frame, shape (4, 3), in the order
                top-left, top-right, bottom-right, bottom-left as seen by the camera.

        Returns:
            One symbol per cell.
        """
        rgb = self.renderer.render(data, self.camera).rgb
        position = np.array(data.cam_xpos[self._camera_id])
        rotation = np.array(data.cam_xmat[self._camera_id]).reshape(3, 3)
        width, height = CELL_PIXELS
        target = np.array([[0, 0], [width, 0], [width, height], [0, height]], np.float32)
        symbols = []
        for corners in cells:
            pixels = project_points(corners, position, rotation, self._intrinsics)
            warp = cv2.getPerspectiveTransform(pixels.astype(np.float32), target)
            patch = cv2.warpPerspective(rgb, warp, (width, height), flags=cv2.INTER_AREA)
            symbols.append(classify_patch(patch))
        return symbols
