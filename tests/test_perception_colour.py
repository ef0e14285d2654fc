"""Colour classification and blobs with OpenCV."""

from __future__ import annotations

import numpy as np
import pytest

from perception.colour import classify_colour, find_blobs
from perception.errors import UnknownSensorError


def image_with_squares() -> np.ndarray:
    image = np.full((40, 60, 3), 200, dtype=np.uint8)  # light grey background
    image[5:15, 5:15] = (220, 20, 20)  # red, 100 pixels
    image[20:36, 30:50] = (20, 40, 220)  # blue, 320 pixels
    return image


@pytest.mark.parametrize(
    ("rgb", "name"),
    [((230, 30, 30), "red"), ((30, 40, 230), "blue"), ((30, 200, 40), "green"),
     ((240, 220, 30), "yellow"), ((128, 128, 128), None)],
)  # fmt: skip
def test_pure_colours_are_classified_by_name(rgb, name) -> None:
    assert classify_colour(np.array([[rgb]], dtype=np.uint8)) == name


def test_blobs_are_found_with_their_area_and_centroid_largest_first() -> None:
    blue = find_blobs(image_with_squares(), "blue")
    red = find_blobs(image_with_squares(), "red")
    assert [b.area for b in blue] == [320] and [b.area for b in red] == [100]
    assert blue[0].centroid == pytest.approx((39.5, 27.5))


def test_an_unknown_colour_names_the_valid_ones() -> None:
    with pytest.raises(UnknownSensorError, match="unknown colour 'teal'; valid colours: red"):
        find_blobs(image_with_squares(), "teal")
