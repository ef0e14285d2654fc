"""The paints of the keyed-rooms scene: one hue per colour name, and the scene's materials.

Each colour name of an instance is painted with its own hue (:data:`PAINT_HUES`), which is
how the cameras tell colours apart.
"""

from __future__ import annotations

import colorsys

from dm_control import mjcf

from scenes.errors import SceneError

#: OpenCV hues (0..179) the scene paints each colour name with; the cameras classify
#: a pixel's hue to the nearest of these.
PAINT_HUES: dict[str, int] = {
    "red": 0,
    "orange": 13,
    "gold": 26,
    "yellow": 39,
    "brown": 52,
    "green": 65,
    "teal": 78,
    "white": 91,
    "blue": 104,
    "navy": 117,
    "purple": 130,
    "violet": 143,
    "pink": 156,
    "black": 169,
}
PAINT_SATURATION = 0.85
PAINT_VALUE = 0.75


def paint_rgb(colour: str) -> tuple[float, float, float]:
    """Return the RGB (0..1) a colour name is painted with.

    Raises:
        SceneError: For a colour name the scene has no paint for.
    """
    if colour not in PAINT_HUES:
        raise SceneError(
            f"keyed_rooms scene has no paint for colour {colour!r}; "
            f"valid colours: {', '.join(PAINT_HUES)}"
        )
    return colorsys.hsv_to_rgb(PAINT_HUES[colour] / 180.0, PAINT_SATURATION, PAINT_VALUE)


def add_materials(root: mjcf.RootElement, colours: set[str]) -> None:
    """Add the floor, wall, door and pedestal materials and a paint per colour name.

    Raises:
        SceneError: If a colour has no paint.
    """
    root.asset.add(
        "texture",
        name="tiles",
        type="2d",
        builtin="checker",
        width=256,
        height=256,
        rgb1=(0.74, 0.72, 0.68),
        rgb2=(0.68, 0.66, 0.62),
        mark="edge",
        markrgb=(0.35, 0.35, 0.35),
    )
    root.asset.add("material", name="floor", texture="tiles", texrepeat=(0.5, 0.5), texuniform=True)
    root.asset.add("material", name="wall", rgba=(0.62, 0.64, 0.68, 1))
    root.asset.add("material", name="door", rgba=(0.50, 0.48, 0.46, 1))
    root.asset.add("material", name="pedestal", rgba=(0.80, 0.80, 0.80, 1))
    for colour in sorted(colours):
        root.asset.add(
            "material", name=f"paint_{colour}", rgba=(*paint_rgb(colour), 1), specular=0.0
        )
