"""The floor-tile grid convention shared by skills and scenes.

Tile ``(col, row)`` covers ``[col, col + 1] x [row, row + 1]`` tiles of ``TILE_SIZE``
metres, so its centre is at ``((col + 0.5) * TILE_SIZE, (row + 0.5) * TILE_SIZE)``.
"""

from robot_model.specs import TILE_SIZE


def tile_centre(col: int, row: int) -> tuple[float, float]:
    """Returns the world position of a tile centre.

    Args:
        col: Tile column (along world x).
        row: Tile row (along world y).

    Returns:
        ``(x, y)`` of the tile centre, in metres.
    """
    return ((col + 0.5) * TILE_SIZE, (row + 0.5) * TILE_SIZE)
