"""The warehouse perception reads each box's size from how far its top rises."""

import numpy as np
import pytest

from perception.errors import FeatureNotSeenError
from perception.hanoi import EDGE_TOLERANCE, faced_stack, measured_edges, size_rank
from perception.objects import SeenObject

DECK = 0.42
EDGES = (0.022, 0.029, 0.036)


def _box(name: str, bottom: float, edge: float) -> SeenObject:
    return SeenObject(
        name,
        np.array([0.34, 0.34, bottom + edge / 2]),
        np.array([edge / 2, edge / 2, edge / 2]),
        0.0,
        True,
        80,
    )


def test_each_box_measures_the_rise_of_its_top_above_the_top_below():
    stack = [_box("Y", DECK, 0.036), _box("G", DECK + 0.036, 0.022)]
    np.testing.assert_allclose(measured_edges(stack, DECK), [0.036, 0.022])


def test_a_measured_edge_is_read_as_the_nearest_box_edge():
    assert size_rank(0.0305, EDGES) == 1
    assert size_rank(0.020, EDGES) == 0


def test_an_edge_far_from_every_box_edge_is_not_seen():
    with pytest.raises(FeatureNotSeenError, match="no box edge"):
        size_rank(0.029 + EDGE_TOLERANCE + 0.0005, EDGES)  # between 29 and 36 mm


def test_an_empty_deck_measures_no_boxes():
    assert measured_edges([], DECK) == []


def test_the_faced_stack_is_read_bottom_first_by_size():
    stack, ranks = faced_stack(
        [_box("G", DECK + 0.036, 0.022), _box("Y", DECK, 0.036)], DECK, EDGES, holding=False
    )
    assert [item.name for item in stack] == ["Y", "G"]
    assert ranks == (2, 0)


def test_a_box_standing_on_nothing_is_left_out_only_while_the_hand_holds_one():
    held = _box("P", DECK + 0.2, 0.036)
    stack, ranks = faced_stack([_box("Y", DECK, 0.036), held], DECK, EDGES, holding=True)
    assert ([item.name for item in stack], ranks) == (["Y"], (2,))
    with pytest.raises(FeatureNotSeenError, match="not one stack"):
        faced_stack([_box("Y", DECK, 0.036), held], DECK, EDGES, holding=False)
