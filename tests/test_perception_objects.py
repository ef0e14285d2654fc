"""The object detector measures boxes on a table from a pan-tilt RGB-D head, levelled."""

import numpy as np
import pytest

from perception.levelled_camera import Capture, LevelledCamera
from perception.objects import (
    POSITION_TOLERANCE,
    SIZE_TOLERANCE,
    YAW_TOLERANCE,
    ColourLegend,
    ObjectDetector,
    SeenObject,
    WorkRegion,
    build_stacks,
    free_places,
    hue_and_saturation,
    hue_distance,
    masked_normals,
    spread_colours,
    surface_normals,
)
from tests.pan_tilt_head import COLOURS, NAMES, TABLE_TOP, pan_tilt_scene


def _detector(model) -> ObjectDetector:
    region = WorkRegion(TABLE_TOP, (0.25, 0.65), (-0.4, 0.4))
    return ObjectDetector(LevelledCamera(model, "", "head_rgbd"), ColourLegend(COLOURS), region)


def _truth_in_levelled_frame(model, data, name) -> tuple[np.ndarray, float]:
    base = data.body("base")
    rotation = base.xmat.reshape(3, 3)
    heading = np.arctan2(rotation[1, 0], rotation[0, 0])
    cos, sin = np.cos(heading), np.sin(heading)
    unturn = np.array([[cos, sin, 0.0], [-sin, cos, 0.0], [0.0, 0.0, 1.0]])
    body = data.body(name)
    matrix = body.xmat.reshape(3, 3)
    yaw = np.arctan2(matrix[1, 0], matrix[0, 0]) - heading
    return unturn @ (body.xpos - base.xpos), float(yaw)


def _yaw_error(first: float, second: float) -> float:
    """Yaw difference of square footprints (period a quarter turn), radians."""
    return abs((first - second + np.pi / 4) % (np.pi / 2) - np.pi / 4)


BOXES = {
    "A": (0.40, 0.10, TABLE_TOP + 0.02, 0.0, 0.02),
    "B": (0.40, 0.10, TABLE_TOP + 0.06, 0.1, 0.02),
    "C": (0.45, -0.12, TABLE_TOP + 0.025, 0.35, 0.025),
    "D": (0.50, 0.0, TABLE_TOP + 0.02, -0.5, 0.02),
}


@pytest.mark.parametrize(
    ("base_quat", "pan"),
    [((1.0, 0.0, 0.0, 0.0), 0.0), ((0.9659, 0.0087, 0.0175, 0.2588), 0.15)],
    ids=["level", "turned-and-tilted"],
)
def test_every_box_is_found_where_it_stands_with_its_size_and_yaw(base_quat, pan):
    boxes = BOXES
    if pan:  # the base is turned 30 degrees and tilted: move the boxes with it
        model, data = pan_tilt_scene({}, base_quat, pan)
        base = data.body("base").xmat.reshape(3, 3)
        heading = np.arctan2(base[1, 0], base[0, 0])
        cos, sin = np.cos(heading), np.sin(heading)
        boxes = {
            name: (cos * x - sin * y, sin * x + cos * y, z, yaw + heading, h)
            for name, (x, y, z, yaw, h) in BOXES.items()
        }
    model, data = pan_tilt_scene(boxes, base_quat, pan)
    detector = _detector(model)
    seen = {item.name: item for item in detector.detect(data)}
    detector.close()
    assert sorted(seen) == list(NAMES)
    for name, item in seen.items():
        position, yaw = _truth_in_levelled_frame(model, data, name)
        half = boxes[name][4]
        tolerance = POSITION_TOLERANCE if item.top_visible else 2 * POSITION_TOLERANCE
        assert np.linalg.norm(item.position - position) < tolerance, name
        np.testing.assert_allclose(2 * item.half_size, 2 * half, atol=SIZE_TOLERANCE)
        if item.top_visible:
            assert _yaw_error(item.yaw, yaw) < YAW_TOLERANCE, name


def test_the_stacks_group_boxes_by_height_and_footprint():
    model, data = pan_tilt_scene(BOXES)
    detector = _detector(model)
    stacks = build_stacks(detector.detect(data), TABLE_TOP)
    detector.close()
    assert stacks.names() == (("A", "B"), ("C",), ("D",))
    assert stacks.loose == ()
    assert stacks.find("B") == (0, 1)
    assert stacks.find("E") is None


def test_a_raised_box_is_loose_not_stacked():
    model, data = pan_tilt_scene({"A": (0.4, 0.0, TABLE_TOP + 0.1, 0.0, 0.02)})
    detector = _detector(model)
    stacks = build_stacks(detector.detect(data), TABLE_TOP)
    detector.close()
    assert stacks.stacks == ()
    assert [item.name for item in stacks.loose] == ["A"]


def _box(name: str, bottom: float, height: float, top_visible: bool) -> SeenObject:
    half = np.array([0.02, 0.02, height / 2])
    return SeenObject(name, np.array([0.4, 0.0, bottom + height / 2]), half, 0.0, top_visible, 99)


def test_a_box_above_a_covered_box_stands_on_it_within_a_wider_gap():
    # a covered box's top is measured from its sides, a few millimetres low
    covered = _box("A", TABLE_TOP, 0.033, top_visible=False)
    visible = _box("A", TABLE_TOP, 0.033, top_visible=True)
    above = _box("B", TABLE_TOP + 0.033 + 0.015, 0.035, top_visible=True)
    assert build_stacks([covered, above], TABLE_TOP).names() == (("A", "B"),)
    assert [item.name for item in build_stacks([visible, above], TABLE_TOP).loose] == ["B"]
    high = _box("B", TABLE_TOP + 0.033 + 0.02, 0.035, top_visible=True)
    assert [item.name for item in build_stacks([covered, high], TABLE_TOP).loose] == ["B"]


def test_free_places_are_those_no_footprint_comes_near():
    model, data = pan_tilt_scene(BOXES)
    detector = _detector(model)
    seen = detector.detect(data)
    detector.close()
    candidates = [np.array(p) for p in ((0.40, 0.10), (0.40, 0.25), (0.45, -0.07), (0.3, -0.3))]
    assert free_places(candidates, seen, 0.02) == [1, 3]


def test_a_legend_with_two_alike_colours_is_refused():
    with pytest.raises(ValueError, match="too alike"):
        ColourLegend({"A": (1.0, 0.0, 0.0), "B": (1.0, 0.05, 0.0)})
    with pytest.raises(ValueError, match="too pale"):
        ColourLegend({"A": (0.6, 0.5, 0.5)})


@pytest.mark.parametrize("count", range(2, 13))
def test_spread_colours_keep_an_avoided_hue_midway_between_two_of_them(count):
    avoided = hue_and_saturation((0.15, 0.45, 0.80))[0]
    hues = [
        hue_and_saturation(colour)[0] for colour in spread_colours(count, avoid=(0.15, 0.45, 0.80))
    ]
    nearest = min(hue_distance(hue, avoided) for hue in hues)
    assert nearest >= 90 // count - 1
    assert hue_and_saturation(spread_colours(count)[0])[0] == 0


def test_a_few_stray_pixels_of_an_occluders_edge_do_not_lift_an_objects_top():
    """A 2 cm high red plate seen from above, and at its edge one dark-red pixel 12 cm higher
    (a fingertip's edge in front, blended with the plate's colour): the plate's top and
    centre stay the plate's."""
    size, spacing, table = 40, 0.002, 0.4
    rows, columns = np.mgrid[0:size, 0:size]
    points = np.stack([0.3 + rows * spacing, columns * spacing, np.full(rows.shape, table)], -1)
    rgb = np.full((size, size, 3), 120, np.uint8)
    plate = (slice(10, 25), slice(10, 20))
    points[(*plate, 2)] = table + 0.02
    rgb[plate] = (230, 0, 0)
    points[11, 19, 2] = table + 0.12
    rgb[11, 19] = (120, 0, 0)
    capture = Capture(rgb, points, np.ones((size, size), bool), np.array([0.0, 0.0, 1.2]), 0.003)
    legend = ColourLegend({"red": (0.9, 0.0, 0.0)})
    detector = ObjectDetector(None, legend, WorkRegion(table, (0.25, 0.45), (-0.1, 0.1)))
    (plate_seen,) = detector.measure(capture)
    assert plate_seen.top == pytest.approx(table + 0.02)
    assert plate_seen.position[:2] == pytest.approx((0.3 + 17 * spacing, 14.5 * spacing), abs=1e-3)


def test_a_box_cut_by_the_images_edge_is_flagged_clipped_and_the_others_are_not():
    model, data = pan_tilt_scene(BOXES, (1.0, 0.0, 0.0, 0.0), 0.6)  # C at the right edge
    detector = _detector(model)
    clipped = {item.name: item.clipped for item in detector.detect(data)}
    detector.close()
    assert clipped == {"A": False, "B": False, "C": True, "D": False}


def test_the_normals_within_a_mask_are_those_of_the_whole_image():
    rng = np.random.default_rng(4)
    points = rng.normal(0.0, 1.0, (30, 40, 3))
    full = surface_normals(points)
    for rows, columns in (
        (slice(5, 9), slice(10, 20)),
        (slice(0, 3), slice(0, 1)),
        (slice(27, 30), slice(35, 40)),
        (slice(0, 30), slice(0, 40)),
    ):
        mask = np.zeros((30, 40), dtype=bool)
        mask[rows, columns] = rng.random(mask[rows, columns].shape) < 0.7
        mask[rows.start, columns.start] = True
        normals = masked_normals(points, mask)
        assert np.array_equal(normals[mask], full[mask])
    assert not masked_normals(points, np.zeros((30, 40), dtype=bool)).any()
