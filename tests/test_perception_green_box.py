"""The aisle perception counts the boxes of same-coloured runs from the runs' tops."""

import numpy as np
import pytest

from perception.errors import FeatureNotSeenError
from perception.green_box import stack_colours
from perception.objects import SeenObject

DECK = 0.42
EDGE = 0.03


def _region(name: str, bottom_box: int, boxes: int, low: float = 0.004) -> SeenObject:
    """A colour region over ``boxes`` boxes from box ``bottom_box``, its top read ``low`` low."""
    bottom = DECK + EDGE * bottom_box
    top = DECK + EDGE * (bottom_box + boxes) - low
    return SeenObject(
        name,
        np.array([0.34, 0.34, (top + bottom) / 2]),
        np.array([EDGE / 2, EDGE / 2, (top - bottom) / 2]),
        0.0,
        False,
        50,
    )


def test_runs_of_one_colour_are_counted_in_boxes_from_their_tops():
    regions = [_region("R", 3, 2), _region("G", 0, 1), _region("B", 1, 2, low=0.008)]
    assert stack_colours(regions, DECK, EDGE) == "GBBRR"


def test_an_empty_deck_is_an_empty_stack():
    assert stack_colours([], DECK, EDGE) == ""


def test_a_top_between_two_box_tops_is_not_seen():
    with pytest.raises(FeatureNotSeenError, match="not on a box top"):
        stack_colours([_region("G", 0, 1), _region("R", 1, 1, low=0.015)], DECK, EDGE)


def test_two_regions_ending_on_the_same_box_are_not_seen():
    with pytest.raises(FeatureNotSeenError, match="not on a box top"):
        stack_colours([_region("G", 0, 2), _region("R", 0, 2)], DECK, EDGE)
