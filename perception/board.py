"""Where a whiteboard is, seen from the robot: its two fiducials located in the base frame.

A whiteboard carries two small square fiducials of one colour, centred above the grid's
right-most and left-most cell columns. The robot knows the board's printed *form* (cell
sizes, the number of cells, where the fiducials sit relative to the grid), not where the
board stands: :func:`locate_board` finds the fiducials in a head-camera image, lifts their
pixels to 3-D points with the depth image, takes them into the base frame with the
camera's pose from the head encoders, and returns the board's pose. Every cell's corners
then follow from the form (:meth:`BoardPose.cell_corners`).

Board columns are counted from the left as seen from the robot (``0`` is the left-most),
rows from the top.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from perception.camera import Intrinsics, masked_points
from perception.colour import find_blobs
from perception.errors import FeatureNotSeenError
from perception.kinematics import Transform

FIDUCIAL_COLOUR = "cyan"
"""Colour of the fiducials (nothing on the robot is cyan)."""

MIN_FIDUCIAL_PIXELS = 20
"""Smallest blob, in pixels, taken for a fiducial."""


@dataclass(frozen=True)
class BoardForm:
    """The printed layout of a whiteboard, in metres (what the robot knows beforehand).

    Attributes:
        cell_width: Width of a cell.
        cell_height: Height of a cell.
        columns: Number of cell columns.
        rows: Number of cell rows.
        fiducial_gap: Height of the fiducials' centres above the grid's top edge.
    """

    cell_width: float
    cell_height: float
    columns: int
    rows: int
    fiducial_gap: float

    def __post_init__(self) -> None:
        if self.columns < 2 or self.rows < 1:
            raise ValueError(
                f"a board form needs at least 2 columns and 1 row, got {self.columns}x{self.rows}"
            )
        if min(self.cell_width, self.cell_height, self.fiducial_gap) <= 0.0:
            raise ValueError("cell sizes and the fiducial gap must be positive")


@dataclass(frozen=True)
class BoardPose:
    """A board located in the base frame.

    Attributes:
        form: The board's printed layout.
        right_fiducial: Centre of the right fiducial on the surface, shape (3,), metres.
        along: Unit vector along the board from right to left as seen from the robot.
        normal: Unit horizontal vector into the board.
    """

    form: BoardForm
    right_fiducial: np.ndarray
    along: np.ndarray
    normal: np.ndarray

    def cell_centre(self, column: int, row: int) -> np.ndarray:
        """Return the centre of board cell ``(column, row)`` on the surface, shape (3,)."""
        form = self.form
        return (
            self.right_fiducial
            + (form.columns - 1 - column) * form.cell_width * self.along
            - (form.fiducial_gap + (row + 0.5) * form.cell_height) * np.array([0.0, 0.0, 1.0])
        )

    def cell_corners(self, column: int, row: int) -> np.ndarray:
        """Return a cell's corners (top-left, top-right, bottom-right, bottom-left as seen
        from the robot), shape (4, 3), metres."""
        centre = self.cell_centre(column, row)
        half_along = 0.5 * self.form.cell_width * self.along
        half_up = 0.5 * self.form.cell_height * np.array([0.0, 0.0, 1.0])
        return np.array(
            [
                centre + half_along + half_up,
                centre - half_along + half_up,
                centre - half_along - half_up,
                centre + half_along - half_up,
            ]
        )

    def column_at(self, point: np.ndarray) -> float:
        """Return the (fractional) board column in front of which ``point`` lies."""
        offset = float((np.asarray(point, dtype=float) - self.right_fiducial) @ self.along)
        return self.form.columns - 1 - offset / self.form.cell_width


def fiducial_points(
    rgb: np.ndarray, depth: np.ndarray, intrinsics: Intrinsics, camera_pose: Transform
) -> list[np.ndarray]:
    """Return the base-frame centres of the fiducials seen, shape (3,) each, largest first.

    A fiducial's centre is the median of the 3-D points of its pixels.

    Args:
        rgb: The camera's colour image, (height, width, 3) uint8.
        depth: Its depth image, (height, width) metres.
        intrinsics: The camera's intrinsics.
        camera_pose: Camera-to-base transform (from the head encoders).
    """
    return [
        camera_pose.apply(
            np.median(masked_points(depth, blob.mask, intrinsics), axis=0)[None, :].astype(float)
        )[0]
        for blob in find_blobs(rgb, FIDUCIAL_COLOUR, MIN_FIDUCIAL_PIXELS)
    ]


def locate_board(
    rgb: np.ndarray,
    depth: np.ndarray,
    intrinsics: Intrinsics,
    camera_pose: Transform,
    form: BoardForm,
) -> BoardPose:
    """Locate a board of ``form`` by its two fiducials in one camera's images.

    Args:
        rgb: The camera's colour image, (height, width, 3) uint8.
        depth: Its depth image, (height, width) metres.
        intrinsics: The camera's intrinsics.
        camera_pose: Camera-to-base transform (from the head encoders).
        form: The board's printed layout.

    Raises:
        FeatureNotSeenError: If fewer than two fiducials are seen, or their distance does
            not match the form.
    """
    points = fiducial_points(rgb, depth, intrinsics, camera_pose)
    if len(points) < 2:
        raise FeatureNotSeenError(f"saw {len(points)} board fiducials, need 2")
    right, left = sorted(points[:2], key=lambda point: float(point[1]))
    span = left - right
    span[2] = 0.0
    expected = (form.columns - 1) * form.cell_width
    if abs(float(np.linalg.norm(span)) - expected) > 0.25 * form.cell_width:
        raise FeatureNotSeenError(
            f"board fiducials {np.linalg.norm(span):.3f} m apart, the form has {expected:.3f} m"
        )
    along = span / np.linalg.norm(span)
    normal = np.cross(along, np.array([0.0, 0.0, 1.0]))
    return BoardPose(form, right, along, normal)
