"""A vertical whiteboard that keeps ink where a marker tip touched it, and its tools.

The board's writing area is a grid of cells (one symbol each); in front of its surface lies a
fine grid of thin, non-colliding *ink pixel* geoms, invisible while blank. ``InkBoard`` is the
scene mechanism: after every physics step (:attr:`InkBoard.every_step`) it looks at the contacts
between the board and the tools, darkens the pixels within ``TIP_RADIUS`` of a marker tip
contact, and clears the pixels under the eraser pad while the pad touches the board. The ink
lives only in this state and in the pixel geoms' colours; nothing else in the simulation is
changed.

Geometry is given in the robot's base frame (see ``scenes.workbench``); the board surface faces
the robot (its normal is -x).
"""

import dataclasses
import math

import mujoco
import numpy as np
from dm_control import mjcf

from perception.board import BoardForm

BOARD_GEOM: str = "whiteboard"
"""Name of the board geom the tools touch."""

MARKER_TIP_GEOM: str = "marker_tip"
"""Name of the marker's tip geom."""

ERASER_PAD_GEOM: str = "eraser_pad"
"""Name of the eraser's pad geom."""

PIXEL_SIZE: float = 0.005
"""Edge of one ink pixel, in metres."""

TIP_RADIUS: float = 0.004
"""Radius of the marker tip; pixels whose centre lies this close to a tip contact get ink, m."""

INK_RGBA: tuple[float, float, float, float] = (0.05, 0.05, 0.3, 1.0)
"""Colour of an inked pixel."""

BLANK_RGBA: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 0.0)
"""Colour of a blank pixel (fully transparent)."""

TOOL_END_STIFFNESS: float = 800.0
"""Spring rate of the sprung marker tip and eraser pad, in N/m (felt tips give under load)."""

TOOL_END_PRELOAD: float = 1.0
"""Spring force holding a tool's end extended against its stop, in newtons."""

TOOL_END_TRAVEL: float = 0.01
"""How far a tool's end can be pushed in, in metres."""

TOOL_END_PROTRUSION: float = 0.01
"""How far a tool's sprung end sticks out of its body at rest, in metres (more than the press
depth, so only the end touches the board)."""

ERASER_PAD_HALF_THICKNESS: float = 0.004
"""Half the thickness of the eraser's felt pad, in metres."""

MARKER_HALF_LENGTH: float = 0.06
"""Half the marker shaft's length, in metres."""

MARKER_HALF_WIDTH: float = 0.01
"""Half the width of the marker's square shaft, in metres (square, so the fingers hold it
flat and it cannot pivot between them)."""

ERASER_HALF_SIZE: tuple[float, float, float] = (0.02, 0.012, 0.04)
"""Half extents of the eraser block (pad face = x-y face at -z), in metres."""

MARKER_TIP_SOLREF: tuple[float, float] = (0.004, 1.0)
"""Contact time constant (s) and damping ratio of the marker tip on the board: as stiff as
the 2 ms timestep allows, so the board, not the contact's softness, stops the tip (MuJoCo's
default, 0.02 s, let the 5 g tip sink 3.7 mm into the board: the press was felt by a hand lag
of only 0.37 mm, which encoder noise could push under ``skills.arm.write.CONTACT_LAG``)."""

MARKER_TIP_SOLIMP: tuple[float, float, float] = (0.95, 0.99, 0.001)
"""Contact impedance of the marker tip on the board (as the robot's fingertips)."""

PIXEL_PREFIX: str = "ink_"
"""Name prefix of the ink pixel geoms: ``ink_<row>_<column>``."""

FIDUCIAL_GAP: float = 0.025
"""Height of the fiducials' centres above the grid's top edge, in metres."""

FIDUCIAL_HALF_SIZE: float = 0.01
"""Half the edge of a square fiducial, in metres."""

FIDUCIAL_RGBA: tuple[float, float, float, float] = (0.0, 0.8, 0.8, 1.0)
"""Colour of the fiducials (``perception.board.FIDUCIAL_COLOUR``, cyan)."""


@dataclasses.dataclass(frozen=True)
class BoardSpec:
    """Where the board's cell grid is.

    Attributes:
        surface_x: Distance of the board surface in front of the base origin, in metres.
        left_y: Base-frame y of the grid's left edge (seen from the robot, the largest y), m.
        top_z: Height of the grid's top edge, in metres.
        cell_width: Width of a cell, in metres (a multiple of ``PIXEL_SIZE``).
        cell_height: Height of a cell, in metres (a multiple of ``PIXEL_SIZE``).
        columns: Number of cell columns, counted from the left.
        rows: Number of cell rows, counted from the top.
    """

    surface_x: float = 0.49
    left_y: float = 0.10
    top_z: float = 0.86
    cell_width: float = 0.04
    cell_height: float = 0.05
    columns: int = 5
    rows: int = 4

    def __post_init__(self) -> None:
        if self.columns < 1 or self.rows < 1:
            raise ValueError(f"a board needs at least one cell, got {self.columns}x{self.rows}")
        for size in (self.cell_width, self.cell_height):
            if abs(size / PIXEL_SIZE - round(size / PIXEL_SIZE)) > 1e-9 or size <= 0.0:
                raise ValueError(f"cell sizes must be positive multiples of {PIXEL_SIZE} m")

    @property
    def pixel_shape(self) -> tuple[int, int]:
        """Ink pixels of the whole grid, ``(rows, columns)``."""
        return (
            round(self.rows * self.cell_height / PIXEL_SIZE),
            round(self.columns * self.cell_width / PIXEL_SIZE),
        )

    def cell_centre(self, column: int, row: int) -> np.ndarray:
        """Returns the centre of a cell on the board surface, base frame, shape (3,), metres.

        Raises:
            ValueError: If the cell is outside the grid.
        """
        if not (0 <= column < self.columns and 0 <= row < self.rows):
            raise ValueError(
                f"cell ({column}, {row}) is outside the {self.columns}x{self.rows} grid"
            )
        return np.array(
            [
                self.surface_x,
                self.left_y - (column + 0.5) * self.cell_width,
                self.top_z - (row + 0.5) * self.cell_height,
            ]
        )

    def form(self) -> BoardForm:
        """Returns the board's printed layout, as the robot's perception knows it."""
        return BoardForm(self.cell_width, self.cell_height, self.columns, self.rows, FIDUCIAL_GAP)

    def fiducial_centres(self) -> np.ndarray:
        """Returns the centres of the right and the left fiducial, base frame, (2, 3), metres:
        on the surface, ``FIDUCIAL_GAP`` above the grid, over the outermost columns."""
        z = self.top_z + FIDUCIAL_GAP
        right = self.left_y - (self.columns - 0.5) * self.cell_width
        left = self.left_y - 0.5 * self.cell_width
        return np.array([[self.surface_x, right, z], [self.surface_x, left, z]])

    def cell_corners(self, column: int, row: int) -> np.ndarray:
        """Returns a cell's corners (top-left, top-right, bottom-right, bottom-left) seen from
        the robot, base frame, shape (4, 3), in metres."""
        centre = self.cell_centre(column, row)
        half_y, half_z = self.cell_width / 2, self.cell_height / 2
        offsets = [(half_y, half_z), (-half_y, half_z), (-half_y, -half_z), (half_y, -half_z)]
        return np.array([centre + np.array([0.0, dy, dz]) for dy, dz in offsets])


def add_ink_board(worldbody: mjcf.Element, spec: BoardSpec, origin: np.ndarray) -> None:
    """Adds the board, standing on the floor, its two fiducials and its ink pixels to a scene.

    Args:
        worldbody: The scene's worldbody.
        spec: The board's grid.
        origin: World position of the base frame origin, shape (3,), in metres.
    """
    margin = 0.04
    width = spec.columns * spec.cell_width + 2 * margin
    top = spec.top_z + margin
    centre_y = spec.left_y - width / 2 + margin
    worldbody.add(
        "geom",
        name=BOARD_GEOM,
        type="box",
        pos=origin + np.array([spec.surface_x + 0.01, centre_y, top / 2]),
        size=(0.01, width / 2, top / 2),
        rgba=(0.97, 0.97, 0.95, 1),
        friction=(0.1, 0.005, 0.0001),
    )
    for index, centre in enumerate(spec.fiducial_centres()):
        worldbody.add(
            "geom",
            name=f"board_fiducial_{index}",
            type="box",
            pos=origin + centre - np.array([0.0003, 0.0, 0.0]),
            size=(0.0002, FIDUCIAL_HALF_SIZE, FIDUCIAL_HALF_SIZE),
            rgba=FIDUCIAL_RGBA,
            contype=0,
            conaffinity=0,
        )
    pixel_rows, pixel_columns = spec.pixel_shape
    for row in range(pixel_rows):
        for column in range(pixel_columns):
            y = spec.left_y - (column + 0.5) * PIXEL_SIZE
            z = spec.top_z - (row + 0.5) * PIXEL_SIZE
            worldbody.add(
                "geom",
                name=f"{PIXEL_PREFIX}{row}_{column}",
                type="box",
                pos=origin + np.array([spec.surface_x - 0.0003, y, z]),
                size=(0.0002, PIXEL_SIZE / 2, PIXEL_SIZE / 2),
                rgba=BLANK_RGBA,
                contype=0,
                conaffinity=0,
                group=1,
            )


def is_ink_pixel(name: str) -> bool:
    """Whether a geom name is an ink pixel's (render-only: the physics model leaves the
    pixels out, :mod:`scenes.render_twin`)."""
    return name.startswith(PIXEL_PREFIX)


def remove_ink_pixels(root: mjcf.RootElement) -> int:
    """Removes the ink pixel geoms from a scene's MJCF (to compile its physics model).

    Returns:
        How many were removed (0 in a scene without a board).
    """
    pixels = [
        geom
        for geom in root.worldbody.find_all("geom", immediate_children_only=True)
        if geom.name is not None and is_ink_pixel(geom.name)
    ]
    for geom in pixels:
        geom.remove()
    return len(pixels)


def _add_sprung_end(body: mjcf.Element, name: str, offset: float) -> mjcf.Element:
    end = body.add("body", name=name, pos=(0.0, 0.0, offset))
    end.add(
        "joint",
        name=name,
        type="slide",
        axis=(0, 0, 1),
        range=(0.0, TOOL_END_TRAVEL),
        stiffness=TOOL_END_STIFFNESS,
        springref=-TOOL_END_PRELOAD / TOOL_END_STIFFNESS,
        damping=2.0,
        limited=True,
    )
    return end


def add_marker(worldbody: mjcf.Element, position: np.ndarray) -> None:
    """Adds a free marker (square shaft along its z axis, sprung tip at -z) at a position."""
    body = worldbody.add("body", name="marker", pos=position)
    body.add("freejoint", name="marker")
    body.add(
        "geom",
        name="marker_shaft",
        type="cylinder",
        size=(MARKER_HALF_WIDTH, MARKER_HALF_LENGTH),
        mass=0.1,
        rgba=(0.1, 0.1, 0.5, 1),
        friction=(1.0, 0.01, 0.001),
        condim=4,
    )
    tip = _add_sprung_end(body, "marker_tip", -MARKER_HALF_LENGTH - TOOL_END_PROTRUSION)
    tip.add(
        "geom",
        name=MARKER_TIP_GEOM,
        type="sphere",
        size=(TIP_RADIUS,),
        mass=0.005,
        rgba=(0.05, 0.05, 0.3, 1),
        friction=(0.1, 0.005, 0.0001),
        priority=1,
        solref=MARKER_TIP_SOLREF,
        solimp=MARKER_TIP_SOLIMP,
    )


def add_eraser(worldbody: mjcf.Element, position: np.ndarray) -> None:
    """Adds a free eraser (block handle, sprung felt pad at its -z end) at a world position."""
    body = worldbody.add("body", name="eraser", pos=position)
    body.add("freejoint", name="eraser")
    half_x, half_y, half_z = ERASER_HALF_SIZE
    body.add(
        "geom",
        name="eraser_handle",
        type="box",
        size=(half_x, half_y, half_z - ERASER_PAD_HALF_THICKNESS),
        pos=(0.0, 0.0, ERASER_PAD_HALF_THICKNESS),
        mass=0.1,
        rgba=(0.3, 0.3, 0.3, 1),
        friction=(1.0, 0.01, 0.001),
        condim=4,
    )
    pad = _add_sprung_end(
        body, "eraser_pad", -half_z - TOOL_END_PROTRUSION + ERASER_PAD_HALF_THICKNESS
    )
    pad.add(
        "geom",
        name=ERASER_PAD_GEOM,
        type="box",
        size=(half_x, half_y, ERASER_PAD_HALF_THICKNESS),
        mass=0.005,
        rgba=(0.85, 0.85, 0.85, 1),
        friction=(0.3, 0.005, 0.0001),
    )


MARKER_GRIP_DEPTH: float = 0.021
"""Depth of the marker's origin beyond the hand site when held, in metres: its back end then
sits 1 mm below the palm, which backs it up if it slides while the tip presses on the board."""

MARKER_TOOL_LENGTH: float = (
    MARKER_GRIP_DEPTH + MARKER_HALF_LENGTH + TOOL_END_PROTRUSION + TIP_RADIUS
)
"""Distance from the hand site to the held marker's tip, in metres."""

ERASER_GRIP_DEPTH: float = 0.001
"""Depth of the eraser's origin beyond the hand site when held, in metres (back end 1 mm below
the palm)."""

ERASER_TOOL_LENGTH: float = ERASER_GRIP_DEPTH + ERASER_HALF_SIZE[2] + TOOL_END_PROTRUSION
"""Distance from the hand site to the held eraser's pad, in metres."""


class InkBoard:
    """The ink mechanism of a board (see module doc).

    Args:
        model: Compiled physics model containing the board and tools built by this module.
        spec: The board's grid.
        origin: World position of the base frame origin, shape (3,), in metres.
        render_model: The model with the ink pixel geoms, whose colours show the ink
            (:mod:`scenes.render_twin`); ``model`` if it has them itself.
    """

    every_step: bool = True
    """The ink follows the tip's contacts after every physics step: the tip slides up to 4 mm
    a control period, and one period's contact lost to a bounce left a gap in a 0's oval."""

    def __init__(
        self,
        model: mujoco.MjModel,
        spec: BoardSpec,
        origin: np.ndarray,
        render_model: mujoco.MjModel | None = None,
    ) -> None:
        self.model = model if render_model is None else render_model
        """The model whose ink pixel geoms show the ink."""
        self.spec = spec
        self._board = model.geom(BOARD_GEOM).id
        self._tip = model.geom(MARKER_TIP_GEOM).id
        self._pad = model.geom(ERASER_PAD_GEOM).id
        rows, columns = spec.pixel_shape
        first = self.model.geom(f"{PIXEL_PREFIX}0_0").id
        self._pixel_geoms = first + np.arange(rows * columns).reshape(rows, columns)
        last = self.model.geom(int(self._pixel_geoms[-1, -1])).name
        if last != f"{PIXEL_PREFIX}{rows - 1}_{columns - 1}":
            raise ValueError("the ink pixel geoms must be consecutive in the model")
        grid_rows, grid_columns = np.indices((rows, columns))
        self._pixel_centres = np.stack(
            [
                np.full((rows, columns), spec.surface_x),
                spec.left_y - (grid_columns + 0.5) * PIXEL_SIZE,
                spec.top_z - (grid_rows + 0.5) * PIXEL_SIZE,
            ],
            axis=-1,
        ) + np.asarray(origin, dtype=float)
        self._row_z = self._pixel_centres[:, 0, 2].copy()
        """Height of each pixel row's centres (the same along a row), metres."""
        self._column_y = self._pixel_centres[0, :, 1].copy()
        """y of each pixel column's centres (the same down a column), metres."""
        self.ink = np.zeros((rows, columns), dtype=bool)
        """Inked pixels, shape ``pixel_shape``, row 0 at the top, column 0 at the left."""

    def reset(self) -> None:
        """Wipes the board clean."""
        self.set_ink(np.zeros_like(self.ink))

    def set_ink(self, ink: np.ndarray) -> None:
        """Sets the whole ink state at once (scene resets and recogniser tests only).

        Args:
            ink: Inked pixels, shape ``spec.pixel_shape``, boolean.

        Raises:
            ValueError: If the shape is wrong.
        """
        ink = np.asarray(ink, dtype=bool)
        if ink.shape != self.ink.shape:
            raise ValueError(f"ink must have shape {self.ink.shape}, got {ink.shape}")
        self.ink[:] = ink
        self.model.geom_rgba[self._pixel_geoms] = np.where(ink[..., None], INK_RGBA, BLANK_RGBA)

    def update(self, data: mujoco.MjData) -> None:
        """Adds ink under tip contacts and clears it under the pad in contact."""
        contacts = data.contact  # arrays over the active contacts, read without a Python loop
        first, second = contacts.geom1, contacts.geom2
        on_board = np.flatnonzero((first == self._board) | (second == self._board))
        if not on_board.size:
            return
        before = self.ink.copy()
        for index in on_board:
            pair = (first[index], second[index])
            if self._tip in pair:
                self._ink_at(contacts.pos[index])
            elif self._pad in pair:
                self.ink &= ~self._under_pad(data)
        changed = before != self.ink
        if changed.any():
            geoms = self._pixel_geoms[changed]
            self.model.geom_rgba[geoms] = np.where(self.ink[changed][:, None], INK_RGBA, BLANK_RGBA)

    def _ink_at(self, position: np.ndarray) -> None:
        """Inks the pixels whose centres lie within the tip's reach of a contact ``position``.

        Only the rows and columns of centres within a pixel more than the reach along the
        board are measured (a pixel further off along the board is further off in space;
        the window may take in more, which the distance then leaves out); each distance is
        the same arithmetic on the same numbers as over the whole grid.
        """
        reach = max(TIP_RADIUS, PIXEL_SIZE / 2)
        span = reach / PIXEL_SIZE + 1.0  # pixels either side, one more than the reach
        row = (self._row_z[0] - float(position[2])) / PIXEL_SIZE  # rows and columns run
        column = (self._column_y[0] - float(position[1])) / PIXEL_SIZE  # down and right
        rows = slice(
            max(0, math.floor(row - span)), min(len(self._row_z), math.ceil(row + span) + 1)
        )
        columns = slice(
            max(0, math.floor(column - span)),
            min(len(self._column_y), math.ceil(column + span) + 1),
        )
        if rows.start >= rows.stop or columns.start >= columns.stop:
            return
        window = (rows, columns)
        distance = np.linalg.norm(self._pixel_centres[window] - position, axis=-1)
        self.ink[window] |= distance <= reach

    def _under_pad(self, data: mujoco.MjData) -> np.ndarray:
        local = (self._pixel_centres - data.geom_xpos[self._pad]) @ data.geom_xmat[
            self._pad
        ].reshape(3, 3)
        half_x, half_y, _ = ERASER_HALF_SIZE
        return (np.abs(local[..., 0]) <= half_x) & (np.abs(local[..., 1]) <= half_y)

    def cell_ink(self, column: int, row: int) -> np.ndarray:
        """Returns the ink pixels of one cell, shape (cell pixel rows, cell pixel columns)."""
        height = round(self.spec.cell_height / PIXEL_SIZE)
        width = round(self.spec.cell_width / PIXEL_SIZE)
        return self.ink[row * height : (row + 1) * height, column * width : (column + 1) * width]
