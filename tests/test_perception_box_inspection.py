import numpy as np

from perception.box_inspection import CellLook, read_cell
from perception.objects import SeenObject

LOOK = CellLook(inspection=(0.42, 0.0), outgoing=((0.42, 0.16), (0.42, -0.16)), closed_top=0.49)


def seen(name, x, y, top, half=0.05):
    return SeenObject(
        name, np.array([x, y, top - 0.02]), np.array([half, half, 0.02]), 0.0, True, 100
    )


def test_a_closed_box_shows_no_contents_and_reads_closed():
    view = read_cell([seen("box", 0.42, 0.0, 0.48), seen("lid", 0.405, 0.0, 0.49)], LOOK)
    assert view.features == (False, False, False, "unknown")
    assert view.lid_top == 0.49


def test_an_open_box_reads_open_with_the_contents_inside_its_footprint():
    objects = [
        seen("box", 0.42, 0.0, 0.48),
        seen("lid", 0.45, 0.0, 0.60),
        seen("nok", 0.45, 0.0, 0.445, half=0.02),
    ]
    assert read_cell(objects, LOOK).features == (False, False, True, "nok")


def test_contents_outside_the_inspection_box_are_not_its_contents():
    objects = [seen("box", 0.42, 0.0, 0.48), seen("lid", 0.45, 0.0, 0.60)]
    objects.append(seen("ok", 0.42, 0.16, 0.445, half=0.02))
    assert read_cell(objects, LOOK).features == (False, False, True, "unknown")


def test_a_box_only_at_an_outgoing_position_reads_in_empty_and_out_box():
    view = read_cell([seen("box", 0.43, -0.165, 0.48)], LOOK)
    assert view.features == (True, True, False, "unknown")
    assert view.inspection_box is None and view.lid is None


def test_each_outgoing_position_reports_the_box_seen_there():
    view = read_cell([seen("box", 0.43, -0.165, 0.48)], LOOK)
    ok_box, nok_box = view.outgoing_boxes
    assert ok_box is None
    assert nok_box is not None and nok_box.position[1] == -0.165


def test_a_box_with_no_lid_seen_over_it_reads_open():
    objects = [seen("box", 0.42, 0.0, 0.48), seen("ok", 0.45, 0.0, 0.445, half=0.02)]
    view = read_cell(objects, LOOK)
    assert view.features == (False, False, True, "ok")
    assert view.lid_top is None


def test_each_outgoing_box_comes_with_the_lid_seen_over_it():
    objects = [seen("box", 0.43, 0.17, 0.48), seen("lid", 0.40, 0.162, 0.49)]
    objects.append(seen("box", 0.42, -0.16, 0.48))  # a lid not seen over this one
    view = read_cell(objects, LOOK)
    ok_lid, nok_lid = view.outgoing_lids
    assert ok_lid is not None and ok_lid.position[1] == 0.162
    assert nok_lid is None
