"""The keyed-rooms paints: one hue per colour name, an unknown colour refused."""

import colorsys
import itertools

import numpy as np
import pytest

from scenes.errors import SceneError
from scenes.keyed_rooms_paint import PAINT_HUES, paint_rgb


def test_a_colour_without_a_paint_is_refused_naming_the_paints() -> None:
    with pytest.raises(SceneError, match="valid colours: red"):
        paint_rgb("mauve")
    assert np.allclose(max(paint_rgb("red")), 0.75)


def test_every_paint_has_its_own_hue_at_least_eleven_units_from_the_others() -> None:
    hues = sorted(colorsys.rgb_to_hsv(*paint_rgb(c))[0] * 180 for c in PAINT_HUES)
    gaps = [b - a for a, b in itertools.pairwise(hues)] + [180 + hues[0] - hues[-1]]
    assert min(gaps) > 10.99  # 13 apart, 11 from black round to red
