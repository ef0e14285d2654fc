"""Reads the whiteboard's cells from a rendered camera image: blank, 0, 1 or carry mark.

Each cell's four corners (the board's printed form placed at its perceived pose, in the base
frame, see :mod:`perception.board`) are projected into the image with the camera's pose from
the head encoders and its pinhole intrinsics; the cell is warped to a canonical
``CELL_PIXELS`` patch, thresholded for dark ink, and classified by OpenCV contour analysis:

* too little ink: blank;
* an ink contour enclosing a hole: 0 (an oval);
* otherwise, the ink's bounding box: taller than wide is a 1 (vertical bar), wider than tall a
  carry mark (horizontal dash).
"""

import dataclasses
import enum
from collections.abc import Sequence

import cv2
import mujoco
import numpy as np

from perception.board import BoardForm, BoardPose, locate_board
from perception.camera import CameraRenderer, Intrinsics
from perception.kinematics import EncoderChain, Transform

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
    """Projects points into a MuJoCo camera's image.

    Args:
        points: Points, shape (N, 3), in metres, in the frame of ``position``.
        position: Camera position (world or base frame), shape (3,), in metres.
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


@dataclasses.dataclass(frozen=True)
class InkReading:
    """A classified cell and how clearly it was decided.

    Attributes:
        symbol: What the cell holds.
        margin: The smallest relative distance of a deciding measurement from its
            threshold (ink fraction against ``MIN_INK_FRACTION``, the largest hole against
            ``MIN_HOLE_FRACTION``, a 1's or carry's height against its width); 0 is a tie,
            1 is as far as a measurement of zero from its threshold.
    """

    symbol: InkSymbol
    margin: float


def read_patch(patch: np.ndarray) -> InkReading:
    """Classifies a canonical cell patch and gives the decision's margin.

    Args:
        patch: RGB image of one cell, shape ``(CELL_PIXELS[1], CELL_PIXELS[0], 3)``, uint8.

    Returns:
        The symbol in the cell and the margin of the decision.
    """
    grey = cv2.cvtColor(patch, cv2.COLOR_RGB2GRAY)
    ink = (grey < INK_GREY_LEVEL).astype(np.uint8)
    ink[:BORDER_PIXELS, :] = ink[-BORDER_PIXELS:, :] = 0
    ink[:, :BORDER_PIXELS] = ink[:, -BORDER_PIXELS:] = 0
    ink = cv2.morphologyEx(ink, cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8))
    area = ink.shape[0] * ink.shape[1]
    ink_margin = abs(ink.sum() / area - MIN_INK_FRACTION) / MIN_INK_FRACTION
    if ink.sum() < MIN_INK_FRACTION * area:
        return InkReading(InkSymbol.BLANK, min(ink_margin, 1.0))
    contours, hierarchy = cv2.findContours(ink, cv2.RETR_CCOMP, cv2.CHAIN_APPROX_SIMPLE)
    holes = [
        cv2.contourArea(contour)
        for contour, (_, _, _, parent) in zip(contours, hierarchy[0], strict=True)
        if parent >= 0
    ]
    hole = max(holes, default=0.0) / area
    hole_margin = abs(hole - MIN_HOLE_FRACTION) / MIN_HOLE_FRACTION
    if hole >= MIN_HOLE_FRACTION:
        return InkReading(InkSymbol.ZERO, min(ink_margin, hole_margin))
    _, _, width, height = cv2.boundingRect(cv2.findNonZero(ink))
    shape_margin = abs(height - width) / max(height, width)
    symbol = InkSymbol.ONE if height >= width else InkSymbol.CARRY
    return InkReading(symbol, min(ink_margin, min(hole_margin, 1.0), shape_margin))


def classify_patch(patch: np.ndarray) -> InkSymbol:
    """Classifies a canonical cell patch (:func:`read_patch` without the margin)."""
    return read_patch(patch).symbol


class BoardView:
    """One look at a whiteboard: the camera's image, its pose and the board located in it.

    Args:
        rgb: The camera's RGB image, shape (height, width, 3), uint8.
        camera_pose: Camera-to-base transform, from the head encoders.
        intrinsics: The camera's intrinsics.
        board: The board, located in the base frame from its fiducials.
    """

    def __init__(
        self, rgb: np.ndarray, camera_pose: Transform, intrinsics: Intrinsics, board: BoardPose
    ) -> None:
        self.rgb = rgb
        self.camera_pose = camera_pose
        self.intrinsics = intrinsics
        self.board = board

    def read(self, cells: Sequence[tuple[int, int]]) -> list[InkReading]:
        """Classifies board cells ``(column, row)`` (columns from the left, rows from the top).

        Each cell's corners, from the located board, are projected into the image, the cell
        is warped to the canonical patch and read (:func:`read_patch`).
        """
        position, rotation = self.camera_pose.translation, self.camera_pose.rotation
        width, height = CELL_PIXELS
        target = np.array([[0, 0], [width, 0], [width, height], [0, height]], np.float32)
        readings = []
        for column, row in cells:
            corners = self.board.cell_corners(column, row)
            pixels = project_points(corners, position, rotation, self.intrinsics)
            warp = cv2.getPerspectiveTransform(pixels.astype(np.float32), target)
            patch = cv2.warpPerspective(self.rgb, warp, (width, height), flags=cv2.INTER_AREA)
            readings.append(read_patch(patch))
        return readings


class InkReader:
    """Reads whiteboard cells through one of the robot's head cameras.

    The camera's pose comes from the head encoders by the robot's forward kinematics
    (:class:`~perception.kinematics.EncoderChain`) and the board's pose from its fiducials
    (:func:`~perception.board.locate_board`); nothing is read from the simulator's poses.

    Args:
        renderer: Offscreen renderer of the model (no shadows for perception).
        camera: Name of the camera to look through (the robot's head camera).
        base_body: Name of the robot's base body.
        form: The board's printed layout.
    """

    def __init__(
        self, renderer: CameraRenderer, camera: str, base_body: str, form: BoardForm
    ) -> None:
        self.renderer = renderer
        self.camera = camera
        self.form = form
        self._chain = EncoderChain(renderer.model, camera, base_body)
        self._intrinsics = renderer.intrinsics(camera)

    def look(self, data: mujoco.MjData) -> BoardView:
        """Renders the camera and locates the board.

        Raises:
            perception.errors.FeatureNotSeenError: If the board's fiducials are not seen.
        """
        rgb, depth = self.renderer.render_rgbd(data, self.camera)
        pose = self._chain.pose(data)
        board = locate_board(rgb, depth, self._intrinsics, pose, self.form)
        return BoardView(rgb, pose, self._intrinsics, board)
