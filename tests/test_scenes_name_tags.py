"""The table scene of name_tags: where the head looks along rows of any length."""

import numpy as np
import pytest

from scenes.name_tags import FACING_Y, PLACE_X, head_pan, place_y


def test_the_head_looks_straight_ahead_while_the_row_ends_are_near_the_facing_place():
    assert head_pan(5, 0) == 0.0
    assert head_pan(12, 6) != 0.0


def test_on_a_long_row_the_head_looks_midway_between_the_directions_of_its_ends():
    for station in (0, 4, 11):
        ends = [np.arctan2(place_y(p) - place_y(station) + FACING_Y, PLACE_X) for p in (0, 11)]
        assert head_pan(12, station) == pytest.approx(np.mean(ends))
    assert head_pan(12, 0) == pytest.approx(-head_pan(12, 11), abs=0.06)
